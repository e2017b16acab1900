//! The resolved model (MODEL.md section 3 and 6): the default node load converges with node
//! count, bending is a force pair system that opens a bent joint, the runaway guard fires on
//! a runaway and on nothing else, the line-sail flag is in feet, and `fit` finds the paper's
//! own fit again.

use crate::common::{line_stretch_fit, PAPER_PILOT_START};
use glam::DVec2;
use linesail::case::{self, with_overrides, Case, NodeLoad};
use linesail::model::bending::joint_forces;
use linesail::sim::Summary;
use linesail::study;
use linesail::{run, Error, SimError};
use rayon::prelude::*;

fn builtin(name: &str) -> Case {
    case::builtin(name).unwrap()
}

/// The built-in case with MODEL.md's point bag, on which the refinement study's statements
/// quoted here were made (docs/validation/convergence.md).
fn point_bag(name: &str) -> Case {
    with_overrides(&builtin(name), [("bag.model", "point")]).unwrap()
}

fn at_factor(c: &Case, factor: u32) -> Summary {
    run(&study::refined(c, factor).unwrap()).unwrap().summary
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn the_builtin_cases_default_to_the_resolved_scheme_and_the_paper_cases_keep_the_paper_s() {
    assert_eq!(Case::default().aero.node_load, NodeLoad::Centred);
    for name in ["f111", "f111_pilot_x4", "mach124", "ground"] {
        assert_eq!(builtin(name).aero.node_load, NodeLoad::Centred, "{name}");
    }
    for name in ["f111_paper", "f111_pilot_x4_paper"] {
        assert_eq!(builtin(name).aero.node_load, NodeLoad::Paper, "{name}");
    }
    // A case file that does not name the scheme gets the resolved one.
    let c = case::from_ron("Case(name: \"bare\")", "bare.ron").unwrap();
    assert_eq!(c.aero.node_load, NodeLoad::Centred);
}

/// The paper's F-111 inputs (its fitted pilot table) with the default, resolved node load.
fn f111_inputs_resolved() -> Case {
    with_overrides(&builtin("f111_paper"), [("aero.node_load", "centred")]).unwrap()
}

#[test]
fn the_default_scheme_converges_on_the_sailing_f111() {
    // The resolved model's acceptance criterion, on the F-111 inputs (docs/validation/
    // convergence.md): line stretch 2x against
    // 4x within 2 %, largest overshoot within 10 % (measured 1.2 % and 4.5 %).
    let c = f111_inputs_resolved();
    let (x2, x4) = (at_factor(&c, 2), at_factor(&c, 4));
    let (l2, l4) = (x2.line_stretch_s.unwrap(), x4.line_stretch_s.unwrap());
    assert!(
        rel(l4, l2) < 0.02,
        "line stretch 2x {l2:.4} s, 4x {l4:.4} s"
    );
    let (o2, o4) = (x2.max_overshoot_ft.unwrap(), x4.max_overshoot_ft.unwrap());
    assert!(rel(o4, o2) < 0.10, "overshoot 2x {o2:.2} ft, 4x {o4:.2} ft");
    // The sail is severe and does not shrink away as nodes are added.
    assert!(x2.line_sail && x4.line_sail && o4 > 10.0);
}

#[test]
fn the_resolved_f111_case_converges_between_its_finest_levels() {
    // `linesail converge f111 --levels 5` gives 8x against 16x. A sailing run at 8x is one
    // draw from the spread its rounding gives (the rounding probe moves its line stretch by
    // 1.5 %, docs/validation/bag.md), so the 16x run is held to the median of nine draws of
    // the probe at 8x: within 2 % in line stretch, 1 % in canopy stretch, 5 % in overshoot.
    use linesail::study::montecarlo::run_sample;
    let f111 = builtin("f111");
    let x8 = study::refined(&f111, 8).unwrap();
    let probe = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/rounding_probe.ron"
    ))
    .unwrap();
    let inputs = study::spread::parse(&probe, "rounding_probe.ron", &x8).unwrap();
    let draws: Vec<_> = (0..9)
        .into_par_iter()
        .map(|i| run_sample(&x8, &inputs, 1, i))
        .collect();
    let median = |key: &str| {
        let mut v: Vec<f64> = draws.iter().map(|d| d.item.figure(key).unwrap()).collect();
        v.sort_by(f64::total_cmp);
        v[4]
    };
    let x16 = at_factor(&f111, 16);
    for (key, got, within) in [
        ("line_stretch_s", x16.line_stretch_s, 0.02),
        ("canopy_stretch_s", x16.canopy_stretch_s, 0.01),
        ("max_overshoot_ft", x16.max_overshoot_ft, 0.05),
    ] {
        let (m8, g16) = (median(key), got.unwrap());
        assert!(
            rel(g16, m8) < within,
            "{key}: 8x median {m8:.4}, 16x {g16:.4}"
        );
    }
}

#[test]
fn the_paper_scheme_does_not_converge_where_the_resolved_one_does() {
    // The finding of MODEL.md section 3, on the same inputs: from 1x to 4x the paper's line
    // stretch falls by 29 %, the centred scheme's by 5 %.
    let paper = builtin("f111_paper");
    let (p1, p4) = (
        at_factor(&paper, 1).line_stretch_s.unwrap(),
        at_factor(&paper, 4).line_stretch_s.unwrap(),
    );
    assert!(rel(p4, p1) > 0.2, "paper scheme: {p1:.4} -> {p4:.4} s");
    let centred = f111_inputs_resolved();
    let (c1, c4) = (
        at_factor(&centred, 1).line_stretch_s.unwrap(),
        at_factor(&centred, 4).line_stretch_s.unwrap(),
    );
    assert!(
        rel(c4, c1) < 0.25 * rel(p4, p1),
        "centred scheme: {c1:.4} -> {c4:.4} s"
    );
    // And the paper's scheme creeps toward the resolved answer: its 4x sits nearer the
    // centred 4x than its 1x does.
    assert!((p4 - c4).abs() < (p1 - c4).abs());
}

#[test]
fn every_scheme_agrees_on_a_straight_chain_in_axial_flow() {
    // Mach 1.24 at zero angle of attack: the flow runs along the lines, the chain stays
    // nearly straight, and where t_(i-1) = t_i the three lumpings are the same load.
    let base = builtin("mach124");
    let times: Vec<f64> = NodeLoad::ALL
        .iter()
        .map(|s| {
            let c = with_overrides(&base, [("aero.node_load", s.name())]).unwrap();
            run(&c).unwrap().summary.line_stretch_s.unwrap()
        })
        .collect();
    for t in &times {
        assert!(rel(*t, times[0]) < 0.01, "{times:?}");
    }
}

#[test]
fn a_bending_joint_has_no_net_force_or_torque_and_opens() {
    // Nodes at (0,0), (1,0) and (1.6, 0.8): a 53 deg bend at the middle node.
    let p = [DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(1.6, 0.8)];
    let (d1, d2) = (p[1] - p[0], p[2] - p[1]);
    let (l1, l2) = (d1.length(), d2.length());
    let (q1, q2) = (d1 / l1, d2 / l2);
    let ei = 10.0;
    let f = joint_forces(q1, l1, q2, l2, ei).unwrap();
    let net: DVec2 = f.iter().copied().sum();
    assert!(net.length() < 1e-12, "net force {net}");
    let torque: f64 = p.iter().zip(&f).map(|(r, f)| r.perp_dot(*f)).sum();
    assert!(torque.abs() < 1e-12, "net torque {torque}");
    // Moment EI kappa with kappa = 4/(l1+l2) sin(theta/2): the end forces are M/l.
    let theta = q1.perp_dot(q2).atan2(q1.dot(q2));
    let moment = ei * 4.0 / (l1 + l2) * (theta / 2.0).sin();
    assert!((f[0].length() - moment / l1).abs() < 1e-12);
    assert!((f[2].length() - moment / l2).abs() < 1e-12);
    // Moving each node a little along its force opens the joint toward straight.
    let moved: Vec<DVec2> = p.iter().zip(&f).map(|(p, f)| *p + 1e-3 * *f).collect();
    let (e1, e2) = (
        (moved[1] - moved[0]).normalize(),
        (moved[2] - moved[1]).normalize(),
    );
    assert!(e1.dot(e2) > q1.dot(q2), "{} -> {}", q1.dot(q2), e1.dot(e2));
    // A straight joint carries nothing.
    assert!(joint_forces(q1, 1.0, q1, 1.0, ei).is_none());
}

#[test]
fn bending_stiffness_is_stable_and_small_where_the_model_says_it_is() {
    // MODEL.md: EI up to 10 lb ft^2 is stable and leaves the results about unchanged.
    let f111 = builtin("f111");
    let plain = run(&f111).unwrap().summary;
    let stiff = run(&with_overrides(&f111, [("lines.bending_stiffness_lb_ft2", "10")]).unwrap())
        .unwrap()
        .summary;
    assert_ne!(plain, stiff);
    let (a, b) = (plain.line_stretch_s.unwrap(), stiff.line_stretch_s.unwrap());
    assert!(
        rel(b, a) < 0.05,
        "line stretch {a:.4} -> {b:.4} s with EI 10"
    );
}

#[test]
fn the_runaway_guard_fires_on_a_runaway_case() {
    // MODEL.md section 6: a stiff bundle at 4x nodes runs away without any value turning
    // non-finite. In linesail's joint form EI 1000 lb ft^2 still runs (docs/model/
    // runaway.md); 3000 runs away.
    let c = with_overrides(
        &study::refined(&builtin("f111"), 4).unwrap(),
        [("lines.bending_stiffness_lb_ft2", "3000")],
    )
    .unwrap();
    match run(&c) {
        Err(Error::Sim(SimError::Runaway {
            speed_ft_s,
            bound_ft_s,
            time_s,
            dt_s,
            ..
        })) => {
            assert!(speed_ft_s > bound_ft_s);
            assert!(time_s > 0.0 && time_s < 1.0);
            assert!((dt_s - 5.19e-6).abs() < 0.01e-6, "{dt_s}");
            // The bound: 2 (V0 + v_e + c eps_break), about 2 (1404 + 50 + 1003) ft/s.
            let a = linesail::atmosphere::at_altitude_ft(5000.0).a_ft_s;
            let lambda: f64 = 48.0 * 0.0064 / 32.174;
            let snap = (48.0 * 4000.0 / 0.05 / lambda).sqrt() * 0.05;
            let expected = 2.0 * (1.28 * a + 50.0 + snap);
            assert!(
                rel(bound_ft_s, expected) < 1e-9,
                "{bound_ft_s} vs {expected}"
            );
            assert!((4850.0..4950.0).contains(&bound_ft_s), "{bound_ft_s}");
        }
        other => panic!(
            "expected a runaway, got {:?}",
            other.map(|o| o.summary.line_stretch_s)
        ),
    }
    let msg = run(&c).unwrap_err().to_string();
    for part in ["runaway", "node", "ft/s", "t = ", "time step"] {
        assert!(msg.contains(part), "{msg}");
    }
}

#[test]
fn the_runaway_guard_stays_silent_on_every_builtin_case_up_to_4x() {
    for b in case::BUILTIN {
        for factor in [1, 2, 4] {
            let c = study::refined(&builtin(b.name), factor).unwrap();
            if let Err(e) = run(&c) {
                panic!("{} at {factor}x: {e}", b.name);
            }
        }
    }
}

#[test]
fn the_line_sail_threshold_is_in_feet_and_stays_put_as_nodes_are_added() {
    let f111 = builtin("f111");
    for factor in [1, 2, 4] {
        let s = at_factor(&f111, factor);
        assert!((s.line_sail_threshold_ft - 50.0 / 30.0).abs() < 1e-12);
        assert!((s.line_segment_ft - 50.0 / (30.0 * f64::from(factor))).abs() < 1e-12);
    }
    // A threshold over the largest overshoot turns the flag off; one under it keeps it on.
    let s = run(&f111).unwrap().summary;
    let o = s.max_overshoot_ft.unwrap();
    let over = (o + 0.01).to_string();
    let under = (o - 0.01).to_string();
    let off =
        run(&with_overrides(&f111, [("lines.line_sail_threshold_ft", over.as_str())]).unwrap())
            .unwrap()
            .summary;
    let on =
        run(&with_overrides(&f111, [("lines.line_sail_threshold_ft", under.as_str())]).unwrap())
            .unwrap()
            .summary;
    assert!(!off.line_sail && on.line_sail);
}

#[test]
fn the_shape_at_line_stretch_tells_a_resolved_loop_from_the_paper_s_straight_lines() {
    // MODEL.md section 3: at line stretch the resolved F-111 lines are a loop, the paper's
    // nearly straight. On the paper's inputs: path 2.8 and 1.15 times the chord; the
    // built-in resolved case with the point bag (unfitted pilot, earlier line stretch,
    // continuous payout): 2.16.
    let shape = |c: &Case| run(c).unwrap().summary.shape_at_line_stretch.unwrap();
    let resolved = shape(&f111_inputs_resolved());
    let paper = shape(&builtin("f111_paper"));
    let builtin_resolved = shape(&point_bag("f111"));
    assert!((2.5..3.1).contains(&resolved.tortuosity), "{resolved:?}");
    assert!(
        (1.9..2.4).contains(&builtin_resolved.tortuosity),
        "{builtin_resolved:?}"
    );
    assert!((1.0..1.3).contains(&paper.tortuosity), "{paper:?}");
    assert!(resolved.slack_fraction > paper.slack_fraction);
    assert!(resolved.zigzag_max_deg > 90.0, "{resolved:?}");
    // The ground test pays out straight: no loop, no zigzag.
    let ground = shape(&builtin("ground"));
    assert!(
        ground.tortuosity < 1.01 && ground.zigzag_rms_deg < 1.0,
        "{ground:?}"
    );
}

#[test]
fn fit_finds_the_paper_s_pilot_factor_again() {
    // The paper's model on its own discretisation, from MODEL.md's starting pilot table:
    // the factors that put line stretch in 0.33 +- 0.02 s lie about 0.50 to 0.55
    // (cases/f111_paper.ron, fitted on a 0.0025 grid: 0.50 to 0.5525).
    let base = with_overrides(
        &builtin("f111_paper"),
        [("pilot.cds_ft2_vs_mach", PAPER_PILOT_START)],
    )
    .unwrap();
    let spec = line_stretch_fit(0.4, 0.7, 31, 4);
    let r = study::fit(&spec, |xs| {
        xs.par_iter()
            .map(|x| {
                let c =
                    with_overrides(&base, [("pilot.cds_scale", x.to_string().as_str())]).unwrap();
                run(&c).unwrap().summary.line_stretch_s
            })
            .collect()
    });
    assert!(!r.ranges.is_empty(), "{r:?}");
    assert!(
        r.ranges.iter().any(|&(a, b)| a <= 0.53 && b >= 0.53),
        "{:?}",
        r.ranges
    );
    for &(a, b) in &r.ranges {
        assert!(
            a >= 0.49 - r.resolution && b <= 0.56 + r.resolution,
            "{:?}",
            r.ranges
        );
    }
    let (x, f) = r.best.unwrap();
    assert!(
        (0.49..=0.56).contains(&x) && (f - 0.33).abs() < 0.02,
        "best {x} -> {f}"
    );
}

#[test]
fn hourglass_damping_removes_the_zigzag_but_is_not_neutral() {
    // docs/validation/convergence.md: at 4x nodes a tenth of the zigzag's critical damping cuts its rms
    // angle at line stretch from 33 to 12 deg, and also delays line stretch (0.163 ->
    // 0.192 s): damping the lines' transverse relative motion slows the sail itself. So it
    // is an option to look with, not a numerical knob, and it is off by default.
    let f111 = study::refined(&point_bag("f111"), 4).unwrap();
    let plain = run(&f111).unwrap().summary;
    let damped = run(&with_overrides(&f111, [("lines.hourglass_damping", "0.1")]).unwrap())
        .unwrap()
        .summary;
    let zig = |s: &Summary| s.shape_at_line_stretch.unwrap().zigzag_rms_deg;
    assert!(
        zig(&damped) < 0.5 * zig(&plain),
        "{} -> {}",
        zig(&plain),
        zig(&damped)
    );
    let (a, b) = (
        plain.line_stretch_s.unwrap(),
        damped.line_stretch_s.unwrap(),
    );
    assert!(b > a * 1.1, "line stretch {a:.4} -> {b:.4} s");
    assert!(
        damped.line_sail,
        "still sails: {:?} ft",
        damped.max_overshoot_ft
    );
}
