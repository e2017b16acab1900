//! The report's deployment pictures from the renderer: the same instants as the CPU
//! drawing ([`crate::document::instants`]), drawn as the app's view draws them.

use super::{encode_png, render_scene, Headless, RenderError};
use crate::document::{self, Picture, Shot};
use crate::measured::Measured;
use crate::sim::Outcome;
use crate::view::{Framing, Scene, ViewControl};

/// The pictures' size, px: the page's width at about 170 dpi.
pub const SIZE: [u32; 2] = [1200, 675];

fn draw(
    gpu: &mut Headless,
    out: &Outcome,
    times: &[f64],
    title: &str,
    data: Option<&Measured>,
    framing: Option<Framing>,
) -> Result<Picture, RenderError> {
    let scene = Scene::at_times(out, times)
        .expect("the report's instants lie in the run")
        .with_film(data)
        .titled(title);
    // No framing: the view's own, as `linesail render` draws an overlay.
    let control = ViewControl {
        view_box: framing.map(|f| scene.framed(f, || crate::view::scene::fit_run(out))),
        ..ViewControl::default()
    };
    let img = render_scene(gpu, &scene, control, SIZE)?;
    Ok(Picture::Png(encode_png(&img)))
}

/// The deployment's pictures as [`document::svg_pictures`] gives them, drawn by the
/// renderer: the overlay over the whole run, line stretch and canopy stretch framed on the
/// chain, and the film's instants where there are data.
pub fn pictures(
    gpu: &mut Headless,
    out: &Outcome,
    title: &str,
    data: Option<&Measured>,
) -> Result<(Vec<Shot>, Option<Shot>), RenderError> {
    let at = document::instants(out);
    let mut shots = vec![Shot {
        caption: document::overlay_caption(&at),
        picture: draw(gpu, out, &at.overlay, title, None, None)?,
    }];
    for (name, t) in [
        ("Line stretch", at.line_stretch_s),
        ("Canopy stretch", at.canopy_stretch_s),
    ] {
        if let Some(t) = t {
            shots.push(Shot {
                caption: document::instant_caption(name, t),
                picture: draw(gpu, out, &[t], title, None, Some(Framing::Chain))?,
            });
        }
    }
    let film = match data {
        Some(d) => {
            let times = document::film_times(d, out);
            if times.is_empty() {
                None
            } else {
                Some(Shot {
                    caption: document::film_caption(d, &times),
                    picture: draw(gpu, out, &times, title, Some(d), None)?,
                })
            }
        }
        None => None,
    };
    Ok((shots, film))
}
