//! A sweep of one case field, as `linesail sweep` makes it, with the library: the angle of
//! attack of F-111 from 0 to 30 deg, and when the lines come out against it.
//!
//! ```sh
//! cargo run --release --example sweep
//! cargo run --release --example sweep -- pilot.cds_scale 0.5:2:4
//! ```

use linesail::study::{self, Item, FIGURES};
use rayon::prelude::*;

fn main() {
    // A bad name or value says what is wrong, as the command line does, and exits 2.
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args.first().map_or("flight.aoa_deg", String::as_str);
    let spec = args.get(1).map_or("0:30:7", String::as_str);
    let f111 = linesail::case::builtin("f111")?;
    let values = study::sweep_values(spec)?;
    let variants = study::sweep_variants(&f111, path, &values)?;
    // Each variant is a run of its own: they go in parallel and come back in order.
    let items: Vec<Item> = variants.par_iter().map(|v| Item::run(&v.case)).collect();
    let col = |key: &str| FIGURES.iter().position(|f| f.key == key).expect("a figure");
    let (ls, os) = (col("line_stretch_s"), col("max_overshoot_ft"));
    println!(
        "{path:>16} {:>16} {:>16} {:>10}",
        "line stretch, s", "overshoot, ft", "line sail"
    );
    for (v, it) in variants.iter().zip(&items) {
        if let Some(e) = &it.error {
            println!("{:>16} failed: {e}", v.label);
            continue;
        }
        let cell =
            |x: Option<f64>, digits: usize| x.map_or("-".into(), |x| format!("{x:.digits$}"));
        println!(
            "{:>16} {:>16} {:>16} {:>10}",
            v.label.rsplit('=').next().unwrap_or(&v.label),
            cell(it.figures[ls], 4),
            cell(it.figures[os], 2),
            if it.line_sail { "yes" } else { "no" }
        );
    }
    Ok(())
}
