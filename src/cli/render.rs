//! `linesail render`: the deployment view off-screen, to PNG.

use super::{check_writable, load, CaseArgs, Failure};
use anyhow::{anyhow, Context};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use linesail::measured::Measured;
use linesail::render::{self, encode_png, Headless};
use linesail::view::paint::ChainColour;
use linesail::view::scene::{every_times, fit_run};
use linesail::view::{Follow, Framing, Scene, ViewBox, ViewControl};
use linesail::Outcome;
use std::path::{Path, PathBuf};

/// Most instants one picture overlays.
const MAX_INSTANTS: usize = 1000;
/// Most frames one sequence writes.
const MAX_FRAMES: usize = 100_000;

/// Arguments of `linesail render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// An instant to draw, s; repeat to overlay several.
    #[arg(long = "time", value_name = "T")]
    times: Vec<f64>,
    /// Overlay instants every DT seconds up to canopy stretch (the paper's Fig. 11).
    #[arg(long, value_name = "DT")]
    every: Option<f64>,
    /// The PNG file to write (one picture).
    #[arg(
        long,
        value_name = "FILE.png",
        required_unless_present_any = ["frames", "animation"],
        conflicts_with_all = ["frames", "animation"]
    )]
    out: Option<PathBuf>,
    /// Write the whole run as DIR/frame_00000.png, ... (one view box for all, unless
    /// --frame chain or bag follows it).
    #[arg(long, value_name = "DIR", conflicts_with = "animation")]
    frames: Option<PathBuf>,
    /// Write the whole run as one animated GIF: the instants and framing of --frames, the
    /// frames quantised and compressed on every core.
    #[arg(long, value_name = "FILE.gif")]
    animation: Option<PathBuf>,
    /// Frames per second of simulated time for --frames and --animation (1000: one per
    /// millisecond).
    #[arg(long, default_value_t = 1000.0)]
    fps: f64,
    /// How fast the animation plays, frames per wall-clock second (GIF delays are whole
    /// hundredths of a second: 1 to 100).
    #[arg(long, default_value_t = 25.0, requires = "animation")]
    playback: f64,
    /// Picture size in pixels.
    #[arg(long, default_value = "1600x900", value_name = "WxH", value_parser = render::parse_size)]
    size: [u32; 2],
    /// Show this part of the forebody frame instead of fitting the content: XMIN,YMIN,XMAX,YMAX in ft.
    #[arg(long, value_name = "XMIN,YMIN,XMAX,YMAX", value_parser = ViewBox::parse, allow_hyphen_values = true)]
    view_box: Option<ViewBox>,
    /// Frame the picture by the app's rules: `run` (the whole run: the default of --frames
    /// and --animation), `chain` (the chain and bag at the instants drawn, followed frame by
    /// frame in a sequence) or `bag` (the bag region, a square 0.4 of the stretched chain
    /// on a side, likewise followed). Without it a picture fits what it draws.
    #[arg(long, value_name = "run|chain|bag", value_parser = Framing::parse, conflicts_with = "view_box")]
    frame: Option<Framing>,
    /// Draw the bag inset, the bag region magnified K times (2 to 16) in the lower left.
    #[arg(long, value_name = "K")]
    inset: Option<f64>,
    /// Colour the chain's segments by `tension` or `strain`, from 0 to the largest up to
    /// the last instant drawn, with a colour bar (default `instant`: each instant's colour).
    #[arg(long, value_name = "instant|tension|strain", value_parser = ChainColour::parse, default_value = "instant")]
    colour: ChainColour,
    /// Draw the film points of this measured-data CSV file over the model (each picture
    /// shows the film frame nearest to its last instant).
    #[arg(long, value_name = "FILE.csv")]
    data: Option<PathBuf>,
}

fn gpu() -> Result<Headless, Failure> {
    Headless::new().map_err(|e| Failure::Run(e.into()))
}

/// Runs `linesail render`.
pub fn render(a: &RenderArgs) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case = loaded.case.clone();
    let title = loaded.title(&[]);
    let data = load::data_arg(a.data.as_deref())?;
    let data = data.as_ref();
    check_args(a)?;
    let out = super::long::run(&case, "run")?;
    let control = ViewControl {
        view_box: a.view_box,
        inset: a.inset,
        colour: a.colour,
        ..ViewControl::default()
    };

    if let Some(path) = &a.out {
        return picture(a, path, &out, &title, data, control);
    }

    if let Some(path) = &a.animation {
        return animation(
            Shown {
                out: &out,
                title: &title,
                data,
            },
            path,
            a.fps,
            a.playback,
            a.size,
            followed(control, a.frame),
        );
    }
    let dir = a
        .frames
        .as_deref()
        .expect("clap requires --out, --frames or --animation");
    let control = followed(control, a.frame);
    let shown = Shown {
        out: &out,
        title: &title,
        data,
    };
    frames(shown, dir, a.fps, a.size, control)
}

/// The command's options, each within its range and with the ones it needs.
fn check_args(a: &RenderArgs) -> Result<(), Failure> {
    if let Some(path) = &a.out {
        if a.times.is_empty() && a.every.is_none() {
            return Err(Failure::input(anyhow!(
                "--out needs --time T (repeatable) or --every DT"
            )));
        }
        if let Some(dt) = a.every {
            if !(dt.is_finite() && dt > 0.0) {
                return Err(Failure::input(anyhow!(
                    "--every {dt}: must be a positive number of seconds"
                )));
            }
        }
        if path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            != Some("png".into())
        {
            return Err(Failure::input(anyhow!(
                "--out {}: the file must end in .png",
                path.display()
            )));
        }
        check_writable(path).map_err(Failure::Input)?;
    } else if !a.times.is_empty() || a.every.is_some() {
        return Err(Failure::input(anyhow!(
            "--time and --every go with --out; --frames draws every instant"
        )));
    }
    if !(a.fps.is_finite() && a.fps > 0.0) {
        return Err(Failure::input(anyhow!(
            "--fps {}: must be a positive number",
            a.fps
        )));
    }
    if let Some(k) = a.inset {
        if !(2.0..=16.0).contains(&k) {
            return Err(Failure::input(anyhow!(
                "--inset {k}: the magnification must be from 2 to 16"
            )));
        }
    }
    Ok(())
}

/// `--out`: the instants of `--time` and `--every` drawn in one picture.
fn picture(
    a: &RenderArgs,
    path: &Path,
    out: &Outcome,
    title: &str,
    data: Option<&Measured>,
    control: ViewControl,
) -> Result<(), Failure> {
    let mut times = a.times.clone();
    if let Some(dt) = a.every {
        let end = out.timeline.samples.last().map_or(0.0, |s| s.t_s);
        if end / dt > MAX_INSTANTS as f64 {
            return Err(Failure::input(anyhow!(
                "--every {dt}: that is {:.0} instants over the {end:.3} s run; at most {MAX_INSTANTS} are drawn",
                end / dt
            )));
        }
        times.extend(every_times(out, dt));
    }
    times.sort_by(f64::total_cmp);
    times.dedup();
    let scene = Scene::at_times(out, &times)
        .map_err(Failure::input)?
        .with_film(data)
        .titled(title);
    let control = match a.frame {
        Some(f) => ViewControl {
            view_box: Some(scene.framed(f, || fit_run(out))),
            ..control
        },
        None => control,
    };
    let mut gpu = gpu()?;
    let img = render::render_scene(&mut gpu, &scene, control, a.size)
        .map_err(|e| Failure::Run(e.into()))?;
    linesail::files::write_atomic_with(path, |w| std::io::Write::write_all(w, &encode_png(&img)))
        .map_err(Failure::Input)?;
    Ok(())
}

/// A sequence's framing: the chain or the bag followed frame by frame, or (`run`, the
/// default) one view box for the whole run.
fn followed(control: ViewControl, frame: Option<Framing>) -> ViewControl {
    let follow = match frame {
        Some(Framing::Chain) => Follow::Chain,
        Some(Framing::Bag) => Follow::Bag,
        Some(Framing::Run) | None => Follow::Off,
    };
    ViewControl { follow, ..control }
}

/// The instants of a sequence, checked against the frame limit, and its view: followed,
/// or one box for the whole run.
fn sequence(
    out: &linesail::Outcome,
    fps: f64,
    flag: &str,
    control: ViewControl,
) -> Result<(Vec<f64>, ViewControl), Failure> {
    let end = out.timeline.samples.last().map_or(0.0, |s| s.t_s);
    if end * fps > MAX_FRAMES as f64 {
        return Err(Failure::input(anyhow!(
            "--fps {fps}: that is {:.0} frames for the {end:.3} s run; at most {MAX_FRAMES} are written by {flag}",
            end * fps
        )));
    }
    let control = match control.follow {
        Follow::Off => ViewControl {
            // One view box for the whole sequence, so that the picture does not jump.
            view_box: Some(control.view_box.unwrap_or_else(|| fit_run(out))),
            ..control
        },
        _ => control,
    };
    Ok((every_times(out, 1.0 / fps), control))
}

fn frame_bar(n: usize) -> ProgressBar {
    ProgressBar::new(n as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {elapsed} elapsed, {eta} left")
            .expect("a valid template"),
    )
}

fn animation(
    Shown { out, title, data }: Shown<'_>,
    path: &Path,
    fps: f64,
    playback: f64,
    size: [u32; 2],
    control: ViewControl,
) -> Result<(), Failure> {
    if path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        != Some("gif".into())
    {
        return Err(Failure::input(anyhow!(
            "--animation {}: the file must end in .gif",
            path.display()
        )));
    }
    if !(playback.is_finite() && (1.0..=100.0).contains(&playback)) {
        return Err(Failure::input(anyhow!(
            "--playback {playback}: must be from 1 to 100 frames per second"
        )));
    }
    if size[0] > u32::from(u16::MAX) || size[1] > u32::from(u16::MAX) {
        return Err(Failure::input(anyhow!("a GIF is at most 65535 px a side")));
    }
    check_writable(path).map_err(Failure::Input)?;
    let (times, control) = sequence(out, fps, "--animation", control)?;
    let delay = (100.0 / playback).round() as u16;
    let mut gpu = gpu()?;
    let bar = frame_bar(times.len());
    let anim = linesail::render::animation::Animation {
        outcome: out,
        times: &times,
        control,
        size,
        delay,
        data,
        title: Some(title),
    };
    let mut failure = None;
    linesail::files::write_atomic_with(path, |file| {
        linesail::render::animation::write_gif(file, &mut gpu, &anim, |n| {
            bar.set_position(n as u64)
        })
        .map_err(|e| {
            let io = std::io::Error::other(e.to_string());
            failure = Some(e);
            io
        })
    })
    .map_err(|e| match failure.take() {
        Some(linesail::render::animation::AnimationError::Render(r)) => Failure::Run(r.into()),
        _ => Failure::Input(e),
    })?;
    bar.finish_and_clear();
    eprintln!(
        "wrote {} frames to {} ({} fps of simulated time, played at {:.0} fps)",
        times.len(),
        path.display(),
        fps,
        100.0 / f64::from(delay)
    );
    Ok(())
}

/// What a sequence shows: the run, its title and the measured data over it.
#[derive(Clone, Copy)]
struct Shown<'a> {
    out: &'a linesail::Outcome,
    title: &'a str,
    data: Option<&'a Measured>,
}

fn frames(
    Shown { out, title, data }: Shown<'_>,
    dir: &Path,
    fps: f64,
    size: [u32; 2],
    control: ViewControl,
) -> Result<(), Failure> {
    let (times, control) = sequence(out, fps, "--frames", control)?;
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the folder {}", dir.display()))
        .map_err(Failure::Input)?;
    let mut gpu = gpu()?;
    let bar = frame_bar(times.len());
    for (i, &t) in times.iter().enumerate() {
        let scene = Scene::at_times(out, &[t])
            .map_err(Failure::input)?
            .with_film(data)
            .titled(title);
        let img = render::render_scene(&mut gpu, &scene, control, size)
            .map_err(|e| Failure::Run(e.into()))?;
        let path = dir.join(format!("frame_{i:05}.png"));
        linesail::files::write_atomic_with(&path, |w| {
            std::io::Write::write_all(w, &encode_png(&img))
        })
        .map_err(Failure::Input)?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    eprintln!(
        "wrote {} frames to {} ({} fps of simulated time)",
        times.len(),
        dir.display(),
        fps
    );
    Ok(())
}
