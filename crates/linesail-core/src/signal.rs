//! Signal processing for loads: the zero-phase low-pass filter that test telemetry applies to
//! a load cell's record, so that a computed tension can be compared with a measured one at
//! the measurement's bandwidth.

use std::f64::consts::{PI, SQRT_2};

/// A 2nd-order Butterworth low-pass, run forward and then backward over a whole record
/// (zero phase: a peak is not delayed). The cut-off is the combined response's -3 dB point:
/// each pass is designed so that the two together pass half the power at `cutoff_hz`.
///
/// ```
/// let f = linesail_core::signal::ZeroPhaseLowPass::new(100.0, 10_000.0).unwrap();
/// let step: Vec<f64> = (0..2000).map(|i| if i < 1000 { 0.0 } else { 1.0 }).collect();
/// let y = f.apply(&step);
/// assert!((y[1999] - 1.0).abs() < 1e-3 && y[0].abs() < 1e-3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroPhaseLowPass {
    b: [f64; 3],
    a: [f64; 2],
}

impl ZeroPhaseLowPass {
    /// The filter for samples `sample_rate_hz` apart with its -3 dB point at `cutoff_hz`;
    /// `None` unless 0 < cutoff < sample rate / 2.
    pub fn new(cutoff_hz: f64, sample_rate_hz: f64) -> Option<Self> {
        if !(cutoff_hz > 0.0 && cutoff_hz.is_finite() && cutoff_hz < 0.5 * sample_rate_hz) {
            return None;
        }
        // The bilinear Butterworth has |H(f)|^2 = 1 / (1 + (tan(pi f / fs) / K)^4); two
        // passes give its square, which is 1/2 at fc when K = tan(pi fc / fs) / (sqrt 2 -
        // 1)^(1/4).
        let k = (PI * cutoff_hz / sample_rate_hz).tan() / (SQRT_2 - 1.0).powf(0.25);
        let norm = 1.0 / (1.0 + SQRT_2 * k + k * k);
        let b0 = k * k * norm;
        Some(Self {
            b: [b0, 2.0 * b0, b0],
            a: [
                2.0 * (k * k - 1.0) * norm,
                (1.0 - SQRT_2 * k + k * k) * norm,
            ],
        })
    }

    /// One pass over `x` (direct form II transposed) from the state a constant input `x0`
    /// would have settled to.
    fn pass(&self, x: impl Iterator<Item = f64>, x0: f64, out: &mut Vec<f64>) {
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        // Steady state for a constant input u (the DC gain is 1): z1 = (1 - b0) u,
        // z2 = (b2 - a2) u.
        let (mut z1, mut z2) = ((1.0 - b0) * x0, (b2 - a2) * x0);
        for xi in x {
            let y = b0 * xi + z1;
            z1 = b1 * xi - a1 * y + z2;
            z2 = b2 * xi - a2 * y;
            out.push(y);
        }
    }

    /// The record `x` filtered forward and backward. Before the record the signal is taken as
    /// its first value held, after it as its last value held, so the ends carry no start-up
    /// transient.
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let (Some(&first), Some(_)) = (x.first(), x.last()) else {
            return Vec::new();
        };
        let mut forward = Vec::with_capacity(x.len());
        self.pass(x.iter().copied(), first, &mut forward);
        let last = *forward.last().expect("not empty");
        let mut backward = Vec::with_capacity(x.len());
        self.pass(forward.iter().rev().copied(), last, &mut backward);
        backward.reverse();
        backward
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FS: f64 = 48_000.0;

    /// Amplitude of a sine of frequency `f` after the filter, read in the middle of a long
    /// record (away from the ends).
    fn gain(filter: &ZeroPhaseLowPass, f: f64) -> f64 {
        let n = (40.0 * FS / f).max(20_000.0) as usize;
        let x: Vec<f64> = (0..n)
            .map(|i| (2.0 * PI * f * i as f64 / FS).sin())
            .collect();
        let y = filter.apply(&x);
        let mid = &y[n / 4..3 * n / 4];
        mid.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    #[test]
    fn the_combined_response_is_3_db_down_at_the_cut_off_and_passes_dc() {
        let f = ZeroPhaseLowPass::new(1000.0, FS).unwrap();
        // -3 dB: half the power, 1 / sqrt 2 of the amplitude.
        let g = gain(&f, 1000.0);
        assert!((g - 0.5f64.sqrt()).abs() < 2e-3, "gain {g} at the cut-off");
        // Flat well below, and the squared Butterworth slope well above: the amplitude after
        // both passes is 1 / (1 + r^4), r = tan(pi f / fs) / K, K = tan(pi fc / fs) / (sqrt
        // 2 - 1)^(1/4): 8.6e-3 at 4 fc.
        assert!((gain(&f, 50.0) - 1.0).abs() < 1e-3);
        let k = (PI * 1000.0 / FS).tan() / (SQRT_2 - 1.0).powf(0.25);
        let r = (PI * 4000.0 / FS).tan() / k;
        let want = 1.0 / (1.0 + r.powi(4));
        let high = gain(&f, 4000.0);
        assert!((high / want - 1.0).abs() < 0.01, "{high} vs {want}");
    }

    #[test]
    fn a_step_settles_without_delay_or_overshoot_past_the_butterworth_pair() {
        let f = ZeroPhaseLowPass::new(500.0, FS).unwrap();
        let n = 4800;
        let x: Vec<f64> = (0..n).map(|i| if i < n / 2 { 0.0 } else { 1.0 }).collect();
        let y = f.apply(&x);
        // Zero phase: the response is odd about the step (it crosses one half there), and
        // settled at both ends.
        let c = n / 2;
        for j in 1..400 {
            let s = y[c - 1 - j] + y[c + j];
            assert!((s - 1.0).abs() < 1e-2, "asymmetric at {j}: {s}");
        }
        assert!(y[0].abs() < 1e-9 && (y[n - 1] - 1.0).abs() < 1e-6);
        // Two Butterworth passes overshoot by a few percent at most.
        let top = y.iter().cloned().fold(f64::MIN, f64::max);
        assert!(top > 1.0 && top < 1.1, "overshoot {top}");
    }

    #[test]
    fn a_spike_is_spread_and_lowered_but_keeps_its_area_and_place() {
        let f = ZeroPhaseLowPass::new(200.0, FS).unwrap();
        let mut x = vec![0.0; 9600];
        x[4800] = 1000.0;
        let y = f.apply(&x);
        let area: f64 = y.iter().sum();
        assert!((area - 1000.0).abs() < 1e-6, "area {area}");
        let (at, peak) = y
            .iter()
            .enumerate()
            .fold((0, f64::MIN), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
        assert_eq!(at, 4800, "a zero-phase filter leaves the peak in place");
        assert!(peak < 50.0, "peak {peak}");
    }

    #[test]
    fn a_cut_off_at_or_past_half_the_rate_is_refused() {
        assert!(ZeroPhaseLowPass::new(24_000.0, FS).is_none());
        assert!(ZeroPhaseLowPass::new(0.0, FS).is_none());
        assert!(ZeroPhaseLowPass::new(-5.0, FS).is_none());
        assert!(ZeroPhaseLowPass::new(f64::NAN, FS).is_none());
        assert!(ZeroPhaseLowPass::new(23_999.0, FS).is_some());
        assert!(ZeroPhaseLowPass::new(1.0, FS)
            .unwrap()
            .apply(&[])
            .is_empty());
    }
}
