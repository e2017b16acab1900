//! Measured data in the app: opening a data file (or a case) from its text, the comparison
//! with the run shown, and its section of the left panel.

use super::dialogs::FileAction;
use super::{LinesailApp, Status};
use crate::case;
use crate::measured::{self, Comparison, Measured};
use eframe::egui::{self, Ui};

impl LinesailApp {
    /// The measured data shown over the model, if any.
    pub fn data(&self) -> Option<&Measured> {
        self.data.as_ref()
    }

    /// Shows `data` over the model from now on (it replaces any shown before).
    pub fn set_data(&mut self, data: Measured) {
        self.status = Some(Status {
            text: format!(
                "opened {}: {} film points in {} frames, {} measured histories, {} event times",
                data.name,
                data.point_count(),
                data.frames.len(),
                data.histories.len(),
                data.events.len()
            ),
            error: false,
        });
        self.data = Some(data);
        self.comparison = None;
    }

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

    /// The comparison of the finished run with the data (computed once per run).
    pub fn comparison(&mut self) -> Option<&Comparison> {
        let data = self.data.as_ref()?;
        let out = self.live.outcome.as_ref()?;
        if self
            .comparison
            .as_ref()
            .is_none_or(|(g, _)| *g != self.live.generation)
        {
            let c = measured::compare(data, &out.timeline, &out.case);
            self.comparison = Some((self.live.generation, c));
        }
        self.comparison.as_ref().map(|(_, c)| c)
    }

    /// The left panel's section: the data file, the shown frame's fit and the whole
    /// comparison.
    pub(super) fn data_section(&mut self, ui: &mut Ui) {
        let Some(name) = self.data.as_ref().map(|d| d.name.clone()) else {
            return;
        };
        ui.separator();
        ui.horizontal(|ui| {
            ui.heading("Measured data");
            if ui.button("Close data").clicked() {
                self.data = None;
                self.comparison = None;
            }
        });
        if self.data.is_none() {
            return;
        }
        ui.label(&name);
        let t = self.time.t_s;
        let frame_t = self
            .data
            .as_ref()
            .and_then(|d| d.nearest_frame(t))
            .map(|f| f.t_s);
        let Some(cmp) = self.comparison() else {
            ui.label("waiting for the run to finish...");
            return;
        };
        let mut rows = Vec::new();
        if let Some(ft) = frame_t {
            rows.push(match cmp.frame(ft) {
                Some(f) => f.row(),
                None => (
                    format!("film frame {ft:.3} s"),
                    "after the run's end".to_string(),
                ),
            });
        }
        rows.extend(cmp.rows());
        egui::Grid::new("measured")
            .striped(true)
            .num_columns(2)
            .show(ui, |ui| {
                for (k, v) in rows {
                    ui.label(k);
                    ui.add(egui::Label::new(v).wrap());
                    ui.end_row();
                }
            });
    }
}
