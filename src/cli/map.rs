//! `linesail map`: a figure over a grid of two inputs, every cell a full run, with the
//! line-sail boundary; as a table, JSON, CSV and a heat map.

use super::shard::{self, csv_num, csv_text, OutKind, ShardArgs};
use super::{load, CaseArgs, Failure};
use anyhow::anyhow;
use clap::Args;
#[cfg(feature = "gui")]
use linesail::charts::map::Mark;
use linesail::study::map::{Map, MapSpec, DEFAULT_METRIC};
use linesail::study::shard::Fingerprint;
use linesail::study::{Axis, Figure, Item, FIGURES};
use linesail::Case;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Arguments of `linesail map`.
#[derive(Args, Debug)]
pub struct MapArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The horizontal axis: PATH=LO:HI:N (N from 1 to 1000, LO < HI), for example
    /// flight.aoa_deg=0:40:21.
    #[arg(long, value_name = "PATH=LO:HI:N")]
    pub x: String,
    /// The vertical axis, as --x; for example pilot.cds_scale=0.25:4:15.
    #[arg(long, value_name = "PATH=LO:HI:N")]
    pub y: String,
    /// The summary figure to map (see `linesail run CASE --json`).
    #[arg(long, default_value = DEFAULT_METRIC, value_name = "NAME")]
    pub metric: String,
    /// Mark a point on the picture: X,Y or X,Y,LABEL. Repeatable.
    #[arg(long = "mark", value_name = "X,Y[,LABEL]", value_parser = parse_mark, allow_hyphen_values = true)]
    pub marks: Vec<MarkArg>,
    /// Draw the heat map into this PNG file.
    #[arg(long, value_name = "FILE.png")]
    pub png: Option<PathBuf>,
    /// Write one row per cell to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Print the map as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Picture size in pixels.
    #[arg(long, default_value = "1400x900", value_name = "WxH", value_parser = linesail::export::parse_size)]
    pub size: [u32; 2],
    #[command(flatten)]
    pub shard: ShardArgs,
}

/// A marked point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MarkArg {
    /// Legend label.
    pub label: String,
    /// (x, y).
    pub at: [f64; 2],
}

fn parse_mark(s: &str) -> Result<MarkArg, String> {
    let mut parts = s.splitn(3, ',');
    let num = |p: Option<&str>| -> Result<f64, String> {
        p.and_then(|v| v.trim().parse::<f64>().ok())
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{s}` is not X,Y or X,Y,LABEL with finite numbers"))
    };
    let x = num(parts.next())?;
    let y = num(parts.next())?;
    let label = parts
        .next()
        .map(|l| l.trim().to_string())
        .unwrap_or_else(|| format!("({x}, {y})"));
    Ok(MarkArg { label, at: [x, y] })
}

/// What fixes a map's outputs: its fingerprint's parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Params {
    spec: MapSpec,
    marks: Vec<MarkArg>,
    size: [u32; 2],
    /// The case's title and the overrides' changes.
    #[serde(flatten)]
    heading: load::Heading,
}

/// Runs `linesail map`.
pub fn map(a: &MapArgs) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case = loaded.case.clone();
    let x = Axis::parse(&a.x, &case).map_err(|e| Failure::input(anyhow!("--x {}: {e}", a.x)))?;
    let y = Axis::parse(&a.y, &case).map_err(|e| Failure::input(anyhow!("--y {}: {e}", a.y)))?;
    if x.path == y.path {
        return Err(Failure::input(anyhow!(
            "--x and --y both vary {}: a map needs two different fields",
            x.path
        )));
    }
    if Figure::by_key(&a.metric).is_none() {
        return Err(Failure::input(anyhow!(
            "--metric {}: no such figure; the figures are {}",
            a.metric,
            Figure::keys().join(", ")
        )));
    }
    let params = Params {
        spec: MapSpec {
            x: x.clone(),
            y: y.clone(),
            metric: a.metric.clone(),
        },
        marks: a.marks.clone(),
        size: a.size,
        heading: loaded.heading(&[&x.path, &y.path]),
    };
    super::chart::need_renderer("--png", a.png.is_some())?;
    let shard = a.shard.resolve()?;
    shard::check_outputs(shard, &[("--png", &a.png), ("--csv", &a.csv)], a.json)?;
    let spec = &params.spec;
    let items = shard::run_items(spec.len(), shard, "mapping", |i| spec.run_cell(&case, i));
    if let (Some(s), Some(part)) = (shard, &a.shard.part) {
        let fp = Fingerprint::new("map", &case, serde_json::to_value(&params).expect("json"));
        return shard::write_part(part, fp, s, spec.len(), &items);
    }
    let items: Vec<Item> = items.into_iter().map(|(_, it)| it).collect();
    let map = Map::new(params.spec.clone(), &case, items);
    if let Some(p) = &a.png {
        write(&case, &params, &map, OutKind::Png, p)?;
    }
    if let Some(p) = &a.csv {
        write(&case, &params, &map, OutKind::Csv, p)?;
    }
    if a.json {
        out!("{}", json_text(&case, &params, &map));
    } else {
        out!("{}", table(&case, &params, &map));
    }
    Ok(())
}

/// Writes the merged map to `out`.
pub fn merged(
    fp: &Fingerprint,
    items: Vec<serde_json::Value>,
    kind: OutKind,
    out: &std::path::Path,
) -> Result<(), Failure> {
    let mut params: Params = shard::params(fp)?;
    // An edited part's title is cut as a fresh study's is.
    params.heading = params.heading.clipped();
    let case = shard::case(fp)?;
    // The parameters as a fresh `map` would check them.
    let bad = |axis: &str, e: String| Failure::input(anyhow!("the parts' {axis} axis: {e}"));
    params.spec.x.check(&case).map_err(|e| bad("x", e))?;
    params.spec.y.check(&case).map_err(|e| bad("y", e))?;
    if Figure::by_key(&params.spec.metric).is_none() {
        return Err(Failure::input(anyhow!(
            "the parts' metric {}: no such figure",
            linesail::num::clip(&params.spec.metric)
        )));
    }
    shard::check_size(params.size)?;
    shard::check_total("cells", params.spec.len(), items.len())?;
    let map = Map::new(params.spec.clone(), &case, shard::typed(items)?);
    write(&case, &params, &map, kind, out)
}

fn write(
    case: &Case,
    params: &Params,
    map: &Map,
    kind: OutKind,
    path: &std::path::Path,
) -> Result<(), Failure> {
    let bytes = match kind {
        OutKind::Json => json_text(case, params, map).into_bytes(),
        OutKind::Csv => csv(map).into_bytes(),
        OutKind::Png => png(case, params, map)?,
    };
    linesail::files::write_atomic(path, &bytes).map_err(Failure::Input)
}

#[cfg(not(feature = "gui"))]
fn png(_: &Case, _: &Params, _: &Map) -> Result<Vec<u8>, Failure> {
    Err(super::chart::no_renderer("a PNG map"))
}

#[cfg(feature = "gui")]
fn png(case: &Case, params: &Params, map: &Map) -> Result<Vec<u8>, Failure> {
    let marks: Vec<Mark> = params
        .marks
        .iter()
        .map(|m| Mark {
            label: m.label.clone(),
            at: m.at,
        })
        .collect();
    let figure = map.spec.figure().map_or(map.spec.metric.clone(), |f| {
        format!("{} ({})", f.key, f.unit)
    });
    let title = format!(
        "{}: {figure} over {} x {} runs; white: the line-sail boundary (overshoot = {:.3} ft); red: this case",
        params.heading.title(case),
        map.spec.x.n,
        map.spec.y.n,
        map.items
            .iter()
            .find(|i| i.error.is_none())
            .map_or(f64::NAN, |i| i.threshold_ft)
    );
    super::chart::png(params.size, |ui| {
        linesail::charts::map::show(ui, "cli", &title, map, &marks);
    })
}

fn csv(map: &Map) -> String {
    let s = &map.spec;
    let mut out = format!(
        "ix,iy,{},{},line_sail,{},error\n",
        csv_text(&s.x.path),
        csv_text(&s.y.path),
        FIGURES.iter().map(|f| f.key).collect::<Vec<_>>().join(",")
    );
    for (i, it) in map.items.iter().enumerate() {
        let (ix, iy) = s.cell(i);
        out.push_str(&format!(
            "{ix},{iy},{},{},{},{},{}\n",
            s.x.value(ix),
            s.y.value(iy),
            it.line_sail,
            it.figures
                .iter()
                .map(|v| csv_num(*v))
                .collect::<Vec<_>>()
                .join(","),
            csv_text(it.error.as_deref().unwrap_or(""))
        ));
    }
    out
}

fn json_text(case: &Case, params: &Params, map: &Map) -> String {
    let doc = linesail::report::with_overrides(
        linesail::report::map(case, map),
        params.heading.overrides.clone(),
    );
    serde_json::to_string_pretty(&doc).expect("json") + "\n"
}

/// A figure in a cell: four significant digits or so, as the map's colour scale reads it.
fn short(v: f64) -> String {
    if v.abs() >= 1000.0 {
        format!("{v:.0}")
    } else if v.abs() >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    }
}

fn table(case: &Case, params: &Params, map: &Map) -> String {
    let s = &map.spec;
    let mut out = format!(
        "{}: {} over {} (columns) and {} (rows); * line sail, ! run failed\n",
        params.heading.title(case),
        s.metric,
        s.x.path,
        s.y.path
    );
    // The axes to their grid's precision, one format along each (found once per axis: it
    // looks at every value).
    let (dx, dy) = (s.x.decimals(), s.y.decimals());
    let grid = super::table::Table {
        corner: String::new(),
        headings: (0..s.x.n)
            .map(|ix| format!("{:.dx$}", s.x.value(ix)))
            .collect(),
        rows: (0..s.y.n)
            .rev()
            .map(|iy| {
                let cells = (0..s.x.n)
                    .map(|ix| {
                        let it = &map.items[iy * s.x.n + ix];
                        match (&it.error, it.figure(&s.metric)) {
                            (Some(_), _) => "!".to_string(),
                            (None, None) => "-".to_string(),
                            (None, Some(v)) => {
                                format!("{}{}", short(v), if it.line_sail { "*" } else { " " })
                            }
                        }
                    })
                    .collect();
                (format!("{:.dy$}", s.y.value(iy)), cells)
            })
            .collect(),
    };
    out.push_str(&grid.render(super::table::width()));
    let failed: Vec<String> = map
        .items
        .iter()
        .enumerate()
        .filter_map(|(i, it)| it.error.as_ref().map(|e| format!("cell {i}: {e}")))
        .collect();
    for f in failed.iter().take(5) {
        out.push_str(&format!("  failed {f}\n"));
    }
    if let Some(answers) = map.pilot_answers() {
        let other = if s.y.path == linesail::study::map::PILOT_FACTOR {
            &s.x.path
        } else {
            &s.y.path
        };
        out.push_str(&format!(
            "smallest pilot factor without line sail, per {other} (grid value; boundary interpolated):\n"
        ));
        let (pilot, along) = if s.y.path == linesail::study::map::PILOT_FACTOR {
            (&s.y, &s.x)
        } else {
            (&s.x, &s.y)
        };
        // The grid value to the grid's precision; the interpolated boundary to one
        // decimal more, since it falls between grid values.
        let (coarse, along_d) = (pilot.decimals(), along.decimals());
        let fine = coarse + 1;
        for a in answers {
            let g = a
                .grid
                .map_or("none up to the largest".into(), |g| format!("{g:.coarse$}"));
            let i = a
                .interpolated
                .map_or(String::new(), |v| format!("  (boundary at {v:.fine$})"));
            out.push_str(&format!(
                "  {other} = {:>8}: {g}{i}\n",
                format!("{:.along_d$}", a.at)
            ));
        }
    }
    out
}
