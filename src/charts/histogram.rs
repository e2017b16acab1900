//! Histograms of a Monte Carlo study: one panel per described figure, with its mean and its
//! 5 and 95 % percentiles marked, and the probability of line sail with its interval.

use crate::study::montecarlo::{McSummary, Sample, DESCRIBED};
use crate::study::Figure;
use eframe::egui::{Color32, Ui};
use egui_plot::{Bar, BarChart, Legend, Plot, VLine};

/// Panels per row.
const COLUMNS: usize = 3;

/// Bins of a histogram of `n` values: the square root of n, from 8 to 40.
pub fn bins(n: usize) -> usize {
    ((n as f64).sqrt().round() as usize).clamp(8, 40)
}

/// Counts of `values` in `bins` equal bins over lo..=hi (the last bin closed).
pub fn counts(values: &[f64], lo: f64, hi: f64, bins: usize) -> Vec<usize> {
    let mut out = vec![0; bins];
    let w = (hi - lo) / bins as f64;
    for &v in values {
        let k = if w > 0.0 {
            (((v - lo) / w).floor() as usize).min(bins - 1)
        } else {
            0
        };
        out[k] += 1;
    }
    out
}

/// Draws the histograms of `samples` filling `ui`.
pub fn show(ui: &mut Ui, title: &str, samples: &[Sample], summary: &McSummary) {
    ui.heading(title);
    let p = summary.line_sail;
    ui.label(format!(
        "{} samples ({} failed). Line sail in {} of {}: P = {:.3} (95 % Wilson interval {:.3} to {:.3}). \
         Dashed red: mean; green: 5 and 95 % percentiles.",
        summary.samples, summary.failed, p.k, p.n, p.p, p.lo, p.hi
    ));
    let rows = DESCRIBED.len().div_ceil(COLUMNS);
    let spacing = ui.spacing().item_spacing;
    let width = (ui.available_width() - spacing.x * (COLUMNS as f32 - 1.0)) / COLUMNS as f32;
    let label_h = ui.text_style_height(&eframe::egui::TextStyle::Body) + spacing.y;
    let height = (ui.available_height() - spacing.y * (rows as f32 - 1.0)) / rows as f32 - label_h;
    for row in DESCRIBED.chunks(COLUMNS) {
        ui.horizontal(|ui| {
            for key in row {
                ui.vertical(|ui| {
                    ui.set_width(width);
                    panel(ui, key, samples, summary, width, height);
                });
            }
        });
    }
}

fn panel(ui: &mut Ui, key: &str, samples: &[Sample], summary: &McSummary, width: f32, height: f32) {
    let unit = Figure::by_key(key).map_or("", |f| f.unit);
    let vals: Vec<f64> = samples.iter().filter_map(|s| s.item.figure(key)).collect();
    let d = summary
        .figures
        .iter()
        .find(|(k, _)| k == key)
        .and_then(|(_, d)| *d);
    match d {
        Some(d) => ui.strong(format!(
            "{key} ({unit}): mean {}, sd {}, 5/50/95 % {} / {} / {}",
            sig(d.mean),
            sig(d.sd),
            sig(d.p5),
            sig(d.p50),
            sig(d.p95)
        )),
        None => ui.strong(format!("{key} ({unit}): no sample reached it")),
    };
    let (lo, hi) = vals
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let n_bins = bins(vals.len());
    let bars: Vec<Bar> = if vals.is_empty() {
        Vec::new()
    } else {
        let w = if hi > lo {
            (hi - lo) / n_bins as f64
        } else {
            1.0
        };
        counts(&vals, lo, hi, n_bins)
            .iter()
            .enumerate()
            .map(|(k, &c)| Bar::new(lo + w * (k as f64 + 0.5), c as f64).width(w))
            .collect()
    };
    Plot::new(("linesail histogram", key))
        .width(width)
        .height(height)
        .legend(Legend::default())
        .x_axis_label(format!("{key}, {unit}"))
        .y_axis_label("samples")
        .allow_scroll(false)
        .show(ui, |p| {
            p.bar_chart(BarChart::new("", bars).color(Color32::from_rgb(30, 70, 170)));
            if let Some(d) = d {
                p.vline(
                    VLine::new("", d.mean)
                        .color(Color32::from_rgb(200, 60, 20))
                        .style(egui_plot::LineStyle::dashed_loose()),
                );
                for q in [d.p5, d.p95] {
                    p.vline(
                        VLine::new("", q)
                            .color(Color32::from_rgb(40, 140, 60))
                            .width(2.0),
                    );
                }
            }
        });
}

/// Four significant digits.
fn sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_by_hand() {
        assert_eq!(counts(&[0.0, 0.1, 0.5, 0.99, 1.0], 0.0, 1.0, 2), [2, 3]);
        assert_eq!(bins(1000), 32);
        assert_eq!(bins(4), 8);
    }
}
