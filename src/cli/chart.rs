//! Study charts (convergence, map, histograms) drawn off-screen to PNG, on white.

use super::Failure;

/// Draws a chart off-screen, white, `size` px, as PNG bytes (the same renderer as the view).
pub fn png(
    size: [u32; 2],
    mut draw: impl FnMut(&mut eframe::egui::Ui),
) -> Result<Vec<u8>, Failure> {
    let mut gpu = linesail::render::Headless::new().map_err(|e| Failure::Run(e.into()))?;
    let img = gpu
        .render(size, |ui| {
            *ui.visuals_mut() = eframe::egui::Visuals::light();
            eframe::egui::Frame::central_panel(ui.style())
                .fill(eframe::egui::Color32::WHITE)
                .show(ui, &mut draw);
        })
        .map_err(|e| Failure::Run(e.into()))?;
    Ok(linesail::export::encode_png(&img))
}
