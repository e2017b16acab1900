//! Compare: a second case run beside the live one.

use super::*;

/// Opens the Compare menu: its label is "Compare", or "Compare: ..." while comparing (the
/// menu takes a second frame to open).
fn open_menu(h: &mut Harness<'static, LinesailApp>) {
    h.get_by_label_contains(linesail::app::compare::MENU)
        .click();
    h.step();
    h.step();
}

#[test]
fn compare_runs_a_second_case_beside_the_live_one_and_its_summary_is_the_library_s() {
    use linesail::app::compare::With;
    use linesail::view::paint::VIEW_LABEL;
    let mut h = harness();
    open_menu(&mut h);
    h.get_by_label("f111_paper").click();
    h.step();
    settle_compare(&mut h);
    let r = h.state().compare().unwrap();
    assert_eq!(r.with, With::Builtin("f111_paper".into()));
    let want = linesail::run(&linesail::case::builtin("f111_paper").unwrap()).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    let live = linesail::run(h.state().case()).unwrap();
    assert_eq!(
        h.state().live().outcome.as_ref().unwrap().summary,
        live.summary,
        "the live run is its own"
    );
    // Two views, one above the other, and the summary's compare column with the difference.
    assert_eq!(h.query_all_by_label(VIEW_LABEL).count(), 2);
    assert!(h.query_by_label("compare").is_some());
    let ls = |s: &linesail::Summary| s.line_stretch_s.unwrap();
    let diff = format!("{:+.4}", ls(&live.summary) - ls(&want.summary));
    assert!(
        h.query_by_label(&diff).is_some(),
        "the line stretch's difference {diff} is shown"
    );
    // The compare scene is at the live time.
    h.get_by_label("Line stretch").click();
    h.step();
    let t = h.state().time().t_s;
    let scene = h.state().compare_scene().unwrap();
    assert_eq!(scene.instants[0].t_s, want.timeline.nearest(t).unwrap().t_s);
    // Stop comparing: one view again.
    open_menu(&mut h);
    h.get_by_label("Stop comparing").click();
    h.step();
    h.step();
    assert!(h.state().compare().is_none());
    assert_eq!(h.query_all_by_label(VIEW_LABEL).count(), 1);
}

#[test]
fn compare_with_one_field_changed_follows_the_live_case() {
    use linesail::app::compare::{With, CHANGED_LABEL};
    let mut h = harness();
    open_menu(&mut h);
    h.get_by_label(CHANGED_LABEL).click();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, CHANGED_LABEL)
        .type_text("aero.node_load=paper");
    h.step();
    h.get_by_label("Run").click();
    h.step();
    settle_compare(&mut h);
    let changed = |case: &linesail::Case| {
        linesail::case::with_overrides(case, [("aero.node_load", "paper")]).unwrap()
    };
    let r = h.state().compare().unwrap();
    assert_eq!(r.with, With::Changed("aero.node_load=paper".into()));
    let want = linesail::run(&changed(h.state().case())).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    // A slider moves the live case, and the second case with it.
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "angle of attack")
        .set_value_accesskit(10.0);
    h.step();
    settle(&mut h);
    settle_compare(&mut h);
    let r = h.state().compare().unwrap();
    assert_eq!(r.live.case.flight.aoa_deg, 10.0);
    let want = linesail::run(&changed(h.state().case())).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    // A field that does not exist is refused with its reason, and nothing is compared.
    open_menu(&mut h);
    h.get_by_label("Stop comparing").click();
    h.step();
    h.step();
    open_menu(&mut h);
    let field = h.get_by_role_and_label(egui::accesskit::Role::TextInput, CHANGED_LABEL);
    field.click();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, CHANGED_LABEL)
        .type_text("X");
    h.step();
    h.get_by_label("Run").click();
    h.step();
    h.step();
    assert!(h.state().compare().is_none());
    assert!(h.query_by_label_contains("cannot compare").is_some());
}

#[test]
fn compare_takes_a_case_file_through_the_file_browser() {
    use linesail::app::compare::FILE_LABEL;
    let mut h = harness();
    open_menu(&mut h);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/f111_paper.ron");
    h.get_by_label(FILE_LABEL).click();
    for _ in 0..3 {
        h.step();
    }
    assert!(h
        .query_by_label_contains("Compare with a case file")
        .is_some());
    fill_file_browser(&mut h, path.to_str().unwrap());
    settle_compare(&mut h);
    let r = h.state().compare().expect("comparing");
    let text = std::fs::read_to_string(&path).unwrap();
    let want = linesail::run(&linesail::case::from_ron(&text, "f111_paper.ron").unwrap()).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    assert_eq!(r.with.label(), want.case.name);
}
