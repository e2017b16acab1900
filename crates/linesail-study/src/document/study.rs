//! A study's report: the JSON of `converge`, `map`, `montecarlo` or `size` laid out as tables and
//! charts, every figure a cell that names its place in the JSON, as a run's report does.

use super::chart::{Chart, Series};
use super::html::{self, escape, figure_cell, td, td_class, th};
use super::Provenance;
use crate::study::FIGURES;
use serde_json::{json, Value};
use std::fmt::Write;

/// Which study a JSON document is, by its fields.
fn kind(doc: &Value) -> Option<&'static str> {
    let o = doc.as_object()?;
    if o.contains_key("variants") && o.contains_key("refine") {
        Some("converge")
    } else if o.contains_key("cells") && o.contains_key("x") && o.contains_key("y") {
        Some("map")
    } else if o.contains_key("spread") && o.contains_key("figures") {
        Some("montecarlo")
    } else if o.contains_key("design") && o.contains_key("points") {
        Some("size")
    } else {
        None
    }
}

fn unit_of(key: &str) -> &'static str {
    FIGURES.iter().find(|f| f.key == key).map_or("", |f| f.unit)
}

fn label_of(key: &str) -> String {
    FIGURES
        .iter()
        .find(|f| f.key == key)
        .map_or_else(|| key.to_string(), |f| f.label.to_string())
}

/// A study's JSON and the key the page embeds it under: a cell names its figure by the
/// pointer into the study's document, under that key.
struct Doc<'a> {
    v: &'a Value,
    kind: &'static str,
}

impl Doc<'_> {
    /// The page's pointer of a place in the study's document.
    fn at(&self, pointer: &str) -> String {
        format!("/{}{pointer}", self.kind)
    }

    /// A count (runs, samples) at `pointer` in the study's document, as a whole-number
    /// cell.
    fn count(&self, pointer: &str) -> String {
        match self.v.pointer(pointer).and_then(Value::as_f64) {
            Some(x) => html::data_cell(
                "num",
                &self.at(pointer),
                &html::exact(x),
                &format!("{x:.0}"),
            ),
            None => html::figure_cell(&self.at(pointer), None, "", "-"),
        }
    }

    /// The figure at `pointer` in the study's document, as a cell.
    fn cell(&self, pointer: &str, unit: &str) -> String {
        figure_cell(
            &self.at(pointer),
            self.v.pointer(pointer).and_then(Value::as_f64),
            unit,
            "-",
        )
    }
}

/// A study's report as one HTML page: `doc` is the study's JSON as its command printed
/// it, `source` the file's name. An error says what the document is not.
pub fn study(doc: &Value, source: &str, prov: &Provenance) -> Result<String, String> {
    let Some(k) = kind(doc) else {
        return Err(format!(
            "{source}: not the JSON of `converge`, `map`, `montecarlo` or `size` (it has none of their fields: variants, cells, spread, design); a run's report is made from its case: linesail report CASE"
        ));
    };
    let case = doc.get("case").and_then(Value::as_str).unwrap_or("?");
    let title = format!("{k} study of {case}");
    let mut o = String::new();
    super::page::open_page(&mut o, &title);
    let _ = writeln!(o, "<h1>{}</h1>", escape(&title));
    if let Some(ov) = doc.get("overrides").and_then(Value::as_object) {
        let sets: Vec<String> = ov.iter().map(|(p, v)| format!("{p} = {v}")).collect();
        let _ = writeln!(
            o,
            "<p>Overrides: <code>{}</code></p>",
            escape(&sets.join(", "))
        );
    }
    let d = Doc { v: doc, kind: k };
    match k {
        "converge" => converge(&mut o, &d),
        "map" => map(&mut o, &d),
        "size" => size(&mut o, &d),
        _ => montecarlo(&mut o, &d),
    }
    super::page::close_page(
        &mut o,
        prov,
        &[("study file", source.to_string())],
        &json!({ k: doc }),
    );
    Ok(o)
}

fn converge(o: &mut String, d: &Doc) {
    let doc = d.v;
    let refine = doc.get("refine").and_then(Value::as_str).unwrap_or("");
    let _ = writeln!(
        o,
        "<p>Refinement: <b>{}</b>. Each variant's levels, then each figure's change between the two finest levels, its observed order and Richardson's estimate of its limit.</p>",
        escape(refine)
    );
    let empty = Vec::new();
    let variants = doc
        .get("variants")
        .and_then(Value::as_array)
        .unwrap_or(&empty);
    for (vi, v) in variants.iter().enumerate() {
        let name = v.get("variant").and_then(Value::as_str).unwrap_or("");
        let _ = writeln!(o, "<h2>{}</h2>", escape(name));
        let levels = v.get("levels").and_then(Value::as_array).unwrap_or(&empty);
        levels_table(o, d, vi, levels);
        analysis_table(o, d, vi, v);
        level_charts(o, name, levels);
    }
}

/// A variant's levels: each one's factor, nodes and step, and the headline figures.
fn levels_table(o: &mut String, d: &Doc, vi: usize, levels: &[Value]) {
    let shown = [
        "line_stretch_s",
        "canopy_stretch_s",
        "max_overshoot_ft",
        "canopy_stretch_snatch_lb",
        "smallest_margin",
    ];
    let mut head = vec!["factor".to_string(), "nodes".into(), "dt, s".into()];
    head.extend(
        shown
            .iter()
            .map(|k| format!("{} ({})", label_of(k), unit_of(k))),
    );
    let rows: Vec<Vec<String>> = levels
        .iter()
        .enumerate()
        .map(|(li, l)| {
            let p = |f: &str| format!("/variants/{vi}/levels/{li}/{f}");
            let n = |f: &str| l.get(f).and_then(Value::as_u64).unwrap_or(0);
            let mut r = vec![
                td_class("num", &format!("{}", n("factor"))),
                td_class(
                    "num",
                    &format!("{} + {}", n("line_nodes"), n("canopy_nodes")),
                ),
                {
                    let dt = l.get("dt_s").and_then(Value::as_f64);
                    html::data_cell(
                        "num",
                        &d.at(&p("dt_s")),
                        &dt.map_or("null".into(), html::exact),
                        &dt.map_or("-".into(), |x| format!("{x:.3e}")),
                    )
                },
            ];
            r.extend(shown.iter().map(|k| d.cell(&p(k), unit_of(k))));
            r
        })
        .collect();
    let heads: Vec<&str> = head.iter().map(String::as_str).collect();
    html::table(o, "levels", "levels", &heads, &rows);
}

/// A variant's analysis: each figure's change between the two finest levels (flagged past
/// the rounding floor's flag), its observed order, its limit and its behaviour.
fn analysis_table(o: &mut String, d: &Doc, vi: usize, v: &Value) {
    let rows: Vec<Vec<String>> = FIGURES
        .iter()
        .filter_map(|f| {
            let a = v.get("analysis")?.get(f.key)?;
            let p = |x: &str| format!("/variants/{vi}/analysis/{}/{x}", f.key);
            let change = a.get("finest_change").and_then(Value::as_f64);
            let flagged = change.is_some_and(|c| c.abs() > crate::study::rounding::FLAG_CHANGE);
            Some(vec![
                th(&format!("{} ({})", f.label, f.unit)),
                html::data_cell(
                    if flagged { "num warn" } else { "num" },
                    &d.at(&p("finest_change")),
                    &change.map_or("null".into(), html::exact),
                    &change.map_or("-".into(), |c| format!("{:.2} %", c * 100.0)),
                ),
                d.cell(&p("order"), ""),
                d.cell(&p("limit"), f.unit),
                td(a.get("behaviour").and_then(Value::as_str).unwrap_or("")),
            ])
        })
        .collect();
    html::table(
        o,
        "analysis",
        "analysis",
        &["figure", "finest change", "order", "limit", "behaviour"],
        &rows,
    );
}

/// The line stretch and the overshoot by level, a chart each.
fn level_charts(o: &mut String, name: &str, levels: &[Value]) {
    for key in ["line_stretch_s", "max_overshoot_ft"] {
        let pts: Vec<Option<(f64, f64)>> = levels
            .iter()
            .map(|l| Some((l.get("factor")?.as_f64()?, l.get(key)?.as_f64()?)))
            .collect();
        let c = Chart {
            title: format!("{} by level", label_of(key)),
            x_label: "refinement factor".into(),
            y_label: format!("{}, {}", label_of(key), unit_of(key)),
            series: vec![Series {
                name: name.into(),
                points: pts,
                dashed: false,
                steps: false,
            }],
            marks: vec![],
            from_zero: false,
        };
        super::page::figure(
            o,
            &c,
            &format!("{} at each level of the refinement.", label_of(key)),
        );
    }
}

/// The colour of a map's cell: white (0) to dark blue (1).
fn shade(f: f64) -> String {
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let c = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        c(247.0, 8.0),
        c(251.0, 48.0),
        c(255.0, 107.0)
    )
}

fn map(o: &mut String, d: &Doc) {
    let doc = d.v;
    let axis = |k: &str| -> Option<MapAxis> {
        let a = doc.get(k)?;
        Some((
            a.get("path")?.as_str()?.to_string(),
            a.get("lo")?.as_f64()?,
            a.get("hi")?.as_f64()?,
            a.get("n")?.as_u64()? as usize,
        ))
    };
    let (Some(x), Some(y)) = (axis("x"), axis("y")) else {
        let _ = writeln!(o, "<p class=\"warn\">The map's axes could not be read.</p>");
        return;
    };
    let metric = doc
        .get("metric")
        .and_then(Value::as_str)
        .unwrap_or("max_overshoot_ft")
        .to_string();
    let _ = writeln!(
        o,
        "<p>{} over <code>{}</code> ({} to {}, {} values) and <code>{}</code> ({} to {}, {} values); shaded from the smallest value (white) to the largest (blue), the cells that sail outlined in red, the line-sail boundary drawn.</p>",
        escape(&label_of(&metric)),
        escape(&x.0), x.1, x.2, x.3,
        escape(&y.0), y.1, y.2, y.3
    );
    let empty = Vec::new();
    let cells = doc.get("cells").and_then(Value::as_array).unwrap_or(&empty);
    let (svg, lo, hi) = map_svg(doc, cells, &metric, &x, &y);
    let _ = writeln!(
        o,
        "<figure>\n{svg}<figcaption>{} from {} to {} over the grid; the cells that sail outlined in red.</figcaption>\n</figure>",
        escape(&label_of(&metric)),
        html::number(lo, unit_of(&metric)),
        html::number(hi, unit_of(&metric))
    );
    map_answers(o, d, &x, &y);
    map_cells(o, d, cells, &metric, &x, &y);
}

/// A map's axis: its field's path, its first and last value, its count.
type MapAxis = (String, f64, f64, usize);

/// The map drawn as SVG, each cell shaded by `metric` between its smallest and largest
/// value (returned beside it), the cells that sail outlined, the boundary drawn.
fn map_svg(
    doc: &Value,
    cells: &[Value],
    metric: &str,
    x: &MapAxis,
    y: &MapAxis,
) -> (String, f64, f64) {
    let vals: Vec<f64> = cells
        .iter()
        .filter_map(|c| c.get(metric)?.as_f64())
        .collect();
    let (lo, hi) = vals
        .iter()
        .fold((f64::MAX, f64::MIN), |a, &v| (a.0.min(v), a.1.max(v)));
    let (w, h) = (720.0, 420.0);
    let (l, t, pw, ph) = (80.0, 20.0, 600.0, 340.0);
    let (cw, chh) = (pw / x.3.max(1) as f64, ph / y.3.max(1) as f64);
    let step = |a: &(String, f64, f64, usize)| {
        if a.3 > 1 {
            (a.2 - a.1) / (a.3 - 1) as f64
        } else {
            1.0
        }
    };
    let (sxs, sys) = (step(x), step(y));
    let px = |v: f64| l + ((v - x.1) / sxs + 0.5) * cw;
    let py = |v: f64| t + ph - ((v - y.1) / sys + 0.5) * chh;
    let mut svg = format!(
        "<svg viewBox=\"0 0 {w} {h}\" width=\"{w}\" height=\"{h}\" role=\"img\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"11\"><title>map</title>\n"
    );
    for c in cells {
        let (Some(ix), Some(iy)) = (
            c.get("ix").and_then(Value::as_u64),
            c.get("iy").and_then(Value::as_u64),
        ) else {
            continue;
        };
        let v = c.get(metric).and_then(Value::as_f64);
        let f = v.map_or(
            f64::NAN,
            |v| if hi > lo { (v - lo) / (hi - lo) } else { 0.0 },
        );
        let sail = c.get("line_sail").and_then(Value::as_bool) == Some(true);
        let _ = writeln!(
            svg,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{cw:.2}\" height=\"{chh:.2}\" fill=\"{}\" stroke=\"{}\" stroke-width=\"{}\"/>",
            l + ix as f64 * cw,
            t + ph - (iy as f64 + 1.0) * chh,
            if v.is_some() { shade(f) } else { "#bbbbbb".into() },
            if sail { "#d1495b" } else { "#ffffff" },
            if sail { 2 } else { 1 }
        );
    }
    if let Some(segs) = doc.get("boundary").and_then(Value::as_array) {
        for s in segs {
            let p = |i: usize, j: usize| s.get(i)?.get(j)?.as_f64();
            if let (Some(a), Some(b), Some(c), Some(d)) = (p(0, 0), p(0, 1), p(1, 0), p(1, 1)) {
                let _ = writeln!(
                    svg,
                    "<line x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"#111\" stroke-width=\"2.5\"/>",
                    px(a), py(b), px(c), py(d)
                );
            }
        }
    }
    for i in 0..x.3 {
        let v = x.1 + i as f64 * sxs;
        let _ = writeln!(
            svg,
            "<text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{}</text>",
            px(v),
            t + ph + 14.0,
            trim(v)
        );
    }
    for j in 0..y.3 {
        let v = y.1 + j as f64 * sys;
        let _ = writeln!(
            svg,
            "<text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"end\">{}</text>",
            l - 6.0,
            py(v) + 4.0,
            trim(v)
        );
    }
    let _ = writeln!(
        svg,
        "<text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{}</text><text transform=\"translate(14 {:.2}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n</svg>",
        l + pw / 2.0, h - 18.0, escape(&x.0), t + ph / 2.0, escape(&y.0)
    );
    (svg, lo, hi)
}

/// The smallest pilot factor without sail along the map's other axis, where it has one.
fn map_answers(o: &mut String, d: &Doc, x: &MapAxis, y: &MapAxis) {
    let doc = d.v;
    if let Some(ans) = doc
        .get("smallest_pilot_factor_without_sail")
        .and_then(Value::as_array)
    {
        let rows: Vec<Vec<String>> = ans
            .iter()
            .enumerate()
            .map(|(i, _)| {
                let p = |f: &str| format!("/smallest_pilot_factor_without_sail/{i}/{f}");
                vec![
                    d.cell(&p("at"), ""),
                    d.cell(&p("grid"), ""),
                    d.cell(&p("interpolated"), ""),
                ]
            })
            .collect();
        let other = if x.0 == "pilot.cds_scale" { &y.0 } else { &x.0 };
        html::table(
            o,
            "answers",
            "the smallest pilot factor without sail",
            &[other.as_str(), "on the grid", "interpolated"],
            &rows,
        );
    }
}

/// Every cell's row.
fn map_cells(o: &mut String, d: &Doc, cells: &[Value], metric: &str, x: &MapAxis, y: &MapAxis) {
    let mut rows = Vec::new();
    for (i, c) in cells.iter().enumerate() {
        let p = |f: &str| format!("/cells/{i}/{f}");
        let sail = c.get("line_sail").and_then(Value::as_bool) == Some(true);
        rows.push(vec![
            d.cell(&p("x"), ""),
            d.cell(&p("y"), ""),
            if sail {
                td_class("warn", "yes")
            } else {
                td("no")
            },
            d.cell(&p(metric), unit_of(metric)),
            d.cell(&p("line_stretch_s"), "s"),
            d.cell(&p("canopy_stretch_snatch_lb"), "lb"),
            td(c.get("error").and_then(Value::as_str).unwrap_or("")),
        ]);
    }
    let m = label_of(metric);
    html::table(
        o,
        "long",
        "every cell",
        &[
            x.0.as_str(),
            y.0.as_str(),
            "line sail",
            m.as_str(),
            "line stretch",
            "canopy-stretch snatch",
            "error",
        ],
        &rows,
    );
}

fn trim(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn montecarlo(o: &mut String, d: &Doc) {
    let doc = d.v;
    let n = doc.get("samples").and_then(Value::as_u64).unwrap_or(0);
    let _ = writeln!(
        o,
        "<p>{} samples of <code>{}</code> (seed {}), {} failed.</p>",
        n,
        escape(doc.get("spread").and_then(Value::as_str).unwrap_or("")),
        doc.get("seed").and_then(Value::as_u64).unwrap_or(0),
        doc.get("failed").and_then(Value::as_u64).unwrap_or(0)
    );
    let rows: Vec<Vec<String>> = doc
        .get("inputs")
        .and_then(Value::as_array)
        .map(|ins| {
            ins.iter()
                .enumerate()
                .map(|(i, x)| {
                    vec![
                        td(x.get("path").and_then(Value::as_str).unwrap_or("")),
                        d.cell(&format!("/inputs/{i}/lo"), ""),
                        d.cell(&format!("/inputs/{i}/hi"), ""),
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    html::table(
        o,
        "inputs",
        "the uncertain inputs",
        &["input", "from", "to"],
        &rows,
    );
    if doc.get("line_sail").is_some() {
        let p = |f: &str| format!("/line_sail/{f}");
        html::table(
            o,
            "sail",
            "probability of line sail, with its 95 % interval (Wilson)",
            &["sailed", "of", "P(sail)", "from", "to"],
            &[vec![
                d.count(&p("k")),
                d.count(&p("n")),
                d.cell(&p("p"), ""),
                d.cell(&p("lo"), ""),
                d.cell(&p("hi"), ""),
            ]],
        );
    }
    let rows: Vec<Vec<String>> = FIGURES
        .iter()
        .filter(|f| doc.pointer(&format!("/figures/{}", f.key)).is_some())
        .map(|f| {
            let p = |x: &str| format!("/figures/{}/{x}", f.key);
            vec![
                th(&format!("{} ({})", f.label, f.unit)),
                d.cell(&p("mean"), f.unit),
                d.cell(&p("sd"), f.unit),
                d.cell(&p("p5"), f.unit),
                d.cell(&p("p50"), f.unit),
                d.cell(&p("p95"), f.unit),
            ]
        })
        .collect();
    html::table(
        o,
        "figures",
        "each figure's spread",
        &["figure", "mean", "sd", "5 %", "median", "95 %"],
        &rows,
    );
}

fn size(o: &mut String, d: &Doc) {
    let doc = d.v;
    let path = doc
        .pointer("/design/path")
        .and_then(Value::as_str)
        .unwrap_or("")
        .to_string();
    size_intro(o, doc, &path);
    let over: Vec<String> = doc
        .get("over")
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .filter_map(|x| x.get("path")?.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    let answer = doc.get("answer").filter(|a| !a.is_null());
    size_answer(o, d, &path, &over, answer);
    let empty = Vec::new();
    let points = doc
        .get("points")
        .and_then(Value::as_array)
        .unwrap_or(&empty);
    size_points(o, d, &path, &over, points);
    size_chart(o, doc, &path, &over, points, answer);
}

/// What a sizing asked: the design input, its range and lattice, the requirements, and how
/// a requirement is judged.
fn size_intro(o: &mut String, doc: &Value, path: &str) {
    let text = |p: &str| {
        doc.pointer(p)
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string()
    };
    let reqs: Vec<String> = doc
        .get("require")
        .and_then(Value::as_array)
        .map(|r| {
            r.iter()
                .filter_map(|v| v.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    let how = match doc.get("dispersion").filter(|v| !v.is_null()) {
        Some(disp) => format!(
            "a requirement holds where the one-sided Clopper-Pearson bound on its probability of failing, over {} draws of <code>{}</code> (seed {}), is under {} at {} confidence",
            disp.get("n").and_then(Value::as_u64).unwrap_or(0),
            escape(disp.get("spread").and_then(Value::as_str).unwrap_or("")),
            disp.get("seed").and_then(Value::as_u64).unwrap_or(0),
            disp.get("p").and_then(Value::as_f64).unwrap_or(f64::NAN),
            disp.get("confidence").and_then(Value::as_f64).unwrap_or(f64::NAN),
        ),
        None => format!(
            "one run per value, each answer confirmed by {} rounding-probe reruns",
            doc.get("probes").and_then(Value::as_u64).unwrap_or(0)
        ),
    };
    let _ = writeln!(
        o,
        "<p>The {} <code>{}</code> from {} to {} that meets <code>{}</code> at every point of the envelope, by bisection on a lattice of {} steps; {how} (docs/guide/sizing.md gives the rules).</p>",
        escape(&text("/design/better")),
        escape(path),
        doc.pointer("/design/lo").and_then(Value::as_f64).unwrap_or(f64::NAN),
        doc.pointer("/design/hi").and_then(Value::as_f64).unwrap_or(f64::NAN),
        escape(&reqs.join(", ")),
        doc.pointer("/design/steps").and_then(Value::as_u64).unwrap_or(0),
    );
}

/// Where a sizing's answer holds: the envelope point, or the case's own conditions.
fn governing(over: &[String], ans: &Value) -> String {
    let at = ans
        .get("at")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    if over.is_empty() {
        "the case's conditions".to_string()
    } else {
        over.iter()
            .zip(&at)
            .map(|(p, v)| format!("{p} = {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The requirements that bind at an answer, in words.
fn binding(ans: &Value) -> String {
    ans.get("binding")
        .and_then(Value::as_array)
        .map(|b| {
            b.iter()
                .filter_map(Value::as_str)
                .collect::<Vec<_>>()
                .join(", ")
        })
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "none (the better end holds)".into())
}

/// The design answer's table, or the warning that there is none.
fn size_answer(o: &mut String, d: &Doc, path: &str, over: &[String], answer: Option<&Value>) {
    let doc = d.v;
    match answer {
        Some(a) => html::table(
            o,
            "answer",
            "the design answer: the worst point's value",
            &[
                path,
                "governed by",
                "binds",
                "this case's value",
                "runs",
                "the map's runs",
            ],
            &[vec![
                d.cell("/answer/value", ""),
                td(&governing(over, a)),
                td(&binding(a)),
                if doc.get("case_value").is_some_and(|v| !v.is_null()) {
                    d.cell("/case_value", "")
                } else {
                    td("-")
                },
                d.count("/runs"),
                d.count("/map_runs"),
            ]],
        ),
        None => {
            let _ = writeln!(
                o,
                "<p class=\"warn\">No answer: at some point no value meets every requirement.</p>"
            );
        }
    }
}

/// Each envelope point's limiting value and bracket, and the notes of the ragged ones.
fn size_points(o: &mut String, d: &Doc, path: &str, over: &[String], points: &[Value]) {
    let doc = d.v;
    let mut headings: Vec<&str> = over.iter().map(String::as_str).collect();
    headings.extend([path, "binds", "fails at", "holds at", "monotone", "runs"]);
    let rows: Vec<Vec<String>> = points
        .iter()
        .enumerate()
        .map(|(i, pt)| {
            let p = |f: &str| format!("/points/{i}/{f}");
            let mut row: Vec<String> = (0..over.len())
                .map(|k| d.cell(&p(&format!("at/{k}")), ""))
                .collect();
            let monotone = pt.get("monotone").and_then(Value::as_bool) == Some(true);
            // A point with no answer, or none below it, has no such place to point to.
            let maybe = |f: &str| {
                if doc.pointer(&p(f)).is_some_and(|v| !v.is_null()) {
                    d.cell(&p(f), "")
                } else {
                    td("-")
                }
            };
            row.extend([
                maybe("value"),
                td(&binding(pt)),
                maybe("bracket/0"),
                maybe("bracket/1"),
                if monotone {
                    td("yes")
                } else {
                    td_class("warn", "no")
                },
                d.count(&p("runs")),
            ]);
            row
        })
        .collect();
    let refs: Vec<&str> = headings.to_vec();
    html::table(
        o,
        "points",
        "each envelope point's limiting value",
        &refs,
        &rows,
    );
    let notes: Vec<String> = points
        .iter()
        .enumerate()
        .flat_map(|(i, pt)| {
            pt.get("notes")
                .and_then(Value::as_array)
                .cloned()
                .unwrap_or_default()
                .into_iter()
                .filter_map(move |n| n.as_str().map(|n| format!("point {i}: {n}")))
        })
        .collect();
    if !notes.is_empty() {
        let _ = writeln!(o, "<ul class=\"warn\">");
        for n in notes {
            let _ = writeln!(o, "<li>{}</li>", escape(&n));
        }
        let _ = writeln!(o, "</ul>");
    }
}

/// The limiting value along the first axis, one line per value of the others.
fn size_chart(
    o: &mut String,
    doc: &Value,
    path: &str,
    over: &[String],
    points: &[Value],
    answer: Option<&Value>,
) {
    if let Some(first) = over.first() {
        let n = doc
            .pointer("/over/0/n")
            .and_then(Value::as_u64)
            .unwrap_or(1)
            .max(1) as usize;
        let series: Vec<Series> = points
            .chunks(n)
            .map(|line| Series {
                name: if over.len() > 1 {
                    over[1..]
                        .iter()
                        .zip(
                            line[0]
                                .get("at")
                                .and_then(Value::as_array)
                                .into_iter()
                                .flatten()
                                .skip(1),
                        )
                        .map(|(p, v)| format!("{p} = {v}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                } else {
                    "limiting value".into()
                },
                points: line
                    .iter()
                    .map(|pt| Some((pt.pointer("/at/0")?.as_f64()?, pt.get("value")?.as_f64()?)))
                    .collect(),
                dashed: false,
                steps: false,
            })
            .collect();
        let chart = Chart {
            title: format!("the limiting {path} over {first}"),
            x_label: first.clone(),
            y_label: path.to_string(),
            series,
            marks: answer
                .and_then(|a| a.pointer("/at/0")?.as_f64())
                .map(|x| (x, "governing".to_string()))
                .into_iter()
                .collect(),
            from_zero: false,
        };
        let _ = writeln!(
            o,
            "<figure>\n{}<figcaption>The limiting value at each envelope point; the mark is the governing point's {first}.</figcaption>\n</figure>",
            chart.svg()
        );
    }
}
