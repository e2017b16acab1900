//! `linesail render`: the deployment view off-screen, to PNG.

use super::{check_writable, classify, load, CaseArgs, Failure};
use anyhow::{anyhow, Context};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use linesail::render::{self, encode_png, Headless};
use linesail::view::scene::{every_times, fit_run};
use linesail::view::{Scene, ViewBox, ViewControl};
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
        required_unless_present = "frames",
        conflicts_with = "frames"
    )]
    out: Option<PathBuf>,
    /// Write the whole run as DIR/frame_00000.png, ... (one view box for all).
    #[arg(long, value_name = "DIR")]
    frames: Option<PathBuf>,
    /// Frames per second of simulated time for --frames (1000: one per millisecond).
    #[arg(long, default_value_t = 1000.0, requires = "frames")]
    fps: f64,
    /// Picture size in pixels.
    #[arg(long, default_value = "1600x900", value_name = "WxH", value_parser = render::parse_size)]
    size: [u32; 2],
    /// Show this part of the forebody frame instead of fitting the content: XMIN,YMIN,XMAX,YMAX in ft.
    #[arg(long, value_name = "XMIN,YMIN,XMAX,YMAX", value_parser = ViewBox::parse, allow_hyphen_values = true)]
    view_box: Option<ViewBox>,
}

fn gpu() -> Result<Headless, Failure> {
    Headless::new().map_err(|e| Failure::Run(e.into()))
}

/// Runs `linesail render`.
pub fn render(a: &RenderArgs) -> Result<(), Failure> {
    let case = load::load_case(&a.case.case, &a.case.set).map_err(Failure::input)?;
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
    let out = linesail::run(&case).map_err(classify)?;
    let control = ViewControl {
        view_box: a.view_box,
        fit: None,
    };

    if let Some(path) = &a.out {
        let mut times = a.times.clone();
        if let Some(dt) = a.every {
            let end = out.timeline.samples.last().map_or(0.0, |s| s.t_s);
            if end / dt > MAX_INSTANTS as f64 {
                return Err(Failure::input(anyhow!(
                    "--every {dt}: that is {:.0} instants over the {end:.3} s run; at most {MAX_INSTANTS} are drawn",
                    end / dt
                )));
            }
            times.extend(every_times(&out, dt));
        }
        times.sort_by(f64::total_cmp);
        times.dedup();
        let scene = Scene::at_times(&out, &times).map_err(Failure::input)?;
        let mut gpu = gpu()?;
        let img = render::render_scene(&mut gpu, &scene, control, a.size)
            .map_err(|e| Failure::Run(e.into()))?;
        linesail::files::write_atomic_with(path, |w| {
            std::io::Write::write_all(w, &encode_png(&img))
        })
        .map_err(Failure::Input)?;
        return Ok(());
    }

    let dir = a
        .frames
        .as_deref()
        .expect("clap requires --out or --frames");
    frames(&out, dir, a.fps, a.size, control)
}

fn frames(
    out: &linesail::Outcome,
    dir: &Path,
    fps: f64,
    size: [u32; 2],
    control: ViewControl,
) -> Result<(), Failure> {
    let end = out.timeline.samples.last().map_or(0.0, |s| s.t_s);
    if end * fps > MAX_FRAMES as f64 {
        return Err(Failure::input(anyhow!(
            "--fps {fps}: that is {:.0} frames for the {end:.3} s run; at most {MAX_FRAMES} are written",
            end * fps
        )));
    }
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the folder {}", dir.display()))
        .map_err(Failure::Input)?;
    let times = every_times(out, 1.0 / fps);
    // One view box for the whole sequence, so that the picture does not jump.
    let control = ViewControl {
        view_box: Some(control.view_box.unwrap_or_else(|| fit_run(out))),
        fit: None,
    };
    let mut gpu = gpu()?;
    let bar = ProgressBar::new(times.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {elapsed} elapsed, {eta} left")
            .expect("a valid template"),
    );
    for (i, &t) in times.iter().enumerate() {
        let scene = Scene::at_times(out, &[t]).map_err(Failure::input)?;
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
