//! The sequential colour scale of the heat maps: viridis (perceptually uniform, readable in
//! grey and by most colour-blind readers), linear between eight of its published stops.

use eframe::egui::Color32;

const STOPS: [[u8; 3]; 8] = [
    [68, 1, 84],
    [70, 50, 127],
    [54, 92, 141],
    [39, 127, 142],
    [31, 161, 135],
    [74, 194, 109],
    [159, 218, 58],
    [253, 231, 37],
];

/// The colour of `t` in 0..=1 (clamped); grey for a missing value (NaN).
pub fn viridis(t: f64) -> Color32 {
    if t.is_nan() {
        return Color32::from_gray(170);
    }
    let t = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - i as f64;
    let c = |k: usize| {
        (STOPS[i][k] as f64 + f * (STOPS[i + 1][k] as f64 - STOPS[i][k] as f64)).round() as u8
    };
    Color32::from_rgb(c(0), c(1), c(2))
}

/// The colour of `v` on the scale from `lo` to `hi`.
pub fn scaled(v: f64, lo: f64, hi: f64) -> Color32 {
    if hi > lo {
        viridis((v - lo) / (hi - lo))
    } else {
        viridis(if v.is_nan() { f64::NAN } else { 0.5 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_and_midpoints() {
        assert_eq!(viridis(0.0), Color32::from_rgb(68, 1, 84));
        assert_eq!(viridis(1.0), Color32::from_rgb(253, 231, 37));
        assert_eq!(viridis(2.0), viridis(1.0));
        // Halfway between stops 3 and 4.
        assert_eq!(viridis(3.5 / 7.0), Color32::from_rgb(35, 144, 139));
        assert_eq!(viridis(f64::NAN), Color32::from_gray(170));
    }
}
