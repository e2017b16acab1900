//! How the app starts a file action and takes in its result, and opens a file's text
//! (picked, dropped or recent). Native: the file dialog of
//! [`super::picker`] (the system's, or the window's own browser), then
//! [`super::dialogs::perform`]. Web: the browser's file picker, downloads, and the
//! screenshot the PNG export is cropped from.

use super::dialogs::FileAction;
#[cfg(not(target_arch = "wasm32"))]
use super::dialogs::{self, Done};
#[cfg(target_arch = "wasm32")]
use super::web;
use super::{LinesailApp, Status};
use crate::{case, measured};
use eframe::egui;
use eframe::egui::Ui;

impl LinesailApp {
    /// Starts a file action: the system's file dialog, or the window's own browser.
    #[cfg(not(target_arch = "wasm32"))]
    pub(super) fn begin(&mut self, action: FileAction, ctx: &egui::Context) {
        let dir = self
            .settings
            .recent_files
            .first()
            .and_then(|p| std::path::Path::new(p).parent())
            .filter(|d| d.is_dir())
            .map(std::path::Path::to_path_buf);
        self.platform.picker.begin(action, dir.as_deref(), ctx);
    }

    /// Starts a file action: the browser's picker or a download.
    #[cfg(target_arch = "wasm32")]
    pub(super) fn begin(&mut self, action: FileAction, ctx: &egui::Context) {
        let result = match action {
            FileAction::OpenCase => web::pick_file(ctx.clone(), ".ron,text/plain"),
            FileAction::OpenData => web::pick_file(ctx.clone(), ".csv,text/csv,text/plain"),
            FileAction::SaveCase => web::download(
                "linesail_case.ron",
                "text/plain",
                crate::case::to_ron(&self.case).as_bytes(),
            ),
            FileAction::ExportCsv => match &self.live.outcome {
                Some(o) => {
                    let mut bytes = Vec::new();
                    crate::export::write_csv(&mut bytes, o)
                        .map_err(|e| e.to_string())
                        .and_then(|_| web::download("linesail_history.csv", "text/csv", &bytes))
                }
                None => Err("the run has not finished yet".into()),
            },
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
                self.platform.screenshot = Some(slot);
                Ok(())
            }
        };
        if let Err(e) = result {
            self.status = Some(Status {
                text: e,
                error: true,
            });
        }
    }

    /// Takes in a file the browser delivered, or a screenshot to export.
    #[cfg(target_arch = "wasm32")]
    fn web_files(&mut self, ui: &Ui) {
        if let Some(got) = web::take_opened() {
            match got {
                Ok((name, text)) => self.open_text(&name, &text),
                Err(e) => {
                    self.status = Some(Status {
                        text: e,
                        error: true,
                    })
                }
            }
        }
        let shot = self
            .platform
            .screenshot
            .as_ref()
            .and_then(|s| s.lock().ok().and_then(|mut g| g.take()));
        if self.platform.screenshot.is_some() && shot.is_none() {
            // Keep frames coming until the screenshot lands.
            ui.ctx().request_repaint();
        }
        {
            if let Some(img) = shot {
                self.platform.screenshot = None;
                let ppp = ui.ctx().pixels_per_point();
                let rect = self.view_rect.unwrap_or(egui::Rect::EVERYTHING);
                let region = img.region(&rect, Some(ppp));
                let rgba = image::RgbaImage::from_raw(
                    region.size[0] as u32,
                    region.size[1] as u32,
                    region.pixels.iter().flat_map(|c| c.to_array()).collect(),
                );
                let result = rgba
                    .ok_or_else(|| "bad screenshot".to_string())
                    .and_then(|i| {
                        web::download(
                            "linesail_view.png",
                            "image/png",
                            &crate::export::encode_png(&i),
                        )
                    });
                if let Err(e) = result {
                    self.status = Some(Status {
                        text: e,
                        error: true,
                    });
                }
            }
        }
    }

    /// Takes in, at the start of a frame, what the platform delivered since the last one:
    /// on the web a file the browser read or a screenshot to export; nothing natively
    /// (a dialog's file arrives in [`LinesailApp::file_dialogs`]).
    pub(super) fn files_arrived(&mut self, ui: &Ui) {
        #[cfg(target_arch = "wasm32")]
        self.web_files(ui);
        #[cfg(not(target_arch = "wasm32"))]
        let _ = ui;
    }

    /// Draws the file dialog open, if any, carries out what it picked, and follows an
    /// animation export (native); nothing on the web, whose picker is the browser's.
    pub(super) fn file_dialogs(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.dialog(ctx);
            self.follow_export(ctx);
        }
        #[cfg(target_arch = "wasm32")]
        let _ = ctx;
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn dialog(&mut self, ctx: &egui::Context) {
        let picked = self.platform.picker.show(ctx);
        if let Some(note) = self.platform.picker.take_note() {
            self.status = Some(Status {
                text: note,
                error: false,
            });
        }
        if let Some((action, path)) = picked {
            self.perform(action, &path.to_string_lossy());
        }
    }

    /// Carries out a file action on a path chosen in a dialog, dropped on the window or
    /// picked from the recent files; a file opened is put first among the recent ones.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn perform(&mut self, action: FileAction, path: &str) {
        let scene = self.scene();
        let result = dialogs::perform(
            action,
            path,
            &self.case,
            self.live.outcome.as_ref(),
            scene.as_ref(),
            self.view,
            self.data.data(),
        );
        if result.is_ok() && action.opens() {
            self.settings.remember(path);
        }
        match result {
            Ok(Done::Opened(c, source)) => {
                self.status = Some(Status {
                    text: format!("opened {source}"),
                    error: false,
                });
                self.load(*c, source);
            }
            Ok(Done::Data(m)) => self.set_data(*m),
            Ok(Done::Wrote(msg)) => {
                self.status = Some(Status {
                    text: msg,
                    error: false,
                })
            }
            Ok(Done::Exporting(job)) => {
                self.status = Some(Status {
                    text: format!("exporting {} frames to {}", job.total, job.path),
                    error: false,
                });
                self.platform.export = Some(job);
            }
            Err(e) => {
                self.status = Some(Status {
                    text: e,
                    error: true,
                })
            }
        }
    }
}

impl LinesailApp {
    /// Follows an animation export: its progress on the status line, then its result.
    #[cfg(not(target_arch = "wasm32"))]
    fn follow_export(&mut self, ctx: &egui::Context) {
        let Some(job) = &self.platform.export else {
            return;
        };
        match job.result.try_recv() {
            Ok(r) => {
                self.status = Some(match r {
                    Ok(()) => Status {
                        text: format!("wrote {} frames to {}", job.total, job.path),
                        error: false,
                    },
                    Err(e) => Status {
                        text: format!("the animation failed: {e}"),
                        error: true,
                    },
                });
                self.platform.export = None;
            }
            Err(_) => {
                let n = job.done.load(std::sync::atomic::Ordering::Relaxed);
                self.status = Some(Status {
                    text: format!(
                        "exporting the animation: {n} of {} frames to {}",
                        job.total, job.path
                    ),
                    error: false,
                });
                ctx.request_repaint_after(web_time::Duration::from_millis(100));
            }
        }
    }

    /// Whether an animation export is under way.
    pub fn exporting(&self) -> bool {
        self.platform.exporting()
    }
}

impl LinesailApp {
    /// Opens a file's text by its name's extension: a `.csv` is measured data, a `.ron` a
    /// case. A bad file leaves what is loaded as it was and says why.
    pub fn open_text(&mut self, name: &str, text: &str) {
        let result = match FileAction::for_file(name) {
            Some(FileAction::OpenData) => {
                let got = measured::from_csv(text, name).map_err(|e| e.to_string());
                #[cfg(target_arch = "wasm32")]
                super::web::report_data(got.as_ref().map(|_| name).map_err(String::as_str));
                got.map(|m| self.set_data(m))
            }
            Some(_) => case::from_ron(text, name)
                .map(|c| {
                    self.status = Some(Status {
                        text: format!("opened {name}"),
                        error: false,
                    });
                    #[cfg(target_arch = "wasm32")]
                    super::web::show_case_name(&c.name);
                    self.load(c, name.to_string());
                })
                .map_err(|e| e.to_string()),
            None => Err(format!(
                "{name}: linesail opens .ron case files and .csv measured-data files"
            )),
        };
        if let Err(e) = result {
            self.status = Some(Status {
                text: e,
                error: true,
            });
        }
    }

    /// Opens the files dropped on the window this frame: by path on the desktop; in the
    /// browser their bytes are read in the background and arrive like a picked file.
    pub(super) fn take_dropped(&mut self, ui: &Ui) {
        let dropped = ui.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let name = f.path().to_string_lossy().into_owned();
            if FileAction::for_file(&name).is_none() {
                self.status = Some(Status {
                    text: format!(
                        "{name}: linesail opens .ron case files and .csv measured-data files"
                    ),
                    error: true,
                });
                continue;
            }
            #[cfg(not(target_arch = "wasm32"))]
            if let Some(action) = FileAction::for_file(&name) {
                self.perform(action, &name);
            }
            #[cfg(target_arch = "wasm32")]
            super::web::read_dropped(f, ui.ctx().clone());
        }
    }
}
