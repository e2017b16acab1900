//! Time histories under the view (egui_plot), sharing the timeline's cursor: separation
//! distance and speed, riser tension, bow and overshoot. Events are marked, the measured
//! line-stretch and canopy-stretch times are bands, and a click sets the time.

use crate::sim::{EventKind, Sample, Timeline};
use eframe::egui::{self, Color32, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints, Span, VLine};

/// The paper's measured F-111 line stretch and canopy stretch, s, each with its
/// uncertainty, s.
pub const MEASURED: [(f64, f64); 2] = [(0.33, 0.02), (0.41, 0.02)];
// The bands are the paper's F-111 measurements; the vertical lines are this run's events
// (green: line stretch, red: canopy stretch) and the time shown (grey).

type Series = (&'static str, fn(&Sample) -> Option<f64>);

const PLOTS: [(&str, &str, &[Series]); 4] = [
    (
        "separation",
        "separation distance, ft",
        &[("separation, ft", |s| Some(s.separation_ft))],
    ),
    (
        "speed",
        "separation speed, ft/s",
        &[("separation speed, ft/s", |s| Some(s.separation_speed_ft_s))],
    ),
    (
        "riser",
        "riser tension, lb",
        &[("riser tension, lb", |s| Some(s.riser_tension_lb()))],
    ),
    (
        "sail",
        "bow (fraction of s_L) and overshoot, ft",
        &[
            ("bow, s_L", |s| s.bow),
            ("overshoot, ft", |s| s.overshoot_ft),
        ],
    ),
];

/// The id of the plot named `name` ("separation", "speed", "riser", "sail"): where egui_plot
/// keeps its memory, its bounds and its screen frame among them.
pub fn plot_id(name: &str) -> egui::Id {
    egui::Id::unique(("linesail plot", name))
}

fn points(tl: &Timeline, get: fn(&Sample) -> Option<f64>) -> Vec<[f64; 2]> {
    tl.samples
        .iter()
        .filter_map(|s| get(s).map(|v| [s.t_s, v]))
        .collect()
}

/// Draws the plots; returns a time the user clicked, s.
pub fn show(
    ui: &mut Ui,
    timeline: &Timeline,
    baseline: Option<&Timeline>,
    t_s: f64,
) -> Option<f64> {
    let mut clicked = None;
    let height = ((ui.available_height() - 8.0) / PLOTS.len() as f32 - 6.0).max(60.0);
    let group = egui::Id::unique("linesail plots");
    for (id, title, series) in PLOTS {
        let r = Plot::new(id)
            .id(plot_id(id))
            .height(height)
            .legend(Legend::default().position(egui_plot::Corner::LeftTop))
            .link_cursor(group, [true, false])
            .link_axis(group, [true, false])
            .x_axis_label("t, s")
            .y_axis_label(title)
            .allow_scroll(false)
            .show(ui, |p| {
                for (mid, tol) in MEASURED {
                    p.span(
                        Span::new("", (mid - tol)..=(mid + tol))
                            .fill(Color32::from_rgba_unmultiplied(120, 160, 220, 40)),
                    );
                }
                for e in &timeline.events {
                    let (name, color) = match e.kind {
                        EventKind::LineStretch => ("", Color32::from_rgb(40, 160, 60)),
                        EventKind::CanopyStretch => ("", Color32::from_rgb(200, 60, 40)),
                        _ => continue,
                    };
                    p.vline(VLine::new(name, e.t_s).color(color));
                }
                for (k, (name, get)) in series.iter().enumerate() {
                    if let Some(b) = baseline {
                        p.line(
                            Line::new(
                                format!("baseline {name}"),
                                PlotPoints::from(points(b, *get)),
                            )
                            .color(Color32::from_gray(150)),
                        );
                    }
                    let color = [
                        Color32::from_rgb(30, 70, 170),
                        Color32::from_rgb(200, 100, 20),
                    ][k % 2];
                    p.line(
                        Line::new(*name, PlotPoints::from(points(timeline, *get)))
                            .color(color)
                            .width(1.5),
                    );
                }
                p.vline(VLine::new("", t_s).color(Color32::from_gray(160)));
                p.pointer_coordinate()
            });
        if r.response.clicked() {
            if let Some(c) = r.inner {
                clicked = Some(c.x);
            }
        }
    }
    clicked
}
