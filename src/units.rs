//! Unit constants of the paper's system (ft, s, slug, lbf) and the SI conversions the
//! atmosphere needs. Case files hold weights in lb; the model works in slugs.

/// Standard gravity, ft/s^2: converts a weight in lb to a mass in slug.
pub const G0_FT_S2: f64 = 32.174;

/// Feet per metre.
pub const FT_PER_M: f64 = 1.0 / 0.3048;

/// slug/ft^3 per kg/m^3.
pub const SLUG_FT3_PER_KG_M3: f64 = 0.3048 * 0.3048 * 0.3048 / 14.593_902_937_206_364;

/// slug/(ft s) per Pa s (kg/(m s)).
pub const SLUG_FT_S_PER_PA_S: f64 = 0.3048 / 14.593_902_937_206_364;

/// Mass in slug of a weight in lb.
pub fn slug_from_lb(weight_lb: f64) -> f64 {
    weight_lb / G0_FT_S2
}

/// Radians from degrees.
pub fn rad(deg: f64) -> f64 {
    deg.to_radians()
}
