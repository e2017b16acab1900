//! Case files: the built-in ones load and round-trip; bad input gets an error that names
//! the place and what is allowed.

use linesail::case::{
    self, from_ron, leaf_paths, to_json, to_ron, validate, with_overrides, Case, NodeLoad,
};
use linesail::model::Model;
use linesail::CaseError;

#[test]
fn every_builtin_case_loads_and_round_trips_through_ron() {
    for b in case::BUILTIN {
        let c = case::builtin(b.name).unwrap();
        let again = from_ron(&to_ron(&c), "roundtrip").unwrap();
        assert_eq!(c, again, "{}", b.name);
        let json: serde_json::Value = serde_json::from_str(&to_json(&c)).unwrap();
        assert!(json["flight"]["aoa_deg"].is_number());
    }
}

#[test]
fn the_builtin_cases_keep_the_papers_node_counts() {
    for b in case::BUILTIN {
        let c = case::builtin(b.name).unwrap();
        assert_eq!((c.lines.nodes, c.canopy.nodes), (30, 20), "{}", b.name);
    }
}

#[test]
fn a_minimal_file_takes_every_default() {
    let c = from_ron("(name: \"mini\")", "mini.ron").unwrap();
    assert_eq!(
        c,
        Case {
            name: "mini".into(),
            ..Case::default()
        }
    );
}

#[test]
fn malformed_ron_names_file_line_and_column() {
    let text = "Case(\n    name: \"x\",\n    flight: (mach: 1.2 aoa_deg: 3.0),\n)";
    match from_ron(text, "bad.ron") {
        Err(e @ CaseError::Syntax { line: 3, .. }) => {
            let msg = e.to_string();
            assert!(msg.starts_with("bad.ron:3:"), "{msg}");
        }
        other => panic!("expected a syntax error on line 3, got {other:?}"),
    }
}

#[test]
fn an_unknown_field_is_a_syntax_error_naming_it() {
    let text = "Case(\n  lines: (nodes: 30, colour: 3),\n)";
    let e = from_ron(text, "typo.ron").unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("typo.ron:2:"), "{msg}");
    assert!(msg.contains("colour"), "{msg}");
}

fn invalid(sets: &[(&str, &str)]) -> String {
    let base = case::builtin("f111").unwrap();
    match with_overrides(&base, sets.iter().copied()) {
        Err(e @ CaseError::Invalid { .. }) => e.to_string(),
        other => panic!("{sets:?} should be out of range, got {other:?}"),
    }
}

#[test]
fn out_of_range_values_name_the_field_and_the_range() {
    let m = invalid(&[("forebody.weight_lb", "-5")]);
    assert!(m.starts_with("forebody.weight_lb: must be > 0"), "{m}");
    let m = invalid(&[("lines.nodes", "0")]);
    assert!(
        m.starts_with("lines.nodes: must be an integer from 1"),
        "{m}"
    );
    let m = invalid(&[("canopy.break_strain", "0")]);
    assert!(m.starts_with("canopy.break_strain: must be between"), "{m}");
    let m = invalid(&[("flight.mach", "11")]);
    assert!(m.contains("between 0 and 10"), "{m}");
    let m = invalid(&[("pilot.cds_ft2_vs_mach", "[[0, 9], [1.2, 5], [1.0, 7]]")]);
    assert!(
        m.starts_with("pilot.cds_ft2_vs_mach: x must increase"),
        "{m}"
    );
    let m = invalid(&[("ties.positions_ft", "[10, 60]")]);
    assert!(
        m.starts_with("ties.positions_ft[1]: a tie must lie on the lines"),
        "{m}"
    );
    let m = invalid(&[("solver.integrator", "euler"), ("solver.damping_b0", "0")]);
    assert!(m.contains("never stable"), "{m}");
    let m = invalid(&[("solver.courant", "0.6")]);
    assert!(m.contains("stable up to courant 0.46"), "{m}");
}

#[test]
fn non_finite_numbers_are_refused() {
    let mut c = case::builtin("f111").unwrap();
    c.flight.aoa_deg = f64::NAN;
    let e = validate(&c).unwrap_err().to_string();
    assert!(
        e.starts_with("flight.aoa_deg: must be a finite number"),
        "{e}"
    );
}

#[test]
fn a_fixed_time_step_past_the_stability_limit_is_refused() {
    let c = with_overrides(&case::builtin("f111").unwrap(), [("solver.dt_s", "1e-4")]).unwrap();
    let e = Model::new(&c).unwrap_err().to_string();
    assert!(e.starts_with("solver.dt_s:"), "{e}");
    assert!(e.contains("stable up to courant"), "{e}");
}

#[test]
fn an_unknown_path_suggests_the_nearest_and_lists_its_section() {
    let e = with_overrides(&case::builtin("f111").unwrap(), [("flight.aoa", "3")]).unwrap_err();
    match &e {
        CaseError::UnknownPath { path, valid } => {
            assert_eq!(path, "flight.aoa");
            assert!(valid.iter().any(|v| v == "flight.aoa_deg"));
        }
        other => panic!("{other:?}"),
    }
    let text = e.to_string();
    assert!(text.contains("did you mean `flight.aoa_deg`?"), "{text}");
    assert!(text.contains("\n  flight.mach"), "{text}");
    assert!(!text.contains("pilot.cds_scale"), "{text}");
    // A path in no section: the sections, and no suggestion where none is near.
    let text = with_overrides(&case::builtin("f111").unwrap(), [("zzz.q", "3")])
        .unwrap_err()
        .to_string();
    assert!(
        text.contains("The sections are ") && text.contains("flight"),
        "{text}"
    );
    assert!(text.contains("pilot"), "{text}");
    assert!(!text.contains("did you mean"), "{text}");
}

#[test]
fn a_value_of_the_wrong_type_names_the_path() {
    let e = with_overrides(&case::builtin("f111").unwrap(), [("lines.nodes", "many")])
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("lines.nodes=many:"), "{e}");
}

#[test]
fn the_slider_and_layout_paths_exist_and_set() {
    let paths = leaf_paths();
    for p in case::SLIDER_PATHS.iter().chain(&[
        "lines.nodes",
        "canopy.nodes",
        "flight.gravity",
        "ties.spacing_ft",
    ]) {
        assert!(paths.iter().any(|x| x == p), "{p} missing");
    }
    let c = with_overrides(
        &case::builtin("f111").unwrap(),
        [
            ("flight.aoa_deg", "12.5"),
            ("flight.mach", "0.9"),
            ("ties.strength_lb", "400"),
            ("pilot.cds_scale", "2"),
            ("flight.gravity", "false"),
            ("solver.dt_s", "1e-5"),
            ("aero.crossflow_mach", "freestream"),
        ],
    )
    .unwrap();
    assert_eq!(c.flight.aoa_deg, 12.5);
    assert_eq!(c.flight.mach, 0.9);
    assert_eq!(c.ties.strength_lb, 400.0);
    assert_eq!(c.pilot.cds_scale, 2.0);
    assert!(!c.flight.gravity);
    assert_eq!(c.solver.dt_s, Some(1e-5));
    assert_eq!(c.aero.crossflow_mach, case::CrossflowMach::Freestream);
    let c = with_overrides(&c, [("solver.dt_s", "None")]).unwrap();
    assert_eq!(c.solver.dt_s, None);
}

#[test]
fn an_unknown_builtin_lists_the_known_ones() {
    let e = case::builtin("f112").unwrap_err().to_string();
    assert!(e.contains("f111") && e.contains("ground"), "{e}");
}

#[test]
fn the_implicit_tension_step_takes_any_courant_number() {
    // The implicit step is the point bag's (a body bag is stepped explicitly).
    let f111 = with_overrides(&case::builtin("f111").unwrap(), [("bag.model", "point")]).unwrap();
    assert!(with_overrides(&f111, [("solver.courant", "4")]).is_err());
    let c = with_overrides(
        &f111,
        [
            ("solver.integrator", "implicit_tension"),
            ("solver.courant", "4"),
        ],
    )
    .unwrap();
    assert!(Model::new(&c).is_ok());
}

#[test]
fn an_unknown_node_load_scheme_names_the_place_and_the_schemes() {
    let text = "Case(\n  aero: (\n    node_load: bent,\n  ),\n)";
    let msg = from_ron(text, "scheme.ron").unwrap_err().to_string();
    assert!(msg.starts_with("scheme.ron:3:"), "{msg}");
    for name in ["bent", "paper", "centred", "segment"] {
        assert!(msg.contains(name), "{msg}");
    }
    let e = with_overrides(
        &case::builtin("f111").unwrap(),
        [("aero.node_load", "bent")],
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("aero.node_load=bent:") && e.contains("centred"),
        "{e}"
    );
}

#[test]
fn bending_stiffness_and_the_sail_threshold_are_range_checked() {
    let m = invalid(&[("lines.bending_stiffness_lb_ft2", "-1")]);
    assert!(
        m.starts_with(
            "lines.bending_stiffness_lb_ft2: must be between 0 and 1e9 lb ft^2, got -1 lb ft^2"
        ),
        "{m}"
    );
    let mut c = case::builtin("f111").unwrap();
    c.lines.bending_stiffness_lb_ft2 = f64::INFINITY;
    let e = validate(&c).unwrap_err().to_string();
    assert!(
        e.starts_with("lines.bending_stiffness_lb_ft2: must be a finite number"),
        "{e}"
    );
    let m = invalid(&[("lines.line_sail_threshold_ft", "0")]);
    assert!(
        m.starts_with("lines.line_sail_threshold_ft: must be > 0"),
        "{m}"
    );
}

#[test]
fn bending_stiffness_enters_the_time_step_and_its_stability_check() {
    let f111 = case::builtin("f111").unwrap();
    let plain = Model::new(&f111).unwrap();
    // EI 1e7 lb ft^2: s0^2 / (2 sqrt(EI / lambda)) = 2.1e-5 s, under the lines' wave
    // transit of 8.3e-5 s, so it sets the step.
    let stiff_case = with_overrides(&f111, [("lines.bending_stiffness_lb_ft2", "1e7")]).unwrap();
    let stiff = Model::new(&stiff_case).unwrap();
    let lambda = 48.0 * 0.0064 / 32.174;
    let s0 = 50.0 / 30.0;
    let tau_b = s0 * s0 / (2.0 * (1e7_f64 / lambda).sqrt());
    assert!(
        (stiff.dt_s - 0.25 * tau_b).abs() < 1e-9 * tau_b,
        "{} vs {}",
        stiff.dt_s,
        0.25 * tau_b
    );
    assert!(stiff.dt_s < plain.dt_s);
    // A fixed step fine for the lines alone is refused once the bending mode is faster.
    let fixed = [("solver.dt_s", "2e-5")];
    assert!(Model::new(&with_overrides(&f111, fixed).unwrap()).is_ok());
    let e = Model::new(&with_overrides(&stiff_case, fixed).unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("solver.dt_s:") && e.contains("bending"),
        "{e}"
    );
}

#[test]
fn zigzag_damping_is_a_fraction_whose_limit_adds_to_the_hourglass_damping() {
    let m = invalid(&[("lines.zigzag_damping", "-0.1")]);
    assert!(
        m.starts_with("lines.zigzag_damping: must be between 0 and 1"),
        "{m}"
    );
    let f111 = case::builtin("f111").unwrap();
    let model =
        |sets: &[(&str, &str)]| Model::new(&with_overrides(&f111, sets.iter().copied()).unwrap());
    // Courant 0.6 under explicit Euler: a zigzag damped at 0.8 of critical is stable to
    // 1 / (2 x 0.8) = 0.625; with hourglass damping 0.1 beside it, only to 1 / 1.8 = 0.556.
    let euler = [("solver.integrator", "euler"), ("solver.courant", "0.6")];
    assert!(model(&[euler[0], euler[1], ("lines.zigzag_damping", "0.8")]).is_ok());
    let e = model(&[
        euler[0],
        euler[1],
        ("lines.zigzag_damping", "0.8"),
        ("lines.hourglass_damping", "0.1"),
    ])
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("solver.courant:")
            && e.contains("lines.hourglass_damping = 0.1 and lines.zigzag_damping = 0.8")
            && e.contains("up to courant 0.5556"),
        "{e}"
    );
    let e = model(&[euler[0], euler[1], ("lines.zigzag_damping", "1")])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("lines.zigzag_damping = 1 is explicit and stable up to courant 0.5000"),
        "{e}"
    );
    // Every built-in case has it off.
    for b in case::BUILTIN {
        assert_eq!(
            case::builtin(b.name).unwrap().lines.zigzag_damping,
            0.0,
            "{}",
            b.name
        );
    }
}

#[test]
fn hourglass_damping_is_a_fraction_and_explicit_terms_keep_their_limits() {
    let m = invalid(&[("lines.hourglass_damping", "1.5")]);
    assert!(
        m.starts_with("lines.hourglass_damping: must be between 0 and 1"),
        "{m}"
    );
    // The point bag, which the implicit step below needs.
    let f111 = with_overrides(&case::builtin("f111").unwrap(), [("bag.model", "point")]).unwrap();
    let refused = |sets: &[(&str, &str)]| {
        let c = with_overrides(&f111, sets.iter().copied()).unwrap();
        Model::new(&c).unwrap_err().to_string()
    };
    // Explicit Euler is stable to courant 0.85 at the default B0, but a zigzag damped at
    // its critical rate only to 1 / (2 x 1.0) = 0.5.
    let euler = [("solver.integrator", "euler"), ("solver.courant", "0.6")];
    assert!(Model::new(&with_overrides(&f111, euler).unwrap()).is_ok());
    let e = refused(&[euler[0], euler[1], ("lines.hourglass_damping", "1")]);
    assert!(
        e.starts_with("solver.courant:") && e.contains("lines.hourglass_damping = 1 is explicit"),
        "{e}"
    );
    // The implicit step takes only the tensions implicitly: the hourglass and bending forces
    // keep their explicit limits under it too.
    let implicit = [
        ("solver.integrator", "implicit_tension"),
        ("solver.courant", "16"),
    ];
    assert!(Model::new(&with_overrides(&f111, implicit).unwrap()).is_ok());
    let e = refused(&[implicit[0], implicit[1], ("lines.hourglass_damping", "0.1")]);
    assert!(
        e.contains("lines.hourglass_damping = 0.1 is explicit"),
        "{e}"
    );
    // EI 1e5: the bending time scale s0^2 / (2 sqrt(EI / lambda)) = 4.3e-4 s, under 16 x
    // the lines' transit of 8.3e-5 s.
    let e = refused(&[
        implicit[0],
        implicit[1],
        ("lines.bending_stiffness_lb_ft2", "1e5"),
    ]);
    assert!(
        e.starts_with("solver.courant:") && e.contains("bending mode's time scale"),
        "{e}"
    );
    let fixed = refused(&[
        implicit[0],
        ("solver.dt_s", "1e-3"),
        ("lines.bending_stiffness_lb_ft2", "1e5"),
    ]);
    assert!(fixed.starts_with("solver.dt_s:"), "{fixed}");
}

/// The starting pilot table of MODEL.md section 9 (Mach, CDS ft^2).
const STARTING_PILOT: [(f64, f64); 6] = [
    (0.0, 9.0),
    (0.8, 8.5),
    (1.0, 7.0),
    (1.2, 5.0),
    (1.4, 4.5),
    (2.0, 4.0),
];

/// The F-111 estimates of MODEL.md section 9, as a case: what `f111` and `f111_paper` must
/// be, up to the pilot table, the lumping and the words.
fn model_md_f111(c: &Case) -> Case {
    let mut want = c.clone();
    want.flight.mach = 1.28;
    want.flight.aoa_deg = 20.0;
    want.flight.altitude_ft = 5000.0;
    want.flight.gravity = true;
    want.forebody.weight_lb = 2400.0;
    want.forebody.cds_ft2 = 0.7;
    want.forebody.fixed = false;
    want.forebody.length_ft = 12.0;
    want.forebody.diameter_ft = 1.5;
    want.lines.count = 48;
    want.lines.length_ft = 50.0;
    want.lines.rated_strength_lb = 4000.0;
    want.lines.break_strain = 0.05;
    want.lines.weight_lb_per_ft = 0.0064;
    want.lines.width_ft = 0.0625;
    want.lines.bag_friction_lb = 0.0;
    want.canopy.length_ft = 23.0;
    want.canopy.weight_lb = 200.0;
    want.canopy.total_strength_lb = 144_000.0;
    want.canopy.break_strain = 0.05;
    want.canopy.bundle_width_ft = 0.25;
    want.canopy.bag_friction_lb = 1700.0;
    want.bag.weight_lb = 20.0;
    want.bag.diameter_ft = 1.25;
    want.bag.ejection_speed_ft_s = 50.0;
    want.ties.spacing_ft = 3.333;
    want.ties.strength_lb = 150.0;
    want.ties.positions_ft = None;
    want.pilot.cds_scale = 1.0;
    want
}

#[test]
fn the_builtin_cases_are_model_md_section_9() {
    let keep_defaults = |c: &Case| {
        // The modelling choices MODEL.md leaves to linesail keep linesail's defaults; the
        // lumping is the resolved one except where a case is the paper's.
        let d = Case::default();
        assert_eq!(c.lines.bending_stiffness_lb_ft2, 0.0, "{}", c.name);
        assert_eq!(c.lines.hourglass_damping, 0.0, "{}", c.name);
        assert_eq!(c.lines.line_sail_threshold_ft, None, "{}", c.name);
        assert_eq!(c.solver, d.solver, "{}", c.name);
        assert_eq!(c.aero.crossflow_mach, d.aero.crossflow_mach, "{}", c.name);
        assert_eq!(c.aero.skin_friction, d.aero.skin_friction, "{}", c.name);
        assert_eq!(c.aero.flat_plate_cd, 2.0, "{}", c.name);
        assert_eq!((c.lines.nodes, c.canopy.nodes), (30, 20), "{}", c.name);
    };
    // F-111: the resolved case takes the starting table unfitted; the paper's, the starting
    // table times its fitted factor 0.53 (written out, cds_scale 1).
    for (name, factor, lumping) in [
        ("f111", 1.0, NodeLoad::Centred),
        ("f111_paper", 0.53, NodeLoad::Paper),
    ] {
        let c = case::builtin(name).unwrap();
        keep_defaults(&c);
        assert_eq!(c.aero.node_load, lumping, "{name}");
        assert!((c.aero.chain, c.aero.pilot, c.aero.forebody) == (true, true, true));
        assert_eq!(
            c,
            model_md_f111(&c),
            "{name} differs from MODEL.md section 9"
        );
        assert_eq!(c.pilot.cds_ft2_vs_mach.len(), STARTING_PILOT.len());
        for (&(m, cds), (m0, cds0)) in c.pilot.cds_ft2_vs_mach.iter().zip(STARTING_PILOT) {
            assert_eq!(m, m0, "{name}");
            assert!(
                (cds - factor * cds0).abs() < 1e-9,
                "{name}: {cds} at Mach {m}"
            );
        }
    }
    // Mach 1.24: the F-111 with alpha 0 and a 40-ft main (40 lines, canopy 20 ft, 150 lb,
    // 120000 lb).
    let mach124 = case::builtin("mach124").unwrap();
    keep_defaults(&mach124);
    let mut want = model_md_f111(&case::builtin("f111").unwrap());
    want.name = mach124.name.clone();
    want.notes = mach124.notes.clone();
    want.flight.mach = 1.24;
    want.flight.aoa_deg = 0.0;
    want.lines.count = 40;
    want.canopy.length_ft = 20.0;
    want.canopy.weight_lb = 150.0;
    want.canopy.total_strength_lb = 120_000.0;
    assert_eq!(
        mach124, want,
        "mach124 is the F-111 with only the 40-ft main changed"
    );
    // Ground: 20 lines of 1000 lb at 25 %, 0.004 lb/ft, 1 in, 20 ft; canopy 10 ft, 25 lb,
    // 20000 lb at 25 %; 60 lb bag; ties 150 lb every 3.333 ft; ejected at 190 ft/s; 1700 lb
    // canopy friction; no aerodynamics or gravity, forebody fixed.
    let g = case::builtin("ground").unwrap();
    keep_defaults(&g);
    assert_eq!(
        (g.flight.gravity, g.forebody.fixed),
        (false, true),
        "ground"
    );
    assert_eq!(
        (g.aero.chain, g.aero.pilot, g.aero.forebody),
        (false, false, false)
    );
    assert_eq!(
        (g.lines.count, g.lines.length_ft, g.lines.rated_strength_lb),
        (20, 20.0, 1000.0)
    );
    assert_eq!(
        (g.lines.break_strain, g.lines.weight_lb_per_ft),
        (0.25, 0.004)
    );
    assert!((g.lines.width_ft - 1.0 / 12.0).abs() < 1e-4, "1 in");
    assert_eq!(g.lines.bag_friction_lb, 0.0);
    assert_eq!(
        (
            g.canopy.length_ft,
            g.canopy.weight_lb,
            g.canopy.total_strength_lb
        ),
        (10.0, 25.0, 20_000.0)
    );
    assert_eq!(
        (g.canopy.break_strain, g.canopy.bag_friction_lb),
        (0.25, 1700.0)
    );
    assert_eq!((g.bag.weight_lb, g.bag.ejection_speed_ft_s), (60.0, 190.0));
    assert_eq!((g.ties.spacing_ft, g.ties.strength_lb), (3.333, 150.0));
}

#[test]
fn each_slider_reads_and_writes_the_field_its_path_names() {
    let base = case::builtin("f111").unwrap();
    for (k, sl) in case::SLIDERS.iter().enumerate() {
        assert_eq!(case::SLIDER_PATHS[k], sl.path);
        // A value inside the range and off every default.
        let v = sl.range.0 + (sl.range.1 - sl.range.0) * 0.37;
        let by_path = with_overrides(&base, [(sl.path, v.to_string().as_str())]).unwrap();
        let mut by_setter = base.clone();
        (sl.set)(&mut by_setter, v);
        assert_eq!(
            by_setter, by_path,
            "{}: its setter and its path differ",
            sl.path
        );
        assert_eq!((sl.get)(&by_path), v, "{}: its getter", sl.path);
        assert_ne!(
            (sl.get)(&base),
            v,
            "{}: the test value is the default",
            sl.path
        );
        assert!(sl.range.0 < sl.range.1);
    }
}
