//! Time histories under the view (egui_plot), sharing the timeline's cursor: separation
//! distance and speed, riser tension (raw or through the case's telemetry filter), bow and
//! overshoot. Events are marked, the measured line-stretch and canopy-stretch times are
//! bands (a data file's where one is open, with its measured curves), and a click sets the
//! time. Below them, the tension along the chain at the time
//! shown, with its running envelope and the strength.

use super::time_control::TimeCommand;
use super::Action;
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
/// A curve's (t, value) points.
type Curve = Vec<[f64; 2]>;

const PLOTS: [(&str, &str, &[Series]); 5] = [
    (
        "separation",
        "distance, ft",
        &[("separation, ft", |s| Some(s.separation_ft))],
    ),
    (
        "speed",
        "speed, ft/s",
        &[("separation speed, ft/s", |s| Some(s.separation_speed_ft_s))],
    ),
    (
        "riser",
        "riser, lb",
        &[("riser tension, lb", |s| Some(s.riser_tension_lb()))],
    ),
    (
        "riser filtered",
        "riser, lb",
        &[("riser tension, filtered, lb", |s| {
            s.riser_tension_filtered_lb
        })],
    ),
    (
        "sail",
        "bow, overshoot",
        &[
            ("bow, s_L", |s| s.bow),
            ("overshoot, ft", |s| s.overshoot_ft),
        ],
    ),
];

/// Every plot's name and y-axis label, the chain plot's and the pinned body's last: a label
/// must fit along its plot's height (the app's tests check it at two window sizes).
pub fn y_labels() -> Vec<(&'static str, &'static str)> {
    let mut v: Vec<_> = PLOTS.iter().map(|p| (p.0, p.1)).collect();
    v.push((CHAIN, CHAIN_LABEL));
    v.push((PINNED, PINNED));
    v
}

/// The chain plot's name and y-axis label.
const CHAIN: &str = "chain";
const CHAIN_LABEL: &str = "tension, lb";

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

/// The least height of a plot, points, its time axis (about 34) included: a y label of 15
/// characters (about 95 points) fits along the rest.
pub const MIN_PLOT_PT: f32 = 135.0;

/// A time plot: on the shared time axis and cursor of `group`, fitting `span` (s) in time,
/// `height` points tall with its legend at the top left; scrolling is the page's.
fn time_plot<'a>(
    id: &'a str,
    y_label: &'a str,
    height: f32,
    group: egui::Id,
    span: (f64, f64),
) -> Plot<'a> {
    Plot::new(id)
        .id(plot_id(id))
        .height(height)
        .legend(Legend::default().position(egui_plot::Corner::LeftTop))
        .link_cursor(group, [true, false])
        .link_axis(group, [true, false])
        .x_axis_label("t, s")
        .y_axis_label(y_label)
        .include_x(span.0)
        .include_x(span.1)
        .allow_scroll(false)
}

/// Height of one legend row, points (egui_plot's Body text and its spacing), and the
/// legend's frame around its rows.
const LEGEND_ROW_PT: f32 = 19.0;
const LEGEND_PAD_PT: f32 = 14.0;
/// The height of a plot's time axis under its frame, points.
const TIME_AXIS_PT: f32 = 34.0;

/// `plot` with room above the largest of `values` for its legend of `entries` rows in the
/// top left, so that the legend never covers the data: the top of the y range is raised
/// by the legend's share of the frame's height.
fn with_legend_room<'a>(
    plot: Plot<'a>,
    values: impl Iterator<Item = f64>,
    entries: usize,
    height: f32,
) -> Plot<'a> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    // A flat curve (the bow of a straight deployment) keeps egui_plot's own range.
    if !(lo.is_finite() && hi.is_finite()) || entries == 0 || hi - lo <= 1e-9 * hi.abs().max(1.0) {
        return plot;
    }
    let frame = f64::from((height - TIME_AXIS_PT).max(1.0));
    let legend = f64::from(entries as f32 * LEGEND_ROW_PT + LEGEND_PAD_PT);
    let f = (legend / frame).min(0.8);
    // egui_plot adds a margin of 5 % of the range on each side; the legend must clear it.
    let range = hi - lo;
    let top = hi + range * (f / (1.0 - f)) * 1.15 + 0.05 * range;
    plot.include_y(top)
}

/// The time under a click in a time plot, s.
fn clicked_time(r: &egui_plot::PlotResponse<Option<egui_plot::PlotPoint>>) -> Option<f64> {
    r.response
        .clicked()
        .then_some(r.inner)
        .flatten()
        .map(|c| c.x)
}

/// The id of the plot of the body pinned in the view.
pub const PINNED: &str = "pinned";

/// The other run a plot draws under the live one.
pub struct Other<'a> {
    /// Its name in the legends ("baseline", or the compared case's).
    pub label: &'a str,
    /// Its history.
    pub timeline: &'a Timeline,
    /// Its colour.
    pub colour: Color32,
}

/// The pinned baseline's colour in the plots.
pub const BASELINE_COLOUR: Color32 = Color32::from_gray(150);
/// The compared run's colour in the plots.
pub const COMPARE_COLOUR: Color32 = Color32::from_rgb(230, 120, 20);

/// What the plots draw.
pub struct Histories<'a> {
    /// The live run so far.
    pub timeline: &'a Timeline,
    /// The other run, drawn under the live one: a pinned baseline (grey) or the Compare
    /// run (orange), with its name.
    pub other: Option<Other<'a>>,
    /// The time shown, s (the cursor).
    pub t_s: f64,
    /// The live case (its telemetry filter, its strengths).
    pub case: &'a Case,
    /// Measured data drawn over the model.
    pub data: Option<&'a Measured>,
    /// The history of the body pinned in the view: its name with unit, and its points.
    pub pinned: Option<&'a (String, Vec<[f64; 2]>)>,
}

/// Draws the plots; a click asks to move the time to where it fell. `filtered` picks the riser plot's
/// reading (the filtered one exists when the case has a telemetry filter). Every time plot,
/// the pinned body's among them, shares one time axis and cursor.
pub fn show(ui: &mut Ui, h: Histories<'_>, filtered: &mut bool) -> Option<Action> {
    let mut clicked = None;
    let show_filtered = filter_switch(ui, h.case, filtered);
    let plots: Vec<_> = PLOTS
        .iter()
        .filter(|p| match p.0 {
            "riser" => !show_filtered,
            "riser filtered" => show_filtered,
            _ => true,
        })
        .collect();
    // The time histories share the height with the chain plot below them, each at least
    // MIN_PLOT_PT tall (its label fits along it); below that the column scrolls.
    let rows = plots.len() + 1 + usize::from(h.pinned.is_some());
    let frame = Frame {
        height: ((ui.available_height() - 30.0) / rows as f32 - 6.0).max(MIN_PLOT_PT),
        group: egui::Id::unique("linesail plots"),
        // Every time plot fits the whole run in time, whatever its own data covers (the
        // bow starts with the second line node), so that their linked axes start alike.
        span: (
            h.timeline.samples.first().map_or(0.0, |s| s.t_s),
            h.timeline.samples.last().map_or(0.0, |s| s.t_s),
        ),
    };
    egui::ScrollArea::vertical().show(ui, |ui| {
        for &&(id, title, series) in &plots {
            clicked = clicked.or(history_plot(ui, &h, &frame, (id, title, series)));
        }
        if let Some((name, points)) = h.pinned {
            let plot = time_plot(PINNED, PINNED, frame.height, frame.group, frame.span);
            let values = points.iter().map(|p| p[1]);
            let r = with_legend_room(plot, values, 1, frame.height).show(ui, |p| {
                p.line(
                    Line::new(name.as_str(), PlotPoints::from(points.clone()))
                        .color(Color32::from_rgb(150, 40, 160))
                        .width(1.5),
                );
                p.vline(VLine::new("", h.t_s).color(Color32::from_gray(160)));
                p.pointer_coordinate()
            });
            clicked = clicked.or(clicked_time(&r));
        }
        chain_plot(ui, h.timeline, h.t_s, h.case, frame.height);
    });
    clicked.map(|t| Action::Time(TimeCommand::SetTime(t)))
}

/// The riser plot's reading, raw or through the case's telemetry filter; whether the
/// filtered one is shown.
fn filter_switch(ui: &mut Ui, case: &Case, filtered: &mut bool) -> bool {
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
    *filtered && has_filter
}

/// What the time plots share: each one's height, points; the group linking their axes;
/// the time span they all show, s.
struct Frame {
    height: f32,
    group: egui::Id,
    span: (f64, f64),
}

/// One time plot of `PLOTS`: the live run's series, the other run's under them, the
/// measured curve and bands, the events and the cursor; the time a click fell at, s.
fn history_plot(
    ui: &mut Ui,
    h: &Histories<'_>,
    frame: &Frame,
    (id, title, series): (&str, &str, &[Series]),
) -> Option<f64> {
    let measured = h.data.and_then(|d| d.history(channel_of(id)?));
    // Each series' points, the live run's and the other run's, read once: for the legend's
    // headroom above them and for drawing.
    let drawn: Vec<(Curve, Option<Curve>)> = series
        .iter()
        .map(|(_, get)| {
            let theirs = h.other.as_ref().map(|o| points(o.timeline, *get));
            (points(h.timeline, *get), theirs)
        })
        .collect();
    let values = drawn
        .iter()
        .flat_map(|(mine, theirs)| mine.iter().chain(theirs.iter().flatten()))
        .chain(measured.iter().flat_map(|m| m.points.iter()))
        .map(|p| p[1]);
    let entries =
        series.len() * (1 + usize::from(h.other.is_some())) + usize::from(measured.is_some());
    let plot = time_plot(id, title, frame.height, frame.group, frame.span);
    let r = with_legend_room(plot, values, entries, frame.height).show(ui, |p| {
        for (mid, tol) in bands(h.data) {
            p.span(
                Span::new("", (mid - tol)..=(mid + tol))
                    .fill(Color32::from_rgba_unmultiplied(120, 160, 220, 40)),
            );
        }
        if let Some(m) = measured {
            // The measured curve: its points joined, each marked.
            p.line(
                Line::new("", PlotPoints::from(m.points.clone()))
                    .color(FILM_COLOR)
                    .width(1.0),
            );
            p.points(
                Points::new(format!("measured, {}", m.channel.label()), m.points.clone())
                    .color(FILM_COLOR)
                    .shape(MarkerShape::Cross)
                    .radius(3.0),
            );
        }
        for e in &h.timeline.events {
            let (name, color) = match e.kind {
                EventKind::LineStretch => ("", Color32::from_rgb(40, 160, 60)),
                EventKind::CanopyStretch => ("", Color32::from_rgb(200, 60, 40)),
                _ => continue,
            };
            p.vline(VLine::new(name, e.t_s).color(color));
        }
        for (k, ((name, _), (mine, theirs))) in series.iter().zip(drawn).enumerate() {
            if let (Some(o), Some(theirs)) = (&h.other, theirs) {
                p.line(
                    Line::new(format!("{} {name}", o.label), PlotPoints::from(theirs))
                        .color(o.colour),
                );
            }
            let color = [
                Color32::from_rgb(30, 70, 170),
                Color32::from_rgb(200, 100, 20),
            ][k % 2];
            p.line(
                Line::new(*name, PlotPoints::from(mine))
                    .color(color)
                    .width(1.5),
            );
        }
        p.vline(VLine::new("", h.t_s).color(Color32::from_gray(160)));
        p.pointer_coordinate()
    });
    clicked_time(&r)
}

/// The least spacing of a plot's grid lines, points (egui_plot's default).
const GRID_MIN_PT: f32 = 8.0;

/// Grid steps whose middle one is labelled at least every 70 points, the spacing egui_plot
/// wants between the labels of an x axis (60 to 80 points): its own decades would label a
/// 100 ft chain on a pane 300 points wide at 0 alone.
fn labelled_steps(input: egui_plot::GridInput) -> [f64; 3] {
    let per_pt = input.base_step_size / f64::from(GRID_MIN_PT);
    let span = (input.bounds.1 - input.bounds.0).abs();
    let step = crate::view::axes::tick_step(span, span / per_pt.max(1e-300), 70.0);
    [step / 5.0, step, step * 10.0]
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
    let values: Vec<f64> = strength
        .iter()
        .chain(&envelope)
        .chain(&now)
        .map(|p| p[1])
        .collect();
    // The key on a row above the plot, not a legend inside it: three rows of legend would
    // take most of a short plot's height and squeeze its data (and its ticks) to a line.
    let curves = [
        ("strength", Color32::from_rgb(200, 60, 40)),
        ("largest so far (sampled)", Color32::from_rgb(200, 100, 20)),
        ("tension now", Color32::from_rgb(30, 70, 170)),
    ];
    let key = ui.horizontal_wrapped(|ui| {
        for (label, colour) in curves {
            ui.colored_label(colour, label);
        }
    });
    let top = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let length = case.lines.length_ft + case.canopy.length_ft;
    let plot = Plot::new(CHAIN)
        .id(plot_id(CHAIN))
        .height((height - key.response.rect.height()).max(MIN_PLOT_PT * 0.75))
        .x_axis_label("along the chain from the forebody, ft")
        .y_axis_label(CHAIN_LABEL)
        // The whole chain and the range from no tension to the largest of the three.
        .include_x(0.0)
        .include_x(length)
        .include_y(0.0)
        .include_y(top)
        .grid_spacing(egui::Rangef::new(GRID_MIN_PT, 300.0))
        .x_grid_spacer(egui_plot::uniform_grid_spacer(labelled_steps))
        .allow_scroll(false);
    plot.show(ui, |p| {
        let [strength_c, envelope_c, now_c] = curves.map(|c| c.1);
        p.line(Line::new("strength", PlotPoints::from(strength)).color(strength_c));
        p.line(Line::new("largest so far (sampled)", PlotPoints::from(envelope)).color(envelope_c));
        p.line(
            Line::new("tension now", PlotPoints::from(now))
                .color(now_c)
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
