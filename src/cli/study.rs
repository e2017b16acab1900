//! `linesail converge` and `linesail fit`: several runs of one case, in parallel.

use super::{check_writable, classify, load, CaseArgs, Failure};
use indicatif::{ProgressBar, ProgressStyle};
use linesail::study::{self, Figure, FitSpec, Level, LevelStudy, Variant, FIGURES};
use linesail::{Case, Summary};
use rayon::prelude::*;
use serde_json::json;
use std::path::PathBuf;

/// A figure for a table: one decimal from 100 up, four below.
pub fn fmt(v: Option<f64>) -> String {
    v.map_or("-".into(), |x| {
        if x.abs() >= 100.0 {
            format!("{x:.1}")
        } else {
            format!("{x:.4}")
        }
    })
}

/// Arguments of `linesail converge`.
#[derive(clap::Args, Debug)]
pub struct ConvergeArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Refinement levels: factors 1x, 2x, ..., 2^(N-1)x (1 to 6; 5 reaches 16x).
    #[arg(long, default_value_t = 4, value_name = "N")]
    pub levels: u32,
    /// What the levels refine: `both` doubles the nodes with the step following the
    /// segments; `time` halves the step at fixed nodes; `space` doubles the nodes at one
    /// step, the finest level's.
    #[arg(long, default_value = "both", value_name = "space|time|both", value_parser = study::Refine::parse)]
    pub refine: study::Refine,
    /// A second variant on the same table and chart: PATH=VALUE applied to the case, for
    /// example aero.node_load=paper. Repeatable: one variant each.
    #[arg(long = "compare", value_name = "PATH=VALUE", value_parser = load::parse_set)]
    pub compare: Vec<(String, String)>,
    /// Draw each figure against node spacing into this PNG file (needs a graphics adapter;
    /// Mesa's lavapipe will do).
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Chart size in pixels.
    #[arg(long, default_value = "1800x1100", value_name = "WxH", value_parser = linesail::export::parse_size)]
    pub size: [u32; 2],
    /// Print the study as JSON.
    #[arg(long)]
    pub json: bool,
}

/// A progress bar on stderr sized in node-steps (a level's cost grows as its factor squared);
/// hidden when stderr is not a terminal.
fn progress(total: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(total);
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:30}] {percent}% {elapsed} (eta {eta})")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

/// Runs every level of every study in parallel, with one progress bar.
pub fn run_levels(
    studies: Vec<(String, Vec<Level>)>,
    refine: study::Refine,
) -> Result<Vec<LevelStudy>, Failure> {
    let jobs: Vec<(usize, &Level)> = studies
        .iter()
        .enumerate()
        .flat_map(|(i, (_, levels))| levels.iter().map(move |l| (i, l)))
        .collect();
    let cost = |l: &Level| l.cost;
    let bar = progress(jobs.iter().map(|(_, l)| cost(l)).sum(), "refining");
    // The most expensive first, so that the finest level does not start last.
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by_key(|&j| std::cmp::Reverse(cost(jobs[j].1)));
    let mut results: Vec<(usize, Result<Summary, Failure>)> = order
        .par_iter()
        .map(|&j| {
            let level = jobs[j].1;
            let r = run_one(&level.variant);
            bar.inc(cost(level));
            (j, r)
        })
        .collect();
    bar.finish_and_clear();
    results.sort_by_key(|r| r.0);
    let mut sums = results.into_iter().map(|r| r.1);
    let mut out = Vec::new();
    for (label, levels) in studies {
        let summaries = sums
            .by_ref()
            .take(levels.len())
            .collect::<Result<Vec<_>, _>>()?;
        out.push(LevelStudy {
            label,
            refine,
            levels,
            summaries,
        });
    }
    Ok(out)
}

fn run_one(v: &Variant) -> Result<Summary, Failure> {
    linesail::run(&v.case)
        .map(|o| o.summary)
        .map_err(|e| match classify(e) {
            Failure::Run(e) => Failure::Run(e.context(v.label.clone())),
            other => other,
        })
}

fn pct(x: Option<f64>) -> String {
    x.map_or("-".into(), |x| format!("{:+.2} %", x * 100.0))
}

pub fn converge(a: &ConvergeArgs) -> Result<(), Failure> {
    super::chart::need_renderer("--plot", a.plot.is_some())?;
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case: Case = loaded.case.clone();
    let title = loaded.title(&[]);
    if let Some(path) = &a.plot {
        check_writable(path).map_err(Failure::Input)?;
    }
    // The base variant is named by its node load and by whatever --set changed.
    let base = linesail::report::converge_base_label(&case, &a.case.set);
    let mut variants = vec![(base, case.clone())];
    for (path, value) in &a.compare {
        let c = linesail::case::with_overrides(&case, [(path.as_str(), value.as_str())])
            .map_err(|e| Failure::input(anyhow::anyhow!("--compare {path}={value}: {e}")))?;
        variants.push((format!("{path}={value}"), c));
    }
    let mut studies = Vec::new();
    for (label, c) in variants {
        let levels = study::refinement_levels(&c, a.levels, a.refine).map_err(Failure::input)?;
        studies.push((label, levels));
    }
    let studies = run_levels(studies, a.refine)?;
    #[cfg(feature = "gui")]
    if let Some(path) = &a.plot {
        let title = format!(
            "{}: refinement study, {} levels ({}: {})",
            title,
            a.levels,
            a.refine.name(),
            a.refine.describe()
        );
        let png = super::chart::png(a.size, |ui| {
            linesail::charts::convergence::show(ui, &title, &studies)
        })?;
        linesail::files::write_atomic(path, &png).map_err(Failure::Input)?;
    }
    if a.json {
        let doc = linesail::report::with_overrides(
            linesail::report::converge(&case, a.refine, &studies),
            loaded.overrides(),
        );
        outln!("{}", serde_json::to_string_pretty(&doc).expect("json"));
        return Ok(());
    }
    converge_table(&title, a.refine, &case, &studies)?;
    Ok(())
}

/// The refinement studies as text tables: a column per level, a row per figure with its
/// finest change, order, limit and behaviour, then line sail.
fn converge_table(
    title: &str,
    refine: study::Refine,
    case: &Case,
    studies: &[LevelStudy],
) -> Result<(), Failure> {
    for st in studies {
        outln!(
            "{}: refinement study ({}: {}), {}",
            title,
            refine.name(),
            refine.describe(),
            st.label
        );
        out!("  {:<40}", "level");
        for l in &st.levels {
            out!(" {:>10}", l.variant.label);
        }
        outln!(
            " {:>12} {:>7} {:>11}  behaviour",
            "finest chg",
            "order",
            "limit"
        );
        out!("  {:<40}", "line + canopy nodes");
        for s in &st.summaries {
            out!(" {:>10}", format!("{}+{}", s.line_nodes, s.canopy_nodes));
        }
        outln!();
        out!("  {:<40}", "dt, s");
        for s in &st.summaries {
            out!(" {:>10.3e}", s.dt_s);
        }
        outln!();
        for f in FIGURES {
            out!("  {:<40}", format!("{} ({})", f.label, f.unit));
            for v in st.values(&f) {
                out!(" {:>10}", fmt(v));
            }
            let an = st.analyse(&f);
            // A filtered figure of a case that does not filter has no value for want of
            // a filter, not of levels.
            let behaviour = if an.behaviour == study::Behaviour::NoValue
                && f.key.starts_with("filtered_")
                && case.loads.filter_hz.is_none()
            {
                "not computed: the case does not filter (loads.filter_hz)"
            } else {
                an.behaviour.describe()
            };
            outln!(
                " {:>12} {:>7} {:>11}  {behaviour}",
                pct(an.finest_change),
                an.order.map_or("-".into(), |p| format!("{p:.2}")),
                fmt(an.limit),
            );
        }
        out!("  {:<40}", "line sail");
        for s in &st.summaries {
            out!(" {:>10}", if s.line_sail { "yes" } else { "no" });
        }
        outln!();
    }
    Ok(())
}

/// Arguments of `linesail fit`.
#[derive(clap::Args, Debug)]
pub struct FitArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The input to vary and its range: PATH=LO:HI, for example pilot.cds_scale=0.4:0.7.
    #[arg(long, value_name = "PATH=LO:HI", value_parser = load::parse_set)]
    pub vary: (String, String),
    /// The figure and its target: FIGURE=VALUE or FIGURE=VALUE+-BAND, for example
    /// line_stretch_s=0.33+-0.02.
    #[arg(long, value_name = "FIGURE=VALUE[+-BAND]", value_parser = load::parse_set)]
    pub target: (String, String),
    /// Points of the first grid, ends included (3 to 1000).
    #[arg(long, default_value_t = 21)]
    pub grid: usize,
    /// Bisection rounds around every crossing and band edge (0 to 30).
    #[arg(long, default_value_t = 8)]
    pub rounds: usize,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn fit(a: &FitArgs) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case: Case = loaded.case.clone();
    let (path, range) = &a.vary;
    let (lo, hi) = study::parse_range(range)
        .map_err(|e| Failure::input(anyhow::anyhow!("--vary {path}={range}: {e}")))?;
    let (key, spec) = &a.target;
    let figure = Figure::by_key(key).ok_or_else(|| {
        Failure::input(anyhow::anyhow!(
            "--target {key}: no such figure; the figures are {}",
            Figure::keys().join(", ")
        ))
    })?;
    let target = study::parse_target(spec)
        .map_err(|e| Failure::input(anyhow::anyhow!("--target {key}={spec}: {e}")))?;
    check_search(a)?;
    // Both ends must make a valid case before any run is spent.
    for v in [lo, hi] {
        linesail::case::with_overrides(&case, [(path.as_str(), v.to_string().as_str())])
            .map_err(|e| Failure::input(anyhow::anyhow!("--vary {path}={range}: {e}")))?;
    }
    let spec = FitSpec {
        lo,
        hi,
        target,
        grid: a.grid,
        rounds: a.rounds,
    };
    let bar = ProgressBar::new_spinner();
    bar.set_style(
        ProgressStyle::with_template("{spinner} fitting: {pos} runs {elapsed}")
            .expect("a valid template"),
    );
    let mut failure = None;
    let result = study::fit(&spec, |xs| {
        let runs: Vec<Result<Option<f64>, Failure>> = xs
            .par_iter()
            .map(|x| {
                let c = linesail::case::with_overrides(
                    &case,
                    [(path.as_str(), x.to_string().as_str())],
                )
                .map_err(Failure::input)?;
                let s = run_one(&Variant {
                    label: format!("{path}={x}"),
                    case: c,
                })?;
                bar.inc(1);
                Ok((figure.get)(&s))
            })
            .collect();
        runs.into_iter()
            .map(|r| match r {
                Ok(v) => v,
                Err(e) => {
                    failure.get_or_insert(e);
                    None
                }
            })
            .collect()
    });
    bar.finish_and_clear();
    if let Some(e) = failure {
        return Err(e);
    }
    if a.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&linesail::report::with_overrides(
                json!({
                    "case": case.name,
                    "vary": path,
                    "figure": figure.key,
                    "target": target.value,
                    "band": target.band,
                    "ranges": result.ranges,
                    "jumps": result.jumps,
                    "best": result.best,
                    "resolution": result.resolution,
                    "points": result.points,
                }),
                loaded.overrides()
            ))
            .expect("json")
        );
        return Ok(());
    }
    fit_lines(
        &loaded.title(&[path.as_str()]),
        path,
        (lo, hi),
        figure,
        &target,
        &result,
    )?;
    Ok(())
}

/// The fit's result as text: the bands of the input that land the figure in the target's
/// band, the jumps across it, and the best point.
fn fit_lines(
    title: &str,
    path: &str,
    (lo, hi): (f64, f64),
    figure: Figure,
    target: &study::Target,
    result: &study::FitResult,
) -> Result<(), Failure> {
    // The input to the bisection's resolution, the figure to six significant digits.
    let d = linesail::study::decimals_for(result.resolution);
    outln!(
        "{}: {} in {} +- {} {} by {path} in {lo}..{hi} ({} runs, resolution {})",
        title,
        figure.label,
        target.value,
        target.band,
        figure.unit,
        result.points.len(),
        linesail::num::short_sig(result.resolution)
    );
    if result.ranges.is_empty() {
        outln!("  no value lands in the band");
    }
    for (a, b) in &result.ranges {
        outln!("  in the band: {path} from {a:.d$} to {b:.d$}");
    }
    for (a, b) in &result.jumps {
        outln!("  jumps across the target between {a:.d$} and {b:.d$}");
    }
    match result.best {
        Some((x, f)) => outln!(
            "  best: {path} = {x:.d$} gives {} = {}",
            figure.label,
            linesail::num::short(format!("{f:.5e}").parse().unwrap_or(f))
        ),
        None => outln!("  no run reached {}", figure.key),
    }
    Ok(())
}

/// The fit's search settings, within their ranges.
fn check_search(a: &FitArgs) -> Result<(), Failure> {
    if !(3..=1000).contains(&a.grid) {
        return Err(Failure::input(anyhow::anyhow!(
            "--grid must be from 3 to 1000, got {}",
            a.grid
        )));
    }
    if a.rounds > 30 {
        return Err(Failure::input(anyhow::anyhow!(
            "--rounds must be from 0 to 30, got {}",
            a.rounds
        )));
    }
    Ok(())
}
