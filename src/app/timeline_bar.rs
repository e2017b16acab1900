//! The timeline: transport buttons, speed and loop, jumps to events, and the scrub bar with
//! the events marked. It only sends [`TimeCommand`]s, as [`Action::Time`].

use super::time_control::{TimeCommand, TimeControl, SPEED_RANGE};
use super::Action;
use crate::sim::{EventKind, Timeline};
use eframe::egui::{self, pos2, vec2, Color32, Role, Sense, Stroke, Ui, WidgetInfo};

/// Label of the scrub bar (for accessibility and tests).
pub const SCRUB_LABEL: &str = "Timeline scrub bar";

/// Draws the timeline; returns the commands the user gave.
pub fn show(ui: &mut Ui, time: &TimeControl, timeline: &Timeline, end_s: f64) -> Vec<Action> {
    let mut cmds = Vec::new();
    // Wrapped: a narrow window (or a wide left panel) moves the last controls to a second
    // row instead of cutting them off.
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Start")
            .on_hover_text("Jump to the start (Home)")
            .clicked()
        {
            cmds.push(TimeCommand::Start);
        }
        if ui
            .button("Step back")
            .on_hover_text("One sample back (Left)")
            .clicked()
        {
            cmds.push(TimeCommand::Step(-1));
        }
        let play = if time.playing { "Pause" } else { "Play" };
        if ui
            .button(play)
            .on_hover_text("Play or pause (Space)")
            .clicked()
        {
            cmds.push(TimeCommand::TogglePlay);
        }
        if ui
            .button("Step forward")
            .on_hover_text("One sample forward (Right)")
            .clicked()
        {
            cmds.push(TimeCommand::Step(1));
        }
        if ui
            .button("End")
            .on_hover_text("Jump to the end (End)")
            .clicked()
        {
            cmds.push(TimeCommand::End);
        }
        transport_extras(ui, time, &mut cmds);
        ui.separator();
        jumps(ui, timeline, &mut cmds);
        ui.separator();
        // Whole, on the next row if it does not fit on this one.
        ui.add(
            egui::Label::new(egui::RichText::new(format!("t = {:.4} s", time.t_s)).monospace())
                .extend(),
        );
    });
    scrub_bar(ui, time, timeline, end_s, &mut cmds);
    cmds.into_iter().map(Action::Time).collect()
}

/// The loop switch and the speed slider.
fn transport_extras(ui: &mut Ui, time: &TimeControl, cmds: &mut Vec<TimeCommand>) {
    let mut looping = time.looping;
    if ui.checkbox(&mut looping, "Loop").changed() {
        cmds.push(TimeCommand::SetLoop(looping));
    }
    let mut speed = time.speed;
    let r = ui.add(
        egui::Slider::new(&mut speed, SPEED_RANGE.0..=SPEED_RANGE.1)
            .logarithmic(true)
            .text("x real time")
            .max_decimals(3),
    );
    if r.changed() {
        cmds.push(TimeCommand::SetSpeed(speed));
    }
}

/// The jumps to line stretch, canopy stretch and each tie break.
fn jumps(ui: &mut Ui, timeline: &Timeline, cmds: &mut Vec<TimeCommand>) {
    for (kind, label) in [
        (EventKind::LineStretch, "Line stretch"),
        (EventKind::CanopyStretch, "Canopy stretch"),
    ] {
        let at = timeline
            .events
            .iter()
            .find(|e| e.kind == kind)
            .map(|e| e.t_s);
        if ui
            .add_enabled(at.is_some(), egui::Button::new(label))
            .clicked()
        {
            cmds.push(TimeCommand::SetTime(at.unwrap_or(0.0)));
        }
    }
    let ties: Vec<_> = timeline
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::TieBreak { .. }))
        .collect();
    egui::ComboBox::from_label("jump to a tie break")
        .selected_text(format!("{} tie breaks", ties.len()))
        .show_ui(ui, |ui| {
            for e in ties {
                if ui
                    .selectable_label(
                        false,
                        format!("node {} at {:.4} s ({:.0} lb)", e.node, e.t_s, e.tension_lb),
                    )
                    .clicked()
                {
                    cmds.push(TimeCommand::SetTime(e.t_s));
                }
            }
        });
}

fn scrub_bar(
    ui: &mut Ui,
    time: &TimeControl,
    timeline: &Timeline,
    end_s: f64,
    cmds: &mut Vec<TimeCommand>,
) {
    let width = ui.available_width();
    let (rect, response) = ui.allocate_exact_size(vec2(width, 26.0), Sense::click_and_drag());
    response.widget_info(|| WidgetInfo::labeled(Role::Slider, true, SCRUB_LABEL));
    let end = end_s.max(1e-9);
    let x_of = |t: f64| rect.left() + (t / end).clamp(0.0, 1.0) as f32 * rect.width();
    let painter = ui.painter_at(rect);
    let track = egui::Rect::from_min_max(
        pos2(rect.left(), rect.center().y - 3.0),
        pos2(rect.right(), rect.center().y + 3.0),
    );
    painter.rect_filled(track, 3.0, ui.visuals().widgets.inactive.bg_fill);
    let recorded = timeline.samples.last().map_or(0.0, |s| s.t_s);
    painter.rect_filled(
        egui::Rect::from_min_max(track.min, pos2(x_of(recorded), track.max.y)),
        3.0,
        ui.visuals().selection.bg_fill.gamma_multiply(0.5),
    );
    for e in &timeline.events {
        let (h, color) = match e.kind {
            EventKind::LineStretch => (12.0, Color32::from_rgb(40, 160, 60)),
            EventKind::CanopyStretch => (12.0, Color32::from_rgb(200, 60, 40)),
            EventKind::TieBreak { .. } => (5.0, Color32::GRAY),
            EventKind::Deploy => continue,
        };
        let x = x_of(e.t_s);
        painter.line_segment(
            [pos2(x, rect.center().y - h), pos2(x, rect.center().y + h)],
            Stroke::new(2.0, color),
        );
    }
    let x = x_of(time.t_s);
    painter.circle_filled(
        pos2(x, rect.center().y),
        7.0,
        ui.visuals().strong_text_color(),
    );

    // Scrubbing starts on press, not on release.
    let pressed = response.is_pointer_button_down_on();
    if pressed {
        if !time.scrubbing {
            cmds.push(TimeCommand::BeginScrub);
        }
        if let Some(p) = response.interact_pointer_pos() {
            let t = f64::from((p.x - rect.left()) / rect.width()) * end;
            cmds.push(TimeCommand::SetTime(t));
        }
    } else if time.scrubbing {
        cmds.push(TimeCommand::EndScrub);
    }
}
