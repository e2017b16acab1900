//! Design studies as an engineer runs them: the whole `linesail map` and `linesail
//! montecarlo` processes, on every core (both, on the reference machine), output included.

use criterion::{criterion_group, criterion_main, Criterion};
use std::process::Command;
use std::time::Duration;

fn linesail(args: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn studies(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    let csv = csv.to_str().unwrap();
    let mut g = c.benchmark_group("studies");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    g.bench_function("map_f111_21x15", |b| {
        b.iter(|| {
            linesail(&[
                "map",
                "f111",
                "--x",
                "flight.aoa_deg=0:40:21",
                "--y",
                "pilot.cds_scale=0.25:4:15",
                "--csv",
                csv,
            ])
        })
    });
    g.measurement_time(Duration::from_secs(60));
    g.bench_function("montecarlo_f111_1000", |b| {
        b.iter(|| {
            linesail(&[
                "montecarlo",
                "f111",
                "--spread",
                concat!(env!("CARGO_MANIFEST_DIR"), "/cases/f111_dispersions.ron"),
                "--n",
                "1000",
                "--csv",
                csv,
            ])
        })
    });
    g.finish();
}

criterion_group!(benches, studies);
criterion_main!(benches);
