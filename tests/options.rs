//! The named options of MODEL.md each change what a run computes, and the extraction stroke
//! keeps the bag on the forebody axis.

use linesail::case::{self, with_overrides};
use linesail::{run, Simulation};

fn outcome(sets: &[(&str, &str)]) -> linesail::Outcome {
    run(&with_overrides(&case::builtin("f111").unwrap(), sets.iter().copied()).unwrap()).unwrap()
}

fn summary(sets: &[(&str, &str)]) -> linesail::Summary {
    outcome(sets).summary
}

#[test]
fn each_modelling_option_changes_the_run() {
    let base = outcome(&[]);
    for sets in [
        &[("aero.crossflow_mach", "freestream")][..],
        &[("aero.skin_friction", "prandtl")],
        &[("aero.reynolds_factor", "true")],
        &[("solver.integrator", "euler")],
        &[("canopy.normal_force", "false")],
        &[("canopy.skin_friction", "false")],
    ] {
        // The canopy laws are small beside the bag friction and may not move an event by
        // a whole step, so compare where the nodes end up.
        let o = outcome(sets);
        let end = |o: &linesail::Outcome| o.timeline.samples.last().unwrap().nodes.clone();
        assert_ne!(end(&o), end(&base), "{sets:?} changed nothing");
    }
}

#[test]
fn less_pilot_drag_means_a_later_canopy_stretch() {
    // Canopy stretch is smooth in the pilot drag (line stretch is not: see the README).
    let t: Vec<f64> = ["0.8", "1.0", "1.25"]
        .iter()
        .map(|f| summary(&[("pilot.cds_scale", f)]).canopy_stretch_s.unwrap())
        .collect();
    assert!(t[0] > t[1] && t[1] > t[2], "{t:?}");
}

#[test]
fn the_extraction_stroke_keeps_the_bag_on_the_axis() {
    let stroke = 2.0;
    let c = with_overrides(
        &case::builtin("f111").unwrap(),
        [("bag.extraction_stroke_ft", "2")],
    )
    .unwrap();
    let mut sim = Simulation::new(&c).unwrap();
    let d = sim.model().deploy_dir;
    let mut left_axis = false;
    for _ in 0..20_000 {
        let st = sim.state();
        let rel = st.bag_pos - st.pos[0];
        let along = rel.dot(d);
        if along < stroke - 1e-6 {
            // Inside the stroke: no offset across the axis.
            assert!(
                rel.perp_dot(d).abs() < 1e-9,
                "off axis by {} ft",
                rel.perp_dot(d)
            );
        } else if rel.perp_dot(d).abs() > 1e-3 {
            left_axis = true;
            break;
        }
        sim.step().unwrap();
    }
    assert!(
        left_axis,
        "past the stroke the pilot drag should carry the bag off the axis"
    );
}

#[test]
fn line_friction_acts_only_while_lines_pay_out() {
    // Friction on line segments slows the bag during line deployment (none by default).
    let c = case::builtin("ground").unwrap();
    let plain = run(&c).unwrap().summary;
    let rubbed = run(&with_overrides(&c, [("lines.bag_friction_lb", "200")]).unwrap())
        .unwrap()
        .summary;
    assert!(rubbed.line_stretch_s.unwrap() > plain.line_stretch_s.unwrap());
    assert!(
        rubbed.bag_speed_at_line_stretch_ft_s.unwrap()
            < plain.bag_speed_at_line_stretch_ft_s.unwrap() - 5.0
    );
}
