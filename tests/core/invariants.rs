//! Symmetries, conservation and determinism, with gravity off where they need it.

use linesail::case::{self, with_overrides, Case};
use linesail::{run, Simulation};

fn case_with(name: &str, sets: &[(&str, &str)]) -> Case {
    with_overrides(&case::builtin(name).unwrap(), sets.iter().copied()).unwrap()
}

/// The built-in case with MODEL.md's point bag, which every payout and the implicit step
/// take (the body bag's own books are kept in tests/core/bag.rs).
fn point_with(name: &str, sets: &[(&str, &str)]) -> Case {
    let c = with_overrides(&case::builtin(name).unwrap(), [("bag.model", "point")]).unwrap();
    with_overrides(&c, sets.iter().copied()).unwrap()
}

#[test]
fn nothing_leaves_the_axis_at_zero_angle_of_attack() {
    let c = case_with(
        "f111",
        &[("flight.aoa_deg", "0"), ("flight.gravity", "false")],
    );
    let out = run(&c).unwrap();
    assert!(out.summary.canopy_stretch_s.is_some());
    for s in &out.timeline.samples {
        assert_eq!(s.bag_pos.y, 0.0);
        assert_eq!(s.forebody_pos.y, 0.0);
        assert!(
            s.nodes.iter().all(|p| p.y == 0.0),
            "off axis at {} s",
            s.t_s
        );
        assert_eq!(s.bow, s.bow.map(|_| 0.0));
    }
}

#[test]
fn plus_and_minus_alpha_mirror_each_other() {
    let up = run(&case_with(
        "f111",
        &[("flight.aoa_deg", "20"), ("flight.gravity", "false")],
    ))
    .unwrap();
    let down = run(&case_with(
        "f111",
        &[("flight.aoa_deg", "-20"), ("flight.gravity", "false")],
    ))
    .unwrap();
    assert_eq!(up.summary.line_stretch_s, down.summary.line_stretch_s);
    assert_eq!(up.summary.canopy_stretch_s, down.summary.canopy_stretch_s);
    assert_eq!(up.timeline.samples.len(), down.timeline.samples.len());
    for (a, b) in up.timeline.samples.iter().zip(&down.timeline.samples) {
        assert_eq!(a.nodes.len(), b.nodes.len());
        assert_eq!(a.bag_pos.x, b.bag_pos.x);
        assert_eq!(a.bag_pos.y, -b.bag_pos.y);
        for (p, q) in a.nodes.iter().zip(&b.nodes) {
            assert_eq!((p.x, p.y), (q.x, -q.y), "at {} s", a.t_s);
        }
    }
}

/// Total momentum of forebody (with any riser paid out into it), deployed nodes and bag
/// (with its packed material), slug ft/s, from the masses the state holds (the continuous
/// payout moves mass between bag and nodes).
fn momentum(sim: &Simulation) -> glam::DVec2 {
    let st = sim.state();
    let m = sim.model();
    let mut p =
        (m.forebody_mass_slug + st.node_mass_slug[0]) * st.vel[0] + st.bag_mass_slug * st.bag_vel;
    for j in 1..=st.deployed.min(m.m - 1) {
        p += st.node_mass_slug[j] * st.vel[j];
    }
    p
}

/// The payouts, each of which must keep momentum.
const PAYOUTS: [&str; 3] = ["discrete", "crossing", "continuous"];

#[test]
fn momentum_is_conserved_without_external_forces() {
    // A free forebody, no aerodynamics, no gravity: tension, bag friction and the release
    // of nodes are all internal, so the total momentum must not change, under any payout.
    for payout in PAYOUTS {
        let c = point_with(
            "ground",
            &[
                ("forebody.fixed", "false"),
                ("forebody.weight_lb", "300"),
                ("bag.payout", payout),
            ],
        );
        let mut sim = Simulation::new(&c).unwrap();
        let p0 = momentum(&sim);
        assert!(p0.length() > 100.0);
        while !sim.is_finished() {
            sim.step().unwrap();
            if sim.canopy_stretched() {
                break;
            }
            let p = momentum(&sim);
            assert!(
                (p - p0).length() <= 1e-9 * p0.length(),
                "{payout}: momentum drifted to {p} from {p0} at {} s",
                sim.state().t_s
            );
        }
        assert!(sim.canopy_stretched());
    }
}

#[test]
fn the_bag_ends_with_bag_and_pilot_mass() {
    // The point bag carries the pilot; the body bag's pilot is a body of its own on the
    // bridle, so the body ends with the empty bag's mass.
    for (model, pilot) in [("point", false), ("body", true)] {
        let c = case_with("ground", &[("bag.model", model)]);
        let out = run(&c).unwrap();
        let last = out.timeline.samples.last().unwrap();
        let kept = c.bag.weight_lb - if pilot { c.pilot.weight_lb } else { 0.0 };
        let bag = kept / linesail::units::G0_FT_S2;
        assert!((last.bag_mass_slug - bag).abs() < 1e-12 * bag, "{model}");
        assert_eq!(last.deployed, 50);
    }
}

#[test]
fn the_same_case_gives_the_same_numbers() {
    let c = case::builtin("f111").unwrap();
    let a = run(&c).unwrap();
    let b = run(&c).unwrap();
    assert_eq!(a.summary, b.summary);
    assert_eq!(a.timeline, b.timeline);
}

#[test]
fn samples_every_millisecond_and_at_every_event() {
    let out = run(&case::builtin("ground").unwrap()).unwrap();
    let tl = &out.timeline;
    assert_eq!(tl.samples[0].t_s, 0.0);
    let dt = out.summary.dt_s;
    for ms in 1..(out.summary.canopy_stretch_s.unwrap() * 1000.0) as usize {
        let mark = ms as f64 * 1e-3;
        // The first step at or past each mark is recorded.
        assert!(
            tl.samples
                .iter()
                .any(|s| s.t_s >= mark && s.t_s < mark + dt * 1.000001),
            "no sample at {mark} s"
        );
    }
    for e in &tl.events {
        assert!(
            tl.samples.iter().any(|s| s.t_s == e.t_s),
            "event at {} not sampled",
            e.t_s
        );
    }
    assert!(tl.samples.windows(2).all(|w| w[0].t_s < w[1].t_s));
}

#[test]
fn a_run_that_goes_non_finite_says_where() {
    // A store of 1e-300 lb with a drag area of 1e6 ft^2, each in its range: its first
    // step's acceleration overflows.
    let c = case_with(
        "f111",
        &[
            ("forebody.weight_lb", "1e-300"),
            ("forebody.cds_ft2", "1e6"),
        ],
    );
    let err = run(&c).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("non-finite"), "{msg}");
    assert!(msg.contains("node") || msg.contains("bag"), "{msg}");
    assert!(msg.contains("time step"), "{msg}");
}

#[test]
fn euler_and_symplectic_agree_on_the_ground_test() {
    // The two schemes are first order: on the smooth ground test they agree closely.
    let sym = run(&case::builtin("ground").unwrap()).unwrap().summary;
    let eul = run(&case_with("ground", &[("solver.integrator", "euler")]))
        .unwrap()
        .summary;
    let (a, b) = (sym.canopy_stretch_s.unwrap(), eul.canopy_stretch_s.unwrap());
    assert!((a - b).abs() < 0.002, "symplectic {a} s, euler {b} s");
}

#[test]
fn the_implicit_tension_step_keeps_momentum_and_stays_stable_past_the_explicit_limit() {
    // Courant 2: far past the explicit schemes' limits (0.46 and 0.85).
    for payout in PAYOUTS {
        let c = point_with(
            "ground",
            &[
                ("forebody.fixed", "false"),
                ("forebody.weight_lb", "300"),
                ("solver.integrator", "implicit_tension"),
                ("solver.courant", "2"),
                ("bag.payout", payout),
            ],
        );
        let mut sim = Simulation::new(&c).unwrap();
        let p0 = momentum(&sim);
        while !sim.is_finished() {
            sim.step().unwrap();
            if sim.canopy_stretched() {
                break;
            }
            assert!(
                (momentum(&sim) - p0).length() <= 1e-9 * p0.length(),
                "{payout}"
            );
        }
        assert!(sim.canopy_stretched(), "{payout}");
    }
}

#[test]
fn the_implicit_tension_step_matches_the_explicit_one_at_the_same_step() {
    // The figures quoted for this (docs/model/options.md) are on the paper's F-111 case.
    for name in ["ground", "f111_paper"] {
        let explicit = run(&point_with(name, &[])).unwrap().summary;
        let implicit = run(&point_with(
            name,
            &[("solver.integrator", "implicit_tension")],
        ))
        .unwrap()
        .summary;
        let (a, b) = (
            explicit.canopy_stretch_s.unwrap(),
            implicit.canopy_stretch_s.unwrap(),
        );
        assert!(
            (a - b).abs() < 0.001,
            "{name}: explicit {a} s, implicit {b} s"
        );
    }
}
