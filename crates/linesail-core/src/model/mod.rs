//! The model's constants, derived once from a case: node masses, segment stiffness and
//! damping, aerodynamic factors, the air, tie thresholds and the time step.

pub mod aero;
pub mod bag;
pub mod bending;
mod build;
pub mod lanes;
pub mod table_lanes;
pub mod tension;
pub mod ties;
pub mod work;

use crate::atmosphere::{self, Air};
use crate::case::{validate, Case, NodeLoad};
use crate::error::CaseError;
use crate::num::{short, short_sig};
use crate::table::Table;
use crate::units::{rad, slug_from_lb, G0_FT_S2};
use aero::Crossflow;
use glam::DVec2;
use tension::Elastic;

pub use crate::case::ON_NODE_FT;
pub use table_lanes::TableLanes;
/// The default line-sail threshold is s_L over this: the paper's segment at its 30 nodes.
pub const DEFAULT_SAIL_THRESHOLD_SEGMENTS: f64 = 30.0;
/// A segment shorter than this takes the direction of the one before it, ft.
pub const SHORT_SEGMENT_FT: f64 = 1e-9;
/// Most time steps one run may take.
pub const MAX_STEPS: u64 = 2_000_000_000;

/// Line or canopy: what a segment is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SegmentClass {
    /// Segments 0..n_L-1.
    Line,
    /// Segments n_L..M-1.
    Canopy,
}

/// Everything that differs between line and canopy segments.
#[derive(Debug, Clone, Copy)]
pub struct ClassConstants {
    /// Segment length, stiffness and damping.
    pub elastic: Elastic,
    /// Mass per foot of the whole bundle, slug/ft.
    pub lambda_slug_ft: f64,
    /// Width of one strip, ft (line width, or the canopy bundle's width).
    pub width_ft: f64,
    /// Number of strips: N for lines, 1 for the canopy.
    pub count: f64,
    /// N K_T K_LG for lines, 1 for the canopy.
    pub normal_multiplier: f64,
    /// Bag friction while a segment of this class pays out, lb.
    pub bag_friction_lb: f64,
    /// Crossflow normal force on.
    pub normal_force: bool,
    /// Skin friction on.
    pub skin_friction: bool,
}

/// The factors of a class's strip force (Eq. 8-14) that do not change along the chain:
/// the products [`Model::strip_force`] forms first, taken once per step in the same order,
/// so a step's loop gives the same bits as a strip-by-strip call.
#[derive(Debug, Clone, Copy)]
pub struct StripConstants {
    /// rho / 2, slug/ft^3.
    pub half_rho: f64,
    /// N K_T K_LG rho / 2 (lines) or rho / 2 (canopy), slug/ft^3.
    pub normal_per_area: f64,
    /// Strip width w, ft.
    pub width_ft: f64,
    /// A whole strip (s0 out of the bag).
    pub whole: StripPart,
    /// Number of strips N (1 for the canopy).
    pub count: f64,
    /// Crossflow normal force on.
    pub normal_force: bool,
    /// Skin friction on.
    pub skin_friction: bool,
}

/// The exposed part of one strip.
#[derive(Debug, Clone, Copy)]
pub struct StripPart {
    /// Exposed area w l, ft^2.
    pub area_ft2: f64,
    /// N K_T K_LG (rho/2) w l, slug/ft (rho/2 w l for the canopy).
    pub normal_factor: f64,
}

impl StripConstants {
    /// The part of a strip with `exposed_ft` of its length out of the bag.
    #[inline]
    pub fn part(&self, exposed_ft: f64) -> StripPart {
        let area = self.width_ft * exposed_ft;
        StripPart {
            area_ft2: area,
            normal_factor: self.normal_per_area * area,
        }
    }
}

/// Scratch of [`Model::strip_forces`], one entry per strip: the along-strip speed (ft/s),
/// the crossflow velocity and its magnitude (ft/s), and C_N (the Mach number it is read
/// at, until it is read).
#[derive(Debug, Clone, Default)]
pub struct StripWork {
    vt: Vec<f64>,
    vn: Vec<DVec2>,
    vn_mag: Vec<f64>,
    cn: Vec<f64>,
}

impl StripWork {
    fn resize(&mut self, n: usize) {
        if self.vt.len() < n {
            self.vt.resize(n, 0.0);
            self.vn.resize(n, DVec2::ZERO);
            self.vn_mag.resize(n, 0.0);
            self.cn.resize(n, 0.0);
        }
    }
}

/// The derived constants of one case. Built by [`Model::new`]; read-only during a run.
#[derive(Debug, Clone)]
pub struct Model {
    /// Line segments n_L (the skirt is node n_L).
    pub n_lines: usize,
    /// Canopy segments n_C.
    pub n_canopy: usize,
    /// Chain nodes M = n_L + n_C (the vent is node M).
    pub m: usize,
    /// Constants of line segments.
    pub line: ClassConstants,
    /// Constants of canopy segments.
    pub canopy: ClassConstants,
    /// Line length s_L, ft.
    pub line_length_ft: f64,
    /// Mass of chain node j, slug, for j = 1..M-1 (index 0 and M hold 0).
    pub node_mass_slug: Vec<f64>,
    /// Forebody mass, slug.
    pub forebody_mass_slug: f64,
    /// The forebody is held fixed (ground test stand).
    pub forebody_fixed: bool,
    /// Forebody drag area, ft^2 (0 with forebody aero off).
    pub forebody_cds_ft2: f64,
    /// Bag and pilot parachute mass without packed material, slug.
    pub bag_mass_slug: f64,
    /// Mass of all chain material, slug.
    pub chain_mass_slug: f64,
    /// Tension that must be exceeded before chain node j leaves the bag, lb (0..=M).
    pub tie_threshold_lb: Vec<f64>,
    /// Air at the release altitude.
    pub air: Air,
    /// Initial forebody velocity, ft/s.
    pub v0: DVec2,
    /// Unit deployment direction, aft along the forebody axis.
    pub deploy_dir: DVec2,
    /// Gravity, ft/s^2.
    pub gravity: DVec2,
    /// Aerodynamic loads on the chain are on.
    pub chain_aero: bool,
    /// The crossflow normal-force coefficient.
    pub crossflow: Crossflow,
    /// Skin-friction coefficient C_A.
    pub c_a: f64,
    /// Bag diameter for the crossflow Reynolds number, ft.
    pub bag_diameter_ft: f64,
    /// Pilot drag area against Mach, ft^2, times its scale; `None` with pilot aero off.
    pub pilot_cds: Option<(Table, f64)>,
    /// Ejection speed, ft/s.
    pub ejection_speed_ft_s: f64,
    /// Extraction stroke, ft.
    pub extraction_stroke_ft: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// The time step over the fastest segment's wave transit time.
    pub courant: f64,
    /// Steps to reach t_end.
    pub max_steps: u64,
    /// Sample spacing, s.
    pub sample_interval_s: f64,
    /// Integration scheme.
    pub integrator: crate::case::Integrator,
    /// How the chain's aerodynamic load is lumped onto nodes.
    pub node_load: NodeLoad,
    /// Bending stiffness of the line bundle EI, lb ft^2 (0: none).
    pub bending_ei_lb_ft2: f64,
    /// Hourglass damping of the lines' zigzag as a fraction of its critical damping
    /// (0: none).
    pub hourglass_damping: f64,
    /// Damping of the line nodes' odd-even mode as a fraction of its critical damping
    /// (0: none; docs/model/zigzag.md).
    pub zigzag_damping: f64,
    /// Overshoot past the bag that counts as line sail, ft.
    pub line_sail_threshold_ft: f64,
    /// Runaway guard: the speed relative to the forebody no body may exceed, ft/s (see
    /// [`runaway_speed_ft_s`]).
    pub runaway_speed_ft_s: f64,
    /// Snatch-load window after line stretch and after canopy stretch, s.
    pub snatch_window_s: f64,
    /// Steps the run goes on past canopy stretch to fill that window (loads only).
    pub run_on_steps: u64,
    /// The run's estimated cost, checked against the limits before it starts.
    pub work: work::Work,
    /// The telemetry filter over the step-by-step tensions, if the case asks for one.
    pub load_filter: Option<crate::signal::ZeroPhaseLowPass>,
    /// Its cut-off, Hz.
    pub filter_hz: Option<f64>,
    /// Strength of each segment 0..M-1, lb: the lines' rated strength times their count,
    /// the canopy's total strength.
    pub strength_lb: Vec<f64>,
    /// Lines per segment 0..M-1 (the line count, 1 for the canopy), for the per-line load.
    pub members: Vec<f64>,
    /// How material leaves the bag.
    pub payout: crate::case::Payout,
    /// Continuous payout: the mass node k hands to node k+1 when it is released, slug (the
    /// whole riser for k = 0, half of segment k after).
    pub release_share_slug: Vec<f64>,
    /// The bag as a body (`bag.model: body`), `None` for MODEL.md's point bag.
    pub bag_body: Option<bag::BagBody>,
    /// The pilot's filling time, s (0: open at t = 0).
    pub pilot_fill_time_s: f64,
    /// The bag's own drag area, ft^2 (0 with pilot aero off).
    pub bag_cds_ft2: f64,
}

/// Factor of the runaway bound over the fastest credible relative speed.
pub const RUNAWAY_FACTOR: f64 = 2.0;

/// The runaway guard's bound on any body's speed relative to the forebody, ft/s:
/// [`RUNAWAY_FACTOR`] times `V0 + v_e + max(c eps_break)`. Relative to the forebody the air
/// streams aft at V0, and drag can only bring a body toward the air's speed; the bag was
/// thrown at v_e; and a segment snapping taut gives its end at most the particle speed of a
/// strain wave at the breaking strain, c eps_break. A body past twice their sum is moved by
/// no force of the model, only by a numerical runaway (MODEL.md section 6). Healthy runs of
/// the built-in cases at 1x to 16x nodes reach at most 0.86 of the sum, 43 % of the bound
/// (docs/model/runaway.md).
pub fn runaway_speed_ft_s(v0_ft_s: f64, ejection_ft_s: f64, snap_ft_s: f64) -> f64 {
    RUNAWAY_FACTOR * (v0_ft_s + ejection_ft_s + snap_ft_s)
}

/// The largest Courant number (on the line segments' wave transit) at which hourglass
/// damping of fraction `zeta` is stable: the zigzag's decay rate 4 c_j / m times dt must stay
/// under 2, with c_j = zeta sqrt(T lambda), m = lambda s0 and sqrt(T / lambda) under the
/// axial wave speed c (strain under 1), so dt <= s0 / (2 zeta c) suffices.
pub fn hourglass_courant_limit(zeta: f64) -> f64 {
    if zeta > 0.0 {
        1.0 / (2.0 * zeta)
    } else {
        f64::INFINITY
    }
}

/// The bending, hourglass and zigzag forces are explicit under every integrator (the
/// implicit step takes only the tensions implicitly), so their own limits hold for all of
/// them: dt under the bending mode's time scale (undamped, omega dt <= 2) and under
/// [`hourglass_courant_limit`] of the line transit, taken at the sum of the two damping
/// fractions: both damp the same odd-even mode, each at a rate 4 c / m with c its fraction
/// of sqrt(T lambda) (docs/model/zigzag.md). The error names `solver.dt_s` when the case
/// fixes the step, else `solver.courant`.
fn explicit_terms_stable(
    case: &Case,
    dt_s: f64,
    line_transit_s: f64,
    bending_s: Option<f64>,
) -> Result<(), CaseError> {
    let field = if case.solver.dt_s.is_some() {
        "solver.dt_s"
    } else {
        "solver.courant"
    };
    let zeta = case.lines.hourglass_damping;
    let zigzag = case.lines.zigzag_damping;
    let limit = hourglass_courant_limit(zeta + zigzag);
    if dt_s / line_transit_s > limit {
        let which = match (zeta > 0.0, zigzag > 0.0) {
            (true, false) => format!(
                "lines.hourglass_damping = {zeta} is explicit and stable up to courant {limit:.4} (1 / (2 x the fraction))"
            ),
            (false, _) => format!(
                "lines.zigzag_damping = {zigzag} is explicit and stable up to courant {limit:.4} (1 / (2 x the fraction))"
            ),
            (true, true) => format!(
                "lines.hourglass_damping = {zeta} and lines.zigzag_damping = {zigzag} damp the same mode, explicitly, and are stable together up to courant {limit:.4} (1 / (2 x their sum))"
            ),
        };
        return Err(CaseError::invalid(
            field,
            format!(
                "a step of {dt_s:.3e} s is courant {:.4} on the line segments; {which}, so the step must be <= {:.3e} s",
                dt_s / line_transit_s,
                limit * line_transit_s
            ),
        ));
    }
    if let Some(tau) = bending_s.filter(|&tau| dt_s > tau) {
        return Err(CaseError::invalid(
            field,
            format!(
                "a step of {dt_s:.3e} s is past the bending mode's time scale {tau:.3e} s (lines.bending_stiffness_lb_ft2 = {} is explicit under every integrator), so the step must be <= {tau:.3e} s",
                case.lines.bending_stiffness_lb_ft2
            ),
        ));
    }
    Ok(())
}

/// Where a case's step comes from, in words, for the messages that refuse it: its fixed
/// `solver.dt_s`, or the Courant number times the chain's fastest transit.
#[cold]
#[inline(never)]
fn step_source(dt_s: Option<f64>, courant: f64, transit_s: f64, s0_l: f64, s0_c: f64) -> String {
    match dt_s {
        Some(_) => "solver.dt_s".to_string(),
        None => format!(
            "solver.courant {} x the chain's fastest transit, {} s over a {} ft line segment (lines.length_ft / lines.nodes) or a {} ft canopy segment",
            short(courant),
            short_sig(transit_s),
            short_sig(s0_l),
            short_sig(s0_c)
        ),
    }
}

/// The time scale of the bending stiffness's highest mode on a chain of segment `s0_ft`,
/// s: s0^2 / (2 sqrt(EI / lambda)), so that its frequency is 2 / (this), like an axial
/// mode's 2 c / s0. `None` without bending stiffness.
pub fn bending_transit_s(ei_lb_ft2: f64, lambda_slug_ft: f64, s0_ft: f64) -> Option<f64> {
    (ei_lb_ft2 > 0.0).then(|| s0_ft * s0_ft / (2.0 * (ei_lb_ft2 / lambda_slug_ft).sqrt()))
}

impl Model {
    /// Derives the model of a case, validating it first.
    pub fn new(case: &Case) -> Result<Self, CaseError> {
        validate(case)?;
        let b0 = case.solver.damping_b0;
        let n_lines = case.lines.nodes as usize;
        let m = n_lines + case.canopy.nodes as usize;
        let air = atmosphere::at_altitude_ft(case.flight.altitude_ft);
        let (l, c) = (&case.lines, &case.canopy);
        let line = ClassConstants::lines(case, b0);
        let canopy = ClassConstants::canopy(case, b0);
        let masses = build::Masses::new(&line, &canopy, n_lines, m);
        let bag_body = bag::BagBody::new(case);
        let step = build::Stepping::new(case, &line, &canopy, bag_body.as_ref())?;
        let dt_s = step.dt_s;
        let run_on = build::RunOn::new(case, &line, &canopy, &step)?;
        let work = build::work(case, &step, &run_on, m)?;
        let load_filter = build::load_filter(case, dt_s)?;
        let (strength_lb, members) = build::members(case, n_lines, m);
        let alpha = rad(case.flight.aoa_deg);
        let speed = if case.forebody.fixed {
            0.0
        } else {
            case.flight.mach * air.a_ft_s
        };
        let snap_ft_s = (line.elastic.wave_speed_ft_s * l.break_strain)
            .max(canopy.elastic.wave_speed_ft_s * c.break_strain);
        Ok(Self {
            n_lines,
            n_canopy: m - n_lines,
            m,
            c_a: aero::skin_friction_coefficient(
                case.aero.skin_friction.c_a0(),
                air.rho_slug_ft3,
                air.a_ft_s,
                l.length_ft,
                air.mu_slug_ft_s,
            ),
            line,
            canopy,
            line_length_ft: l.length_ft,
            node_mass_slug: masses.node_mass_slug,
            forebody_mass_slug: slug_from_lb(case.forebody.weight_lb),
            forebody_fixed: case.forebody.fixed,
            forebody_cds_ft2: if case.aero.forebody {
                case.forebody.cds_ft2
            } else {
                0.0
            },
            bag_mass_slug: slug_from_lb(match bag_body {
                Some(_) => case.bag.weight_lb - case.pilot.weight_lb,
                None => case.bag.weight_lb,
            }),
            chain_mass_slug: masses.chain_mass_slug,
            tie_threshold_lb: ties::tie_thresholds(&case.ties, l.length_ft, n_lines, m),
            air,
            v0: DVec2::new(speed, 0.0),
            deploy_dir: DVec2::new(-alpha.cos(), -alpha.sin()),
            gravity: if case.flight.gravity {
                DVec2::new(0.0, -G0_FT_S2)
            } else {
                DVec2::ZERO
            },
            chain_aero: case.aero.chain,
            crossflow: Crossflow::new(&case.aero),
            bag_diameter_ft: case.bag.diameter_ft,
            pilot_cds: build::pilot_cds(case),
            ejection_speed_ft_s: case.bag.ejection_speed_ft_s,
            extraction_stroke_ft: case.bag.extraction_stroke_ft,
            dt_s,
            courant: step.courant,
            max_steps: step.steps as u64,
            sample_interval_s: case.solver.sample_interval_s,
            integrator: case.solver.integrator,
            node_load: case.aero.node_load,
            bending_ei_lb_ft2: l.bending_stiffness_lb_ft2,
            hourglass_damping: l.hourglass_damping,
            zigzag_damping: l.zigzag_damping,
            line_sail_threshold_ft: l
                .line_sail_threshold_ft
                .unwrap_or(l.length_ft / DEFAULT_SAIL_THRESHOLD_SEGMENTS),
            runaway_speed_ft_s: runaway_speed_ft_s(speed, case.bag.ejection_speed_ft_s, snap_ft_s),
            snatch_window_s: run_on.snatch_window_s,
            run_on_steps: run_on.steps as u64,
            work,
            load_filter,
            filter_hz: case.loads.filter_hz,
            strength_lb,
            members,
            payout: case.bag.payout,
            release_share_slug: masses.release_share_slug,
            bag_body,
            pilot_fill_time_s: case.pilot.fill_time_s,
            bag_cds_ft2: if case.aero.pilot {
                case.bag.cds_ft2
            } else {
                0.0
            },
        })
    }

    /// The class of segment i (0..M-1).
    #[inline]
    pub fn class_of(&self, segment: usize) -> SegmentClass {
        if segment < self.n_lines {
            SegmentClass::Line
        } else {
            SegmentClass::Canopy
        }
    }

    /// The constants of segment i's class.
    #[inline]
    pub fn constants(&self, segment: usize) -> &ClassConstants {
        match self.class_of(segment) {
            SegmentClass::Line => &self.line,
            SegmentClass::Canopy => &self.canopy,
        }
    }

    /// Pilot drag area at Mach `mach`, ft^2.
    pub fn pilot_cds_ft2(&self, mach: f64) -> f64 {
        self.pilot_cds
            .as_ref()
            .map_or(0.0, |(t, scale)| t.eval(mach) * scale)
    }

    /// Pilot drag area at Mach `mach` and time `t_s`, ft^2: while it fills
    /// (`pilot.fill_time_s`), a linear ramp from 0 to the table's, so that at t = 0 the
    /// bag's own drag (`bag.cds_ft2`) is all the drag there is.
    pub fn pilot_cds_at(&self, mach: f64, t_s: f64) -> f64 {
        let open = self.pilot_cds_ft2(mach);
        if t_s >= self.pilot_fill_time_s {
            return open;
        }
        open * (t_s / self.pilot_fill_time_s)
    }

    /// Aerodynamic force on a strip of `class` with `exposed_ft` of its length out, moving
    /// at `v` (ft/s, relative to the still air) along unit direction `t` (Eq. 8-14), lb:
    /// the crossflow normal force -(N K_T K_LG) (rho/2) w l C_N |v_n| v_n, C_N read at the
    /// crossflow (or full) Mach number and, if on, scaled by the Reynolds factor of
    /// rho |v_n| d_bag / mu; and the skin friction -(rho/2) v_t |v_t| N 2 w l C_A t.
    #[inline]
    pub fn strip_force(
        &self,
        class: &ClassConstants,
        v: DVec2,
        t: DVec2,
        exposed_ft: f64,
    ) -> DVec2 {
        let strip = self.strip_constants(class);
        self.strip_force_of(&strip, strip.part(exposed_ft), v, t)
    }

    /// The factors of [`Model::strip_force`] that are the same for every whole strip of
    /// `class`, for a step's loop over the chain.
    #[inline]
    pub fn strip_constants(&self, class: &ClassConstants) -> StripConstants {
        let half_rho = 0.5 * self.air.rho_slug_ft3;
        let normal_per_area = class.normal_multiplier * half_rho;
        let area = class.width_ft * class.elastic.s0_ft;
        StripConstants {
            half_rho,
            normal_per_area,
            width_ft: class.width_ft,
            whole: StripPart {
                area_ft2: area,
                normal_factor: normal_per_area * area,
            },
            count: class.count,
            normal_force: class.normal_force,
            skin_friction: class.skin_friction,
        }
    }

    /// [`Model::strip_force`] from a class's [`StripConstants`] and the exposed part's
    /// [`StripPart`].
    #[inline(always)]
    pub fn strip_force_of(
        &self,
        strip: &StripConstants,
        part: StripPart,
        v: DVec2,
        t: DVec2,
    ) -> DVec2 {
        let speed2 = v.length_squared();
        if speed2 == 0.0 {
            return DVec2::ZERO;
        }
        let air = &self.air;
        let half_rho = strip.half_rho;
        let vt = v.dot(t);
        let mut f = DVec2::ZERO;
        if strip.normal_force {
            let vn = v - vt * t;
            let vn_mag = vn.length();
            let re_n = if self.crossflow.uses_reynolds() {
                air.rho_slug_ft3 * vn_mag * self.bag_diameter_ft / air.mu_slug_ft_s
            } else {
                0.0
            };
            let cn =
                self.crossflow
                    .coefficient_of_speed2(vn_mag / air.a_ft_s, speed2, air.a_ft_s, re_n);
            f -= part.normal_factor * cn * vn_mag * vn;
        }
        if strip.skin_friction {
            f -= half_rho * vt * vt.abs() * strip.count * 2.0 * part.area_ft2 * self.c_a * t;
        }
        f
    }

    /// [`Model::strip_force_of`] of a run of strips of one class and part: `out[i]` the
    /// force on a strip moving at `v[i]` along `t[i]`. The same operations in the same order
    /// as strip by strip, taken in passes so that all but the table lookups run several
    /// strips at once.
    #[inline(always)]
    pub fn strip_forces(
        &self,
        strip: &StripConstants,
        part: StripPart,
        v: &[DVec2],
        t: &[DVec2],
        work: &mut StripWork,
        out: &mut [DVec2],
    ) {
        let n = v.len();
        let (t, out) = (&t[..n], &mut out[..n]);
        if !strip.normal_force && !strip.skin_friction {
            out.fill(DVec2::ZERO);
            return;
        }
        work.resize(n);
        let StripWork { vt, vn, vn_mag, cn } = work;
        let (vt, vn, vn_mag, cn) = (&mut vt[..n], &mut vn[..n], &mut vn_mag[..n], &mut cn[..n]);
        let air = &self.air;
        let crossflow = &self.crossflow;
        let freestream = crossflow.reads_freestream();
        lanes::in_lanes!(n, |i, W| lanes::velocities::<W>(
            &v[i..],
            &t[i..],
            air.a_ft_s,
            freestream,
            &mut vt[i..],
            &mut vn[i..],
            &mut vn_mag[i..],
            &mut cn[i..],
        ));
        if strip.normal_force {
            // Crossflow::coefficient_of_speed2 in passes: the table read at every Mach
            // number at once, its scale, then the Reynolds factor.
            crossflow.mach_table().eval_each(cn);
            let scale = crossflow.scale();
            for c in cn.iter_mut() {
                *c *= scale;
            }
            if crossflow.uses_reynolds() {
                for i in 0..n {
                    let re_n =
                        air.rho_slug_ft3 * vn_mag[i] * self.bag_diameter_ft / air.mu_slug_ft_s;
                    cn[i] = crossflow.with_reynolds(cn[i], vn_mag[i] / air.a_ft_s, re_n);
                }
            }
        }
        let factors = lanes::ForceFactors {
            normal: strip.normal_force,
            friction: strip.skin_friction,
            normal_factor: part.normal_factor,
            half_rho: strip.half_rho,
            count: strip.count,
            area_ft2: part.area_ft2,
            c_a: self.c_a,
        };
        lanes::in_lanes!(n, |i, W| lanes::forces::<W>(
            &factors,
            &v[i..],
            &t[i..],
            &vt[i..],
            &vn[i..],
            &vn_mag[i..],
            &cn[i..],
            &mut out[i..],
        ));
    }

    /// Unstretched line segment length s0_L, ft.
    pub fn line_segment_ft(&self) -> f64 {
        self.line.elastic.s0_ft
    }
}
