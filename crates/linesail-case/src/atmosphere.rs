//! US Standard Atmosphere 1976, 0 to 86 km, in the paper's units (MODEL.md section 8).

use crate::units::{FT_PER_M, SLUG_FT3_PER_KG_M3, SLUG_FT_S_PER_PA_S};

/// Air properties at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    /// Density, slug/ft^3.
    pub rho_slug_ft3: f64,
    /// Speed of sound, ft/s.
    pub a_ft_s: f64,
    /// Dynamic viscosity, slug/(ft s).
    pub mu_slug_ft_s: f64,
    /// Temperature, K.
    pub temperature_k: f64,
    /// Pressure, Pa.
    pub pressure_pa: f64,
}

/// Gas constant of air, J/(kg K), as US 1976 uses it.
const R_AIR: f64 = 287.053;
const GAMMA: f64 = 1.4;
/// Standard gravity, m/s^2 (the hydrostatic equation of US 1976).
const G0_SI: f64 = 9.806_65;
/// Earth radius for geopotential altitude, m.
const EARTH_RADIUS_M: f64 = 6_356_766.0;

/// Geopotential layer bases, km, and lapse rates, K/km.
const LAYERS: [(f64, f64); 7] = [
    (0.0, -6.5),
    (11.0, 0.0),
    (20.0, 1.0),
    (32.0, 2.8),
    (47.0, 0.0),
    (51.0, -2.8),
    (71.0, -2.0),
];

/// Lowest geometric altitude accepted, ft (-5 km, where the standard's tables start).
pub const MIN_ALTITUDE_FT: f64 = -5000.0 * FT_PER_M;
/// Highest geometric altitude accepted, ft (86 km).
pub const MAX_ALTITUDE_FT: f64 = 86_000.0 * FT_PER_M;

/// Geopotential altitude, m, of a geometric altitude, m.
pub fn geopotential_m(geometric_m: f64) -> f64 {
    EARTH_RADIUS_M * geometric_m / (EARTH_RADIUS_M + geometric_m)
}

/// Temperature (K) and pressure (Pa) at a geopotential altitude in metres.
pub fn temperature_pressure(h_m: f64) -> (f64, f64) {
    let mut t_base = 288.15;
    let mut p_base = 101_325.0;
    let h_km = h_m / 1000.0;
    for (i, &(base_km, lapse_k_km)) in LAYERS.iter().enumerate() {
        let top_km = LAYERS.get(i + 1).map_or(f64::INFINITY, |l| l.0);
        // Below the first base the first layer's law is extended downward.
        let dh_km = h_km.min(top_km) - base_km;
        let last = h_km <= top_km;
        let lapse = lapse_k_km / 1000.0;
        let dh = dh_km * 1000.0;
        let t = t_base + lapse * dh;
        let p = if lapse == 0.0 {
            p_base * (-G0_SI * dh / (R_AIR * t_base)).exp()
        } else {
            p_base * (t_base / t).powf(G0_SI / (R_AIR * lapse))
        };
        if last {
            return (t, p);
        }
        t_base = t;
        p_base = p;
    }
    unreachable!("the last layer has no top")
}

/// Air at a geometric altitude in ft.
pub fn at_altitude_ft(altitude_ft: f64) -> Air {
    let z_m = altitude_ft / FT_PER_M;
    let (t, p) = temperature_pressure(geopotential_m(z_m));
    let rho_si = p / (R_AIR * t);
    let a_si = (GAMMA * R_AIR * t).sqrt();
    let mu_si = 1.458e-6 * t.powf(1.5) / (t + 110.4);
    Air {
        rho_slug_ft3: rho_si * SLUG_FT3_PER_KG_M3,
        a_ft_s: a_si * FT_PER_M,
        mu_slug_ft_s: mu_si * SLUG_FT_S_PER_PA_S,
        temperature_k: t,
        pressure_pa: p,
    }
}
