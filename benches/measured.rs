//! Opening a measured-data file: 10 000 rows (film points of 500 frames of 20 points, and a
//! history of every channel on the same rows), read from its text, and compared with the
//! F-111 run.

use criterion::{criterion_group, criterion_main, Criterion};
use std::fmt::Write;
use std::hint::black_box;

fn file(rows: usize) -> String {
    let mut s = String::from(
        "# 10 000 rows\nt_s,x_ft,y_ft,node,separation_ft,separation_speed_ft_s,riser_tension_lb\n",
    );
    for i in 0..rows {
        let frame = i / 20;
        let t = frame as f64 * 0.0008;
        let k = i % 20;
        let _ = writeln!(
            s,
            "{t:.4},{:.4},{:.4},L{},{:.4},{:.3},{:.1}",
            -1.5 * k as f64,
            0.1 * k as f64,
            k + 1,
            30.0 * t,
            190.0 - t,
            1000.0 * t
        );
    }
    s
}

fn open(c: &mut Criterion) {
    let text = file(10_000);
    let f111 = linesail::run(&linesail::case::builtin("f111").unwrap()).unwrap();
    let mut g = c.benchmark_group("measured");
    g.bench_function("parse_10000_points", |b| {
        b.iter(|| linesail::measured::from_csv(black_box(&text), "bench.csv").unwrap())
    });
    let data = linesail::measured::from_csv(&text, "bench.csv").unwrap();
    g.bench_function("compare_10000_points_with_f111", |b| {
        b.iter(|| linesail::measured::compare(black_box(&data), &f111.timeline, &f111.case))
    });
    g.bench_function("open_10000_points_from_disk", |b| {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("d.csv");
        std::fs::write(&path, &text).unwrap();
        b.iter(|| {
            let t = std::fs::read_to_string(&path).unwrap();
            linesail::measured::from_csv(&t, "d.csv").unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, open);
criterion_main!(benches);
