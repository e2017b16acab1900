//! The window as a whole: the settings kept between sessions, the panes as tiles, the toolbar, the status line, the shortcut overlay and the app's pictures.

use super::*;

#[test]
fn the_last_case_and_playback_settings_persist() {
    use eframe::App;
    let mut h = harness();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "Mach")
        .set_value_accesskit(1.1);
    h.step();
    settle(&mut h);
    let mut store = Memory::default();
    h.state_mut().save(&mut store);
    let settings: linesail::app::settings::Settings =
        eframe::get_value(&store, eframe::APP_KEY).unwrap();
    let saved =
        linesail::case::from_ron(settings.last_case_ron.as_deref().unwrap(), "saved").unwrap();
    assert_eq!(&saved, h.state().case());
    assert_eq!(saved.flight.mach, 1.1);
    assert_eq!(settings.time.speed, h.state().time().speed);

    // A new app started with that storage opens the same case.
    let again = reopened(store);
    assert_eq!(again.state().case(), &saved);
}

#[test]
fn speed_loop_overlay_and_panels_set_in_the_ui_persist() {
    use eframe::App;
    use linesail::app::settings::Settings;
    let mut h = harness();
    let before = h.state().time().clone();
    assert!(before.looping && h.query_by_label_contains("separation, ft").is_some());
    assert_eq!(h.state().scene().unwrap().instants.len(), 1);
    h.get_by_label("Loop").click();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "x real time")
        .set_value_accesskit(0.5);
    h.get_by_label("Overlay").click();
    h.get_by_label("Plots").click();
    h.step();
    h.step();
    let mut store = Memory::default();
    h.state_mut().save(&mut store);
    let saved: Settings = eframe::get_value(&store, eframe::APP_KEY).unwrap();
    assert_eq!(
        (
            saved.time.speed,
            saved.time.looping,
            saved.overlay,
            linesail::app::layout::is_open(
                saved.layout.as_ref().unwrap(),
                linesail::app::layout::Pane::Plots
            )
        ),
        (0.5, false, true, false)
    );
    // A new app started with that storage reads them back and shows them.
    let mut again = reopened(store);
    let time = again.state().time();
    assert_eq!((time.speed, time.looping), (0.5, false));
    assert!(
        again.query_by_label_contains("separation, ft").is_none(),
        "the plots panel stays closed"
    );
    assert!(
        again.state().scene().unwrap().instants.len() > 1,
        "the overlay stays on"
    );
    // And the widgets hold them: the Loop box, clicked once more, turns looping back on.
    again.get_by_label("Loop").click();
    again.step();
    assert!(again.state().time().looping);
}

/// Redraws the docs' pictures of the app (assets/app.png, app_map.png, app_data.png,
/// app_inspect.png, app_compare.png) from
/// the real app, as the other tests drive it; not a check, so run by hand after a change
/// that moves the figures (`cargo test --test app -- --ignored app_pictures`, beside
/// scripts/pictures.sh), then look at them.
#[test]
#[ignore]
fn app_pictures() {
    let mut h = harness();
    picture(&mut h, "app.png");
    h.get_by_label("Map").click();
    h.step();
    map_complete(&mut h);
    settle(&mut h);
    picture(&mut h, "app_map.png");
    h.get_by_label("Map").click();
    h.step();
    pick_case(&mut h, "ground");
    settle(&mut h);
    let path = ground_data();
    file_dialog(&mut h, "Open data...", path.to_str().unwrap());
    h.step();
    settle(&mut h);
    picture(&mut h, "app_data.png");
    // The F-111 at line stretch framed by its chain, the bag inset on, segment 20 pinned
    // and the pointer over node 24.
    h.get_by_label("Close data").click();
    h.step();
    pick_case(&mut h, "f111");
    settle(&mut h);
    h.get_by_label("Line stretch").click();
    h.step();
    h.get_by_label("Fit chain").click();
    h.step();
    h.get_by_label("bag inset").click();
    h.step();
    let inst = h.state().scene().unwrap().instants[0].clone();
    let at = on_screen(&h, 0.5 * (inst.line_nodes[19] + inst.line_nodes[20]));
    click(&mut h, at);
    h.hover_at(on_screen(&h, inst.line_nodes[23]));
    for _ in 0..4 {
        h.step();
    }
    picture(&mut h, "app_inspect.png");
    // Compare: the resolved F-111 above, the paper's below, at line stretch.
    h.get_by_label("bag inset").click();
    h.step();
    h.get_by_label(linesail::app::compare::MENU).click();
    h.step();
    h.step();
    h.get_by_label("f111_paper").click();
    h.step();
    settle_compare(&mut h);
    h.get_by_label("Fit run").click();
    h.step();
    h.hover_at(egui::pos2(5.0, 890.0));
    h.step();
    picture(&mut h, "app_compare.png");
}

#[test]
fn the_shortcut_overlay_opens_on_its_key_and_its_button_and_lists_the_gestures() {
    use linesail::app::help::{SHORTCUTS, TITLE};
    let mut h = harness();
    assert!(!h.state().shortcuts_open());
    h.key_press(Key::Questionmark);
    h.step();
    h.step();
    assert!(h.state().shortcuts_open());
    assert!(h.query_by_label(TITLE).is_some(), "the window is drawn");
    for (key, what) in SHORTCUTS {
        assert!(h.query_by_label(key).is_some(), "{key} listed");
        assert!(h.query_by_label(what).is_some(), "{what} listed");
    }
    h.key_press(Key::Escape);
    h.step();
    h.step();
    assert!(!h.state().shortcuts_open());
    h.get_by_label("?").click();
    h.step();
    assert!(h.state().shortcuts_open());
}

#[test]
fn the_status_line_says_what_the_app_is_doing() {
    let mut h = harness();
    assert!(h
        .query_by_label("idle: the run and its checks are in")
        .is_some());
    // The map's cells come in after the run and its checks, counted on the line.
    h.get_by_label("Map").click();
    h.step();
    h.step();
    let (done, all) = h.state().map_panel().progress();
    assert!(done < all);
    assert!(
        h.query_by_label_contains(&format!(" of {all} cells"))
            .is_some(),
        "the map's progress is on the status line"
    );
}

#[test]
fn the_panes_are_tiles_that_resize_move_close_and_come_back_after_a_restart() {
    use eframe::App;
    use linesail::app::layout::{self, Pane};
    let mut h = harness_stepping(0.05);
    // The default: the controls on the left, the view largest, the plots on its right.
    let (c, v, p) = (
        pane_rect(&h, Pane::Controls),
        pane_rect(&h, Pane::View),
        pane_rect(&h, Pane::Plots),
    );
    assert!(c.center().x < v.center().x && v.center().x < p.center().x);
    assert!(v.width() > c.width() && v.width() > p.width());
    assert!(!layout::is_open(h.state().layout(), Pane::Map));
    assert!(
        !layout::is_open(h.state().layout(), Pane::Data),
        "until data is opened"
    );
    // Resize: the gap between the controls and the view dragged 120 points right.
    let gap = egui::pos2(0.5 * (c.right() + v.left()), v.center().y);
    drag(&mut h, gap, gap + egui::vec2(120.0, 0.0));
    let wider = pane_rect(&h, Pane::Controls);
    assert!(
        (wider.width() - c.width() - 120.0).abs() < 10.0,
        "{} wide, from {}",
        wider.width(),
        c.width()
    );
    // Move: the plots' tab dragged onto the left edge of the controls' tile.
    let tab = h.get_by_label(Pane::Plots.title()).rect().center();
    let onto = egui::pos2(wider.left() + 0.1 * wider.width(), wider.center().y);
    drag(&mut h, tab, onto);
    let (p, c) = (pane_rect(&h, Pane::Plots), pane_rect(&h, Pane::Controls));
    assert!(
        p.center().x < c.center().x,
        "the plots {p:?} now left of the controls {c:?}"
    );
    // Close the view's tab, and open it again from the View menu.
    h.get_by_label("View").click();
    h.step();
    h.step();
    assert!(
        h.query_by_label("Reset layout").is_some(),
        "the View menu is open"
    );
    let menu_entry = |h: &Harness<'static, LinesailApp>| {
        h.get_by_role_and_label(egui::accesskit::Role::CheckBox, Pane::View.title())
            .rect()
            .center()
    };
    let at = menu_entry(&h);
    click(&mut h, at);
    h.step();
    assert!(!layout::is_open(h.state().layout(), Pane::View));
    assert!(h
        .query_by_label(linesail::view::paint::VIEW_LABEL)
        .is_none());
    // The menu closed with the click; open it again.
    h.get_by_label("View").click();
    h.step();
    h.step();
    let at = menu_entry(&h);
    click(&mut h, at);
    h.step();
    h.step();
    assert!(layout::is_open(h.state().layout(), Pane::View));
    assert!(h
        .query_by_label(linesail::view::paint::VIEW_LABEL)
        .is_some());
    // A restart finds the same layout.
    let before = h.state().layout().clone();
    let shown = [Pane::Controls, Pane::View, Pane::Plots];
    let rects: Vec<_> = shown.iter().map(|&q| pane_rect(&h, q)).collect();
    let mut store = Memory::default();
    h.state_mut().save(&mut store);
    let mut again = reopened(store);
    again.step();
    assert!(again.state().layout() == &before, "the layout persists");
    let after: Vec<_> = shown.iter().map(|&q| pane_rect(&again, q)).collect();
    for (a, b) in rects.iter().zip(&after) {
        assert!(
            (a.min - b.min).length() < 1.0 && (a.max - b.max).length() < 1.0,
            "{a:?} {b:?}"
        );
    }
    // Reset layout: the default again.
    again.get_by_label("View").click();
    again.step();
    again.step();
    again.get_by_label("Reset layout").click();
    again.step();
    again.step();
    let (c2, v2) = (
        pane_rect(&again, Pane::Controls),
        pane_rect(&again, Pane::View),
    );
    assert!(c2.center().x < v2.center().x);
    assert!((c2.width() - c.width()).abs() < 140.0 && v2.width() > c2.width());
}

#[test]
fn the_toolbar_and_the_summary_fit_at_1280x720() {
    let mut h = harness_sized(0.25, egui::vec2(1280.0, 720.0));
    settle(&mut h);
    settle_until(
        &mut h,
        |app| app.live().probe.is_some(),
        "the rounding probe",
    );
    // One row of buttons: the first and the last on one line.
    let first = h.get_by_label("built-in cases").rect();
    let last = h.get_by_label("View").rect();
    assert!(
        (first.center().y - last.center().y).abs() < 4.0,
        "{first:?} {last:?}"
    );
    assert!(last.right() <= 1280.0);
    // The summary's last column ends before the view's pane begins.
    let pane = h.get_by_label("Deployment").rect();
    for label in ["rounding", "13 of 13"] {
        let r = h.get_by_label(label).rect();
        assert!(
            r.right() <= pane.left(),
            "{label} at {r:?}, the view from {pane:?}"
        );
    }
}
