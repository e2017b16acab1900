//! Range checks on a case, each naming its field and what is allowed.

use super::Case;
use crate::error::CaseError;
use crate::num::short;
use crate::table::{Axis, Table};

/// Most nodes a chain class may have: far past any useful refinement, short of exhausting
/// memory in the timeline.
pub const MAX_NODES: u32 = 5000;

/// Most suspension lines a case may have: past any parachute's (the largest have a few
/// hundred), short of the twist factor's sum over them taking seconds.
pub const MAX_LINES: u32 = 1000;

/// Most ties a case may have, placed by spacing or listed: far more than the nodes that hold
/// them, short of a list that exhausts memory.
pub const MAX_TIES: usize = 10_000;

/// The values a numeric field allows: from `min` to `max`, each end in or out. Integer
/// fields (counts) allow the whole numbers in it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest value (or the bound above it, when `min_open`).
    pub min: f64,
    /// Whether `min` itself is refused.
    pub min_open: bool,
    /// Largest value allowed.
    pub max: f64,
    /// Whether the field is a count (u32).
    pub integer: bool,
}

impl Range {
    const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            min_open: false,
            max,
            integer: false,
        }
    }
    const fn above(min: f64, max: f64) -> Self {
        Self {
            min,
            min_open: true,
            max,
            integer: false,
        }
    }
    const fn count(min: f64, max: f64) -> Self {
        Self {
            min,
            min_open: false,
            max,
            integer: true,
        }
    }

    /// Whether `v` is in the range (a NaN never is).
    pub fn contains(&self, v: f64) -> bool {
        let low = if self.min_open {
            v > self.min
        } else {
            v >= self.min
        };
        low && v <= self.max && (!self.integer || v.fract() == 0.0)
    }
}

impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (lo, hi) = (short(self.min), short(self.max));
        if self.integer {
            write!(f, "an integer from {lo} to {hi}")
        } else if self.min_open {
            write!(f, "> {lo} and <= {hi}")
        } else {
            write!(f, "between {lo} and {hi}")
        }
    }
}

/// A numeric field of a case and what it allows. [`LIMITS`] lists every one; `--set`'s
/// and the RON reader's messages, the docs' table of limits (docs/guide/cases.md) and the
/// property tests read it.
#[derive(Debug, Clone, Copy)]
pub struct Limit {
    /// The field's path, as `--set` takes it.
    pub path: &'static str,
    /// The field's unit ("" for none).
    pub unit: &'static str,
    /// What it allows.
    pub range: Range,
    /// Reads the field (`None` for an optional field that is unset).
    pub get: fn(&Case) -> Option<f64>,
}

/// A field's value as a real number, for [`Limit::get`] (counts are u32).
trait Real {
    fn real(self) -> f64;
}

impl Real for f64 {
    fn real(self) -> f64 {
        self
    }
}

impl Real for u32 {
    fn real(self) -> f64 {
        f64::from(self)
    }
}

/// One [`Limit`]: its path and its accessor made from the same field, so that they cannot
/// disagree; `opt` for an optional field.
macro_rules! limit {
    ($sec:ident . $field:ident, $unit:literal, $kind:ident($($arg:expr),*)) => {
        Limit {
            path: concat!(stringify!($sec), ".", stringify!($field)),
            unit: $unit,
            range: Range::$kind($($arg),*),
            get: |c| Some(Real::real(c.$sec.$field)),
        }
    };
    (opt $sec:ident . $field:ident, $unit:literal, $kind:ident($($arg:expr),*)) => {
        Limit {
            path: concat!(stringify!($sec), ".", stringify!($field)),
            unit: $unit,
            range: Range::$kind($($arg),*),
            get: |c| c.$sec.$field,
        }
    };
}

const BIG: f64 = 1e9;

/// Every numeric field's range, in file order. The upper ends are far past any parachute's
/// and keep what the model derives from them (stiffness, wave speed, the step) finite, so
/// that a value out of reason is refused against the field that was set rather than
/// against a quantity derived from it.
pub const LIMITS: &[Limit] = &[
    limit!(flight.mach, "", closed(0.0, 10.0)),
    limit!(flight.aoa_deg, "deg", closed(-180.0, 180.0)),
    limit!(flight.altitude_ft, "ft", closed(-16_404.0, 282_152.0)),
    limit!(forebody.weight_lb, "lb", above(0.0, BIG)),
    limit!(forebody.cds_ft2, "ft^2", closed(0.0, 1e6)),
    limit!(forebody.length_ft, "ft", closed(0.0, 1e4)),
    limit!(forebody.diameter_ft, "ft", closed(0.0, 1e4)),
    limit!(lines.count, "", count(1.0, MAX_LINES as f64)),
    limit!(lines.length_ft, "ft", above(0.0, 1e4)),
    limit!(lines.nodes, "", count(1.0, MAX_NODES as f64)),
    limit!(lines.rated_strength_lb, "lb", above(0.0, BIG)),
    limit!(lines.break_strain, "", closed(1e-4, 1.0)),
    limit!(lines.weight_lb_per_ft, "lb/ft", closed(1e-6, 1e3)),
    limit!(lines.width_ft, "ft", closed(0.0, 10.0)),
    limit!(lines.bag_friction_lb, "lb", closed(0.0, BIG)),
    limit!(lines.bending_stiffness_lb_ft2, "lb ft^2", closed(0.0, BIG)),
    limit!(lines.hourglass_damping, "", closed(0.0, 1.0)),
    limit!(lines.zigzag_damping, "", closed(0.0, 1.0)),
    limit!(opt lines.line_sail_threshold_ft, "ft", above(0.0, 1e4)),
    limit!(canopy.length_ft, "ft", above(0.0, 1e4)),
    limit!(canopy.nodes, "", count(1.0, MAX_NODES as f64)),
    limit!(canopy.weight_lb, "lb", closed(1e-6, BIG)),
    limit!(canopy.total_strength_lb, "lb", above(0.0, 1e12)),
    limit!(canopy.break_strain, "", closed(1e-4, 1.0)),
    limit!(canopy.bundle_width_ft, "ft", closed(0.0, 1e3)),
    limit!(canopy.bag_friction_lb, "lb", closed(0.0, BIG)),
    limit!(bag.weight_lb, "lb", above(0.0, BIG)),
    limit!(bag.diameter_ft, "ft", above(0.0, 1e3)),
    limit!(bag.ejection_speed_ft_s, "ft/s", closed(0.0, 1e5)),
    limit!(bag.extraction_stroke_ft, "ft", closed(0.0, 1e4)),
    limit!(bag.packing_density_lb_ft3, "lb/ft^3", above(0.0, BIG)),
    limit!(bag.cds_ft2, "ft^2", closed(0.0, 1e6)),
    limit!(bag.lip_friction, "", closed(0.0, 2.0)),
    limit!(pilot.cds_scale, "", closed(0.0, 1e3)),
    limit!(pilot.weight_lb, "lb", closed(0.0, BIG)),
    limit!(pilot.bridle_length_ft, "ft", above(0.0, 1e4)),
    limit!(pilot.bridle_strength_lb, "lb", above(0.0, 1e12)),
    limit!(pilot.bridle_elongation, "", closed(1e-4, 1.0)),
    limit!(pilot.fill_time_s, "s", closed(0.0, 1e3)),
    limit!(ties.spacing_ft, "ft", above(0.0, 1e4)),
    limit!(ties.strength_lb, "lb", closed(0.0, 1e12)),
    limit!(aero.flat_plate_cd, "", closed(0.0, 100.0)),
    limit!(solver.damping_b0, "", closed(0.0, 100.0)),
    limit!(solver.courant, "", above(0.0, 100.0)),
    limit!(opt solver.dt_s, "s", above(0.0, 1.0)),
    limit!(solver.t_end_s, "s", above(0.0, 1e4)),
    limit!(solver.sample_interval_s, "s", above(0.0, 1e4)),
    limit!(opt loads.snatch_window_s, "s", above(0.0, 1e4)),
    limit!(opt loads.filter_hz, "Hz", above(0.0, 1e12)),
];

/// The limit of the numeric field at `path`, if it is one.
pub fn limit(path: &str) -> Option<&'static Limit> {
    LIMITS.iter().find(|l| l.path == path)
}

/// "must be between -180 and 180 deg": what `path` allows, for a message.
pub fn allowed(path: &str) -> Option<String> {
    limit(path).map(|l| format!("must be {}{}", l.range, unit(l)))
}

fn unit(l: &Limit) -> String {
    if l.unit.is_empty() || l.range.integer {
        String::new()
    } else {
        format!(" {}", l.unit)
    }
}

/// Refuses `v` outside `l`'s range, naming the field, its range and the value.
pub(crate) fn check(l: &Limit, v: f64) -> Result<(), CaseError> {
    if l.range.contains(v) {
        return Ok(());
    }
    let finite = if v.is_finite() {
        ""
    } else {
        "a finite number "
    };
    Err(CaseError::invalid(
        l.path,
        format!(
            "must be {finite}{}{}, got {}{}",
            l.range,
            unit(l),
            short(v),
            unit(l)
        ),
    ))
}

/// A table of (x, y) points with x strictly increasing and y >= 0.
pub(crate) fn table(field: &str, points: &[(f64, f64)], axis: Axis) -> Result<Table, CaseError> {
    let t = Table::new(points, axis).map_err(|e| CaseError::invalid(field, e.to_string()))?;
    if let Some((i, p)) = points.iter().enumerate().find(|(_, p)| p.1 < 0.0) {
        return Err(CaseError::invalid(
            field,
            format!(
                "values must be >= 0: point {i} is ({}, {})",
                short(p.0),
                short(p.1)
            ),
        ));
    }
    Ok(t)
}

/// The bag as a body: the pilot's share of the bag and the options it needs
/// (docs/model/bag.md). A point bag ignores them.
fn body_bag(c: &Case) -> Result<(), CaseError> {
    let (b, p) = (&c.bag, &c.pilot);
    if c.bag.model != super::BagModel::Body {
        return Ok(());
    }
    if p.weight_lb <= 0.0 || p.weight_lb >= b.weight_lb {
        return Err(CaseError::invalid(
            "pilot.weight_lb",
            format!(
                "with bag.model: body the pilot is a body of its own out of bag.weight_lb ({} lb): must be > 0 and < that, got {}",
                short(b.weight_lb),
                short(p.weight_lb)
            ),
        ));
    }
    if b.payout != super::Payout::Continuous {
        return Err(CaseError::invalid(
            "bag.payout",
            "bag.model: body needs payout: continuous (or bag.model: point)",
        ));
    }
    if c.solver.integrator == super::Integrator::ImplicitTension {
        return Err(CaseError::invalid(
            "solver.integrator",
            "bag.model: body needs symplectic or euler (or bag.model: point)",
        ));
    }
    if b.extraction_stroke_ft > 0.0 {
        return Err(CaseError::invalid(
            "bag.extraction_stroke_ft",
            "bag.model: body has no extraction stroke: use 0 (or bag.model: point)",
        ));
    }
    Ok(())
}

/// Checks every field of a case: each numeric field against its range ([`LIMITS`], in
/// file order), then the tables, the ties and what fields must satisfy together. The first
/// problem found is the error.
pub fn validate(c: &Case) -> Result<(), CaseError> {
    for l in LIMITS {
        if let Some(v) = (l.get)(c) {
            check(l, v)?;
        }
    }
    table(
        "pilot.cds_ft2_vs_mach",
        &c.pilot.cds_ft2_vs_mach,
        Axis::Linear,
    )?;
    body_bag(c)?;

    let (t, l) = (&c.ties, &c.lines);
    match &t.positions_ft {
        None if t.strength_lb > 0.0 => {
            // The ties at spacing, spacing * 2, ... up to the lines' length.
            let ties = ((l.length_ft + super::ON_NODE_FT) / t.spacing_ft).floor();
            if ties > MAX_TIES as f64 {
                return Err(CaseError::invalid(
                    "ties.spacing_ft",
                    format!(
                        "{} ft along lines.length_ft {} ft makes {} ties; at most {MAX_TIES} are allowed (a spacing >= {} ft)",
                        short(t.spacing_ft),
                        short(l.length_ft),
                        short(ties),
                        short(l.length_ft / MAX_TIES as f64)
                    ),
                ));
            }
        }
        None => {}
        Some(positions) => {
            if positions.len() > MAX_TIES {
                return Err(CaseError::invalid(
                    "ties.positions_ft",
                    format!(
                        "lists {} ties; at most {MAX_TIES} are allowed",
                        positions.len()
                    ),
                ));
            }
            for (i, &s) in positions.iter().enumerate() {
                let field = format!("ties.positions_ft[{i}]");
                if !s.is_finite() || s <= 0.0 || s > l.length_ft + super::ON_NODE_FT {
                    return Err(CaseError::invalid(
                        field,
                        format!(
                            "a tie must lie on the lines, 0 < s <= lines.length_ft ({} ft), got {}",
                            short(l.length_ft),
                            short(s)
                        ),
                    ));
                }
            }
        }
    }

    let a = &c.aero;
    let mach = table(
        "aero.cylinder_cd_vs_mach",
        &a.cylinder_cd_vs_mach,
        Axis::Linear,
    )?;
    if mach.first_y() <= 0.0 {
        return Err(CaseError::invalid(
            "aero.cylinder_cd_vs_mach",
            "the first value scales the table and must be > 0",
        ));
    }
    table(
        "aero.cylinder_cd_vs_reynolds",
        &a.cylinder_cd_vs_reynolds,
        Axis::Log10,
    )?;

    let s = &c.solver;
    match s.integrator.courant_limit(s.damping_b0) {
        None => {
            return Err(CaseError::invalid(
                "solver.damping_b0",
                "explicit euler is never stable without damping: use damping_b0 > 0 or integrator: symplectic",
            ))
        }
        Some(limit) if s.dt_s.is_none() && s.courant > limit => {
            return Err(CaseError::invalid(
                "solver.courant",
                format!(
                    "{:?} integration at damping_b0 = {} is stable up to courant {limit:.4}, got {}",
                    s.integrator,
                    short(s.damping_b0),
                    short(s.courant)
                ),
            ))
        }
        _ => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atmosphere::{MAX_ALTITUDE_FT, MIN_ALTITUDE_FT};

    #[test]
    fn altitude_limits_are_the_atmosphere_s_whole_feet() {
        let r = limit("flight.altitude_ft").unwrap().range;
        assert_eq!(r.min, MIN_ALTITUDE_FT.ceil());
        assert_eq!(r.max, MAX_ALTITUDE_FT.floor());
    }

    #[test]
    fn every_limit_reads_its_own_path() {
        // Each accessor reads the field its path names: set that field through `--set`'s
        // path and read it back.
        let base = Case::default();
        for l in LIMITS {
            let v = if l.range.integer { 7.0 } else { 0.5 };
            let c = super::super::set_path(&base, l.path, &v.to_string()).unwrap();
            assert_eq!((l.get)(&c), Some(v), "{}", l.path);
        }
    }

    #[test]
    fn messages_print_short_numbers_and_the_range() {
        let mut c = Case::default();
        c.flight.aoa_deg = 1e300;
        let e = validate(&c).unwrap_err().to_string();
        assert_eq!(
            e,
            "flight.aoa_deg: must be between -180 and 180 deg, got 1e300 deg"
        );
        let mut c = Case::default();
        c.lines.break_strain = 2.3e-308;
        let e = validate(&c).unwrap_err().to_string();
        assert!(
            e.starts_with("lines.break_strain: must be between 0.0001 and 1, got 2.3e-308"),
            "{e}"
        );
        let mut c = Case::default();
        c.lines.count = 4_294_967_295;
        let e = validate(&c).unwrap_err().to_string();
        assert_eq!(
            e,
            "lines.count: must be an integer from 1 to 1000, got 4294967295"
        );
    }

    #[test]
    fn tie_spacing_is_bounded_by_the_count_of_ties() {
        let mut c = Case::default();
        c.ties.spacing_ft = 1e-9;
        let e = validate(&c).unwrap_err().to_string();
        assert!(
            e.starts_with("ties.spacing_ft: 1e-9 ft along lines.length_ft"),
            "{e}"
        );
        assert!(e.contains("at most 10000"), "{e}");
        c.ties.spacing_ft = c.lines.length_ft / MAX_TIES as f64;
        validate(&c).unwrap();
    }
}
