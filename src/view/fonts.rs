//! The fonts every view draws with, the app's and the off-screen renderer's alike: egui's
//! default set (Ubuntu Light, Hack, egui's icons) with the two text fonts cut down to the
//! characters linesail needs (assets/fonts/README.md), which keeps the web module smaller.
//! The desktop adds two symbol fonts for its file browser.

use eframe::egui::{self, FontData, FontDefinitions, FontFamily, FontTweak};
use std::sync::Arc;

/// The font definitions: egui's default families, on the subset fonts.
pub fn definitions() -> FontDefinitions {
    let mut defs = FontDefinitions::empty();
    let mut add = |name: &str, bytes: &'static [u8], scale: f32| {
        let data = FontData::from_static(bytes).tweak(FontTweak {
            scale,
            ..Default::default()
        });
        defs.font_data.insert(name.to_string(), Arc::new(data));
    };
    add(
        "Ubuntu-Light",
        include_bytes!("../../assets/fonts/Ubuntu-Light-subset.ttf"),
        1.0,
    );
    add(
        "Hack",
        include_bytes!("../../assets/fonts/Hack-Regular-subset.ttf"),
        1.0,
    );
    // egui's own scale for its icons and emoji fonts.
    add(
        "egui-icons",
        include_bytes!("../../assets/fonts/egui-icons.ttf"),
        0.90,
    );
    #[cfg(target_arch = "wasm32")]
    let fallback = ["egui-icons"];
    #[cfg(not(target_arch = "wasm32"))]
    let fallback = {
        add(
            "NotoEmoji-Regular",
            include_bytes!("../../assets/fonts/NotoEmoji-Regular.ttf"),
            0.81,
        );
        add(
            "emoji-icon-font",
            include_bytes!("../../assets/fonts/emoji-icon-font.ttf"),
            0.90,
        );
        ["egui-icons", "NotoEmoji-Regular", "emoji-icon-font"]
    };
    let family = |fonts: &[&str]| -> Vec<String> {
        fonts
            .iter()
            .chain(&fallback)
            .map(|n| n.to_string())
            .collect()
    };
    defs.families
        .insert(FontFamily::Monospace, family(&["Hack", "Ubuntu-Light"]));
    defs.families
        .insert(FontFamily::Proportional, family(&["Ubuntu-Light"]));
    defs
}

/// Installs [`definitions`] in `ctx`.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
