//! The bag as a body (`bag.model: body`, docs/model/bag.md): its length and moment of
//! inertia as material leaves, the capstan law at the mouth, mass and momentum of the whole
//! system kept through payout, canopy stretch and the run-on, a straight deployment that
//! the body leaves where the point had it, and bad input refused by field. The point bag's
//! figures are held bit for bit by the bits and regression guards.

use glam::DVec2;
use linesail::case::{self, with_overrides, Case};
use linesail::model::bag::{capstan, BagBody};
use linesail::sim::run;
use linesail::units::{slug_from_lb, G0_FT_S2};
use linesail::Simulation;

fn body(name: &str, sets: &[(&str, &str)]) -> Case {
    let c = with_overrides(&case::builtin(name).unwrap(), [("bag.model", "body")]).unwrap();
    with_overrides(&c, sets.iter().copied()).unwrap()
}

/// The built-in case with MODEL.md's point bag.
fn point(name: &str) -> Case {
    with_overrides(&case::builtin(name).unwrap(), [("bag.model", "point")]).unwrap()
}

/// Total mass and momentum of every body: forebody with its paid-out riser, nodes, bag
/// with its packed material, and the pilot on its bridle.
fn totals(sim: &Simulation) -> (f64, DVec2) {
    let st = sim.state();
    let m = sim.model();
    let pilot = m.bag_body.unwrap().pilot_mass_slug;
    let fore = m.forebody_mass_slug + st.node_mass_slug[0];
    let mut mass = fore + st.bag_mass_slug + pilot;
    let mut p = fore * st.vel[0] + st.bag_mass_slug * st.bag_vel + pilot * st.pilot_vel;
    for j in 1..=st.deployed {
        mass += st.node_mass_slug[j];
        p += st.node_mass_slug[j] * st.vel[j];
    }
    (mass, p)
}

#[test]
fn the_capstan_ratio_is_one_straight_out_and_grows_as_exp_mu_phi() {
    let mu = 0.4;
    assert_eq!(capstan(mu, 1.0), 1.0);
    let quarter = (mu * std::f64::consts::FRAC_PI_2).exp();
    assert!((capstan(mu, 0.0) - quarter).abs() < 1e-12 * quarter);
    let half = (mu * std::f64::consts::PI).exp();
    assert!((capstan(mu, -1.0) - half).abs() < 1e-12 * half);
    // At mu = 0.4 and phi = 100 deg: exp(0.4 x 1.745 33) = 2.010 0.
    let phi = 100f64.to_radians();
    assert!((capstan(mu, phi.cos()) - 2.0100).abs() < 1e-4);
    // No lip friction: no amplification at any angle; a cosine rounded past 1 is clamped.
    assert_eq!(capstan(0.0, -1.0), 1.0);
    assert_eq!(capstan(mu, 1.0 + 1e-15), 1.0);
}

#[test]
fn the_bag_shortens_and_its_moment_of_inertia_falls_as_material_leaves() {
    let c = body("f111", &[]);
    let b = BagBody::new(&c).unwrap();
    // 215.36 lb of chain (48 x 0.0064 x 50 + 200) at 30 lb/ft^3 in a 1.25 ft cylinder
    // (1.227 18 ft^2): 5.849 7 ft, plus half a diameter for the empty bag.
    let chain_lb = 48.0 * 0.0064 * 50.0 + 200.0;
    let area = std::f64::consts::FRAC_PI_4 * 1.25 * 1.25;
    let full = 0.625 + chain_lb / (30.0 * area);
    let empty = slug_from_lb(20.0 - 5.0);
    let packed = empty + slug_from_lb(chain_lb);
    assert!((b.length_ft(packed) - full).abs() < 1e-12 * full);
    assert!((full - 6.4747).abs() < 1e-4);
    assert_eq!(b.length_ft(empty), 0.625);
    // A solid cylinder across its axis: m (D^2 / 16 + L^2 / 12).
    let i_full = b.inertia_slug_ft2(packed, full);
    let want = packed * (1.25f64.powi(2) / 16.0 + full * full / 12.0);
    assert!((i_full - want).abs() < 1e-12 * want);
    assert!((i_full - 25.712).abs() < 0.001, "{i_full}");
    let i_empty = b.inertia_slug_ft2(empty, 0.625);
    assert!((i_empty / (empty * (0.09765625 + 0.0325520833)) - 1.0).abs() < 1e-9);
    assert!(i_empty < 0.01 * i_full);
    // The model's bag is the empty bag without the pilot; the pilot rides on its bridle.
    let model = Simulation::new(&c).unwrap().model().clone();
    assert!((model.bag_mass_slug - empty).abs() < 1e-15);
    assert!((b.pilot_mass_slug - 5.0 / G0_FT_S2).abs() < 1e-15);
}

#[test]
fn mass_and_momentum_are_kept_through_payout_canopy_stretch_and_the_run_on() {
    // A free forebody, no aerodynamics, a line friction and a lip friction: every force but
    // gravity is internal, and gravity adds M g t to the momentum. (With the bag turning:
    // the unit tests of the body's step.)
    let c = body(
        "ground",
        &[
            ("forebody.fixed", "false"),
            ("forebody.weight_lb", "300"),
            ("flight.mach", "0.5"),
            ("flight.aoa_deg", "15"),
            ("bag.lip_friction", "0.5"),
            ("lines.bag_friction_lb", "50"),
            ("flight.gravity", "true"),
        ],
    );
    let mut sim = Simulation::new(&c).unwrap();
    let (m0, p0) = totals(&sim);
    assert!(p0.length() > 100.0);
    let g = sim.model().gravity;
    let check = |sim: &Simulation| {
        let (m, p) = totals(sim);
        assert!((m - m0).abs() <= 1e-12 * m0, "mass {m} from {m0}");
        let want = p0 + m0 * g * sim.state().t_s;
        assert!(
            (p - want).length() <= 1e-9 * p0.length(),
            "momentum {p}, want {want}, at {} s",
            sim.state().t_s
        );
    };
    let mut releases = 0;
    while !sim.is_finished() {
        releases += usize::from(sim.step().unwrap().is_some());
        check(&sim);
    }
    assert_eq!(releases, sim.model().m, "the canopy stretched");
    for _ in 0..sim.model().run_on_steps {
        sim.step_on().unwrap();
        check(&sim);
    }
    assert!(sim.bridle_tension_lb().is_some());
}

#[test]
fn released_bag_and_pilot_leave_the_vent_a_free_node() {
    let c = body("f111", &[("pilot.after_canopy_stretch", "released")]);
    let out = run(&c).unwrap();
    let attached = run(&body("f111", &[])).unwrap();
    // The same run up to canopy stretch, every sample with the bag's pose.
    assert_eq!(
        out.summary.canopy_stretch_s,
        attached.summary.canopy_stretch_s
    );
    assert!(out.timeline.samples.iter().all(|s| s.bag_body.is_some()));
    // In the run-on the vent takes the bag's place, with the vent's mass alone.
    let mut sim = Simulation::new(&c).unwrap();
    while !sim.is_finished() {
        sim.step().unwrap();
    }
    let vent = sim.state().node_mass_slug[sim.model().m];
    assert!(vent > 0.0);
    sim.step_on().unwrap();
    let st = sim.state();
    assert!(st.bag_released);
    assert_eq!(st.bag_mass_slug, vent);
    assert_eq!(sim.bridle_tension_lb(), None);
    assert_eq!(st.pos[sim.model().m], st.bag_pos);
    // Released, the vent is not held back by bag and pilot: its snatch differs.
    assert_ne!(
        out.summary.loads.raw.canopy_stretch_snatch,
        attached.summary.loads.raw.canopy_stretch_snatch
    );
}

#[test]
fn a_straight_deployment_with_a_body_bag_stays_where_the_point_had_it() {
    // The ground test: no aerodynamics, no cross flow, a straight payout. The body moves
    // the pilot's mass onto its bridle and gives the bag a length whose front, the mouth,
    // moves back as the canopy leaves it (6.5 ft of packed bag for F-111's chain), so line
    // stretch stays within 0.5 % and canopy stretch comes sooner, by under 3 %.
    for (name, within_ls, within_cs) in [("ground", 0.005, 0.03)] {
        let point = run(&point(name)).unwrap().summary;
        let b = run(&body(name, &[])).unwrap().summary;
        let rel = |a: Option<f64>, b: Option<f64>| (b.unwrap() / a.unwrap() - 1.0).abs();
        let ls = rel(point.line_stretch_s, b.line_stretch_s);
        let cs = rel(point.canopy_stretch_s, b.canopy_stretch_s);
        assert!(ls < within_ls, "{name}: line stretch moved {ls}");
        assert!(cs < within_cs, "{name}: canopy stretch moved {cs}");
        assert!(b.canopy_stretch_s < point.canopy_stretch_s, "{name}");
        // The bag never turns in a straight deployment.
        let out = run(&body(name, &[])).unwrap();
        let axis = out.timeline.samples[0].bag_body.unwrap().angle_rad;
        for s in &out.timeline.samples {
            let pose = s.bag_body.unwrap();
            assert!(
                (pose.angle_rad - axis).abs() < 1e-9,
                "{name} at {} s",
                s.t_s
            );
        }
    }
}

#[test]
fn bad_body_bag_input_is_refused_by_field() {
    let base = body("f111", &[]);
    let refused = |sets: &[(&str, &str)], field: &str, says: &str| {
        let e = match with_overrides(&base, sets.iter().copied()) {
            Err(e) => e.to_string(),
            Ok(c) => Simulation::new(&c).unwrap_err().to_string(),
        };
        assert!(e.contains(field), "{sets:?}: {e}");
        assert!(e.contains(says), "{sets:?}: {e}");
    };
    refused(&[("pilot.weight_lb", "20")], "pilot.weight_lb", "< that");
    refused(&[("pilot.weight_lb", "0")], "pilot.weight_lb", "> 0");
    refused(
        &[("pilot.bridle_length_ft", "-1")],
        "pilot.bridle_length_ft",
        "> 0",
    );
    refused(
        &[("pilot.bridle_strength_lb", "0")],
        "pilot.bridle_strength_lb",
        "> 0",
    );
    refused(
        &[("pilot.bridle_elongation", "2")],
        "pilot.bridle_elongation",
        "between",
    );
    refused(
        &[("bag.lip_friction", "-0.1")],
        "bag.lip_friction",
        "between",
    );
    refused(
        &[("bag.packing_density_lb_ft3", "0")],
        "bag.packing_density_lb_ft3",
        "> 0",
    );
    refused(&[("bag.cds_ft2", "-1")], "bag.cds_ft2", "between 0 and");
    refused(
        &[("pilot.fill_time_s", "-0.01")],
        "pilot.fill_time_s",
        "between 0 and",
    );
    refused(&[("bag.payout", "discrete")], "bag.payout", "continuous");
    // Each of the point bag's own options names the way to it.
    refused(
        &[("bag.payout", "crossing")],
        "bag.payout",
        "or bag.model: point",
    );
    refused(
        &[("solver.integrator", "implicit_tension")],
        "solver.integrator",
        "symplectic",
    );
    refused(
        &[("bag.extraction_stroke_ft", "2")],
        "bag.extraction_stroke_ft",
        "use 0",
    );
    // A bridle so stiff that the step cannot follow its mode.
    refused(
        &[
            ("pilot.bridle_length_ft", "0.001"),
            ("pilot.weight_lb", "0.001"),
        ],
        "pilot.bridle_length_ft",
        "needs a step",
    );
    // Unknown options list the allowed ones.
    let base = case::builtin("f111").unwrap();
    let e = with_overrides(&base, [("bag.model", "sack")])
        .unwrap_err()
        .to_string();
    assert!(e.contains("point") && e.contains("body"), "{e}");
    let e = with_overrides(&base, [("pilot.after_canopy_stretch", "gone")])
        .unwrap_err()
        .to_string();
    assert!(e.contains("attached") && e.contains("released"), "{e}");
    // A point bag does not need the body's fields to make sense beyond being finite.
    let point = with_overrides(&point("f111"), [("pilot.weight_lb", "50")]).unwrap();
    assert!(Simulation::new(&point).is_ok());
}

#[test]
fn the_pilot_fills_from_nothing_to_the_table_over_its_filling_time() {
    let c = with_overrides(
        &case::builtin("f111").unwrap(),
        [("pilot.fill_time_s", "0.04"), ("bag.cds_ft2", "1.5")],
    )
    .unwrap();
    let m = Simulation::new(&c).unwrap().model().clone();
    let open = m.pilot_cds_ft2(1.28);
    assert_eq!(m.pilot_cds_at(1.28, 0.0), 0.0);
    assert!((m.pilot_cds_at(1.28, 0.01) - 0.25 * open).abs() < 1e-12 * open);
    assert_eq!(m.pilot_cds_at(1.28, 0.04), open);
    assert_eq!(m.pilot_cds_at(1.28, 0.5), open);
    // A slower start pays the lines out later.
    let filled = run(&c).unwrap().summary.line_stretch_s.unwrap();
    let open_at_once = run(&case::builtin("f111").unwrap()).unwrap().summary;
    assert!(filled > open_at_once.line_stretch_s.unwrap());
}

#[test]
fn a_bag_that_spins_up_without_bound_trips_the_runaway_guard_at_its_rim() {
    use linesail::error::{Body, Error, SimError};
    // A bag of 0.3 ft diameter holds F-111's chain in a cylinder about 100 ft long, whose
    // mouth the sailing line whips around.
    let c = body("f111", &[("bag.diameter_ft", "0.3")]);
    let bound = Simulation::new(&c).unwrap().model().runaway_speed_ft_s;
    match run(&c) {
        Err(Error::Sim(SimError::Runaway {
            body: Body::BagRim,
            speed_ft_s,
            bound_ft_s,
            ..
        })) => {
            assert_eq!(bound_ft_s, bound);
            assert!(speed_ft_s > bound);
        }
        other => panic!("{other:?}"),
    }
    // The default bag stays far under it.
    let out = run(&body("f111", &[])).unwrap();
    assert!(out.summary.max_relative_speed_ft_s < 0.5 * bound);
}

#[test]
fn the_bag_s_crossflow_load_is_a_cylinder_s_side_force_and_damps_a_turn() {
    use linesail::model::bag::crossflow_load;
    let c = body("f111", &[("bag.crossflow", "cylinder")]);
    let model = Simulation::new(&c).unwrap().model().clone();
    assert!(model.bag_body.unwrap().crossflow);
    let (air, rho) = (&model.air, model.air.rho_slug_ft3);
    let table = model.crossflow.mach_table();
    let (d, l) = (1.25, 6.0);
    let e = DVec2::new(-1.0, 0.0);
    // Across the axis at 100 ft/s (crossflow Mach under 0.4: the table's 1.20): the side
    // force (rho/2) 1.2 D L v^2 against the motion, no moment.
    let (f, m) = crossflow_load(air, table, d, l, DVec2::new(0.0, 100.0), e, 0.0);
    let want = 0.5 * rho * 1.2 * d * l * 100.0 * 100.0;
    assert!((f - DVec2::new(0.0, -want)).length() < 1e-9 * want, "{f}");
    assert!(m.abs() < 1e-9 * want);
    // Along the axis: nothing.
    let (f, m) = crossflow_load(air, table, d, l, DVec2::new(-500.0, 0.0), e, 0.0);
    assert_eq!((f, m), (DVec2::ZERO, 0.0));
    // A pure turn at 10 rad/s: no force, and the moment -(rho/2) c D omega |omega| L^4 / 32
    // against it (the integral of s^2 |s| over the length, exact for the quadrature).
    let (f, m) = crossflow_load(air, table, d, l, DVec2::ZERO, e, 10.0);
    let want = -0.5 * rho * 1.2 * d * 100.0 * l.powi(4) / 32.0;
    assert!(f.length() < 1e-9 * want.abs());
    assert!((m - want).abs() < 1e-9 * want.abs(), "{m} against {want}");
    // Off without the pilot's and bag's aerodynamics.
    let off = body(
        "f111",
        &[("bag.crossflow", "cylinder"), ("aero.pilot", "false")],
    );
    let model = Simulation::new(&off).unwrap().model().clone();
    assert!(!model.bag_body.unwrap().crossflow);
}

#[test]
fn the_summary_keeps_the_bridle_s_peak_tension() {
    let out = run(&body("f111", &[])).unwrap();
    let peak = out
        .summary
        .peak_bridle_tension
        .expect("a body bag has a bridle");
    // The peak is over every step before canopy stretch; the samples are some of them.
    let sampled = out
        .timeline
        .samples
        .iter()
        .filter_map(|s| s.bag_body.map(|b| b.bridle_tension_lb))
        .fold(0.0, f64::max);
    assert!(
        peak.lb >= sampled && sampled > 0.0,
        "{} against {sampled}",
        peak.lb
    );
    assert!(peak.t_s <= out.summary.canopy_stretch_s.unwrap());
    // Under the bridle's strength here, and none for a point bag.
    assert!(peak.lb < 20000.0);
    let point = run(&point("f111")).unwrap();
    assert_eq!(point.summary.peak_bridle_tension, None);
}

#[test]
fn the_bag_s_own_drag_acts_on_either_bag_model() {
    // No pilot drag (its table scaled to 0), no gravity: in the first step nothing is taut,
    // so the bag's velocity changes by dt (rho/2) |v| v CDS / M alone, M the bag with its
    // packed material.
    for model in ["point", "body"] {
        let c = with_overrides(
            &case::builtin("f111").unwrap(),
            [
                ("bag.model", model),
                ("bag.cds_ft2", "2"),
                ("pilot.cds_scale", "0"),
                ("flight.gravity", "false"),
            ],
        )
        .unwrap();
        let mut sim = Simulation::new(&c).unwrap();
        let (v0, mass) = (sim.state().bag_vel, sim.state().bag_mass_slug);
        let rho = sim.model().air.rho_slug_ft3;
        let want = v0 - sim.model().dt_s * 0.5 * rho * v0.length() * 2.0 / mass * v0;
        sim.step().unwrap();
        let got = sim.state().bag_vel;
        assert!(
            (got - want).length() < 1e-9 * (v0 - want).length(),
            "{model}: {got} against {want} (from {v0})"
        );
        assert!((got - v0).length() > 5e-3, "{model}: the drag acted");
    }
}

#[test]
fn the_resolved_cases_with_the_body_bag_are_converged_in_the_step() {
    // docs/validation/bag.md, "The decision": every built-in resolved case, at its own nodes,
    // gives at the default step line stretch within 1 % of its value at an eighth of the
    // step and the filtered (200 Hz) snatch loads within 10 %; the point bag's sailing F-111
    // misses the line-stretch snatch (its distribution moves too: the bag study's step probe).
    use rayon::prelude::*;
    let at = |name: &str, model: &str, divisor: u32| {
        crate::results::at_step(
            name,
            &[("bag.model", model), ("loads.filter_hz", "200")],
            divisor,
        )
    };
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    let results: Vec<(&str, f64, f64, f64)> = ["f111", "f111_pilot_x4", "mach124", "ground"]
        .par_iter()
        .map(|&name| {
            let (coarse, fine) = (at(name, "body", 1), at(name, "body", 8));
            let (lc, lf) = (coarse.loads.filtered.unwrap(), fine.loads.filtered.unwrap());
            let snatch = |p: Option<linesail::sim::Peak>| p.unwrap().lb;
            (
                name,
                rel(coarse.line_stretch_s.unwrap(), fine.line_stretch_s.unwrap()),
                rel(
                    snatch(lc.line_stretch_snatch),
                    snatch(lf.line_stretch_snatch),
                ),
                rel(
                    snatch(lc.canopy_stretch_snatch),
                    snatch(lf.canopy_stretch_snatch),
                ),
            )
        })
        .collect();
    for (name, ls, ls_snatch, cs_snatch) in results {
        assert!(ls < 0.01, "{name}: line stretch moves {ls}");
        assert!(
            ls_snatch < 0.10,
            "{name}: line-stretch snatch moves {ls_snatch}"
        );
        assert!(
            cs_snatch < 0.10,
            "{name}: canopy-stretch snatch moves {cs_snatch}"
        );
    }
    let (coarse, fine) = (at("f111", "point", 1), at("f111", "point", 8));
    let snatch = |s: &linesail::Summary| {
        s.loads
            .filtered
            .as_ref()
            .unwrap()
            .line_stretch_snatch
            .unwrap()
            .lb
    };
    assert!(rel(snatch(&coarse), snatch(&fine)) > 0.10);
}

#[test]
fn a_body_bag_s_separation_is_read_at_its_mouth_and_a_point_bag_s_at_itself() {
    // The separation (distance and speed) is measured to where the lines end: a body bag's
    // mouth, half its length ahead of its centre, and a point bag's own position
    // (docs/model/bag.md, "The step, in order").
    for (model, mouth) in [("point", false), ("body", true)] {
        let c = with_overrides(&case::builtin("f111").unwrap(), [("bag.model", model)]).unwrap();
        let out = run(&c).unwrap();
        let mut offset = 0.0f64;
        for s in &out.timeline.samples {
            let at = match s.bag_body {
                Some(b) => b.mouth(s.bag_pos),
                None => s.bag_pos,
            };
            assert_eq!(s.bag_body.is_some(), mouth, "{model}");
            let want = (at - s.forebody_pos).length();
            assert!(
                (s.separation_ft - want).abs() <= 1e-9 * want.max(1.0),
                "{model} at {} s: {} against {want}",
                s.t_s,
                s.separation_ft
            );
            offset = offset.max((s.bag_pos - s.forebody_pos).length() - want);
        }
        // The body's centre lies ahead of its mouth by feet; the point's is its mouth.
        if mouth {
            assert!(offset > 1.0, "{offset}");
        } else {
            assert_eq!(offset, 0.0);
        }
    }
}
