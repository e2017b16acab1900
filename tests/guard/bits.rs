//! The bits guard's runs and digests, shared by `tests/core/bits.rs` (the native build) and
//! `crates/linesail-core/examples/wasm_speed.rs` (the same runs in WebAssembly, checked by
//! `tests/web/wasm_bits.mjs`): every built-in case under every named option, each run's
//! whole record (every sample, event and summary figure, written exactly: shortest
//! round-trip decimals) reduced to a 64-bit FNV-1a digest. The including crate's root
//! provides `case` and `run` (linesail's or linesail-core's, the same code).

use super::{case, run};
use serde_json::{Map, Value};

/// The named options whose value is a number (off at 0 or `None` by default), or a table,
/// each with a value to run it at. Every other named option, one of a few names or a
/// switch, is read from the case itself by [`options`], so that a new one is in the guard
/// without being listed here; `tests/core/bits.rs` holds this list against the table of
/// docs/model/options.md, and the guard's runs against every force term of the declared
/// list (a one-point crossflow table has no lookup index: the step reads it a segment at a
/// time).
pub const NUMERIC: [(&str, &str); 11] = [
    ("lines.bending_stiffness_lb_ft2", "5"),
    ("lines.hourglass_damping", "0.2"),
    ("lines.zigzag_damping", "0.2"),
    ("lines.line_sail_threshold_ft", "1"),
    ("bag.extraction_stroke_ft", "3"),
    ("bag.lip_friction", "0.4"),
    ("pilot.fill_time_s", "0.039"),
    ("loads.filter_hz", "200"),
    ("loads.snatch_window_s", "0.03"),
    ("solver.dt_s", "1e-5"),
    ("aero.cylinder_cd_vs_mach", "[(0.0, 1.2)]"),
];

/// The names a named option at `path` takes, from the refusal of a name it does not know
/// (serde's "unknown variant `x`, expected `a` or `b`"); `None` where the field is free text.
fn names_of(base: &case::Case, path: &str) -> Option<Vec<String>> {
    let e = case::with_overrides(base, [(path, "linesail-no-such-option")])
        .err()?
        .to_string();
    let (_, expected) = e.split_once("unknown variant")?.1.split_once("expected")?;
    Some(
        expected
            .split('`')
            .skip(1)
            .step_by(2)
            .map(String::from)
            .collect(),
    )
}

/// Every named option of `base` away from its value there: each other name of every field
/// that takes one of a few names (MODEL.md's resolved ambiguities, the integrators, the
/// payouts, the bag), every switch turned over, and each of [`NUMERIC`]; all read from the
/// case's own fields, in their order.
pub fn options(base: &case::Case) -> Vec<(String, String)> {
    let value = serde_json::to_value(base).unwrap();
    let mut out = Vec::new();
    for path in case::leaf_paths() {
        // Lifts the work limit only: no number of a run depends on it.
        if path == "solver.allow_long" {
            continue;
        }
        match value.pointer(&format!("/{}", path.replace('.', "/"))) {
            Some(Value::Bool(b)) => out.push((path, (!b).to_string())),
            Some(Value::String(now)) => {
                for name in names_of(base, &path).into_iter().flatten() {
                    if &name != now {
                        out.push((path.clone(), name));
                    }
                }
            }
            _ => {}
        }
    }
    out.extend(NUMERIC.iter().map(|&(p, v)| (p.to_string(), v.to_string())));
    out
}

/// `base` with `field` set to `value`; an option one bag model refuses (the discrete
/// payouts, the implicit step and the extraction stroke take only the point bag; the body
/// only the continuous payout) runs on the other (a body with its continuous payout), so
/// its record is that bag's.
pub fn with_option(base: &case::Case, field: &str, value: &str) -> case::Case {
    let other: &[(&str, &str)] = match base.bag.model {
        case::BagModel::Body => &[("bag.model", "point")],
        case::BagModel::Point => &[("bag.model", "body"), ("bag.payout", "continuous")],
    };
    case::with_overrides(base, [(field, value)])
        .or_else(|_| case::with_overrides(base, other.iter().copied().chain([(field, value)])))
        .unwrap_or_else(|e| panic!("{field}={value} on {}: {e}", base.name))
}

/// FNV-1a, 64 bits.
pub fn digest(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The digest of one run's whole record, as 16 hex digits.
pub fn record_digest(c: &case::Case) -> String {
    let out = run(c).unwrap();
    let mut text = serde_json::to_string(&out.timeline).unwrap();
    text.push_str(&serde_json::to_string(&out.summary).unwrap());
    format!("{:016x}", digest(text.as_bytes()))
}

/// Every run's digest, named `"<case>"` or `"<case> <field>=<value>"`.
pub fn current() -> Map<String, Value> {
    let mut all = Map::new();
    for b in case::BUILTIN {
        let base = case::builtin(b.name).unwrap();
        all.insert(b.name.into(), Value::String(record_digest(&base)));
        for (field, value) in options(&base) {
            let c = with_option(&base, &field, &value);
            all.insert(
                format!("{} {field}={value}", b.name),
                Value::String(record_digest(&c)),
            );
        }
    }
    all
}
