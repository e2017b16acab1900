//! Time histories under the view (egui_plot), sharing the timeline's cursor: separation
//! distance and speed, riser tension (raw or through the case's telemetry filter), bow and
//! overshoot. Events are marked, the measured line-stretch and canopy-stretch times are
//! bands (a data file's where one is open, with its measured curves), and a click sets the
//! time. Below them, the tension along the chain at the time
//! shown, with its running envelope and the strength.

use crate::case::Case;
use crate::measured::{Channel, EventName, Measured};
use crate::sim::{EventKind, Sample, Timeline};
use crate::view::paint::FILM_COLOR;
use eframe::egui::{self, Color32, Ui};
use egui_plot::{Legend, Line, MarkerShape, Plot, PlotPoints, Points, Span, VLine};

/// The event bands drawn: the data file's event times where it has any, else the paper's
/// F-111 measurements.
fn bands(data: Option<&Measured>) -> Vec<(f64, f64)> {
    match data {
        Some(d) if !d.events.is_empty() => [EventName::LineStretch, EventName::CanopyStretch]
            .iter()
            .filter_map(|&n| d.event(n).map(|e| (e.t_s, e.band_s)))
            .collect(),
        _ => MEASURED.to_vec(),
    }
}

/// The measured channel a plot draws over the model's.
fn channel_of(plot: &str) -> Option<Channel> {
    match plot {
        "separation" => Some(Channel::Separation),
        "speed" => Some(Channel::SeparationSpeed),
        "riser" | "riser filtered" => Some(Channel::RiserTension),
        _ => None,
    }
}

/// The paper's measured F-111 line stretch and canopy stretch, s, each with its
/// uncertainty, s.
pub const MEASURED: [(f64, f64); 2] = [(0.33, 0.02), (0.41, 0.02)];
// The bands are the paper's F-111 measurements; the vertical lines are this run's events
// (green: line stretch, red: canopy stretch) and the time shown (grey).

type Series = (&'static str, fn(&Sample) -> Option<f64>);

const PLOTS: [(&str, &str, &[Series]); 5] = [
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
        "riser filtered",
        "riser tension, lb",
        &[("riser tension, filtered, lb", |s| {
            s.riser_tension_filtered_lb
        })],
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

/// The label of the riser plot's raw/filtered choice.
pub const FILTERED_LABEL: &str = "filtered";

/// Draws the plots; returns a time the user clicked, s. `filtered` picks the riser plot's
/// reading (the filtered one exists when `case` has a telemetry filter).
pub fn show(
    ui: &mut Ui,
    timeline: &Timeline,
    baseline: Option<&Timeline>,
    t_s: f64,
    case: &Case,
    data: Option<&Measured>,
    filtered: &mut bool,
) -> Option<f64> {
    let mut clicked = None;
    let has_filter = case.loads.filter_hz.is_some();
    ui.horizontal(|ui| {
        ui.label("riser tension:");
        ui.radio_value(filtered, false, "raw");
        ui.add_enabled_ui(has_filter, |ui| {
            ui.radio_value(filtered, true, FILTERED_LABEL)
                .on_disabled_hover_text("set loads.filter_hz (All case fields, loads)");
        });
        if let Some(hz) = case.loads.filter_hz {
            ui.label(format!("(Butterworth, zero phase, {hz} Hz)"));
        }
    });
    let show_filtered = *filtered && has_filter;
    let plots: Vec<_> = PLOTS
        .iter()
        .filter(|p| match p.0 {
            "riser" => !show_filtered,
            "riser filtered" => show_filtered,
            _ => true,
        })
        .collect();
    // The time histories share the height with the chain plot below them.
    let height = ((ui.available_height() - 30.0) / (plots.len() + 1) as f32 - 6.0).max(60.0);
    let group = egui::Id::unique("linesail plots");
    for &&(id, title, series) in &plots {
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
                for (mid, tol) in bands(data) {
                    p.span(
                        Span::new("", (mid - tol)..=(mid + tol))
                            .fill(Color32::from_rgba_unmultiplied(120, 160, 220, 40)),
                    );
                }
                if let Some(h) = data.and_then(|d| d.history(channel_of(id)?)) {
                    // The measured curve: its points joined, each marked.
                    p.line(
                        Line::new("", PlotPoints::from(h.points.clone()))
                            .color(FILM_COLOR)
                            .width(1.0),
                    );
                    p.points(
                        Points::new(format!("measured, {}", h.channel.label()), h.points.clone())
                            .color(FILM_COLOR)
                            .shape(MarkerShape::Cross)
                            .radius(3.0),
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
    chain_plot(ui, timeline, t_s, case, height);
    clicked
}

/// The tension of every segment against its distance from the forebody along the chain,
/// at the sample shown: the tension now, its largest so far over the recorded samples (the
/// summary's envelope takes every step), and the strength.
fn chain_plot(ui: &mut Ui, timeline: &Timeline, t_s: f64, case: &Case, height: f32) {
    let n_l = case.lines.nodes as usize;
    let m = n_l + case.canopy.nodes as usize;
    let s0_l = case.lines.length_ft / case.lines.nodes as f64;
    let s0_c = case.canopy.length_ft / case.canopy.nodes as f64;
    // Segment j's midpoint along the unstretched chain, ft, and its strength, lb.
    let at = |j: usize| {
        if j < n_l {
            (j as f64 + 0.5) * s0_l
        } else {
            case.lines.length_ft + (j - n_l) as f64 * s0_c + 0.5 * s0_c
        }
    };
    let strength = |j: usize| {
        if j < n_l {
            case.lines.rated_strength_lb * f64::from(case.lines.count)
        } else {
            case.canopy.total_strength_lb
        }
    };
    let shown = timeline.index_at(t_s);
    let mut now = Vec::new();
    let mut envelope = vec![0.0f64; m];
    if let Some(i) = shown {
        for s in &timeline.samples[..=i] {
            for (e, &t) in envelope.iter_mut().zip(&s.tensions_lb) {
                *e = e.max(t);
            }
        }
        now = timeline.samples[i]
            .tensions_lb
            .iter()
            .take(m)
            .enumerate()
            .map(|(j, &t)| [at(j), t])
            .collect();
    }
    let reached = now.len();
    let envelope: Vec<[f64; 2]> = (0..reached).map(|j| [at(j), envelope[j]]).collect();
    let strength: Vec<[f64; 2]> = (0..m).map(|j| [at(j), strength(j)]).collect();
    Plot::new("chain")
        .id(plot_id("chain"))
        .height(height)
        .legend(Legend::default().position(egui_plot::Corner::LeftTop))
        .x_axis_label("along the chain from the forebody, ft")
        .y_axis_label("segment tension, lb")
        .allow_scroll(false)
        .show(ui, |p| {
            p.line(
                Line::new("strength", PlotPoints::from(strength))
                    .color(Color32::from_rgb(200, 60, 40)),
            );
            p.line(
                Line::new("largest so far (sampled)", PlotPoints::from(envelope))
                    .color(Color32::from_rgb(200, 100, 20)),
            );
            p.line(
                Line::new("tension now", PlotPoints::from(now))
                    .color(Color32::from_rgb(30, 70, 170))
                    .width(1.5),
            );
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_data_file_s_event_times_replace_the_paper_s_bands_and_its_curves_find_their_plots() {
        assert_eq!(bands(None), MEASURED.to_vec());
        let histories_only =
            crate::measured::from_csv("t_s,separation_ft\n0.1,2\n", "h.csv").unwrap();
        assert_eq!(bands(Some(&histories_only)), MEASURED.to_vec());
        let timed = crate::measured::from_csv(
            "t_s,event,band_s\n0.41,canopy_stretch,0.01\n0.1,line_stretch,0.005\n",
            "e.csv",
        )
        .unwrap();
        assert_eq!(bands(Some(&timed)), vec![(0.1, 0.005), (0.41, 0.01)]);
        // Every time-history plot but the sail plot draws its measured channel.
        for (id, _, _) in PLOTS {
            let want = match id {
                "separation" => Some(Channel::Separation),
                "speed" => Some(Channel::SeparationSpeed),
                "riser" | "riser filtered" => Some(Channel::RiserTension),
                _ => None,
            };
            assert_eq!(channel_of(id), want, "{id}");
        }
        assert!(Channel::ALL
            .iter()
            .all(|c| PLOTS.iter().any(|p| channel_of(p.0) == Some(*c))));
    }
}
