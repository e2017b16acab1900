//! Dispersions in a sizing: a requirement holds at a candidate where the one-sided
//! Clopper-Pearson bound on its probability of failing, over the spread's draws, is under
//! the allowed probability (docs/guide/sizing.md, rule 3).

use crate::study::spread::Spread;
use serde::{Deserialize, Serialize};

/// Dispersions: a requirement holds at a value when the probability of its failing, over
/// `n` draws of the spread, is under `p` at confidence `confidence`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dispersion {
    /// The spread file's name as given.
    pub source: String,
    /// The spread, resolved anew against each candidate's case (a relative entry or a
    /// normal without a mean spreads about that candidate's own value).
    pub spread: Spread,
    /// Draws per candidate value (1 to [`crate::study::montecarlo::MAX_SAMPLES`]).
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
        if !(1..=crate::study::montecarlo::MAX_SAMPLES).contains(&self.n) {
            return Err(format!(
                "--n must be from 1 to {}, got {}",
                crate::study::montecarlo::MAX_SAMPLES,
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

#[cfg(test)]
mod tests {
    use super::*;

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
