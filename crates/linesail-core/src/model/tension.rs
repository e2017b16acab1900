//! The segment tension law (Eq. 2-6): linear elastic plus strain-rate damping, no compression.

/// Elastic and damping constants of one segment class.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elastic {
    /// Unstretched segment length s0, ft.
    pub s0_ft: f64,
    /// Axial stiffness E*A*N, lb (rated strength of the bundle over its break strain).
    pub ean_lb: f64,
    /// Damping coefficient B = 2 B0 m_seg c, lb s.
    pub b_lb_s: f64,
    /// Longitudinal wave speed c = sqrt(EAN / lambda), ft/s.
    pub wave_speed_ft_s: f64,
}

impl Elastic {
    /// Constants of a segment class from its stiffness (lb), mass per foot (slug/ft),
    /// segment length (ft) and the damping constant B0.
    pub fn new(ean_lb: f64, lambda_slug_ft: f64, s0_ft: f64, b0: f64) -> Self {
        let c = (ean_lb / lambda_slug_ft).sqrt();
        let m_seg = lambda_slug_ft * s0_ft;
        Self {
            s0_ft,
            ean_lb,
            b_lb_s: 2.0 * b0 * m_seg * c,
            wave_speed_ft_s: c,
        }
    }

    /// The segment's wave transit time s0 / c, s: the time step scale.
    pub fn transit_s(&self) -> f64 {
        self.s0_ft / self.wave_speed_ft_s
    }

    /// Tension, lb, at length `s_ft` and lengthening rate `sdot_ft_s`: zero when slack
    /// (s <= s0), never negative.
    #[inline]
    pub fn tension(&self, s_ft: f64, sdot_ft_s: f64) -> f64 {
        tension(s_ft, sdot_ft_s, self.s0_ft, self.ean_lb, self.b_lb_s)
    }
}

/// T = EAN eps + B epsdot with eps = (s - s0)/s0 and epsdot = sdot/s0; 0 when s <= s0 and
/// clamped at >= 0 ("negative values of tension are not allowed").
#[inline]
pub fn tension(s: f64, sdot: f64, s0: f64, ean: f64, b: f64) -> f64 {
    if s <= s0 {
        return 0.0;
    }
    let t = (ean * (s - s0) + b * sdot) / s0;
    t.max(0.0)
}
