//! Aerodynamic laws of the chain (Eq. 8-14) and of the bodies.

use super::TableLanes;
use crate::case::{Aero, CrossflowMach};
use crate::table::{Axis, Table};
use glam::DVec2;

/// Line twist factor K_T = (2/N) sum_{i=1..floor(N/2)} cos(pi i / N) (Eq. 11).
pub fn twist_factor(n_lines: u32) -> f64 {
    let n = f64::from(n_lines);
    let sum: f64 = (1..=n_lines / 2)
        .map(|i| (std::f64::consts::PI * f64::from(i) / n).cos())
        .sum();
    2.0 / n * sum
}

/// Line group (shadow) factor K_LG = (N + 1) / (2N) (Eq. 12).
pub fn group_factor(n_lines: u32) -> f64 {
    let n = f64::from(n_lines);
    (n + 1.0) / (2.0 * n)
}

/// Skin-friction coefficient C_A = c_A0 / (rho a s_L / mu)^0.2 (Eq. 14).
pub fn skin_friction_coefficient(c_a0: f64, rho: f64, a: f64, s_l: f64, mu: f64) -> f64 {
    c_a0 / (rho * a * s_l / mu).powf(0.2)
}

/// Start and end of the crossflow Mach range over which the drag-crisis factor fades to 1.
pub const REYNOLDS_BLEND_MACH: (f64, f64) = (0.3, 0.5);

/// The crossflow normal-force coefficient C_N as a function of Mach (and optionally the
/// crossflow Reynolds number).
#[derive(Debug, Clone)]
pub struct Crossflow {
    mach_table: Table,
    /// The Mach table laid out for the packed step, where it has a lookup index on a
    /// linear axis.
    mach_lanes: Option<TableLanes>,
    /// flat_plate_cd / (the Mach table's first value).
    scale: f64,
    /// The Mach table's first value: the subcritical cylinder drag the Reynolds table is
    /// divided by.
    reference_cd: f64,
    reynolds: Option<Table>,
    read_at: CrossflowMach,
}

impl Crossflow {
    /// From the case's aero section (already validated).
    pub fn new(aero: &Aero) -> Self {
        let mach_table = Table::new(&aero.cylinder_cd_vs_mach, Axis::Linear)
            .expect("validated: crossflow Mach table");
        let reference_cd = mach_table.first_y();
        let reynolds = aero.reynolds_factor.then(|| {
            Table::new(&aero.cylinder_cd_vs_reynolds, Axis::Log10)
                .expect("validated: Reynolds table")
        });
        Self {
            scale: aero.flat_plate_cd / reference_cd,
            mach_lanes: TableLanes::of(&mach_table),
            mach_table,
            reference_cd,
            reynolds,
            read_at: aero.crossflow_mach,
        }
    }

    /// C_N from the Mach table at crossflow Mach `m_n` and full Mach `m`, times the Reynolds
    /// factor at `re_n` when that is on.
    #[inline]
    pub fn coefficient(&self, m_n: f64, m: f64, re_n: f64) -> f64 {
        let m_read = match self.read_at {
            CrossflowMach::Normal => m_n,
            CrossflowMach::Freestream => m,
        };
        let mut c = self.mach_table.eval(m_read) * self.scale;
        if let Some(re) = &self.reynolds {
            c *= self.reynolds_factor(re, m_n, re_n);
        }
        c
    }

    /// [`Crossflow::coefficient`] from the squared full speed (ft^2/s^2) and the speed of
    /// sound (ft/s): the full Mach number is only formed when the table is read at it.
    #[inline(always)]
    pub fn coefficient_of_speed2(&self, m_n: f64, speed2: f64, a_ft_s: f64, re_n: f64) -> f64 {
        let c = self.mach_table.eval(self.mach_read(m_n, speed2, a_ft_s)) * self.scale;
        self.with_reynolds(c, m_n, re_n)
    }

    /// The Mach number the table is read at: the crossflow's `m_n`, or the full speed's
    /// (from its square, ft^2/s^2, and the speed of sound, ft/s).
    #[inline(always)]
    pub fn mach_read(&self, m_n: f64, speed2: f64, a_ft_s: f64) -> f64 {
        match self.read_at {
            CrossflowMach::Normal => m_n,
            CrossflowMach::Freestream => speed2.sqrt() / a_ft_s,
        }
    }

    /// Whether the table is read at the full speed's Mach number (`crossflow_mach:
    /// freestream`) rather than the crossflow's.
    pub fn reads_freestream(&self) -> bool {
        self.read_at == CrossflowMach::Freestream
    }

    /// The Mach table (before its scale).
    pub fn mach_table(&self) -> &Table {
        &self.mach_table
    }

    /// The Mach table laid out for a lookup of several x at once, where it has one.
    pub fn mach_lanes(&self) -> Option<&TableLanes> {
        self.mach_lanes.as_ref()
    }

    /// flat_plate_cd over the Mach table's first value: the Mach table's factor.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// `c` times the Reynolds factor at crossflow Mach `m_n` and Reynolds number `re_n`
    /// when that is on, else `c`.
    #[inline(always)]
    pub fn with_reynolds(&self, c: f64, m_n: f64, re_n: f64) -> f64 {
        match &self.reynolds {
            Some(re) => c * self.reynolds_factor(re, m_n, re_n),
            None => c,
        }
    }

    fn reynolds_factor(&self, table: &Table, m_n: f64, re_n: f64) -> f64 {
        let raw = table.eval(re_n) / self.reference_cd;
        let (lo, hi) = REYNOLDS_BLEND_MACH;
        let w = ((m_n - lo) / (hi - lo)).clamp(0.0, 1.0);
        raw + (1.0 - raw) * w
    }

    /// Whether the Reynolds factor is on (callers skip computing Re_n otherwise).
    pub fn uses_reynolds(&self) -> bool {
        self.reynolds.is_some()
    }
}

/// Drag force -(rho/2) |v| v CDS, lb.
#[inline]
pub fn drag(rho: f64, v: DVec2, cds_ft2: f64) -> DVec2 {
    -0.5 * rho * v.length() * cds_ft2 * v
}
