//! The line-sail map chart: the metric as a heat map over the two inputs, its colour bar,
//! the line-sail boundary as a contour, the case's own point and any marked points. The
//! command line's `--png` and the app's Map panel draw it with this code.

use super::colormap;
use crate::study::map::Map;
use crate::study::Figure;
use crate::units::axis_label;
use eframe::egui::{self, Color32, Stroke, Ui};
use egui_plot::{Heatmap, Legend, Line, MarkerShape, Plot, PlotPoint, PlotPoints, Points};

/// Width of the colour bar's plot, px, at most and at least.
const BAR_WIDTH: (f32, f32) = (60.0, 110.0);

/// Steps of the colour bar.
const BAR_STEPS: usize = 64;

/// A labelled point to mark on the map (a run of the paper, a design point).
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    /// Its legend label.
    pub label: String,
    /// (x, y) in the axes' units.
    pub at: [f64; 2],
}

/// The id of the map's plot, where egui_plot keeps its frame (the tests read it to click).
pub fn plot_id(name: &str) -> egui::Id {
    egui::Id::unique(("linesail map", name))
}

/// Draws `map` filling `ui` (title line, heat map, colour bar); returns the index of a cell
/// the user clicked. The case's point is a red diamond; marks are orange rings, named in a
/// legend where any has a label (a panel too narrow for a legend passes none and says
/// what its ring is in words).
pub fn show(ui: &mut Ui, id: &str, title: &str, map: &Map, marks: &[Mark]) -> Option<usize> {
    let spec = &map.spec;
    let figure = spec.figure();
    let (name, unit) = figure.map_or((spec.metric.as_str(), ""), |f: Figure| (f.key, f.unit));
    ui.strong(title);
    let (lo, hi) = map.range().unwrap_or((0.0, 1.0));
    let values: Vec<f64> = map
        .items
        .iter()
        .map(|it| it.figure(&spec.metric).unwrap_or(f64::NAN))
        .collect();
    let (hx, hy) = (spec.x.half_step(), spec.y.half_step());
    let height = ui.available_height();
    let bar = (0.1 * ui.available_width()).clamp(BAR_WIDTH.0, BAR_WIDTH.1);
    let width = (ui.available_width() - bar - ui.spacing().item_spacing.x).max(100.0);
    let mut clicked = None;
    ui.horizontal(|ui| {
        // A legend only where marks need naming: in a small chart it would hide cells. At
        // the top left (small angles, large pilots) the lines never sail, and the marks a
        // sizing or a user sets sit right of it.
        let legend = if marks.iter().all(|m| m.label.is_empty()) {
            None
        } else {
            Some(Legend::default().position(egui_plot::Corner::LeftTop))
        };
        let mut plot = Plot::new(("linesail map", id));
        if let Some(l) = legend {
            plot = plot.legend(l);
        }
        let r = plot
            .id(plot_id(id))
            .width(width)
            .height(height)
            .x_axis_label(axis_label(&spec.x.path))
            .y_axis_label(axis_label(&spec.y.path))
            // The axes span the tiles, no more: a margin would put ticks past the data.
            .set_margin_fraction(egui::Vec2::ZERO)
            .include_x(spec.x.lo - hx)
            .include_x(spec.x.hi + hx)
            .include_y(spec.y.lo - hy)
            .include_y(spec.y.hi + hy)
            .allow_scroll(false)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .show_grid(false)
            .show(ui, |p| {
                p.heatmap(
                    Heatmap::new(values, spec.x.n)
                        .at(PlotPoint::new(spec.x.lo - hx, spec.y.lo - hy))
                        .tile_size((2.0 * hx) as f32, (2.0 * hy) as f32)
                        .show_labels(false)
                        .custom_mapping(Box::new(move |v| colormap::scaled(v, lo, hi))),
                );
                for (k, seg) in map.boundary().iter().enumerate() {
                    let label = if k == 0 { "line-sail boundary" } else { "" };
                    p.line(
                        Line::new(label, PlotPoints::from(seg.to_vec()))
                            .color(Color32::WHITE)
                            .width(2.5),
                    );
                }
                if let Some(pt) = map.point {
                    p.points(
                        Points::new("this case", PlotPoints::from(vec![pt]))
                            .color(Color32::from_rgb(230, 40, 40))
                            .radius(7.0)
                            .shape(MarkerShape::Diamond)
                            .filled(true),
                    );
                }
                for m in marks {
                    p.points(
                        Points::new(m.label.clone(), PlotPoints::from(vec![m.at]))
                            .color(Color32::from_rgb(255, 140, 0))
                            .radius(7.0)
                            .shape(MarkerShape::Circle)
                            .filled(false),
                    );
                }
                p.pointer_coordinate()
            });
        if r.response.clicked() {
            clicked = r.inner.and_then(|c| cell_at(map, c.x, c.y));
        }
        colour_bar(ui, id, name, unit, lo, hi, height, bar);
    });
    clicked
}

/// The cell whose tile holds (x, y).
pub fn cell_at(map: &Map, x: f64, y: f64) -> Option<usize> {
    let index = |a: &crate::study::Axis, v: f64| {
        let h = a.half_step();
        let k = ((v - (a.lo - h)) / (2.0 * h)).floor();
        (k >= 0.0 && (k as usize) < a.n).then_some(k as usize)
    };
    Some(index(&map.spec.y, y)? * map.spec.x.n + index(&map.spec.x, x)?)
}

#[allow(clippy::too_many_arguments)]
fn colour_bar(
    ui: &mut Ui,
    id: &str,
    name: &str,
    unit: &str,
    lo: f64,
    hi: f64,
    height: f32,
    width: f32,
) {
    ui.vertical(|ui| {
        let span = if hi > lo { hi - lo } else { 1.0 };
        let values: Vec<f64> = (0..BAR_STEPS)
            .map(|k| lo + span * (k as f64 + 0.5) / BAR_STEPS as f64)
            .collect();
        // The title names the figure; the bar gives its unit.
        let label = if unit.is_empty() || unit == "-" {
            name.to_string()
        } else {
            unit.to_string()
        };
        ui.label(label);
        let height =
            height - ui.text_style_height(&egui::TextStyle::Body) - ui.spacing().item_spacing.y;
        Plot::new(("linesail map bar", id))
            .width(width)
            .height(height)
            .show_x(false)
            .show_axes([false, true])
            .show_grid(false)
            .include_x(0.0)
            .include_x(1.0)
            .include_y(lo)
            .include_y(lo + span)
            .allow_scroll(false)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_boxed_zoom(false)
            .show(ui, |p| {
                p.heatmap(
                    Heatmap::new(values, 1)
                        .at(PlotPoint::new(0.0, lo))
                        .tile_size(1.0, (span / BAR_STEPS as f64) as f32)
                        .show_labels(false)
                        .custom_mapping(Box::new(move |v| colormap::scaled(v, lo, hi))),
                );
                p.line(
                    Line::new("", PlotPoints::from(vec![[0.0, lo], [0.0, lo + span]]))
                        .stroke(Stroke::new(1.0, Color32::from_gray(80))),
                );
            });
    });
}
