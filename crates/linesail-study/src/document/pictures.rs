//! The deployment's pictures a report shows: which instants, their captions, and the
//! CPU's SVG drawing of them for a build without the renderer.

use super::{chart, scene};
use crate::measured::Measured;
use crate::sim::Outcome;

/// A picture for the page.
#[derive(Debug, Clone, PartialEq)]
pub enum Picture {
    /// A PNG from the renderer, embedded as a data URL.
    Png(Vec<u8>),
    /// An SVG drawn on the CPU ([`scene::svg`]), embedded as it is.
    Svg(String),
}

/// A picture with its caption.
#[derive(Debug, Clone, PartialEq)]
pub struct Shot {
    /// What it shows.
    pub caption: String,
    /// The picture.
    pub picture: Picture,
}

/// The instants a report draws: the paper-style overlay, then line stretch and canopy
/// stretch, each framed on the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Instants {
    /// The overlay's instants, every `overlay_step_s` from 0, the run's end included.
    pub overlay: Vec<f64>,
    /// Their spacing, s: the round step (1, 2 or 5 times a power of ten) that gives at
    /// most [`OVERLAY_INSTANTS`] instants before the run's end.
    pub overlay_step_s: f64,
    /// The line-stretch instant, s (`None`: not reached).
    pub line_stretch_s: Option<f64>,
    /// The canopy-stretch instant, s.
    pub canopy_stretch_s: Option<f64>,
}

/// The overlay's instants at most (its spacing is the round step above end / this).
pub const OVERLAY_INSTANTS: f64 = 8.0;

/// The instants a report of `out` draws.
pub fn instants(out: &Outcome) -> Instants {
    let end = out.timeline.samples.last().map_or(0.0, |s| s.t_s);
    let step = chart::nice_step(end, OVERLAY_INSTANTS).max(1e-6);
    let n = (end / step + 1e-9).floor() as usize;
    let mut overlay: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
    if end - overlay[n] > 1e-9 {
        overlay.push(end);
    }
    Instants {
        overlay,
        overlay_step_s: step,
        line_stretch_s: out.summary.line_stretch_s,
        canopy_stretch_s: out.summary.canopy_stretch_s,
    }
}

/// The deployment's pictures drawn on the CPU as SVG (a build without the renderer):
/// the overlay, line stretch and canopy stretch, and the film's instants where `data` has
/// frames.
pub fn svg_pictures(
    out: &Outcome,
    title: &str,
    data: Option<&Measured>,
) -> (Vec<Shot>, Option<Shot>) {
    let at = instants(out);
    let mut shots = vec![Shot {
        caption: overlay_caption(&at),
        picture: Picture::Svg(scene::svg(out, &at.overlay, title, None)),
    }];
    for (name, t) in [
        ("Line stretch", at.line_stretch_s),
        ("Canopy stretch", at.canopy_stretch_s),
    ] {
        if let Some(t) = t {
            shots.push(Shot {
                caption: instant_caption(name, t),
                picture: Picture::Svg(scene::svg(out, &[t], title, None)),
            });
        }
    }
    let film = data.and_then(|d| {
        let times = film_times(d, out);
        (!times.is_empty()).then(|| Shot {
            caption: film_caption(d, &times),
            picture: Picture::Svg(scene::svg(out, &times, title, Some(d))),
        })
    });
    (shots, film)
}

/// The film frames' times within the run, which the measured-data picture draws.
pub fn film_times(d: &Measured, out: &Outcome) -> Vec<f64> {
    let end = out.timeline.samples.last().map_or(0.0, |s| s.t_s);
    d.frames
        .iter()
        .map(|f| f.t_s)
        .filter(|&t| t <= end)
        .collect()
}

/// The overlay's caption.
pub fn overlay_caption(at: &Instants) -> String {
    format!(
        "The deployment every {} s from release, the last at the run's end ({} instants, in the forebody's frame; line nodes +, canopy nodes o).",
        at.overlay_step_s,
        at.overlay.len()
    )
}

/// An instant's caption.
pub fn instant_caption(name: &str, t: f64) -> String {
    format!("{name} at {t:.4} s, framed on the chain.")
}

/// The measured-data picture's caption.
pub fn film_caption(d: &Measured, times: &[f64]) -> String {
    format!(
        "The model at the film's {} frames of {} (x: the film's points).",
        times.len(),
        d.name
    )
}
