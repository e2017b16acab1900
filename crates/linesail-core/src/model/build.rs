//! The parts of [`Model::new`](super::Model::new), one constructor per sub-model: each
//! class's constants, the node masses, the time step and what refuses it, the loads'
//! run-on and filter, and the per-segment members and strengths. They take their
//! arithmetic in the order the model always has, so a case gives the same bits; the checks
//! that refuse a case run in the same order too, so a case with two faults names the same
//! one.

use super::tension::Elastic;
use super::{
    aero, bag, bending_transit_s, explicit_terms_stable, step_source, work, ClassConstants,
    MAX_STEPS,
};
use crate::case::Case;
use crate::error::CaseError;
use crate::num::{short, short_sig};
use crate::signal::ZeroPhaseLowPass;
use crate::table::{Axis, Table};
use crate::units::slug_from_lb;

impl ClassConstants {
    /// The suspension lines' class: the N lines as one bundle (MODEL.md section 2).
    pub(super) fn lines(case: &Case, b0: f64) -> Self {
        let l = &case.lines;
        let count = f64::from(l.count);
        let lambda = slug_from_lb(l.weight_lb_per_ft) * count;
        let s0 = l.length_ft / f64::from(l.nodes);
        ClassConstants {
            elastic: Elastic::new(count * l.rated_strength_lb / l.break_strain, lambda, s0, b0),
            lambda_slug_ft: lambda,
            width_ft: l.width_ft,
            count,
            normal_multiplier: count * aero::twist_factor(l.count) * aero::group_factor(l.count),
            bag_friction_lb: l.bag_friction_lb,
            normal_force: true,
            skin_friction: true,
        }
    }

    /// The canopy's class: one bundle of the canopy's cloth and its lines' continuation.
    pub(super) fn canopy(case: &Case, b0: f64) -> Self {
        let c = &case.canopy;
        let lambda = slug_from_lb(c.weight_lb) / c.length_ft;
        let s0 = c.length_ft / f64::from(c.nodes);
        ClassConstants {
            elastic: Elastic::new(c.total_strength_lb / c.break_strain, lambda, s0, b0),
            lambda_slug_ft: lambda,
            width_ft: c.bundle_width_ft,
            count: 1.0,
            normal_multiplier: 1.0,
            bag_friction_lb: c.bag_friction_lb,
            normal_force: c.normal_force,
            skin_friction: c.skin_friction,
        }
    }

    /// One segment's mass, slug.
    fn segment_mass_slug(&self) -> f64 {
        self.lambda_slug_ft * self.elastic.s0_ft
    }
}

/// The chain's masses (MODEL.md section 2).
pub(super) struct Masses {
    /// Nodes 0..=M, slug: node j carries segment j's mass, node 1 the riser's too; node 0
    /// (the forebody) and node M (the vent) none of the chain's.
    pub node_mass_slug: Vec<f64>,
    /// The whole chain, slug.
    pub chain_mass_slug: f64,
    /// The mass node k + 1 takes when it is released from segment k, slug: the whole
    /// riser's for k = 0, half a segment's otherwise.
    pub release_share_slug: Vec<f64>,
}

impl Masses {
    pub(super) fn new(
        line: &ClassConstants,
        canopy: &ClassConstants,
        n_lines: usize,
        m: usize,
    ) -> Self {
        let seg_mass = |i: usize| {
            if i < n_lines {
                line.segment_mass_slug()
            } else {
                canopy.segment_mass_slug()
            }
        };
        let mut node_mass_slug = vec![0.0; m + 1];
        for (j, mass) in node_mass_slug.iter_mut().enumerate().take(m).skip(1) {
            *mass = seg_mass(j);
        }
        node_mass_slug[1] += seg_mass(0);
        Self {
            node_mass_slug,
            chain_mass_slug: (0..m).map(seg_mass).sum(),
            release_share_slug: (0..m)
                .map(|k| {
                    if k == 0 {
                        seg_mass(0)
                    } else {
                        0.5 * seg_mass(k)
                    }
                })
                .collect(),
        }
    }
}

/// The time step, from the Courant rule or as given, and the run's step count (MODEL.md
/// section 6), each checked against what the integrator, the explicit terms and the body
/// bag's bridle allow.
pub(super) struct Stepping {
    /// The step, s.
    pub dt_s: f64,
    /// The step over the fastest wave or bending transit.
    pub courant: f64,
    /// Steps to t_end.
    pub steps: f64,
}

impl Stepping {
    pub(super) fn new(
        case: &Case,
        line: &ClassConstants,
        canopy: &ClassConstants,
        bag_body: Option<&bag::BagBody>,
    ) -> Result<Self, CaseError> {
        let b0 = case.solver.damping_b0;
        let l = &case.lines;
        let (lambda_l, s0_l, s0_c) = (
            line.lambda_slug_ft,
            line.elastic.s0_ft,
            canopy.elastic.s0_ft,
        );
        let ei = l.bending_stiffness_lb_ft2;
        let min_transit = bending_transit_s(ei, lambda_l, s0_l).into_iter().fold(
            line.elastic.transit_s().min(canopy.elastic.transit_s()),
            f64::min,
        );
        let limit = case
            .solver
            .integrator
            .courant_limit(b0)
            .expect("validated: a stable integrator");
        let (dt_s, courant) = match case.solver.dt_s {
            None => (case.solver.courant * min_transit, case.solver.courant),
            Some(dt) => {
                let courant = dt / min_transit;
                if courant > limit {
                    return Err(CaseError::invalid(
                        "solver.dt_s",
                        format!(
                            "{dt:e} s is courant {courant:.4} for this chain (fastest wave or bending transit {min_transit:.3e} s); {:?} integration at damping_b0 = {b0} is stable up to courant {limit:.4}, so dt_s <= {:.3e}",
                            case.solver.integrator,
                            limit * min_transit
                        ),
                    ));
                }
                (dt, courant)
            }
        };
        explicit_terms_stable(
            case,
            dt_s,
            line.elastic.transit_s(),
            bending_transit_s(ei, lambda_l, s0_l),
        )?;
        if let Some(tau) = bag_body.map(|b| b.bridle_time_scale_s()) {
            // omega dt <= 0.5: well inside the explicit step's limit of 2 for the mode.
            if dt_s > 0.5 * tau {
                return Err(CaseError::invalid(
                    "pilot.bridle_length_ft",
                    format!(
                        "the bridle's mode (time scale {tau:.3e} s from its stiffness, the pilot's and the empty bag's mass) needs a step <= {:.3e} s, and the step is {dt_s:.3e} s: make the bridle longer or more elastic, or the step smaller",
                        0.5 * tau
                    ),
                ));
            }
        }
        // Where the step comes from, for the messages that refuse it (made only for them).
        let step_from = || step_source(case.solver.dt_s, courant, min_transit, s0_l, s0_c);
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(CaseError::invalid(
                "solver.courant",
                format!(
                    "the step is {} s ({}): the lines' or canopy's stiffness, weight and length give no usable step",
                    short_sig(dt_s),
                    step_from()
                ),
            ));
        }
        let steps = (case.solver.t_end_s / dt_s * (1.0 - 1e-12)).ceil();
        if steps > MAX_STEPS as f64 {
            return Err(CaseError::invalid(
                "solver.t_end_s",
                format!(
                    "{} s needs {} steps of {} s (the step: {}); at most {MAX_STEPS} are allowed",
                    short(case.solver.t_end_s),
                    short_sig(steps),
                    short_sig(dt_s),
                    step_from()
                ),
            ));
        }
        Ok(Self {
            dt_s,
            courant,
            steps,
        })
    }
}

/// The loads' run-on past canopy stretch: the snatch window (docs/model/loads.md,
/// "Definitions") and its steps.
pub(super) struct RunOn {
    /// The window, s: as given, or twice the whole chain's wave transit.
    pub snatch_window_s: f64,
    /// Its steps.
    pub steps: f64,
}

impl RunOn {
    pub(super) fn new(
        case: &Case,
        line: &ClassConstants,
        canopy: &ClassConstants,
        step: &Stepping,
    ) -> Result<Self, CaseError> {
        let chain_transit_s = case.lines.length_ft / line.elastic.wave_speed_ft_s
            + case.canopy.length_ft / canopy.elastic.wave_speed_ft_s;
        let snatch_window_s = case.loads.snatch_window_s.unwrap_or(2.0 * chain_transit_s);
        let run_on = (snatch_window_s / step.dt_s).ceil();
        if step.steps + run_on > MAX_STEPS as f64 {
            let (field, what) = match case.loads.snatch_window_s {
                Some(_) => ("loads.snatch_window_s", String::new()),
                // The default window is derived: name what it came from.
                None => (
                    "solver.t_end_s",
                    " (the snatch window, by default twice the chain's wave transit from lines.length_ft and canopy.length_ft)".to_string(),
                ),
            };
            return Err(CaseError::invalid(
                field,
                format!(
                    "the snatch window{what} of {} s is {} steps of {} s past t_end's {}; at most {MAX_STEPS} steps in all",
                    short_sig(snatch_window_s),
                    short_sig(run_on),
                    short_sig(step.dt_s),
                    short_sig(step.steps)
                ),
            ));
        }
        Ok(Self {
            snatch_window_s,
            steps: run_on,
        })
    }
}

/// The run's work estimate, refused where it needs too much memory, or too much time
/// without `solver.allow_long`.
pub(super) fn work(
    case: &Case,
    step: &Stepping,
    run_on: &RunOn,
    m: usize,
) -> Result<work::Work, CaseError> {
    let work = work::Work::new(
        step.steps + run_on.steps,
        m + 1,
        step.dt_s,
        case.solver.t_end_s,
        case.solver.sample_interval_s,
        case.loads.filter_hz.is_some(),
    );
    work.check_memory()?;
    if !case.solver.allow_long {
        work.check_time()?;
    }
    Ok(work)
}

/// The telemetry filter the loads are read through, where the case asks for one.
pub(super) fn load_filter(case: &Case, dt_s: f64) -> Result<Option<ZeroPhaseLowPass>, CaseError> {
    let step_rate_hz = 1.0 / dt_s;
    let Some(hz) = case.loads.filter_hz else {
        return Ok(None);
    };
    ZeroPhaseLowPass::new(hz, step_rate_hz)
        .map(Some)
        .ok_or_else(|| {
            CaseError::invalid(
                "loads.filter_hz",
                format!(
                    "must be above 0 and under half the step rate ({:.0} Hz at dt = {dt_s:.3e} s), got {hz}",
                    0.5 * step_rate_hz
                ),
            )
        })
}

/// Each segment's strength (lb: the N lines' rated strength, or the canopy's total) and
/// members (N lines, or 1), for the margins.
pub(super) fn members(case: &Case, n_lines: usize, m: usize) -> (Vec<f64>, Vec<f64>) {
    let (l, c) = (&case.lines, &case.canopy);
    let strength_lb = (0..m)
        .map(|j| {
            if j < n_lines {
                l.rated_strength_lb * f64::from(l.count)
            } else {
                c.total_strength_lb
            }
        })
        .collect();
    let members = (0..m)
        .map(|j| if j < n_lines { f64::from(l.count) } else { 1.0 })
        .collect();
    (strength_lb, members)
}

/// The pilot parachute's drag area table and its scale, where its drag is on.
pub(super) fn pilot_cds(case: &Case) -> Option<(Table, f64)> {
    case.aero.pilot.then(|| {
        (
            Table::new(&case.pilot.cds_ft2_vs_mach, Axis::Linear).expect("validated: pilot table"),
            case.pilot.cds_scale,
        )
    })
}
