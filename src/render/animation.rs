//! A run as an animated GIF: its instants drawn one by one on the off-screen renderer (the
//! GPU is one queue), then quantised and compressed in parallel, in batches, on every core.
//! The command line's `render --animation` and its benchmark go through here.

use super::{render_scene, Headless, RenderError};
use crate::sim::Outcome;
use crate::view::{Scene, ViewControl};
use color_quant::NeuQuant;
use rayon::prelude::*;
use std::io::Write;

/// Frames quantised and compressed in parallel per core, per batch.
const FRAMES_PER_CORE: usize = 4;

/// NeuQuant's sampling factor (1 best to 30 fastest) for the one palette of the animation:
/// the view has few colours, so learning from one pixel in 20 loses none of them.
const QUANTISER_SAMPLING: i32 = 20;

/// Why an animation could not be written.
#[derive(Debug, thiserror::Error)]
pub enum AnimationError {
    /// A frame could not be drawn.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The GIF could not be encoded or written.
    #[error("the GIF could not be written: {0}")]
    Encode(#[from] gif::EncodingError),
}

/// What an animation shows and how it plays.
#[derive(Debug, Clone, Copy)]
pub struct Animation<'a> {
    /// The run.
    pub outcome: &'a Outcome,
    /// The instants, s, one frame each.
    pub times: &'a [f64],
    /// The view box (one for all frames, so that the picture does not jump).
    pub control: ViewControl,
    /// Frame size, px (each side at most 65535).
    pub size: [u32; 2],
    /// Measured data whose film points are drawn over the model (the nearest frame).
    pub data: Option<&'a crate::measured::Measured>,
    /// Display time of each frame, 1/100 s.
    pub delay: u16,
    /// Each frame's title (`case::title`), or the case's name where `None`.
    pub title: Option<&'a str>,
}

fn draw(gpu: &mut Headless, a: &Animation<'_>, t: f64) -> Result<Vec<u8>, RenderError> {
    let scene = Scene::at_times(a.outcome, &[t])
        .map_err(|e| RenderError::Input(e.to_string()))?
        .with_film(a.data);
    let scene = match a.title {
        Some(t) => scene.titled(t),
        None => scene,
    };
    Ok(render_scene(gpu, &scene, a.control, a.size)?.into_raw())
}

/// The palette's indices of an RGBA frame. The view is mostly runs of one colour with few
/// colours in all, so a run reuses its index and each new colour is looked up once.
fn indices(nq: &NeuQuant, rgba: &[u8]) -> Vec<u8> {
    let mut memo = std::collections::HashMap::<u32, u8>::new();
    let mut last: Option<(u32, u8)> = None;
    rgba.chunks_exact(4)
        .map(|p| {
            let key = u32::from_le_bytes([p[0], p[1], p[2], p[3]]);
            if let Some((k, i)) = last {
                if k == key {
                    return i;
                }
            }
            let i = *memo.entry(key).or_insert_with(|| nq.index_of(p) as u8);
            last = Some((key, i));
            i
        })
        .collect()
}

/// The frame of `now` over `before` (palette indices, `width` wide): only the rectangle where
/// they differ, the rest kept from the frame before; the whole picture when there is none.
fn changed(now: &[u8], before: Option<&[u8]>, width: u16, height: u16) -> gif::Frame<'static> {
    let (w, h) = (usize::from(width), usize::from(height));
    let Some(before) = before else {
        return gif::Frame::from_indexed_pixels(width, height, now.to_vec(), None);
    };
    let (mut x0, mut y0, mut x1, mut y1) = (w, h, 0, 0);
    for y in 0..h {
        let (a, b) = (&now[y * w..(y + 1) * w], &before[y * w..(y + 1) * w]);
        if a == b {
            continue;
        }
        let first = a
            .iter()
            .zip(b)
            .position(|(p, q)| p != q)
            .expect("rows differ");
        let last = w
            - 1
            - a.iter()
                .rev()
                .zip(b.iter().rev())
                .position(|(p, q)| p != q)
                .expect("rows differ");
        (x0, x1, y0, y1) = (x0.min(first), x1.max(last), y0.min(y), y1.max(y));
    }
    if x0 > x1 {
        // Nothing moved: one pixel, unchanged.
        (x0, x1, y0, y1) = (0, 0, 0, 0);
    }
    let (fw, fh) = (x1 - x0 + 1, y1 - y0 + 1);
    let mut buffer = Vec::with_capacity(fw * fh);
    for y in y0..=y1 {
        buffer.extend_from_slice(&now[y * w + x0..y * w + x1 + 1]);
    }
    let mut f = gif::Frame::from_indexed_pixels(fw as u16, fh as u16, buffer, None);
    f.left = x0 as u16;
    f.top = y0 as u16;
    f.dispose = gif::DisposalMethod::Keep;
    f
}

/// Writes `a` to `w` as a looping GIF with one palette (learnt from the first and last
/// frames), each frame only what changed since the one before; `progress` is told how
/// many frames are done after each batch.
pub fn write_gif<W: Write + Send>(
    w: W,
    gpu: &mut Headless,
    a: &Animation<'_>,
    mut progress: impl FnMut(usize),
) -> Result<(), AnimationError> {
    let (width, height) = (a.size[0] as u16, a.size[1] as u16);
    let Some((&first, &last)) = a.times.first().zip(a.times.last()) else {
        return Err(RenderError::Input("an animation needs at least one instant".into()).into());
    };
    let mut sample = Vec::new();
    for t in [first, last] {
        sample.extend(draw(gpu, a, t)?);
    }
    let nq = NeuQuant::new(QUANTISER_SAMPLING, 256, &sample);
    let mut enc = gif::Encoder::new(w, width, height, &nq.color_map_rgb())?;
    enc.set_repeat(gif::Repeat::Infinite)?;
    let batch = FRAMES_PER_CORE * rayon::current_num_threads();
    let delay = a.delay;
    // The GPU draws the next batch while the cores quantise and compress this one.
    let (send, receive) = std::sync::mpsc::sync_channel::<Vec<Vec<u8>>>(1);
    let (done_send, done_receive) = std::sync::mpsc::channel::<usize>();
    std::thread::scope(|scope| {
        let encoder = scope.spawn(move || -> Result<(), AnimationError> {
            let mut before: Option<Vec<u8>> = None;
            for images in receive {
                let idx: Vec<Vec<u8>> = images.par_iter().map(|rgba| indices(&nq, rgba)).collect();
                let frames: Vec<gif::Frame<'static>> = (0..idx.len())
                    .into_par_iter()
                    .map(|k| {
                        let prev = if k == 0 {
                            before.as_deref()
                        } else {
                            Some(idx[k - 1].as_slice())
                        };
                        let mut f = changed(&idx[k], prev, width, height);
                        f.delay = delay;
                        f.make_lzw_pre_encoded();
                        f
                    })
                    .collect();
                for f in &frames {
                    enc.write_lzw_pre_encoded_frame(f)?;
                }
                let _ = done_send.send(frames.len());
                before = idx.into_iter().last();
            }
            Ok(())
        });
        let mut done = 0;
        let mut drawn: Result<(), AnimationError> = Ok(());
        for chunk in a.times.chunks(batch) {
            match chunk
                .iter()
                .map(|&t| draw(gpu, a, t))
                .collect::<Result<Vec<_>, _>>()
            {
                Ok(images) => {
                    if send.send(images).is_err() {
                        break; // the encoder stopped: its error says why
                    }
                }
                Err(e) => {
                    drawn = Err(e.into());
                    break;
                }
            }
            for n in done_receive.try_iter() {
                done += n;
                progress(done);
            }
        }
        drop(send);
        let encoded = encoder.join().expect("the encoder thread does not panic");
        for n in done_receive.try_iter() {
            done += n;
            progress(done);
        }
        drawn.and(encoded)
    })
}
