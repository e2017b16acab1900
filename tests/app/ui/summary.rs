//! The summary: the resolution check at twice the nodes and at half the step, the rounding floor, and the loads.

use super::*;

#[test]
fn the_summary_shows_the_resolution_check_at_twice_the_nodes() {
    let h = harness();
    let live = h.state().live();
    let check = live.check.as_ref().unwrap().as_ref().unwrap();
    let run = &live.outcome.as_ref().unwrap().summary;
    assert_eq!(
        (check.line_nodes, check.canopy_nodes),
        (2 * run.line_nodes, 2 * run.canopy_nodes)
    );
    for get in [
        (|s: &linesail::Summary| s.line_stretch_s) as fn(&linesail::Summary) -> Option<f64>,
        |s| s.canopy_stretch_s,
        |s| s.max_overshoot_ft,
    ] {
        let (text, _) = check_shown(&h, get);
        assert!(text.ends_with(" %"), "{text}");
        // Two figures may move by the same rounded amount: any node with the text.
        assert!(
            h.query_all_by_label(&text).next().is_some(),
            "the summary does not show {text}"
        );
    }
    // The resolved F-111 moves under 1 % in canopy stretch at 2x: not flagged.
    assert!(!check_shown(&h, |s| s.canopy_stretch_s).1);
}

#[test]
fn the_summary_shows_the_resolution_check_at_half_the_step() {
    let h = harness();
    let live = h.state().live();
    let half = live.check_step.as_ref().unwrap().as_ref().unwrap();
    let run = &live.outcome.as_ref().unwrap().summary;
    assert_eq!(
        (half.line_nodes, half.canopy_nodes),
        (run.line_nodes, run.canopy_nodes)
    );
    assert!((half.dt_s / run.dt_s - 0.5).abs() < 1e-12);
    assert!(h.query_by_label("dt/2").is_some(), "no dt/2 column");
    for get in [
        (|s: &linesail::Summary| s.line_stretch_s) as fn(&linesail::Summary) -> Option<f64>,
        |s| s.canopy_stretch_s,
    ] {
        let (text, _) = linesail::app::summary::check_text(get(run), get(half));
        assert!(text.ends_with(" %"), "{text}");
        assert!(
            h.query_all_by_label(&text).next().is_some(),
            "the summary does not show {text}"
        );
    }
}

#[test]
fn the_summary_shows_the_rounding_floor_over_reruns_that_move_only_the_rounding() {
    // A tall window, so that the editor's bag fields fit under the summary.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1700.0));
    settle(&mut h);
    let live = h.state().live();
    let run = &live.outcome.as_ref().unwrap().summary;
    let reruns = live.probe.as_ref().unwrap().as_ref().unwrap();
    assert_eq!(reruns.len(), linesail::study::rounding::PROBES);
    for r in reruns {
        assert_eq!(
            (r.line_nodes, r.canopy_nodes),
            (run.line_nodes, run.canopy_nodes)
        );
        assert!(r.courant != run.courant && (r.courant / run.courant - 1.0).abs() <= 1.0000001e-12);
    }
    assert!(h
        .query_by_label_contains("rounding floor: range over the median of the run and 12 reruns")
        .is_some());
    // The default F-111's (the body bag's) canopy stretch moves under 1 % and is not
    // flagged; every one of the 13 runs sails.
    let (text, flagged) = probe_shown(&h, |s| s.canopy_stretch_s);
    assert!(!flagged, "{text}");
    assert!(
        h.query_all_by_label(&text).next().is_some(),
        "the summary does not show {text}"
    );
    assert!(h.query_by_label("13 of 13").is_some());
    // With MODEL.md's point bag, set in the editor, the sailing F-111's peak riser tension
    // is decided by which tie breaks on which step: it spreads past 5 % over the reruns
    // (docs/validation/rounding.md) and is flagged.
    open_fields(&mut h, "bag");
    choose_bag_model(&mut h, "point");
    settle(&mut h);
    assert_eq!(h.state().case().bag.model, linesail::case::BagModel::Point);
    let (text, flagged) = probe_shown(&h, |s| Some(s.peak_riser_tension_lb));
    assert!(flagged, "{text}");
    assert!(text.ends_with(" %"), "{text}");
    assert!(
        h.query_all_by_label(&text).next().is_some(),
        "the summary does not show {text}"
    );
}

#[test]
fn hovering_the_rounding_floor_says_it_is_a_lower_bound() {
    use linesail::app::summary::PROBE_LOWER_BOUND;
    let mut h = harness();
    let label = "rounding floor: range over the median of the run and 12 reruns";
    assert!(h.query_by_label_contains(PROBE_LOWER_BOUND).is_none());
    let at = h.get_by_label_contains(label).rect().center();
    h.hover_at(at);
    // Past egui's tooltip delay.
    let start = Instant::now();
    while h.query_by_label_contains(PROBE_LOWER_BOUND).is_none() {
        h.step();
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "no hover text on the rounding floor's label"
        );
    }
    h.remove_cursor();
    h.run();
    assert!(h.query_by_label_contains(PROBE_LOWER_BOUND).is_none());
}

#[test]
fn the_check_and_the_probe_arriving_do_not_move_the_view() {
    // The summary's 2x and rounding columns fill in after the run is shown: the layout
    // must not jump when they do (a wider left panel would narrow the view, and a
    // picture exported then would not be the size of the view seen before).
    let mut h = harness_unsettled(0.25);
    let start = Instant::now();
    let mut frames_shown = 0;
    let before = loop {
        h.step();
        let live = h.state().live();
        if live.outcome.is_some() && live.probe.is_none() {
            frames_shown += 1;
            if frames_shown == 2 {
                break h.get_by_label(SCRUB_LABEL).rect();
            }
        } else {
            frames_shown = 0;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the run never came in before its probe"
        );
        std::thread::sleep(Duration::from_millis(1));
    };
    settle(&mut h);
    assert!(h.state().live().probe.as_ref().unwrap().is_ok());
    let after = h.get_by_label(SCRUB_LABEL).rect();
    assert_eq!(before, after, "the timeline (and the view above it) moved");
}

#[test]
fn the_ground_test_takes_one_path_whatever_the_rounding() {
    let mut h = harness();
    pick_case(&mut h, "ground");
    settle(&mut h);
    for get in [
        (|s: &linesail::Summary| s.line_stretch_s) as fn(&linesail::Summary) -> Option<f64>,
        |s| s.canopy_stretch_s,
        |s| Some(s.peak_riser_tension_lb),
    ] {
        let (text, flagged) = probe_shown(&h, get);
        assert!(!flagged, "{text}");
        assert!(
            h.query_all_by_label(&text).next().is_some(),
            "the summary does not show {text}"
        );
    }
}

#[test]
fn the_loads_show_in_the_summary_the_riser_plot_and_along_the_chain() {
    // A tall window, so that the editor's loads fields fit under the summary.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1300.0));
    settle(&mut h);
    let s = h.state().live().outcome.as_ref().unwrap().summary.clone();
    // The snatch loads and the smallest margin, raw, in the summary.
    let ls = s.loads.raw.line_stretch_snatch.unwrap().lb;
    let row = h.get_by_label("snatch at l.s., lb").rect();
    assert!(h
        .query_all_by_label(&format!("{ls:.0}"))
        .any(|n| (n.rect().center().y - row.center().y).abs() < 4.0));
    let m = s.loads.raw.smallest_margin.unwrap();
    assert!(h
        .query_by_label_contains(&format!(
            "smallest margin {:+.2} at segment {}",
            m.margin, m.segment
        ))
        .is_some());
    // On the sailing F-111 it is a lone peak near the riser, and the summary says so.
    assert!(m.lone_peak, "{m:?}");
    assert!(h
        .query_by_label_contains("a lone peak: one segment's, size to the filtered margin")
        .is_some());
    assert!(h.query_by_label("snatch at l.s., filtered, lb").is_none());
    // The tension along the chain: drawn with the strength (48 x 4000 lb on the lines).
    let chain = egui_plot::PlotMemory::load(&h.ctx, linesail::app::plots::plot_id("chain"))
        .expect("the chain plot was drawn");
    assert!(chain.bounds().max()[1] >= 192_000.0, "{:?}", chain.bounds());
    assert!(h.query_by_label_contains("largest so far").is_some());
    // Turn the telemetry filter on in the field editor: loads, filter, Hz.
    open_fields(&mut h, "loads");
    let field = h.get_by_label("filter, Hz");
    field.focus();
    h.step();
    h.key_press_modifiers(Modifiers::COMMAND, Key::A);
    h.get_by_label("filter, Hz").type_text("500");
    h.step();
    h.key_press(Key::Enter);
    h.step();
    assert_eq!(h.state().case().loads.filter_hz, Some(500.0));
    settle(&mut h);
    let f = h.state().live().outcome.as_ref().unwrap().summary.clone();
    let filtered = f.loads.filtered.as_ref().unwrap();
    let row = h.get_by_label("snatch at l.s., filtered, lb").rect();
    let want = format!("{:.0}", filtered.line_stretch_snatch.unwrap().lb);
    assert!(
        h.query_all_by_label(&want)
            .any(|n| (n.rect().center().y - row.center().y).abs() < 4.0),
        "no {want} in the filtered row"
    );
    // The riser plot shows the filtered reading when asked.
    assert!(h
        .query_by_label_contains("riser tension, filtered")
        .is_none());
    h.get_by_label(linesail::app::plots::FILTERED_LABEL).click();
    h.step();
    h.step();
    assert!(h
        .query_by_label_contains("riser tension, filtered")
        .is_some());
    assert!(h.query_by_label("riser tension, lb").is_none());
    // The choice persists with the other settings.
    let mut store = Memory::default();
    eframe::App::save(h.state_mut(), &mut store);
    let saved: linesail::app::settings::Settings =
        eframe::get_value(&store, eframe::APP_KEY).unwrap();
    assert!(saved.riser_filtered);
}
