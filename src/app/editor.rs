//! Every case field, grouped as in the case file, each with its unit: numbers, switches,
//! options and tables. A change that does not validate shows its error and leaves the case.

use crate::case::{set_path, validate, Case};
use eframe::egui::{self, Ui};
use serde_json::Value;
use std::collections::HashMap;

/// Choices of the option fields.
const OPTIONS: [(&str, &[&str]); 9] = [
    ("aero.node_load", &["centred", "segment", "paper"]),
    ("bag.payout", &["discrete", "crossing", "continuous"]),
    ("bag.model", &["point", "body"]),
    ("bag.crossflow", &["none", "cylinder"]),
    ("bag.exit_velocity", &["centre", "mouth"]),
    ("pilot.after_canopy_stretch", &["attached", "released"]),
    ("aero.crossflow_mach", &["normal", "freestream"]),
    ("aero.skin_friction", &["paper", "prandtl"]),
    (
        "solver.integrator",
        &["symplectic", "euler", "implicit_tension"],
    ),
];

pub use crate::units::unit_label;

/// Text being typed into table fields, by path (applied on Enter or focus loss).
#[derive(Debug, Default)]
pub struct EditorState {
    drafts: HashMap<String, String>,
    /// The last error, with its path.
    pub error: Option<(String, String)>,
}

/// Draws the editor; returns the edited case when a field changed and validated.
pub fn show(ui: &mut Ui, case: &Case, state: &mut EditorState) -> Option<Case> {
    let root = serde_json::to_value(case).expect("a case serializes");
    let mut changed = None;
    let Value::Object(sections) = &root else {
        return None;
    };
    for (section, body) in sections {
        match body {
            Value::Object(fields) => {
                egui::CollapsingHeader::new(section.as_str())
                    .id_salt(("editor", section))
                    .show(ui, |ui| {
                        egui::Grid::new(("fields", section))
                            .num_columns(2)
                            .show(ui, |ui| {
                                for (key, value) in fields {
                                    let path = format!("{section}.{key}");
                                    let (name, unit) = unit_label(key);
                                    let label = ui
                                        .label(if unit.is_empty() {
                                            name
                                        } else {
                                            format!("{name}, {unit}")
                                        })
                                        .on_hover_text(&path);
                                    if let Some(text) = field(ui, &path, value, state, label.id) {
                                        changed = Some((path, text));
                                    }
                                    ui.end_row();
                                }
                            });
                    });
            }
            _ => {
                let path = section.clone();
                ui.horizontal(|ui| {
                    let label = ui.label(section.as_str());
                    if let Some(text) = field(ui, &path, body, state, label.id) {
                        changed = Some((path, text));
                    }
                });
            }
        }
    }
    if let Some((err_path, err)) = &state.error {
        ui.colored_label(ui.visuals().error_fg_color, format!("{err_path}: {err}"));
    }
    let (path, text) = changed?;
    match set_path(case, &path, &text).and_then(|c| validate(&c).map(|_| c)) {
        Ok(c) => {
            state.error = None;
            state.drafts.remove(&path);
            Some(c)
        }
        Err(e) => {
            state.error = Some((path, e.to_string()));
            None
        }
    }
}

/// One field's widget, named by its label (`label`); returns the new value as text when it
/// changed.
fn field(
    ui: &mut Ui,
    path: &str,
    value: &Value,
    state: &mut EditorState,
    label: egui::Id,
) -> Option<String> {
    if let Some((_, options)) = OPTIONS.iter().find(|(p, _)| *p == path) {
        let current = value.as_str().unwrap_or_default().to_string();
        let mut out = None;
        egui::ComboBox::from_id_salt(path)
            .selected_text(&current)
            .show_ui(ui, |ui| {
                for o in options.iter() {
                    if ui.selectable_label(current == *o, *o).clicked() && current != *o {
                        out = Some(o.to_string());
                    }
                }
            })
            .response
            .labelled_by(label);
        return out;
    }
    match value {
        Value::Bool(b) => {
            let mut v = *b;
            ui.checkbox(&mut v, "")
                .labelled_by(label)
                .changed()
                .then(|| v.to_string())
        }
        Value::Number(n) if n.is_u64() => {
            let mut v = n.as_u64().unwrap_or(0);
            ui.add(egui::DragValue::new(&mut v).range(0..=100_000))
                .labelled_by(label)
                .changed()
                .then(|| v.to_string())
        }
        Value::Number(n) => {
            let mut v = n.as_f64().unwrap_or(0.0);
            let speed = v.abs().max(1e-3) * 0.01;
            ui.add(egui::DragValue::new(&mut v).speed(speed).max_decimals(6))
                .labelled_by(label)
                .changed()
                .then(|| v.to_string())
        }
        _ => {
            // Tables, lists, optional values and names: typed as JSON or RON.
            let shown = if let Value::String(s) = value {
                s.clone()
            } else {
                value.to_string()
            };
            let draft = state
                .drafts
                .entry(path.to_string())
                .or_insert_with(|| shown.clone());
            if !ui.memory(|m| m.has_focus(egui::Id::unique(("draft", path))))
                && *draft != shown
                && state.error.as_ref().is_none_or(|(p, _)| p != path)
            {
                *draft = shown.clone();
            }
            let r = ui
                .add(
                    egui::TextEdit::singleline(draft)
                        .id(egui::Id::unique(("draft", path)))
                        .desired_width(260.0),
                )
                .labelled_by(label);
            let commit = r.lost_focus() && *draft != shown;
            commit.then(|| draft.clone())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_come_from_the_field_names() {
        assert_eq!(unit_label("weight_lb"), ("weight".into(), "lb"));
        assert_eq!(
            unit_label("ejection_speed_ft_s"),
            ("ejection speed".into(), "ft/s")
        );
        assert_eq!(unit_label("weight_lb_per_ft"), ("weight".into(), "lb/ft"));
        assert_eq!(unit_label("cds_ft2"), ("cds".into(), "ft^2"));
        assert_eq!(
            unit_label("bending_stiffness_lb_ft2"),
            ("bending stiffness".into(), "lb ft^2")
        );
        assert_eq!(unit_label("aoa_deg"), ("aoa".into(), "deg"));
        assert_eq!(unit_label("filter_hz"), ("filter".into(), "Hz"));
        assert_eq!(unit_label("count"), ("count".into(), ""));
    }
}
