//! The interactive app (desktop now, browser later): the deployment view with sliders, the
//! case editor, the timeline and the plots. Every change re-runs the model through a
//! [`runner::Stepper`] so that the window never waits for a run.

pub mod dialogs;
pub mod editor;
pub mod live;
pub mod plots;
pub mod runner;
pub mod settings;
pub mod summary;
pub mod time_control;
pub mod timeline_bar;
#[cfg(target_arch = "wasm32")]
pub mod web;

use crate::case::{self, Case, NodeLoad};
use crate::sim::Outcome;
use crate::view::gpu::DeploymentPipeline;
use crate::view::scene::timeline_every;
use crate::view::{self, Scene, ViewControl};
#[cfg(not(target_arch = "wasm32"))]
use dialogs::Done;
use dialogs::FileAction;
#[cfg(not(target_arch = "wasm32"))]
use dialogs::FileDialog;
use eframe::egui::{self, Key, Ui};
use live::LiveRun;
use runner::Stepper;
use settings::Settings;
use time_control::{TimeCommand, TimeControl};
use web_time::Instant;

/// Slider ranges: angle of attack (deg), Mach, tie strength (lb), pilot drag-area factor.
pub const SLIDERS: [(&str, &str, f64, f64, &str); 4] = [
    ("flight.aoa_deg", "angle of attack", -45.0, 45.0, " deg"),
    ("flight.mach", "Mach", 0.1, 3.0, ""),
    ("ties.strength_lb", "tie strength", 0.0, 2000.0, " lb"),
    ("pilot.cds_scale", "pilot drag area", 0.1, 10.0, " x table"),
];

/// A message under the toolbar.
#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    /// The text.
    pub text: String,
    /// Whether it reports a problem.
    pub error: bool,
}

/// The app.
pub struct LinesailApp {
    settings: Settings,
    source: String,
    original: Case,
    case: Case,
    stepper: Box<dyn Stepper>,
    generation: u64,
    live: LiveRun,
    baseline: Option<Outcome>,
    time: TimeControl,
    view: ViewControl,
    status: Option<Status>,
    /// The open path dialog (native; the web uses the browser's picker and downloads).
    #[cfg(not(target_arch = "wasm32"))]
    dialog: Option<FileDialog>,
    editor: editor::EditorState,
    last_frame: Option<Instant>,
    run_started: Instant,
    first_drawn: bool,
    time_touched: bool,
    fit: Option<(u64, usize, view::ViewBox)>,
    /// Wall time from the last change to the frame that first drew its whole deployment.
    shown_after: Option<web_time::Duration>,
    /// Where the view was drawn last frame, points (the web export crops a screenshot to it).
    view_rect: Option<egui::Rect>,
    /// The graphics backend and adapter, for the toolbar.
    adapter: String,
    /// A screenshot asked for, to export the view as PNG (web): it lands here.
    #[cfg(target_arch = "wasm32")]
    screenshot: Option<std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>>,
}

fn slider_value(c: &Case, path: &str) -> f64 {
    match path {
        "flight.aoa_deg" => c.flight.aoa_deg,
        "flight.mach" => c.flight.mach,
        "ties.strength_lb" => c.ties.strength_lb,
        _ => c.pilot.cds_scale,
    }
}

fn set_slider(c: &mut Case, path: &str, v: f64) {
    match path {
        "flight.aoa_deg" => c.flight.aoa_deg = v,
        "flight.mach" => c.flight.mach = v,
        "ties.strength_lb" => c.ties.strength_lb = v,
        _ => c.pilot.cds_scale = v,
    }
}

impl LinesailApp {
    /// The app as eframe creates it: the pipeline installed, settings restored, the last
    /// case (or the F-111 case) running.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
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
        let mut app = Self::with_case(cc.egui_ctx.clone(), settings, case, source);
        app.adapter = adapter;
        app
    }

    /// The app on `case`, with `settings`.
    pub fn with_case(ctx: egui::Context, settings: Settings, case: Case, source: String) -> Self {
        let stepper = make_stepper(ctx);
        let time = settings.time.clone();
        let mut app = Self {
            settings,
            source,
            original: case.clone(),
            case: case.clone(),
            stepper,
            generation: 0,
            live: LiveRun::new(0, case),
            baseline: None,
            time,
            view: ViewControl::default(),
            status: None,
            #[cfg(not(target_arch = "wasm32"))]
            dialog: None,
            editor: editor::EditorState::default(),
            last_frame: None,
            run_started: Instant::now(),
            first_drawn: false,
            time_touched: false,
            fit: None,
            shown_after: None,
            view_rect: None,
            adapter: String::new(),
            #[cfg(target_arch = "wasm32")]
            screenshot: None,
        };
        app.time.t_s = 0.0;
        app.rerun();
        app
    }

    /// The case being shown.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The run being shown.
    pub fn live(&self) -> &LiveRun {
        &self.live
    }

    /// The timeline's state.
    pub fn time(&self) -> &TimeControl {
        &self.time
    }

    /// The status line.
    pub fn status(&self) -> Option<&Status> {
        self.status.as_ref()
    }

    /// The view's pan and zoom.
    pub fn view(&self) -> &ViewControl {
        &self.view
    }

    /// Whether the pinned baseline exists.
    pub fn has_baseline(&self) -> bool {
        self.baseline.is_some()
    }

    /// The current scene (what the view draws now).
    pub fn scene(&self) -> Option<Scene> {
        let tl = &self.live.timeline;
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
        Scene::from_timeline(&self.live.case, tl, &times).ok()
    }

    /// Applies a timeline command.
    pub fn command(&mut self, cmd: TimeCommand) {
        self.time_touched = true;
        self.time.apply(cmd, &self.live.times);
    }

    /// The view box that fits the whole run so far (cached per run and sample count).
    fn fit_box(&mut self) -> Option<view::ViewBox> {
        let tl = &self.live.timeline;
        let key = (self.live.generation, tl.samples.len());
        if self.fit.is_none_or(|(g, n, _)| (g, n) != key) {
            let all: Vec<f64> = tl.samples.iter().map(|s| s.t_s).collect();
            let b = Scene::from_timeline(&self.live.case, tl, &all).ok()?.fit();
            self.fit = Some((key.0, key.1, b));
        }
        self.fit.map(|f| f.2)
    }

    /// Changes the case and re-runs it.
    pub fn set_case(&mut self, case: Case) {
        self.case = case;
        self.rerun();
    }

    fn rerun(&mut self) {
        self.generation += 1;
        self.live = LiveRun::new(self.generation, self.case.clone());
        self.run_started = Instant::now();
        self.first_drawn = false;
        self.shown_after = None;
        self.stepper.start(self.generation, self.case.clone());
        self.settings.last_case_ron = Some(case::to_ron(&self.case));
        self.settings.last_case_source = Some(self.source.clone());
    }

    fn load(&mut self, case: Case, source: String) {
        self.original = case.clone();
        self.source = source;
        self.view = ViewControl::default();
        self.set_case(case);
    }

    /// Takes in what the stepper has produced.
    pub fn poll(&mut self) {
        for u in self.stepper.poll() {
            if self.live.absorb(u) {
                if let Some(e) = &self.live.error {
                    self.status = Some(Status {
                        text: format!("run failed: {e}"),
                        error: true,
                    });
                }
                // Until the user moves the time, show line stretch: the instant the paper's
                // figures are about.
                if !self.time_touched {
                    if let Some(o) = &self.live.outcome {
                        self.time.t_s = o
                            .summary
                            .line_stretch_s
                            .unwrap_or(o.timeline.samples.last().map_or(0.0, |s| s.t_s));
                    }
                }
            }
        }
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
            self.command(c);
        }
    }

    fn toolbar(&mut self, ui: &mut Ui) {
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
            for action in [
                FileAction::OpenCase,
                FileAction::SaveCase,
                FileAction::ExportPng,
                FileAction::ExportCsv,
            ] {
                if ui.button(format!("{}...", action.title())).clicked() {
                    self.begin(action, ui.ctx());
                }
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

    fn controls(&mut self, ui: &mut Ui) {
        ui.heading("Case");
        ui.label(&self.case.name);
        let mut edited = self.case.clone();
        let mut changed = false;
        for (path, label, lo, hi, suffix) in SLIDERS {
            let mut v = slider_value(&edited, path);
            let mut s = egui::Slider::new(&mut v, lo..=hi)
                .text(label)
                .suffix(suffix);
            if path == "pilot.cds_scale" {
                s = s.logarithmic(true);
            }
            if ui.add(s).on_hover_text(path).changed() {
                set_slider(&mut edited, path, v);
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
            match case::validate(&edited) {
                Ok(()) => self.set_case(edited),
                Err(e) => {
                    self.status = Some(Status {
                        text: e.to_string(),
                        error: true,
                    })
                }
            }
        }
        ui.separator();
        ui.heading("Summary");
        let run_text = if self.live.running() {
            format!("running... {:.0} %", self.live.fraction * 100.0)
        } else if let (Some(d), Some(shown)) = (self.live.elapsed, self.shown_after) {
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
            self.live.outcome.as_ref().map(|o| &o.summary),
            self.live.check.as_ref(),
            self.baseline.as_ref().map(|o| &o.summary),
        );
        ui.separator();
        egui::CollapsingHeader::new("All case fields")
            .default_open(self.settings.show_editor)
            .show(ui, |ui| {
                if let Some(c) = editor::show(ui, &self.case, &mut self.editor) {
                    self.set_case(c);
                }
            });
    }

    /// Starts a file action: a path dialog on native.
    #[cfg(not(target_arch = "wasm32"))]
    fn begin(&mut self, action: FileAction, _ctx: &egui::Context) {
        self.dialog = Some(FileDialog {
            action,
            path: action.default_path().to_string(),
        });
    }

    /// Starts a file action: the browser's picker or a download.
    #[cfg(target_arch = "wasm32")]
    fn begin(&mut self, action: FileAction, ctx: &egui::Context) {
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
    fn web_files(&mut self, ui: &Ui) {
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
    fn dialog(&mut self, _ctx: &egui::Context) {}

    #[cfg(not(target_arch = "wasm32"))]
    fn dialog(&mut self, ctx: &egui::Context) {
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

#[cfg(not(target_arch = "wasm32"))]
fn make_stepper(ctx: egui::Context) -> Box<dyn Stepper> {
    Box::new(runner::ThreadStepper::new(move || ctx.request_repaint()))
}

#[cfg(target_arch = "wasm32")]
fn make_stepper(_ctx: egui::Context) -> Box<dyn Stepper> {
    Box::new(runner::FrameStepper::new(web_time::Duration::from_millis(
        8,
    )))
}

impl eframe::App for LinesailApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.poll();
        #[cfg(target_arch = "wasm32")]
        self.web_files(ui);
        self.keys(ui);
        let now = Instant::now();
        if let Some(prev) = self.last_frame {
            self.time.tick((now - prev).as_secs_f64(), &self.live.times);
        }
        self.last_frame = Some(now);
        let ctx = ui.ctx().clone();

        egui::Panel::top("toolbar").show(ui, |ui| self.toolbar(ui));
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui));
            });
        egui::Panel::bottom("timeline").show(ui, |ui| {
            let end = self.live.times.last().copied().unwrap_or(0.0);
            for c in timeline_bar::show(ui, &self.time, &self.live.timeline, end) {
                self.command(c);
            }
        });
        if self.settings.show_plots {
            egui::Panel::right("plots")
                .resizable(true)
                .default_size(420.0)
                .show(ui, |ui| {
                    let base = self.baseline.as_ref().map(|b| &b.timeline);
                    if let Some(t) = plots::show(ui, &self.live.timeline, base, self.time.t_s) {
                        self.command(TimeCommand::SetTime(t));
                    }
                });
        }
        self.view.fit = self.fit_box();
        egui::CentralPanel::default().show(ui, |ui| {
            if let Some(scene) = self.scene() {
                let base = self.baseline.as_ref().and_then(|b| {
                    let times: Vec<f64> = scene.instants.iter().map(|i| i.t_s).collect();
                    Scene::at_times(b, &times).ok()
                });
                let r = view::show(ui, &scene, base.as_ref(), &mut self.view, 1);
                self.view_rect = Some(r.rect);
                if !self.first_drawn && self.live.outcome.is_some() {
                    self.first_drawn = true;
                    self.shown_after = Some(self.run_started.elapsed());
                    #[cfg(target_arch = "wasm32")]
                    if self.generation == 1 {
                        let map = view::paint::mapping(r.rect, &scene, &self.view);
                        let nodes: Vec<egui::Pos2> = scene.instants[0]
                            .line_nodes
                            .iter()
                            .chain(&scene.instants[0].canopy_nodes)
                            .map(|&p| map.to_screen(p))
                            .collect();
                        web::report_first_draw(web::since_page_load_ms(), r.rect, &nodes);
                    }
                }
            } else {
                ui.centered_and_justified(|ui| ui.label("running..."));
            }
        });
        self.dialog(&ctx);
        self.settings.time = self.time.clone();
        if self.time.playing || self.live.busy() {
            ctx.request_repaint();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, &self.settings);
    }
}

/// Opens the desktop app window.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("linesail")
            .with_inner_size([1500.0, 900.0]),
        ..Default::default()
    };
    eframe::run_native(
        "linesail",
        options,
        Box::new(|cc| Ok(Box::new(LinesailApp::new(cc)))),
    )
}
