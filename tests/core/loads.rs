//! The loads (docs/model/loads.md), checked against the steps by hand: the envelope is the largest
//! start-of-step tension of each segment before canopy stretch, the snatch loads the largest
//! riser tension in the window after each event (after canopy stretch, in the run-on), the
//! filtered loads the same through the zero-phase filter applied here to the same record,
//! the margins strength over load minus one; and bad load settings are refused by name.

use crate::common;

use common::refused;
use linesail::case::{self, with_overrides, Case};
use linesail::model::Model;
use linesail::signal::ZeroPhaseLowPass;
use linesail::sim::{Peak, Simulation};
use linesail::{run, CaseError};

/// Every step's start-of-step tensions of `c`, by stepping the simulation here: the
/// deployment, then the run-on past canopy stretch; with the steps of line stretch and
/// canopy stretch (0-based).
struct Record {
    tensions: Vec<Vec<f64>>,
    line_stretch: usize,
    canopy_stretch: usize,
}

fn record(c: &Case) -> Record {
    let mut sim = Simulation::new(c).unwrap();
    let model = sim.model().clone();
    let mut r = Record {
        tensions: Vec::new(),
        line_stretch: 0,
        canopy_stretch: 0,
    };
    while !sim.is_finished() {
        let d = sim.step().unwrap();
        r.tensions.push(sim.tensions().to_vec());
        if let Some(d) = d {
            if d.node == model.n_lines {
                r.line_stretch = r.tensions.len() - 1;
            }
            if d.node == model.m {
                r.canopy_stretch = r.tensions.len() - 1;
            }
        }
    }
    assert!(sim.canopy_stretched());
    for _ in 0..model.run_on_steps {
        sim.step_on().unwrap();
        let st = sim.state();
        // The vent rides at the bag's mouth (a point bag's is the bag itself).
        assert_eq!(
            st.pos[model.m],
            st.mouth(&model).0,
            "the vent rides with the bag"
        );
        r.tensions.push(sim.tensions().to_vec());
    }
    r
}

/// The largest of `x[from..to]` as the loads stamp a peak: the library's own `peak_in`
/// (held to hand values by its unit tests), over the record kept here by hand.
fn peak(x: &[f64], from: usize, to: usize, dt: f64) -> Peak {
    linesail::sim::loads::peak_in(x, from, to, dt).expect("a non-empty window")
}

#[test]
fn the_envelope_snatch_loads_and_margins_are_what_the_steps_say() {
    let c = case::builtin("f111").unwrap();
    let model = Model::new(&c).unwrap();
    let r = record(&c);
    let out = run(&c).unwrap();
    let s = &out.summary;
    let loads = &s.loads;
    let dt = model.dt_s;
    // The window: twice the chain's wave transit, 2 (50 ft / c_L + 23 ft / c_C).
    let c_l = model.line.elastic.wave_speed_ft_s;
    let c_c = model.canopy.elastic.wave_speed_ft_s;
    let window = 2.0 * (50.0 / c_l + 23.0 / c_c);
    assert!((loads.snatch_window_s - window).abs() < 1e-15);
    assert!((0.018..0.020).contains(&window), "{window} s");
    let w = (window / dt).ceil() as usize;
    assert_eq!(r.tensions.len(), r.canopy_stretch + 1 + w);
    // The envelope: every segment's largest start-of-step tension to canopy stretch.
    for j in 0..model.m {
        let top = r.tensions[..=r.canopy_stretch]
            .iter()
            .filter_map(|t| t.get(j).copied())
            .fold(0.0, f64::max);
        assert_eq!(loads.raw.envelope_lb[j], top, "segment {j}");
        assert_eq!(s.peak_tension_lb[j], top, "segment {j}");
    }
    // The snatch loads: the largest riser tension in the window after each event.
    let riser: Vec<f64> = r.tensions.iter().map(|t| t[0]).collect();
    let ls = peak(&riser, r.line_stretch + 1, r.line_stretch + 1 + w, dt);
    let cs = peak(&riser, r.canopy_stretch + 1, r.canopy_stretch + 1 + w, dt);
    assert_eq!(loads.raw.line_stretch_snatch, Some(ls));
    assert_eq!(loads.raw.canopy_stretch_snatch, Some(cs));
    assert!(
        ls.t_s > s.line_stretch_s.unwrap() && ls.t_s <= s.line_stretch_s.unwrap() + window + dt
    );
    assert!(cs.t_s > s.canopy_stretch_s.unwrap());
    let before = peak(&riser, 0, r.canopy_stretch + 1, dt);
    assert_eq!(loads.raw.peak_riser, before);
    assert_eq!(
        (s.peak_riser_tension_lb, s.peak_riser_tension_t_s),
        (before.lb, before.t_s)
    );
    // Margins: a line segment's load per line against 4000 lb, a canopy segment's against
    // 144 000 lb; the smallest and where.
    let mut smallest = (f64::MAX, 0);
    for j in 0..model.m {
        let load = loads.raw.envelope_lb[j];
        let per = if j < 30 { load / 48.0 } else { load };
        let strength = if j < 30 { 4000.0 } else { 144_000.0 };
        let want = strength / per - 1.0;
        let Some(got) = loads.raw.margins[j] else {
            // Never loaded: at most a millionth of its strength, and then no margin.
            assert!(
                per <= linesail::sim::UNLOADED_FRACTION * strength,
                "segment {j}"
            );
            continue;
        };
        assert!(
            (got - want).abs() < 1e-12 * want.abs().max(1.0),
            "segment {j}"
        );
        if want < smallest.0 {
            smallest = (want, j);
        }
    }
    let m = loads.raw.smallest_margin.unwrap();
    assert_eq!(m.segment, smallest.1);
    assert!((m.margin - smallest.0).abs() < 1e-12);
    // No filter in the built-in case; the timeline ends at canopy stretch, the run-on is not
    // recorded, and the step count is the deployment's.
    assert!(loads.filtered.is_none() && loads.filter_hz.is_none());
    assert_eq!(
        out.timeline.samples.last().unwrap().t_s,
        s.canopy_stretch_s.unwrap()
    );
    assert_eq!(s.steps as usize, r.canopy_stretch + 1);
    assert!(out
        .timeline
        .samples
        .iter()
        .all(|x| x.riser_tension_filtered_lb.is_none()));
}

#[test]
fn the_filtered_loads_are_the_same_record_through_the_zero_phase_filter() {
    // The paper's release, whose node jerks the filter takes off.
    let c = with_overrides(
        &case::builtin("f111").unwrap(),
        [
            ("loads.filter_hz", "500"),
            ("bag.model", "point"),
            ("bag.payout", "discrete"),
        ],
    )
    .unwrap();
    let model = Model::new(&c).unwrap();
    let dt = model.dt_s;
    let r = record(&c);
    let out = run(&c).unwrap();
    let f = out.summary.loads.filtered.as_ref().unwrap();
    assert_eq!(out.summary.loads.filter_hz, Some(500.0));
    let filter = ZeroPhaseLowPass::new(500.0, 1.0 / dt).unwrap();
    let riser: Vec<f64> = r.tensions.iter().map(|t| t[0]).collect();
    let smooth = filter.apply(&riser);
    let w = model.run_on_steps as usize;
    let close = |a: Peak, b: Peak| (a.lb - b.lb).abs() < 1e-9 * b.lb && a.t_s == b.t_s;
    assert!(close(
        f.peak_riser,
        peak(&smooth, 0, r.canopy_stretch + 1, dt)
    ));
    assert!(close(
        f.line_stretch_snatch.unwrap(),
        peak(&smooth, r.line_stretch + 1, r.line_stretch + 1 + w, dt)
    ));
    assert!(close(
        f.canopy_stretch_snatch.unwrap(),
        peak(&smooth, r.canopy_stretch + 1, r.canopy_stretch + 1 + w, dt)
    ));
    // Filtering takes the node jerks' spikes off: every filtered envelope value is under
    // the raw one, and the riser's peak comes down.
    let raw = &out.summary.loads.raw;
    for j in 0..model.m {
        assert!(
            f.envelope_lb[j] <= raw.envelope_lb[j] * (1.0 + 1e-6),
            "segment {j}"
        );
    }
    assert!(f.peak_riser.lb < raw.peak_riser.lb);
    // A segment's filtered envelope: its record from its first step, filtered (f32 storage).
    let j = 40;
    let first = r.tensions.iter().position(|t| t.len() > j).unwrap();
    let hist: Vec<f64> = r.tensions[first..]
        .iter()
        .map(|t| f64::from(t[j] as f32))
        .collect();
    let y = filter.apply(&hist);
    let top = y[..=r.canopy_stretch - first]
        .iter()
        .copied()
        .fold(0.0, f64::max);
    assert!(
        (f.envelope_lb[j] - top).abs() < 1e-9 * top,
        "{} vs {top}",
        f.envelope_lb[j]
    );
    // Each sample carries the filtered riser tension at its step.
    for x in &out.timeline.samples[1..] {
        let step = (x.t_s / dt).round() as usize;
        assert_eq!(x.riser_tension_filtered_lb, Some(smooth[step - 1]));
    }
}

#[test]
fn bad_load_settings_are_refused_by_name() {
    let f111 = case::builtin("f111").unwrap();
    let invalid = |path: &str, value: &str| match with_overrides(&f111, [(path, value)]) {
        Err(e @ CaseError::Invalid { .. }) => e.to_string(),
        Ok(c) => match Model::new(&c) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{path}={value} was accepted"),
        },
        Err(e) => panic!("{path}={value}: {e}"),
    };
    for (path, value) in [
        ("loads.snatch_window_s", "-0.01"),
        ("loads.snatch_window_s", "0"),
        ("loads.filter_hz", "-5"),
        ("loads.filter_hz", "0"),
    ] {
        let e = invalid(path, value);
        assert!(e.starts_with(&format!("{path}: must be > 0")), "{e}");
    }
    let mut c = f111.clone();
    c.loads.filter_hz = Some(f64::INFINITY);
    let e = linesail::case::validate(&c).unwrap_err().to_string();
    assert!(
        e.starts_with("loads.filter_hz: must be a finite number"),
        "{e}"
    );
    // F-111's step is 2.08e-5 s: 48 kHz, so the cut-off must stay under 24 kHz.
    let e = invalid("loads.filter_hz", "24100");
    assert!(
        e.starts_with("loads.filter_hz: must be above 0 and under half the step rate (24065 Hz"),
        "{e}"
    );
    // And on the command line: exit 2, the field named.
    refused(
        &["run", "f111", "--set", "loads.filter_hz=30000"],
        "loads.filter_hz: must be above 0 and under half the step rate",
    );
    refused(
        &["run", "f111", "--set", "loads.snatch_window_s=-1"],
        "loads.snatch_window_s: must be > 0",
    );
}

/// The largest ratio of a segment's raw peak to the median of the peaks of the three
/// segments on each side (fewer at the chain's ends), and that segment.
fn tallest_peak(envelope: &[f64]) -> (f64, usize) {
    (0..envelope.len())
        .map(|j| {
            let mut near: Vec<f64> = (j.saturating_sub(3)..(j + 4).min(envelope.len()))
                .filter(|&i| i != j)
                .map(|i| envelope[i])
                .collect();
            near.sort_by(f64::total_cmp);
            let n = near.len();
            let median = if n % 2 == 1 {
                near[n / 2]
            } else {
                0.5 * (near[n / 2 - 1] + near[n / 2])
            };
            (envelope[j] / median, j)
        })
        .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn where_the_lines_do_not_sail_no_segment_peaks_far_above_its_neighbours() {
    // A load one segment carries alone is a snap of the payout, not a load of the chain
    // (docs/model/loads.md, "Lone peaks"): on every case that does not sail, no segment's
    // raw peak stands more than 1.5 times above the median of its neighbours'.
    let f111 = case::builtin("f111").unwrap();
    let mut cases = vec![with_overrides(&f111, [("flight.aoa_deg", "0")]).unwrap()];
    cases.extend(case::BUILTIN.iter().map(|b| case::builtin(b.name).unwrap()));
    let mut checked = 0;
    for c in cases {
        let s = run(&c).unwrap().summary;
        // The paper's own release snaps each node out whole (docs/model/payout.md): its
        // cases keep that, and are not held here.
        if s.line_sail || c.bag.payout != case::Payout::Continuous {
            continue;
        }
        checked += 1;
        let (ratio, j) = tallest_peak(&s.loads.raw.envelope_lb);
        assert!(
            ratio <= 1.5,
            "{} at {} deg: segment {j} peaks at {ratio:.2} times its neighbours' median",
            c.name,
            c.flight.aoa_deg
        );
        assert!(s.loads.raw.lone_peaks.is_empty(), "{}", c.name);
        // The smallest margin is then the chain's: positive where the pilot is the
        // paper's (with four times its drag the canopy-stretch snatch exceeds the canopy's
        // strength, raw and filtered alike).
        let m = s.loads.raw.smallest_margin.unwrap();
        if c.pilot.cds_scale == 1.0 && !c.name.contains("x4") {
            assert!(m.margin > 0.0, "{}: {m:?}", c.name);
        }
    }
    // f111 at 0 deg, f111_pilot_x4, mach124 and ground.
    assert_eq!(checked, 4, "cases without sail");
}

#[test]
fn the_tallest_peak_finds_a_lone_spike_against_the_median_of_its_neighbours() {
    let mut e = vec![10.0; 12];
    e[5] = 16.0; // 1.6 times its neighbours
    e[9] = 14.0;
    assert_eq!(tallest_peak(&e), (1.6, 5));
    // At the chain's end, the neighbours it has.
    e[11] = 30.0;
    assert_eq!(tallest_peak(&e), (3.0, 11));
}

#[test]
fn a_segment_still_paying_out_carries_no_tension_on_either_bag() {
    // Under the continuous payout, the segment to the bag carries tension only at full
    // length (held by a tie, or about to release its node): while its paid-out length is
    // short of s0 the line behind it runs free, however far the body bag's mouth has moved
    // back as material left it (docs/model/payout.md).
    // Ties of 1e5 lb hold each node at full length for a while (MODEL.md section 4): the
    // segment is taut then, and only then.
    for bag in ["body", "point"] {
        for (aoa, ties) in [("0", "150"), ("20", "150"), ("20", "1e5")] {
            let c = with_overrides(
                &case::builtin("f111").unwrap(),
                [
                    ("bag.model", bag),
                    ("flight.aoa_deg", aoa),
                    ("ties.strength_lb", ties),
                ],
            )
            .unwrap();
            let mut sim = Simulation::new(&c).unwrap();
            let m = sim.model().m;
            let (mut short, mut full_and_taut) = (0, 0);
            while !sim.is_finished() {
                sim.step().unwrap();
                let k = sim.state().deployed;
                if k >= m {
                    break;
                }
                let s0 = sim.model().constants(k).elastic.s0_ft;
                let t = sim.tensions()[k];
                if sim.state().paid_ft < s0 {
                    short += 1;
                    assert_eq!(t, 0.0, "{bag} bag, {aoa} deg, segment {k} paying out");
                } else if t > 0.0 {
                    full_and_taut += 1;
                }
            }
            assert!(short > 1000, "{bag} {aoa}: {short} steps paying out");
            if ties == "1e5" {
                assert!(full_and_taut > 100, "{bag}: {full_and_taut} steps held");
            }
        }
    }
}

#[test]
fn the_sailing_f111s_smallest_raw_margin_is_marked_a_lone_peak_and_the_filtered_one_is_not() {
    // Near the riser, segments 5 to 7 of the sailing F-111 each snap for a step or two to
    // about 2.5 times what their neighbours carry (docs/model/loads.md, "Lone peaks"): the
    // library says so, with the same median as `tallest_peak` above.
    let c = with_overrides(
        &case::builtin("f111").unwrap(),
        [("loads.filter_hz", "200")],
    )
    .unwrap();
    let s = run(&c).unwrap().summary;
    let raw = &s.loads.raw;
    let (ratio, j) = tallest_peak(&raw.envelope_lb);
    assert!(ratio > 1.5 && raw.lone_peaks.contains(&j), "{ratio} at {j}");
    let m = raw.smallest_margin.unwrap();
    assert!(m.lone_peak && (5..=7).contains(&m.segment), "{m:?}");
    assert!(m
        .describe(30)
        .ends_with("a lone peak: one segment's, size to the filtered margin"));
    let filtered = s.loads.filtered.as_ref().unwrap();
    assert!(filtered.lone_peaks.is_empty(), "{:?}", filtered.lone_peaks);
    let f = filtered.smallest_margin.unwrap();
    assert!(!f.lone_peak && f.margin > 0.4, "{f:?} against {m:?}");
}

#[test]
fn the_zigzag_control_takes_the_sailing_f111s_riser_peaks_away() {
    // The riser peaks are the chain's odd-even mode (docs/model/loads.md, "Their cause"):
    // with the mode damped, no segment within 15 ft of the forebody peaks alone, at the
    // paper's nodes and at twice them, and the smallest raw margin is the canopy's, with
    // its neighbours; without the control the same runs have them.
    for nodes in [("30", "20"), ("60", "40")] {
        let near = |zigzag: &str| {
            let c = with_overrides(
                &case::builtin("f111").unwrap(),
                [
                    ("lines.nodes", nodes.0),
                    ("canopy.nodes", nodes.1),
                    ("lines.zigzag_damping", zigzag),
                ],
            )
            .unwrap();
            let s = run(&c).unwrap().summary;
            let within: Vec<usize> = s
                .loads
                .raw
                .lone_peaks
                .iter()
                .copied()
                .filter(|&j| (j as f64 + 0.5) * s.line_segment_ft <= 15.0)
                .collect();
            (within, s.loads.raw.smallest_margin.unwrap())
        };
        let (off, _) = near("0");
        assert!(
            off.iter().any(|j| (5..=7).contains(j)),
            "{nodes:?}: {off:?}"
        );
        let (on, m) = near("0.3");
        assert!(on.is_empty(), "{nodes:?}: {on:?}");
        assert!(!m.lone_peak && m.margin > 0.5, "{nodes:?}: {m:?}");
    }
}
