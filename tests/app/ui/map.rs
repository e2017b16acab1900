//! The Map pane: the map of the case and its sizing, a click loads a cell, a case change cancels the map in flight.

use super::*;

#[test]
fn the_map_panel_maps_the_case_and_a_click_loads_a_cell() {
    let mut h = harness();
    assert!(
        h.state().map_panel().spec().is_none(),
        "no map until the panel opens"
    );
    h.get_by_label("Map").click();
    h.step();
    map_complete(&mut h);
    let case = h.state().case().clone();
    let map = h.state().map_panel().map(&case).unwrap();
    // 9 angles x 11 pilot factors, each cell the library's run of its case.
    assert_eq!((map.spec.x.n, map.spec.y.n), (9, 11));
    for i in [0, 57, 98] {
        assert_eq!(map.items[i], map.spec.run_cell(&case, i), "cell {i}");
    }
    assert_eq!(map.point, Some([20.0, 1.0]));
    assert!(
        h.query_by_label_contains("At 20 deg: no line sail from pilot factor")
            .is_some(),
        "the panel gives the pilot factor without sail at the case's angle"
    );
    // The sizing answer over the map's angles: the largest per-angle smallest factor up to
    // the first angle at which every factor sails, said and its angle named.
    let sizing = map.sizing_answer().unwrap();
    let answers = map.pilot_answers().unwrap();
    let first_bad = answers
        .iter()
        .position(|a| a.grid.is_none())
        .unwrap_or(answers.len());
    assert!(first_bad > 0, "the F-111 at 0 deg does not sail");
    let worst = answers[..first_bad]
        .iter()
        .map(|a| a.grid.unwrap())
        .fold(f64::MIN, f64::max);
    let governing = sizing.answer.unwrap();
    assert_eq!(governing.grid, Some(worst));
    assert_eq!(sizing.up_to, Some(answers[first_bad - 1].at));
    let said = linesail::app::map_panel::sizing_text(0.0, &sizing);
    assert!(said.starts_with(&format!(
        "Sizing for no line sail over 0 to {:.0} deg: pilot factor {worst:.2}, governed by {:.0} deg",
        answers[first_bad - 1].at,
        governing.at
    )), "{said}");
    assert!(
        h.query_by_label_contains(&said).is_some(),
        "the panel says {said}"
    );
    // Click the cell at 30 deg and pilot factor 3.25 on the chart's own axes.
    let memory = egui_plot::PlotMemory::load(
        &h.ctx,
        linesail::charts::map::plot_id(linesail::app::MAP_ID),
    )
    .expect("the map chart was drawn");
    let at = memory
        .transform()
        .position_from_point(&egui_plot::PlotPoint::new(30.0, 3.25));
    click(&mut h, at);
    let clicked = h.state().case().clone();
    assert_eq!(
        (clicked.flight.aoa_deg, clicked.pilot.cds_scale),
        (30.0, 3.25)
    );
    // Only the mapped fields changed, so the map stays whole and only the point moves.
    assert!(!h.state().map_panel().pending());
    settle(&mut h);
    let live = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(live.summary, linesail::run(&clicked).unwrap().summary);
    assert_eq!(
        h.state().map_panel().map(&clicked).unwrap().point,
        Some([30.0, 3.25])
    );
    // Any other change renews the map: the Mach slider.
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "Mach")
        .set_value_accesskit(1.0);
    h.step();
    assert_eq!(h.state().map_panel().progress(), (0, 99));
    map_complete(&mut h);
    let case = h.state().case().clone();
    assert_eq!(case.flight.mach, 1.0);
    let map = h.state().map_panel().map(&case).unwrap();
    assert_eq!(map.items[40], map.spec.run_cell(&case, 40));
}

#[test]
fn a_case_change_cancels_the_map_in_flight() {
    let mut h = harness();
    h.get_by_label("Map").click();
    h.step();
    // Wait for the first cells, then change the case while the rest are being computed.
    let start = Instant::now();
    while h.state().map_panel().progress().0 < 3 {
        h.step();
        std::thread::sleep(Duration::from_millis(2));
        assert!(start.elapsed() < Duration::from_secs(60));
    }
    assert!(h.state().map_panel().pending());
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "tie strength")
        .set_value_accesskit(600.0);
    h.step();
    assert_eq!(h.state().map_panel().progress(), (0, 99));
    map_complete(&mut h);
    let case = h.state().case().clone();
    assert_eq!(case.ties.strength_lb, 600.0);
    let map = h.state().map_panel().map(&case).unwrap();
    // Every cell is of the new case, none left over from the cancelled map.
    for i in [0, 1, 2, 50] {
        assert_eq!(map.items[i], map.spec.run_cell(&case, i), "cell {i}");
    }
}
