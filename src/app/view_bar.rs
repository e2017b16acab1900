//! The view's own row above it: fit the run or the chain, follow the bag or the chain
//! while playing, the bag inset at its magnification (docs/guide/app.md, "Framing"), and
//! the chain coloured by tension or strain.
//! It holds no state: it changes the [`ViewControl`] it is lent, as the view's drag, scroll
//! and double-click do.

use crate::view::paint::ChainColour;
use crate::view::{Follow, Scene, ViewControl};
use eframe::egui::{self, Ui};

/// The label of the follow mode's list (tests find it by this).
pub const FOLLOW_LABEL: &str = "follow";
/// The label of the chain colouring's list.
pub const COLOUR_LABEL: &str = "colour";
/// The label of the inset's magnification.
pub const INSET_LABEL: &str = "magnification";
/// The inset's magnification when it is first switched on.
pub const INSET_DEFAULT: f64 = 4.0;

/// Draws the row's widgets into `ui` (a row the caller lays out); `scene` is what the
/// view shows now (the chain "Fit chain" frames).
pub fn show(ui: &mut Ui, scene: &Scene, control: &mut ViewControl) {
    {
        if ui
            .button("Fit run")
            .on_hover_text("Frame the whole run so far, which holds still while the time moves")
            .clicked()
        {
            control.view_box = None;
            control.follow = Follow::Off;
        }
        if ui
            .button("Fit chain")
            .on_hover_text(
                "Frame the chain and bag at the time shown (double-click the view does it too)",
            )
            .clicked()
        {
            control.view_box = Some(scene.chain_box());
            control.follow = Follow::Off;
        }
        egui::ComboBox::from_label(FOLLOW_LABEL)
            .selected_text(control.follow.name())
            .show_ui(ui, |ui| {
                for f in Follow::ALL {
                    ui.selectable_value(&mut control.follow, f, f.name());
                }
            })
            .response
            .on_hover_text(
                "Keep the bag (at the view's size) or the chain's box in view as the time moves; \
                 a drag stops it",
            );
        egui::ComboBox::from_label(COLOUR_LABEL)
            .selected_text(control.colour.name())
            .show_ui(ui, |ui| {
                for c in ChainColour::ALL {
                    ui.selectable_value(&mut control.colour, c, c.name());
                }
            })
            .response
            .on_hover_text(
                "Colour the segments by each instant, or by tension or strain from 0 to the \
                 largest so far (a colour bar shows the scale)",
            );
        let mut on = control.inset.is_some();
        if ui
            .checkbox(&mut on, "bag inset")
            .on_hover_text("The bag region magnified in the view's lower left")
            .changed()
        {
            control.inset = on.then_some(INSET_DEFAULT);
        }
        if let Some(k) = control.inset.as_mut() {
            let label = ui.label(INSET_LABEL);
            ui.add(
                egui::DragValue::new(k)
                    .range(2.0..=16.0)
                    .speed(0.1)
                    .suffix("x")
                    .max_decimals(0),
            )
            .labelled_by(label.id)
            .on_hover_text("The inset's scale over the view's, 2x to 16x");
        }
    }
}
