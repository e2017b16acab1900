//! One run and the four studies, each started as a `Job`. The cases they run, the order and
//! the documents they return are the command line's (`linesail_study`), so a study here
//! equals `linesail sweep|map|montecarlo|converge --json` for the same arguments and seed.

use crate::case::CaseData;
use crate::job::{run_items, Control, Done, Failed, Job};
use crate::run::RunData;
use crate::CaseError;
use linesail_core::case::{with_overrides, Case};
use linesail_study::report;
use linesail_study::study::map::{Map, MapSpec};
use linesail_study::study::montecarlo::{self as mc, MAX_SAMPLES};
use linesail_study::study::{self, spread, Axis, Figure, Item, LevelStudy, Refine};
use pyo3::prelude::*;
use std::sync::atomic::Ordering;
use std::sync::Arc;

fn doc(v: serde_json::Value) -> Result<Done, Failed> {
    Ok(Done::Document(serde_json::to_string(&v).expect("json")))
}

/// Starts one run of `case`.
#[pyfunction]
pub fn start_run(case: &CaseData) -> Job {
    let c: Arc<Case> = case.case.clone();
    let base = case.base.clone();
    let overrides = case.overrides();
    Job::start(1, move |ctl| {
        let out = linesail_core::run(&c).map_err(|e| match e {
            linesail_core::Error::Case(e) => Failed::Case(e.to_string()),
            linesail_core::Error::Sim(e) => Failed::Run(e.to_string()),
        })?;
        ctl.done.store(1, Ordering::Relaxed);
        Ok(Done::Run(RunData {
            out: Arc::new(out),
            base,
            overrides,
        }))
    })
}

/// Starts a sweep of `path` over `spec` (START:STOP:COUNT or A,B,C), as `linesail sweep
/// --vary PATH=SPEC`.
#[pyfunction]
pub fn start_sweep(case: &CaseData, path: &str, spec: &str) -> PyResult<Job> {
    let values = study::sweep_values(spec)
        .map_err(|e| CaseError::new_err(format!("vary {path}={spec}: {e}")))?;
    let variants = study::sweep_variants(&case.case, path, &values)
        .map_err(|e| CaseError::new_err(e.to_string()))?;
    let path = path.to_string();
    Ok(Job::start(variants.len() as u64, move |ctl| {
        let items = run_items(variants.len(), ctl, |i| Item::run(&variants[i].case))
            .ok_or(Failed::Cancelled)?;
        // A sweep is a short table: a run that fails fails it, as on the command line.
        if let Some((i, e)) = items
            .iter()
            .enumerate()
            .find_map(|(i, it)| it.error.as_ref().map(|e| (i, e)))
        {
            return Err(Failed::Run(format!("{}: {e}", variants[i].label)));
        }
        doc(report::sweep(&path, &values, &items))
    }))
}

/// Starts a map of `metric` over the axes `x` and `y` (PATH=LO:HI:N each), as `linesail
/// map --x X --y Y --metric METRIC`.
#[pyfunction]
pub fn start_map(case: &CaseData, x: &str, y: &str, metric: &str) -> PyResult<Job> {
    let c: Arc<Case> = case.case.clone();
    let overrides = case.overrides();
    let xa = Axis::parse(x, &c).map_err(|e| CaseError::new_err(format!("x {x}: {e}")))?;
    let ya = Axis::parse(y, &c).map_err(|e| CaseError::new_err(format!("y {y}: {e}")))?;
    if xa.path == ya.path {
        return Err(CaseError::new_err(format!(
            "x and y both vary {}: a map needs two different fields",
            xa.path
        )));
    }
    if Figure::by_key(metric).is_none() {
        return Err(CaseError::new_err(format!(
            "metric {metric}: no such figure; the figures are {}",
            Figure::keys().join(", ")
        )));
    }
    let spec = MapSpec {
        x: xa,
        y: ya,
        metric: metric.to_string(),
    };
    Ok(Job::start(spec.len() as u64, move |ctl| {
        let items =
            run_items(spec.len(), ctl, |i| spec.run_cell(&c, i)).ok_or(Failed::Cancelled)?;
        let map = Map::new(spec.clone(), &c, items);
        doc(report::with_overrides(report::map(&c, &map), overrides))
    }))
}

/// Starts a Monte Carlo study of `n` samples drawn with `seed` from the spread file's
/// `text` (`name` as given), as `linesail montecarlo --spread NAME --n N --seed SEED`.
#[pyfunction]
pub fn start_montecarlo(
    case: &CaseData,
    text: &str,
    name: &str,
    n: usize,
    seed: u64,
) -> PyResult<Job> {
    let c: Arc<Case> = case.case.clone();
    let overrides = case.overrides();
    let inputs = spread::parse(text, name, &c).map_err(CaseError::new_err)?;
    if !(1..=MAX_SAMPLES).contains(&n) {
        return Err(CaseError::new_err(format!(
            "n must be from 1 to {MAX_SAMPLES}, got {n}"
        )));
    }
    let name = name.to_string();
    Ok(Job::start(n as u64, move |ctl| {
        let samples =
            run_items(n, ctl, |i| mc::run_sample(&c, &inputs, seed, i)).ok_or(Failed::Cancelled)?;
        let summary = mc::summarise(&samples);
        let asked = report::MonteCarloAsked {
            spread: &name,
            inputs: &inputs,
            n,
            seed,
        };
        doc(report::with_overrides(
            report::montecarlo(&c, &asked, &summary),
            overrides,
        ))
    }))
}

/// Starts a refinement study of `levels` levels refining `refine` (space, time or both),
/// with a variant per (PATH, VALUE) in `compare`, as `linesail converge --levels N
/// --refine R --compare PATH=VALUE ...`. Its progress counts node-steps.
#[pyfunction]
pub fn start_converge(
    case: &CaseData,
    levels: u32,
    refine: &str,
    compare: Vec<(String, String)>,
) -> PyResult<Job> {
    let refine = Refine::parse(refine).map_err(|e| CaseError::new_err(format!("refine: {e}")))?;
    let c: Arc<Case> = case.case.clone();
    let overrides = case.overrides();
    let mut variants = vec![(report::converge_base_label(&c, &case.sets), (*c).clone())];
    for (path, value) in &compare {
        let v = with_overrides(&c, [(path.as_str(), value.as_str())])
            .map_err(|e| CaseError::new_err(format!("compare {path}={value}: {e}")))?;
        variants.push((format!("{path}={value}"), v));
    }
    let mut plans = Vec::new();
    for (label, v) in variants {
        let lv = study::refinement_levels(&v, levels, refine)
            .map_err(|e| CaseError::new_err(e.to_string()))?;
        plans.push((label, lv));
    }
    let total: u64 = plans
        .iter()
        .flat_map(|(_, l)| l.iter().map(|l| l.cost))
        .sum();
    Ok(Job::start(total, move |ctl| {
        let jobs: Vec<&study::Level> = plans.iter().flat_map(|(_, l)| l.iter()).collect();
        let summaries = run_levels(&jobs, ctl)?;
        let mut sums = summaries.into_iter();
        let mut studies = Vec::new();
        for (label, lv) in plans.iter() {
            studies.push(LevelStudy {
                label: label.clone(),
                refine,
                levels: lv.clone(),
                summaries: sums.by_ref().take(lv.len()).collect(),
            });
        }
        doc(report::with_overrides(
            report::converge(&c, refine, &studies),
            overrides,
        ))
    }))
}

/// Every level's summary, in order, the most expensive started first; each counts its cost.
fn run_levels(
    jobs: &[&study::Level],
    ctl: &Control,
) -> Result<Vec<linesail_core::Summary>, Failed> {
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by_key(|&j| std::cmp::Reverse(jobs[j].cost));
    let runs = run_items(order.len(), ctl, |k| {
        let level = jobs[order[k]];
        let r = linesail_core::run(&level.variant.case);
        ctl.done
            .fetch_add(level.cost.saturating_sub(1), Ordering::Relaxed);
        r
    })
    .ok_or(Failed::Cancelled)?;
    let mut slots: Vec<Option<linesail_core::Summary>> = vec![None; jobs.len()];
    for (k, r) in runs.into_iter().enumerate() {
        let level = jobs[order[k]];
        let s = r.map_err(|e| match e {
            linesail_core::Error::Case(e) => Failed::Case(e.to_string()),
            linesail_core::Error::Sim(e) => Failed::Run(format!("{}: {e}", level.variant.label)),
        })?;
        slots[order[k]] = Some(s.summary);
    }
    Ok(slots
        .into_iter()
        .map(|s| s.expect("every level ran"))
        .collect())
}

/// Starts a sizing, as `linesail size CASE --vary VARY --smallest|--largest --over ...
/// --require ... [--spread NAME ...] --json`: `spread` is the spread file's text and name.
#[pyfunction]
#[pyo3(signature = (case, vary, better, tol, over, require, spread, n, p, confidence, seed, probes))]
#[allow(clippy::too_many_arguments)]
pub fn start_size(
    case: &CaseData,
    vary: &str,
    better: &str,
    tol: Option<f64>,
    over: Vec<String>,
    require: Vec<String>,
    spread: Option<(String, String)>,
    n: usize,
    p: f64,
    confidence: f64,
    seed: u64,
    probes: usize,
) -> PyResult<Job> {
    use linesail_study::study::size::{search_line, Better, SizeAsk, Sizing};
    let c: Arc<Case> = case.case.clone();
    let overrides = case.overrides();
    let better = match better {
        "smallest" => Better::Smallest,
        "largest" => Better::Largest,
        other => {
            return Err(CaseError::new_err(format!(
                "better must be \"smallest\" or \"largest\", got {other:?}"
            )))
        }
    };
    let spec = SizeAsk {
        vary,
        better,
        tol,
        over: &over,
        require: &require,
        spread: spread.as_ref().map(|(t, n)| (t.as_str(), n.as_str())),
        n,
        p,
        confidence,
        seed,
        probes,
    }
    .spec(&c)
    .map_err(CaseError::new_err)?;
    Ok(Job::start(spec.points() as u64, move |ctl| {
        use rayon::prelude::*;
        // The command line's runner: a verdict's runs on every core, the lines side by side.
        let run = |cases: &[Case]| {
            if ctl.cancelled() {
                return None;
            }
            Some(cases.par_iter().map(Item::run).collect::<Vec<_>>())
        };
        let lines: Option<Vec<_>> = (0..spec.lines())
            .into_par_iter()
            .map(|l| {
                search_line(&spec, &c, l, &run, || {
                    ctl.done.fetch_add(1, Ordering::Relaxed);
                })
            })
            .collect();
        let lines = lines.ok_or(Failed::Cancelled)?;
        let sizing = Sizing {
            points: lines.into_iter().flatten().map(|(_, a)| a).collect(),
            spec,
        };
        if !sizing.infeasible().is_empty() {
            return Err(Failed::Case(linesail_study::study::size::infeasible_text(
                &sizing,
            )));
        }
        doc(report::with_overrides(report::size(&c, &sizing), overrides))
    }))
}
