//! The interactive app, on the desktop and in the browser: the deployment view with sliders,
//! the case editor, the timeline and the plots. Every change re-runs the model through a
//! [`runner::Stepper`] so that the window never waits for a run. This file holds the app's
//! state and its frame. The panels own their state and draw it (`controls`: the left panel,
//! `data_panel`, `map_panel`, the file actions' `files`), returning what they change as an
//! [`Action`]; the toolbar is in `toolbar`, the view's framing row in `view_bar`.

pub mod activity;
pub mod compare;
pub mod controls;
pub mod data_panel;
pub mod dialogs;
pub mod editor;
mod files;
pub mod help;
pub mod inspector;
pub mod layout;
pub mod live;
pub mod map_panel;
#[cfg(not(target_arch = "wasm32"))]
pub mod picker;
pub use map_panel::MAP_ID;
mod platform;
pub mod plots;
#[cfg(not(target_arch = "wasm32"))]
mod report;
pub mod runner;
pub mod settings;
pub mod summary;
pub mod time_control;
pub mod timeline_bar;
mod toolbar;
pub mod view_bar;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod workers;

use crate::case::{self, Case};
use crate::sim::Outcome;
use crate::view::gpu::DeploymentPipeline;
use crate::view::scene::timeline_every;
use crate::view::{self, Scene, ViewControl};
use eframe::egui::{self, Key, Ui};
use live::LiveRun;
use runner::Stepper;
use settings::Settings;
use time_control::{TimeCommand, TimeControl};
use web_time::Instant;

/// What the command line asks the desktop app to open.
#[derive(Debug, Clone, Default)]
pub struct Startup {
    /// A case and its source's name, instead of the last one used.
    pub case: Option<(Case, String)>,
    /// Measured data to draw over the model.
    pub data: Option<crate::measured::Measured>,
}

/// A message under the toolbar.
#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    /// The text.
    pub text: String,
    /// Whether it reports a problem.
    pub error: bool,
}

/// What a panel asks of the app: panels own their state and draw it, and what they change
/// of the app's case or status line they return, for [`LinesailApp::apply`].
#[derive(Debug, Clone)]
pub enum Action {
    /// Run this case: an edit of the case shown (the case as loaded, and its source, stay).
    SetCase(Box<Case>),
    /// Load this built-in case (it becomes the case as loaded).
    LoadBuiltin(&'static str),
    /// Back to the case as loaded.
    Reset,
    /// Start a file action: a dialog, the browser's picker or a download.
    Begin(dialogs::FileAction),
    /// Carry out a file action on this path (a recent file; native).
    Perform(dialogs::FileAction, String),
    /// Keep the run shown, faded, under the next ones.
    PinBaseline,
    /// Drop the pinned run.
    ClearBaseline,
    /// Show this on the status line.
    Status(Status),
    /// Open this case from this source (it becomes the case as loaded).
    Open(Box<Case>, String),
    /// Show this measured data over the model (it replaces any shown before).
    ShowData(Box<crate::measured::Measured>),
    /// Put this file first among the recent ones.
    Remember(String),
    /// Open or close the keyboard-shortcut overlay.
    ToggleShortcuts,
    /// Compare the live case with this one (`None`: stop comparing).
    Compare(Option<compare::With>),
    /// Open or close a pane.
    OpenPane(layout::Pane, bool),
    /// Back to the default layout.
    ResetLayout,
    /// Move or play the timeline.
    Time(TimeCommand),
    /// Overlay the instants every `overlay_every_s` up to now, or not.
    Overlay(bool),
}

/// What a file action reads of the app (a macro, not a method, so that the file panel's
/// own field stays free to borrow mutably beside it).
macro_rules! shown {
    ($app:ident, $scene:ident) => {
        files::Shown {
            case: &$app.run.case,
            outcome: $app.run.live.outcome.as_ref(),
            scene: $scene.as_ref(),
            view: $app.view,
            data: $app.panels.data.data(),
            recent: &$app.settings.recent_files,
            live: &$app.run.live,
            original: &$app.run.original,
        }
    };
}

/// The app.
pub struct LinesailApp {
    settings: Settings,
    stepper: Box<dyn Stepper>,
    /// The case shown and its run.
    run: Current,
    time: TimeControl,
    clock: Clock,
    view: ViewControl,
    framing: Framing,
    status: Option<Status>,
    /// The panes that own their state.
    panels: Panels,
    /// The graphics backend and adapter, for the toolbar.
    adapter: String,
    /// The panes' tiles: the only record of which are shown.
    layout: egui_tiles::Tree<layout::Pane>,
}

/// The case shown, where it came from, and its run.
struct Current {
    /// Where the case as loaded came from: a built-in name, a file, a link.
    source: String,
    /// The case as loaded (Reset goes back to it).
    original: Case,
    /// The case shown: the case as loaded with the edits since.
    case: Case,
    /// The run's generation: each change of the case starts a newer one.
    generation: u64,
    live: LiveRun,
    /// The run pinned as the baseline, drawn faded under the next ones.
    baseline: Option<Outcome>,
    /// When the run was started.
    started: Instant,
    /// Whether its whole deployment has been drawn.
    first_drawn: bool,
    /// Wall time from the last change to the frame that first drew its whole deployment.
    shown_after: Option<web_time::Duration>,
    /// The live case's model, for reading the bodies the pointer is over (built once per
    /// run).
    model: Option<(u64, crate::model::Model)>,
}

/// The panes that own their state, each with a `show` that returns `Action`s.
struct Panels {
    /// The file actions: natively the dialogs and an export under way, on the web a
    /// screenshot on its way.
    files: files::FilesPanel,
    /// Measured data drawn over the model, and its comparison with the run.
    data: data_panel::DataPanel,
    /// The left panel.
    controls: controls::ControlsPanel,
    /// The line-sail map of the current case, filled in the background.
    map: map_panel::MapPanel,
    /// The keyboard-shortcut overlay.
    help: help::Shortcuts,
    /// The Compare menu and the second run.
    compare: compare::ComparePanel,
}

/// What the view keeps between frames besides its control: its fitted box, where it was
/// drawn, whether it is still to be framed, and the body pinned in it.
struct Framing {
    /// The fitted box and the run and instant count it was fitted to.
    fit: Option<(u64, usize, view::ViewBox)>,
    /// Where the view was drawn last frame, points (the web export crops a screenshot to it).
    view_rect: Option<egui::Rect>,
    /// Whether the view is still to be framed on the chain at line stretch, as the app
    /// opens a case (docs/guide/app.md, "Framing"): once, when its first run is in, unless
    /// the view was framed by hand before.
    frame_on_open: bool,
    /// The body a click in the view pinned: its history joins the plots.
    pinned: Option<inspector::Pick>,
}

/// The wall clock that plays the timeline, and whether the user has taken the time in
/// hand.
struct Clock {
    /// When the last frame was drawn (play advances the time by the wall time since).
    last_frame: Option<Instant>,
    /// Whether the user has moved the time: until then each run is shown at line stretch.
    touched: bool,
}

impl LinesailApp {
    /// The app as eframe creates it: the pipeline installed, settings restored, the last
    /// case (or the F-111 case) running.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        Self::new_with(cc, Startup::default())
    }

    /// The app as eframe creates it, on the command line's case and data if given. The
    /// file dialogs are the system's where the desktop offers them.
    pub fn new_with(cc: &eframe::CreationContext<'_>, startup: Startup) -> Self {
        let mut adapter = String::from("no wgpu adapter");
        if let Some(rs) = cc.wgpu_render_state.as_ref() {
            DeploymentPipeline::install(&mut rs.renderer.write(), &rs.device, rs.target_format);
            let info = rs.adapter.get_info();
            adapter = format!("{:?}: {}", info.backend, info.name);
        }
        let settings: Settings = cc
            .storage
            .and_then(|s| eframe::get_value(s, eframe::APP_KEY))
            .unwrap_or_default();
        let restored = settings
            .last_case_ron
            .as_deref()
            .and_then(|text| case::from_ron(text, "saved state").ok());
        let (case, source) = match restored {
            Some(c) => (
                c,
                settings
                    .last_case_source
                    .clone()
                    .unwrap_or_else(|| "saved state".into()),
            ),
            None => (
                case::builtin("f111").expect("built-in case"),
                "f111".to_string(),
            ),
        };
        // A link's case wins over the saved one; a bad link opens the default case and
        // says why.
        let (case, source, link_error) = platform::linked(case, source);
        let from_command_line = startup.case.is_some();
        let (case, source) = startup.case.unwrap_or((case, source));
        let mut app = Self::with_case(cc.egui_ctx.clone(), settings, case, source);
        app.adapter = adapter;
        app.panels.files.detect_dialogs();
        // Files named on the command line join the recent ones, as opened files do.
        if from_command_line && std::path::Path::new(&app.run.source).is_file() {
            let source = app.run.source.clone();
            app.settings.remember(&source);
        }
        if let Some(d) = startup.data {
            app.settings.remember(&d.name);
            app.set_data(d);
        }
        if let Some(e) = link_error {
            app.status = Some(Status {
                text: format!("{e}; opened the default case instead"),
                error: true,
            });
        }
        // A link may carry a second case to compare with.
        match platform::linked_compare() {
            Some(Ok(c)) => {
                let ctx = cc.egui_ctx.clone();
                app.apply(
                    Action::Compare(Some(compare::With::Case(Box::new(c)))),
                    &ctx,
                );
            }
            Some(Err(e)) => {
                app.status = Some(Status {
                    text: format!("{e}; not comparing"),
                    error: true,
                });
            }
            None => {}
        }
        app
    }

    /// The app on `case`, with `settings`.
    pub fn with_case(ctx: egui::Context, settings: Settings, case: Case, source: String) -> Self {
        crate::view::fonts::install(&ctx);
        let stepper = platform::stepper(ctx);
        let time = settings.time.clone();
        let mut app = Self {
            settings,
            stepper,
            run: Current {
                source,
                original: case.clone(),
                case: case.clone(),
                generation: 0,
                live: LiveRun::new(0, case),
                baseline: None,
                started: Instant::now(),
                first_drawn: false,
                shown_after: None,
                model: None,
            },
            time,
            clock: Clock {
                last_frame: None,
                touched: false,
            },
            view: ViewControl::default(),
            framing: Framing {
                fit: None,
                view_rect: None,
                frame_on_open: true,
                pinned: None,
            },
            status: None,
            panels: Panels {
                files: files::FilesPanel::default(),
                data: data_panel::DataPanel::default(),
                controls: controls::ControlsPanel::default(),
                map: map_panel::MapPanel::default(),
                help: help::Shortcuts::default(),
                compare: compare::ComparePanel::default(),
            },
            adapter: String::new(),
            layout: layout::default_tree(),
        };
        // A stored layout that holds every pane comes back; another is the default.
        if let Some(t) = app.settings.layout.take().filter(layout::is_whole) {
            app.layout = t;
        }
        app.time.t_s = 0.0;
        app.rerun();
        app
    }

    /// The case being shown.
    pub fn case(&self) -> &Case {
        &self.run.case
    }

    /// The run being shown.
    pub fn live(&self) -> &LiveRun {
        &self.run.live
    }

    /// The timeline's state.
    pub fn time(&self) -> &TimeControl {
        &self.time
    }

    /// The status line.
    pub fn status(&self) -> Option<&Status> {
        self.status.as_ref()
    }

    /// Which file dialogs the app opens (the system's, or its own browser).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn set_file_dialogs(&mut self, backend: picker::Backend) {
        self.panels.files.picker.backend = backend;
    }

    /// The recent files, newest first.
    pub fn recent_files(&self) -> &[String] {
        &self.settings.recent_files
    }

    /// The Map panel's state.
    pub fn map_panel(&self) -> &map_panel::MapPanel {
        &self.panels.map
    }

    /// The view's pan, zoom, follow mode and inset.
    pub fn view(&self) -> &ViewControl {
        &self.view
    }

    /// The body pinned in the view, whose history the plots show.
    pub fn pinned(&self) -> Option<inspector::Pick> {
        self.framing.pinned
    }

    /// Builds the live run's model if this run has none yet.
    fn ensure_model(&mut self) {
        let g = self.run.live.generation;
        if self.run.model.as_ref().is_none_or(|(mg, _)| *mg != g) {
            self.run.model = crate::model::Model::new(&self.run.live.case)
                .ok()
                .map(|m| (g, m));
        }
    }

    /// Shows what the pointer is over in the view as a tooltip, and pins it on a click
    /// (a click on nothing unpins).
    fn inspect(&mut self, response: &egui::Response, scene: &Scene) {
        let Some(inst) = scene.instants.last() else {
            return;
        };
        let map = view::paint::mapping(response.rect, scene, &self.view);
        let picked = response
            .hover_pos()
            .and_then(|p| inspector::pick(inst, &map, p));
        if response.clicked() && !response.double_clicked() {
            self.framing.pinned = picked;
        }
        let Some(pick) = picked else {
            return;
        };
        self.ensure_model();
        let tl = &self.run.live.timeline;
        let (Some((_, model)), Some(sample)) = (&self.run.model, tl.nearest(self.time.t_s)) else {
            return;
        };
        let lines = inspector::describe(model, tl, sample, pick);
        response.clone().on_hover_ui_at_pointer(|ui| {
            for l in lines {
                ui.label(l);
            }
            ui.weak("click to pin its history to the plots");
        });
    }

    /// The Compare run, while comparing.
    pub fn compare(&self) -> Option<&compare::CompareRun> {
        self.panels.compare.run.as_ref()
    }

    /// The Compare run's scene at the time shown (its last sample, past its end).
    pub fn compare_scene(&self) -> Option<Scene> {
        let r = self.panels.compare.run.as_ref()?;
        let tl = &r.live.timeline;
        let end = tl.samples.last()?.t_s;
        Scene::from_timeline(&r.live.case, tl, &[self.time.t_s.min(end)])
            .ok()
            .map(|s| s.with_film(self.panels.data.data()))
    }

    /// Whether the keyboard-shortcut overlay is open.
    pub fn shortcuts_open(&self) -> bool {
        self.panels.help.open
    }

    /// Whether the pinned baseline exists.
    pub fn has_baseline(&self) -> bool {
        self.run.baseline.is_some()
    }

    /// The current scene (what the view draws now).
    pub fn scene(&self) -> Option<Scene> {
        let tl = &self.run.live.timeline;
        if tl.samples.is_empty() {
            return None;
        }
        let times = if self.settings.overlay {
            let mut t: Vec<f64> = timeline_every(tl, self.settings.overlay_every_s)
                .into_iter()
                .filter(|&x| x <= self.time.t_s + 1e-9)
                .collect();
            if t.last().is_none_or(|&x| x < self.time.t_s - 1e-9) {
                t.push(self.time.t_s);
            }
            t
        } else {
            vec![self.time.t_s]
        };
        Scene::from_timeline(&self.run.live.case, tl, &times)
            .ok()
            .map(|s| {
                s.with_film(self.panels.data.data())
                    .titled(self.run.live.title.clone())
            })
    }

    /// The measured data shown over the model, if any.
    pub fn data(&self) -> Option<&crate::measured::Measured> {
        self.panels.data.data()
    }

    /// Shows `data` over the model from now on (it replaces any shown before).
    pub fn set_data(&mut self, data: crate::measured::Measured) {
        self.status = Some(self.panels.data.set(data));
        layout::set_open(&mut self.layout, layout::Pane::Data, true);
    }

    /// The comparison of the finished run with the data (computed once per run).
    pub fn comparison(&mut self) -> Option<&crate::measured::Comparison> {
        self.panels
            .data
            .comparison(self.run.live.generation, self.run.live.outcome.as_ref())
    }

    /// Applies what a panel asked for; `ctx` is the window's (a file action may open a
    /// dialog or ask for a screenshot).
    pub fn apply(&mut self, action: Action, ctx: &egui::Context) {
        match action {
            Action::SetCase(c) => self.set_case(*c),
            Action::LoadBuiltin(name) => match case::builtin(name) {
                Ok(c) => self.load(c, name.to_string()),
                Err(e) => {
                    self.status = Some(Status {
                        text: e.to_string(),
                        error: true,
                    })
                }
            },
            Action::Reset => {
                let c = self.run.original.clone();
                self.set_case(c);
            }
            Action::ToggleShortcuts => self.panels.help.open = !self.panels.help.open,
            Action::Compare(None) => self.panels.compare.run = None,
            Action::OpenPane(pane, open) => layout::set_open(&mut self.layout, pane, open),
            Action::ResetLayout => self.layout = layout::default_tree(),
            Action::Time(cmd) => self.command(cmd),
            Action::Overlay(on) => self.settings.overlay = on,
            Action::Compare(Some(with)) => {
                let c = ctx.clone();
                if let Err(e) = self
                    .panels
                    .compare
                    .start(with, &self.run.case, || platform::stepper(c))
                {
                    self.status = Some(Status {
                        text: format!("cannot compare: {e}"),
                        error: true,
                    });
                }
            }
            Action::Begin(a) => {
                let scene = self.scene();
                let more = self.panels.files.begin(a, &shown!(self, scene), ctx);
                self.apply_all(more, ctx);
            }
            #[cfg(not(target_arch = "wasm32"))]
            Action::Perform(a, path) => {
                let scene = self.scene();
                let more = self.panels.files.perform(a, &path, &shown!(self, scene));
                self.apply_all(more, ctx);
            }
            #[cfg(target_arch = "wasm32")]
            Action::Perform(..) => {}
            Action::PinBaseline => self.run.baseline = self.run.live.outcome.clone(),
            Action::ClearBaseline => self.run.baseline = None,
            Action::Status(s) => self.status = Some(s),
            Action::Open(c, source) => self.load(*c, source),
            Action::ShowData(m) => self.set_data(*m),
            Action::Remember(path) => self.settings.remember(&path),
        }
    }

    fn apply_all(&mut self, actions: Vec<Action>, ctx: &egui::Context) {
        for a in actions {
            self.apply(a, ctx);
        }
    }

    /// Carries out a file action on a path, as a dialog, a drop or the Recent menu does
    /// (native).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn perform(&mut self, action: dialogs::FileAction, path: &str, ctx: &egui::Context) {
        self.apply(Action::Perform(action, path.to_string()), ctx);
    }

    /// Opens a file's text by its name's extension (a `.csv` is measured data, a `.ron` a
    /// case); a bad file leaves what is loaded as it was and says why.
    pub fn open_text(&mut self, name: &str, text: &str, ctx: &egui::Context) {
        self.apply_all(files::open_text(name, text), ctx);
    }

    /// Whether an animation export is under way.
    pub fn exporting(&self) -> bool {
        self.panels.files.exporting()
    }

    /// Applies a timeline command.
    pub fn command(&mut self, cmd: TimeCommand) {
        self.clock.touched = true;
        self.time.apply(cmd, &self.run.live.times);
    }

    /// The view box that fits the whole run so far (cached per run and sample count).
    fn fit_box(&mut self) -> Option<view::ViewBox> {
        let tl = &self.run.live.timeline;
        let key = (self.run.live.generation, tl.samples.len());
        if self.framing.fit.is_none_or(|(g, n, _)| (g, n) != key) {
            let all: Vec<f64> = tl.samples.iter().map(|s| s.t_s).collect();
            let b = Scene::from_timeline(&self.run.live.case, tl, &all)
                .ok()?
                .fit();
            self.framing.fit = Some((key.0, key.1, b));
        }
        self.framing.fit.map(|f| f.2)
    }

    /// Changes the case and re-runs it.
    pub fn set_case(&mut self, case: Case) {
        self.run.case = case;
        self.rerun();
    }

    fn rerun(&mut self) {
        self.run.generation += 1;
        self.run.live = LiveRun::new(self.run.generation, self.run.case.clone());
        self.run.live.title = case::title(&self.run.original, &self.run.case, &[]);
        self.run.started = Instant::now();
        self.run.first_drawn = false;
        self.run.shown_after = None;
        self.stepper
            .start(self.run.generation, self.run.case.clone());
        if let Some(st) = self.panels.compare.live_changed(&self.run.case) {
            self.status = Some(st);
        }
        self.ask_map();
        self.settings.last_case_ron = Some(case::to_ron(&self.run.case));
        self.settings.last_case_source = Some(self.run.source.clone());
    }

    fn load(&mut self, case: Case, source: String) {
        self.run.original = case.clone();
        self.run.source = source;
        self.view = ViewControl::default();
        self.framing.frame_on_open = true;
        self.set_case(case);
    }

    /// Asks the stepper for the Map panel's missing cells, if the panel is open.
    fn ask_map(&mut self) {
        if layout::is_open(&self.layout, layout::Pane::Map) {
            if let Some(req) = self.panels.map.want(self.run.generation, &self.run.case) {
                self.stepper
                    .start_map(self.run.generation, self.run.case.clone(), req);
            }
        }
    }

    /// Takes in what the stepper has produced.
    pub fn poll(&mut self) {
        // The panel may have just opened.
        self.ask_map();
        let updates = self.stepper.poll();
        let notice = self.stepper.notice();
        if let Some(text) = &notice {
            self.status = Some(Status {
                text: text.clone(),
                error: false,
            });
        }
        for u in updates {
            if let runner::RunUpdate::MapCell {
                generation,
                index,
                item,
            } = u
            {
                self.panels.map.absorb(generation, index, item);
                continue;
            }
            if self.run.live.absorb(u) {
                if let Some(e) = &self.run.live.error {
                    self.status = Some(Status {
                        text: format!("run failed: {e}"),
                        error: true,
                    });
                }
                // Until the user moves the time, show line stretch: the instant the paper's
                // figures are about.
                if !self.clock.touched {
                    if let Some(o) = &self.run.live.outcome {
                        self.time.t_s = o
                            .summary
                            .line_stretch_s
                            .unwrap_or(o.timeline.samples.last().map_or(0.0, |s| s.t_s));
                    }
                }
            }
        }
        platform::progress(
            notice.as_deref(),
            self.panels.map.progress(),
            self.run.generation == 1 && !self.run.live.busy(),
        );
    }

    /// The controls pane: sliders, summary, measured data, the field editor.
    fn controls_ui(&mut self, ui: &mut Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            let run = controls::RunShown {
                live: &self.run.live,
                shown_after: self.run.shown_after,
                baseline: other_summary(&self.panels.compare, self.run.baseline.as_ref()),
            };
            let action =
                self.panels
                    .controls
                    .show(ui, &self.run.case, run, self.settings.show_editor);
            if let Some(a) = action {
                self.apply(a, ui.ctx());
            }
        });
    }

    /// The plots pane.
    fn plots_ui(&mut self, ui: &mut Ui) {
        self.ensure_model();
        let pinned = match (self.framing.pinned, &self.run.model) {
            (Some(p), Some((_, m))) => Some(inspector::history(m, &self.run.live.timeline, p)),
            _ => None,
        };
        let label = self.panels.compare.run.as_ref().map(|r| r.with.label());
        let other = match (&self.panels.compare.run, &label) {
            (Some(r), Some(label)) => Some(plots::Other {
                label,
                timeline: &r.live.timeline,
                colour: plots::COMPARE_COLOUR,
            }),
            _ => self.run.baseline.as_ref().map(|b| plots::Other {
                label: "baseline",
                timeline: &b.timeline,
                colour: plots::BASELINE_COLOUR,
            }),
        };
        let case = self
            .run
            .live
            .outcome
            .as_ref()
            .map_or(&self.run.case, |o| &o.case);
        let shown = plots::Histories {
            timeline: &self.run.live.timeline,
            other,
            t_s: self.time.t_s,
            case,
            data: self.panels.data.data(),
            pinned: pinned.as_ref(),
        };
        if let Some(a) = plots::show(ui, shown, &mut self.settings.riser_filtered) {
            self.apply(a, &ui.ctx().clone());
        }
    }

    /// The measured-data pane.
    fn data_ui(&mut self, ui: &mut Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            let (generation, outcome) = (self.run.live.generation, self.run.live.outcome.as_ref());
            if self.panels.data.data().is_none() {
                ui.weak("no measured data: Open data... in the toolbar, or drop a .csv here");
            }
            self.panels
                .data
                .show(ui, self.time.t_s, generation, outcome);
        });
    }

    /// The Map pane.
    fn map_ui(&mut self, ui: &mut Ui) {
        if let Some(a) = self.panels.map.show(ui, &self.run.case) {
            self.apply(a, &ui.ctx().clone());
        }
    }

    /// The view pane: its row (Compare and the framing) and the view, split while
    /// comparing.
    fn view_ui(&mut self, ui: &mut Ui, ctx: &egui::Context) {
        self.frame_opening();
        if let Some(scene) = self.scene() {
            let base = self.run.baseline.as_ref().and_then(|b| {
                let times: Vec<f64> = scene.instants.iter().map(|i| i.t_s).collect();
                Scene::at_times(b, &times).ok()
            });
            let chosen = ui
                .horizontal_wrapped(|ui| {
                    let chosen = self.panels.compare.menu(ui);
                    ui.separator();
                    view_bar::show(ui, &scene, &mut self.view);
                    chosen
                })
                .inner;
            match chosen {
                Some(compare::Choice::With(w)) => self.apply(Action::Compare(Some(w)), ctx),
                Some(compare::Choice::Stop) => self.apply(Action::Compare(None), ctx),
                Some(compare::Choice::File) => {
                    self.apply(Action::Begin(dialogs::FileAction::CompareCase), ctx)
                }
                None => {}
            }
            // Comparing, the view splits: the live case above, the other below, at the
            // same time and in the same box.
            let second = self.compare_scene();
            let full = ui.available_rect_before_wrap();
            let top = match &second {
                Some(_) => full.split_top_bottom_at_fraction(0.5).0,
                None => full,
            };
            let base = if second.is_some() { None } else { base };
            let second_rect = second
                .as_ref()
                .map(|_| full.split_top_bottom_at_fraction(0.5).1);
            let r = ui
                .scope_builder(egui::UiBuilder::new().max_rect(top), |ui| {
                    view::show(ui, &scene, base.as_ref(), &mut self.view, 1)
                })
                .inner;
            if let (Some(other), Some(bottom)) = (&second, second_rect) {
                let first = r.rect;
                let r = ui
                    .scope_builder(egui::UiBuilder::new().max_rect(bottom), |ui| {
                        view::show(ui, other, None, &mut self.view, 2)
                    })
                    .inner;
                // Told once both runs are in and the live one is drawn at its time.
                let shown = self.run.first_drawn && !other.instants[0].line_nodes.is_empty();
                if let Some(run) = &mut self.panels.compare.run {
                    if shown && !run.drawn && run.live.outcome.is_some() {
                        run.drawn = true;
                        platform::compare_drawn(first, r.rect, other, &self.view);
                    }
                }
            }
            self.inspect(&r, &scene);
            self.framing.view_rect = Some(r.rect);
            if !self.run.first_drawn && self.run.live.outcome.is_some() {
                self.run.first_drawn = true;
                self.run.shown_after = Some(self.run.started.elapsed());
                let run_s = self.run.live.elapsed.map_or(0.0, |d| d.as_secs_f64());
                platform::first_drawn(self.run.generation, r.rect, &scene, &self.view, run_s);
            }
        } else {
            ui.centered_and_justified(|ui| ui.label("running..."));
        }
    }

    /// Frames the view on the chain at line stretch (its end, where the lines never
    /// stretch) once the first run is in: the whole run's box shows the chain as a strip
    /// across a fraction of the view. A view framed by hand before stays as it is.
    fn frame_opening(&mut self) {
        if !self.framing.frame_on_open {
            return;
        }
        if self.view.view_box.is_some() || self.view.follow != view::Follow::Off {
            self.framing.frame_on_open = false;
            return;
        }
        let Some(out) = &self.run.live.outcome else {
            return;
        };
        self.framing.frame_on_open = false;
        let tl = &self.run.live.timeline;
        let end = tl.samples.last().map_or(0.0, |s| s.t_s);
        let t = out.summary.line_stretch_s.unwrap_or(end);
        if let Ok(scene) = Scene::from_timeline(&self.run.live.case, tl, &[t]) {
            self.view.view_box = Some(scene.chain_box());
        }
    }

    /// The layout of the panes.
    pub fn layout(&self) -> &egui_tiles::Tree<layout::Pane> {
        &self.layout
    }

    fn keys(&mut self, ui: &Ui) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let pressed: Vec<TimeCommand> = ui.input(|i| {
            [
                (Key::Space, TimeCommand::TogglePlay),
                (Key::ArrowLeft, TimeCommand::Step(-1)),
                (Key::ArrowRight, TimeCommand::Step(1)),
                (Key::Home, TimeCommand::Start),
                (Key::End, TimeCommand::End),
            ]
            .into_iter()
            .filter(|(k, _)| i.key_pressed(*k))
            .map(|(_, c)| c)
            .collect()
        });
        for c in pressed {
            self.apply(Action::Time(c), &ui.ctx().clone());
        }
    }
}

impl eframe::App for LinesailApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.poll();
        self.apply_all(files::dropped(ui), &ui.ctx().clone());
        self.keys(ui);
        self.panels.help.keys(ui.ctx());
        let now = Instant::now();
        if let Some(prev) = self.clock.last_frame {
            self.time
                .tick((now - prev).as_secs_f64(), &self.run.live.times);
        }
        self.clock.last_frame = Some(now);
        let ctx = ui.ctx().clone();

        egui::Panel::top("toolbar").show(ui, |ui| {
            let view = toolbar::ToolbarView {
                source: &self.run.source,
                case: &self.run.case,
                has_baseline: self.run.baseline.is_some(),
                compare_case: self.panels.compare.run.as_ref().map(|r| &r.live.case),
                layout: &self.layout,
                adapter: &self.adapter,
                status: self.status.as_ref(),
                activity: activity::activity(
                    &self.run.live,
                    layout::is_open(&self.layout, layout::Pane::Map)
                        .then(|| self.panels.map.progress()),
                ),
            };
            for a in toolbar::show(ui, view, &self.settings) {
                self.apply(a, &ctx);
            }
        });
        egui::Panel::bottom("timeline").show(ui, |ui| {
            let end = self.run.live.times.last().copied().unwrap_or(0.0);
            for a in timeline_bar::show(ui, &self.time, &self.run.live.timeline, end) {
                self.apply(a, &ctx);
            }
        });
        self.view.fit = self.fit_box();
        // The tiles draw the panes through the app; the tree is lent out meanwhile.
        let mut tree = std::mem::replace(
            &mut self.layout,
            egui_tiles::Tree::empty(egui::Id::unique("lent")),
        );
        egui::CentralPanel::default()
            .frame(egui::Frame::central_panel(ui.style()).inner_margin(2.0))
            .show(ui, |ui| {
                let mut panes = Panes {
                    app: self,
                    ctx: &ctx,
                };
                tree.ui(&mut panes, ui);
            });
        self.layout = tree;
        // A case changed inside a pane found no Map open while the tree was lent: ask
        // for its cells now that the tree, the record of what is shown, is back.
        self.ask_map();
        self.panels.help.show(&ctx);
        let arrived = self.panels.files.show(&ctx, self.framing.view_rect);
        self.apply_all(arrived, &ctx);
        self.settings.time = self.time.clone();
        let comparing = match &mut self.panels.compare.run {
            Some(r) => {
                r.poll();
                r.needs_frames()
            }
            None => false,
        };
        // A stepper that wakes the app when it has news needs no frames meanwhile.
        let stepping = !self.stepper.wakes()
            && (self.run.live.busy()
                || (layout::is_open(&self.layout, layout::Pane::Map) && self.panels.map.pending()));
        if self.time.playing || stepping || comparing {
            ctx.request_repaint();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.settings.layout = Some(self.layout.clone());
        eframe::set_value(storage, eframe::APP_KEY, &self.settings);
        self.settings.layout = None;
    }
}

/// The tiles' view of the app: each pane drawn by its method.
struct Panes<'a> {
    app: &'a mut LinesailApp,
    ctx: &'a egui::Context,
}

impl egui_tiles::Behavior<layout::Pane> for Panes<'_> {
    fn pane_ui(
        &mut self,
        ui: &mut Ui,
        _tile: egui_tiles::TileId,
        pane: &mut layout::Pane,
    ) -> egui_tiles::UiResponse {
        match pane {
            layout::Pane::Controls => self.app.controls_ui(ui),
            layout::Pane::View => self.app.view_ui(ui, self.ctx),
            layout::Pane::Plots => self.app.plots_ui(ui),
            layout::Pane::Map => self.app.map_ui(ui),
            layout::Pane::Data => self.app.data_ui(ui),
        }
        egui_tiles::UiResponse::None
    }

    fn tab_title_for_pane(&mut self, pane: &layout::Pane) -> egui::WidgetText {
        pane.title().into()
    }

    fn is_tab_closable(
        &self,
        _tiles: &egui_tiles::Tiles<layout::Pane>,
        _tile: egui_tiles::TileId,
    ) -> bool {
        true
    }

    /// A closed pane is hidden, not removed: the View menu opens it again where it was.
    fn on_tab_close(
        &mut self,
        tiles: &mut egui_tiles::Tiles<layout::Pane>,
        tile: egui_tiles::TileId,
    ) -> bool {
        tiles.set_visible(tile, false);
        if let Some(parent) = tiles.parent_of(tile) {
            if let Some(egui_tiles::Tile::Container(egui_tiles::Container::Tabs(t))) =
                tiles.get(parent)
            {
                if t.children.len() == 1 {
                    tiles.set_visible(parent, false);
                }
            }
        }
        false
    }

    fn simplification_options(&self) -> egui_tiles::SimplificationOptions {
        egui_tiles::SimplificationOptions {
            all_panes_must_have_tabs: true,
            ..Default::default()
        }
    }
}

/// The other run's column name and summary in the summary: the Compare run's while
/// comparing, else the pinned baseline's.
fn other_summary<'a>(
    compare: &'a compare::ComparePanel,
    baseline: Option<&'a Outcome>,
) -> Option<(&'static str, &'a crate::sim::Summary)> {
    match &compare.run {
        Some(r) => r.live.outcome.as_ref().map(|o| ("compare", &o.summary)),
        None => baseline.map(|o| ("baseline", &o.summary)),
    }
}

/// Opens the desktop app window on what the command line asked for.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native(startup: Startup) -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("linesail")
            .with_inner_size([1500.0, 900.0]),
        ..Default::default()
    };
    eframe::run_native(
        "linesail",
        options,
        Box::new(|cc| Ok(Box::new(LinesailApp::new_with(cc, startup)))),
    )
}
