//! The timeline: the scrub bar, play at the chosen speed, the keys and the event buttons.

use super::*;

#[test]
fn scrubbing_changes_the_frame_shown() {
    let mut h = harness();
    // The paper's F-111, whose look stays put when the resolved model's numbers move (as in
    // the render goldens), with the plots closed: the snapshot is of the view and the
    // timeline, not of the model's figures.
    pick_case(&mut h, "f111_paper");
    settle(&mut h);
    h.get_by_label("Plots").click();
    h.step();
    let bar = h.get_by_label(SCRUB_LABEL).rect();
    let at = |f: f32| egui::pos2(bar.left() + f * bar.width(), bar.center().y);
    // Press at 30 % of the run: the time moves on press, before any release.
    h.hover_at(at(0.3));
    h.event(egui::Event::PointerButton {
        pos: at(0.3),
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    h.step();
    let end = *h.state().live().times.last().unwrap();
    let t = h.state().time().t_s;
    assert!((t - 0.3 * end).abs() < 0.01 * end, "t = {t}, end = {end}");
    assert!(h.state().time().scrubbing);
    let shown = h.state().scene().unwrap().instants[0].t_s;
    assert!(
        (shown - t).abs() <= 0.001,
        "the view shows {shown} s at {t} s"
    );
    h.event(egui::Event::PointerButton {
        pos: at(0.3),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    h.step();
    assert!(!h.state().time().scrubbing);
    h.remove_cursor();
    h.step();
    // The picture, compared with a snapshot rendered here, with the numbers that are not
    // the view's masked: the summary (from its table's header to the line under it) and
    // the run-time label, across the controls' tile.
    let layout = h.state().layout();
    let controls = linesail::app::layout::tile_of(layout, linesail::app::layout::Pane::Controls)
        .and_then(|id| layout.tiles.rect(id))
        .expect("the controls' tile is drawn");
    let panel_right = controls.right();
    let first = h.get_by_label("figure").rect();
    let last = h
        .get_by_label_contains("snatch loads: the largest riser tension")
        .rect();
    h.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, first.top() - 2.0),
        egui::pos2(panel_right, last.bottom() + 2.0),
    ));
    let label = h.get_by_label_contains("run took").rect();
    h.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, label.top()),
        egui::pos2(panel_right, label.bottom()),
    ));
    h.snapshot("app_scrubbed_to_30_percent");
}

#[test]
fn play_advances_time_at_the_chosen_speed_of_the_wall_clock() {
    let mut h = harness();
    h.get_by_label("Start").click();
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    let speed = h.state().time().speed;
    assert_eq!(speed, 0.1);
    // Playback runs on the wall clock between frames: the time shown after the last frame
    // is the speed times the wall time from the frame that started it to the last one. So
    // it lies between speed x (time between the two frames' calls) and speed x (time from
    // before the first call to after the last).
    let outer = Instant::now();
    h.get_by_label("Play").click();
    h.step();
    let inner = Instant::now();
    assert!(h.state().time().playing);
    std::thread::sleep(Duration::from_millis(300));
    h.step();
    let inner_s = inner.elapsed().as_secs_f64();
    h.step();
    let outer_s = outer.elapsed().as_secs_f64();
    let t = h.state().time().t_s;
    assert!(
        speed * inner_s <= t && t <= speed * outer_s,
        "t = {t} s after {inner_s:.3} to {outer_s:.3} s of wall time at {speed}x"
    );
    h.get_by_label("Pause").click();
    h.step();
    assert!(!h.state().time().playing);
    let paused = h.state().time().t_s;
    std::thread::sleep(Duration::from_millis(50));
    h.step();
    h.step();
    assert_eq!(h.state().time().t_s, paused, "a paused time stays put");
}

#[test]
fn the_keys_drive_the_timeline() {
    let mut h = harness();
    let times = h.state().live().times.clone();
    h.key_press(Key::Home);
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    h.key_press(Key::ArrowRight);
    h.step();
    assert_eq!(h.state().time().t_s, times[1]);
    h.key_press(Key::ArrowLeft);
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    h.key_press(Key::End);
    h.step();
    assert_eq!(h.state().time().t_s, *times.last().unwrap());
    h.key_press(Key::Space);
    h.step();
    assert!(h.state().time().playing);
    h.key_press(Key::Space);
    h.step();
    assert!(!h.state().time().playing);
}

#[test]
fn the_event_buttons_jump_to_their_events() {
    let mut h = harness();
    let s = h.state().live().outcome.as_ref().unwrap().summary.clone();
    h.get_by_label("Canopy stretch").click();
    h.step();
    assert_eq!(h.state().time().t_s, s.canopy_stretch_s.unwrap());
    h.get_by_label("Line stretch").click();
    h.step();
    assert_eq!(h.state().time().t_s, s.line_stretch_s.unwrap());
    // The tie-break list: its first entry is the first tie that broke.
    let first_tie = s
        .events
        .iter()
        .find(|e| matches!(e.kind, linesail::sim::EventKind::TieBreak { .. }))
        .unwrap();
    h.get_by_label("jump to a tie break").click();
    h.step();
    h.step();
    h.get_by_label_contains(&format!("node {} at", first_tie.node))
        .click();
    h.step();
    assert_eq!(h.state().time().t_s, first_tie.t_s);
}
