//! Sample statistics a Monte Carlo study reports.

use serde::Serialize;

/// z of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// Mean, standard deviation and percentiles of one figure over the samples that reached it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Describe {
    /// Samples that have the figure.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n - 1 in the denominator; 0 for one sample).
    pub sd: f64,
    /// 5th percentile (linear between order statistics).
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
}

/// The `q`-quantile (0..=1) of sorted values, linear between order statistics (Hyndman and
/// Fan's type 7, the default of R and NumPy).
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Describes `values`; `None` when there are none.
pub fn describe(values: &[f64]) -> Option<Describe> {
    if values.is_empty() {
        return None;
    }
    let n = values.len();
    let mean = values.iter().sum::<f64>() / n as f64;
    let sd = if n > 1 {
        (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    Some(Describe {
        n,
        mean,
        sd,
        p5: quantile(&sorted, 0.05),
        p50: quantile(&sorted, 0.5),
        p95: quantile(&sorted, 0.95),
    })
}

/// A probability estimated from `k` of `n` trials, with its 95 % Wilson score interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Proportion {
    /// Trials that counted.
    pub k: usize,
    /// Trials.
    pub n: usize,
    /// k / n.
    pub p: f64,
    /// Lower end of the 95 % interval.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// `k` of `n` with Wilson's interval (sound at 0 and n, unlike the normal approximation).
pub fn wilson(k: usize, n: usize) -> Proportion {
    if n == 0 {
        return Proportion {
            k,
            n,
            p: f64::NAN,
            lo: 0.0,
            hi: 1.0,
        };
    }
    let (kf, nf) = (k as f64, n as f64);
    let p = kf / nf;
    let z2 = Z95 * Z95;
    let centre = (p + z2 / (2.0 * nf)) / (1.0 + z2 / nf);
    let half = Z95 / (1.0 + z2 / nf) * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt();
    Proportion {
        k,
        n,
        p,
        lo: (centre - half).max(0.0),
        hi: (centre + half).min(1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_and_moments_by_hand() {
        let d = describe(&[4.0, 1.0, 3.0, 2.0, 5.0]).unwrap();
        assert_eq!(d.mean, 3.0);
        assert!((d.sd - 2.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(d.p50, 3.0);
        // h = 4 x 0.05 = 0.2: 1 + 0.2 (2 - 1).
        assert!((d.p5 - 1.2).abs() < 1e-15);
        assert!((d.p95 - 4.8).abs() < 1e-15);
        assert!(describe(&[]).is_none());
    }

    #[test]
    fn wilson_against_published_values() {
        // 0 of 10: 0 to 0.2775; 5 of 10: 0.2366 to 0.7634 (Wilson 1927; Newcombe 1998).
        let w = wilson(0, 10);
        assert_eq!(w.lo, 0.0);
        assert!((w.hi - 0.2775).abs() < 5e-5, "{}", w.hi);
        let w = wilson(5, 10);
        assert!(
            (w.lo - 0.2366).abs() < 5e-5 && (w.hi - 0.7634).abs() < 5e-5,
            "{w:?}"
        );
        // 81 of 263 (Newcombe's example): 0.2553 to 0.3662.
        let w = wilson(81, 263);
        assert!(
            (w.lo - 0.2553).abs() < 5e-5 && (w.hi - 0.3662).abs() < 5e-5,
            "{w:?}"
        );
    }
}
