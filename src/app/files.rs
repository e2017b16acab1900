//! The file actions' panel: it owns their state (natively the file dialog of
//! [`super::picker`] and an animation export under way; on the web the screenshot a PNG
//! export is cropped from), starts an action, takes in what the platform delivered, and
//! returns what that changes of the app as [`Action`]s, like the other panels. Natively
//! the action itself is [`super::dialogs::perform`]; on the web the browser's picker and
//! downloads stand in for it.

use super::dialogs::FileAction;
#[cfg(not(target_arch = "wasm32"))]
use super::dialogs::{self, Done};
#[cfg(target_arch = "wasm32")]
use super::web;
use super::{Action, Status};
use crate::case::Case;
use crate::measured::Measured;
use crate::sim::Outcome;
use crate::view::{Scene, ViewControl};
use crate::{case, measured};
use eframe::egui;

/// A screenshot on its way, for the web's PNG export: the browser fills the slot.
#[cfg(target_arch = "wasm32")]
type Screenshot = std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>;

/// What a file action reads of the app: what is shown now. The web's actions (the
/// browser's picker, downloads, a screenshot) read only the case and the run.
#[cfg_attr(target_arch = "wasm32", allow(dead_code))]
pub struct Shown<'a> {
    /// The case being shown.
    pub case: &'a Case,
    /// The finished run, if it has finished.
    pub outcome: Option<&'a Outcome>,
    /// What the view draws now (the PNG and animation exports draw it).
    pub scene: Option<&'a Scene>,
    /// The view's pan and zoom.
    pub view: ViewControl,
    /// The measured data drawn over the model, if any.
    pub data: Option<&'a Measured>,
    /// The recent files, newest first (a dialog opens in the newest one's folder).
    pub recent: &'a [String],
    /// The run shown, with its checks (the report reads them).
    pub live: &'a super::live::LiveRun,
    /// The case as opened, before the app's controls changed it.
    pub original: &'a Case,
}

/// The file actions' state.
pub struct FilesPanel {
    /// The file dialogs: the system's, or the window's own browser.
    #[cfg(not(target_arch = "wasm32"))]
    pub picker: super::picker::Picker,
    /// An animation export under way.
    #[cfg(not(target_arch = "wasm32"))]
    export: Option<dialogs::Export>,
    /// A screenshot asked for, to export the view as PNG: it lands here.
    #[cfg(target_arch = "wasm32")]
    screenshot: Option<Screenshot>,
    /// What the browser's picker was opened for (a case to open, or to compare with).
    #[cfg(target_arch = "wasm32")]
    picking: Option<FileAction>,
}

impl Default for FilesPanel {
    /// Native: the window's own file browser until [`FilesPanel::detect_dialogs`] finds the
    /// system's.
    fn default() -> Self {
        Self {
            #[cfg(not(target_arch = "wasm32"))]
            picker: super::picker::Picker::new(super::picker::Backend::InApp),
            #[cfg(not(target_arch = "wasm32"))]
            export: None,
            #[cfg(target_arch = "wasm32")]
            screenshot: None,
            #[cfg(target_arch = "wasm32")]
            picking: None,
        }
    }
}

fn error(text: String) -> Action {
    Action::Status(Status { text, error: true })
}

fn note(text: String) -> Action {
    Action::Status(Status { text, error: false })
}

impl FilesPanel {
    /// Takes the system's file dialogs where the desktop offers them (native; the browser
    /// has its own picker).
    pub fn detect_dialogs(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.picker.backend = super::picker::Backend::detect();
        }
    }

    /// Whether an animation export is under way (never on the web, which has none).
    pub fn exporting(&self) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        return self.export.is_some();
        #[cfg(target_arch = "wasm32")]
        return false;
    }

    /// Starts a file action: the system's file dialog or the window's own browser, in the
    /// newest recent file's folder.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn begin(&mut self, action: FileAction, shown: &Shown, ctx: &egui::Context) -> Vec<Action> {
        let dir = shown
            .recent
            .first()
            .and_then(|p| std::path::Path::new(p).parent())
            .filter(|d| d.is_dir());
        self.picker.begin(action, dir, ctx);
        Vec::new()
    }

    /// Starts a file action: the browser's picker or a download.
    #[cfg(target_arch = "wasm32")]
    pub fn begin(&mut self, action: FileAction, shown: &Shown, ctx: &egui::Context) -> Vec<Action> {
        let result = match action {
            FileAction::OpenCase | FileAction::CompareCase => {
                self.picking = Some(action);
                web::pick_file(ctx.clone(), ".ron,text/plain")
            }
            FileAction::OpenData => web::pick_file(ctx.clone(), ".csv,text/csv,text/plain"),
            FileAction::SaveCase => web::download(
                "linesail_case.ron",
                "text/plain",
                case::to_ron(shown.case).as_bytes(),
            ),
            FileAction::ExportCsv => match shown.outcome {
                Some(o) => {
                    let mut bytes = Vec::new();
                    crate::export::write_csv(&mut bytes, o)
                        .map_err(|e| e.to_string())
                        .and_then(|_| web::download("linesail_history.csv", "text/csv", &bytes))
                }
                None => Err("the run has not finished yet".into()),
            },
            // The page is built in a Web Worker of its own module (index.html): the main
            // module has no room for the page builder (docs/guide/report.md).
            FileAction::ExportReport => {
                return match shown.outcome {
                    None => vec![error("the run has not finished yet".into())],
                    Some(_) => match web::report(shown.case, shown.original, shown.data) {
                        Ok(()) => vec![note(
                            "writing the report in a worker: the case and its checks rerun there, and it downloads when done".into(),
                        )],
                        Err(e) => vec![error(e)],
                    },
                };
            }
            FileAction::ExportAnimation => {
                Err("Export animation needs the desktop app's off-screen renderer (or `linesail render --animation`)".into())
            }
            FileAction::ExportPng => {
                let slot = std::sync::Arc::new(std::sync::Mutex::new(None));
                let fill = slot.clone();
                let wake = ctx.clone();
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
                    egui::ScreenshotCallback::new(move |img| {
                        if let Ok(mut s) = fill.lock() {
                            *s = Some(img);
                        }
                        wake.request_repaint();
                    }),
                ));
                self.screenshot = Some(slot);
                Ok(())
            }
        };
        result.err().map(error).into_iter().collect()
    }

    /// Carries out a file action on a path chosen in a dialog, dropped on the window or
    /// picked from the recent files; a file opened is put first among the recent ones.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn perform(&mut self, action: FileAction, path: &str, shown: &Shown) -> Vec<Action> {
        let result = if action == FileAction::ExportReport {
            export_report(path, shown)
        } else {
            dialogs::perform(
                action,
                path,
                shown.case,
                shown.outcome,
                shown.scene,
                shown.view,
                shown.data,
            )
        };
        let mut out = Vec::new();
        if result.is_ok() && action.opens() {
            out.push(Action::Remember(path.to_string()));
        }
        out.extend(match result {
            Ok(Done::Opened(c, source)) => {
                vec![note(format!("opened {source}")), Action::Open(c, source)]
            }
            Ok(Done::Compared(c, source)) => vec![
                note(format!("comparing with {source}")),
                Action::Compare(Some(super::compare::With::Case(c))),
            ],
            Ok(Done::Data(m)) => vec![Action::ShowData(m)],
            Ok(Done::Wrote(msg)) => vec![note(msg)],
            Ok(Done::Exporting(job)) => {
                let msg = format!("exporting {} frames to {}", job.total, job.path);
                self.export = Some(job);
                vec![note(msg)]
            }
            Err(e) => vec![error(e)],
        });
        out
    }

    /// Takes in what the platform delivered since the last frame and draws what is open:
    /// natively the file dialog (what it picked comes back as [`Action::Perform`]) and an
    /// animation export's progress; on the web a file the browser read, or a screenshot
    /// to crop and download.
    /// `view_rect` is where the view was drawn, points (the web's PNG export crops to it).
    pub fn show(&mut self, ctx: &egui::Context, view_rect: Option<egui::Rect>) -> Vec<Action> {
        let mut out = Vec::new();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = view_rect;
            let picked = self.picker.show(ctx);
            out.extend(self.picker.take_note().map(note));
            out.extend(picked.map(|(a, p)| Action::Perform(a, p.to_string_lossy().into_owned())));
            out.extend(self.follow_export(ctx));
        }
        #[cfg(target_arch = "wasm32")]
        {
            if let Some(got) = web::take_opened() {
                let compare = self.picking.take() == Some(FileAction::CompareCase);
                match got {
                    Ok((name, text)) if compare => out.push(match case::from_ron(&text, &name) {
                        Ok(c) => Action::Compare(Some(super::compare::With::Case(Box::new(c)))),
                        Err(e) => error(e.to_string()),
                    }),
                    Ok((name, text)) => out.extend(open_text(&name, &text)),
                    Err(e) => out.push(error(e)),
                }
            }
            out.extend(self.screenshot_arrived(ctx, view_rect));
        }
        out
    }

    /// Follows an animation export: its progress on the status line, then its result.
    #[cfg(not(target_arch = "wasm32"))]
    fn follow_export(&mut self, ctx: &egui::Context) -> Option<Action> {
        let job = self.export.as_ref()?;
        match job.result.try_recv() {
            Ok(r) => {
                let done = match r {
                    Ok(()) => note(format!("wrote {} frames to {}", job.total, job.path)),
                    Err(e) => error(format!("the animation failed: {e}")),
                };
                self.export = None;
                Some(done)
            }
            Err(_) => {
                let n = job.done.load(std::sync::atomic::Ordering::Relaxed);
                ctx.request_repaint_after(web_time::Duration::from_millis(100));
                Some(note(format!(
                    "exporting the animation: {n} of {} frames to {}",
                    job.total, job.path
                )))
            }
        }
    }

    /// Crops a screenshot that landed to the view and downloads it as PNG.
    #[cfg(target_arch = "wasm32")]
    fn screenshot_arrived(
        &mut self,
        ctx: &egui::Context,
        view_rect: Option<egui::Rect>,
    ) -> Option<Action> {
        let slot = self.screenshot.as_ref()?;
        let Some(img) = slot.lock().ok().and_then(|mut g| g.take()) else {
            // Keep frames coming until the screenshot lands.
            ctx.request_repaint();
            return None;
        };
        self.screenshot = None;
        let rect = view_rect.unwrap_or(egui::Rect::EVERYTHING);
        let region = img.region(&rect, Some(ctx.pixels_per_point()));
        image::RgbaImage::from_raw(
            region.size[0] as u32,
            region.size[1] as u32,
            region.pixels.iter().flat_map(|c| c.to_array()).collect(),
        )
        .ok_or_else(|| "bad screenshot".to_string())
        .and_then(|i| {
            web::download(
                "linesail_view.png",
                "image/png",
                &crate::export::encode_png(&i),
            )
        })
        .err()
        .map(error)
    }
}

/// Opens a file's text by its name's extension: a `.csv` is measured data, a `.ron` a
/// case. A bad file leaves what is loaded as it was and says why.
pub fn open_text(name: &str, text: &str) -> Vec<Action> {
    match FileAction::for_file(name) {
        Some(FileAction::OpenData) => {
            let got = measured::from_csv(text, name).map_err(|e| e.to_string());
            #[cfg(target_arch = "wasm32")]
            {
                web::report_data(got.as_ref().map(|_| name).map_err(String::as_str));
                if got.is_ok() {
                    web::keep_data_text(name, text);
                }
            }
            match got {
                Ok(m) => vec![Action::ShowData(Box::new(m))],
                Err(e) => vec![error(e)],
            }
        }
        Some(_) => match case::from_ron(text, name) {
            Ok(c) => {
                #[cfg(target_arch = "wasm32")]
                web::show_case_name(&c.name);
                vec![
                    note(format!("opened {name}")),
                    Action::Open(Box::new(c), name.to_string()),
                ]
            }
            Err(e) => vec![error(e.to_string())],
        },
        None => vec![error(not_a_file_we_open(name))],
    }
}

fn not_a_file_we_open(name: &str) -> String {
    format!("{name}: linesail opens .ron case files and .csv measured-data files")
}

/// Opens the files dropped on the window this frame: by path on the desktop (as
/// [`Action::Perform`]); in the browser their bytes are read in the background and arrive
/// like a picked file.
pub fn dropped(ui: &egui::Ui) -> Vec<Action> {
    let mut out = Vec::new();
    for f in ui.input(|i| i.raw.dropped_files.clone()) {
        let name = f.path().to_string_lossy().into_owned();
        let Some(action) = FileAction::for_file(&name) else {
            out.push(error(not_a_file_we_open(&name)));
            continue;
        };
        #[cfg(not(target_arch = "wasm32"))]
        out.push(Action::Perform(action, name));
        #[cfg(target_arch = "wasm32")]
        {
            let _ = action;
            web::read_dropped(f, ui.ctx().clone());
        }
    }
    out
}

/// Writes the shown run's report to `path` (whole or not at all).
#[cfg(not(target_arch = "wasm32"))]
fn export_report(path: &str, shown: &Shown) -> Result<Done, String> {
    let started = std::time::Instant::now();
    let page = super::report::page(shown.live, shown.original, shown.data, || {
        crate::document::Provenance::here(
            super::report::COMMAND.into(),
            started.elapsed().as_secs_f64(),
        )
    })?;
    crate::files::write_atomic(std::path::Path::new(path), page.as_bytes())
        .map_err(|e| format!("{e:#}"))?;
    Ok(Done::Wrote(format!("wrote the report to {path}")))
}
