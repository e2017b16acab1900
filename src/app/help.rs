//! The keyboard-shortcut overlay (`?` or F1, or the toolbar's "?"): every key and pointer
//! gesture the app answers, in one window. It owns whether it is open.

use eframe::egui::{self, Key};

/// The overlay's window title (tests find it by this).
pub const TITLE: &str = "Keys and gestures";

/// Every shortcut: what to press, and what it does.
pub const SHORTCUTS: [(&str, &str); 14] = [
    ("Space", "play or pause"),
    ("Left / Right", "one sample back / forward"),
    ("Home / End", "the start / the end of the run"),
    ("? or F1", "this list"),
    ("Escape", "close this list"),
    ("drag in the view", "pan (stops a follow)"),
    ("scroll in the view", "zoom about the pointer"),
    (
        "double-click in the view",
        "fit the chain at the time shown",
    ),
    (
        "hover in the view",
        "read a node, segment, the bag or the pilot",
    ),
    (
        "click in the view",
        "pin what is under the pointer to the plots",
    ),
    ("click in a plot", "set the time"),
    ("drag in a plot", "pan every time plot"),
    ("right-drag in a plot", "box zoom every time plot"),
    ("double-click in a plot", "fit the plots again"),
];

/// The overlay's state.
#[derive(Debug, Default)]
pub struct Shortcuts {
    /// Whether the window is open.
    pub open: bool,
}

impl Shortcuts {
    /// Opens or closes on its keys (unless a text field has the keyboard).
    pub fn keys(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        ctx.input(|i| {
            if i.key_pressed(Key::Questionmark) || i.key_pressed(Key::F1) {
                self.open = !self.open;
            }
            if i.key_pressed(Key::Escape) {
                self.open = false;
            }
        });
    }

    /// Draws the window when open.
    pub fn show(&mut self, ctx: &egui::Context) {
        let mut open = self.open;
        egui::Window::new(TITLE)
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                    for (key, what) in SHORTCUTS {
                        ui.strong(key);
                        ui.label(what);
                        ui.end_row();
                    }
                });
            });
        self.open = open;
    }
}
