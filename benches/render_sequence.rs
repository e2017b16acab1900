//! A 300-frame sequence of the F-111 run at 1920x1080, timeline to PNG files; then the same
//! 300 instants at 1280x720 as PNG files and as one animated GIF (`render --animation`'s
//! code), each timed once after a warm-up frame (criterion's repetitions would take minutes
//! on a software adapter).

use linesail::render::{encode_png, render_scene, Headless};
use linesail::view::scene::fit_run;
use linesail::view::{Scene, ViewControl};
use linesail::{case, run};
use std::time::Instant;

fn main() {
    if std::env::args().any(|a| a == "--list") {
        println!("sequence_300_frames: benchmark");
        return;
    }
    let out = run(&case::builtin("f111").unwrap()).unwrap();
    let mut gpu = Headless::new().expect("a graphics adapter");
    let dir = tempfile::tempdir().unwrap();
    let control = ViewControl {
        view_box: Some(fit_run(&out)),
        ..ViewControl::default()
    };
    let end = out.timeline.samples.last().unwrap().t_s;
    let times: Vec<f64> = (0..300).map(|i| end * i as f64 / 299.0).collect();
    let frame = |gpu: &mut Headless, i: usize, t: f64| {
        let scene = Scene::at_times(&out, &[t]).unwrap();
        let img = render_scene(gpu, &scene, control, [1920, 1080]).unwrap();
        std::fs::write(
            dir.path().join(format!("frame_{i:05}.png")),
            encode_png(&img),
        )
        .unwrap();
    };
    frame(&mut gpu, 0, 0.0);
    let start = Instant::now();
    for (i, &t) in times.iter().enumerate() {
        frame(&mut gpu, i, t);
    }
    let s = start.elapsed().as_secs_f64();
    println!(
        "sequence_300_frames: {:.2} s, {:.1} ms per frame, adapter {}",
        s,
        s * 1000.0 / 300.0,
        gpu.adapter_name()
    );
    let small = [1280, 720];
    let start = Instant::now();
    for (i, &t) in times.iter().enumerate() {
        let scene = Scene::at_times(&out, &[t]).unwrap();
        let img = render_scene(&mut gpu, &scene, control, small).unwrap();
        std::fs::write(
            dir.path().join(format!("small_{i:05}.png")),
            encode_png(&img),
        )
        .unwrap();
    }
    let s = start.elapsed().as_secs_f64();
    println!(
        "sequence_300_frames_720p: {:.2} s, {:.1} ms per frame",
        s,
        s * 1000.0 / 300.0
    );
    let anim = linesail::render::animation::Animation {
        outcome: &out,
        times: &times,
        control,
        size: small,
        delay: 4,
        data: None,
        title: None,
    };
    let path = dir.path().join("run.gif");
    let start = Instant::now();
    let file = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
    linesail::render::animation::write_gif(file, &mut gpu, &anim, |_| {}).unwrap();
    let s = start.elapsed().as_secs_f64();
    println!(
        "animation_300_frames_720p: {:.2} s, {:.1} ms per frame, {} bytes, {} threads",
        s,
        s * 1000.0 / 300.0,
        std::fs::metadata(&path).unwrap().len(),
        rayon::current_num_threads()
    );
}
