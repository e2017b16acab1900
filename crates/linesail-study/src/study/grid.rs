//! One axis of a study grid: a field path and evenly spaced values, `PATH=LO:HI:N`.

use crate::case::{real_at, with_overrides, Case};
use serde::{Deserialize, Serialize};

/// Most values one axis may have.
pub const MAX_AXIS: usize = 1000;

/// Decimals that resolve `step`: the fewest whose last place is no coarser than it (a
/// bisection's resolution of 1.5e-4 takes 4), at most 12.
pub fn decimals_for(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 6;
    }
    (-step.log10()).ceil().clamp(0.0, 12.0) as usize
}

/// A field and the values it takes across a study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// The field's path, `flight.aoa_deg`.
    pub path: String,
    /// First value, in the field's unit.
    pub lo: f64,
    /// Last value (> `lo`).
    pub hi: f64,
    /// Number of values, ends included (1 to [`MAX_AXIS`]; 1 gives `lo` alone).
    pub n: usize,
}

impl Axis {
    /// Parses `PATH=LO:HI:N` and checks it against `case`: the path must name a real-valued
    /// field and both ends must make a valid case. The error says what is allowed.
    pub fn parse(spec: &str, case: &Case) -> Result<Axis, String> {
        let (path, range) = spec
            .split_once('=')
            .ok_or_else(|| format!("`{spec}` is not PATH=LO:HI:N"))?;
        let path = path.trim().to_string();
        let parts: Vec<&str> = range.split(':').collect();
        let [lo, hi, n] = parts.as_slice() else {
            return Err(format!("`{range}` is not LO:HI:N"));
        };
        let lo: f64 = lo.trim().parse().map_err(|_| format!("bad LO `{lo}`"))?;
        let hi: f64 = hi.trim().parse().map_err(|_| format!("bad HI `{hi}`"))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| format!("bad N `{n}`: a whole number from 1 to {MAX_AXIS}"))?;
        let axis = Axis { path, lo, hi, n };
        axis.check(case)?;
        Ok(axis)
    }

    /// Checks the axis against `case` (see [`Axis::parse`]).
    pub fn check(&self, case: &Case) -> Result<(), String> {
        if !(1..=MAX_AXIS).contains(&self.n) {
            return Err(format!("N must be from 1 to {MAX_AXIS}, got {}", self.n));
        }
        if !(self.lo.is_finite() && self.hi.is_finite()) || self.lo >= self.hi {
            return Err(format!(
                "LO:HI needs finite ends with LO < HI, got {}:{}",
                self.lo, self.hi
            ));
        }
        if real_at(case, &self.path).is_none() {
            return Err(match with_overrides(case, [(self.path.as_str(), "0")]) {
                Err(e @ crate::CaseError::UnknownPath { .. }) => e.to_string(),
                _ => format!("`{}` is not a real-valued field", self.path),
            });
        }
        for v in [self.lo, self.hi] {
            with_overrides(case, [(self.path.as_str(), format!("{v}").as_str())])
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    /// The spacing of the values (the whole range for one value).
    pub fn step(&self) -> f64 {
        (self.hi - self.lo) / (self.n.max(2) - 1) as f64
    }

    /// Decimals that print every value of the axis to a hundredth of its step (at most
    /// 9): the precision the grid has. `0:40:21` takes 0, `0.25:4:16` 2, `0:1:7` 3.
    pub fn decimals(&self) -> usize {
        let tolerance = self.step() * 0.01;
        (0..=9)
            .find(|&d| {
                self.values().iter().all(|&v| {
                    let shown: f64 = format!("{v:.d$}").parse().unwrap_or(f64::NAN);
                    (shown - v).abs() <= tolerance
                })
            })
            .unwrap_or(9)
    }

    /// The i-th value.
    pub fn value(&self, i: usize) -> f64 {
        if self.n == 1 {
            return self.lo;
        }
        let v = self.lo + (self.hi - self.lo) * i as f64 / (self.n - 1) as f64;
        // Twelve significant digits hide the binary noise of the spacing.
        format!("{v:.11e}").parse().expect("a formatted float")
    }

    /// Every value, in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n).map(|i| self.value(i)).collect()
    }

    /// Half a grid spacing (half the range for one value): how far a cell reaches.
    pub fn half_step(&self) -> f64 {
        if self.n <= 1 {
            0.5 * (self.hi - self.lo)
        } else {
            0.5 * (self.hi - self.lo) / (self.n - 1) as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_print_to_the_grid_step() {
        let axis = |lo: f64, hi: f64, n: usize| Axis {
            path: "flight.aoa_deg".into(),
            lo,
            hi,
            n,
        };
        assert_eq!(axis(0.0, 40.0, 21).decimals(), 0);
        assert_eq!(axis(0.25, 4.0, 16).decimals(), 2);
        assert_eq!(axis(0.5, 8.0, 16).decimals(), 1);
        // A step of 1/6 needs three decimals to stay within a hundredth of itself.
        assert_eq!(axis(0.0, 1.0, 7).decimals(), 3);
        assert_eq!(format!("{:.3}", axis(0.0, 1.0, 7).value(1)), "0.167");
        assert_eq!(decimals_for(1.5e-4), 4);
        assert_eq!(decimals_for(1e-3), 3);
        assert_eq!(decimals_for(2.0), 0);
    }

    #[test]
    fn parses_and_spaces_evenly() {
        let case = crate::case::builtin("f111").unwrap();
        let a = Axis::parse("flight.aoa_deg=0:40:21", &case).unwrap();
        assert_eq!(a.values()[..3], [0.0, 2.0, 4.0]);
        assert_eq!(a.value(20), 40.0);
        let p = Axis::parse("pilot.cds_scale=0.25:4:16", &case).unwrap();
        assert_eq!(p.value(1), 0.5);
        for bad in [
            "flight.aoa_deg=0:40:0",
            "flight.aoa_deg=0:40:1001",
            "flight.aoa_deg=40:0:5",
            "flight.aoa_deg=0:0:5",
            "flight.aoa_deg=0:40",
            "flight.aoa=0:40:5",
            "lines.nodes=10:20:3",
            "flight.aoa_deg=0:400:3",
        ] {
            assert!(Axis::parse(bad, &case).is_err(), "{bad}");
        }
        let e = Axis::parse("flight.aoa_deg=0:400:3", &case).unwrap_err();
        assert!(e.contains("flight.aoa_deg") && e.contains("180"), "{e}");
    }
}
