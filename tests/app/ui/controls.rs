//! The controls pane: the sliders, the case picker, the node-load picker and the field editor, each re-running the model.

use super::*;

#[test]
fn moving_a_slider_reruns_and_changes_the_summary() {
    let mut h = harness();
    let before = line_stretch(&h);
    assert_eq!(h.state().case().flight.aoa_deg, 20.0);
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "angle of attack")
        .set_value_accesskit(5.0);
    h.step();
    assert_eq!(h.state().case().flight.aoa_deg, 5.0);
    settle(&mut h);
    let after = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(after.case.flight.aoa_deg, 5.0);
    assert_ne!(after.summary.line_stretch_s.unwrap(), before);
    // The summary panel shows the new figure.
    let shown = format!("{:.4}", after.summary.line_stretch_s.unwrap());
    assert!(
        h.query_by_label(&shown).is_some(),
        "summary does not show {shown}"
    );
    // The view's title names what the slider set; Reset takes it back to the name.
    let title = h.state().scene().unwrap().title;
    assert_eq!(
        title,
        "F-111 release, Mach 1.28, 20 deg [set flight.aoa_deg = 5 deg]"
    );
    h.get_by_label("Reset").click();
    h.step();
    settle(&mut h);
    assert_eq!(
        h.state().scene().unwrap().title,
        "F-111 release, Mach 1.28, 20 deg"
    );
}

#[test]
fn the_field_editor_changes_any_case_field() {
    let mut h = harness();
    open_fields(&mut h, "bag");
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "ejection speed, ft/s")
        .set_value_accesskit(80.0);
    h.step();
    assert_eq!(h.state().case().bag.ejection_speed_ft_s, 80.0);
    settle(&mut h);
    assert_eq!(
        h.state()
            .live()
            .outcome
            .as_ref()
            .unwrap()
            .case
            .bag
            .ejection_speed_ft_s,
        80.0
    );
    // A value out of range is refused with its reason, and the case stays.
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "weight, lb")
        .set_value_accesskit(-3.0);
    h.step();
    h.step();
    assert_eq!(h.state().case().bag.weight_lb, 20.0);
    assert!(
        h.query_by_label_contains("must be > 0").is_some(),
        "the error is shown"
    );
}

#[test]
fn the_field_editor_turns_the_zigzag_control_on() {
    // A tall window, so that the lines' fields fit.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1700.0));
    settle(&mut h);
    open_fields(&mut h, "lines");
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "zigzag damping")
        .set_value_accesskit(0.3);
    h.step();
    assert_eq!(h.state().case().lines.zigzag_damping, 0.3);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(out.case.lines.zigzag_damping, 0.3);
    // The run is the library's for that case.
    let want = linesail::run(&out.case).unwrap();
    assert_eq!(out.summary.line_stretch_s, want.summary.line_stretch_s);
}

#[test]
fn the_case_picker_loads_a_builtin_case() {
    let mut h = harness();
    pick_case(&mut h, "ground");
    settle(&mut h);
    assert_eq!(h.state().case().name, "Ground ejection test");
    assert_eq!(
        h.state().live().outcome.as_ref().unwrap().case.name,
        "Ground ejection test"
    );
}

#[test]
fn the_node_load_picker_reruns_with_the_paper_s_scheme_and_the_check_flags_it() {
    let mut h = harness();
    assert_eq!(
        h.state().case().aero.node_load,
        linesail::case::NodeLoad::Centred
    );
    h.get_by_label("node load").click();
    h.step();
    h.step();
    h.get_by_label("paper").click();
    h.step();
    assert_eq!(
        h.state().case().aero.node_load,
        linesail::case::NodeLoad::Paper
    );
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(out.case.aero.node_load, linesail::case::NodeLoad::Paper);
    // The paper's scheme on the resolved F-111 inputs: the largest overshoot moves by more
    // than 5 % at twice the nodes (7.4 %), and the summary shows it flagged.
    let (text, flagged) = check_shown(&h, |s| s.max_overshoot_ft);
    assert!(flagged, "{text}");
    assert!(
        h.query_by_label(&text).is_some(),
        "the summary does not show {text}"
    );
    // Back to the resolved scheme.
    h.get_by_label("node load").click();
    h.step();
    h.step();
    h.get_by_label("centred").click();
    h.step();
    settle(&mut h);
    let shown = &h.state().live().outcome.as_ref().unwrap().case;
    assert_eq!(shown.aero.node_load, linesail::case::NodeLoad::Centred);
}

/// The left panel on its own, outside the app: it owns its state, and each slider of the
/// case's slider table, moved, comes back as the case with that field changed.
#[test]
fn the_left_panel_alone_returns_each_slider_s_edit() {
    use linesail::app::controls::{ControlsPanel, RunShown};
    use linesail::app::live::LiveRun;
    use linesail::app::Action;
    use linesail::case::SLIDERS;
    let case = linesail::case::builtin("f111").unwrap();
    let live = LiveRun::new(0, case.clone());
    struct State {
        panel: ControlsPanel,
        case: linesail::Case,
        live: LiveRun,
        got: Option<Action>,
    }
    let mut h = Harness::builder()
        .with_context_setup(linesail::view::fonts::install)
        .build_ui_state(
            |ui, s: &mut State| {
                let run = RunShown {
                    live: &s.live,
                    shown_after: None,
                    baseline: None,
                };
                if let Some(a) = s.panel.show(ui, &s.case, run, false) {
                    s.got = Some(a);
                }
            },
            State {
                panel: ControlsPanel::default(),
                case: case.clone(),
                live,
                got: None,
            },
        );
    h.run();
    for sl in SLIDERS {
        let v = sl.range.0 + 0.25 * (sl.range.1 - sl.range.0);
        h.get_by_role_and_label(egui::accesskit::Role::Slider, sl.label)
            .set_value_accesskit(v);
        h.run();
        match h.state_mut().got.take() {
            Some(Action::SetCase(c)) => {
                let c = *c;
                assert!(
                    ((sl.get)(&c) - v).abs() <= 1e-9 * v.abs().max(1.0),
                    "{}",
                    sl.path
                );
                let mut back = c.clone();
                (sl.set)(&mut back, (sl.get)(&case));
                assert_eq!(back, case, "{} changed another field", sl.path);
            }
            other => panic!("{}: {other:?}", sl.path),
        }
    }
}

#[test]
fn the_field_editor_makes_the_bag_a_body_and_sets_its_bridle() {
    use linesail::case::BagModel;
    // A tall window, so that the pilot's fields fit under the bag's.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1700.0));
    settle(&mut h);
    // The default case's bag is a body; the editor makes it MODEL.md's point first.
    assert!(h.query_by_label("peak bridle tension, lb").is_some());
    open_fields(&mut h, "bag");
    choose_bag_model(&mut h, "point");
    assert_eq!(h.state().case().bag.model, BagModel::Point);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert!(out.timeline.samples.iter().all(|s| s.bag_body.is_none()));
    assert!(h.query_by_label("peak bridle tension, lb").is_none());
    choose_bag_model(&mut h, "body");
    assert_eq!(h.state().case().bag.model, BagModel::Body);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(out.case.bag.model, BagModel::Body);
    assert!(out.timeline.samples.iter().all(|s| s.bag_body.is_some()));
    // The summary shows the bridle's peak tension, with its resolution check.
    assert!(h.query_by_label("peak bridle tension, lb").is_some());
    // The bridle's length in the pilot's section (the bag's closed first): the run's pilot
    // trails by the new length.
    h.get_by_label("bag").click();
    h.step();
    h.step();
    h.get_by_label("pilot").click();
    h.step();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "bridle length, ft")
        .set_value_accesskit(8.0);
    h.step();
    assert_eq!(h.state().case().pilot.bridle_length_ft, 8.0);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    let first = &out.timeline.samples[0];
    let pose = first.bag_body.unwrap();
    let trail = (pose.pilot_pos - pose.back(first.bag_pos)).length();
    assert!((trail - 8.0).abs() < 1e-9, "{trail}");
    // A pilot as heavy as the whole bag is refused with its reason, and the case stays.
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "weight, lb")
        .set_value_accesskit(25.0);
    h.step();
    h.step();
    assert_eq!(h.state().case().pilot.weight_lb, 5.0);
    assert!(h.query_by_label_contains("a body of its own").is_some());
}

#[test]
fn every_slider_s_tooltip_names_its_case_field_and_unit() {
    use linesail::case::SLIDERS;
    let mut h = harness();
    for sl in SLIDERS {
        let at = h
            .get_by_role_and_label(egui::accesskit::Role::Slider, sl.label)
            .rect()
            .center();
        h.hover_at(at);
        for _ in 0..4 {
            h.step();
        }
        let want = if sl.unit.is_empty() {
            sl.path.to_string()
        } else {
            format!("{} ({})", sl.path, sl.unit)
        };
        assert!(h.query_by_label(&want).is_some(), "no tooltip `{want}`");
    }
}
