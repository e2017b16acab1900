//! The sizing chart: each envelope point's limiting value of the design input along the
//! first envelope axis, one line per value of the other axes, each point coloured by the
//! requirement that binds there, the governing point ringed and a point whose runs were not
//! monotone along the design input marked.

use crate::study::size::Sizing;
use eframe::egui::{self, Color32};
use egui_plot::{Legend, Line, MarkerShape, Plot, PlotPoints, Points};

/// Colours of the binding requirements, in the order of `--require`; the last is for a
/// point where none binds.
const BINDS: [Color32; 5] = [
    Color32::from_rgb(200, 40, 40),
    Color32::from_rgb(30, 100, 200),
    Color32::from_rgb(220, 140, 0),
    Color32::from_rgb(120, 60, 170),
    Color32::from_rgb(120, 120, 120),
];

/// The chart's title: the case, the design input and the answer.
pub fn title(case: &str, sizing: &Sizing) -> String {
    let s = &sizing.spec;
    // To a tenth of the tolerance, as the table prints it.
    let d = crate::study::decimals_for(s.design.tolerance() / 10.0);
    let answer = sizing.answer().map_or("no answer".into(), |a| {
        format!("answer {:.d$} (ringed)", a.value)
    });
    format!(
        "{case}: the {} {} meeting {}; {answer}; {} runs (the map: {})",
        match s.design.better {
            crate::study::size::Better::Smallest => "smallest",
            crate::study::size::Better::Largest => "largest",
        },
        s.design.path,
        s.require
            .iter()
            .map(|r| r.text())
            .collect::<Vec<_>>()
            .join(", "),
        sizing.runs(),
        s.map_runs()
    )
}

/// Draws the chart, `id` keeping its plot apart from others on the same page.
pub fn show(ui: &mut egui::Ui, id: &str, title: &str, sizing: &Sizing) {
    let s = &sizing.spec;
    ui.strong(title);
    Plot::new(("linesail size", id))
        .legend(Legend::default().position(egui_plot::Corner::LeftTop))
        .x_axis_label(
            s.over
                .first()
                .map_or("the case's conditions".to_string(), |a| a.path.clone()),
        )
        .y_axis_label(s.design.path.clone())
        .include_y(s.design.lo)
        .include_y(s.design.hi)
        .allow_scroll(false)
        .show(ui, |p| {
            limit_lines(p, sizing);
            marks(p, sizing);
        });
}

/// The first of a point's conditions: the chart's horizontal axis.
fn x_of(at: &[f64]) -> f64 {
    at.first().copied().unwrap_or(0.0)
}

/// The limiting value along the first condition, a line per value of the others.
fn limit_lines(p: &mut egui_plot::PlotUi<'_>, sizing: &Sizing) {
    let s = &sizing.spec;
    let line_len = s.line_len();
    for (l, line) in sizing.points.chunks(line_len).enumerate() {
        let pts: Vec<[f64; 2]> = line
            .iter()
            .filter_map(|a| a.value.map(|v| [x_of(&a.at), v]))
            .collect();
        let name = if s.over.len() > 1 {
            s.over[1..]
                .iter()
                .zip(&line[0].at[1..])
                .map(|(a, v)| format!("{} = {v}", a.path))
                .collect::<Vec<_>>()
                .join(", ")
        } else {
            "limiting value".to_string()
        };
        let shade = 90 + (l * 40 % 120) as u8;
        p.line(
            Line::new(name, PlotPoints::from(pts))
                .color(Color32::from_gray(shade))
                .width(1.5),
        );
    }
}

/// The points' marks: which requirement binds, where none does, where the verdicts were not
/// monotone, and the governing point.
fn marks(p: &mut egui_plot::PlotUi<'_>, sizing: &Sizing) {
    let s = &sizing.spec;
    let answer = sizing.answer();
    // One legend entry per requirement that binds somewhere.
    for (k, req) in s.require.iter().enumerate() {
        let text = req.text();
        let pts: Vec<[f64; 2]> = sizing
            .points
            .iter()
            .filter(|a| a.binding.first() == Some(&text))
            .filter_map(|a| a.value.map(|v| [x_of(&a.at), v]))
            .collect();
        if !pts.is_empty() {
            p.points(
                Points::new(format!("binds: {text}"), PlotPoints::from(pts))
                    .color(BINDS[k.min(BINDS.len() - 2)])
                    .radius(5.0)
                    .shape(MarkerShape::Circle)
                    .filled(true),
            );
        }
    }
    let free: Vec<[f64; 2]> = sizing
        .points
        .iter()
        .filter(|a| a.binding.is_empty())
        .filter_map(|a| a.value.map(|v| [x_of(&a.at), v]))
        .collect();
    if !free.is_empty() {
        p.points(
            Points::new("none binds (the better end)", PlotPoints::from(free))
                .color(BINDS[BINDS.len() - 1])
                .radius(5.0)
                .shape(MarkerShape::Circle)
                .filled(true),
        );
    }
    let ragged: Vec<[f64; 2]> = sizing
        .points
        .iter()
        .filter(|a| !a.monotone)
        .filter_map(|a| a.value.map(|v| [x_of(&a.at), v]))
        .collect();
    if !ragged.is_empty() {
        p.points(
            Points::new("not monotone (see the notes)", PlotPoints::from(ragged))
                .color(Color32::from_rgb(230, 120, 0))
                .radius(9.0)
                .shape(MarkerShape::Diamond)
                .filled(false),
        );
    }
    let d = crate::study::decimals_for(s.design.tolerance() / 10.0);
    if let Some(a) = &answer {
        p.points(
            Points::new(
                format!("governing point: {:.d$}", a.value),
                PlotPoints::from(vec![[x_of(&a.at), a.value]]),
            )
            .color(Color32::BLACK)
            .radius(11.0)
            .shape(MarkerShape::Circle)
            .filled(false),
        );
    }
}
