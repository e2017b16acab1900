//! Calibration: the values of one input that put a figure on its target (inside its band).
//! The response may be non-monotonic and may jump (line stretch does, between two branches),
//! so the search is a grid refined around every crossing of the target and every edge of
//! the band, never a root finder that assumes one crossing. The caller evaluates the
//! figure, in batches it may run in parallel.

/// A target for a figure: `VALUE` or `VALUE+-BAND`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// The value aimed at.
    pub value: f64,
    /// Half-width of the accepted band, same unit (0: only crossings count).
    pub band: f64,
}

impl Target {
    /// Whether `f` lands in the band.
    pub fn contains(&self, f: Option<f64>) -> bool {
        f.is_some_and(|f| (f - self.value).abs() <= self.band)
    }
}

/// What to search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitSpec {
    /// Lower end of the input's range (LO < HI).
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// The figure's target.
    pub target: Target,
    /// Points of the first grid, ends included. Default 21.
    pub grid: usize,
    /// Bisection rounds after it: each halves the intervals still to refine. Default 8.
    pub rounds: usize,
}

/// Parses `LO:HI`.
pub fn parse_range(spec: &str) -> Result<(f64, f64), String> {
    let (a, b) = spec
        .split_once(':')
        .ok_or_else(|| format!("`{spec}` is not LO:HI"))?;
    let lo: f64 = a.trim().parse().map_err(|_| format!("bad LO `{a}`"))?;
    let hi: f64 = b.trim().parse().map_err(|_| format!("bad HI `{b}`"))?;
    if !(lo.is_finite() && hi.is_finite()) || lo >= hi {
        return Err(format!(
            "LO:HI needs finite ends with LO < HI, got {lo}:{hi}"
        ));
    }
    Ok((lo, hi))
}

/// Parses `VALUE` or `VALUE+-BAND` (BAND >= 0).
pub fn parse_target(spec: &str) -> Result<Target, String> {
    let (v, b) = match spec.split_once("+-") {
        Some((v, b)) => (v, Some(b)),
        None => (spec, None),
    };
    let value: f64 = v
        .trim()
        .parse()
        .map_err(|_| format!("bad value `{v}` (VALUE or VALUE+-BAND)"))?;
    let band: f64 = match b {
        None => 0.0,
        Some(b) => b
            .trim()
            .parse()
            .map_err(|_| format!("bad band `{b}` (VALUE+-BAND)"))?,
    };
    if !value.is_finite() || !band.is_finite() || band < 0.0 {
        return Err(format!(
            "the value must be finite and the band finite and >= 0, got {value} +- {band}"
        ));
    }
    Ok(Target { value, band })
}

/// What a fit found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FitResult {
    /// Every evaluated (input, figure), in input order.
    pub points: Vec<(f64, Option<f64>)>,
    /// Input ranges whose evaluated points all land in the band: the first and last such
    /// point of each run (their true edges lie within `resolution` outside).
    pub ranges: Vec<(f64, f64)>,
    /// Intervals of width `resolution` across which the figure passes the target without
    /// landing in the band: jumps, not crossings.
    pub jumps: Vec<(f64, f64)>,
    /// The evaluated input whose figure is closest to the target, and that figure.
    pub best: Option<(f64, f64)>,
    /// The finest interval the refinement reached.
    pub resolution: f64,
}

fn side(target: &Target, f: Option<f64>) -> Option<bool> {
    f.map(|f| f > target.value)
}

/// Searches `spec`'s range; `eval` gets a batch of inputs and returns the figure at each
/// (`None` where the run does not reach it).
pub fn fit(spec: &FitSpec, mut eval: impl FnMut(&[f64]) -> Vec<Option<f64>>) -> FitResult {
    let grid = spec.grid.max(2);
    let xs: Vec<f64> = (0..grid)
        .map(|i| spec.lo + (spec.hi - spec.lo) * i as f64 / (grid - 1) as f64)
        .collect();
    let fs = eval(&xs);
    let mut points: Vec<(f64, Option<f64>)> = xs.into_iter().zip(fs).collect();
    let mut width = (spec.hi - spec.lo) / (grid - 1) as f64;
    let t = &spec.target;
    let needs = |a: &(f64, Option<f64>), b: &(f64, Option<f64>)| {
        t.contains(a.1) != t.contains(b.1) || side(t, a.1) != side(t, b.1)
    };
    for _ in 0..spec.rounds {
        let mids: Vec<f64> = points
            .windows(2)
            .filter(|w| needs(&w[0], &w[1]))
            .map(|w| 0.5 * (w[0].0 + w[1].0))
            .collect();
        if mids.is_empty() {
            break;
        }
        let fs = eval(&mids);
        points.extend(mids.into_iter().zip(fs));
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        width /= 2.0;
    }
    let mut ranges = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for p in &points {
        if t.contains(p.1) {
            run = Some(run.map_or((p.0, p.0), |(a, _)| (a, p.0)));
        } else if let Some(r) = run.take() {
            ranges.push(r);
        }
    }
    ranges.extend(run);
    let jumps = points
        .windows(2)
        .filter(|w| {
            !t.contains(w[0].1)
                && !t.contains(w[1].1)
                && side(t, w[0].1)
                    .zip(side(t, w[1].1))
                    .is_some_and(|(a, b)| a != b)
        })
        .map(|w| (w[0].0, w[1].0))
        .collect();
    let best = points
        .iter()
        .filter_map(|p| p.1.map(|f| (p.0, f)))
        .min_by(|a, b| (a.1 - t.value).abs().total_cmp(&(b.1 - t.value).abs()));
    FitResult {
        points,
        ranges,
        jumps,
        best,
        resolution: width,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(lo: f64, hi: f64, value: f64, band: f64) -> FitSpec {
        FitSpec {
            lo,
            hi,
            target: Target { value, band },
            grid: 11,
            rounds: 10,
        }
    }

    #[test]
    fn a_monotone_response_gives_one_range_around_the_root() {
        // f(x) = x^2 on 0..2, target 1 +- 0.2: x in [sqrt(0.8), sqrt(1.2)] = [0.894, 1.095].
        let r = fit(&spec(0.0, 2.0, 1.0, 0.2), |xs| {
            xs.iter().map(|x| Some(x * x)).collect()
        });
        assert_eq!(r.ranges.len(), 1);
        let (a, b) = r.ranges[0];
        // Each edge is an evaluated point inside the band, within one resolution of the edge.
        assert!(
            a >= 0.8f64.sqrt() && a - 0.8f64.sqrt() <= r.resolution,
            "{a}"
        );
        assert!(
            b <= 1.2f64.sqrt() && 1.2f64.sqrt() - b <= r.resolution,
            "{b}"
        );
        let (x, f) = r.best.unwrap();
        assert!((x - 1.0).abs() < 1e-9 && (f - 1.0).abs() < 1e-9);
        assert!(r.jumps.is_empty());
    }

    #[test]
    fn a_jumping_response_keeps_every_window_and_reports_the_jump() {
        // Two branches: 0.28 below x = 0.5, 0.315 above, and a narrow dip to 0.33 at 0.9.
        let f = |x: f64| {
            if (0.89..0.91).contains(&x) {
                0.33
            } else if x < 0.5 {
                0.28
            } else {
                0.4 - 0.1 * x
            }
        };
        let r = fit(&spec(0.0, 1.0, 0.33, 0.005), |xs| {
            xs.iter().map(|&x| Some(f(x))).collect()
        });
        // 0.4 - 0.1 x lands in 0.33 +- 0.005 for x in [0.65, 0.75]; 0.9 hits the dip.
        assert!(
            r.ranges
                .iter()
                .any(|&(a, b)| (a - 0.65).abs() < 0.01 && (b - 0.75).abs() < 0.01),
            "{:?}",
            r.ranges
        );
        assert!(
            r.ranges.iter().any(|&(a, b)| a <= 0.9 && b >= 0.9),
            "{:?}",
            r.ranges
        );
        // The jump at 0.5 from 0.28 to 0.35 passes the target without landing.
        assert!(
            r.jumps
                .iter()
                .any(|&(a, b)| a < 0.5 && b >= 0.5 && b - a <= r.resolution * 1.0001),
            "{:?}",
            r.jumps
        );
    }

    #[test]
    fn bad_ranges_and_targets_are_refused() {
        assert_eq!(parse_range("0.4:0.6"), Ok((0.4, 0.6)));
        assert!(parse_range("0.6:0.4").unwrap_err().contains("LO < HI"));
        assert!(parse_range("1:1").is_err());
        assert!(parse_range("x:1").is_err());
        assert_eq!(
            parse_target("0.33+-0.02"),
            Ok(Target {
                value: 0.33,
                band: 0.02
            })
        );
        assert_eq!(parse_target("7").unwrap().band, 0.0);
        assert!(parse_target("0.33+--0.02").unwrap_err().contains(">= 0"));
        assert!(parse_target("fast").is_err());
    }
}
