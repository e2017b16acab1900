//! How the app starts a file action and takes in its result. Native: a small window where
//! the path is typed, then [`super::dialogs::perform`]. Web: the browser's file picker,
//! downloads, and the screenshot the PNG export is cropped from.

use super::dialogs::FileAction;
#[cfg(not(target_arch = "wasm32"))]
use super::dialogs::{self, Done, FileDialog};
#[cfg(target_arch = "wasm32")]
use super::web;
use super::{LinesailApp, Status};
#[cfg(target_arch = "wasm32")]
use crate::case;
use eframe::egui;
#[cfg(not(target_arch = "wasm32"))]
use eframe::egui::Key;
#[cfg(target_arch = "wasm32")]
use eframe::egui::Ui;

impl LinesailApp {
    /// Starts a file action: a path dialog on native.
    #[cfg(not(target_arch = "wasm32"))]
    pub(super) fn begin(&mut self, action: FileAction, _ctx: &egui::Context) {
        self.dialog = Some(FileDialog {
            action,
            path: action.default_path().to_string(),
        });
    }

    /// Starts a file action: the browser's picker or a download.
    #[cfg(target_arch = "wasm32")]
    pub(super) fn begin(&mut self, action: FileAction, ctx: &egui::Context) {
        let result = match action {
            FileAction::OpenCase => web::pick_case_file(ctx.clone()),
            FileAction::SaveCase => web::download(
                "linesail_case.ron",
                "text/plain",
                case::to_ron(&self.case).as_bytes(),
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
                self.screenshot = Some(slot);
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
    pub(super) fn web_files(&mut self, ui: &Ui) {
        if let Some(got) = web::take_opened() {
            match got.and_then(|(name, text)| {
                case::from_ron(&text, &name)
                    .map(|c| (c, name))
                    .map_err(|e| e.to_string())
            }) {
                Ok((c, name)) => {
                    self.status = Some(Status {
                        text: format!("opened {name}"),
                        error: false,
                    });
                    web::show_case_name(&c.name);
                    self.load(c, name);
                }
                Err(e) => {
                    self.status = Some(Status {
                        text: e,
                        error: true,
                    })
                }
            }
        }
        let shot = self
            .screenshot
            .as_ref()
            .and_then(|s| s.lock().ok().and_then(|mut g| g.take()));
        if self.screenshot.is_some() && shot.is_none() {
            // Keep frames coming until the screenshot lands.
            ui.ctx().request_repaint();
        }
        {
            if let Some(img) = shot {
                self.screenshot = None;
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

    #[cfg(target_arch = "wasm32")]
    pub(super) fn dialog(&mut self, _ctx: &egui::Context) {}

    #[cfg(not(target_arch = "wasm32"))]
    pub(super) fn dialog(&mut self, ctx: &egui::Context) {
        let Some(d) = &mut self.dialog else {
            return;
        };
        let mut open = true;
        let mut go = false;
        egui::Window::new(d.action.title())
            .collapsible(false)
            .open(&mut open)
            .show(ctx, |ui| {
                ui.label("File path:");
                let r = ui.add(egui::TextEdit::singleline(&mut d.path).desired_width(360.0));
                go = r.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter));
                if ui.button("OK").clicked() {
                    go = true;
                }
            });
        if go {
            let d = self.dialog.take().expect("open");
            let scene = self.scene();
            match dialogs::perform(
                d.action,
                &d.path,
                &self.case,
                self.live.outcome.as_ref(),
                scene.as_ref(),
                self.view,
            ) {
                Ok(Done::Opened(c, source)) => {
                    self.status = Some(Status {
                        text: format!("opened {source}"),
                        error: false,
                    });
                    self.load(*c, source);
                }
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
                    self.export = Some(job);
                }
                Err(e) => {
                    self.status = Some(Status {
                        text: e,
                        error: true,
                    })
                }
            }
        } else if !open {
            self.dialog = None;
        }
    }
}

impl LinesailApp {
    /// Follows an animation export: its progress on the status line, then its result.
    #[cfg(not(target_arch = "wasm32"))]
    pub(super) fn follow_export(&mut self, ctx: &egui::Context) {
        let Some(job) = &self.export else {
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
                self.export = None;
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
        #[cfg(not(target_arch = "wasm32"))]
        return self.export.is_some();
        #[cfg(target_arch = "wasm32")]
        return false;
    }
}
