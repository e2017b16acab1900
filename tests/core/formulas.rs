//! Each formula of MODEL.md against values worked out by hand.

use linesail::atmosphere::{at_altitude_ft, geopotential_m, temperature_pressure};
use linesail::case::{Aero, CrossflowMach};
use linesail::model::aero::{group_factor, skin_friction_coefficient, twist_factor, Crossflow};
use linesail::model::tension::{tension, Elastic};
use linesail::units::FT_PER_M;

fn close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} is not within {tol} of {b}");
}

#[test]
fn twist_factor_matches_the_paper() {
    // (2/30) * sum_{i=1..15} cos(pi i / 30)
    close(twist_factor(30), 0.6027, 5e-5);
    // Many lines: the sum tends to the integral, 2/pi.
    close(twist_factor(20_000), 2.0 / std::f64::consts::PI, 1e-4);
    // Two lines: (2/2) cos(pi/2) = 0.
    close(twist_factor(2), 0.0, 1e-15);
}

#[test]
fn group_factor_is_n_plus_one_over_two_n() {
    close(group_factor(30), 31.0 / 60.0, 1e-15);
    close(group_factor(1), 1.0, 1e-15);
    close(group_factor(1_000_000), 0.5, 1e-6);
}

#[test]
fn skin_friction_coefficient_by_hand() {
    // Sea level, s_L = 50 ft: Re = 0.0023769 * 1116.45 * 50 / 3.7373e-7 = 3.550e8,
    // Re^0.2 = 51.29, C_A = 0.37 / 51.29.
    close(
        skin_friction_coefficient(0.37, 0.0023769, 1116.45, 50.0, 3.7373e-7),
        0.0072136,
        1e-6,
    );
    close(
        skin_friction_coefficient(0.074, 0.0023769, 1116.45, 50.0, 3.7373e-7),
        0.0072136 / 5.0,
        2e-7,
    );
}

#[test]
fn crossflow_table_is_scaled_to_the_flat_plate() {
    let cf = Crossflow::new(&Aero::default());
    let scale = 2.0 / 1.2;
    close(cf.coefficient(0.0, 0.0, 0.0), 2.0, 1e-12);
    close(cf.coefficient(0.45, 9.9, 0.0), 1.225 * scale, 1e-12);
    close(cf.coefficient(1.0, 9.9, 0.0), 2.10 * scale, 1e-12);
    close(cf.coefficient(1.3, 9.9, 0.0), 1.725 * scale, 1e-12);
    close(cf.coefficient(7.0, 9.9, 0.0), 1.30 * scale, 1e-12);
    // The freestream reading ignores the crossflow Mach number.
    let free = Crossflow::new(&Aero {
        crossflow_mach: CrossflowMach::Freestream,
        ..Aero::default()
    });
    close(free.coefficient(0.0, 1.0, 0.0), 2.10 * scale, 1e-12);
}

#[test]
fn reynolds_factor_through_the_drag_crisis() {
    let cf = Crossflow::new(&Aero {
        reynolds_factor: true,
        ..Aero::default()
    });
    // Re 2.5e5: c_d 0.6, factor 0.5 at low crossflow Mach.
    close(cf.coefficient(0.1, 0.1, 2.5e5), 2.0 * 0.5, 1e-12);
    // Halfway through the 0.3..0.5 blend the factor is halfway to 1 (table value 1.2 there).
    close(cf.coefficient(0.4, 0.4, 2.5e5), 2.0 * 0.75, 1e-12);
    // Compressible crossflow: no crisis.
    close(cf.coefficient(0.6, 0.6, 2.5e5), 1.32 * 2.0 / 1.2, 1e-12);
    // Log interpolation: halfway in log10 between 1e5 (1.2) and 1.5e5 (1.15).
    let re = 10f64.powf(0.5 * (5.0 + 1.5e5f64.log10()));
    close(cf.coefficient(0.0, 0.0, re), 2.0 * 1.175 / 1.2, 1e-12);
    // Clamped past the ends.
    close(cf.coefficient(0.0, 0.0, 1e3), 2.0 * 1.15 / 1.2, 1e-12);
}

#[test]
fn standard_atmosphere_checks() {
    let sl = at_altitude_ft(0.0);
    close(sl.rho_slug_ft3, 0.0023769, 1e-7);
    close(sl.a_ft_s, 1116.45, 0.01);
    close(sl.temperature_k, 288.15, 1e-9);
    close(sl.mu_slug_ft_s, 3.7373e-7, 1e-10);
    // Geometric 11 019 m is geopotential 11 km: the tropopause.
    close(geopotential_m(11_019.0), 11_000.0, 0.1);
    let trop = at_altitude_ft(11_019.0 * FT_PER_M);
    close(trop.temperature_k, 216.65, 0.01);
    close(trop.pressure_pa, 22_632.0, 2.0);
    // Isothermal above: 20 km geopotential, 5474.9 Pa in the standard's tables.
    let (t, p) = temperature_pressure(20_000.0);
    close(t, 216.65, 1e-9);
    close(p, 5474.9, 1.0);
}

#[test]
fn tension_law_slack_stretched_damped_clamped() {
    let (s0, ean, b) = (2.0, 1000.0, 10.0);
    assert_eq!(tension(1.9, 50.0, s0, ean, b), 0.0, "slack carries nothing");
    assert_eq!(
        tension(2.0, 50.0, s0, ean, b),
        0.0,
        "just taut carries nothing"
    );
    close(tension(2.2, 0.0, s0, ean, b), 100.0, 1e-12); // 10 % strain
    close(tension(2.2, 4.0, s0, ean, b), 120.0, 1e-12); // + B * (4/2)
    assert_eq!(tension(2.2, -30.0, s0, ean, b), 0.0, "never compression");
}

#[test]
fn damping_constant_is_two_b0_m_c() {
    // lambda 0.01 slug/ft, EAN 4e6 lb: c = sqrt(4e8) = 20000 ft/s; m_seg = 0.01 * 2 = 0.02.
    let e = Elastic::new(4.0e6, 0.01, 2.0, 0.5);
    close(e.wave_speed_ft_s, 20_000.0, 1e-9);
    close(e.b_lb_s, 2.0 * 0.5 * 0.02 * 20_000.0, 1e-9);
    close(e.transit_s(), 1e-4, 1e-15);
}

#[test]
fn the_aerodynamic_force_on_one_line_strip_is_assembled_from_its_parts() {
    // F-111 lines at 5000 ft: a strip moving at v along t, its crossflow speed chosen at
    // crossflow Mach 0.8 exactly, where the cylinder table reads 1.55.
    let m = linesail::model::Model::new(&linesail::case::builtin("f111").unwrap()).unwrap();
    let air = at_altitude_ft(5000.0);
    let t = glam::DVec2::new(-3.0, -1.0).normalize();
    let n = t.perp();
    let (vt, vn) = (-400.0, 0.8 * air.a_ft_s);
    let v = vt * t + vn * n;
    let s0 = 50.0 / 30.0;
    // Normal: N K_T K_LG (rho/2) (w s0) C_N |v_n|^2, against v_n; C_N = 1.55 x 2.0 / 1.20.
    let count = 48.0;
    let k_t = twist_factor(48);
    let k_lg = 49.0 / 96.0;
    let c_n = 1.55 * 2.0 / 1.20;
    let normal = count * k_t * k_lg * 0.5 * air.rho_slug_ft3 * (0.0625 * s0) * c_n * vn * vn;
    // Tangential: (rho/2) v_t^2 N (2 w s0) C_A, against v_t; C_A = 0.37 / Re_L^0.2.
    let c_a = 0.37 / (air.rho_slug_ft3 * air.a_ft_s * 50.0 / air.mu_slug_ft_s).powf(0.2);
    let skin = 0.5 * air.rho_slug_ft3 * vt * vt * count * 2.0 * 0.0625 * s0 * c_a;
    let f = m.strip_force(&m.line, v, t, s0);
    close(f.dot(n), -normal, 1e-9 * normal);
    close(f.dot(t), skin, 1e-9 * skin); // v_t < 0: friction pushes along +t
                                        // Half the strip out of the bag: half the force.
    let half = m.strip_force(&m.line, v, t, 0.5 * s0);
    close((half - 0.5 * f).length(), 0.0, 1e-9 * f.length());
    // The canopy strip: count 1, K_T = K_LG = 1, its bundle width 0.25 ft.
    let s0_c = 23.0 / 20.0;
    let fc = m.strip_force(&m.canopy, v, t, s0_c);
    let normal_c = 0.5 * air.rho_slug_ft3 * (0.25 * s0_c) * c_n * vn * vn;
    let skin_c = 0.5 * air.rho_slug_ft3 * vt * vt * 2.0 * 0.25 * s0_c * c_a;
    close(fc.dot(n), -normal_c, 1e-9 * normal_c);
    close(fc.dot(t), skin_c, 1e-9 * skin_c);
}

#[test]
fn the_f111_model_constants_are_the_hand_values() {
    use linesail::case::builtin;
    let m = linesail::model::Model::new(&builtin("f111").unwrap()).unwrap();
    let g0: f64 = 32.174;
    // Lines: 48 x 0.0064 lb/ft, 30 segments of 50/30 ft; EAN = 48 x 4000 / 0.05.
    let lambda_l: f64 = 48.0 * 0.0064 / g0;
    let s0_l = 50.0 / 30.0;
    let ean_l = 48.0 * 4000.0 / 0.05;
    let c_l = (ean_l / lambda_l).sqrt();
    close(m.line.elastic.ean_lb, ean_l, 1e-6);
    close(
        m.line.elastic.b_lb_s,
        2.0 * 0.425 * lambda_l * s0_l * c_l,
        1e-9,
    );
    // Canopy: 200 lb over 23 ft, 20 segments; EAN = 144000 / 0.05.
    let lambda_c: f64 = 200.0 / g0 / 23.0;
    let s0_c = 23.0 / 20.0;
    let ean_c = 144_000.0 / 0.05;
    close(m.canopy.elastic.ean_lb, ean_c, 1e-6);
    let c_c = (ean_c / lambda_c).sqrt();
    close(
        m.canopy.elastic.b_lb_s,
        2.0 * 0.425 * lambda_c * s0_c * c_c,
        1e-9,
    );
    // Node masses: node 1 carries segments 0 and 1, nodes 2..29 one line segment, node 30
    // (the skirt) the first canopy segment, 31..49 canopy segments.
    close(m.node_mass_slug[1], 2.0 * lambda_l * s0_l, 1e-15);
    close(m.node_mass_slug[15], lambda_l * s0_l, 1e-15);
    close(m.node_mass_slug[30], lambda_c * s0_c, 1e-15);
    close(m.node_mass_slug[49], lambda_c * s0_c, 1e-15);
    close(
        m.chain_mass_slug,
        (48.0 * 0.0064 * 50.0 + 200.0) / g0,
        1e-12,
    );
    // dt: courant 0.25 of the fastest transit, the lines' s0 / c = 8.31e-5 s.
    close(m.dt_s, 0.25 * s0_l / c_l, 1e-15);
    close(m.dt_s, 2.078e-5, 0.001e-5);
    // The pilot: MODEL.md's table times the scale, unfitted in the resolved case.
    close(m.pilot_cds_ft2(0.0), 9.0, 1e-12);
    close(m.pilot_cds_ft2(1.1), 6.0, 1e-12);
    let x4 = linesail::model::Model::new(&builtin("f111_pilot_x4").unwrap()).unwrap();
    close(x4.pilot_cds_ft2(1.1), 24.0, 1e-12);
    let paper = linesail::model::Model::new(&builtin("f111_paper").unwrap()).unwrap();
    close(paper.pilot_cds_ft2(1.1), 0.53 * 6.0, 1e-9);
}

#[test]
fn the_pilot_x4_cases_differ_from_theirs_only_in_the_pilot() {
    use linesail::case::builtin;
    for (base, x4) in [
        ("f111", "f111_pilot_x4"),
        ("f111_paper", "f111_pilot_x4_paper"),
    ] {
        let mut a = builtin(base).unwrap();
        let b = builtin(x4).unwrap();
        assert_eq!(b.pilot.cds_scale, 4.0 * a.pilot.cds_scale, "{x4}");
        a.pilot.cds_scale = b.pilot.cds_scale;
        a.name = b.name.clone();
        a.notes = b.notes.clone();
        assert_eq!(a, b, "{x4} differs from {base} in more than the pilot");
    }
}

#[test]
fn the_reynolds_factor_on_a_strip_comes_from_the_crossflow_speed_and_the_bag_diameter() {
    // F-111 lines with the Reynolds factor on: a crossflow speed chosen so that
    // Re_n = rho |v_n| d_bag / mu is 2.5e5 exactly (c_d 0.6, factor 0.5) at crossflow Mach
    // 0.03, below the 0.3..0.5 blend; a large tangential speed must not enter Re_n.
    use linesail::case::{builtin, with_overrides};
    let c = with_overrides(
        &builtin("f111").unwrap(),
        [("aero.reynolds_factor", "true")],
    )
    .unwrap();
    let m = linesail::model::Model::new(&c).unwrap();
    let air = at_altitude_ft(5000.0);
    let vn = 2.5e5 * air.mu_slug_ft_s / (air.rho_slug_ft3 * 1.25);
    assert!(vn / air.a_ft_s < 0.3, "crossflow Mach {}", vn / air.a_ft_s);
    let t = glam::DVec2::new(-1.0, -0.2).normalize();
    let v = -900.0 * t + vn * t.perp();
    let s0 = 50.0 / 30.0;
    // C_N at low Mach: 1.20 x 2.0 / 1.20 = 2.0, times the factor 0.5.
    let normal = 48.0
        * twist_factor(48)
        * (49.0 / 96.0)
        * 0.5
        * air.rho_slug_ft3
        * (0.0625 * s0)
        * (2.0 * 0.5)
        * vn
        * vn;
    let f = m.strip_force(&m.line, v, t, s0);
    close(f.dot(t.perp()), -normal, 1e-9 * normal);
    // Off, the same strip carries twice that.
    let plain = linesail::model::Model::new(&builtin("f111").unwrap()).unwrap();
    let g = plain.strip_force(&plain.line, v, t, s0);
    close(g.dot(t.perp()), -2.0 * normal, 1e-9 * normal);
}
