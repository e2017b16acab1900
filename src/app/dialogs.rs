//! Open, save and export: what each file action does with the path a dialog, a drop or the
//! Recent menu gave (native). The web build, which has the browser's file picker and
//! downloads instead, does without this file's `perform`.

use crate::case::Case;
#[cfg(not(target_arch = "wasm32"))]
use crate::{
    case::{from_ron, to_ron},
    export::{encode_png, write_csv},
    render::{render_scene, Headless},
    sim::Outcome,
    view::{Scene, ViewControl},
};

/// What a file dialog is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileAction {
    /// Load a RON case file.
    OpenCase,
    /// Load a RON case file to compare the live case with.
    CompareCase,
    /// Load a measured-data CSV file (film points, histories, event times).
    OpenData,
    /// Write the current case as RON.
    SaveCase,
    /// Write the view as PNG.
    ExportPng,
    /// Write the time history as CSV.
    ExportCsv,
    /// Write the whole run as an animated GIF (native: it needs the off-screen renderer).
    ExportAnimation,
    /// Write the run's report: one self-contained HTML page (docs/guide/report.md).
    ExportReport,
}

impl FileAction {
    /// Window title.
    pub fn title(self) -> &'static str {
        match self {
            FileAction::OpenCase => "Open case",
            FileAction::CompareCase => "Compare with a case file",
            FileAction::OpenData => "Open data",
            FileAction::SaveCase => "Save case as",
            FileAction::ExportPng => "Export PNG",
            FileAction::ExportCsv => "Export CSV",
            FileAction::ExportAnimation => "Export animation",
            FileAction::ExportReport => "Export report",
        }
    }

    /// The path offered first.
    pub fn default_path(self) -> &'static str {
        match self {
            FileAction::OpenCase => "cases/f111.ron",
            FileAction::CompareCase => "cases/f111_paper.ron",
            FileAction::OpenData => "tests/data/ground_test.csv",
            FileAction::SaveCase => "linesail_case.ron",
            FileAction::ExportPng => "linesail_view.png",
            FileAction::ExportCsv => "linesail_history.csv",
            FileAction::ExportAnimation => "linesail_run.gif",
            FileAction::ExportReport => "linesail_report.html",
        }
    }
}

impl FileAction {
    /// Whether it reads a file (else it writes one).
    pub fn opens(self) -> bool {
        matches!(
            self,
            FileAction::OpenCase | FileAction::CompareCase | FileAction::OpenData
        )
    }

    /// The file kind's name and extension, for the dialogs' filters.
    pub fn filter(self) -> (&'static str, &'static str) {
        match self {
            FileAction::OpenCase | FileAction::CompareCase | FileAction::SaveCase => {
                ("linesail case (RON)", "ron")
            }
            FileAction::OpenData => ("measured data (CSV)", "csv"),
            FileAction::ExportCsv => ("time history (CSV)", "csv"),
            FileAction::ExportPng => ("PNG picture", "png"),
            FileAction::ExportAnimation => ("GIF animation", "gif"),
            FileAction::ExportReport => ("report (HTML)", "html"),
        }
    }

    /// What a dropped or recent file of this name opens as, by its extension.
    pub fn for_file(name: &str) -> Option<FileAction> {
        let lower = name.to_ascii_lowercase();
        if lower.ends_with(".ron") {
            Some(FileAction::OpenCase)
        } else if lower.ends_with(".csv") {
            Some(FileAction::OpenData)
        } else {
            None
        }
    }
}

/// What an action did.
pub enum Done {
    /// A case was opened: the case and its source.
    Opened(Box<Case>, String),
    /// A case to compare with was opened: the case and its source.
    Compared(Box<Case>, String),
    /// A measured-data file was opened.
    Data(Box<crate::measured::Measured>),
    /// Something was written: a message for the status line.
    Wrote(String),
    /// An animation is being written in the background.
    #[cfg(not(target_arch = "wasm32"))]
    Exporting(Export),
}

/// An animation export under way on its own thread.
#[cfg(not(target_arch = "wasm32"))]
pub struct Export {
    /// Where it goes.
    pub path: String,
    /// Frames in all.
    pub total: usize,
    /// Frames written so far.
    pub done: std::sync::Arc<std::sync::atomic::AtomicUsize>,
    /// The result, once it is over.
    pub result: std::sync::mpsc::Receiver<Result<(), String>>,
}

/// The animation export's frame size, px.
pub const ANIMATION_SIZE: [u32; 2] = [1280, 720];

/// Frames per second of simulated time in an exported animation: one per millisecond, the
/// instants of `linesail render --frames` by default.
pub const ANIMATION_FPS: f64 = 1000.0;

/// How fast an exported animation plays: 1/100 s per frame (25 frames per second).
pub const ANIMATION_DELAY: u16 = 4;

/// The size of exported pictures, px.
pub const EXPORT_SIZE: [u32; 2] = [1600, 900];

/// Carries out `action` on `path`. The picture goes through the same off-screen path as
/// `linesail render`.
#[cfg(not(target_arch = "wasm32"))]
pub fn perform(
    action: FileAction,
    path: &str,
    case: &Case,
    outcome: Option<&Outcome>,
    scene: Option<&Scene>,
    view: ViewControl,
    data: Option<&crate::measured::Measured>,
) -> Result<Done, String> {
    let p = std::path::Path::new(path);
    let write = |bytes: &[u8]| crate::files::write_atomic(p, bytes).map_err(|e| format!("{e:#}"));
    match action {
        FileAction::OpenCase | FileAction::CompareCase => {
            let text =
                std::fs::read_to_string(p).map_err(|e| format!("cannot read {path}: {e}"))?;
            let c = from_ron(&text, path).map_err(|e| match e {
                crate::CaseError::Invalid { .. } => format!("{path}: {e}"),
                other => other.to_string(),
            })?;
            Ok(if action == FileAction::CompareCase {
                Done::Compared(Box::new(c), path.to_string())
            } else {
                Done::Opened(Box::new(c), path.to_string())
            })
        }
        FileAction::OpenData => {
            let text =
                std::fs::read_to_string(p).map_err(|e| format!("cannot read {path}: {e}"))?;
            let m = crate::measured::from_csv(&text, path).map_err(|e| e.to_string())?;
            Ok(Done::Data(Box::new(m)))
        }
        FileAction::SaveCase => {
            write(to_ron(case).as_bytes())?;
            Ok(Done::Wrote(format!("saved the case to {path}")))
        }
        FileAction::ExportCsv => {
            let out = outcome.ok_or("the run has not finished yet")?;
            crate::files::write_atomic_with(p, |w| write_csv(w, out))
                .map_err(|e| format!("{e:#}"))?;
            Ok(Done::Wrote(format!("wrote the time history to {path}")))
        }
        FileAction::ExportAnimation => {
            let out = outcome.ok_or("the run has not finished yet")?.clone();
            if !path.to_ascii_lowercase().ends_with(".gif") {
                return Err(format!("{path}: an animation is a .gif file"));
            }
            // The frames carry the view's title: the case's name and its overrides.
            let title = scene.map(|s| s.title.clone());
            Ok(Done::Exporting(export_animation(
                out,
                path,
                view,
                data.cloned(),
                title,
            )))
        }
        // The report reads the run's checks, which the app's panel passes: see files.rs.
        FileAction::ExportReport => {
            Err("the report is written from the app's run and its checks".into())
        }
        FileAction::ExportPng => {
            let scene = scene.ok_or("nothing to draw yet")?;
            let mut gpu = Headless::new().map_err(|e| e.to_string())?;
            let img =
                render_scene(&mut gpu, scene, view, EXPORT_SIZE).map_err(|e| e.to_string())?;
            write(&encode_png(&img))?;
            Ok(Done::Wrote(format!("wrote the view to {path}")))
        }
    }
}

/// Starts writing `out` to `path` as a GIF on a thread of its own, through the same code as
/// `linesail render --animation`: its instants one per millisecond, one view box (the shown
/// one if the view is panned or zoomed, else the whole run's).
#[cfg(not(target_arch = "wasm32"))]
fn export_animation(
    out: Outcome,
    path: &str,
    view: ViewControl,
    data: Option<crate::measured::Measured>,
    title: Option<String>,
) -> Export {
    use crate::render::animation::{write_gif, Animation};
    use crate::view::scene::{every_times, fit_run};
    use std::sync::atomic::{AtomicUsize, Ordering};
    let times = every_times(&out, 1.0 / ANIMATION_FPS);
    let done = std::sync::Arc::new(AtomicUsize::new(0));
    let (send, result) = std::sync::mpsc::channel();
    let export = Export {
        path: path.to_string(),
        total: times.len(),
        done: done.clone(),
        result,
    };
    let target = std::path::PathBuf::from(path);
    std::thread::Builder::new()
        .name("linesail-export".into())
        .spawn(move || {
            let control = ViewControl {
                view_box: Some(view.view_box.unwrap_or_else(|| fit_run(&out))),
                fit: None,
                ..view
            };
            let anim = Animation {
                outcome: &out,
                times: &times,
                control,
                size: ANIMATION_SIZE,
                delay: ANIMATION_DELAY,
                data: data.as_ref(),
                title: title.as_deref(),
            };
            let r = Headless::new()
                .map_err(|e| e.to_string())
                .and_then(|mut gpu| {
                    crate::files::write_atomic_with(&target, |w| {
                        write_gif(w, &mut gpu, &anim, |n| done.store(n, Ordering::Relaxed))
                            .map_err(std::io::Error::other)
                    })
                    .map_err(|e| format!("{e:#}"))
                });
            let _ = send.send(r);
        })
        .expect("the export thread starts");
    export
}
