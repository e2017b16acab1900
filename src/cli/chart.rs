//! Study charts (convergence, map, histograms) drawn off-screen to PNG, on white, and what
//! a build without the renderer says when asked for one.

use super::Failure;

/// Draws a chart off-screen, white, `size` px, as PNG bytes (the same renderer as the view).
#[cfg(feature = "gui")]
pub fn png(
    size: [u32; 2],
    mut draw: impl FnMut(&mut eframe::egui::Ui),
) -> Result<Vec<u8>, Failure> {
    let mut gpu = linesail::render::Headless::new().map_err(|e| Failure::Run(e.into()))?;
    let img = gpu
        .render_passes(size, linesail::charts::PASSES, |ui| {
            linesail::charts::page(ui, &mut draw)
        })
        .map_err(|e| Failure::Run(e.into()))?;
    Ok(linesail::export::encode_png(&img))
}

/// The refusal of a build without the renderer (`--no-default-features`): `what` needs the
/// `gui` feature. Bad usage (exit 2), said before anything runs or is written.
pub fn no_renderer(what: &str) -> Failure {
    Failure::input(anyhow::anyhow!(
        "{what} needs the renderer, which this linesail leaves out (it was built without the \
         `gui` feature, the headless build); install the full one with \
         `cargo install --path . --locked`"
    ))
}

/// Fails with [`no_renderer`] when `asked` (a picture option is given) and this build has
/// no renderer; passes otherwise.
pub fn need_renderer(option: &str, asked: bool) -> Result<(), Failure> {
    if asked && !cfg!(feature = "gui") {
        return Err(no_renderer(option));
    }
    Ok(())
}

/// `linesail render`'s arguments in a build without the renderer: taken whole, so that the
/// command is refused by what it needs, not by an unknown option.
#[cfg(not(feature = "gui"))]
#[derive(clap::Args, Debug)]
pub struct NoRenderer {
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, hide = true)]
    args: Vec<String>,
}
