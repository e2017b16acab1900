//! `--shard I/N` and `linesail merge`: a study split across processes or cluster jobs, each
//! writing a part file, reassembled into exactly the unsharded output.

use super::{check_writable, Failure};
use anyhow::{anyhow, Context};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use linesail::study::shard::{self, Fingerprint, Part, Shard};
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The sharding options of `sweep`, `map` and `montecarlo`.
#[derive(Args, Debug, Clone)]
pub struct ShardArgs {
    /// Run only the work items whose index mod N is I, and write them to --part: I/N
    /// (0 <= I < N), or `auto` to read a Slurm job array's SLURM_ARRAY_TASK_ID and
    /// SLURM_ARRAY_TASK_COUNT or a Kubernetes Indexed Job's JOB_COMPLETION_INDEX (with
    /// --shards N). Reassemble the parts with `linesail merge`.
    #[arg(long, value_name = "I/N|auto", requires = "part")]
    pub shard: Option<String>,
    /// The shard count for --shard auto under a Kubernetes Indexed Job (its completions).
    #[arg(long, value_name = "N")]
    pub shards: Option<usize>,
    /// The part file a shard writes (JSON).
    #[arg(long, value_name = "FILE.json", requires = "shard")]
    pub part: Option<PathBuf>,
}

impl ShardArgs {
    /// The shard to run, or `None` for the whole study in this process.
    pub fn resolve(&self) -> Result<Option<Shard>, Failure> {
        let Some(spec) = &self.shard else {
            if self.shards.is_some() {
                return Err(Failure::input(anyhow!("--shards N is for --shard auto")));
            }
            return Ok(None);
        };
        let s = if spec == "auto" {
            Shard::auto(|k| std::env::var(k).ok(), self.shards)
        } else {
            if self.shards.is_some() {
                return Err(Failure::input(anyhow!(
                    "--shards N is for --shard auto; --shard {spec} gives its own count"
                )));
            }
            Shard::parse(spec)
        };
        let s = s.map_err(|e| Failure::input(anyhow!("--shard {spec}: {e}")))?;
        if let Some(p) = &self.part {
            check_writable(p).map_err(Failure::Input)?;
        }
        Ok(Some(s))
    }
}

/// Checks a study's own outputs against its sharding: a shard writes only its part, so
/// `outputs` (the files asked for, by flag) and `json` must be absent; otherwise each file
/// asked for must be writable, before any run is spent.
pub fn check_outputs(
    shard: Option<Shard>,
    outputs: &[(&str, &Option<PathBuf>)],
    json: bool,
) -> Result<(), Failure> {
    let asked: Vec<&str> = outputs
        .iter()
        .filter(|(_, p)| p.is_some())
        .map(|(flag, _)| *flag)
        .chain(json.then_some("--json"))
        .collect();
    if shard.is_some() && !asked.is_empty() {
        return Err(Failure::input(anyhow!(
            "a shard writes only its --part; merge the parts for {}",
            asked.join(", ")
        )));
    }
    for (_, p) in outputs {
        if let Some(p) = p {
            check_writable(p).map_err(Failure::Input)?;
        }
    }
    Ok(())
}

/// A progress bar on stderr counting runs (hidden when stderr is not a terminal).
pub fn progress(total: usize, what: &str) -> ProgressBar {
    progress_in(total, what, "runs")
}

/// A progress bar on stderr counting `unit` (hidden when stderr is not a terminal).
pub fn progress_in(total: usize, what: &str, unit: &str) -> ProgressBar {
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{msg}} [{{bar:30}}] {{pos}}/{{len}} {unit} {{elapsed}} (eta {{eta}})"
        ))
        .expect("a valid template")
        .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

/// Runs the items of `shard` among `total` (every item if `None`), on every core, in
/// index order whatever the thread count.
pub fn run_items<T: Send>(
    total: usize,
    shard: Option<Shard>,
    what: &str,
    run: impl Fn(usize) -> T + Sync,
) -> Vec<(usize, T)> {
    let shard = shard.unwrap_or(Shard::WHOLE);
    let mine: Vec<usize> = (0..total).filter(|&i| shard.owns(i)).collect();
    let bar = progress(mine.len(), what);
    let out = mine
        .par_iter()
        .map(|&i| {
            let r = run(i);
            bar.inc(1);
            (i, r)
        })
        .collect();
    bar.finish_and_clear();
    out
}

/// Writes a shard's part file.
pub fn write_part<T: Serialize>(
    path: &Path,
    fingerprint: Fingerprint,
    shard: Shard,
    total: usize,
    items: &[(usize, T)],
) -> Result<(), Failure> {
    let part = Part {
        fingerprint,
        shard,
        total,
        items: items
            .iter()
            .map(|(i, t)| (*i, serde_json::to_value(t).expect("an item serializes")))
            .collect(),
    };
    let text = serde_json::to_string(&part).expect("a part serializes");
    linesail::files::write_atomic(path, text.as_bytes()).map_err(Failure::Input)?;
    eprintln!(
        "shard {}/{}: {} of {} items written to {}",
        shard.index,
        shard.count,
        items.len(),
        total,
        path.display()
    );
    Ok(())
}

/// The output a merge writes, by the extension of --out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OutKind {
    /// The study as JSON, exactly what `--json` prints.
    Json,
    /// The CSV that `--csv` writes.
    Csv,
    /// The chart that `--png` writes.
    Png,
}

/// Arguments of `linesail merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The part files of one study (every shard's).
    #[arg(required = true, value_name = "PARTS")]
    pub parts: Vec<PathBuf>,
    /// The output: FILE.json (what --json prints), FILE.csv (what --csv writes) or FILE.png
    /// (what --png draws; map and montecarlo).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// Reads and merges the parts; the study's fingerprint and its items in index order.
pub fn read_and_merge(
    a: &MergeArgs,
) -> Result<(Fingerprint, Vec<serde_json::Value>, OutKind), Failure> {
    let kind = match a.out.extension().and_then(|e| e.to_str()) {
        Some("json") => OutKind::Json,
        Some("csv") => OutKind::Csv,
        Some("png") => OutKind::Png,
        _ => {
            return Err(Failure::input(anyhow!(
                "--out {}: the extension must be .json, .csv or .png",
                a.out.display()
            )))
        }
    };
    super::chart::need_renderer("--out FILE.png", matches!(kind, OutKind::Png))?;
    check_writable(&a.out).map_err(Failure::Input)?;
    let mut parts = Vec::new();
    for p in &a.parts {
        let name = p.display().to_string();
        let text = std::fs::read_to_string(p)
            .with_context(|| format!("cannot read {name}"))
            .map_err(Failure::Input)?;
        let part: Part = serde_json::from_str(&text).map_err(|e| {
            Failure::input(anyhow!(
                "{name}:{}:{}: not a linesail part file ({e})",
                e.line(),
                e.column()
            ))
        })?;
        parts.push((name, part));
    }
    let (fp, items) = shard::merge(&parts).map_err(|e| Failure::input(anyhow!(e)))?;
    if fp.version != env!("CARGO_PKG_VERSION") {
        return Err(Failure::input(anyhow!(
            "the parts were written by linesail {}; this is {}: merge them with that version",
            fp.version,
            env!("CARGO_PKG_VERSION")
        )));
    }
    Ok((fp, items, kind))
}

/// The items as their type.
pub fn typed<T: serde::de::DeserializeOwned>(
    items: Vec<serde_json::Value>,
) -> Result<Vec<T>, Failure> {
    items
        .into_iter()
        .enumerate()
        .map(|(i, v)| {
            serde_json::from_value(v)
                .map_err(|e| Failure::input(anyhow!("item {i} is not of this study ({e})")))
        })
        .collect()
}

/// A study's parameters back from its fingerprint.
pub fn params<T: serde::de::DeserializeOwned>(fp: &Fingerprint) -> Result<T, Failure> {
    serde_json::from_value(fp.params.clone()).map_err(|e| {
        Failure::input(anyhow!(
            "the parts' study parameters do not read back ({e})"
        ))
    })
}

/// The study's case back from its fingerprint, validated as a case file is.
pub fn case(fp: &Fingerprint) -> Result<linesail::Case, Failure> {
    let case: linesail::Case = serde_json::from_value(fp.case.clone())
        .map_err(|e| Failure::input(anyhow!("the parts' case does not read back ({e})")))?;
    linesail::case::validate(&case)
        .map_err(|e| Failure::input(anyhow!("the parts' case is not a valid case: {e}")))?;
    Ok(case)
}

/// Refuses parts whose item count is not the one their parameters make.
pub fn check_total(what: &str, expected: usize, got: usize) -> Result<(), Failure> {
    if expected == got {
        return Ok(());
    }
    Err(Failure::input(anyhow!(
        "the parts hold {got} items, but their parameters make {expected} {what}"
    )))
}

/// Refuses a picture size outside what the command line takes (`--size`).
pub fn check_size(size: [u32; 2]) -> Result<(), Failure> {
    let (lo, hi) = linesail::export::SIZE_RANGE;
    if size.iter().all(|s| (lo..=hi).contains(s)) {
        return Ok(());
    }
    Err(Failure::input(anyhow!(
        "the parts' picture size {}x{}: each side must be {lo} to {hi} px",
        size[0],
        size[1]
    )))
}

/// Formats a figure for CSV: shortest text that reads back to the same number; empty for none.
pub fn csv_num(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v}"))
}

/// Quotes a CSV field if it needs it.
pub fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}
