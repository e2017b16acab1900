//! Open, save and export. On native the user types a path; the web build (which has the
//! browser's file picker and downloads instead) replaces this file's `perform`.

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
    /// Write the current case as RON.
    SaveCase,
    /// Write the view as PNG.
    ExportPng,
    /// Write the time history as CSV.
    ExportCsv,
}

impl FileAction {
    /// Window title.
    pub fn title(self) -> &'static str {
        match self {
            FileAction::OpenCase => "Open case",
            FileAction::SaveCase => "Save case as",
            FileAction::ExportPng => "Export PNG",
            FileAction::ExportCsv => "Export CSV",
        }
    }

    /// The path offered first.
    pub fn default_path(self) -> &'static str {
        match self {
            FileAction::OpenCase => "cases/f111.ron",
            FileAction::SaveCase => "linesail_case.ron",
            FileAction::ExportPng => "linesail_view.png",
            FileAction::ExportCsv => "linesail_history.csv",
        }
    }
}

/// An open dialog: its action and the path typed so far.
#[derive(Debug, Clone, PartialEq)]
pub struct FileDialog {
    /// What it does.
    pub action: FileAction,
    /// The path.
    pub path: String,
}

/// What an action did.
pub enum Done {
    /// A case was opened: the case and its source.
    Opened(Box<Case>, String),
    /// Something was written: a message for the status line.
    Wrote(String),
}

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
) -> Result<Done, String> {
    let p = std::path::Path::new(path);
    let write = |bytes: &[u8]| crate::files::write_atomic(p, bytes).map_err(|e| format!("{e:#}"));
    match action {
        FileAction::OpenCase => {
            let text =
                std::fs::read_to_string(p).map_err(|e| format!("cannot read {path}: {e}"))?;
            let c = from_ron(&text, path).map_err(|e| match e {
                crate::CaseError::Invalid { .. } => format!("{path}: {e}"),
                other => other.to_string(),
            })?;
            Ok(Done::Opened(Box::new(c), path.to_string()))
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
