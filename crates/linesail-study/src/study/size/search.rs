//! The search along the design input: the verdicts at one envelope point, cached by
//! lattice position, from the bracket to the bisection, the rounding probe's confirmation
//! and the look below (docs/guide/sizing.md, rules 3 to 8), and a line of points each
//! seeded by the one before.

use super::{clopper_pearson_upper, Requirement, SizeSpec};
use crate::case::Case;
use crate::study::montecarlo::sample_case;
use crate::study::rounding::probe_cases;
use crate::study::{spread, Item};
use serde::{Deserialize, Serialize};

/// The verdict at one candidate value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The design input's value.
    pub value: f64,
    /// Every requirement held.
    pub holds: bool,
    /// The requirements that failed, as written.
    pub failing: Vec<String>,
    /// Runs this verdict took.
    pub runs: usize,
    /// What decided it: `run` (one run), `probe` (the run and the rounding probe's
    /// reruns) or `spread` (the draws).
    pub by: String,
    /// With dispersions or the probe: per requirement, the failures among the runs.
    pub failures: Vec<usize>,
    /// With dispersions: per requirement, the upper bound on its probability of failing.
    pub bounds: Vec<f64>,
}

/// One envelope point's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointAnswer {
    /// The envelope's values, one per `--over` axis.
    pub at: Vec<f64>,
    /// The limiting value of the design input: the best lattice value that meets every
    /// requirement. `None`: none does (infeasible here).
    pub value: Option<f64>,
    /// Its search position (0: the better end).
    pub position: Option<usize>,
    /// The requirements that fail one lattice step past the answer (towards the better
    /// end): what binds here. Empty where the better end itself meets every requirement;
    /// with no answer, those failing at the worse end.
    pub binding: Vec<String>,
    /// The failing and the holding value either side of the answer.
    pub bracket: Option<[f64; 2]>,
    /// Whether the runs along the design input were monotone: no value met every
    /// requirement while a worse one failed, and the rounding probe confirmed the first
    /// bracket.
    pub monotone: bool,
    /// What was not monotone, and where.
    pub notes: Vec<String>,
    /// Runs spent on this point.
    pub runs: usize,
    /// Every verdict made, in the order made.
    pub evaluations: Vec<Evaluation>,
}

/// Runs a batch of cases: one item per case, in order; `None` stops the search (cancelled).
pub type Runner<'a> = dyn Fn(&[Case]) -> Option<Vec<Item>> + Sync + 'a;

/// The cached verdicts of one point, and the runs they took.
struct PointSearch<'a> {
    spec: &'a SizeSpec,
    case: &'a Case,
    point: usize,
    run: &'a Runner<'a>,
    /// Single-run verdicts by position.
    plain: std::collections::BTreeMap<usize, bool>,
    /// Probe-confirmed verdicts by position.
    confirmed: std::collections::BTreeMap<usize, bool>,
    evaluations: Vec<Evaluation>,
    notes: Vec<String>,
    runs: usize,
}

impl PointSearch<'_> {
    /// The verdict at `t`: one run, or the spread's draws.
    fn holds(&mut self, t: usize) -> Option<bool> {
        if let Some(&h) = self.plain.get(&t) {
            return Some(h);
        }
        let value = self.spec.design.value_at(t);
        let reqs = &self.spec.require;
        let ev = match (
            self.spec.case_at(self.case, self.point, t),
            &self.spec.dispersion,
        ) {
            (Err(e), _) => Evaluation {
                value,
                holds: false,
                failing: vec![format!("the case cannot be built: {e}")],
                runs: 0,
                by: "run".into(),
                failures: vec![],
                bounds: vec![],
            },
            (Ok(c), None) => {
                let item = (self.run)(std::slice::from_ref(&c))?.remove(0);
                let failing: Vec<String> = reqs
                    .iter()
                    .filter(|r| !r.holds(&item))
                    .map(Requirement::text)
                    .collect();
                Evaluation {
                    value,
                    holds: failing.is_empty(),
                    failing,
                    runs: 1,
                    by: "run".into(),
                    failures: vec![],
                    bounds: vec![],
                }
            }
            (Ok(c), Some(d)) => {
                let items = match spread::resolve_all(&d.spread, &c) {
                    Err(e) => vec![Item::failed(e); d.n],
                    Ok(inputs) => {
                        let mut cases = Vec::with_capacity(d.n);
                        let mut slots = Vec::with_capacity(d.n);
                        for i in 0..d.n {
                            match sample_case(&c, &inputs, d.seed, i) {
                                Ok((_, s)) => {
                                    slots.push(None);
                                    cases.push(s);
                                }
                                Err((_, e)) => slots.push(Some(Item::failed(e))),
                            }
                        }
                        let mut ran = (self.run)(&cases)?.into_iter();
                        slots
                            .into_iter()
                            .map(|s| s.unwrap_or_else(|| ran.next().expect("one item per case")))
                            .collect()
                    }
                };
                let failures: Vec<usize> = reqs
                    .iter()
                    .map(|r| items.iter().filter(|it| !r.holds(it)).count())
                    .collect();
                let bounds: Vec<f64> = failures
                    .iter()
                    .map(|&k| clopper_pearson_upper(k, d.n, d.confidence))
                    .collect();
                let failing: Vec<String> = reqs
                    .iter()
                    .zip(&bounds)
                    .filter(|(_, &b)| b >= d.p)
                    .map(|(r, _)| r.text())
                    .collect();
                Evaluation {
                    value,
                    holds: failing.is_empty(),
                    failing,
                    runs: d.n,
                    by: "spread".into(),
                    failures,
                    bounds,
                }
            }
        };
        self.runs += ev.runs;
        let h = ev.holds;
        self.evaluations.push(ev);
        self.plain.insert(t, h);
        Some(h)
    }

    /// The verdict at `t` confirmed by the rounding probe: the run and every rerun hold.
    /// With dispersions, or no probe, the plain verdict.
    fn holds_confirmed(&mut self, t: usize) -> Option<bool> {
        if self.spec.dispersion.is_some() || self.spec.probes == 0 {
            return self.holds(t);
        }
        if let Some(&h) = self.confirmed.get(&t) {
            return Some(h);
        }
        if !self.holds(t)? {
            self.confirmed.insert(t, false);
            return Some(false);
        }
        let value = self.spec.design.value_at(t);
        let reqs = &self.spec.require;
        let cases = self
            .spec
            .case_at(self.case, self.point, t)
            .and_then(|c| probe_cases(&c, self.spec.probes));
        let items = match cases {
            Ok(cases) => (self.run)(&cases)?,
            Err(e) => vec![Item::failed(e); self.spec.probes],
        };
        let failures: Vec<usize> = reqs
            .iter()
            .map(|r| items.iter().filter(|it| !r.holds(it)).count())
            .collect();
        let failing: Vec<String> = reqs
            .iter()
            .zip(&failures)
            .filter(|(_, &k)| k > 0)
            .map(|(r, _)| r.text())
            .collect();
        let holds = failing.is_empty();
        if !holds {
            self.notes.push(format!(
                "at {value}: the run meets every requirement but {} of the rounding probe's {} \
                 reruns fail {}: a branch point; the answer moved to the first value the probe \
                 confirms",
                failures.iter().max().copied().unwrap_or(0),
                self.spec.probes,
                failing.join(", ")
            ));
        }
        self.runs += items.len();
        self.evaluations.push(Evaluation {
            value,
            holds,
            failing,
            runs: items.len(),
            by: "probe".into(),
            failures,
            bounds: vec![],
        });
        self.confirmed.insert(t, holds);
        Some(holds)
    }
}

/// Bracketing and bisection for the smallest position `t` in `lo + 1 ..= hi` at which
/// `holds` is true, given that it fails at `lo` (`None`: no failure known below) and
/// holds at `hi`.
fn bisect<'a>(
    s: &mut PointSearch<'a>,
    mut lo: Option<usize>,
    mut hi: usize,
    holds: fn(&mut PointSearch<'a>, usize) -> Option<bool>,
) -> Option<(Option<usize>, usize)> {
    loop {
        let mid = match lo {
            None if hi == 0 => return Some((None, 0)),
            // Nothing known to fail: the better end is tried first.
            None => 0,
            Some(l) if hi - l <= 1 => return Some((lo, hi)),
            Some(l) => l + (hi - l) / 2,
        };
        if holds(s, mid)? {
            hi = mid;
        } else {
            lo = Some(mid);
        }
    }
}

/// From a failing position `lo`, steps of 1, 2, 4, ... towards the worse end (each from
/// the last one tried) until `holds`: the bracket `(lo, hi)` of the last failing and the
/// first holding position, or `None` where even the worse end fails. The outer `None`:
/// the runner stopped.
fn step_up<'a>(
    s: &mut PointSearch<'a>,
    mut lo: usize,
    holds: fn(&mut PointSearch<'a>, usize) -> Option<bool>,
) -> Option<Option<(usize, usize)>> {
    let m = s.spec.design.steps;
    let mut step = 1;
    loop {
        if lo == m {
            return Some(None);
        }
        let c = (lo + step).min(m);
        if holds(s, c)? {
            return Some(Some((lo, c)));
        }
        lo = c;
        step *= 2;
    }
}

/// The answer at point `p`, starting from `seed` (the previous point's position on its
/// line; `None` for a line's first point). `None`: the runner stopped.
pub fn search_point(
    spec: &SizeSpec,
    case: &Case,
    p: usize,
    seed: Option<usize>,
    run: &Runner,
) -> Option<PointAnswer> {
    let m = spec.design.steps;
    let mut s = PointSearch {
        spec,
        case,
        point: p,
        run,
        plain: Default::default(),
        confirmed: Default::default(),
        evaluations: Vec::new(),
        notes: Vec::new(),
        runs: 0,
    };
    let bracket = first_bracket(&mut s, seed)?;
    let found = settle(&mut s, bracket)?;
    // The fourth stage, a look below the answer, at 2, 4, 8, ... steps towards the better end, until one
    // meets every requirement: bisection alone never sees a window that holds below the
    // boundary it found.
    if let Some((_, hi)) = found {
        let mut k = 1;
        while let Some(c) = hi.checked_sub(1 << k) {
            if s.holds(c)? {
                break;
            }
            k += 1;
        }
    }
    let monotone = monotone(&mut s);
    let (value, position, binding, bracket) = match found {
        Some((lo, hi)) => (
            Some(spec.design.value_at(hi)),
            Some(hi),
            lo.map_or(Vec::new(), |l| failing_at(&s, l)),
            lo.map(|l| [spec.design.value_at(l), spec.design.value_at(hi)]),
        ),
        None => (None, None, failing_at(&s, m), None),
    };
    Some(PointAnswer {
        at: spec.at(p),
        value,
        position,
        binding,
        bracket,
        monotone,
        notes: s.notes,
        runs: s.runs,
        evaluations: s.evaluations,
    })
}

/// The search's first stage, a bracket: from the seed by doubling steps, or the two ends
/// of the range (`None` inside: even the worse end fails). The outer `None`: the runner
/// stopped.
fn first_bracket(
    s: &mut PointSearch<'_>,
    seed: Option<usize>,
) -> Option<Option<(Option<usize>, usize)>> {
    let m = s.spec.design.steps;
    Some(match seed {
        None => {
            if s.holds(m)? {
                Some((None, m))
            } else {
                None
            }
        }
        Some(t0) => {
            if s.holds(t0)? {
                // Down from the seed: t0 - 1, t0 - 2, t0 - 4, ... until one fails.
                let (mut hi, mut step) = (t0, 1);
                let mut lo = None;
                while hi > 0 {
                    let c = hi.saturating_sub(step);
                    if s.holds(c)? {
                        hi = c;
                        step *= 2;
                    } else {
                        lo = Some(c);
                        break;
                    }
                }
                Some((lo, hi))
            } else {
                step_up(s, t0, PointSearch::holds)?.map(|(lo, hi)| (Some(lo), hi))
            }
        }
    })
}

/// The search's second and third stages: bisection of the bracket to adjacent positions,
/// then the probe's confirmation of the holding side, searching on with confirmed verdicts
/// if it fails. The outer `None`: the runner stopped.
fn settle(
    s: &mut PointSearch<'_>,
    bracket: Option<(Option<usize>, usize)>,
) -> Option<Option<(Option<usize>, usize)>> {
    Some(match bracket {
        None => None,
        Some((lo, hi)) => {
            let (lo, hi) = bisect(s, lo, hi, PointSearch::holds)?;
            if s.holds_confirmed(hi)? {
                Some((lo, hi))
            } else {
                match step_up(s, hi, PointSearch::holds_confirmed)? {
                    None => None,
                    Some((lo, hi)) => Some(bisect(s, Some(lo), hi, PointSearch::holds_confirmed)?),
                }
            }
        }
    })
}

/// Whether the verdicts are monotone: no value met every requirement while a worse one
/// failed (which it notes), and no note came before.
fn monotone(s: &mut PointSearch<'_>) -> bool {
    let mut by_t: Vec<(usize, bool)> = s.plain.iter().map(|(&t, &h)| (t, h)).collect();
    by_t.sort_unstable();
    let mut monotone = s.notes.is_empty();
    if let Some(&(good, _)) = by_t.iter().find(|(_, h)| *h) {
        if let Some(&(bad, _)) = by_t.iter().rev().find(|(t, h)| !*h && *t > good) {
            monotone = false;
            s.notes.push(format!(
                "not monotone: {} meets every requirement but {} fails",
                s.spec.design.value_at(good),
                s.spec.design.value_at(bad)
            ));
        }
    }
    monotone
}

/// The requirements that failed at position `t`, each once, in the order first seen.
fn failing_at(s: &PointSearch, t: usize) -> Vec<String> {
    let v = s.spec.design.value_at(t);
    let mut out: Vec<String> = Vec::new();
    for e in s.evaluations.iter().filter(|e| e.value == v && !e.holds) {
        for f in &e.failing {
            if !out.contains(f) {
                out.push(f.clone());
            }
        }
    }
    out
}

/// The answers along line `l`, each point seeded by the one before. `None`: stopped.
pub fn search_line(
    spec: &SizeSpec,
    case: &Case,
    l: usize,
    run: &Runner,
    mut done: impl FnMut(),
) -> Option<Vec<(usize, PointAnswer)>> {
    let n = spec.line_len();
    let mut seed = None;
    let mut out = Vec::with_capacity(n);
    for p in l * n..(l + 1) * n {
        let a = search_point(spec, case, p, seed, run)?;
        // An infeasible point leaves the next to start afresh.
        seed = a.position;
        out.push((p, a));
        done();
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::super::{Better, Design, Sizing};
    use super::*;
    use crate::study::{Axis, FIGURES};

    /// An item that sails below `boundary(aoa)` in pilot factor, with a canopy-stretch
    /// snatch of 1000 lb per unit of pilot factor.
    fn synthetic(c: &Case, boundary: impl Fn(f64) -> f64) -> Item {
        let k = c.pilot.cds_scale;
        let mut figures = vec![None; FIGURES.len()];
        let i = FIGURES
            .iter()
            .position(|f| f.key == "canopy_stretch_snatch_lb")
            .unwrap();
        figures[i] = Some(1000.0 * k);
        Item {
            line_sail: k < boundary(c.flight.aoa_deg),
            threshold_ft: 1.0,
            figures,
            error: None,
        }
    }

    fn spec(require: &[&str], over_n: usize, better: Better) -> SizeSpec {
        SizeSpec {
            design: Design {
                path: "pilot.cds_scale".into(),
                lo: 0.0,
                hi: 8.0,
                better,
                steps: 64,
            },
            over: vec![Axis {
                path: "flight.aoa_deg".into(),
                lo: 0.0,
                hi: 30.0,
                n: over_n,
            }],
            require: require
                .iter()
                .map(|r| Requirement::parse(r).unwrap())
                .collect(),
            dispersion: None,
            probes: 0,
        }
    }

    fn size(spec: &SizeSpec, item: impl Fn(&Case) -> Item + Sync) -> Sizing {
        let case = crate::case::builtin("f111").unwrap();
        let run = |cs: &[Case]| Some(cs.iter().map(&item).collect());
        let points = (0..spec.lines())
            .flat_map(|l| search_line(spec, &case, l, &run, || ()).unwrap())
            .map(|(_, a)| a)
            .collect();
        Sizing {
            spec: spec.clone(),
            points,
        }
    }

    #[test]
    fn the_search_finds_the_first_lattice_value_past_a_monotone_boundary() {
        // Boundary 0.1 x aoa + 0.3: at 0, 5, ..., 30 deg, 0.3 to 3.3.
        let s = spec(&["no_sail"], 7, Better::Smallest);
        let b = |a: f64| 0.1 * a + 0.3;
        let sized = size(&s, |c| synthetic(c, b));
        for p in &sized.points {
            let want = (b(p.at[0]) / 0.125).ceil() * 0.125;
            assert_eq!(p.value, Some(want), "{p:?}");
            assert!(p.monotone && p.notes.is_empty());
            assert_eq!(p.binding, vec!["no_sail".to_string()]);
            let [f, h] = p.bracket.unwrap();
            assert_eq!(h - f, 0.125);
        }
        let a = sized.answer().unwrap();
        assert_eq!((a.value, a.point, a.at.clone()), (3.375, 6, vec![30.0]));
        // A cold start takes 2 + log2(64) runs at most and the look below log2(64) more;
        // the seeded points fewer, and all of them far fewer than the 7 x 65 of the map.
        assert!(sized.points[0].runs <= 14, "{}", sized.points[0].runs);
        assert!(sized.runs() < s.map_runs() / 4, "{} runs", sized.runs());
    }

    #[test]
    fn the_largest_searches_from_the_top_and_a_figure_limit_binds() {
        // Smallest pilot for a snatch under 2500 lb: larger is better? No: the snatch grows
        // with the pilot, so the largest pilot that keeps it under 2500 lb is 2.5.
        let s = spec(&["canopy_stretch_snatch_lb<=2500"], 2, Better::Largest);
        let sized = size(&s, |c| synthetic(c, |_| 0.0));
        for p in &sized.points {
            assert_eq!(p.value, Some(2.5));
            assert_eq!(
                p.binding,
                vec!["canopy_stretch_snatch_lb<=2500".to_string()]
            );
        }
        // Sailing below 1 + aoa / 3: at 30 deg even 8 sails, and the worse end says why.
        let s = spec(
            &["no_sail", "canopy_stretch_snatch_lb<=9000"],
            2,
            Better::Smallest,
        );
        let sized = size(&s, |c| synthetic(c, |a| 1.0 + a / 3.0));
        assert_eq!(sized.points[0].value, Some(1.0));
        assert_eq!(sized.points[1].value, None);
        assert_eq!(sized.infeasible(), vec![1]);
        assert!(sized.answer().is_none());
        assert_eq!(sized.points[1].binding, vec!["no_sail".to_string()]);
    }

    #[test]
    fn a_point_that_meets_everything_at_the_better_end_is_not_limited() {
        let s = spec(&["no_sail"], 2, Better::Smallest);
        let sized = size(&s, |c| synthetic(c, |_| -1.0));
        for p in &sized.points {
            assert_eq!((p.value, p.bracket), (Some(0.0), None));
            assert!(p.binding.is_empty());
        }
    }

    #[test]
    fn the_probe_moves_an_answer_its_reruns_do_not_confirm_and_a_window_is_said() {
        // The run sails below 2 and in 3.3..3.4; the probe's reruns (the step moved by
        // 1e-12) sail below 3, as at a branch point.
        let mut s = spec(&["no_sail"], 1, Better::Smallest);
        s.probes = 4;
        let sized = size(&s, |c| {
            let k = c.pilot.cds_scale;
            let mut it = synthetic(c, |_| 2.0);
            it.line_sail |= (3.3..3.4).contains(&k) || (c.solver.courant != 0.25 && k < 3.0);
            it
        });
        let p = &sized.points[0];
        // 2 holds alone and fails under the probe; so do 2.125, 2.375 and 2.875; 3.875 is
        // confirmed; bisecting back, 3.375 fails outright (the window), 3.625 and 3.5 are
        // confirmed.
        assert_eq!(p.value, Some(3.5), "{:#?}", p.evaluations);
        assert_eq!(p.bracket, Some([3.375, 3.5]));
        assert!(!p.monotone);
        assert!(
            p.notes[0].starts_with("at 2: the run meets every requirement but 4 of"),
            "{:?}",
            p.notes
        );
        assert!(
            p.notes.last().unwrap() == "not monotone: 2 meets every requirement but 3.375 fails",
            "{:?}",
            p.notes
        );
        assert_eq!(p.runs, p.evaluations.iter().map(|e| e.runs).sum::<usize>());
    }
}
