//! The readable and JSON forms of a run's summary.

use linesail::sim::{End, EventKind, LoadSet, Peak, Summary};
use linesail::Case;
use std::fmt::Write;

pub use linesail::report::RunReport;

/// The resolution check as an aligned table: each figure, its value, and its change at
/// twice the nodes and at half the step, a flagged change marked with `*`.
pub fn resolution_table(rows: &[linesail::study::resolution::Row]) -> String {
    use linesail::study::resolution::Change;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "resolution check: change at 2x nodes (the step following the segments) and at dt/2 \
         (the nodes as given); * past {:.0} %",
        linesail::study::rounding::FLAG_CHANGE * 100.0
    );
    let _ = writeln!(
        o,
        "  {:<40} {:>12} {:>13} {:>13}",
        "figure", "value", "2x nodes", "dt/2"
    );
    for r in rows {
        let cell = |refined: Option<f64>| {
            let (text, flagged) = Change::of(r.value, refined).text();
            format!("{text}{}", if flagged { " *" } else { "  " })
        };
        let _ = writeln!(
            o,
            "  {:<40} {:>12} {:>13} {:>13}",
            format!(
                "{} ({})",
                linesail::study::Figure::by_key(r.figure).map_or(r.figure, |f| f.label),
                r.unit
            ),
            super::study::fmt(r.value),
            cell(r.nodes),
            cell(r.step)
        );
    }
    o
}

/// The comparison with measured data as an aligned table.
pub fn comparison_table(c: &linesail::measured::Comparison) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "against {}", c.data);
    for (k, v) in c.rows() {
        let _ = writeln!(o, "  {k:<26} {v}");
    }
    o
}

fn opt(v: Option<f64>, digits: usize, unit: &str) -> String {
    v.map_or_else(
        || "not reached".to_string(),
        |x| format!("{x:.digits$} {unit}"),
    )
}

fn fmt_ms(s: f64) -> String {
    format!("{:.1}", s * 1000.0)
}

/// The summary as an aligned table.
pub fn summary_table(title: &str, case: &Case, s: &Summary) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "{title}");
    let _ = writeln!(
        o,
        "  {} line + {} canopy nodes, dt {:.3e} s (courant {:.3}), {} steps, {:?} integration, {} node load",
        s.line_nodes,
        s.canopy_nodes,
        s.dt_s,
        s.courant,
        s.steps,
        case.solver.integrator,
        case.aero.node_load.name()
    );
    event_rows(&mut o, s);
    shape_rows(&mut o, s);
    load_rows(&mut o, s);
    if s.end == End::TEnd {
        let _ = writeln!(
            o,
            "  the run reached t_end = {} s before canopy stretch",
            case.solver.t_end_s
        );
    }
    o
}

/// One row of the table: its name, aligned, and its value.
fn row(o: &mut String, k: &str, v: String) {
    let _ = writeln!(o, "  {k:<26} {v}");
}

/// The events' rows: line stretch, the lines taut, canopy stretch, and the peak tensions.
fn event_rows(o: &mut String, s: &Summary) {
    row(
        o,
        "line stretch",
        format!(
            "{}{}",
            opt(s.line_stretch_s, 4, "s"),
            s.bag_speed_at_line_stretch_ft_s
                .map_or(String::new(), |v| format!(
                    "   bag {v:.1} ft/s from forebody"
                ))
        ),
    );
    row(o, "lines taut (canopy out)", opt(s.lines_taut_s, 4, "s"));
    row(
        o,
        "canopy stretch",
        format!(
            "{}{}",
            opt(s.canopy_stretch_s, 4, "s"),
            s.bag_speed_at_canopy_stretch_ft_s
                .map_or(String::new(), |v| format!(
                    "   bag {v:.1} ft/s from forebody"
                ))
        ),
    );
    row(o, "canopy phase", opt(s.canopy_phase_s, 4, "s"));
    row(
        o,
        "peak riser tension",
        format!(
            "{:.0} lb at {:.4} s",
            s.peak_riser_tension_lb, s.peak_riser_tension_t_s
        ),
    );
    if let Some(p) = &s.peak_bridle_tension {
        row(
            o,
            "peak bridle tension",
            format!("{:.0} lb at {:.4} s", p.lb, p.t_s),
        );
    }
}

/// The shape rows: the bow, the overshoot and line sail, the lines' shape, the tie breaks.
fn shape_rows(o: &mut String, s: &Summary) {
    let at = |t: Option<f64>| t.map_or(String::new(), |t| format!(" at {t:.4} s"));
    row(
        o,
        "max bow (before l.s.)",
        s.max_bow.map_or("none".into(), |b| {
            format!("{b:.3} s_L{}", at(s.max_bow_t_s))
        }),
    );
    row(
        o,
        "max overshoot",
        s.max_overshoot_ft.map_or("none".into(), |b| {
            format!(
                "{b:.2} ft{}   {}",
                at(s.max_overshoot_t_s),
                if s.line_sail {
                    format!(
                        "LINE SAIL: past the bag by more than {:.2} ft",
                        s.line_sail_threshold_ft
                    )
                } else {
                    format!(
                        "no line sail (threshold {:.2} ft)",
                        s.line_sail_threshold_ft
                    )
                }
            )
        }),
    );
    row(
        o,
        "lines at line stretch",
        s.shape_at_line_stretch.map_or("-".into(), |x| {
            format!(
                "tortuosity {:.3}, zigzag rms {:.1} deg (largest {:.1} deg; odd-even part {:.1} deg), {:.0} % of segments slack",
                x.tortuosity,
                x.zigzag_rms_deg,
                x.zigzag_max_deg,
                x.odd_even_rms_deg,
                x.slack_fraction * 100.0
            )
        }),
    );
    row(o, "tie breaks", s.tie_breaks.to_string());
}

/// The loads' rows, raw and filtered.
fn load_rows(o: &mut String, s: &Summary) {
    let l = &s.loads;
    let _ = writeln!(
        o,
        "  loads ({} ms snatch windows{}):",
        fmt_ms(l.snatch_window_s),
        l.filter_hz
            .map_or(String::new(), |hz| format!(", filtered at {hz} Hz"))
    );
    let sets: Vec<(&str, &LoadSet)> = std::iter::once(("raw", &l.raw))
        .chain(l.filtered.as_ref().map(|f| ("filtered", f)))
        .collect();
    for (label, set) in sets {
        let peak = |p: Option<Peak>| {
            p.map_or("not reached".into(), |p| {
                format!("{:.0} lb at {:.4} s", p.lb, p.t_s)
            })
        };
        row(
            o,
            &format!("{label}: peak riser"),
            peak(Some(set.peak_riser)),
        );
        row(
            o,
            &format!("{label}: snatch at l.s."),
            peak(set.line_stretch_snatch),
        );
        row(
            o,
            &format!("{label}: snatch at c.s."),
            peak(set.canopy_stretch_snatch),
        );
        row(
            o,
            &format!("{label}: smallest margin"),
            set.smallest_margin
                .map_or("-".into(), |m| m.describe(s.line_nodes)),
        );
    }
}

/// The events as lines, for `--events`.
pub fn events_table(s: &Summary) -> String {
    let mut o = String::from("  t_s        event           node   tension_lb\n");
    for e in &s.events {
        let kind = match e.kind {
            EventKind::Deploy => "deploy".to_string(),
            EventKind::TieBreak { tie_lb } => format!("tie break {tie_lb:.0}"),
            EventKind::LineStretch => "LINE STRETCH".into(),
            EventKind::CanopyStretch => "CANOPY STRETCH".into(),
        };
        let _ = writeln!(
            o,
            "  {:<10.5} {kind:<15} {:>4}   {:.1}",
            e.t_s, e.node, e.tension_lb
        );
    }
    o
}
