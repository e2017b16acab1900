//! Speed of the simulation core: the whole F-111 deployment, and one step of it.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use linesail::{case, run, Simulation};
use std::hint::black_box;

fn full_runs(c: &mut Criterion) {
    let mut g = c.benchmark_group("run");
    for name in ["f111", "f111_pilot_x4", "ground"] {
        let case = case::builtin(name).unwrap();
        g.bench_function(name, |b| b.iter(|| run(black_box(&case)).unwrap()));
    }
    // The implicit-tension step at courant 1 (4x the explicit step).
    let implicit = case::with_overrides(
        &case::builtin("f111").unwrap(),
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
    let case = case::builtin("f111").unwrap();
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
    // Mid-deployment, lines and part of the canopy out: 0.36 s into the F-111 run.
    let case = case::builtin("f111").unwrap();
    let mut sim = Simulation::new(&case).unwrap();
    while sim.state().t_s < 0.36 {
        sim.step().unwrap();
    }
    let nodes = sim.state().deployed + 2;
    eprintln!("one step at t = 0.36 s moves {nodes} bodies");
    c.bench_function("step/f111_at_0.36s", |b| {
        b.iter_batched_ref(|| sim.clone(), |s| s.step().unwrap(), BatchSize::SmallInput)
    });
}

criterion_group!(benches, full_runs, one_step);
criterion_main!(benches);
