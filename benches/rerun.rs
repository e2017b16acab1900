//! How long a slider change takes to become a whole new deployment in the app: from the
//! request to the simulation thread until its finished run is back on the UI side (the
//! next frame then draws it).

use criterion::{criterion_group, criterion_main, Criterion};
use linesail::app::runner::{RunUpdate, Stepper, ThreadStepper};
use linesail::case::{self, with_overrides};

fn rerun(c: &mut Criterion) {
    let base = case::builtin("f111").unwrap();
    let mut stepper = ThreadStepper::new(|| {});
    let mut generation = 0;
    let mut aoa = 10.0;
    c.bench_function("app/slider_change_to_full_f111_run", |b| {
        b.iter(|| {
            generation += 1;
            aoa = if aoa > 30.0 { 10.0 } else { aoa + 0.5 };
            let case =
                with_overrides(&base, [("flight.aoa_deg", aoa.to_string().as_str())]).unwrap();
            stepper.start(generation, case);
            loop {
                let done = stepper
                    .poll()
                    .into_iter()
                    .any(|u| matches!(u, RunUpdate::Done { generation: g, .. } if g == generation));
                if done {
                    break;
                }
                std::thread::yield_now();
            }
        })
    });
}

criterion_group!(benches, rerun);
criterion_main!(benches);
