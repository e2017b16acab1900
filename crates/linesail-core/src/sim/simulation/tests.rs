//! The step's unit tests: the segment scratch, the interior pass against the plain step bit
//! for bit, the state check, and the hourglass and zigzag controls against hand values.

use super::*;

/// The F-111 case with hourglass damping, nodes 1..=6 out on a straight line along -x,
/// every segment stretched 1 %, with the given velocities, and the segment scratch
/// (directions, lengths, tensions) filled in.
fn straight_chain(velocity: impl Fn(usize) -> DVec2) -> Simulation {
    let mut c = crate::case::builtin("f111").unwrap();
    // MODEL.md's point bag, which sits where it is put (a body's mouth is half its
    // length ahead of its centre).
    c.bag.model = crate::case::BagModel::Point;
    c.lines.hourglass_damping = 0.5;
    chain_of(&c, 6, velocity)
}

/// Case `c` with nodes 1..=k out on a straight line along -x, every segment stretched
/// 1 %, with the given velocities, and the segment scratch filled in.
fn chain_of(c: &crate::case::Case, k: usize, velocity: impl Fn(usize) -> DVec2) -> Simulation {
    let mut sim = Simulation::new(c).unwrap();
    let s0 = sim.model.line_segment_ft();
    for j in 0..=k {
        sim.state.pos[j] = DVec2::new(-(j as f64) * 1.01 * s0, 0.0);
        sim.state.vel[j] = velocity(j);
    }
    sim.state.bag_pos = DVec2::new(-(k as f64 + 0.5) * s0, 0.0);
    sim.state.deployed = k;
    sim.segments(k, false);
    sim.acc.iter_mut().for_each(|a| *a = DVec2::ZERO);
    sim
}

#[test]
fn a_segment_too_short_to_have_a_direction_takes_the_one_before_it() {
    // Node 3 on node 2 (segment 2 of zero length), and node 1 on the forebody
    // (segment 0): the pass that runs all segments at once is redone in order.
    let mut sim = straight_chain(|_| DVec2::ZERO);
    sim.state.pos[3] = sim.state.pos[2];
    sim.state.pos[1] = sim.state.pos[0];
    sim.segments(6, false);
    assert_eq!(sim.dir[0], sim.model.deploy_dir);
    assert_eq!(sim.dir[2], sim.dir[1]);
    assert_eq!(
        (sim.len[2], sim.tension[2], sim.pull[2]),
        (0.0, 0.0, DVec2::ZERO)
    );
    for i in [1, 3, 4, 5] {
        assert_eq!(sim.dir[i], DVec2::new(-1.0, 0.0), "segment {i}");
        assert!(sim.tension[i] > 0.0);
        assert_eq!(sim.pull[i], sim.tension[i] * sim.dir[i]);
    }
    // Segment 6 runs to the bag, half a segment beyond node 6: slack, along -x.
    assert_eq!(sim.dir[6], DVec2::new(-1.0, 0.0));
    assert_eq!(sim.tension[6], 0.0);
}

/// The F-111 case with `options`, stepped until 40 chain nodes are out, then bent
/// into the cases the interior pass treats apart, in its lanes and in the nodes it
/// takes one by one (with four lanes 37 to 39, or 29, the last line node, and 38 and
/// 39 where the classes' switches differ; with two lanes 39): nodes 7 and 29 at rest, 20 and 38 in a crossflow past the Mach table's end (Mach 4.2), 25 across
/// the flow slower than its first point; and with `fold`, node 12 doubled back onto
/// node 10 (segments 10 and 11 cancel at node 11, whose centred strip takes segment
/// 11's direction).
#[cfg(packed)]
fn bent_chain(options: &[(&str, &str)], fold: bool) -> Simulation {
    let mut sim = forty_out(options);
    let st = &mut sim.state;
    st.vel[7] = DVec2::ZERO;
    st.vel[29] = DVec2::ZERO;
    st.vel[20] = st.vel[0] + DVec2::new(0.0, 4500.0);
    st.vel[38] = st.vel[0] + DVec2::new(0.0, 4500.0);
    st.vel[25] = st.vel[0] + DVec2::new(0.0, 1.0);
    if fold {
        st.pos[12] = st.pos[10];
    }
    sim
}

/// One step of `sim` by the packed step (with the interior pass) and by the plain one:
/// each one's result and state, written exactly.
#[cfg(packed)]
fn both_ways(sim: &Simulation) -> [String; 2] {
    let (mut a, mut b) = (sim.clone(), sim.clone());
    // SAFETY: on x86_64 only called where the CPU has AVX2.
    #[cfg(target_arch = "x86_64")]
    let fast = unsafe { a.advance_avx2(false) };
    #[cfg(target_arch = "wasm32")]
    let fast = a.advance_body(false, true);
    let plain = b.advance_body(false, false);
    [
        format!("{fast:?} {:?} {}", a.state, a.max_rel_speed2),
        format!("{plain:?} {:?} {}", b.state, b.max_rel_speed2),
    ]
}

#[test]
#[cfg(packed)]
fn the_interior_pass_steps_every_node_as_the_plain_step_does_bit_for_bit() {
    #[cfg(target_arch = "x86_64")]
    if !std::is_x86_feature_detected!("avx2") {
        eprintln!("no AVX2 on this CPU: the interior pass never runs here");
        return;
    }
    for options in [
        vec![],
        vec![("aero.node_load", "paper")],
        vec![("solver.integrator", "euler")],
        vec![("aero.crossflow_mach", "freestream")],
        vec![("bag.model", "point")],
        vec![("canopy.skin_friction", "false")],
        // A crossflow table whose index takes three steps from a slice's start.
        vec![(
            "aero.cylinder_cd_vs_mach",
            "[(0.0, 1.2), (0.3, 1.25), (0.31, 1.3), (0.311, 1.32), (1.0, 2.1), (4.0, 1.3)]",
        )],
    ] {
        let sim = bent_chain(&options, false);
        assert_eq!(
            sim.path,
            Path::Packed,
            "{options:?} takes the interior pass"
        );
        let steps = sim.model.crossflow.mach_lanes().unwrap().steps;
        let uneven = options
            .iter()
            .any(|(field, _)| field.contains("cd_vs_mach"));
        assert_eq!(steps, if uneven { 3 } else { 1 }, "{options:?}");
        let [fast, plain] = both_ways(&sim);
        assert_eq!(fast, plain, "{options:?}");
        assert!(fast.starts_with("Ok("), "{options:?}: {fast}");
        // Folded, the stretched segment 12 sends node 12 past the runaway bound.
        let [fast, plain] = both_ways(&bent_chain(&options, true));
        assert_eq!(fast, plain, "{options:?}, folded");
        assert!(fast.contains("Node(12)"), "{fast}");
        // A state that fails: the same error, naming the same body, either way.
        // Node 15 on node 14: segment 14 has no direction, and the segment pass is
        // redone in order.
        let mut short = sim.clone();
        short.state.pos[15] = short.state.pos[14];
        let [fast, plain] = both_ways(&short);
        assert_eq!(fast, plain, "{options:?}, a segment of no length");
        for node in [9, 39] {
            let mut nan = sim.clone();
            nan.state.vel[node].x = f64::NAN;
            let [fast, plain] = both_ways(&nan);
            assert_eq!(fast, plain, "{options:?}");
            let named = format!("Node({node})");
            assert!(
                fast.contains("NonFinite") && fast.contains(&named),
                "{fast}"
            );
        }
        let mut runaway = sim.clone();
        runaway.state.vel[30] = DVec2::new(3.0 * sim.model.runaway_speed_ft_s, 0.0);
        let [fast, plain] = both_ways(&runaway);
        assert_eq!(fast, plain, "{options:?}");
        assert!(
            fast.contains("Runaway") && fast.contains("Node(30)"),
            "{fast}"
        );
    }
    // Options the pass leaves to the plain step.
    for options in [
        vec![("aero.node_load", "segment")],
        vec![("aero.reynolds_factor", "true")],
        vec![
            ("bag.model", "point"),
            ("solver.integrator", "implicit_tension"),
        ],
    ] {
        assert_ne!(
            bent_chain(&options, false).path,
            Path::Packed,
            "{options:?}"
        );
    }
}

#[test]
fn the_state_check_names_the_first_bad_body_and_keeps_the_fastest_speed() {
    let bad_body = |sim: &mut Simulation| match sim.check_state(None) {
        Err(SimError::NonFinite { body, .. }) => ("non-finite", body),
        Err(SimError::Runaway { body, .. }) => ("runaway", body),
        Ok(()) => ("ok", Body::Bag),
    };
    let mut sim = straight_chain(|j| DVec2::new(0.0, j as f64));
    sim.state.bag_vel = DVec2::ZERO;
    assert_eq!(bad_body(&mut sim).0, "ok");
    // The fastest body relative to the forebody is node 6, at 6 ft/s.
    assert_eq!(sim.max_relative_speed_ft_s(), 6.0);
    let bound = sim.model.runaway_speed_ft_s;
    let mut nan = sim.clone();
    nan.state.vel[4].x = f64::NAN;
    nan.state.pos[5].y = f64::INFINITY;
    assert_eq!(bad_body(&mut nan), ("non-finite", Body::Node(4)));
    let mut fast = sim.clone();
    fast.state.vel[2] = DVec2::new(2.0 * bound, 0.0);
    fast.state.vel[5] = DVec2::new(3.0 * bound, 0.0);
    assert_eq!(bad_body(&mut fast), ("runaway", Body::Node(2)));
    let mut bag = sim.clone();
    bag.state.bag_vel = DVec2::new(0.0, 1.5 * bound);
    assert_eq!(bad_body(&mut bag), ("runaway", Body::Bag));
    assert_eq!(bag.max_relative_speed_ft_s(), 6.0);
}

#[test]
fn hourglass_damping_opposes_the_zigzag_ignores_a_smooth_motion_and_keeps_momentum() {
    let a = 3.0;
    let mut zig = straight_chain(|j| DVec2::new(0.0, if j % 2 == 0 { a } else { -a }));
    zig.add_hourglass(6);
    // c = 0.5 sqrt(T lambda), T the same on every segment: 1 % of EAN = 48 x 4000 / 0.05.
    let lambda = 48.0 * 0.0064 / crate::units::G0_FT_S2;
    let tension = zig.tension[1];
    assert!((tension - 0.01 * 48.0 * 4000.0 / 0.05).abs() < 1e-6 * tension);
    assert!(zig.tension[1..6]
        .iter()
        .all(|t| (t - tension).abs() < 1e-9 * tension));
    let c = 0.5 * (tension * lambda).sqrt();
    // Pairs on segments 1..=5: nodes 2..=5 are interior, each pulled against its own
    // zigzag velocity by 4 c_h a; nodes 1 and 6 by 2 c_h a; the forebody and the bag by
    // nothing.
    for j in 2..=5 {
        let want = -4.0 * c * zig.state.vel[j];
        assert!(
            (zig.acc[j] - want).length() < 1e-9 * want.length(),
            "node {j}"
        );
    }
    for j in [1, 6] {
        let want = -2.0 * c * zig.state.vel[j];
        assert!(
            (zig.acc[j] - want).length() < 1e-9 * want.length(),
            "node {j}"
        );
    }
    assert_eq!(zig.acc[0], DVec2::ZERO);
    let net: DVec2 = zig.acc[..=6].iter().copied().sum();
    assert!(net.length() < 1e-9 * c * a, "net force {net}");
    // A motion linear along the chain (a shear, or the chain swinging) has no second
    // difference: no force on the interior nodes.
    let mut smooth = straight_chain(|j| DVec2::new(-2.0 * j as f64, 5.0 + 1.5 * j as f64));
    smooth.add_hourglass(6);
    for j in 2..=5 {
        assert!(
            smooth.acc[j].length() < 1e-9 * c,
            "node {j}: {}",
            smooth.acc[j]
        );
    }
    let net: DVec2 = smooth.acc[..=6].iter().copied().sum();
    assert!(net.length() < 1e-9 * c);
}

fn zigzag_chain(k: usize, velocity: impl Fn(usize) -> DVec2) -> Simulation {
    let mut c = crate::case::builtin("f111").unwrap();
    c.lines.zigzag_damping = 0.5;
    chain_of(&c, k, velocity)
}

/// c = zeta sqrt(T lambda) of the zigzag control on the 1 % stretched chain.
fn zigzag_c(sim: &Simulation) -> f64 {
    let lambda = sim.model.line.lambda_slug_ft;
    0.5 * (sim.tension[2] * lambda).sqrt()
}

#[test]
fn the_zigzag_control_on_one_moving_node_is_the_fourth_difference() {
    // Node 3 alone moving normal to the line at u: d = -u/2, u, -u/2 at nodes 2, 3, 4,
    // so the forces are -(c/4) (1, -4, 6, -4, 1) u on nodes 1..=5, and nothing beyond.
    let u = 7.0;
    let mut sim = zigzag_chain(6, |j| DVec2::new(0.0, if j == 3 { u } else { 0.0 }));
    sim.add_zigzag_damping(6);
    let c = zigzag_c(&sim);
    let want = [0.0, -0.25, 1.0, -1.5, 1.0, -0.25, 0.0];
    for (j, w) in want.iter().enumerate() {
        let f = sim.acc[j];
        assert!(f.x.abs() < 1e-12 * c * u, "node {j}: {f}");
        assert!(
            (f.y - w * c * u).abs() < 1e-12 * c * u,
            "node {j}: {f} against {}",
            w * c * u
        );
    }
}

#[test]
fn the_zigzag_control_ignores_translation_rotation_and_stretching_and_keeps_momentum() {
    let omega = 3.0;
    let centre = DVec2::new(4.0, -2.0);
    type Motion = Box<dyn Fn(DVec2) -> DVec2>;
    let motions: [(&str, Motion); 3] = [
        ("translation", Box::new(|_| DVec2::new(-900.0, 35.0))),
        (
            "rigid rotation",
            Box::new(move |p: DVec2| omega * (p - centre).perp()),
        ),
        (
            "uniform stretching",
            Box::new(|p: DVec2| 2.5 * p + DVec2::new(-900.0, 0.0)),
        ),
    ];
    let scale = 1000.0;
    for (name, v) in motions {
        let probe = zigzag_chain(8, |_| DVec2::ZERO);
        let pos = probe.state.pos.clone();
        let mut sim = zigzag_chain(8, |j| v(pos[j]));
        sim.add_zigzag_damping(8);
        let c = zigzag_c(&sim);
        for j in 0..=8 {
            assert!(
                sim.acc[j].length() < 1e-12 * c * scale,
                "{name}, node {j}: {}",
                sim.acc[j]
            );
        }
    }
    // A zigzag is opposed, and the forces sum to nothing.
    let mut zig = zigzag_chain(8, |j| DVec2::new(0.0, if j % 2 == 0 { 3.0 } else { -3.0 }));
    zig.add_zigzag_damping(8);
    let net: DVec2 = zig.acc[..=8].iter().copied().sum();
    let c = zigzag_c(&zig);
    assert!(net.length() < 1e-12 * c * 3.0, "net force {net}");
    for j in 3..=5 {
        assert!(zig.acc[j].dot(zig.state.vel[j]) < 0.0, "node {j}");
    }
}

#[test]
fn the_zigzag_control_keeps_momentum_over_many_steps() {
    // Twelve free nodes (the forebody and the last node too), each with one segment's
    // mass, moving every which way on a crumpled chain: their tensions and the control
    // are internal, so the momentum stays where it starts to rounding.
    let k = 12;
    let mut sim = zigzag_chain(k, |j| {
        let a = j as f64;
        DVec2::new(30.0 * (1.7 * a).sin(), 40.0 * (2.3 * a).cos())
    });
    let s0 = sim.model.line_segment_ft();
    for j in 0..=k {
        sim.state.pos[j].y = 0.2 * s0 * (1.3 * j as f64).sin();
    }
    let m = sim.model.line.lambda_slug_ft * s0;
    let momentum = |sim: &Simulation| -> DVec2 { sim.state.vel[..=k].iter().map(|v| m * *v).sum() };
    let scale: f64 = sim.state.vel[..=k].iter().map(|v| m * v.length()).sum();
    let p0 = momentum(&sim);
    let dt = 0.2 * sim.model.dt_s;
    let (mut worst, mut acted): (f64, f64) = (0.0, 0.0);
    for _ in 0..2000 {
        sim.segments(k, false);
        sim.acc.iter_mut().for_each(|a| *a = DVec2::ZERO);
        sim.acc[0] = sim.pull[0];
        for i in 1..k {
            sim.acc[i] = sim.pull[i] - sim.pull[i - 1];
        }
        sim.acc[k] = -sim.pull[k - 1];
        let before: Vec<DVec2> = sim.acc[..=k].to_vec();
        sim.add_zigzag_damping(k);
        acted += (0..=k)
            .map(|i| (sim.acc[i] - before[i]).length())
            .sum::<f64>();
        for i in 0..=k {
            let a = sim.acc[i] / m;
            sim.state.vel[i] += a * dt;
        }
        for i in 0..=k {
            let v = sim.state.vel[i];
            sim.state.pos[i] += v * dt;
        }
        worst = worst.max((momentum(&sim) - p0).length() / scale);
    }
    // The control did act: the impulses it gave add up to a good part of the momenta.
    assert!(
        acted * dt > 0.1 * scale,
        "the control's impulses summed to {:e}",
        acted * dt
    );
    assert!(worst <= 1e-12, "momentum drifted by {worst:e}");
}

#[test]
fn the_odd_even_mode_of_a_taut_chain_decays_at_the_predicted_rate() {
    // Nodes 1..=k-1 free, the forebody and node k held, every segment at 1 % strain: the
    // highest transverse mode phi_i = sin(kappa i), kappa = (k-1) pi / k, is the string's.
    // The control's force is -(c/4) D^4 v, so that mode's amplitude decays at
    // 2 c S^4 / m, S = sin(kappa / 2) (docs/model/zigzag.md); its own tension law
    // gives it the frequency 2 sqrt(T / (m s)) S.
    // All 30 line nodes out: the control acts on line nodes only.
    let k = 30;
    let mut sim = zigzag_chain(k, |_| DVec2::ZERO);
    let kappa = (k - 1) as f64 * std::f64::consts::PI / k as f64;
    let phi: Vec<f64> = (0..=k).map(|i| (kappa * i as f64).sin()).collect();
    let s0 = sim.model.line_segment_ft();
    let amplitude = 1e-5 * s0;
    for (p, f) in sim.state.pos[1..k].iter_mut().zip(&phi[1..k]) {
        p.y = amplitude * f;
    }
    // Each line node carries one segment's material.
    let m = sim.model.line.lambda_slug_ft * s0;
    sim.segments(k, false);
    let c = zigzag_c(&sim);
    let big_s = (kappa / 2.0).sin();
    let tension = sim.tension[2];
    let omega = 2.0 * (tension / (m * 1.01 * s0)).sqrt() * big_s;
    let rate = 2.0 * c * big_s.powi(4) / m;
    let dt = 0.002 / omega;
    let project = |sim: &Simulation| {
        let (mut q, mut qd) = (0.0, 0.0);
        let norm: f64 = phi[1..k].iter().map(|p| p * p).sum();
        for ((p, v), f) in sim.state.pos[1..k]
            .iter()
            .zip(&sim.state.vel[1..k])
            .zip(&phi[1..k])
        {
            q += p.y * f;
            qd += v.y * f;
        }
        (q / norm, qd / norm)
    };
    let omega_d = (omega * omega - rate * rate).sqrt();
    let envelope = |(q, qd): (f64, f64)| (q * q + ((qd + rate * q) / omega_d).powi(2)).sqrt();
    let start = envelope(project(&sim));
    // One period: the mode falls by about e^-3.6, while what the ends pass to the slower
    // modes stays far below it.
    let steps = (std::f64::consts::TAU / omega_d / dt) as usize;
    for _ in 0..steps {
        sim.segments(k, false);
        sim.acc.iter_mut().for_each(|a| *a = DVec2::ZERO);
        for i in 1..k {
            sim.acc[i] = sim.pull[i] - sim.pull[i - 1];
        }
        sim.add_zigzag_damping(k);
        for i in 1..k {
            let a = sim.acc[i] / m;
            sim.state.vel[i] += a * dt;
        }
        for i in 1..k {
            let v = sim.state.vel[i];
            sim.state.pos[i] += v * dt;
        }
    }
    let end = envelope(project(&sim));
    let measured = (start / end).ln() / (steps as f64 * dt);
    assert!(
        (measured / rate - 1.0).abs() < 0.05,
        "measured decay {measured:.3} /s against {rate:.3} /s"
    );
}

/// F-111 under `options`, stepped until 40 nodes are out.
fn forty_out(options: &[(&str, &str)]) -> Simulation {
    let case = crate::case::with_overrides(
        &crate::case::builtin("f111").unwrap(),
        options.iter().copied(),
    )
    .unwrap();
    let mut sim = Simulation::new(&case).unwrap();
    while sim.state.deployed < 40 {
        sim.step().unwrap();
    }
    sim
}

#[test]
fn every_term_applies_in_its_example_and_the_step_takes_a_path_that_computes_it() {
    use crate::sim::terms::{PATHS, TERMS};
    for t in TERMS {
        // Every term has the plain path, and a path listed brings every plainer one.
        assert!(t.paths.contains(&Path::Plain), "{}", t.name);
        for (i, p) in PATHS.iter().enumerate() {
            if t.paths.contains(p) {
                assert!(PATHS[..i].iter().all(|q| t.paths.contains(q)), "{}", t.name);
            }
        }
        let case = crate::case::with_overrides(
            &crate::case::builtin("f111").unwrap(),
            t.example.iter().copied(),
        )
        .unwrap();
        let sim = Simulation::new(&case).unwrap();
        assert!((t.applies)(&sim.model), "{}: {:?}", t.name, t.example);
        assert!(t.paths.contains(&sim.path), "{}: {:?}", t.name, sim.path);
        // A term only the plain path computes sends its case down the plain path.
        if t.paths == [Path::Plain] {
            assert_eq!(sim.path, Path::Plain, "{}", t.name);
        }
    }
    // The default case takes the most specialised path the build has.
    let f111 = Simulation::new(&crate::case::builtin("f111").unwrap()).unwrap();
    let best = if cfg!(packed) {
        Path::Packed
    } else {
        Path::Fused
    };
    assert_eq!(f111.path(), best);
}

#[test]
fn every_path_gives_the_plain_paths_bits_under_every_term() {
    // Each term's example on the path the step chose for it, and on the plain path from
    // the same state: the same state after 300 steps, bit for bit.
    for t in crate::sim::terms::TERMS {
        let sim = forty_out(t.example);
        if sim.path == Path::Plain {
            continue;
        }
        let (mut chosen, mut plain) = (sim.clone(), sim);
        plain.path = Path::Plain;
        for _ in 0..300 {
            let a = chosen.step().map(|_| ());
            let b = plain.step().map(|_| ());
            assert_eq!(a, b, "{}", t.name);
        }
        assert_eq!(
            format!("{:?}", chosen.state),
            format!("{:?}", plain.state),
            "{} on {:?}",
            t.name,
            chosen.path
        );
    }
}
