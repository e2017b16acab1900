//! The JSON documents of a run and of each study: what `linesail run --json`, `sweep
//! --json`, `map --json`, `montecarlo --json` and `converge --json` print, and what the
//! Python package returns, built in one place so that the two faces agree to the bit.

use crate::case::Case;
use crate::sim::Summary;
use crate::study::map::Map;
use crate::study::montecarlo::McSummary;
use crate::study::spread::Resolved;
use crate::study::{Item, LevelStudy, Refine, FIGURES};
use serde::Serialize;
use serde_json::{json, Value};

/// What `linesail run --json` prints: the case's name and every summary field.
#[derive(Serialize)]
pub struct RunReport<'a> {
    /// The case's name.
    pub case: &'a str,
    /// The fields the overrides changed from the case as loaded, by path, with their
    /// values (left out where none did).
    #[serde(skip_serializing_if = "serde_json::Map::is_empty")]
    pub overrides: serde_json::Map<String, Value>,
    /// The run's summary, its fields at the top level.
    #[serde(flatten)]
    pub summary: &'a Summary,
    /// The comparison with a measured-data file (`--data`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measured: Option<&'a crate::measured::Comparison>,
    /// The resolution check (`--check`): each figure at twice the nodes and at half the
    /// step, with its changes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub resolution: Option<&'a [crate::study::resolution::Row]>,
}

/// What overrides changed from the case as loaded (`base`): each changed field by path,
/// with its value in `case` (`case::changes`). A document carries it beside the case's name
/// as `overrides`.
pub fn overrides(base: &Case, case: &Case) -> serde_json::Map<String, Value> {
    crate::case::changes(base, case).into_iter().collect()
}

/// `doc` (a study's JSON object) with its `overrides` beside the case's name; left as it
/// is where there are none.
pub fn with_overrides(mut doc: Value, overrides: serde_json::Map<String, Value>) -> Value {
    if let (Some(o), false) = (doc.as_object_mut(), overrides.is_empty()) {
        o.insert("overrides".into(), Value::Object(overrides));
    }
    doc
}

/// A sweep: one object per value, the varied field under its path, then `line_sail` and
/// every study figure.
pub fn sweep(path: &str, values: &[String], items: &[Item]) -> Value {
    let rows: Vec<_> = values
        .iter()
        .zip(items)
        .map(|(v, it)| {
            let mut o = serde_json::Map::new();
            o.insert(path.to_string(), json!(v));
            o.insert("line_sail".into(), json!(it.line_sail));
            for (f, x) in FIGURES.iter().zip(&it.figures) {
                o.insert(f.key.into(), json!(x));
            }
            Value::Object(o)
        })
        .collect();
    Value::Array(rows)
}

/// A map: its axes and metric, the case's own point, every cell (indices, values, figures
/// and error), the line-sail boundary and, when one axis is the pilot factor, the smallest
/// factor without sail.
pub fn map(case: &Case, map: &Map) -> Value {
    let s = &map.spec;
    let cells: Vec<_> = map
        .items
        .iter()
        .enumerate()
        .map(|(i, it)| {
            let (ix, iy) = s.cell(i);
            let mut o = serde_json::Map::new();
            o.insert("ix".into(), json!(ix));
            o.insert("iy".into(), json!(iy));
            o.insert("x".into(), json!(s.x.value(ix)));
            o.insert("y".into(), json!(s.y.value(iy)));
            o.insert("line_sail".into(), json!(it.line_sail));
            for (f, v) in FIGURES.iter().zip(&it.figures) {
                o.insert(f.key.into(), json!(v));
            }
            o.insert("error".into(), json!(it.error));
            Value::Object(o)
        })
        .collect();
    json!({
        "case": case.name,
        "x": s.x,
        "y": s.y,
        "metric": s.metric,
        "point": map.point,
        "line_sail_threshold_ft": map.items.iter().find(|i| i.error.is_none()).map(|i| i.threshold_ft),
        "cells": cells,
        "boundary": map.boundary(),
        "smallest_pilot_factor_without_sail": map.pilot_answers(),
    })
}

/// What a Monte Carlo study was asked: its spread file's name, the inputs it resolved, the
/// sample count and the seed.
pub struct MonteCarloAsked<'a> {
    /// The spread file's name as given.
    pub spread: &'a str,
    /// The uncertain inputs.
    pub inputs: &'a [Resolved],
    /// Samples asked for.
    pub n: usize,
    /// The random seed.
    pub seed: u64,
}

/// A Monte Carlo study: what was asked, then the spread of each figure and the probability
/// of line sail.
pub fn montecarlo(case: &Case, asked: &MonteCarloAsked<'_>, summary: &McSummary) -> Value {
    let figures: serde_json::Map<_, _> = summary
        .figures
        .iter()
        .map(|(k, d)| (k.clone(), json!(d)))
        .collect();
    json!({
        "case": case.name,
        "spread": asked.spread,
        "inputs": asked.inputs,
        "n": asked.n,
        "seed": asked.seed,
        "samples": summary.samples,
        "failed": summary.failed,
        "figures": figures,
        "line_sail": summary.line_sail,
    })
}

/// A refinement study: per variant, every level's counts, step and figures, and each
/// figure's analysis (finest change, order, limit, behaviour).
pub fn converge(case: &Case, refine: Refine, studies: &[LevelStudy]) -> Value {
    let rows: Vec<_> = studies
        .iter()
        .map(|st| {
            let levels: Vec<_> = st
                .levels
                .iter()
                .zip(&st.summaries)
                .map(|(l, s)| {
                    let mut o = serde_json::Map::new();
                    o.insert("factor".into(), json!(l.factor));
                    o.insert("line_nodes".into(), json!(s.line_nodes));
                    o.insert("canopy_nodes".into(), json!(s.canopy_nodes));
                    o.insert("spacing_ft".into(), json!(l.spacing_ft));
                    o.insert("dt_s".into(), json!(s.dt_s));
                    o.insert("line_sail".into(), json!(s.line_sail));
                    for f in FIGURES {
                        o.insert(f.key.into(), json!((f.get)(s)));
                    }
                    Value::Object(o)
                })
                .collect();
            let analysis: serde_json::Map<_, _> = FIGURES
                .iter()
                .map(|f| (f.key.to_string(), json!(st.analyse(f))))
                .collect();
            json!({"variant": st.label, "levels": levels, "analysis": analysis})
        })
        .collect();
    json!({"case": case.name, "refine": refine, "variants": rows})
}

/// The label of a refinement study's base variant: its node load, then the overrides
/// applied to the case (PATH=VALUE), in order.
pub fn converge_base_label(case: &Case, sets: &[(String, String)]) -> String {
    std::iter::once(format!("{} node load", case.aero.node_load.name()))
        .chain(sets.iter().map(|(p, v)| format!("{p}={v}")))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What `linesail size --json` prints: what was asked, every envelope point's answer with
/// the verdicts that found it, the design answer and what governs it, and the runs spent
/// against the map on the same lattice.
pub fn size(case: &Case, sizing: &crate::study::size::Sizing) -> Value {
    let s = &sizing.spec;
    json!({
        "case": case.name,
        "design": {
            "path": s.design.path,
            "lo": s.design.lo,
            "hi": s.design.hi,
            "better": s.design.better,
            "steps": s.design.steps,
            "tolerance": s.design.tolerance(),
        },
        "over": s.over,
        "require": s.require.iter().map(|r| r.text()).collect::<Vec<_>>(),
        "dispersion": s.dispersion.as_ref().map(|d| json!({
            "spread": d.source,
            "inputs": d.spread.inputs.iter().map(|i| &i.path).collect::<Vec<_>>(),
            "n": d.n,
            "p": d.p,
            "confidence": d.confidence,
            "seed": d.seed,
        })),
        "probes": if s.dispersion.is_some() { 0 } else { s.probes },
        "answer": sizing.answer(),
        "case_value": crate::case::real_at(case, &s.design.path),
        "case_meets": crate::study::size::case_meets(sizing, case),
        "infeasible": sizing.infeasible(),
        "monotone": sizing.points.iter().all(|p| p.monotone),
        "runs": sizing.runs(),
        "map_runs": s.map_runs(),
        "points": sizing.points,
    })
}
