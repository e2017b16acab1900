//! The deployment view: pan, zoom and fit, follow, the colour list, the bag inset, the overlay and the baseline, and the inspector's hover and pin.

use super::*;

#[test]
fn pinning_a_baseline_shows_its_values_and_the_difference() {
    let mut h = harness();
    let pinned = h.state().live().outcome.as_ref().unwrap().summary.clone();
    h.get_by_label("Pin baseline").click();
    h.step();
    assert!(h.state().has_baseline());
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "pilot drag area")
        .set_value_accesskit(4.0);
    h.step();
    settle(&mut h);
    let now = h.state().live().outcome.as_ref().unwrap().summary.clone();
    assert_eq!(now.line_nodes, pinned.line_nodes);
    assert!(h.query_by_label("baseline").is_some() && h.query_by_label("change").is_some());
    // The row of each figure: its value now, the baseline's, and the difference, as the
    // summary formats them (s to 4 places, lb and ft/s whole).
    type Row = (&'static str, Option<f64>, Option<f64>, fn(f64) -> String);
    let rows: [Row; 3] = [
        (
            "line stretch, s",
            now.line_stretch_s,
            pinned.line_stretch_s,
            |x| format!("{x:.4}"),
        ),
        (
            "canopy stretch, s",
            now.canopy_stretch_s,
            pinned.canopy_stretch_s,
            |x| format!("{x:.4}"),
        ),
        (
            "peak riser tension, lb",
            Some(now.peak_riser_tension_lb),
            Some(pinned.peak_riser_tension_lb),
            |x| format!("{x:.0}"),
        ),
    ];
    for (label, value, base, fmt) in rows {
        let row = h.get_by_label(label).rect();
        let in_row = |text: &str| {
            h.query_all_by_label(text)
                .any(|n| (n.rect().center().y - row.center().y).abs() < 4.0)
        };
        let (v, b) = (value.unwrap(), base.unwrap());
        assert_ne!(v, b, "{label}: the pilot change moved nothing");
        for text in [fmt(v), fmt(b), format!("{:+.4}", v - b)] {
            assert!(in_row(&text), "{label}: no {text} in its row");
        }
    }
}

#[test]
fn the_overlay_toggle_draws_several_instants() {
    let mut h = harness();
    assert_eq!(h.state().scene().unwrap().instants.len(), 1);
    h.get_by_label("Overlay").click();
    h.step();
    let scene = h.state().scene().unwrap();
    // Every 0.05 s before line stretch, and that instant: 0, 0.05, ..., line stretch.
    let ls = line_stretch(&h);
    let every = (0..).take_while(|k| f64::from(*k) * 0.05 < ls).count();
    assert!(every >= 3, "line stretch {ls} s");
    assert_eq!(
        scene.instants.len(),
        every + 1,
        "{:?}",
        scene.instants.iter().map(|i| i.t_s).collect::<Vec<_>>()
    );
}

#[test]
fn the_view_pans_zooms_and_fits() {
    use linesail::view::paint::VIEW_LABEL;
    // Frames 50 ms apart, so that two clicks fit in egui's 0.3 s double-click delay.
    let mut h = harness_stepping(0.05);
    let opened = h
        .state()
        .view()
        .view_box
        .expect("framed on the chain at first");
    let centre = h.get_by_label(VIEW_LABEL).rect().center();
    // Drag 100 points right: the picture follows the pointer, so the box moves left.
    h.event(egui::Event::PointerMoved(centre));
    pointer(&h, centre, true);
    h.step();
    for k in 1..=5 {
        h.event(egui::Event::PointerMoved(
            centre + egui::vec2(20.0 * k as f32, 0.0),
        ));
        h.step();
    }
    pointer(&h, centre + egui::vec2(100.0, 0.0), false);
    h.step();
    let panned = h.state().view().view_box.expect("a pan keeps a view box");
    assert!(
        panned.center().x < opened.center().x - 1.0,
        "{panned:?} against {opened:?}"
    );
    // Scroll up over the view: zoom in (a smaller box).
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, 200.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: Modifiers::NONE,
    });
    for _ in 0..100 {
        h.step();
    }
    let zoomed = h.state().view().view_box.unwrap();
    assert!(
        zoomed.size().x < 0.8 * panned.size().x,
        "{zoomed:?} against {panned:?}"
    );
    // Double-click: the chain and bag at the time shown, filling the view.
    h.event(egui::Event::PointerMoved(centre));
    h.step();
    for _ in 0..2 {
        pointer(&h, centre, true);
        h.step();
        pointer(&h, centre, false);
        h.step();
    }
    let scene = h.state().scene().unwrap();
    assert_eq!(h.state().view().view_box, Some(scene.chain_box()));
    let fill = chain_fill(&h);
    assert!(
        fill[0] >= 0.6 || fill[1] >= 0.6,
        "the chain fills {fill:?} of the view"
    );
    // "Fit run": back to the whole run, in which this chain is small.
    h.get_by_label("Fit run").click();
    h.step();
    assert_eq!(h.state().view().view_box, None);
    let fill = chain_fill(&h);
    assert!(fill[0] < 0.6 && fill[1] < 0.6, "{fill:?}");
}

#[test]
fn follow_keeps_the_bag_in_view_through_play() {
    use linesail::app::view_bar::FOLLOW_LABEL;
    use linesail::view::{Follow, Scene};
    let mut h = harness_stepping(0.05);
    h.get_by_label("Start").click();
    h.step();
    h.get_by_label(FOLLOW_LABEL).click();
    h.step();
    h.step();
    h.get_by_label("bag").click();
    h.step();
    h.step();
    assert_eq!(h.state().view().follow, Follow::Bag);
    let first = h.state().view().view_box.expect("following sets the box");
    h.get_by_label("Play").click();
    h.step();
    let out = h.state().live().outcome.clone().unwrap();
    let end = 0.9 * out.timeline.samples.last().unwrap().t_s;
    let start = Instant::now();
    let mut frames = 0;
    while h.state().time().t_s < end {
        assert!(start.elapsed() < Duration::from_secs(60), "play stalled");
        h.step();
        frames += 1;
        let t = h.state().time().t_s;
        let bag = Scene::at_times(&out, &[t]).unwrap().instants[0].bag;
        let shown = h.state().view().view_box.unwrap();
        assert!(
            (shown.min.cmple(bag) & bag.cmple(shown.max)).all(),
            "at {t} s the bag {bag} is outside the view {shown:?}"
        );
        assert!(
            (shown.size() - first.size()).length() < 1e-6,
            "the size holds"
        );
    }
    // The bag travelled out of the box the view began with: without the follow it would
    // have left the view.
    let bag = Scene::at_times(&out, &[h.state().time().t_s])
        .unwrap()
        .instants[0]
        .bag;
    assert!(!(first.min.cmple(bag) & bag.cmple(first.max)).all());
    assert!(frames >= 3, "{frames} frames");
    // A drag stops it.
    let centre = h
        .get_by_label(linesail::view::paint::VIEW_LABEL)
        .rect()
        .center();
    h.get_by_label("Pause").click();
    h.step();
    h.event(egui::Event::PointerMoved(centre));
    pointer(&h, centre, true);
    h.step();
    h.event(egui::Event::PointerMoved(centre + egui::vec2(40.0, 0.0)));
    h.step();
    pointer(&h, centre + egui::vec2(40.0, 0.0), false);
    h.step();
    assert_eq!(h.state().view().follow, Follow::Off);
}

#[test]
fn the_colour_list_colours_the_chain_by_tension_or_strain() {
    use linesail::app::view_bar::COLOUR_LABEL;
    use linesail::view::paint::ChainColour;
    let mut h = harness();
    for (name, want) in [
        ("tension", ChainColour::Tension),
        ("strain", ChainColour::Strain),
        ("instant", ChainColour::Instant),
    ] {
        h.get_by_label(COLOUR_LABEL).click();
        h.step();
        h.step();
        h.get_by_label(name).click();
        h.step();
        assert_eq!(h.state().view().colour, want);
    }
}

#[test]
fn the_bag_inset_is_switched_on_with_its_magnification() {
    let mut h = harness();
    assert_eq!(h.state().view().inset, None);
    h.get_by_label("bag inset").click();
    h.step();
    assert_eq!(h.state().view().inset, Some(4.0));
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "magnification")
        .set_value_accesskit(8.0);
    h.step();
    assert_eq!(h.state().view().inset, Some(8.0));
    h.get_by_label("bag inset").click();
    h.step();
    assert_eq!(h.state().view().inset, None);
}

#[test]
fn a_baseline_can_be_cleared() {
    let mut h = harness();
    h.get_by_label("Pin baseline").click();
    h.step();
    assert!(h.state().has_baseline());
    h.get_by_label("Clear baseline").click();
    h.step();
    assert!(!h.state().has_baseline());
}

#[test]
fn hovering_a_node_shows_the_library_s_numbers_and_a_click_pins_a_segment() {
    use linesail::app::inspector::Pick;
    use linesail::model::Model;
    use linesail::sim::inspect;
    let mut h = harness();
    h.get_by_label("Line stretch").click();
    h.step();
    h.get_by_label("Fit chain").click();
    h.step();
    let t = h.state().time().t_s;
    // The library's own run of the case, and its readings at the time shown.
    let out = linesail::run(&h.state().live().outcome.as_ref().unwrap().case).unwrap();
    let model = Model::new(&out.case).unwrap();
    let sample = out.timeline.nearest(t).unwrap();
    let j = 10;
    let want = inspect::node(&model, &out.timeline, sample, j).unwrap();
    let scene = h.state().scene().unwrap();
    let node = scene.instants[0].line_nodes[j - 1];
    h.hover_at(on_screen(&h, node));
    for _ in 0..4 {
        h.step();
    }
    assert!(h
        .query_by_label_contains(&format!("node {j} (line)"))
        .is_some());
    for text in [
        format!("crossflow Mach {:.3}", want.crossflow_mach),
        format!("speed {:.1} ft/s relative to the forebody", want.speed_ft_s),
        format!("out of the bag at {:.4} s", want.deployed_s.unwrap()),
    ] {
        assert!(h.query_by_label(&text).is_some(), "no `{text}` shown");
    }
    // A click on the middle of segment 12 pins it: the plots gain its tension history,
    // the library's, sample for sample.
    let i = 12;
    let inst = &scene.instants[0];
    let mid = 0.5 * (inst.line_nodes[i - 1] + inst.line_nodes[i]);
    let at = on_screen(&h, mid);
    click(&mut h, at);
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(h.state().pinned(), Some(Pick::Segment(i)));
    assert!(
        egui_plot::PlotMemory::load(&h.ctx, linesail::app::plots::plot_id("pinned")).is_some(),
        "the pinned plot is drawn"
    );
    let (name, points) = linesail::app::inspector::history(&model, &out.timeline, Pick::Segment(i));
    assert_eq!(name, format!("segment {i} tension, lb"));
    let want: Vec<[f64; 2]> = out
        .timeline
        .samples
        .iter()
        .filter_map(|s| s.tensions_lb.get(i).map(|&v| [s.t_s, v]))
        .collect();
    assert_eq!(points, want);
    assert!(points.iter().any(|p| p[1] > 0.0));
}

#[test]
fn the_app_opens_framed_on_the_chain_at_line_stretch() {
    let mut h = harness();
    let expected = chain_box_at_line_stretch(&h);
    assert_eq!(h.state().view().view_box, Some(expected));
    // The chain fills the view one way (against a fraction of it, Fit run's).
    h.get_by_label("Line stretch").click();
    h.step();
    let fill = chain_fill(&h);
    assert!(fill[0] > 0.8 || fill[1] > 0.8, "{fill:?}");
    // Another case opens framed on its own chain.
    pick_case(&mut h, "ground");
    settle(&mut h);
    let ground = chain_box_at_line_stretch(&h);
    assert_ne!(ground, expected);
    assert_eq!(h.state().view().view_box, Some(ground));
}
