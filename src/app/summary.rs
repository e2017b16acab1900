//! The summary panel: the run's figures, and their difference from a pinned baseline.

use crate::sim::Summary;
use eframe::egui::{self, Ui};

/// One row: label, unit, reader.
type Row = (&'static str, &'static str, fn(&Summary) -> Option<f64>);

const ROWS: [Row; 8] = [
    ("line stretch", "s", |s| s.line_stretch_s),
    ("lines taut", "s", |s| s.lines_taut_s),
    ("canopy stretch", "s", |s| s.canopy_stretch_s),
    ("canopy phase", "s", |s| s.canopy_phase_s),
    ("peak riser tension", "lb", |s| {
        Some(s.peak_riser_tension_lb)
    }),
    ("max bow", "s_L", |s| s.max_bow),
    ("max overshoot", "ft", |s| s.max_overshoot_ft),
    ("bag speed at l.s.", "ft/s", |s| {
        s.bag_speed_at_line_stretch_ft_s
    }),
];

fn fmt(v: Option<f64>, unit: &str) -> String {
    match v {
        None => "-".into(),
        Some(x) if unit == "lb" || unit == "ft/s" => format!("{x:.0}"),
        Some(x) if unit == "s" => format!("{x:.4}"),
        Some(x) => format!("{x:.3}"),
    }
}

/// Draws the summary of `current` (and of `baseline` with the difference, if pinned).
pub fn show(ui: &mut Ui, current: Option<&Summary>, baseline: Option<&Summary>) {
    let Some(s) = current else {
        ui.label("running...");
        return;
    };
    egui::Grid::new("summary")
        .striped(true)
        .num_columns(if baseline.is_some() { 4 } else { 2 })
        .show(ui, |ui| {
            ui.strong("figure");
            ui.strong("value");
            if baseline.is_some() {
                ui.strong("baseline");
                ui.strong("change");
            }
            ui.end_row();
            for (label, unit, get) in ROWS {
                ui.label(format!("{label}, {unit}"));
                ui.monospace(fmt(get(s), unit));
                if let Some(b) = baseline {
                    ui.monospace(fmt(get(b), unit));
                    let d = get(s).zip(get(b)).map(|(a, b)| a - b);
                    ui.monospace(d.map_or("-".into(), |d| format!("{d:+.4}")));
                }
                ui.end_row();
            }
            ui.label("line sail");
            ui.monospace(if s.line_sail { "yes" } else { "no" });
            if let Some(b) = baseline {
                ui.monospace(if b.line_sail { "yes" } else { "no" });
                ui.label("");
            }
            ui.end_row();
        });
}
