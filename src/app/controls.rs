//! The left panel: the sliders (one per entry of the case's slider table), the node-load
//! picker, the summary with its resolution check and rounding floor, and the field editor.
//! It owns the editor's state; what it changes in the case it returns as an [`Action`] for
//! the app to apply.

use super::live::LiveRun;
use super::{editor, summary, Action, Status};
use crate::case::{self, Case, NodeLoad, SLIDERS};
use crate::sim::Summary;
use eframe::egui::{self, Ui};

/// The left panel's state.
#[derive(Debug, Default)]
pub struct ControlsPanel {
    editor: editor::EditorState,
}

/// What the left panel shows of the run: the live run, how long after the change it was
/// first drawn, and the pinned baseline's summary.
pub struct RunShown<'a> {
    /// The run of the case shown, with its check and probe.
    pub live: &'a LiveRun,
    /// Wall time from the last change to the frame that first drew its whole deployment.
    pub shown_after: Option<web_time::Duration>,
    /// The other run's column name and summary: the pinned baseline's, or the Compare
    /// run's.
    pub baseline: Option<(&'a str, &'a Summary)>,
}

impl ControlsPanel {
    /// Draws the panel for `case` and `run`. `editor_open` is the editor's default
    /// state. An edit of the case comes back as [`Action::SetCase`], an edit the case
    /// refuses as [`Action::Status`].
    pub fn show(
        &mut self,
        ui: &mut Ui,
        case: &Case,
        run: RunShown<'_>,
        editor_open: bool,
    ) -> Option<Action> {
        let mut action = None;
        ui.heading("Case");
        ui.label(&case.name);
        let mut edited = case.clone();
        let mut changed = false;
        for sl in SLIDERS {
            let mut v = (sl.get)(&edited);
            let suffix = if sl.unit.is_empty() {
                String::new()
            } else {
                format!(" {}", sl.unit)
            };
            let s = egui::Slider::new(&mut v, sl.range.0..=sl.range.1)
                .text(sl.label)
                .suffix(suffix)
                .logarithmic(sl.logarithmic);
            let hover = if sl.unit.is_empty() {
                sl.path.to_string()
            } else {
                format!("{} ({})", sl.path, sl.unit)
            };
            if ui.add(s).on_hover_text(hover).changed() {
                (sl.set)(&mut edited, v);
                changed = true;
            }
        }
        let scheme = edited.aero.node_load;
        egui::ComboBox::from_label("node load")
            .selected_text(scheme.name())
            .show_ui(ui, |ui| {
                for option in NodeLoad::ALL {
                    ui.selectable_value(&mut edited.aero.node_load, option, option.name());
                }
            })
            .response
            .on_hover_text(
                "aero.node_load: how the lines' aerodynamic load is lumped onto nodes. \
                 centred and segment converge with node count; paper is the paper's own scheme",
            );
        changed |= edited.aero.node_load != scheme;
        if changed {
            action = Some(match case::validate(&edited) {
                Ok(()) => Action::SetCase(Box::new(edited)),
                Err(e) => Action::Status(Status {
                    text: e.to_string(),
                    error: true,
                }),
            });
        }
        ui.separator();
        ui.heading("Summary");
        let live = run.live;
        let run_text = if live.running() {
            format!("running... {:.0} %", live.fraction * 100.0)
        } else if let (Some(d), Some(shown)) = (live.elapsed, run.shown_after) {
            format!(
                "run took {:.1} ms; shown {:.1} ms after the change",
                d.as_secs_f64() * 1000.0,
                shown.as_secs_f64() * 1000.0
            )
        } else {
            "run failed".into()
        };
        ui.label(run_text);
        summary::show(
            ui,
            live.outcome.as_ref().map(|o| &o.summary),
            summary::Checks {
                nodes: live.check.as_ref(),
                step: live.check_step.as_ref(),
            },
            live.probe.as_ref(),
            run.baseline,
        );
        ui.separator();
        egui::CollapsingHeader::new("All case fields")
            .default_open(editor_open)
            .show(ui, |ui| {
                if let Some(c) = editor::show(ui, case, &mut self.editor) {
                    action = Some(Action::SetCase(Box::new(c)));
                }
            });
        action
    }
}
