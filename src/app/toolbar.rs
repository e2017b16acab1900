//! The toolbar: the case picker, the file buttons, the recent files, reset, overlay, baseline,
//! plots and map switches, and the status line under it. It is the app's own chrome: what
//! it changes is the app's (the case loaded, the settings, the baseline).

use super::dialogs::FileAction;
use super::{LinesailApp, Status};
use crate::case;
use eframe::egui::{self, Ui};

impl LinesailApp {
    pub(super) fn toolbar(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let mut pick = None;
            egui::ComboBox::from_label("built-in cases")
                .selected_text(format!("case: {}", self.source))
                .show_ui(ui, |ui| {
                    for b in case::BUILTIN {
                        if ui
                            .selectable_label(self.source == b.name, b.name)
                            .on_hover_text(b.title)
                            .clicked()
                        {
                            pick = Some(b.name);
                        }
                    }
                });
            if let Some(name) = pick {
                match case::builtin(name) {
                    Ok(c) => self.load(c, name.to_string()),
                    Err(e) => {
                        self.status = Some(Status {
                            text: e.to_string(),
                            error: true,
                        })
                    }
                }
            }
            let actions: &[FileAction] = &[
                FileAction::OpenCase,
                FileAction::OpenData,
                FileAction::SaveCase,
                FileAction::ExportPng,
                FileAction::ExportCsv,
                // The animation needs the off-screen renderer: native only.
                #[cfg(not(target_arch = "wasm32"))]
                FileAction::ExportAnimation,
            ];
            for &action in actions {
                if ui.button(format!("{}...", action.title())).clicked() {
                    self.begin(action, ui.ctx());
                }
            }
            #[cfg(not(target_arch = "wasm32"))]
            self.recent_menu(ui);
            #[cfg(target_arch = "wasm32")]
            if ui
                .button("Copy link")
                .on_hover_text("A link that opens this case: the case is in the address")
                .clicked()
            {
                self.status = Some(match super::web::link_to(&self.case) {
                    Ok(url) => {
                        ui.ctx().copy_text(url.clone());
                        Status {
                            text: format!("link copied ({} characters); the address bar has it too", url.len()),
                            error: false,
                        }
                    }
                    Err(e) => Status {
                        text: format!("no link: {e}"),
                        error: true,
                    },
                });
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to the case as loaded")
                .clicked()
            {
                let c = self.original.clone();
                self.set_case(c);
            }
            ui.separator();
            ui.checkbox(&mut self.settings.overlay, "Overlay")
                .on_hover_text("Instants every 0.05 s up to now (Fig. 11)");
            if ui
                .button("Pin baseline")
                .on_hover_text("Keep this run, faded, under the next ones")
                .clicked()
            {
                self.baseline = self.live.outcome.clone();
            }
            if self.baseline.is_some() && ui.button("Clear baseline").clicked() {
                self.baseline = None;
            }
            ui.checkbox(&mut self.settings.show_plots, "Plots");
            ui.checkbox(&mut self.settings.show_map, "Map")
                .on_hover_text("A coarse line-sail map of this case over angle of attack and pilot factor, computed after each run; click a cell to load it");
            ui.separator();
            ui.weak(&self.adapter)
                .on_hover_text("The graphics backend drawing this window");
        });
        if let Some(s) = &self.status {
            let color = if s.error {
                ui.visuals().error_fg_color
            } else {
                ui.visuals().text_color()
            };
            ui.colored_label(color, &s.text);
        }
    }
}

impl LinesailApp {
    /// The Recent menu: case and data files opened before, newest first.
    #[cfg(not(target_arch = "wasm32"))]
    fn recent_menu(&mut self, ui: &mut Ui) {
        let mut open = None;
        ui.menu_button("Recent", |ui| {
            if self.settings.recent_files.is_empty() {
                ui.weak("no files opened yet");
            }
            for p in &self.settings.recent_files {
                if ui.button(p).clicked() {
                    open = Some(p.clone());
                    ui.close();
                }
            }
        });
        if let Some(p) = open {
            match FileAction::for_file(&p) {
                Some(action) => self.perform(action, &p),
                None => {
                    self.status = Some(Status {
                        text: format!("{p}: not a .ron case or .csv data file"),
                        error: true,
                    })
                }
            }
        }
    }
}
