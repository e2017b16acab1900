//! The toolbar: the case picker, the file buttons, the recent files, reset, overlay,
//! baseline, plots and map switches, the shortcut overlay's button, and under them what
//! the app is doing and the status line. It holds no state of its
//! own and changes none: it draws what [`ToolbarView`] and the settings show, and returns
//! what it asks of the app, its switches' flips too, as [`Action`]s.

use super::dialogs::FileAction;
use super::layout::Pane;
use super::settings::Settings;
use super::{Action, Status};
use crate::case::{self, Case};
use eframe::egui::{self, Ui};

/// What the toolbar shows.
pub struct ToolbarView<'a> {
    /// Where the case came from: a built-in name, a file, "link".
    pub source: &'a str,
    /// The case shown (the web's link carries it).
    pub case: &'a Case,
    /// Whether a run is pinned as the baseline.
    pub has_baseline: bool,
    /// The case compared with the live one, if any (the web's link carries it too).
    pub compare_case: Option<&'a Case>,
    /// The panes' layout (the View menu switches them).
    pub layout: &'a egui_tiles::Tree<super::layout::Pane>,
    /// The graphics backend and adapter.
    pub adapter: &'a str,
    /// The status line.
    pub status: Option<&'a Status>,
    /// What the app is doing, and how far along where known ([`super::activity`]).
    pub activity: super::activity::Activity,
}

/// Draws the toolbar from `view` and `settings` (the overlay switch and the recent files it
/// lists); what it asks for, the switches it flips among them, comes back in order.
pub fn show(ui: &mut Ui, view: ToolbarView<'_>, settings: &Settings) -> Vec<Action> {
    let mut asked = Vec::new();
    ui.horizontal_wrapped(|ui| {
        // Closer than egui's default, so that the row fits in one line at 1280 wide.
        ui.spacing_mut().item_spacing.x = 4.0;
        case_and_files(ui, &view, settings, &mut asked);
        ui.separator();
        switches(ui, &view, settings, &mut asked);
    });
    ui.horizontal(|ui| {
        // The backend on the right of the status row: the buttons' row fits at 1280 wide.
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            ui.weak(view.adapter)
                .on_hover_text("The graphics backend drawing this window");
            ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                activity_row(ui, &view.activity);
            });
        });
    });
    if let Some(s) = view.status {
        let color = if s.error {
            ui.visuals().error_fg_color
        } else {
            ui.visuals().text_color()
        };
        ui.colored_label(color, &s.text);
    }
    asked
}

/// The case picker, the file buttons and menus, the web's link and Reset.
fn case_and_files(
    ui: &mut Ui,
    view: &ToolbarView<'_>,
    settings: &Settings,
    asked: &mut Vec<Action>,
) {
    egui::ComboBox::from_label("built-in cases")
        .selected_text(format!("case: {}", view.source))
        .show_ui(ui, |ui| {
            for b in case::BUILTIN {
                if ui
                    .selectable_label(view.source == b.name, b.name)
                    .on_hover_text(b.title)
                    .clicked()
                {
                    asked.push(Action::LoadBuiltin(b.name));
                }
            }
        });
    let actions: &[FileAction] = &[
        FileAction::OpenCase,
        FileAction::OpenData,
        FileAction::SaveCase,
        // The web's exports are buttons of their own; the desktop's four share a menu,
        // which keeps the toolbar one row at 1280 px.
        #[cfg(target_arch = "wasm32")]
        FileAction::ExportPng,
        #[cfg(target_arch = "wasm32")]
        FileAction::ExportCsv,
        #[cfg(target_arch = "wasm32")]
        FileAction::ExportReport,
    ];
    for &action in actions {
        if ui.button(format!("{}...", action.title())).clicked() {
            asked.push(Action::Begin(action));
        }
    }
    // The animation is desktop only: it needs the off-screen renderer.
    #[cfg(not(target_arch = "wasm32"))]
    ui.menu_button("Export", |ui| {
        for action in [
            FileAction::ExportPng,
            FileAction::ExportCsv,
            FileAction::ExportReport,
            FileAction::ExportAnimation,
        ] {
            if ui.button(format!("{}...", action.title())).clicked() {
                asked.push(Action::Begin(action));
                ui.close();
            }
        }
    });
    #[cfg(not(target_arch = "wasm32"))]
    recent_menu(ui, &settings.recent_files, asked);
    #[cfg(target_arch = "wasm32")]
    if ui
        .button("Copy link")
        .on_hover_text("A link that opens this case: the case is in the address")
        .clicked()
    {
        asked.push(Action::Status(
            match super::web::link_to(view.case, view.compare_case) {
                Ok(url) => {
                    ui.ctx().copy_text(url.clone());
                    Status {
                        text: format!(
                            "link copied ({} characters); the address bar has it too",
                            url.len()
                        ),
                        error: false,
                    }
                }
                Err(e) => Status {
                    text: format!("no link: {e}"),
                    error: true,
                },
            },
        ));
    }
    // Only the web's link reads the cases.
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (view.case, view.compare_case);
    if ui
        .button("Reset")
        .on_hover_text("Back to the case as loaded")
        .clicked()
    {
        asked.push(Action::Reset);
    }
    // The recent files are the desktop's.
    #[cfg(target_arch = "wasm32")]
    let _ = settings;
}

/// The view's switches (overlay, baseline, the panes), the shortcut overlay's button and
/// the View menu.
fn switches(ui: &mut Ui, view: &ToolbarView<'_>, settings: &Settings, asked: &mut Vec<Action>) {
    let mut overlay = settings.overlay;
    if ui
        .checkbox(&mut overlay, "Overlay")
        .on_hover_text("Instants every 0.05 s up to now (Fig. 11)")
        .changed()
    {
        asked.push(Action::Overlay(overlay));
    }
    let mut has_baseline = view.has_baseline;
    if ui
        .button("Pin baseline")
        .on_hover_text("Keep this run, faded, under the next ones")
        .clicked()
    {
        asked.push(Action::PinBaseline);
        // Pinned from this frame on: its Clear button is drawn at once.
        has_baseline = true;
    }
    if has_baseline && ui.button("Clear baseline").clicked() {
        asked.push(Action::ClearBaseline);
    }
    // What is shown is the layout's; a switch asks to open or close its pane.
    for (pane, label, hover) in [
        (
            Pane::Plots,
            "Plots",
            "The time histories and the tension along the chain, on the right",
        ),
        (
            Pane::Map,
            "Map",
            "A coarse line-sail map of this case over angle of attack and pilot factor, computed after each run; click a cell to load it",
        ),
    ] {
        let mut open = super::layout::is_open(view.layout, pane);
        if ui.checkbox(&mut open, label).on_hover_text(hover).changed() {
            asked.push(Action::OpenPane(pane, open));
        }
    }
    ui.separator();
    if ui
        .button("?")
        .on_hover_text("Keys and gestures (? or F1)")
        .clicked()
    {
        asked.push(Action::ToggleShortcuts);
    }
    let (switched, reset) = super::layout::view_menu(ui, view.layout);
    asked.extend(switched.into_iter().map(|(p, o)| Action::OpenPane(p, o)));
    if reset {
        asked.push(Action::ResetLayout);
    }
}

/// What runs in the background: a progress bar or a spinner, and its words.
fn activity_row(ui: &mut Ui, a: &super::activity::Activity) {
    match a.progress {
        Some(f) => {
            ui.add(egui::ProgressBar::new(f).desired_width(90.0));
        }
        None if a.busy => {
            ui.spinner();
        }
        None => {}
    }
    ui.weak(&a.text);
}

/// The Recent menu: case and data files opened before, newest first.
#[cfg(not(target_arch = "wasm32"))]
fn recent_menu(ui: &mut Ui, recent: &[String], asked: &mut Vec<Action>) {
    ui.menu_button("Recent", |ui| {
        if recent.is_empty() {
            ui.weak("no files opened yet");
        }
        for p in recent {
            if ui.button(p).clicked() {
                asked.push(match FileAction::for_file(p) {
                    Some(action) => Action::Perform(action, p.clone()),
                    None => Action::Status(Status {
                        text: format!("{p}: not a .ron case or .csv data file"),
                        error: true,
                    }),
                });
                ui.close();
            }
        }
    });
}
