//! `linesail sweep`: one run per value of one field, tabulated; shardable.

use super::shard::{self, csv_num, OutKind, ShardArgs};
use super::study::fmt;
use super::{load, CaseArgs, Failure};
use anyhow::anyhow;
use clap::Args;
use linesail::study::{self, shard::Fingerprint, Item, FIGURES};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Arguments of `linesail sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// PATH=START:STOP:COUNT (evenly spaced, ends included) or PATH=A,B,C.
    #[arg(long = "vary", value_name = "PATH=VALUES", value_parser = load::parse_set)]
    pub vary: (String, String),
    /// Print the sweep as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write one row per value to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    #[command(flatten)]
    pub shard: ShardArgs,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Params {
    path: String,
    values: Vec<String>,
}

/// Runs `linesail sweep`.
pub fn sweep(a: &SweepArgs) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case = loaded.case.clone();
    let (path, spec) = &a.vary;
    let values = study::sweep_values(spec)
        .map_err(|e| Failure::input(anyhow!("--vary {path}={spec}: {e}")))?;
    let variants = study::sweep_variants(&case, path, &values).map_err(Failure::input)?;
    let shard = a.shard.resolve()?;
    shard::check_outputs(shard, &[("--csv", &a.csv)], a.json)?;
    let items = shard::run_items(variants.len(), shard, "sweeping", |i| {
        Item::run(&variants[i].case)
    });
    // A sweep is a short table: a run that fails fails it, sharded or not.
    if let Some((i, e)) = items
        .iter()
        .find_map(|(i, it)| it.error.as_ref().map(|e| (*i, e)))
    {
        return Err(Failure::Run(anyhow!("{}: {e}", variants[i].label)));
    }
    let params = Params {
        path: path.clone(),
        values,
    };
    if let (Some(s), Some(part)) = (shard, &a.shard.part) {
        let fp = Fingerprint::new("sweep", &case, serde_json::to_value(&params).expect("json"));
        return shard::write_part(part, fp, s, variants.len(), &items);
    }
    let items: Vec<Item> = items.into_iter().map(|(_, it)| it).collect();
    if let Some(p) = &a.csv {
        write(&params, &items, OutKind::Csv, p)?;
    }
    if a.json {
        out!("{}", json_text(&params, &items));
        return Ok(());
    }
    outln!("{}: sweep of {path}", loaded.title(&[path.as_str()]));
    let table = super::table::Table {
        corner: path.rsplit('.').next().unwrap_or(path).to_string(),
        headings: FIGURES
            .iter()
            .map(|f| {
                f.key
                    .trim_end_matches("_ft_s")
                    .trim_end_matches("_s")
                    .to_string()
            })
            .chain(["line sail".to_string()])
            .collect(),
        rows: params
            .values
            .iter()
            .zip(&items)
            .map(|(v, it)| {
                let cells = it
                    .figures
                    .iter()
                    .map(|x| fmt(*x))
                    .chain([if it.line_sail { "yes" } else { "no" }.to_string()])
                    .collect();
                (v.clone(), cells)
            })
            .collect(),
    };
    out!("{}", table.render(super::table::width()));
    Ok(())
}

/// Writes the merged sweep to `out`.
pub fn merged(
    fp: &Fingerprint,
    items: Vec<serde_json::Value>,
    kind: OutKind,
    out: &Path,
) -> Result<(), Failure> {
    let params: Params = shard::params(fp)?;
    // The field and every value as a fresh `sweep` would check them.
    let case = shard::case(fp)?;
    study::sweep_variants(&case, &params.path, &params.values)
        .map_err(|e| Failure::input(anyhow!("the parts' sweep: {e}")))?;
    shard::check_total("values", params.values.len(), items.len())?;
    if kind == OutKind::Png {
        return Err(Failure::input(anyhow!(
            "--out {}: a sweep merges to .json or .csv",
            out.display()
        )));
    }
    write(&params, &shard::typed(items)?, kind, out)
}

fn write(params: &Params, items: &[Item], kind: OutKind, path: &Path) -> Result<(), Failure> {
    let text = match kind {
        OutKind::Csv => csv(params, items),
        _ => json_text(params, items),
    };
    linesail::files::write_atomic(path, text.as_bytes()).map_err(Failure::Input)
}

fn csv(params: &Params, items: &[Item]) -> String {
    let mut out = format!(
        "{},line_sail,{}\n",
        super::shard::csv_text(&params.path),
        FIGURES.iter().map(|f| f.key).collect::<Vec<_>>().join(",")
    );
    for (v, it) in params.values.iter().zip(items) {
        out.push_str(&format!(
            "{},{},{}\n",
            super::shard::csv_text(v),
            it.line_sail,
            it.figures
                .iter()
                .map(|x| csv_num(*x))
                .collect::<Vec<_>>()
                .join(",")
        ));
    }
    out
}

fn json_text(params: &Params, items: &[Item]) -> String {
    let doc = linesail::report::sweep(&params.path, &params.values, items);
    serde_json::to_string_pretty(&doc).expect("json") + "\n"
}
