//! A spread file: which inputs of a case are uncertain and how (RON, validated like a case:
//! every error names the file, the line and column, and what is allowed).
//!
//! ```ron
//! Spread(
//!     inputs: [
//!         (path: "canopy.weight_lb", dist: Normal(sd: 0.1), relative: true,
//!          truncate: Some((lo: Some(0.7), hi: Some(1.3)))),
//!         (path: "bag.ejection_speed_ft_s", dist: Uniform(lo: 40.0, hi: 60.0)),
//!         (path: "pilot.cds_scale", dist: Triangular(lo: 0.8, mode: 1.0, hi: 1.2)),
//!     ],
//! )
//! ```

use crate::case::{real_at, with_overrides, Case};
use rand::Rng;
use rand_distr::{Distribution, Normal, Triangular, Uniform};
use serde::{Deserialize, Serialize};

/// How far out a normal's open end is probed against its field's range, in standard
/// deviations: beyond it lies a draw in 1e18.
const NORMAL_PROBE_SD: f64 = 9.0;

/// Most draws a truncated distribution may reject before a sample counts as failed.
const MAX_REJECTIONS: usize = 1_000_000;

/// A normal distribution is refused when its truncation keeps nothing within this many
/// standard deviations of its mean: almost every draw would be rejected.
const NORMAL_REACH_SD: f64 = 4.0;

/// A distribution of one input. With `relative`, every number is a multiple of the case's
/// value of the field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Dist {
    /// Normal: `mean` (default the case's value, or 1 if relative) and standard deviation
    /// `sd` (>= 0).
    Normal {
        /// Mean; `None`: the case's value.
        #[serde(default)]
        mean: Option<f64>,
        /// Standard deviation, >= 0.
        sd: f64,
    },
    /// Uniform on `lo..=hi` (lo <= hi).
    Uniform {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// Triangular on `lo..=hi` with its peak at `mode` (lo <= mode <= hi).
    Triangular {
        /// Lower end.
        lo: f64,
        /// Most likely value.
        mode: f64,
        /// Upper end.
        hi: f64,
    },
}

/// Truncation bounds (either may be absent), in the entry's units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Truncate {
    /// Lower bound; `None`: none.
    #[serde(default)]
    pub lo: Option<f64>,
    /// Upper bound; `None`: none.
    #[serde(default)]
    pub hi: Option<f64>,
}

/// One uncertain input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Input {
    /// The field's path, `canopy.weight_lb`: a real-valued field of the case.
    pub path: String,
    /// Its distribution.
    pub dist: Dist,
    /// Every number of `dist` and `truncate` is a multiple of the case's value. Default
    /// false (absolute, in the field's unit).
    #[serde(default)]
    pub relative: bool,
    /// Draws outside these bounds are rejected and drawn again. Default none.
    #[serde(default)]
    pub truncate: Option<Truncate>,
    /// Why this spread: where the numbers come from (shown nowhere; for the reader).
    #[serde(default)]
    pub note: String,
}

/// A spread file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[serde(rename = "Spread")]
pub struct Spread {
    /// The uncertain inputs, each drawn independently, in this order.
    pub inputs: Vec<Input>,
}

/// An input resolved against a case: absolute numbers, ready to draw from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Resolved {
    /// The field's path.
    pub path: String,
    /// The distribution, absolute.
    pub dist: Dist,
    /// The lower bound after truncation (`None`: unbounded): every draw lies in `lo..=hi`.
    pub lo: Option<f64>,
    /// The upper bound after truncation (`None`: unbounded).
    pub hi: Option<f64>,
}

impl Resolved {
    /// Draws one value.
    pub fn draw(&self, rng: &mut impl Rng) -> Result<f64, String> {
        for _ in 0..MAX_REJECTIONS {
            let v = match self.dist {
                // `parse` has built each distribution once already (`drawable`); a
                // Resolved made some other way fails its sample instead of the program.
                Dist::Normal { mean, sd } => {
                    let mean = mean.ok_or_else(|| format!("{}: no mean", self.path))?;
                    Normal::new(mean, sd)
                        .map_err(|e| format!("{}: {e}", self.path))?
                        .sample(rng)
                }
                Dist::Uniform { lo, hi } => {
                    if lo == hi {
                        lo
                    } else {
                        Uniform::new_inclusive(lo, hi)
                            .map_err(|e| format!("{}: {e}", self.path))?
                            .sample(rng)
                    }
                }
                Dist::Triangular { lo, mode, hi } => {
                    if lo == hi {
                        lo
                    } else {
                        Triangular::new(lo, hi, mode)
                            .map_err(|e| format!("{}: {e}", self.path))?
                            .sample(rng)
                    }
                }
            };
            if (self.lo.unwrap_or(f64::NEG_INFINITY)..=self.hi.unwrap_or(f64::INFINITY))
                .contains(&v)
            {
                return Ok(v);
            }
        }
        Err(format!(
            "{}: {MAX_REJECTIONS} draws all fell outside the truncation",
            self.path
        ))
    }
}

/// Where in `text` the entry for `path` starts (1-based line and column), for errors.
fn locate(text: &str, index: usize, path: &str) -> (usize, usize) {
    let needle = format!("\"{path}\"");
    let at = text
        .match_indices(&needle)
        .map(|(i, _)| i)
        .next()
        .or_else(|| text.match_indices("path").nth(index).map(|(i, _)| i))
        .unwrap_or(0);
    let line = text[..at].matches('\n').count() + 1;
    let col = at - text[..at].rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

/// Parses a spread file and resolves it against `case`: every problem is an error that
/// starts `SOURCE:LINE:COL:` and says what is allowed.
pub fn parse(text: &str, source: &str, case: &Case) -> Result<Vec<Resolved>, String> {
    let spread = read(text, source)?;
    if spread.inputs.is_empty() {
        return Err(format!("{source}:1:1: `inputs` lists no input"));
    }
    resolve_inputs(&spread, case, |i, input, m| {
        let (line, col) = locate(text, i, &input.path);
        format!("{source}:{line}:{col}: inputs[{i}] ({}): {m}", input.path)
    })
}

/// The spread in a file's text, not yet resolved against a case (syntax errors as
/// [`parse`]'s).
pub fn read(text: &str, source: &str) -> Result<Spread, String> {
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str(text)
        .map_err(|e| {
            format!(
                "{source}:{}:{}: {}",
                e.span.start.line, e.span.start.col, e.code
            )
        })
}

/// A spread made in code (the rounding probe's) resolved against `case`: each problem as
/// `inputs[I] (PATH): what is wrong`.
pub fn resolve_all(spread: &Spread, case: &Case) -> Result<Vec<Resolved>, String> {
    resolve_inputs(spread, case, |i, input, m| {
        format!("inputs[{i}] ({}): {m}", input.path)
    })
}

/// Every input resolved in order, a field listed twice refused; `at` places a message.
fn resolve_inputs(
    spread: &Spread,
    case: &Case,
    at: impl Fn(usize, &Input, String) -> String,
) -> Result<Vec<Resolved>, String> {
    let mut out: Vec<Resolved> = Vec::new();
    for (i, input) in spread.inputs.iter().enumerate() {
        if out.iter().any(|r| r.path == input.path) {
            return Err(at(i, input, "the field is listed twice".into()));
        }
        out.push(resolve(input, case).map_err(|m| at(i, input, m))?);
    }
    Ok(out)
}

fn resolve(input: &Input, case: &Case) -> Result<Resolved, String> {
    let Some(base) = real_at(case, &input.path) else {
        return Err(match with_overrides(case, [(input.path.as_str(), "0")]) {
            Err(crate::CaseError::UnknownPath { .. }) => {
                "no such field; `linesail case CASE` prints them all".into()
            }
            _ => "not a real-valued field (only real numbers can be spread)".into(),
        });
    };
    let k = if input.relative { base } else { 1.0 };
    let unit = if input.relative {
        format!(" (x the case's {base})")
    } else {
        String::new()
    };
    let (dist, support) = scaled(&input.dist, base, k)?;
    if !drawable(&dist) {
        return Err(format!(
            "the distribution{unit} cannot be drawn from: scaled to the case its numbers or \
             its width are not finite; narrow it"
        ));
    }
    let (lo, hi) = truncated(input, &dist, support, k, &unit)?;
    check_ends(input, case, &dist, (lo, hi))?;
    Ok(Resolved {
        path: input.path.clone(),
        dist,
        lo: lo.is_finite().then_some(lo),
        hi: hi.is_finite().then_some(hi),
    })
}

fn finite(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} must be finite, got {v}"))
    }
}

/// The distribution scaled by `k` (the case's value `base` for a relative input, else 1),
/// its mean defaulting to `base`; and its support.
fn scaled(dist: &Dist, base: f64, k: f64) -> Result<(Dist, (f64, f64)), String> {
    Ok(match *dist {
        Dist::Normal { mean, sd } => {
            let mean = finite("mean", mean.map_or(base, |m| m * k))?;
            if !(sd.is_finite() && sd >= 0.0) {
                return Err(format!("sd must be finite and >= 0, got {sd}"));
            }
            let sd = sd * k.abs();
            (
                Dist::Normal {
                    mean: Some(mean),
                    sd,
                },
                if sd == 0.0 {
                    (mean, mean)
                } else {
                    (f64::NEG_INFINITY, f64::INFINITY)
                },
            )
        }
        Dist::Uniform { lo, hi } => {
            let (lo, hi) = (finite("lo", lo)?, finite("hi", hi)?);
            if lo > hi {
                return Err(format!("lo must be <= hi, got lo {lo} and hi {hi}"));
            }
            let (a, b) = ordered(lo * k, hi * k);
            (Dist::Uniform { lo: a, hi: b }, (a, b))
        }
        Dist::Triangular { lo, mode, hi } => {
            let (lo, mode, hi) = (finite("lo", lo)?, finite("mode", mode)?, finite("hi", hi)?);
            if !(lo <= mode && mode <= hi) {
                return Err(format!("needs lo <= mode <= hi, got {lo}, {mode}, {hi}"));
            }
            let (a, b) = ordered(lo * k, hi * k);
            (
                Dist::Triangular {
                    lo: a,
                    mode: mode * k,
                    hi: b,
                },
                (a, b),
            )
        }
    })
}

/// The support cut to the input's truncation (scaled by `k`), or why nothing is left.
fn truncated(
    input: &Input,
    dist: &Dist,
    support: (f64, f64),
    k: f64,
    unit: &str,
) -> Result<(f64, f64), String> {
    let (mut lo, mut hi) = support;
    if let Some(t) = input.truncate {
        let tl = t.lo.map(|v| v * k);
        let th = t.hi.map(|v| v * k);
        let (tl, th) = match (tl, th) {
            (Some(a), Some(b)) if k < 0.0 => (Some(b), Some(a)),
            other => other,
        };
        for v in [tl, th].into_iter().flatten() {
            finite("a truncation bound", v)?;
        }
        if let (Some(a), Some(b)) = (tl, th) {
            if a > b {
                return Err(format!("truncation lo {a} is above hi {b}"));
            }
        }
        lo = lo.max(tl.unwrap_or(f64::NEG_INFINITY));
        hi = hi.min(th.unwrap_or(f64::INFINITY));
        if lo > hi {
            return Err(format!(
                "the truncation {}..{} keeps nothing of the distribution{unit}",
                fmt_bound(tl),
                fmt_bound(th)
            ));
        }
        if let Dist::Normal { mean: Some(m), sd } = *dist {
            let reach = NORMAL_REACH_SD * sd;
            if hi < m - reach || lo > m + reach {
                return Err(format!(
                    "the truncation {}..{} keeps nothing within {NORMAL_REACH_SD} sd of the mean {m}",
                    fmt_bound(tl),
                    fmt_bound(th)
                ));
            }
        }
    }
    Ok((lo, hi))
}

/// Both ends of what can be drawn must make a valid case.
fn check_ends(input: &Input, case: &Case, dist: &Dist, (lo, hi): (f64, f64)) -> Result<(), String> {
    // A normal's open end is probed
    // NORMAL_PROBE_SD out from its mean: a draw goes further once in 1e18, and then fails
    // its sample by the field's own check; every field's range is bounded (its limit), so
    // probing further out would refuse every untruncated normal.
    for (end, v) in [("lower", lo), ("upper", hi)] {
        let probe = match *dist {
            _ if v.is_finite() => v,
            Dist::Normal {
                mean: Some(m), sd, ..
            } => m + v.signum() * NORMAL_PROBE_SD * sd,
            _ => v.signum() * 1e300,
        };
        if let Err(e) = with_overrides(case, [(input.path.as_str(), format!("{probe}").as_str())]) {
            return Err(if v.is_finite() {
                format!("its {end} end {v} leaves the field's allowed range ({e}); narrow it or truncate it")
            } else {
                format!("the distribution reaches past the field's range within {NORMAL_PROBE_SD} sd of its mean ({e}); add a truncation")
            });
        }
    }
    Ok(())
}

/// Checks inputs already resolved (a part file's, read back for a merge) as [`parse`]
/// checks a spread file's: each names a real-valued field once, can be drawn from, and keeps
/// the field in its allowed range. The error names the input.
pub fn check_resolved(inputs: &[Resolved], case: &Case) -> Result<(), String> {
    if inputs.is_empty() {
        return Err("the spread lists no input".into());
    }
    for (i, r) in inputs.iter().enumerate() {
        if inputs[..i].iter().any(|o| o.path == r.path) {
            return Err(format!(
                "inputs[{i}] ({}): the field is listed twice",
                r.path
            ));
        }
        let absolute = Input {
            path: r.path.clone(),
            dist: r.dist.clone(),
            relative: false,
            truncate: (r.lo.is_some() || r.hi.is_some()).then_some(Truncate { lo: r.lo, hi: r.hi }),
            note: String::new(),
        };
        resolve(&absolute, case)
            .map_err(|e| format!("inputs[{i}] ({}): {e}", crate::num::clip(&r.path)))?;
    }
    Ok(())
}

/// Whether `dist` can be sampled: its numbers, and the width the sampler scales by, are
/// finite (a relative spread can overflow once multiplied by the case's value).
fn drawable(dist: &Dist) -> bool {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    match *dist {
        Dist::Normal { mean, sd } => {
            mean.is_some_and(|m| finite(&[m, sd]) && Normal::new(m, sd).is_ok())
        }
        Dist::Uniform { lo, hi } => {
            finite(&[lo, hi]) && (lo == hi || Uniform::new_inclusive(lo, hi).is_ok())
        }
        Dist::Triangular { lo, mode, hi } => {
            finite(&[lo, mode, hi]) && (lo == hi || Triangular::new(lo, hi, mode).is_ok())
        }
    }
}

fn ordered(a: f64, b: f64) -> (f64, f64) {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

fn fmt_bound(v: Option<f64>) -> String {
    v.map_or("(none)".into(), |v| v.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f111() -> Case {
        crate::case::builtin("f111").unwrap()
    }

    #[test]
    fn relative_entries_scale_with_the_case() {
        let r = parse(
            r#"Spread(inputs: [(path: "canopy.weight_lb", dist: Normal(sd: 0.1), relative: true, truncate: Some((lo: Some(0.5))))])"#,
            "s.ron",
            &f111(),
        )
        .unwrap();
        assert_eq!(
            r[0].dist,
            Dist::Normal {
                mean: Some(200.0),
                sd: 20.0
            }
        );
        assert_eq!((r[0].lo, r[0].hi), (Some(100.0), None));
    }

    #[test]
    fn bad_entries_are_located_and_explained() {
        let case = f111();
        let cases = [
            ("Spread(inputs: [(path: \"canopy.weight_lb\", dist: Normal(sd: -1.0))])", "1:24", "sd must be"),
            ("Spread(inputs: [\n  (path: \"canopy.weight_lb\", dist: Normal(sd: 25.0))])", "2:10", "add a truncation"),
            ("Spread(inputs: [(path: \"flight.aoa_deg\", dist: Uniform(lo: 0.0, hi: 200.0))])", "1:24", "upper end 200"),
            ("Spread(inputs: [(path: \"nope.x\", dist: Uniform(lo: 0.0, hi: 2.0))])", "1:24", "no such field"),
            // Finite as written, not once scaled by the case's value (2400 lb).
            ("Spread(inputs: [(path: \"forebody.weight_lb\", dist: Normal(sd: 1e307), relative: true, truncate: Some((lo: Some(0.5), hi: Some(2.0))))])", "1:24", "cannot be drawn"),
            ("Spread(inputs: [(path: \"forebody.weight_lb\", dist: Uniform(lo: 0.5, hi: 1e306), relative: true)])", "1:24", "cannot be drawn"),
            ("Spread(inputs: [(path: \"forebody.weight_lb\", dist: Triangular(lo: 0.5, mode: 1.0, hi: 1e306), relative: true)])", "1:24", "cannot be drawn"),
            ("Spread(inputs: [(path: \"lines.nodes\", dist: Uniform(lo: 10.0, hi: 20.0))])", "1:24", "real-valued"),
            ("Spread(inputs: [(path: \"flight.aoa_deg\", dist: Triangular(lo: 0.0, mode: 30.0, hi: 20.0))])", "1:24", "lo <= mode"),
            ("Spread(inputs: [(path: \"flight.aoa_deg\", dist: Gauss(sd: 1.0))])", "1:", "Gauss"),
            ("Spread(inputs: [])", "1:1", "no input"),
            ("Spread(inputs: [(path: \"flight.aoa_deg\", dist: Uniform(lo: 0.0, hi: 2.0), truncat: (lo: 1.0))])", "1:", "truncat"),
        ];
        for (text, at, what) in cases {
            let e = parse(text, "s.ron", &case).unwrap_err();
            assert!(
                e.starts_with(&format!("s.ron:{at}")) && e.contains(what),
                "{text}\n  -> {e}"
            );
        }
    }

    #[test]
    fn draws_stay_inside_the_truncation() {
        use rand::SeedableRng;
        let r = parse(
            r#"Spread(inputs: [(path: "flight.aoa_deg", dist: Normal(mean: 20.0, sd: 5.0), truncate: Some((lo: Some(15.0), hi: Some(22.0))))])"#,
            "s.ron",
            &f111(),
        )
        .unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for _ in 0..1000 {
            let v = r[0].draw(&mut rng).unwrap();
            assert!((15.0..=22.0).contains(&v), "{v}");
        }
    }

    #[test]
    fn a_distribution_that_cannot_be_drawn_fails_its_draw_and_not_the_program() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for dist in [
            Dist::Normal {
                mean: Some(1.0),
                sd: f64::INFINITY,
            },
            Dist::Uniform {
                lo: 0.0,
                hi: f64::INFINITY,
            },
        ] {
            let r = Resolved {
                path: "forebody.weight_lb".into(),
                dist,
                lo: None,
                hi: None,
            };
            let e = r.draw(&mut rng).unwrap_err();
            assert!(e.starts_with("forebody.weight_lb: "), "{e}");
        }
    }
}
