//! Renders the deployment view at a few instants of a run into one PNG, off screen, as
//! `linesail render` does: the same view the app draws ("+" line nodes, canopy circles).
//! Needs a graphics adapter; Mesa's lavapipe will do.
//!
//! ```sh
//! cargo run --release --example render_frame -- f111 frame.png
//! ```

use linesail::render::{encode_png, render_scene, Headless};
use linesail::view::{Scene, ViewControl};

fn main() {
    // A bad name or value says what is wrong, as the command line does, and exits 2.
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("f111", String::as_str);
    let png = args.get(1).map_or("frame.png", String::as_str);
    let out = linesail::run(&linesail::case::builtin(name)?)?;
    // Four instants up to canopy stretch (or the end of the run).
    let end = out
        .summary
        .canopy_stretch_s
        .unwrap_or(out.case.solver.t_end_s);
    let times: Vec<f64> = (1..=4).map(|i| end * i as f64 / 4.0).collect();
    let scene = Scene::at_times(&out, &times)?;
    let mut gpu = Headless::new()?;
    let image = render_scene(&mut gpu, &scene, ViewControl::default(), [1280, 720])?;
    std::fs::write(png, encode_png(&image))?;
    println!(
        "{png}: {name} at {times:.3?} s, drawn on {}",
        gpu.adapter_name()
    );
    Ok(())
}
