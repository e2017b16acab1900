//! The summary panel: the run's figures, how far each moves at twice the nodes (the
//! resolution check), how far it spreads over reruns that change only the rounding (the
//! rounding floor), and their difference from a pinned baseline.

use crate::sim::Summary;
// The texts are the study's, so that the docs' results quote what the panel shows.
use crate::study::rounding::PROBES;
pub use crate::study::rounding::{probe_sail_text, probe_text, FLAG_CHANGE};
use eframe::egui::{self, Ui};

/// One row: label, unit, reader.
type Row = (&'static str, &'static str, fn(&Summary) -> Option<f64>);

const ROWS: [Row; 11] = [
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
    ("snatch at l.s.", "lb", |s| {
        s.loads.raw.line_stretch_snatch.map(|p| p.lb)
    }),
    ("snatch at c.s.", "lb", |s| {
        s.loads.raw.canopy_stretch_snatch.map(|p| p.lb)
    }),
    ("smallest margin", "-", |s| {
        s.loads.raw.smallest_margin.map(|m| m.margin)
    }),
];

/// The bridle's load, shown for a body bag (`bag.model: body`).
const BRIDLE_ROWS: [Row; 1] = [("peak bridle tension", "lb", |s| {
    s.peak_bridle_tension.map(|p| p.lb)
})];

/// The same loads through the telemetry filter, shown when the case has one.
const FILTERED_ROWS: [Row; 4] = [
    ("peak riser, filtered", "lb", |s| {
        s.loads.filtered.as_ref().map(|f| f.peak_riser.lb)
    }),
    ("snatch at l.s., filtered", "lb", |s| {
        s.loads
            .filtered
            .as_ref()
            .and_then(|f| f.line_stretch_snatch.map(|p| p.lb))
    }),
    ("snatch at c.s., filtered", "lb", |s| {
        s.loads
            .filtered
            .as_ref()
            .and_then(|f| f.canopy_stretch_snatch.map(|p| p.lb))
    }),
    ("smallest margin, filtered", "-", |s| {
        s.loads
            .filtered
            .as_ref()
            .and_then(|f| f.smallest_margin.map(|m| m.margin))
    }),
];

/// Where the smallest margin is, in words.
pub fn margin_text(s: &Summary) -> String {
    let line = |set: &crate::sim::LoadSet, label: &str| {
        set.smallest_margin
            .map(|m| format!("{label}smallest margin {}", m.describe(s.line_nodes)))
    };
    let mut parts: Vec<String> = line(&s.loads.raw, "").into_iter().collect();
    if let Some(f) = &s.loads.filtered {
        parts.extend(line(
            f,
            &format!("filtered at {} Hz: ", s.loads.filter_hz.unwrap_or(0.0)),
        ));
    }
    parts.join("\n")
}

fn fmt(v: Option<f64>, unit: &str) -> String {
    match v {
        None => "-".into(),
        Some(x) if unit == "lb" || unit == "ft/s" => format!("{x:.0}"),
        Some(x) if unit == "s" => format!("{x:.4}"),
        Some(x) => format!("{x:.3}"),
    }
}

/// Colour of a flagged resolution change.
pub const FLAG_COLOR: egui::Color32 = egui::Color32::from_rgb(200, 40, 30);

/// The resolution check's text for one figure: its change from the run's `value` to the
/// check's `refined`, and whether it is flagged (the command line's `run --check` prints
/// the same).
pub fn check_text(value: Option<f64>, refined: Option<f64>) -> (String, bool) {
    crate::study::resolution::Change::of(value, refined).text()
}

/// What the rounding floor's range is not (its label's hover text): the reruns move every
/// body together, and a change of the force arithmetic, which moves each body by its own
/// last bits, can reach branch points they miss (docs/validation/rounding.md).
pub const PROBE_LOWER_BOUND: &str = "A lower bound on the rounding floor: these reruns move \
    every body together. A change of the arithmetic itself can take a sailing run onto \
    another branch (f111_paper's peak riser tension moved 34 % under one, where the reruns \
    show 0), so read a sailing run's peak riser tension to tens of percent.";

fn flagged_text(ui: &mut Ui, (text, flagged): (String, bool)) {
    let text = egui::RichText::new(text).monospace();
    ui.label(if flagged {
        text.color(FLAG_COLOR)
    } else {
        text
    });
}

/// The resolution checks of a run, each `None` while it runs.
#[derive(Debug, Clone, Copy, Default)]
pub struct Checks<'a> {
    /// The same case at twice the nodes, the step following the segments.
    pub nodes: Option<&'a Result<Summary, String>>,
    /// The same case at half the step, the nodes as given.
    pub step: Option<&'a Result<Summary, String>>,
}

/// Draws the summary of `current`, its resolution checks (the change at 2x nodes and at
/// half the step), the rounding probe `probe` (the case's reruns with the step moved by at
/// most 1e-12 of itself: `None` while they run), and `baseline` (its column's name and
/// its summary: a pinned run, or the Compare run) with the difference.
pub fn show(
    ui: &mut Ui,
    current: Option<&Summary>,
    checks: Checks,
    probe: Option<&Result<Vec<Summary>, String>>,
    baseline: Option<(&str, &Summary)>,
) {
    let Some(s) = current else {
        ui.label("running...");
        return;
    };
    checks_status(ui, checks, probe);
    let others = Others {
        baseline,
        refined: checks.nodes.and_then(|c| c.as_ref().ok()),
        halved: checks.step.and_then(|c| c.as_ref().ok()),
        // The run itself first, then its reruns.
        probed: probe
            .and_then(|p| p.as_ref().ok())
            .map(|reruns| std::iter::once(s).chain(reruns).collect()),
    };
    // Inside a horizontal scroll area, so that the checks' columns filling in never widen
    // the panel and move the view beside it.
    egui::ScrollArea::horizontal()
        .id_salt("summary")
        .show(ui, |ui| {
            egui::Grid::new("summary")
                .striped(true)
                // Tighter than egui's default: the five columns fit the pane at 1280 wide.
                .spacing([6.0, 3.0])
                .num_columns(if baseline.is_some() { 7 } else { 5 })
                .show(ui, |ui| grid(ui, s, &others));
        });
    let margin = margin_text(s);
    if !margin.is_empty() {
        ui.label(margin);
    }
    ui.label(format!(
        "snatch loads: the largest riser tension {:.1} ms after each event",
        s.loads.snatch_window_s * 1000.0
    ));
}

/// What the checks and the probe stand at, above the table.
fn checks_status(ui: &mut Ui, checks: Checks, probe: Option<&Result<Vec<Summary>, String>>) {
    for (check, what) in [(checks.nodes, "2x nodes"), (checks.step, "half the step")] {
        match check {
            None => {
                ui.label(format!("resolution check: running the case at {what}..."));
            }
            Some(Err(e)) => {
                ui.colored_label(
                    FLAG_COLOR,
                    format!("resolution check at {what} failed: {e}"),
                );
            }
            Some(Ok(_)) => {}
        }
    }
    if checks.nodes.is_some_and(Result::is_ok) || checks.step.is_some_and(Result::is_ok) {
        ui.label(format!(
            "resolution check: change at 2x nodes (the step following the segments) and at \
             half the step (dt/2, the nodes as given); over {:.0} % in red",
            FLAG_CHANGE * 100.0
        ));
    }
    match probe {
        None => {
            ui.label(format!(
                "rounding floor: rerunning the case {PROBES} times with the step moved by at \
                 most 1e-12 of itself..."
            ));
        }
        Some(Err(e)) => {
            ui.colored_label(FLAG_COLOR, format!("rounding probe failed: {e}"));
        }
        Some(Ok(reruns)) => {
            ui.label(format!(
                "rounding floor: range over the median of the run and {} reruns with the \
                 step moved by at most 1e-12 of itself (line sail: how many sail); over {:.0} \
                 % in red",
                reruns.len(),
                FLAG_CHANGE * 100.0
            ))
            .on_hover_text(PROBE_LOWER_BOUND);
        }
    }
}

/// The runs the table sets beside the current one.
struct Others<'a> {
    /// The other run (Compare's, or the pinned baseline), named.
    baseline: Option<(&'a str, &'a Summary)>,
    /// The 2x-nodes check.
    refined: Option<&'a Summary>,
    /// The half-step check.
    halved: Option<&'a Summary>,
    /// The run and its probe's reruns.
    probed: Option<Vec<&'a Summary>>,
}

/// The table: a header, a row per figure, and the line-sail row.
fn grid(ui: &mut Ui, s: &Summary, o: &Others) {
    // The other run's columns beside the value, where a narrow panel still shows them; the
    // checks after.
    ui.strong("figure");
    ui.strong("value");
    if let Some((name, _)) = o.baseline {
        ui.strong(name);
        ui.strong("change");
    }
    ui.strong("2x nodes");
    ui.strong("dt/2");
    ui.strong("rounding");
    ui.end_row();
    let filtered: &[Row] = if s.loads.filtered.is_some() {
        &FILTERED_ROWS
    } else {
        &[]
    };
    let bridle: &[Row] = if s.peak_bridle_tension.is_some() {
        &BRIDLE_ROWS
    } else {
        &[]
    };
    for &(label, unit, get) in ROWS.iter().chain(bridle).chain(filtered) {
        ui.label(format!("{label}, {unit}"));
        ui.monospace(fmt(get(s), unit));
        if let Some((_, b)) = o.baseline {
            ui.monospace(fmt(get(b), unit));
            let d = get(s).zip(get(b)).map(|(a, b)| a - b);
            ui.monospace(d.map_or("-".into(), |d| format!("{d:+.4}")));
        }
        for check in [o.refined, o.halved] {
            match check {
                Some(r) => flagged_text(ui, check_text(get(s), get(r))),
                None => {
                    ui.label("");
                }
            }
        }
        match &o.probed {
            Some(runs) => {
                let values: Vec<Option<f64>> = runs.iter().map(|r| get(r)).collect();
                flagged_text(ui, probe_text(&values));
            }
            None => {
                ui.label("");
            }
        }
        ui.end_row();
    }
    sail_row(ui, s, o);
}

/// The line-sail row: yes or no, and whether the checks and the reruns agree.
fn sail_row(ui: &mut Ui, s: &Summary, o: &Others) {
    ui.label("line sail");
    ui.monospace(if s.line_sail { "yes" } else { "no" });
    if let Some((_, b)) = o.baseline {
        ui.monospace(if b.line_sail { "yes" } else { "no" });
        ui.label("");
    }
    for check in [o.refined, o.halved] {
        match check {
            Some(r) if r.line_sail != s.line_sail => {
                ui.colored_label(FLAG_COLOR, if r.line_sail { "yes" } else { "no" });
            }
            Some(_) => {
                ui.monospace("same");
            }
            None => {
                ui.label("");
            }
        }
    }
    match &o.probed {
        Some(runs) => {
            let sails: Vec<bool> = runs.iter().map(|r| r.line_sail).collect();
            flagged_text(ui, probe_sail_text(&sails));
        }
        None => {
            ui.label("");
        }
    }
    ui.end_row();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_probe_sail_text_counts_the_runs_that_sail() {
        assert_eq!(
            probe_sail_text(&[true, false, false, true]),
            ("2 of 4".into(), true)
        );
        assert_eq!(probe_sail_text(&[false; 13]), ("0 of 13".into(), false));
        assert_eq!(probe_sail_text(&[true; 3]), ("3 of 3".into(), false));
    }
}
