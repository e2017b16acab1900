//! `linesail render` as a program: pictures, frame sequences and its errors.

use crate::common;

use common::{linesail, refused, stderr};
use std::process::Command;

#[test]
fn renders_one_instant_and_an_overlay() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.png");
    let o = linesail(&[
        "render",
        "f111_paper",
        "--time",
        "0.3",
        "--out",
        one.to_str().unwrap(),
        "--size",
        "640x360",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    common::png_of_size(&one, (640, 360));

    let many = dir.path().join("many.png");
    let o = linesail(&[
        "render",
        "f111_paper",
        "--every",
        "0.1",
        "--time",
        "0.33",
        "--out",
        many.to_str().unwrap(),
        "--size",
        "640x360",
        "--view-box",
        "-80,-20,15,10",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_ne!(std::fs::read(&one).unwrap(), std::fs::read(&many).unwrap());
    // Only the two pictures, no temporary files.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn writes_a_numbered_frame_sequence() {
    let dir = tempfile::tempdir().unwrap();
    let frames = dir.path().join("frames");
    let o = linesail(&[
        "render",
        "ground",
        "--frames",
        frames.to_str().unwrap(),
        "--fps",
        "100",
        "--size",
        "320x180",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    // The ground test ends at 0.169 s: frames at 0, 0.01, ..., 0.16 and the end.
    assert_eq!(names.len(), 18, "{names:?}");
    assert_eq!(names[0], "frame_00000.png");
    assert_eq!(names[17], "frame_00017.png");
    common::png_of_size(&frames.join(&names[0]), (320, 180));
    assert_ne!(
        std::fs::read(frames.join(&names[0])).unwrap(),
        std::fs::read(frames.join(&names[17])).unwrap()
    );
}

#[test]
fn bad_render_requests_are_refused_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let out_s = out.to_str().unwrap();
    let jpg = dir.path().join("x.jpg");
    refused(
        &["render", "f111", "--time", "2.0", "--out", out_s],
        "outside the run",
    );
    refused(
        &[
            "render", "f111", "--time", "0.1", "--out", out_s, "--size", "20x10",
        ],
        "64 to 8192",
    );
    refused(
        &[
            "render",
            "f111",
            "--time",
            "0.1",
            "--out",
            "/no/such/folder/x.png",
        ],
        "/no/such/folder",
    );
    refused(&["render", "f111", "--out", out_s], "--time");
    refused(
        &["render", "f111", "--every", "1e-9", "--out", out_s],
        "at most 1000",
    );
    refused(
        &["render", "ground", "--frames", out_s, "--fps", "1e12"],
        "at most 100000",
    );
    refused(
        &[
            "render",
            "f111",
            "--time",
            "0.1",
            "--out",
            jpg.to_str().unwrap(),
        ],
        "must end in .png",
    );
    refused(
        &[
            "render",
            "f111",
            "--time",
            "0.1",
            "--out",
            out_s,
            "--view-box",
            "1,2,3",
        ],
        "XMIN,YMIN,XMAX,YMAX",
    );
    refused(
        &[
            "render", "f111", "--time", "0.1", "--out", out_s, "--frame", "nose",
        ],
        "run, chain or bag",
    );
    refused(
        &[
            "render", "f111", "--time", "0.1", "--out", out_s, "--inset", "40",
        ],
        "from 2 to 16",
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "nothing written"
    );
}

#[test]
fn no_adapter_says_what_to_install() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    // DX12 does not exist on this platform: no adapter at all.
    let o = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args([
            "render",
            "ground",
            "--time",
            "0.1",
            "--out",
            out.to_str().unwrap(),
        ])
        .env("WGPU_BACKEND", "dx12")
        .output()
        .unwrap();
    if cfg!(target_os = "windows") {
        return;
    }
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("mesa-vulkan-drivers"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn converge_plot_draws_each_variant_against_node_spacing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("conv.png");
    let o = linesail(&[
        "converge",
        "ground",
        "--levels",
        "3",
        "--compare",
        "bag.ejection_speed_ft_s=150",
        "--plot",
        path.to_str().unwrap(),
        "--size",
        "1200x800",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = common::png_of_size(&path, (1200, 800));
    // A light page with both variants' colours on it (blue: the case as given, orange: the
    // compared variant), and nothing else left in the folder.
    let near = |c: [u8; 3]| {
        img.pixels()
            .filter(|p| (0..3).all(|k| p[k].abs_diff(c[k]) <= 12))
            .count()
    };
    assert!(near([255, 255, 255]) > 1200 * 800 / 3, "not a light page");
    assert!(near([30, 70, 170]) > 200, "no line of the case as given");
    assert!(
        near([200, 100, 20]) > 200,
        "no line of the compared variant"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// The pictures a GIF shows, as RGBA, with each frame's delay (1/100 s): each frame pasted
/// at its place over the picture before (every frame of ours keeps what it does not cover).
fn gif_frames(path: &std::path::Path) -> Vec<(Vec<u8>, u16)> {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut d = opts.read_info(std::fs::File::open(path).unwrap()).unwrap();
    let (w, h) = (usize::from(d.width()), usize::from(d.height()));
    let mut canvas = vec![0u8; w * h * 4];
    let mut out = Vec::new();
    while let Some(f) = d.read_next_frame().unwrap() {
        let (fx, fy, fw) = (
            usize::from(f.left),
            usize::from(f.top),
            usize::from(f.width),
        );
        for (row, src) in f.buffer.chunks_exact(fw * 4).enumerate() {
            let at = ((fy + row) * w + fx) * 4;
            canvas[at..at + fw * 4].copy_from_slice(src);
        }
        out.push((canvas.clone(), f.delay));
    }
    out
}

#[test]
fn an_animation_has_the_frames_of_the_sequence() {
    let dir = tempfile::tempdir().unwrap();
    let gif_path = dir.path().join("run.gif");
    let frames = dir.path().join("frames");
    for extra in [
        vec![
            "--animation",
            gif_path.to_str().unwrap(),
            "--playback",
            "20",
        ],
        vec!["--frames", frames.to_str().unwrap()],
    ] {
        let mut args = vec!["render", "ground", "--fps", "100", "--size", "320x180"];
        args.extend(extra);
        let o = linesail(&args);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let gif = gif_frames(&gif_path);
    let mut pngs: Vec<_> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    pngs.sort();
    assert_eq!(gif.len(), pngs.len(), "one GIF frame per PNG frame");
    assert!(gif.len() > 5);
    for ((px, delay), png) in gif.iter().zip(&pngs) {
        assert_eq!(*delay, 5, "20 frames per second");
        let want = image::open(png).unwrap().to_rgba8().into_raw();
        assert_eq!(px.len(), want.len());
        // The same picture, but for the quantiser's rounding to 256 colours.
        let diff: u64 = px
            .iter()
            .zip(&want)
            .map(|(a, b)| u64::from(a.abs_diff(*b)))
            .sum();
        let mean = diff as f64 / px.len() as f64;
        assert!(mean < 2.0, "{}: mean difference {mean}", png.display());
    }
    assert_ne!(gif[1].0, gif[gif.len() - 1].0, "the frames move");
    // Each frame is its own instant: much nearer its PNG than the last instant's.
    let mean_diff = |a: &[u8], b: &[u8]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| f64::from(x.abs_diff(*y)))
            .sum::<f64>()
            / a.len() as f64
    };
    let last = image::open(pngs.last().unwrap())
        .unwrap()
        .to_rgba8()
        .into_raw();
    let own = image::open(&pngs[1]).unwrap().to_rgba8().into_raw();
    let (near, far) = (mean_diff(&gif[1].0, &own), mean_diff(&gif[1].0, &last));
    assert!(far > 4.0 * near && far > 0.05, "own {near}, last {far}");
    // Only the animation and the frame folder: no temporary file left.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn bad_animation_arguments_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("a.png");
    refused(
        &["render", "ground", "--animation", p.to_str().unwrap()],
        "must end in .gif",
    );
    let g = dir.path().join("a.gif");
    refused(
        &[
            "render",
            "ground",
            "--animation",
            g.to_str().unwrap(),
            "--playback",
            "0",
        ],
        "--playback 0: must be from 1 to 100",
    );
    refused(
        &[
            "render",
            "ground",
            "--animation",
            g.to_str().unwrap(),
            "--frames",
            "x",
        ],
        "cannot be used with",
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// The box (x0, y0, x1, y1, px) of the pixels of `img` in the single instant's marker
/// colour, and the plot area inside the picture's margins.
fn chain_pixels(img: &image::RgbaImage) -> ([u32; 4], eframe::egui::Rect) {
    let full = eframe::egui::Rect::from_min_size(
        Default::default(),
        [img.width() as f32, img.height() as f32].into(),
    );
    let plot = linesail::view::paint::plot_rect(full);
    let c = linesail::view::paint::instant_color(0, 1);
    let want: Vec<i32> = (0..3).map(|k| (c[k] * 255.0).round() as i32).collect();
    let mut b = [u32::MAX, u32::MAX, 0, 0];
    for (x, y, p) in img.enumerate_pixels() {
        let inside = plot.contains(eframe::egui::pos2(x as f32 + 0.5, y as f32 + 0.5));
        if inside && (0..3).all(|k| (i32::from(p[k]) - want[k]).abs() <= 40) {
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
    }
    assert!(b[2] > b[0], "no chain pixels");
    (b, plot)
}

/// The gaps from the chain's pixels to the plot area's edges, as fractions of the plot's
/// width (left, right) and height (top, bottom).
fn gaps(b: [u32; 4], plot: eframe::egui::Rect) -> [f32; 4] {
    [
        (b[0] as f32 - plot.left()) / plot.width(),
        (plot.right() - b[2] as f32) / plot.width(),
        (b[1] as f32 - plot.top()) / plot.height(),
        (plot.bottom() - b[3] as f32) / plot.height(),
    ]
}

#[test]
fn render_frame_chain_puts_the_chain_within_the_margin_of_the_picture() {
    // Early in the F-111's deployment the chain is short: framed by the chain it reaches
    // within the fit's margin (6 % of the larger side, and a marker) of two opposite edges
    // of the plot and inside all four; framed by the whole run it does not.
    let dir = tempfile::tempdir().unwrap();
    let draw = |frame: &str| {
        let path = dir.path().join(format!("{frame}.png"));
        let o = linesail(&[
            "render",
            "f111",
            "--time",
            "0.08",
            "--frame",
            frame,
            "--size",
            "960x540",
            "--out",
            path.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        chain_pixels(&image::open(&path).unwrap().to_rgba8())
    };
    let (chain, plot) = draw("chain");
    let g = gaps(chain, plot);
    assert!(g.iter().all(|&x| x >= 0.0), "inside the plot: {g:?}");
    let tight = |g: [f32; 4]| (g[0] <= 0.07 && g[1] <= 0.07) || (g[2] <= 0.07 && g[3] <= 0.07);
    assert!(tight(g), "--frame chain: gaps {g:?}");
    let (run, plot) = draw("run");
    let g = gaps(run, plot);
    assert!(!tight(g), "--frame run frames the chain alone: gaps {g:?}");
}

#[test]
fn render_frame_bag_centres_the_bag_region_and_follows_it_in_a_sequence() {
    use linesail::view::{Scene, ViewControl};
    // A picture framed by the bag shows the bag region, 0.4 of the stretched chain on a
    // side, about the bag; a frame sequence follows the bag, so that each frame is its
    // instant framed by its own bag region.
    let dir = tempfile::tempdir().unwrap();
    let frames = dir.path().join("frames");
    let o = linesail(&[
        "render",
        "ground",
        "--frames",
        frames.to_str().unwrap(),
        "--fps",
        "50",
        "--size",
        "320x180",
        "--frame",
        "bag",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = linesail::run(&linesail::case::builtin("ground").unwrap()).unwrap();
    let times = linesail::view::scene::every_times(&out, 1.0 / 50.0);
    let mut gpu = linesail::render::Headless::new().unwrap();
    for (i, &t) in times.iter().enumerate() {
        let scene = Scene::at_times(&out, &[t]).unwrap();
        let region = scene.bag_box();
        assert!((region.size().x - 0.4 * 30.0).abs() < 1e-9);
        assert!((region.center() - scene.instants[0].bag).length() < 1e-9);
        let want = linesail::render::render_scene(
            &mut gpu,
            &scene,
            ViewControl {
                view_box: Some(region),
                ..ViewControl::default()
            },
            [320, 180],
        )
        .unwrap();
        let frame = image::open(frames.join(format!("frame_{i:05}.png")))
            .unwrap()
            .to_rgba8();
        assert!(frame == want, "frame {i} at {t} s is not its bag region");
    }
}
