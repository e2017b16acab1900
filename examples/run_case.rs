//! Runs a built-in case, or a case file, with overrides, and prints what a decelerator
//! engineer reads first: the events, the loads and the smallest margin.
//!
//! ```sh
//! cargo run --release --example run_case -- f111 flight.aoa_deg=10
//! cargo run --release --example run_case -- cases/ground.ron
//! ```

use linesail::case;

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
    // A name with a path or an extension is a file; anything else a built-in case.
    let base = if name.ends_with(".ron") || name.contains('/') {
        case::from_ron(&std::fs::read_to_string(name)?, name)?
    } else {
        case::builtin(name)?
    };
    let sets: Vec<(&str, &str)> = args
        .iter()
        .skip(1)
        .filter_map(|a| a.split_once('='))
        .collect();
    let c = case::with_overrides(&base, sets)?;
    let out = linesail::run(&c)?;
    let s = &out.summary;
    let at = |t: Option<f64>| t.map_or("not reached".to_string(), |t| format!("{t:.4} s"));
    // The case as set: its name and what the overrides changed.
    println!("{}", case::title(&base, &c, &[]));
    println!("  line stretch    {}", at(s.line_stretch_s));
    println!("  canopy stretch  {}", at(s.canopy_stretch_s));
    println!(
        "  line sail       {} (largest overshoot {:.2} ft, threshold {:.2} ft)",
        if s.line_sail { "yes" } else { "no" },
        s.max_overshoot_ft.unwrap_or(0.0),
        s.line_sail_threshold_ft
    );
    println!(
        "  peak riser      {:.0} lb at {:.4} s",
        s.peak_riser_tension_lb, s.peak_riser_tension_t_s
    );
    if let Some(m) = s.loads.raw.smallest_margin {
        println!("  smallest margin {}", m.describe(s.line_nodes));
    }
    println!("  {} steps of {:.3e} s", s.steps, s.dt_s);
    Ok(())
}
