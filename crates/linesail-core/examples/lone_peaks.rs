//! The tallest lone peak of a run's tension envelope, and what it is made of
//! (docs/model/loads.md, "The riser peaks of a sailing run"):
//!
//! ```sh
//! cargo run --release -p linesail-core --example lone_peaks -- f111
//! cargo run --release -p linesail-core --example lone_peaks -- f111 --near 15 lines.nodes=60 canopy.nodes=40
//! cargo run --release -p linesail-core --example lone_peaks -- f111 --near 15 solver.courant=0.125
//! ```
//!
//! For the segment whose raw peak stands highest above the median of the three segments on
//! each side (with `--near FT`: the segment with the largest peak among those within FT of
//! the forebody): where it is (ft from the forebody), the peak and when, how many steps the
//! tension stays above half of it, the event's impulse (the tension's integral over the
//! step before the peak and the eleven after it, lb s), the largest tension the same
//! segment carries away from the event (more than 200 steps from it), and the same
//! segment's envelope through a 200 Hz filter, and the run's smallest raw margin. A load that one segment carries for a
//! step or two, whose impulse halves when the nodes double, is the lumped chain's and not
//! the line's.

use linesail_core::case::{builtin, with_overrides};
use linesail_core::signal::ZeroPhaseLowPass;
use linesail_core::Simulation;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(name) = args.first() else {
        eprintln!("usage: lone_peaks CASE [PATH=VALUE ...]");
        std::process::exit(2);
    };
    let near: Option<f64> = args
        .iter()
        .position(|a| a == "--near")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok());
    let sets: Vec<(&str, &str)> = args[1..].iter().filter_map(|a| a.split_once('=')).collect();
    let case = builtin(name)
        .and_then(|c| with_overrides(&c, sets))
        .unwrap_or_else(|e| {
            eprintln!("error: {e}");
            std::process::exit(2);
        });
    let mut sim = Simulation::new(&case).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2);
    });
    let (dt, m) = (sim.model().dt_s, sim.model().m);
    // Every step's start-of-step tension of every segment, up to canopy stretch.
    let mut history: Vec<Vec<f64>> = Vec::new();
    while !sim.is_finished() {
        if let Err(e) = sim.step() {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
        let mut row = sim.tensions().to_vec();
        row.resize(m, 0.0);
        history.push(row);
    }
    let envelope: Vec<f64> = (0..m)
        .map(|j| history.iter().map(|r| r[j]).fold(0.0, f64::max))
        .collect();
    let model = sim.model();
    let s0 = |i: usize| model.constants(i).elastic.s0_ft;
    let middle_ft = |j: usize| (0..j).map(s0).sum::<f64>() + 0.5 * s0(j);
    let lone = linesail_core::sim::loads::lone_peaks(&envelope);
    let ratio = |j: usize| {
        linesail_core::sim::loads::neighbours_median(&envelope, j).map_or(0.0, |m| envelope[j] / m)
    };
    let j = match near {
        Some(ft) => (0..m).filter(|&j| middle_ft(j) <= ft).fold(0, |a, b| {
            if envelope[b] > envelope[a] {
                b
            } else {
                a
            }
        }),
        None => (0..m).fold(0, |a, b| if ratio(b) > ratio(a) { b } else { a }),
    };
    let (ratio, from_ft) = (ratio(j), middle_ft(j));
    let series: Vec<f64> = history.iter().map(|r| r[j]).collect();
    let at = series
        .iter()
        .position(|&t| t == envelope[j])
        .expect("the peak is in the series");
    let above = series.iter().filter(|&&t| t > 0.5 * envelope[j]).count();
    let impulse: f64 = series[at.saturating_sub(1)..(at + 12).min(series.len())]
        .iter()
        .map(|t| t * dt)
        .sum();
    let away = series
        .iter()
        .enumerate()
        .filter(|(s, _)| s.abs_diff(at) > 200)
        .map(|(_, &t)| t)
        .fold(0.0, f64::max);
    // What the segments on either side carry around the event (20 steps, about five wave
    // transits of a segment at 1x): a snap that the line carries travels to them.
    let window = at.saturating_sub(20)..(at + 21).min(history.len());
    let beside: Vec<String> = [j.checked_sub(1), Some(j + 1).filter(|&i| i < m)]
        .into_iter()
        .flatten()
        .map(|i| {
            let top = history[window.clone()]
                .iter()
                .map(|r| r[i])
                .fold(0.0, f64::max);
            format!("segment {i} {top:.0} lb")
        })
        .collect();
    let filtered = ZeroPhaseLowPass::new(200.0, 1.0 / dt)
        .map(|f| f.apply(&series).into_iter().fold(0.0, f64::max));
    println!("case {name} {}", args[1..].join(" "));
    println!("  step {dt:.4e} s, {m} segments");
    println!(
        "  segment {j} ({from_ft:.2} ft from the forebody): {ratio:.2} times its neighbours' median{}",
        if lone.contains(&j) { ", a lone peak" } else { "" }
    );
    println!("  lone peaks: segments {lone:?}");
    println!(
        "  peak {:.0} lb at {:.5} s; {above} steps above half of it; impulse {impulse:.3} lb s",
        envelope[j],
        (at + 1) as f64 * dt
    );
    println!(
        "  beside it within 20 steps of the peak: {}",
        beside.join(", ")
    );
    println!("  the same segment away from the event: {away:.0} lb");
    match filtered {
        Some(f) => println!("  the same segment through 200 Hz: {f:.0} lb"),
        None => println!("  (a 200 Hz filter needs a step under 2.5 ms)"),
    }
    // The run's own reading of its loads, as `linesail run` reports them.
    match linesail_core::run(&case) {
        Ok(out) => match out.summary.loads.raw.smallest_margin {
            Some(m) => println!(
                "  smallest raw margin {}",
                m.describe(out.summary.line_nodes)
            ),
            None => println!("  no segment loaded"),
        },
        Err(e) => println!("  the run failed: {e}"),
    }
}
