//! Compare: a second case run beside the live one on a stepper of its own (the same seam),
//! drawn in a view of its own under the live one at the same time and framing, overlaid in
//! the plots in a second colour, and set beside the live run in the summary with the
//! difference (docs/guide/app.md, "Compare"). The panel owns its menu's draft and the
//! second run.

use super::live::LiveRun;
use super::runner::Stepper;
use super::Status;
use crate::case::{self, Case};
use eframe::egui::{self, Ui};

/// The label of the Compare menu (tests find it by this).
pub const MENU: &str = "Compare";
/// The label of the menu's "the live case with one field changed" entry.
pub const CHANGED_LABEL: &str = "this case with";
/// The label of the menu's case-file entry.
pub const FILE_LABEL: &str = "a case file...";

/// What the menu asked for.
#[derive(Debug, Clone, PartialEq)]
pub enum Choice {
    /// Compare with this.
    With(With),
    /// Pick a case file to compare with (the file actions' dialog or picker).
    File,
    /// Stop comparing.
    Stop,
}

/// What the second case is.
#[derive(Debug, Clone, PartialEq)]
pub enum With {
    /// A built-in case, by name.
    Builtin(String),
    /// The live case with one field changed, `path=value` (it follows the live case).
    Changed(String),
    /// A case of its own (a file, or a link's).
    Case(Box<Case>),
}

impl With {
    /// Its name in the summary and the plots.
    pub fn label(&self) -> String {
        match self {
            With::Builtin(n) => n.clone(),
            With::Changed(set) => format!("with {set}"),
            With::Case(c) => c.name.clone(),
        }
    }

    /// The second case, given the live one.
    pub fn case(&self, live: &Case) -> Result<Case, String> {
        match self {
            With::Builtin(n) => case::builtin(n).map_err(|e| e.to_string()),
            With::Case(c) => Ok((**c).clone()),
            With::Changed(set) => {
                let (path, value) = set.split_once('=').ok_or_else(|| {
                    format!("`{set}`: give PATH=VALUE, e.g. aero.node_load=paper")
                })?;
                let mut c = case::with_overrides(live, [(path.trim(), value.trim())])
                    .map_err(|e| e.to_string())?;
                c.name = format!("{}, {}", live.name, self.label());
                Ok(c)
            }
        }
    }
}

/// The second run.
pub struct CompareRun {
    /// What it is.
    pub with: With,
    /// Its run, as it comes in.
    pub live: LiveRun,
    stepper: Box<dyn Stepper>,
    generation: u64,
    /// Whether its view has been drawn whole (the web page's check is told once).
    pub drawn: bool,
}

impl CompareRun {
    /// Polls its stepper; whether anything arrived.
    pub fn poll(&mut self) -> bool {
        let mut any = false;
        for u in self.stepper.poll() {
            any |= self.live.absorb(u);
        }
        any
    }

    /// Whether it needs frames while its run comes in: not where its stepper wakes the app
    /// when there is news.
    pub fn needs_frames(&self) -> bool {
        self.live.busy() && !self.stepper.wakes()
    }
}

/// The Compare menu's state and the second run.
#[derive(Default)]
pub struct ComparePanel {
    /// The run, while comparing.
    pub run: Option<CompareRun>,
    /// The menu's `path=value` field.
    draft: String,
}

impl ComparePanel {
    /// Starts (or restarts) comparing with `with`, the live case being `live`, on a stepper
    /// from `stepper`. A case that cannot be made is refused with its reason.
    pub fn start(
        &mut self,
        with: With,
        live: &Case,
        stepper: impl FnOnce() -> Box<dyn Stepper>,
    ) -> Result<(), String> {
        let c = with.case(live)?;
        crate::model::Model::new(&c).map_err(|e| e.to_string())?;
        let generation = self.run.as_ref().map_or(1, |r| r.generation + 1);
        let mut stepper = match self.run.take() {
            Some(r) => r.stepper,
            None => stepper(),
        };
        stepper.start(generation, c.clone());
        self.run = Some(CompareRun {
            with,
            live: LiveRun::new(generation, c),
            stepper,
            generation,
            drawn: false,
        });
        Ok(())
    }

    /// The live case changed to `live`: a second case that follows it is rerun.
    pub fn live_changed(&mut self, live: &Case) -> Option<Status> {
        let with = self.run.as_ref()?.with.clone();
        if !matches!(with, With::Changed(_)) {
            return None;
        }
        self.start(with, live, || unreachable!("the run has its stepper"))
            .err()
            .map(|e| {
                self.run = None;
                Status {
                    text: format!("compare stopped: {e}"),
                    error: true,
                }
            })
    }

    /// Draws the menu; returns what the user chose.
    pub fn menu(&mut self, ui: &mut Ui) -> Option<Choice> {
        let mut chosen = None;
        let title = match &self.run {
            Some(r) => format!("{MENU}: {}", r.with.label()),
            None => MENU.to_string(),
        };
        // Closed by a click outside it, not inside: its text field takes clicks.
        let config = egui::containers::menu::MenuConfig::new()
            .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
        egui::containers::menu::MenuButton::new(title)
            .config(config)
            .ui(ui, |ui| {
                ui.label("the live case beside:");
                for b in case::BUILTIN {
                    if ui.button(b.name).on_hover_text(b.title).clicked() {
                        chosen = Some(Choice::With(With::Builtin(b.name.to_string())));
                        ui.close();
                    }
                }
                if ui.button(FILE_LABEL).clicked() {
                    chosen = Some(Choice::File);
                    ui.close();
                }
                ui.separator();
                ui.horizontal(|ui| {
                    let label = ui.label(CHANGED_LABEL);
                    let r = ui
                        .add(
                            egui::TextEdit::singleline(&mut self.draft)
                                .hint_text("aero.node_load=paper")
                                .desired_width(200.0),
                        )
                        .labelled_by(label.id)
                        .on_hover_text("PATH=VALUE, a case field as --set takes it");
                    let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                    if (ui.button("Run").clicked() || enter) && !self.draft.trim().is_empty() {
                        chosen = Some(Choice::With(With::Changed(self.draft.trim().to_string())));
                        ui.close();
                    }
                });
                if self.run.is_some() {
                    ui.separator();
                    if ui.button("Stop comparing").clicked() {
                        chosen = Some(Choice::Stop);
                        ui.close();
                    }
                }
            });
        chosen
    }
}
