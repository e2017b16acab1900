//! The readings the app shows for a node, a segment, the bag and the pilot (`sim::inspect`):
//! against hand values on a sample built by hand, and against an analytic limit on a run.

use glam::DVec2;
use linesail::case;
use linesail::model::{Model, SegmentClass};
use linesail::sim::inspect;
use linesail::sim::{Event, EventKind, Sample, Timeline};

/// An F-111 (point bag) sample with two nodes out: node 1 at 1.01 s0 from the forebody, node 2
/// straight on, the bag beyond; node 1 moving at 100 ft/s across the line.
fn sample(model: &Model) -> Sample {
    let s0 = model.line.elastic.s0_ft;
    Sample {
        t_s: 0.01,
        deployed: 2,
        forebody_pos: DVec2::ZERO,
        forebody_vel: DVec2::new(10.0, 0.0),
        bag_pos: DVec2::new(-3.0 * s0, 0.0),
        bag_vel: DVec2::new(-150.0, 0.0),
        bag_mass_slug: model.bag_mass_slug + 0.25 * model.chain_mass_slug,
        nodes: vec![DVec2::new(-1.01 * s0, 0.0), DVec2::new(-2.0 * s0, 0.0)],
        tensions_lb: vec![40.0, 30.0, 20.0],
        separation_ft: 3.0 * s0,
        separation_speed_ft_s: 160.0,
        bow: None,
        overshoot_ft: None,
        shape: None,
        riser_tension_filtered_lb: None,
        bag_body: None,
        node_vels: vec![DVec2::new(0.0, 100.0), DVec2::new(-80.0, 0.0)],
        pilot_vel: Some(DVec2::new(-150.0, 0.0)),
    }
}

#[test]
fn a_hand_built_sample_reads_as_worked_by_hand() {
    let c =
        case::with_overrides(&case::builtin("f111").unwrap(), [("bag.model", "point")]).unwrap();
    let model = Model::new(&c).unwrap();
    let s = sample(&model);
    let tl = Timeline {
        samples: vec![s.clone()],
        events: vec![Event {
            t_s: 0.004,
            kind: EventKind::Deploy,
            node: 1,
            tension_lb: 12.0,
        }],
    };
    let a = model.air.a_ft_s;
    let n1 = inspect::node(&model, &tl, &s, 1).unwrap();
    assert_eq!(n1.class, SegmentClass::Line);
    assert_eq!(n1.deployed_s, Some(0.004));
    // |(0, 100) - (10, 0)| = sqrt(10100); all of (0, 100) is across the chord along x.
    assert!((n1.speed_ft_s - 10100f64.sqrt()).abs() < 1e-9);
    assert!((n1.crossflow_mach - 100.0 / a).abs() < 1e-12);
    // Node 2 moves along its chord: no crossflow; it has no event in this timeline.
    let n2 = inspect::node(&model, &tl, &s, 2).unwrap();
    assert!(n2.crossflow_mach.abs() < 1e-12);
    assert_eq!(n2.deployed_s, None);
    assert!(inspect::node(&model, &tl, &s, 3).is_none(), "not out yet");
    assert!(
        inspect::node(&model, &tl, &s, 0).is_none(),
        "the forebody is no node"
    );
    // Segment 0 is 1.01 s0 long: strain 0.01; segment 1 is 0.99 s0 (slack); segment 2
    // pays out and has no rest length in the sample.
    let g0 = inspect::segment(&model, &s, 0).unwrap();
    assert!((g0.strain.unwrap() - 0.01).abs() < 1e-12);
    assert_eq!(g0.tension_lb, 40.0);
    assert!((inspect::segment(&model, &s, 1).unwrap().strain.unwrap() + 0.01).abs() < 1e-12);
    assert_eq!(inspect::segment(&model, &s, 2).unwrap().strain, None);
    assert!(inspect::segment(&model, &s, 3).is_none());
    // A quarter of the chain still packed: a quarter of its weight.
    let b = inspect::bag(&model, &s);
    assert!((b.packed_fraction - 0.25).abs() < 1e-12);
    let chain_lb = model.chain_mass_slug * linesail::units::G0_FT_S2;
    assert!((b.packed_lb - 0.25 * chain_lb).abs() < 1e-9);
    // The pilot: (rho/2) V^2 CDS at 150 ft/s, CDS read at M = 150 / a.
    let p = inspect::pilot(&model, &s).unwrap();
    let cds = model.pilot_cds_at(150.0 / a, 0.01);
    assert!(cds > 1.0);
    let q = 0.5 * model.air.rho_slug_ft3 * 150.0 * 150.0;
    assert!((p.drag_lb - q * cds).abs() < 1e-9 * p.drag_lb);
    assert!((p.mach - 150.0 / a).abs() < 1e-15);
}

#[test]
fn the_first_node_out_crosses_the_flow_at_the_flight_mach_times_the_sine_of_the_angle() {
    // The F-111 at Mach 1.28 and 20 deg: the bag leaves along the forebody's axis, so the
    // first node out moves with the forebody's speed plus the ejection along that axis, and
    // its velocity across the chord (the axis) is the flight speed's: M sin 20 deg.
    let c = case::builtin("f111").unwrap();
    let out = linesail::run(&c).unwrap();
    let model = Model::new(&out.case).unwrap();
    let s = out
        .timeline
        .samples
        .iter()
        .find(|s| s.nodes.len() >= 2)
        .unwrap();
    let n1 = inspect::node(&model, &out.timeline, s, 1).unwrap();
    let want = 1.28 * 20f64.to_radians().sin();
    assert!(
        (n1.crossflow_mach - want).abs() < 0.1 * want,
        "crossflow Mach {:.3} at {} s against {want:.3}",
        n1.crossflow_mach,
        s.t_s
    );
    let first = out
        .timeline
        .events
        .iter()
        .find(|e| e.node == 1)
        .unwrap()
        .t_s;
    assert_eq!(n1.deployed_s, Some(first));
    // The whole chain is packed at the start and none at the end.
    let first = &out.timeline.samples[0];
    assert!((inspect::bag(&model, first).packed_fraction - 1.0).abs() < 1e-9);
    let last = out.timeline.samples.last().unwrap();
    assert!(inspect::bag(&model, last).packed_fraction < 1e-9);
}
