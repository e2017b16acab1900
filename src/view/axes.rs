//! Tick marks for the view's axes: round numbers (1, 2 or 5 times a power of ten) about
//! `target` apart on screen.

/// The tick step, ft, for a span of `span_ft` shown over `span_pt` points, aiming at ticks
/// about `target_pt` points apart.
pub fn tick_step(span_ft: f64, span_pt: f64, target_pt: f64) -> f64 {
    crate::document::chart::round_step(span_ft * target_pt / span_pt.max(1.0))
}

/// The multiples of `step` within [lo, hi].
pub fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

/// A tick label without trailing noise: "-20", "2.5", "0.1".
pub fn label(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round() {
        assert_eq!(tick_step(100.0, 800.0, 80.0), 10.0);
        assert_eq!(tick_step(100.0, 800.0, 100.0), 20.0);
        assert_eq!(tick_step(7.0, 700.0, 90.0), 1.0);
        assert_eq!(tick_step(3.0, 600.0, 70.0), 0.5);
    }

    #[test]
    fn ticks_cover_the_span() {
        assert_eq!(ticks(-23.0, 12.0, 10.0), vec![-20.0, -10.0, 0.0, 10.0]);
        assert_eq!(label(-0.0, 1.0), "0");
        assert_eq!(label(2.5, 0.5), "2.5");
        assert_eq!(label(-40.0, 10.0), "-40");
    }
}
