//! `linesail size`: the best value of one design input that meets every requirement over a
//! flight envelope, by bracketing and bisection at each envelope point
//! (docs/guide/sizing.md); as a table, JSON and a chart.

use super::shard::{self, OutKind, ShardArgs};
use super::{load, CaseArgs, Failure};
use anyhow::{anyhow, Context};
use clap::Args;
use linesail::study::shard::Fingerprint;
use linesail::study::size::{search_line, Better, PointAnswer, SizeAsk, SizeSpec, Sizing};
use linesail::study::{rounding, Item};
use linesail::Case;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Arguments of `linesail size`.
#[derive(Args, Debug)]
#[command(group = clap::ArgGroup::new("better").required(true).args(["smallest", "largest"]))]
pub struct SizeArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The design input and its range: PATH=LO:HI, for example pilot.cds_scale=0.25:8.
    #[arg(long, value_name = "PATH=LO:HI")]
    pub vary: String,
    /// Smaller is better: the answer is the smallest value that meets every requirement
    /// (a pilot parachute, a bridle's length).
    #[arg(long)]
    pub smallest: bool,
    /// Larger is better: the answer is the largest value that meets every requirement.
    #[arg(long)]
    pub largest: bool,
    /// The answer's tolerance, in the design input's unit: the lattice's spacing is the
    /// range over the fewest power-of-two steps no coarser than this. Default: the range
    /// over 64.
    #[arg(long, value_name = "T")]
    pub tol: Option<f64>,
    /// An envelope axis: PATH=LO:HI:N, for example flight.aoa_deg=0:30:7. Repeatable, up to
    /// 3; none sizes at the case's own conditions. Each point starts from the answer of the
    /// point before it along the first axis.
    #[arg(long = "over", value_name = "PATH=LO:HI:N")]
    pub over: Vec<String>,
    /// A requirement on the run's summary: no_sail, or FIGURE<=X, FIGURE<X, FIGURE>=X,
    /// FIGURE>X with a figure of `linesail run CASE --json` (line_stretch_s<=0.35,
    /// canopy_stretch_snatch_lb<=120000, smallest_margin>=0.5). Repeatable; every one must
    /// hold.
    #[arg(long = "require", required = true, value_name = "REQUIREMENT")]
    pub require: Vec<String>,
    /// Dispersions (a spread file, RON, as for montecarlo): a requirement then holds when
    /// its probability of failing over --n draws is under --p at --confidence.
    #[arg(long, value_name = "FILE.ron")]
    pub spread: Option<PathBuf>,
    /// Draws per candidate value, with --spread.
    #[arg(long, default_value_t = 300, requires = "spread")]
    pub n: usize,
    /// The largest allowed probability of failing, with --spread (strictly between 0 and 1).
    #[arg(long, default_value_t = 0.01, requires = "spread")]
    pub p: f64,
    /// The confidence of the one-sided Clopper-Pearson bound, with --spread.
    #[arg(long, default_value_t = 0.9, requires = "spread")]
    pub confidence: f64,
    /// The draws' seed, with --spread: draw i is sample i of `montecarlo --seed SEED` of
    /// the candidate's case.
    #[arg(long, default_value_t = 1, requires = "spread")]
    pub seed: u64,
    /// Rounding-probe reruns that confirm each point's answer (without --spread; 0: none).
    #[arg(long, default_value_t = rounding::PROBES)]
    pub probes: usize,
    /// Draw the limiting value over the envelope into this PNG file.
    #[arg(long, value_name = "FILE.png")]
    pub png: Option<PathBuf>,
    /// Print the sizing as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Picture size in pixels.
    #[arg(long, default_value = "1400x900", value_name = "WxH", value_parser = linesail::export::parse_size)]
    pub size: [u32; 2],
    #[command(flatten)]
    pub shard: ShardArgs,
}

/// What fixes a sizing's outputs: its fingerprint's parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Params {
    spec: SizeSpec,
    size: [u32; 2],
    /// The case's title and the overrides' changes.
    #[serde(flatten)]
    heading: load::Heading,
}

fn spec(a: &SizeArgs, case: &Case) -> Result<SizeSpec, Failure> {
    let spread = match &a.spread {
        None => None,
        Some(path) => {
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("--spread: cannot read {name}"))
                .map_err(Failure::Input)?;
            Some((text, name))
        }
    };
    SizeAsk {
        vary: &a.vary,
        better: if a.largest {
            Better::Largest
        } else {
            Better::Smallest
        },
        tol: a.tol,
        over: &a.over,
        require: &a.require,
        spread: spread.as_ref().map(|(t, n)| (t.as_str(), n.as_str())),
        n: a.n,
        p: a.p,
        confidence: a.confidence,
        seed: a.seed,
        probes: a.probes,
    }
    .spec(case)
    .map_err(|e| Failure::input(anyhow!(e)))
}

/// Runs `linesail size`.
pub fn size(a: &SizeArgs) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case = loaded.case.clone();
    let spec = spec(a, &case)?;
    let varied: Vec<&str> = std::iter::once(spec.design.path.as_str())
        .chain(spec.over.iter().map(|o| o.path.as_str()))
        .collect();
    let params = Params {
        heading: loaded.heading(&varied),
        spec,
        size: a.size,
    };
    super::chart::need_renderer("--png", a.png.is_some())?;
    let shard = a.shard.resolve()?;
    shard::check_outputs(shard, &[("--png", &a.png)], a.json)?;
    let lines = run_lines(&params.spec, &case, shard);
    if let (Some(s), Some(part)) = (shard, &a.shard.part) {
        let fp = Fingerprint::new("size", &case, serde_json::to_value(&params).expect("json"));
        return shard::write_part(part, fp, s, params.spec.lines(), &lines);
    }
    let sizing = Sizing {
        spec: params.spec.clone(),
        points: lines.into_iter().flat_map(|(_, l)| l).collect(),
    };
    feasible(&sizing)?;
    if let Some(p) = &a.png {
        write(&case, &params, &sizing, OutKind::Png, p)?;
    }
    if a.json {
        out!("{}", json_text(&case, &params, &sizing));
    } else {
        out!("{}", table(&case, &params, &sizing));
    }
    Ok(())
}

/// Searches the lines `shard` owns (every line if `None`), lines side by side and each
/// verdict's runs on every core; the answers depend on the lines alone, not on the
/// threads.
fn run_lines(
    spec: &SizeSpec,
    case: &Case,
    shard: Option<linesail::study::shard::Shard>,
) -> Vec<(usize, Vec<PointAnswer>)> {
    let shard = shard.unwrap_or(linesail::study::shard::Shard::WHOLE);
    let mine: Vec<usize> = (0..spec.lines()).filter(|&l| shard.owns(l)).collect();
    // The bar counts envelope points: the runs each takes are not known ahead.
    let bar = shard::progress_in(mine.len() * spec.line_len(), "sizing", "points");
    let run = |cases: &[Case]| Some(cases.par_iter().map(Item::run).collect::<Vec<_>>());
    let out = mine
        .par_iter()
        .map(|&l| {
            let answers = search_line(spec, case, l, &run, || bar.inc(1))
                .expect("the command line's runner never stops");
            (l, answers.into_iter().map(|(_, a)| a).collect())
        })
        .collect();
    bar.finish_and_clear();
    out
}

/// Refuses a sizing with a point that no value helps: exit 2, naming each such point and
/// what fails at the worse end, with nothing written.
fn feasible(sizing: &Sizing) -> Result<(), Failure> {
    if sizing.infeasible().is_empty() {
        return Ok(());
    }
    Err(Failure::input(anyhow!(
        linesail::study::size::infeasible_text(sizing)
    )))
}

fn point_text(s: &SizeSpec, p: &PointAnswer) -> String {
    linesail::study::size::point_text(s, &p.at)
}

/// Writes the merged sizing to `out`.
pub fn merged(
    fp: &Fingerprint,
    items: Vec<serde_json::Value>,
    kind: OutKind,
    out: &Path,
) -> Result<(), Failure> {
    let mut params: Params = shard::params(fp)?;
    params.heading = params.heading.clipped();
    let case = shard::case(fp)?;
    params
        .spec
        .check(&case)
        .map_err(|e| Failure::input(anyhow!("the parts' sizing: {e}")))?;
    if kind == OutKind::Csv {
        return Err(Failure::input(anyhow!(
            "--out {}: a sizing merges to .json or .png",
            out.display()
        )));
    }
    shard::check_size(params.size)?;
    shard::check_total("lines", params.spec.lines(), items.len())?;
    let lines: Vec<Vec<PointAnswer>> = shard::typed(items)?;
    let points: Vec<PointAnswer> = lines.into_iter().flatten().collect();
    let spec = &params.spec;
    if points.len() != spec.points() || (0..points.len()).any(|i| points[i].at != spec.at(i)) {
        return Err(Failure::input(anyhow!(
            "the parts' points are not the {} of their envelope",
            spec.points()
        )));
    }
    let sizing = Sizing {
        spec: spec.clone(),
        points,
    };
    feasible(&sizing)?;
    write(&case, &params, &sizing, kind, out)
}

fn write(
    case: &Case,
    params: &Params,
    sizing: &Sizing,
    kind: OutKind,
    path: &Path,
) -> Result<(), Failure> {
    let bytes = match kind {
        OutKind::Json => json_text(case, params, sizing).into_bytes(),
        OutKind::Png => png(case, params, sizing)?,
        OutKind::Csv => unreachable!("refused before"),
    };
    linesail::files::write_atomic(path, &bytes).map_err(Failure::Input)
}

fn json_text(case: &Case, params: &Params, sizing: &Sizing) -> String {
    let doc = linesail::report::with_overrides(
        linesail::report::size(case, sizing),
        params.heading.overrides.clone(),
    );
    serde_json::to_string_pretty(&doc).expect("json") + "\n"
}

#[cfg(not(feature = "gui"))]
fn png(_: &Case, _: &Params, _: &Sizing) -> Result<Vec<u8>, Failure> {
    Err(super::chart::no_renderer("a PNG sizing chart"))
}

#[cfg(feature = "gui")]
fn png(case: &Case, params: &Params, sizing: &Sizing) -> Result<Vec<u8>, Failure> {
    let title = linesail::charts::size::title(params.heading.title(case), sizing);
    super::chart::png(params.size, |ui| {
        linesail::charts::size::show(ui, "cli", &title, sizing);
    })
}

fn table(case: &Case, params: &Params, sizing: &Sizing) -> String {
    let s = &sizing.spec;
    let d = &s.design;
    // To a tenth of the tolerance: lattice values are not round numbers.
    let dv = linesail::study::decimals_for(d.tolerance() / 10.0);
    let mut out = heading(case, params, s, dv);
    let answer = sizing.answer();
    let marked = answer.as_ref().map(|a| a.point);
    let grid = super::table::Table {
        corner: if s.over.is_empty() {
            "point".into()
        } else {
            s.over
                .iter()
                .map(|a| a.path.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        },
        headings: vec![
            d.path.clone(),
            "binds".into(),
            "bracket".into(),
            "runs".into(),
        ],
        rows: sizing
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| point_row(s, p, marked == Some(i), dv))
            .collect(),
    };
    out.push_str(&grid.render(super::table::width()));
    for (i, p) in sizing.points.iter().enumerate() {
        for n in &p.notes {
            out.push_str(&format!("  ? point {i} ({}): {n}\n", point_text(s, p)));
        }
    }
    if let Some(a) = &answer {
        let p = &sizing.points[a.point];
        out.push_str(&format!(
            "answer: {} = {:.dv$} (<), governed by {} ({})\n",
            d.path,
            a.value,
            point_text(s, p),
            if a.binding.is_empty() {
                "no requirement binds: the better end meets all".into()
            } else {
                a.binding.join(", ")
            }
        ));
    }
    if let (Some(a), Some(own)) = (&answer, linesail::case::real_at(case, &d.path)) {
        let meets = linesail::study::size::case_meets(sizing, case) == Some(true);
        out.push_str(&format!(
            "this case: {} = {own}, {}\n",
            d.path,
            if meets {
                "which meets the answer".to_string()
            } else {
                format!("short of the answer {:.dv$}", a.value)
            }
        ));
    }
    out.push_str(&format!(
        "runs: {} (the map on the same lattice: {} x {} values{} = {})\n",
        sizing.runs(),
        s.points(),
        d.steps + 1,
        s.dispersion
            .as_ref()
            .map_or(String::new(), |disp| format!(" x {} draws", disp.n)),
        s.map_runs()
    ));
    out
}

/// The table's first line: what is sized, to what, and how each value is judged.
fn heading(case: &Case, params: &Params, s: &SizeSpec, dv: usize) -> String {
    let d = &s.design;
    let better = match d.better {
        Better::Smallest => "smallest",
        Better::Largest => "largest",
    };
    let how = match &s.dispersion {
        None if s.probes > 0 => format!(
            "one run per value, the answer confirmed by {} rounding-probe reruns",
            s.probes
        ),
        None => "one run per value".into(),
        Some(disp) => format!(
            "P(fail) < {} at {} confidence over {} draws of {} (seed {})",
            disp.p, disp.confidence, disp.n, disp.source, disp.seed
        ),
    };
    format!(
        "{}: the {better} {} in {}..{} (tolerance {:.dv$}) meeting {}; {how}\n",
        params.heading.title(case),
        d.path,
        d.lo,
        d.hi,
        d.tolerance(),
        s.require
            .iter()
            .map(|r| r.text())
            .collect::<Vec<_>>()
            .join(", "),
    )
}

/// One point's row: where it is, its answer marked (`<` the governing point, `?` where the
/// verdicts were not monotone), what binds, the bracket and the runs.
fn point_row(s: &SizeSpec, p: &PointAnswer, governs: bool, dv: usize) -> (String, Vec<String>) {
    let label = if s.over.is_empty() {
        "the case".into()
    } else {
        s.over
            .iter()
            .zip(&p.at)
            .map(|(a, v)| format!("{v:.*}", a.decimals()))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mark = if governs {
        " <"
    } else if !p.monotone {
        " ?"
    } else {
        "  "
    };
    let value = p.value.map_or("none".into(), |v| format!("{v:.dv$}{mark}"));
    let binds = if p.binding.is_empty() {
        "none (the better end holds)".into()
    } else {
        p.binding.join(", ")
    };
    let bracket = p.bracket.map_or("-".into(), |[f, h]| {
        format!("{f:.dv$} fails, {h:.dv$} holds")
    });
    (label, vec![value, binds, bracket, p.runs.to_string()])
}
