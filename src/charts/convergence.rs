//! The convergence chart: each figure of a refinement study against the line segment
//! length (or, refining the step alone, against the step), one line per variant, with
//! Richardson's limit (where the order makes sense) drawn at zero.

use crate::study::{Behaviour, Figure, Level, LevelStudy, Refine, FIGURES};
use eframe::egui::{self, Color32, Ui};
use egui_plot::{Legend, Line, MarkerShape, Plot, PlotPoints, Points};

const COLORS: [Color32; 4] = [
    Color32::from_rgb(30, 70, 170),
    Color32::from_rgb(200, 100, 20),
    Color32::from_rgb(40, 140, 60),
    Color32::from_rgb(150, 40, 150),
];

/// Panels per row.
const COLUMNS: usize = 4;

/// Draws every figure of `studies` (one line each) in a grid of plots filling `ui`.
pub fn show(ui: &mut Ui, title: &str, studies: &[LevelStudy]) {
    ui.heading(title);
    let time = studies.first().is_some_and(|s| s.refine == Refine::Time);
    ui.label(if time {
        "Each figure against the time step dt (microseconds; the case's own step at the right). \
         Hollow markers at dt = 0: Richardson's estimate of the limit from the three finest levels."
    } else {
        "Each figure against the line segment length s0_L (ft; the paper's 30 line nodes at the right). \
         Hollow markers at s0_L = 0: Richardson's estimate of the limit from the three finest levels."
    });
    let rows = FIGURES.len().div_ceil(COLUMNS);
    let spacing = ui.spacing().item_spacing;
    let width = (ui.available_width() - spacing.x * (COLUMNS as f32 - 1.0)) / COLUMNS as f32;
    let height = (ui.available_height() - spacing.y * (rows as f32 - 1.0)) / rows as f32;
    let label_height = ui.text_style_height(&egui::TextStyle::Body) + spacing.y;
    for row in FIGURES.chunks(COLUMNS) {
        ui.horizontal(|ui| {
            for figure in row {
                ui.vertical(|ui| {
                    ui.set_width(width);
                    ui.strong(format!("{} ({})", figure.key, figure.unit));
                    panel(ui, figure, studies, time, width, height - label_height);
                });
            }
        });
    }
}

/// One figure's plot: against the step (`time`, in microseconds) or the segment length.
fn panel(
    ui: &mut Ui,
    figure: &Figure,
    studies: &[LevelStudy],
    time: bool,
    width: f32,
    height: f32,
) {
    let x = |l: &Level| if time { l.dt_s * 1e6 } else { l.spacing_ft };
    Plot::new(("convergence", figure.key))
        .width(width)
        .height(height)
        .legend(Legend::default().position(egui_plot::Corner::LeftTop))
        .x_axis_label(if time { "dt, microseconds" } else { "s0_L, ft" })
        .include_x(0.0)
        .allow_scroll(false)
        .show(ui, |p| {
            for (k, study) in studies.iter().enumerate() {
                let color = COLORS[k % COLORS.len()];
                let pts: Vec<[f64; 2]> = study
                    .levels
                    .iter()
                    .zip(study.values(figure))
                    .filter_map(|(l, v)| v.map(|v| [x(l), v]))
                    .collect();
                p.line(
                    Line::new(study.label.clone(), PlotPoints::from(pts.clone()))
                        .color(color)
                        .width(1.5),
                );
                p.points(
                    Points::new("", PlotPoints::from(pts))
                        .color(color)
                        .radius(3.0)
                        .shape(MarkerShape::Circle)
                        .filled(true),
                );
                let a = study.analyse(figure);
                if let (Some(limit), Behaviour::Converging) = (a.limit, a.behaviour) {
                    p.points(
                        Points::new("", PlotPoints::from(vec![[0.0, limit]]))
                            .color(color)
                            .radius(5.0)
                            .shape(MarkerShape::Circle)
                            .filled(false),
                    );
                }
            }
        });
}
