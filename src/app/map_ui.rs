//! The Map panel: the coarse line-sail map of the current case, drawn with the same chart as
//! `linesail map --png`, the smallest pilot factor without sail at the case's angle, and a
//! click on a cell loads that cell's case.

use super::LinesailApp;
use crate::charts;
use eframe::egui::{self, Ui};

/// The id of the app's map chart (see [`charts::map::plot_id`]).
pub const MAP_ID: &str = "app";

impl LinesailApp {
    pub(super) fn map_ui(&mut self, ui: &mut Ui) {
        ui.heading("Line-sail map");
        let (done, all) = self.map.progress();
        if done < all {
            ui.label(format!("computing: {done} of {all} runs"));
        } else {
            ui.label(format!("{all} runs of this case. Click a cell to load it."));
        }
        let Some(map) = self.map.map(&self.case) else {
            return;
        };
        if let Some(answers) = map.pilot_answers() {
            // The column nearest the case's angle of attack.
            let aoa = self.case.flight.aoa_deg;
            if let Some(a) = answers
                .iter()
                .min_by(|a, b| (a.at - aoa).abs().total_cmp(&(b.at - aoa).abs()))
            {
                let text = match (a.grid, a.interpolated) {
                    _ if done < all => String::new(),
                    (None, _) => format!(
                        "At {:.0} deg every pilot factor on the map sails.",
                        a.at
                    ),
                    (Some(g), Some(b)) => format!(
                        "At {:.0} deg: no line sail from pilot factor {g:.2} on the grid (the boundary at {b:.2}).",
                        a.at
                    ),
                    (Some(g), None) => format!("At {:.0} deg: no line sail from pilot factor {g:.2}.", a.at),
                };
                if !text.is_empty() {
                    ui.label(text);
                }
            }
        }
        let height = (ui.available_width() * 1.1).min(ui.available_height());
        let mut clicked = None;
        ui.allocate_ui(egui::vec2(ui.available_width(), height), |ui| {
            clicked = charts::map::show(
                ui,
                MAP_ID,
                "max overshoot (ft); white: the line-sail boundary; red: this case",
                &map,
                &[],
            );
        });
        if let Some(i) = clicked {
            if let Ok(c) = map.spec.case(&self.case, i) {
                self.set_case(c);
            }
        }
    }
}
