//! The measured-data panel: the data shown over the model, its comparison with the run
//! shown (computed once per run), and its section of the left panel. It owns that state;
//! opening a file is a file action (`files.rs`), which hands the data to [`DataPanel::set`].

use super::Status;
use crate::measured::{self, Comparison, Measured};
use crate::sim::Outcome;
use eframe::egui::{self, Ui};

/// The panel's state: the data, and its comparison with one run.
#[derive(Debug, Default)]
pub struct DataPanel {
    /// Measured data drawn over the model.
    data: Option<Measured>,
    /// The comparison of the data with the run of this generation.
    comparison: Option<(u64, Comparison)>,
}

impl DataPanel {
    /// The measured data shown over the model, if any.
    pub fn data(&self) -> Option<&Measured> {
        self.data.as_ref()
    }

    /// Shows `data` from now on (it replaces any shown before); the status line's message.
    pub fn set(&mut self, data: Measured) -> Status {
        let status = Status {
            text: format!(
                "opened {}: {} film points in {} frames, {} measured histories, {} event times",
                data.name,
                data.point_count(),
                data.frames.len(),
                data.histories.len(),
                data.events.len()
            ),
            error: false,
        };
        self.data = Some(data);
        self.comparison = None;
        status
    }

    /// The comparison of `outcome`, the finished run of `generation`, with the data.
    pub fn comparison(
        &mut self,
        generation: u64,
        outcome: Option<&Outcome>,
    ) -> Option<&Comparison> {
        let data = self.data.as_ref()?;
        let out = outcome?;
        if self
            .comparison
            .as_ref()
            .is_none_or(|(g, _)| *g != generation)
        {
            let c = measured::compare(data, &out.timeline, &out.case);
            self.comparison = Some((generation, c));
        }
        self.comparison.as_ref().map(|(_, c)| c)
    }

    /// The left panel's section: the data file, the fit of the film frame nearest `t_s` and
    /// the whole comparison with `outcome` (the run of `generation`, once it has finished).
    pub fn show(&mut self, ui: &mut Ui, t_s: f64, generation: u64, outcome: Option<&Outcome>) {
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
        let frame_t = self
            .data
            .as_ref()
            .and_then(|d| d.nearest_frame(t_s))
            .map(|f| f.t_s);
        let Some(cmp) = self.comparison(generation, outcome) else {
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
