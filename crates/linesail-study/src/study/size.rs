//! Sizing: the best value of one design input (the smallest pilot factor, the strongest
//! ties, the shortest bridle) that meets every requirement at every point of a flight
//! envelope, found by bracketing and bisection on a fixed lattice rather than by a full
//! grid (docs/guide/sizing.md gives the rules in order).
//!
//! The search knows nothing of threads: it asks a runner for batches of cases and reads
//! their items, so the command line runs a batch on every core and Python the same way,
//! while the answer depends on the spec and the case alone.

use super::montecarlo::sample_case;
use super::rounding::probe_cases;
use super::spread::{self, Spread};
use super::{Axis, Figure, Item};
use crate::case::{real_at, with_overrides, Case};
use serde::{Deserialize, Serialize};

/// Most envelope axes a sizing takes.
pub const MAX_OVER: usize = 3;

/// The lattice's default number of intervals: a tolerance of 1/64 of the design range.
pub const DEFAULT_STEPS: usize = 64;

/// Most lattice intervals (a tolerance of 2^-20 of the range).
pub const MAX_STEPS: usize = 1 << 20;

/// Which end of the design range is better.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Better {
    /// Smaller is better (a pilot parachute, a bridle's length): the answer is the
    /// smallest value that meets every requirement, which are taken to hold above it.
    Smallest,
    /// Larger is better: the answer is the largest value that meets every requirement,
    /// which are taken to hold below it.
    Largest,
}

/// The design input and the lattice its answer lies on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// The field's path, `pilot.cds_scale`.
    pub path: String,
    /// Lower end of the range, in the field's unit.
    pub lo: f64,
    /// Upper end (> `lo`).
    pub hi: f64,
    /// Which end is better.
    pub better: Better,
    /// Lattice intervals: a power of two from 2 to [`MAX_STEPS`]. The answer is one of the
    /// `steps + 1` values `lo + (hi - lo) j / steps`, computed as a map's axis computes its
    /// values, so a map with `steps + 1` values on this range runs the same cases.
    pub steps: usize,
}

impl Design {
    /// The lattice as a map axis: the same values.
    pub fn axis(&self) -> Axis {
        Axis {
            path: self.path.clone(),
            lo: self.lo,
            hi: self.hi,
            n: self.steps + 1,
        }
    }

    /// The lattice's spacing: the tolerance of the answer, in the field's unit.
    pub fn tolerance(&self) -> f64 {
        (self.hi - self.lo) / self.steps as f64
    }

    /// The lattice value at search position `t` (0: the better end, `steps`: the worse).
    pub fn value_at(&self, t: usize) -> f64 {
        let j = match self.better {
            Better::Smallest => t,
            Better::Largest => self.steps - t,
        };
        self.axis().value(j)
    }

    /// The fewest power-of-two intervals whose spacing is no more than `tolerance`.
    pub fn steps_for(lo: f64, hi: f64, tolerance: f64) -> Result<usize, String> {
        if !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(format!("--tol must be a number above 0, got {tolerance}"));
        }
        let want = ((hi - lo) / tolerance).ceil().max(2.0);
        if want > MAX_STEPS as f64 {
            return Err(format!(
                "--tol {tolerance} asks for more than {MAX_STEPS} lattice steps over {lo}..{hi}; \
                 the smallest tolerance is {}",
                (hi - lo) / MAX_STEPS as f64
            ));
        }
        Ok((want as usize).next_power_of_two())
    }

    /// Parses `PATH=LO:HI` and checks it against `case` as a map's axis is checked.
    pub fn parse(spec: &str, better: Better, steps: usize, case: &Case) -> Result<Design, String> {
        let (path, range) = spec
            .split_once('=')
            .ok_or_else(|| format!("`{spec}` is not PATH=LO:HI"))?;
        let Some((lo, hi)) = range.split_once(':') else {
            return Err(format!("`{range}` is not LO:HI"));
        };
        let lo: f64 = lo.trim().parse().map_err(|_| format!("bad LO `{lo}`"))?;
        let hi: f64 = hi.trim().parse().map_err(|_| format!("bad HI `{hi}`"))?;
        let d = Design {
            path: path.trim().to_string(),
            lo,
            hi,
            better,
            steps,
        };
        d.check(case)?;
        Ok(d)
    }

    /// Checks the design against `case`: a real-valued field, a valid case at both ends, and
    /// a power-of-two lattice.
    pub fn check(&self, case: &Case) -> Result<(), String> {
        if !(2..=MAX_STEPS).contains(&self.steps) || !self.steps.is_power_of_two() {
            return Err(format!(
                "the lattice must have a power of two from 2 to {MAX_STEPS} steps, got {}",
                self.steps
            ));
        }
        // The field and both ends as a map's axis checks them; the count is the lattice's.
        Axis {
            n: 2,
            ..self.axis()
        }
        .check(case)
    }
}

/// A comparison of a requirement on a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Compare {
    /// `<=`
    #[serde(rename = "<=")]
    AtMost,
    /// `<`
    #[serde(rename = "<")]
    Below,
    /// `>=`
    #[serde(rename = ">=")]
    AtLeast,
    /// `>`
    #[serde(rename = ">")]
    Above,
}

impl Compare {
    fn text(self) -> &'static str {
        match self {
            Compare::AtMost => "<=",
            Compare::Below => "<",
            Compare::AtLeast => ">=",
            Compare::Above => ">",
        }
    }
}

/// One requirement on a run's summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Requirement {
    /// The lines do not sail (the overshoot stays under the threshold, MODEL.md section 7).
    NoSail,
    /// A summary figure ([`super::FIGURES`]) compared with a limit in its unit.
    Figure {
        /// The figure's key.
        key: String,
        /// How it is compared.
        compare: Compare,
        /// The limit, in the figure's unit.
        limit: f64,
    },
}

impl Requirement {
    /// Parses `no_sail` or `FIGURE<=X` (also `<`, `>=`, `>`).
    pub fn parse(s: &str) -> Result<Requirement, String> {
        let s = s.trim();
        if s == "no_sail" {
            return Ok(Requirement::NoSail);
        }
        let ops = [
            ("<=", Compare::AtMost),
            (">=", Compare::AtLeast),
            ("<", Compare::Below),
            (">", Compare::Above),
        ];
        let Some((at, op, compare)) = ops
            .iter()
            .filter_map(|&(op, c)| s.find(op).map(|i| (i, op, c)))
            .min_by_key(|&(i, op, _)| (i, std::cmp::Reverse(op.len())))
        else {
            return Err(format!(
                "`{s}` is neither no_sail nor FIGURE<=X, FIGURE<X, FIGURE>=X or FIGURE>X"
            ));
        };
        let key = s[..at].trim();
        let limit = s[at + op.len()..].trim();
        if Figure::by_key(key).is_none() {
            return Err(format!(
                "`{key}` is not a figure; the figures are no_sail and {}",
                Figure::keys().join(", ")
            ));
        }
        let limit: f64 = limit
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| format!("`{limit}` in `{s}` is not a finite number"))?;
        Ok(Requirement::Figure {
            key: key.to_string(),
            compare,
            limit,
        })
    }

    /// The requirement as the command line writes it.
    pub fn text(&self) -> String {
        match self {
            Requirement::NoSail => "no_sail".into(),
            Requirement::Figure {
                key,
                compare,
                limit,
            } => format!("{key}{}{limit}", compare.text()),
        }
    }

    /// Whether `item` meets it. A failed run meets nothing, and a figure the run did not
    /// reach (a canopy that never stretched) does not meet a limit on it.
    pub fn holds(&self, item: &Item) -> bool {
        if item.error.is_some() {
            return false;
        }
        match self {
            Requirement::NoSail => !item.line_sail,
            Requirement::Figure {
                key,
                compare,
                limit,
            } => item.figure(key).is_some_and(|v| match compare {
                Compare::AtMost => v <= *limit,
                Compare::Below => v < *limit,
                Compare::AtLeast => v >= *limit,
                Compare::Above => v > *limit,
            }),
        }
    }
}

/// Dispersions: a requirement holds at a value when the probability of its failing, over
/// `n` draws of the spread, is under `p` at confidence `confidence`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dispersion {
    /// The spread file's name as given.
    pub source: String,
    /// The spread, resolved anew against each candidate's case (a relative entry or a
    /// normal without a mean spreads about that candidate's own value).
    pub spread: Spread,
    /// Draws per candidate value (1 to [`super::montecarlo::MAX_SAMPLES`]).
    pub n: usize,
    /// The largest allowed probability of failing, in (0, 1).
    pub p: f64,
    /// The confidence of the one-sided Clopper-Pearson bound, in (0, 1).
    pub confidence: f64,
    /// The seed: draw i of every candidate is sample i of `montecarlo --seed SEED` of that
    /// candidate's case (common random numbers along the design input).
    pub seed: u64,
}

/// The one-sided upper Clopper-Pearson bound on a probability at `confidence`, given `k`
/// events in `n` trials: the p at which `k` or fewer events have probability
/// 1 - confidence (Clopper and Pearson, Biometrika 26, 1934). 1 for k = n.
pub fn clopper_pearson_upper(k: usize, n: usize, confidence: f64) -> f64 {
    use statrs::distribution::{Beta, ContinuousCDF};
    if k >= n {
        return 1.0;
    }
    Beta::new((k + 1) as f64, (n - k) as f64)
        .expect("positive shape parameters")
        .inverse_cdf(confidence)
}

impl Dispersion {
    /// Checks the numbers and that `n` draws can show the bound at all: with no failure
    /// the bound is 1 - (1 - confidence)^(1/n).
    pub fn check(&self) -> Result<(), String> {
        let open = |name: &str, v: f64| {
            if v > 0.0 && v < 1.0 {
                Ok(())
            } else {
                Err(format!("{name} must lie strictly between 0 and 1, got {v}"))
            }
        };
        open("--p", self.p)?;
        open("--confidence", self.confidence)?;
        if !(1..=super::montecarlo::MAX_SAMPLES).contains(&self.n) {
            return Err(format!(
                "--n must be from 1 to {}, got {}",
                super::montecarlo::MAX_SAMPLES,
                self.n
            ));
        }
        let best = clopper_pearson_upper(0, self.n, self.confidence);
        if best >= self.p {
            let need = ((1.0 - self.confidence).ln() / (1.0 - self.p).ln()).ceil();
            return Err(format!(
                "--n {} cannot show P < {} at {} confidence: even with no failure the bound is \
                 {best:.4}; take --n {need} or more",
                self.n, self.p, self.confidence
            ));
        }
        Ok(())
    }
}

/// What a sizing asks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SizeSpec {
    /// The design input.
    pub design: Design,
    /// The envelope's axes (0 to [`MAX_OVER`]; none: the case's own conditions). Points
    /// run with the first axis fastest; a *line* is the points that share every other
    /// axis's value, and each point of a line starts from the answer of the one before.
    pub over: Vec<Axis>,
    /// The requirements, in the order given (at least one).
    pub require: Vec<Requirement>,
    /// Dispersions; `None`: each candidate is one run, confirmed by the rounding probe.
    pub dispersion: Option<Dispersion>,
    /// Rounding-probe reruns that confirm each point's answer without dispersions
    /// (default [`super::rounding::PROBES`]; 0: no confirmation).
    pub probes: usize,
}

impl SizeSpec {
    /// Envelope points.
    pub fn points(&self) -> usize {
        self.over.iter().map(|a| a.n).product()
    }

    /// Points per line (the first axis's count; 1 with no axis).
    pub fn line_len(&self) -> usize {
        self.over.first().map_or(1, |a| a.n)
    }

    /// Lines.
    pub fn lines(&self) -> usize {
        self.points() / self.line_len()
    }

    /// The envelope values of point `p`, one per axis.
    pub fn at(&self, p: usize) -> Vec<f64> {
        let mut rest = p;
        self.over
            .iter()
            .map(|a| {
                let i = rest % a.n;
                rest /= a.n;
                a.value(i)
            })
            .collect()
    }

    /// Runs the equivalent map on the same lattice takes: every lattice value at every
    /// point (times the draws with dispersions).
    pub fn map_runs(&self) -> usize {
        self.points() * (self.design.steps + 1) * self.dispersion.as_ref().map_or(1, |d| d.n)
    }

    /// Checks the spec against `case` (each refusal says what is allowed).
    pub fn check(&self, case: &Case) -> Result<(), String> {
        self.design.check(case)?;
        if self.over.len() > MAX_OVER {
            return Err(format!(
                "at most {MAX_OVER} --over axes, got {}",
                self.over.len()
            ));
        }
        for (i, a) in self.over.iter().enumerate() {
            a.check(case)
                .map_err(|e| format!("--over {}: {e}", a.path))?;
            if a.path == self.design.path {
                return Err(format!(
                    "--over {} names the design input itself; the envelope takes other fields",
                    a.path
                ));
            }
            if self.over[..i].iter().any(|b| b.path == a.path) {
                return Err(format!("--over {} is given twice", a.path));
            }
        }
        if self.require.is_empty() {
            return Err("at least one --require is needed, for example no_sail".into());
        }
        if case.loads.filter_hz.is_none() {
            if let Some(r) = self.require.iter().find(
                |r| matches!(r, Requirement::Figure { key, .. } if key.starts_with("filtered_")),
            ) {
                return Err(format!(
                    "--require {}: the case does not filter its loads; set loads.filter_hz \
                     (--set loads.filter_hz=HZ) or require the raw figure",
                    r.text()
                ));
            }
        }
        if let Some(d) = &self.dispersion {
            d.check()?;
            spread::resolve_all(&d.spread, case)
                .map_err(|e| format!("--spread {}: {e}", d.source))?;
            let fixed: Vec<&str> = std::iter::once(self.design.path.as_str())
                .chain(self.over.iter().map(|a| a.path.as_str()))
                .collect();
            for (i, input) in d.spread.inputs.iter().enumerate() {
                let about_own =
                    input.relative || matches!(input.dist, spread::Dist::Normal { mean: None, .. });
                if fixed.contains(&input.path.as_str()) && !about_own {
                    return Err(format!(
                        "--spread {}: inputs[{i}] ({}) would replace the value the sizing sets; \
                         make it relative, or a Normal without a mean, so it spreads about each \
                         candidate",
                        d.source, input.path
                    ));
                }
            }
        }
        Ok(())
    }

    /// The case of point `p` at search position `t`: the envelope's fields, then the
    /// design input's.
    pub fn case_at(&self, case: &Case, p: usize, t: usize) -> Result<Case, String> {
        let at = self.at(p);
        let texts: Vec<String> = at
            .iter()
            .map(|v| format!("{v}"))
            .chain(std::iter::once(format!("{}", self.design.value_at(t))))
            .collect();
        let paths = self
            .over
            .iter()
            .map(|a| a.path.as_str())
            .chain(std::iter::once(self.design.path.as_str()));
        with_overrides(case, paths.zip(texts.iter().map(String::as_str))).map_err(|e| e.to_string())
    }
}

/// What a sizing is asked, as the command line and Python take it: the texts of its
/// options, checked by [`SizeAsk::spec`].
#[derive(Debug, Clone)]
pub struct SizeAsk<'a> {
    /// `PATH=LO:HI`.
    pub vary: &'a str,
    /// Which end is better.
    pub better: Better,
    /// The answer's tolerance; `None`: the range over [`DEFAULT_STEPS`].
    pub tol: Option<f64>,
    /// Each envelope axis, `PATH=LO:HI:N`.
    pub over: &'a [String],
    /// Each requirement, `no_sail` or `FIGURE<=X`.
    pub require: &'a [String],
    /// The spread file's text and name, for dispersions.
    pub spread: Option<(&'a str, &'a str)>,
    /// Draws per candidate, with a spread.
    pub n: usize,
    /// The largest allowed probability of failing, with a spread.
    pub p: f64,
    /// The bound's confidence, with a spread.
    pub confidence: f64,
    /// The draws' seed, with a spread.
    pub seed: u64,
    /// Rounding-probe reruns per confirmation, without a spread.
    pub probes: usize,
}

/// Most rounding-probe reruns per confirmation.
pub const MAX_PROBES: usize = 1000;

impl SizeAsk<'_> {
    /// The spec, checked against `case`; the error names the option and what is allowed.
    pub fn spec(&self, case: &Case) -> Result<SizeSpec, String> {
        // The range first, for the tolerance's steps.
        let rough = Design::parse(self.vary, self.better, 2, case)
            .map_err(|e| format!("--vary {}: {e}", self.vary))?;
        let steps = match self.tol {
            None => DEFAULT_STEPS,
            Some(t) => Design::steps_for(rough.lo, rough.hi, t)?,
        };
        if self.over.len() > MAX_OVER {
            return Err(format!(
                "--over is given {} times; a sizing takes at most {MAX_OVER} envelope axes",
                self.over.len()
            ));
        }
        let over = self
            .over
            .iter()
            .map(|o| Axis::parse(o, case).map_err(|e| format!("--over {o}: {e}")))
            .collect::<Result<Vec<_>, _>>()?;
        let require = self
            .require
            .iter()
            .map(|r| Requirement::parse(r).map_err(|e| format!("--require {r}: {e}")))
            .collect::<Result<Vec<_>, _>>()?;
        let dispersion = match self.spread {
            None => None,
            Some((text, name)) => Some(Dispersion {
                source: name.to_string(),
                spread: spread::read(text, name)?,
                n: self.n,
                p: self.p,
                confidence: self.confidence,
                seed: self.seed,
            }),
        };
        if self.probes > MAX_PROBES {
            return Err(format!(
                "--probes must be from 0 to {MAX_PROBES}, got {}",
                self.probes
            ));
        }
        let spec = SizeSpec {
            design: Design { steps, ..rough },
            over,
            require,
            dispersion,
            probes: self.probes,
        };
        spec.check(case)?;
        Ok(spec)
    }
}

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

/// The design answer: the worst point's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Answer {
    /// The value of the design input that meets every requirement at every point.
    pub value: f64,
    /// The governing point's index (first axis fastest).
    pub point: usize,
    /// Its envelope values.
    pub at: Vec<f64>,
    /// The requirements that bind there.
    pub binding: Vec<String>,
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
    // 1. A bracket: from the seed by doubling steps, or the two ends of the range.
    let bracket: Option<(Option<usize>, usize)> = match seed {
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
                step_up(&mut s, t0, PointSearch::holds)?.map(|(lo, hi)| (Some(lo), hi))
            }
        }
    };
    // 2. Bisection to adjacent positions, then 3. the probe's confirmation of the holding
    // side, searching on with confirmed verdicts if it fails.
    let found = match bracket {
        None => None,
        Some((lo, hi)) => {
            let (lo, hi) = bisect(&mut s, lo, hi, PointSearch::holds)?;
            if s.holds_confirmed(hi)? {
                Some((lo, hi))
            } else {
                match step_up(&mut s, hi, PointSearch::holds_confirmed)? {
                    None => None,
                    Some((lo, hi)) => {
                        Some(bisect(&mut s, Some(lo), hi, PointSearch::holds_confirmed)?)
                    }
                }
            }
        }
    };
    // 4. A look below the answer, at 2, 4, 8, ... steps towards the better end, until one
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
    // A value that met every requirement while a worse one failed.
    let mut by_t: Vec<(usize, bool)> = s.plain.iter().map(|(&t, &h)| (t, h)).collect();
    by_t.sort_unstable();
    let mut monotone = s.notes.is_empty();
    if let Some(&(good, _)) = by_t.iter().find(|(_, h)| *h) {
        if let Some(&(bad, _)) = by_t.iter().rev().find(|(t, h)| !*h && *t > good) {
            monotone = false;
            s.notes.push(format!(
                "not monotone: {} meets every requirement but {} fails",
                spec.design.value_at(good),
                spec.design.value_at(bad)
            ));
        }
    }
    let failing_at = |s: &PointSearch, t: usize| -> Vec<String> {
        let v = spec.design.value_at(t);
        let mut out: Vec<String> = Vec::new();
        for e in s.evaluations.iter().filter(|e| e.value == v && !e.holds) {
            for f in &e.failing {
                if !out.contains(f) {
                    out.push(f.clone());
                }
            }
        }
        out
    };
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

/// A finished sizing.
#[derive(Debug, Clone, PartialEq)]
pub struct Sizing {
    /// What was asked.
    pub spec: SizeSpec,
    /// One answer per envelope point, in point order.
    pub points: Vec<PointAnswer>,
}

impl Sizing {
    /// The worst point's value with its point and what binds there; `None` when some point
    /// has no answer (see [`Sizing::infeasible`]). Ties go to the first point.
    pub fn answer(&self) -> Option<Answer> {
        let mut best: Option<(usize, usize)> = None;
        for (i, p) in self.points.iter().enumerate() {
            let t = p.position?;
            if best.is_none_or(|(_, bt)| t > bt) {
                best = Some((i, t));
            }
        }
        let (i, _) = best?;
        let p = &self.points[i];
        Some(Answer {
            value: p.value.expect("a position has a value"),
            point: i,
            at: p.at.clone(),
            binding: p.binding.clone(),
        })
    }

    /// The points where no lattice value meets every requirement.
    pub fn infeasible(&self) -> Vec<usize> {
        (0..self.points.len())
            .filter(|&i| self.points[i].value.is_none())
            .collect()
    }

    /// Runs spent.
    pub fn runs(&self) -> usize {
        self.points.iter().map(|p| p.runs).sum()
    }
}

/// A point as `flight.aoa_deg = 30, flight.mach = 1.2` (`the case's conditions` with no
/// axis), each value to its axis's precision.
pub fn point_text(s: &SizeSpec, at: &[f64]) -> String {
    if s.over.is_empty() {
        return "the case's conditions".into();
    }
    s.over
        .iter()
        .zip(at)
        .map(|(a, v)| format!("{} = {v:.*}", a.path, a.decimals()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Why a sizing has no answer: each point where no lattice value meets every requirement
/// (the first ten), what fails there at the worse end, and what the search assumes.
pub fn infeasible_text(sizing: &Sizing) -> String {
    let bad = sizing.infeasible();
    let s = &sizing.spec;
    let worse = s.design.value_at(s.design.steps);
    let listed: Vec<String> = bad
        .iter()
        .take(10)
        .map(|&i| {
            let p = &sizing.points[i];
            format!(
                "{} (at {worse}: {})",
                point_text(s, &p.at),
                p.binding.join(", ")
            )
        })
        .collect();
    let more = if bad.len() > 10 {
        format!(" and {} more", bad.len() - 10)
    } else {
        String::new()
    };
    format!(
        "infeasible: no value of {} in {}..{} meets every requirement at {} of {} points: \
         {}{more}. A sizing takes each requirement to hold from its answer to the worse end \
         ({worse}); a requirement that fails there needs the other of --smallest and \
         --largest, or a sizing of its own",
        s.design.path,
        s.design.lo,
        s.design.hi,
        bad.len(),
        sizing.points.len(),
        listed.join("; ")
    )
}

/// Whether the case's own value of the design input meets the answer: at or past it on
/// the worse side. `None` where the sizing has no answer.
pub fn case_meets(sizing: &Sizing, case: &Case) -> Option<bool> {
    let a = sizing.answer()?;
    let own = real_at(case, &sizing.spec.design.path)?;
    Some(match sizing.spec.design.better {
        Better::Smallest => own >= a.value,
        Better::Largest => own <= a.value,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::FIGURES;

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

    #[test]
    fn requirements_parse_and_refuse() {
        assert_eq!(Requirement::parse("no_sail").unwrap(), Requirement::NoSail);
        assert_eq!(
            Requirement::parse("line_stretch_s <= 0.35").unwrap(),
            Requirement::Figure {
                key: "line_stretch_s".into(),
                compare: Compare::AtMost,
                limit: 0.35
            }
        );
        assert_eq!(
            Requirement::parse("smallest_margin>0.5").unwrap().text(),
            "smallest_margin>0.5"
        );
        let e = Requirement::parse("snatch<=5").unwrap_err();
        assert!(
            e.contains("not a figure") && e.contains("line_stretch_s"),
            "{e}"
        );
        let e = Requirement::parse("line_stretch_s<=soon").unwrap_err();
        assert!(e.contains("not a finite number"), "{e}");
        assert!(Requirement::parse("line_stretch_s=0.3").is_err());
    }

    #[test]
    fn the_lattice_is_a_power_of_two_no_coarser_than_the_tolerance() {
        assert_eq!(Design::steps_for(0.25, 8.0, 0.125).unwrap(), 64);
        assert_eq!(Design::steps_for(0.25, 8.0, 0.1).unwrap(), 128);
        assert_eq!(Design::steps_for(0.0, 1.0, 5.0).unwrap(), 2);
        assert!(Design::steps_for(0.0, 1.0, 0.0).is_err());
        assert!(Design::steps_for(0.0, 1.0, 1e-9).is_err());
        // A lattice finer than a map's axis may have (1000 values) is still a lattice.
        let f111 = crate::case::builtin("f111").unwrap();
        let fine = Design::steps_for(0.25, 8.0, 0.001).unwrap();
        assert_eq!(fine, 8192);
        let d = Design::parse("pilot.cds_scale=0.25:8", Better::Smallest, fine, &f111).unwrap();
        assert_eq!(d.value_at(fine), 8.0);
        let d = Design {
            path: "pilot.cds_scale".into(),
            lo: 0.25,
            hi: 8.0,
            better: Better::Largest,
            steps: 64,
        };
        // The same values as a map's axis with 65 values, read from the better end.
        assert_eq!(d.value_at(0), 8.0);
        assert_eq!(d.value_at(64), 0.25);
        assert_eq!(d.value_at(1), d.axis().value(63));
    }

    #[test]
    fn clopper_pearson_against_hand_values() {
        // No failure in n: 1 - (1 - C)^(1/n); 0 of 10 at 90 %: 0.2057.
        let b = clopper_pearson_upper(0, 10, 0.9);
        assert!((b - (1.0 - 0.1f64.powf(0.1))).abs() < 1e-12, "{b}");
        // k of n: the bound puts P(X <= k) at 1 - C. 3 of 20 at 95 %.
        let (k, n, c) = (3usize, 20usize, 0.95);
        let p = clopper_pearson_upper(k, n, c);
        let binom = |i: usize| {
            let choose: f64 = (0..i).map(|j| (n - j) as f64 / (j + 1) as f64).product();
            choose * p.powi(i as i32) * (1.0 - p).powi((n - i) as i32)
        };
        let cdf: f64 = (0..=k).map(binom).sum();
        assert!((cdf - (1.0 - c)).abs() < 1e-9, "{p} {cdf}");
        // n - 1 of n: P(X <= n - 1) = 1 - p^n, so the bound is C^(1/n).
        let b = clopper_pearson_upper(9, 10, 0.9);
        assert!((b - 0.9f64.powf(0.1)).abs() < 1e-12, "{b}");
        assert_eq!(clopper_pearson_upper(5, 5, 0.9), 1.0);
    }

    #[test]
    fn a_dispersion_that_cannot_show_the_bound_is_refused_with_the_count_it_needs() {
        let d = Dispersion {
            source: "s.ron".into(),
            spread: Spread { inputs: vec![] },
            n: 100,
            p: 0.01,
            confidence: 0.9,
            seed: 1,
        };
        let e = d.check().unwrap_err();
        assert!(e.contains("--n 230 or more"), "{e}");
        assert!(Dispersion {
            n: 230,
            ..d.clone()
        }
        .check()
        .is_ok());
        assert!(Dispersion {
            p: 1.0,
            ..d.clone()
        }
        .check()
        .is_err());
        assert!(Dispersion {
            confidence: 0.0,
            ..d
        }
        .check()
        .is_err());
    }
}
