//! `linesail montecarlo`: a case run over random draws of its uncertain inputs (a spread
//! file); the spread of the figures and the probability of line sail.

use super::shard::{self, csv_num, csv_text, OutKind, ShardArgs};
use super::{load, CaseArgs, Failure};
use anyhow::{anyhow, Context};
use clap::Args;
use linesail::study::montecarlo::{self as mc, McSummary, Sample, MAX_SAMPLES};
use linesail::study::shard::Fingerprint;
use linesail::study::spread::{self, Resolved};
use linesail::study::FIGURES;
use linesail::Case;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Arguments of `linesail montecarlo`.
#[derive(Args, Debug)]
pub struct MonteCarloArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The spread file (RON): which fields are uncertain and how (cases/f111_dispersions.ron).
    #[arg(long, value_name = "FILE.ron")]
    pub spread: PathBuf,
    /// Number of samples (1 to 1000000).
    #[arg(long, default_value_t = 1000)]
    pub n: usize,
    /// The random seed: the same seed gives the same samples, whatever the thread count or
    /// sharding.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write one row per sample (its inputs and figures) to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Draw the histograms into this PNG file.
    #[arg(long, value_name = "FILE.png")]
    pub png: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
    /// Picture size in pixels.
    #[arg(long, default_value = "1500x900", value_name = "WxH", value_parser = linesail::export::parse_size)]
    pub size: [u32; 2],
    #[command(flatten)]
    pub shard: ShardArgs,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Params {
    spread: String,
    inputs: Vec<Resolved>,
    n: usize,
    seed: u64,
    size: [u32; 2],
    /// The case's title and the overrides' changes.
    #[serde(flatten)]
    heading: load::Heading,
}

/// Runs `linesail montecarlo`.
pub fn montecarlo(a: &MonteCarloArgs) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case = loaded.case.clone();
    let name = a.spread.display().to_string();
    let text = std::fs::read_to_string(&a.spread)
        .with_context(|| format!("--spread: cannot read {name}"))
        .map_err(Failure::Input)?;
    let inputs = spread::parse(&text, &name, &case).map_err(|e| Failure::input(anyhow!(e)))?;
    if !(1..=MAX_SAMPLES).contains(&a.n) {
        return Err(Failure::input(anyhow!(
            "--n must be from 1 to {MAX_SAMPLES}, got {}",
            a.n
        )));
    }
    let params = Params {
        spread: name,
        inputs,
        n: a.n,
        seed: a.seed,
        size: a.size,
        heading: loaded.heading(&[]),
    };
    super::chart::need_renderer("--png", a.png.is_some())?;
    let shard = a.shard.resolve()?;
    shard::check_outputs(shard, &[("--png", &a.png), ("--csv", &a.csv)], a.json)?;
    let samples = shard::run_items(params.n, shard, "sampling", |i| {
        mc::run_sample(&case, &params.inputs, params.seed, i)
    });
    if let (Some(s), Some(part)) = (shard, &a.shard.part) {
        let fp = Fingerprint::new(
            "montecarlo",
            &case,
            serde_json::to_value(&params).expect("json"),
        );
        return shard::write_part(part, fp, s, params.n, &samples);
    }
    let samples: Vec<Sample> = samples.into_iter().map(|(_, s)| s).collect();
    let summary = mc::summarise(&samples);
    if let Some(p) = &a.png {
        write(&case, &params, &samples, &summary, OutKind::Png, p)?;
    }
    if let Some(p) = &a.csv {
        write(&case, &params, &samples, &summary, OutKind::Csv, p)?;
    }
    if a.json {
        out!("{}", json_text(&case, &params, &summary));
    } else {
        out!("{}", table(&case, &params, &summary));
    }
    Ok(())
}

/// Writes the merged study to `out`.
pub fn merged(
    fp: &Fingerprint,
    items: Vec<serde_json::Value>,
    kind: OutKind,
    out: &Path,
) -> Result<(), Failure> {
    let mut params: Params = shard::params(fp)?;
    // An edited part's title is cut as a fresh study's is.
    params.heading = params.heading.clipped();
    let case = shard::case(fp)?;
    spread::check_resolved(&params.inputs, &case).map_err(|e| {
        Failure::input(anyhow!(
            "the parts' spread {}: {e}",
            linesail::num::clip(&params.spread)
        ))
    })?;
    shard::check_size(params.size)?;
    shard::check_total("samples", params.n, items.len())?;
    let samples: Vec<Sample> = shard::typed(items)?;
    let summary = mc::summarise(&samples);
    write(&case, &params, &samples, &summary, kind, out)
}

fn write(
    case: &Case,
    params: &Params,
    samples: &[Sample],
    summary: &McSummary,
    kind: OutKind,
    path: &Path,
) -> Result<(), Failure> {
    let bytes = match kind {
        OutKind::Json => json_text(case, params, summary).into_bytes(),
        OutKind::Csv => csv(params, samples).into_bytes(),
        #[cfg(feature = "gui")]
        OutKind::Png => {
            let title = format!(
                "{}: {} Monte Carlo samples of {} (seed {})",
                params.heading.title(case),
                params.n,
                params.spread,
                params.seed
            );
            super::chart::png(params.size, |ui| {
                linesail::charts::histogram::show(ui, &title, samples, summary);
            })?
        }
        #[cfg(not(feature = "gui"))]
        OutKind::Png => return Err(super::chart::no_renderer("a PNG histogram")),
    };
    linesail::files::write_atomic(path, &bytes).map_err(Failure::Input)
}

fn csv(params: &Params, samples: &[Sample]) -> String {
    let mut out = format!(
        "sample,{},line_sail,{},error\n",
        params
            .inputs
            .iter()
            .map(|r| csv_text(&r.path))
            .collect::<Vec<_>>()
            .join(","),
        FIGURES.iter().map(|f| f.key).collect::<Vec<_>>().join(",")
    );
    for (i, s) in samples.iter().enumerate() {
        let inputs: Vec<String> = (0..params.inputs.len())
            .map(|k| csv_num(s.inputs.get(k).copied()))
            .collect();
        out.push_str(&format!(
            "{i},{},{},{},{}\n",
            inputs.join(","),
            s.item.line_sail,
            s.item
                .figures
                .iter()
                .map(|v| csv_num(*v))
                .collect::<Vec<_>>()
                .join(","),
            csv_text(s.item.error.as_deref().unwrap_or(""))
        ));
    }
    out
}

fn json_text(case: &Case, params: &Params, summary: &McSummary) -> String {
    let asked = linesail::report::MonteCarloAsked {
        spread: &params.spread,
        inputs: &params.inputs,
        n: params.n,
        seed: params.seed,
    };
    let doc = linesail::report::with_overrides(
        linesail::report::montecarlo(case, &asked, summary),
        params.heading.overrides.clone(),
    );
    serde_json::to_string_pretty(&doc).expect("json") + "\n"
}

fn table(case: &Case, params: &Params, s: &McSummary) -> String {
    let mut out = format!(
        "{}: {} samples of {} (seed {}), {} failed\n",
        params.heading.title(case),
        s.samples,
        params.spread,
        params.seed,
        s.failed
    );
    for r in &params.inputs {
        out.push_str(&format!("  input {:<32} {}\n", r.path, describe_dist(r)));
    }
    out.push_str(&format!(
        "  {:<28} {:>6} {:>11} {:>11} {:>11} {:>11} {:>11}\n",
        "figure", "n", "mean", "sd", "5 %", "50 %", "95 %"
    ));
    for (k, d) in &s.figures {
        match d {
            Some(d) => out.push_str(&format!(
                "  {k:<28} {:>6} {:>11.5} {:>11.5} {:>11.5} {:>11.5} {:>11.5}\n",
                d.n, d.mean, d.sd, d.p5, d.p50, d.p95
            )),
            None => out.push_str(&format!("  {k:<28} {:>6}\n", 0)),
        }
    }
    let p = s.line_sail;
    out.push_str(&format!(
        "  line sail in {} of {}: P = {:.4}, 95 % Wilson interval {:.4} to {:.4}\n",
        p.k, p.n, p.p, p.lo, p.hi
    ));
    out
}

fn describe_dist(r: &Resolved) -> String {
    use linesail::study::spread::Dist;
    let d = match r.dist {
        Dist::Normal { mean, sd } => format!("normal, mean {}, sd {sd}", mean.unwrap_or(f64::NAN)),
        Dist::Uniform { lo, hi } => format!("uniform {lo} to {hi}"),
        Dist::Triangular { lo, mode, hi } => format!("triangular {lo} to {hi}, mode {mode}"),
    };
    let b = |v: Option<f64>, open: &str| v.map_or(open.to_string(), |v| v.to_string());
    if r.lo.is_some() || r.hi.is_some() {
        format!(
            "{d}, drawn within {} to {}",
            b(r.lo, "-inf"),
            b(r.hi, "inf")
        )
    } else {
        d
    }
}
