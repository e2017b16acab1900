//! Speed of the simulation core: whole deployments, and one step of each node-load scheme
//! at the same state of the chain.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use linesail::{case, run, Simulation};
use std::hint::black_box;

fn full_runs(c: &mut Criterion) {
    let mut g = c.benchmark_group("run");
    for name in ["f111", "f111_paper", "f111_pilot_x4", "ground"] {
        let case = case::builtin(name).unwrap();
        g.bench_function(name, |b| b.iter(|| run(black_box(&case)).unwrap()));
    }
    // The implicit-tension step at courant 1 (4x the explicit step).
    let implicit = case::with_overrides(
        &case::builtin("f111_paper").unwrap(),
        [
            ("solver.integrator", "implicit_tension"),
            ("solver.courant", "1"),
        ],
    )
    .unwrap();
    g.bench_function("f111_implicit_courant1", |b| {
        b.iter(|| run(black_box(&implicit)).unwrap())
    });
    // The bare model, without the recording (samples, measures, peaks).
    let case = case::builtin("f111_paper").unwrap();
    g.bench_function("f111_steps_only", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(black_box(&case)).unwrap();
            while !sim.is_finished() {
                sim.step().unwrap();
            }
            sim.state().t_s
        })
    });
    g.finish();
}

fn one_step(c: &mut Criterion) {
    // Each scheme on the paper's F-111 inputs, stepped until 40 chain nodes are out (all 30
    // line nodes and 10 canopy nodes): the same number of bodies for each, so the times
    // compare the cost per node-step.
    let mut g = c.benchmark_group("step");
    for scheme in ["paper", "centred", "segment"] {
        let case = case::with_overrides(
            &case::builtin("f111_paper").unwrap(),
            [("aero.node_load", scheme)],
        )
        .unwrap();
        let mut sim = Simulation::new(&case).unwrap();
        while sim.state().deployed < 40 {
            sim.step().unwrap();
        }
        let bodies = sim.state().deployed + 2;
        eprintln!(
            "{scheme}: one step at t = {:.3} s moves {bodies} bodies",
            sim.state().t_s
        );
        g.bench_function(format!("f111_{scheme}_40_nodes_out"), |b| {
            b.iter_batched_ref(|| sim.clone(), |s| s.step().unwrap(), BatchSize::SmallInput)
        });
    }
    g.finish();
}

fn fine_and_batch(c: &mut Criterion) {
    let mut g = c.benchmark_group("scale");
    g.sample_size(10);
    // F-111 at 8x nodes (240 + 160): 8x the nodes, 8x the steps.
    let fine = case::with_overrides(
        &case::builtin("f111").unwrap(),
        [("lines.nodes", "240"), ("canopy.nodes", "160")],
    )
    .unwrap();
    g.bench_function("f111_8x_nodes", |b| {
        b.iter(|| run(black_box(&fine)).unwrap())
    });
    // 64 F-111 variants (angle of attack 5..40 deg by Mach 1.0..1.42), one run each, on
    // every core the machine has (rayon).
    let base = case::builtin("f111").unwrap();
    let variants: Vec<_> = (0..64)
        .map(|i| {
            let aoa = format!("{}", 5.0 + 5.0 * f64::from(i % 8));
            let mach = format!("{}", 1.0 + 0.06 * f64::from(i / 8));
            case::with_overrides(
                &base,
                [
                    ("flight.aoa_deg", aoa.as_str()),
                    ("flight.mach", mach.as_str()),
                ],
            )
            .unwrap()
        })
        .collect();
    g.bench_function("f111_batch_of_64", |b| {
        b.iter(|| {
            use rayon::prelude::*;
            variants
                .par_iter()
                .map(|c| run(black_box(c)).unwrap().summary.canopy_stretch_s)
                .collect::<Vec<_>>()
        })
    });
    g.finish();
}

criterion_group!(benches, full_runs, one_step, fine_and_batch);
criterion_main!(benches);
