//! The bag as a body (`bag.model: body`, docs/model/bag.md): a rigid cylinder in the plane
//! with a mouth at its forward end, the pilot parachute on a bridle at its back end, a length
//! that follows the packed material out, and the capstan law of the line over the mouth's lip.

use crate::case::{AfterCanopyStretch, Case};
use crate::units::slug_from_lb;
use glam::DVec2;

use super::tension::Elastic;

/// The constants of a body bag, derived once from a case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BagBody {
    /// The empty bag's mass (`bag.weight_lb` less the pilot's), slug.
    pub empty_mass_slug: f64,
    /// The pilot parachute's mass, slug (`pilot.weight_lb`).
    pub pilot_mass_slug: f64,
    /// Its inverse, 1/slug.
    pub pilot_inverse_mass: f64,
    /// Bag diameter D, ft (`bag.diameter_ft`).
    pub diameter_ft: f64,
    /// Length of packed material per slug of it, ft/slug: a cylinder of diameter D at the
    /// packing density, g0 / (density pi D^2 / 4).
    pub length_per_slug_ft: f64,
    /// Length of the empty bag, ft: half its diameter, the folded cloth and the pilot's
    /// pack (a bag never shrinks to a point, so its mouth keeps a lever arm).
    pub empty_length_ft: f64,
    /// The bag's own drag area, ft^2 (`bag.cds_ft2`).
    pub cds_ft2: f64,
    /// Friction coefficient of the line over the mouth's lip (`bag.lip_friction`).
    pub lip_friction: f64,
    /// The crossflow load along the bag (`bag.crossflow: cylinder`, with the pilot's and
    /// bag's aerodynamics on).
    pub crossflow: bool,
    /// The bridle, one elastic and damped member: rest length `pilot.bridle_length_ft`,
    /// stiffness times length EA = strength / elongation (lb), and damping B (lb s) at the
    /// chain's fraction B0 of the critical damping of the pilot and the empty bag on it.
    pub bridle: Elastic,
    /// What happens at canopy stretch.
    pub after_canopy_stretch: AfterCanopyStretch,
    /// `bag.exit_velocity: mouth`: packed material leaves with the mouth's velocity, not
    /// the centre's.
    pub exit_at_mouth: bool,
}

impl BagBody {
    /// The body bag of a case, `None` for a point bag.
    pub fn new(case: &Case) -> Option<Self> {
        if case.bag.model != crate::case::BagModel::Body {
            return None;
        }
        let (b, p) = (&case.bag, &case.pilot);
        let pilot = slug_from_lb(p.weight_lb);
        let empty = slug_from_lb(b.weight_lb - p.weight_lb);
        let area = std::f64::consts::FRAC_PI_4 * b.diameter_ft * b.diameter_ft;
        let ea = p.bridle_strength_lb / p.bridle_elongation;
        let s0 = p.bridle_length_ft;
        let reduced = pilot * empty / (pilot + empty);
        // Critical damping of the bridle's mode, 2 sqrt(k m), with k = EA / s0; the law
        // T = (EA (s - s0) + B sdot) / s0 takes B = s0 times the damping coefficient.
        let damping = 2.0 * case.solver.damping_b0 * (ea / s0 * reduced).sqrt();
        Some(Self {
            empty_mass_slug: empty,
            pilot_mass_slug: pilot,
            pilot_inverse_mass: 1.0 / pilot,
            diameter_ft: b.diameter_ft,
            length_per_slug_ft: crate::units::G0_FT_S2 / (b.packing_density_lb_ft3 * area),
            empty_length_ft: 0.5 * b.diameter_ft,
            cds_ft2: b.cds_ft2,
            lip_friction: b.lip_friction,
            crossflow: b.crossflow == crate::case::BagCrossflow::Cylinder && case.aero.pilot,
            bridle: Elastic {
                s0_ft: s0,
                ean_lb: ea,
                b_lb_s: damping * s0,
                wave_speed_ft_s: f64::INFINITY,
            },
            after_canopy_stretch: p.after_canopy_stretch,
            exit_at_mouth: b.exit_velocity == crate::case::ExitVelocity::Mouth,
        })
    }

    /// The bag's length with `bag_mass_slug` in it (the empty bag and what is packed), ft.
    #[inline]
    pub fn length_ft(&self, bag_mass_slug: f64) -> f64 {
        self.empty_length_ft
            + (bag_mass_slug - self.empty_mass_slug).max(0.0) * self.length_per_slug_ft
    }

    /// Moment of inertia about the bag's centre across its axis, slug ft^2: a solid
    /// cylinder of mass `mass_slug`, diameter D and length `length_ft`, m (D^2/16 + L^2/12).
    #[inline]
    pub fn inertia_slug_ft2(&self, mass_slug: f64, length_ft: f64) -> f64 {
        mass_slug * (self.diameter_ft * self.diameter_ft / 16.0 + length_ft * length_ft / 12.0)
    }

    /// The capstan ratio exp(mu phi) of tension outside over restraint inside, where
    /// cos phi = `cos_wrap`, phi the angle between the leaving segment and the mouth's axis.
    #[inline(never)]
    pub fn capstan(&self, cos_wrap: f64) -> f64 {
        capstan(self.lip_friction, cos_wrap)
    }

    /// The time scale of the bridle's mode, s: 1 / omega, omega = sqrt(k / m) with k =
    /// EA / s0 and m the reduced mass of the pilot and the empty bag. The explicit step
    /// must stay well under it.
    pub fn bridle_time_scale_s(&self) -> f64 {
        let reduced = self.pilot_mass_slug * self.empty_mass_slug
            / (self.pilot_mass_slug + self.empty_mass_slug);
        (reduced * self.bridle.s0_ft / self.bridle.ean_lb).sqrt()
    }
}

/// Two-point Gauss-Legendre on each half of the bag, as fractions of the half length from
/// the centre, with their weights (of the half length): exact for a load that is a cubic
/// in the position on each half, such as |omega s| omega s of a pure turn.
const HALF_GAUSS: [(f64, f64); 4] = [
    (-0.788_675_134_594_812_9, 0.5),
    (-0.211_324_865_405_187_1, 0.5),
    (0.211_324_865_405_187_1, 0.5),
    (0.788_675_134_594_812_9, 0.5),
];

/// The crossflow load on a cylinder of diameter `diameter_ft` and length `length_ft` in
/// `air` with its centre moving at `v` (ft/s, relative to the still air), axis `e` and rate
/// `omega` (rad/s): the force (lb) and the moment about the centre (lb ft) of the normal
/// load -(rho/2) c_d(M_n) D |v_n| v_n per foot, v_n the part of a point's velocity across
/// the axis, read at its crossflow Mach number |v_n| / a in the cylinder table.
#[inline(never)]
pub fn crossflow_load(
    air: &crate::atmosphere::Air,
    table: &crate::table::Table,
    diameter_ft: f64,
    length_ft: f64,
    v: DVec2,
    e: DVec2,
    omega: f64,
) -> (DVec2, f64) {
    let (rho, a_ft_s) = (air.rho_slug_ft3, air.a_ft_s);
    let half = 0.5 * length_ft;
    let perp = e.perp();
    let (mut force, mut moment) = (DVec2::ZERO, 0.0);
    for (x, w) in HALF_GAUSS {
        let s = x * half;
        let vn = (v + omega * s * perp).dot(perp);
        let speed = vn.abs();
        let per_ft = -0.5 * rho * table.eval(speed / a_ft_s) * diameter_ft * speed * vn;
        let f = (w * half * per_ft) * perp;
        force += f;
        moment += cross(s * e, f);
    }
    (force, moment)
}

/// The capstan (Euler-Eytelwein) ratio exp(mu phi), phi = acos(`cos_wrap`) in 0..=pi.
#[inline]
pub fn capstan(mu: f64, cos_wrap: f64) -> f64 {
    if mu <= 0.0 {
        return 1.0;
    }
    (mu * cos_wrap.clamp(-1.0, 1.0).acos()).exp()
}

/// The bag's axis at attitude `angle_rad`: the unit vector from the mouth to the back,
/// where the bridle pulls.
#[inline]
pub fn axis(angle_rad: f64) -> DVec2 {
    DVec2::from_angle(angle_rad)
}

/// The planar cross product r x f (the z component), for a torque, lb ft.
#[inline]
pub fn cross(r: DVec2, f: DVec2) -> f64 {
    r.x * f.y - r.y * f.x
}
