//! Charts of studies, drawn with egui_plot, so that the app and the headless renderer draw
//! them with the same code.

pub mod colormap;
pub mod convergence;
pub mod histogram;
pub mod map;
pub mod size;

use eframe::egui;

/// Frames a chart is drawn for before its picture is kept: egui_plot sizes its axes from
/// the tick labels of the frame before, so the first frame's axis titles would sit on the
/// labels.
pub const PASSES: usize = 2;

/// A chart as a page: light visuals on white, `draw` filling it. The command line's PNG
/// charts draw through here.
pub fn page(ui: &mut egui::Ui, draw: &mut dyn FnMut(&mut egui::Ui)) {
    *ui.visuals_mut() = egui::Visuals::light();
    egui::Frame::central_panel(ui.style())
        .fill(egui::Color32::WHITE)
        .show(ui, draw);
}
