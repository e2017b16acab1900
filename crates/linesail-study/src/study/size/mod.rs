//! Sizing: the best value of one design input (the smallest pilot factor, the strongest
//! ties, the shortest bridle) that meets every requirement at every point of a flight
//! envelope, found by bracketing and bisection on a fixed lattice rather than by a full
//! grid (docs/guide/sizing.md gives the rules in order).
//!
//! The search knows nothing of threads: it asks a runner for batches of cases and reads
//! their items, so the command line runs a batch on every core and Python the same way,
//! while the answer depends on the spec and the case alone.
//!
//! The files: this one holds what a sizing asks and what it answers; `search.rs` the
//! search along the design input at one point and along a line of points;
//! `dispersion.rs` the verdict's bound under dispersions.

mod dispersion;
mod search;

pub use dispersion::{clopper_pearson_upper, Dispersion};
pub use search::{search_line, search_point, Evaluation, PointAnswer, Runner};

use super::spread;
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
}
