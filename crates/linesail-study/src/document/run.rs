//! A run's page: the warnings, the events and loads, the checks, the pictures, the time
//! histories, every event, the measured data and the case in full.

use super::chart::{Chart, Series};
use super::html::{self, escape, figure_cell, number, td, td_class, th};
use super::page::{close_page, figure, open_page, shot};
use super::{Checks, Provenance, Shot};
use crate::case::{self, Case};
use crate::measured::{Comparison, Measured};
use crate::sim::{EventKind, LoadSet, Outcome, Summary};
use crate::study::resolution::Change;
use crate::study::rounding;
use serde_json::{json, Value};
use std::fmt::Write;

/// What a run's report is made of.
pub struct RunDoc<'a> {
    /// The title: the case's name with its overrides (`case::title`).
    pub title: &'a str,
    /// The case as loaded, before the overrides: the case table marks what they changed.
    pub base: &'a Case,
    /// The run.
    pub outcome: &'a Outcome,
    /// Its checks (`None`: not made; the page says so).
    pub checks: Option<Checks<'a>>,
    /// Measured data and the run's comparison with it.
    pub data: Option<(&'a Measured, &'a Comparison)>,
    /// The deployment's pictures: the renderer's, or [`svg_pictures`]'s.
    pub pictures: Vec<Shot>,
    /// The picture at the film's instants, where there are data.
    pub film_picture: Option<Shot>,
}

/// A named option as a case file writes it (`symplectic`, `body`).
fn option_name(v: &impl serde::Serialize) -> String {
    match serde_json::to_value(v) {
        Ok(Value::String(s)) => s,
        other => format!("{other:?}"),
    }
}

/// The digest of a case: SHA-256 of its JSON with every default filled in
/// (`linesail case`), as 64 hex digits.
pub fn case_digest(c: &Case) -> String {
    use sha2::Digest;
    let d = sha2::Sha256::digest(case::to_json(c).as_bytes());
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// The JSON a run's report embeds and shows: `run` as `linesail run --json --check`
/// prints it, and the rounding probe's values (the run's first, then each rerun's).
pub fn data_json(doc: &RunDoc<'_>) -> Value {
    let out = doc.outcome;
    let r = crate::report::RunReport {
        case: &out.case.name,
        overrides: crate::report::overrides(doc.base, &out.case),
        summary: &out.summary,
        measured: doc.data.map(|(_, c)| c),
        resolution: doc.checks.map(|c| c.resolution),
    };
    let mut o = json!({ "run": r });
    if let Some(c) = doc.checks {
        let runs: Vec<&Summary> = std::iter::once(&out.summary).chain(c.probe).collect();
        let figures: serde_json::Map<String, Value> = crate::study::FIGURES
            .iter()
            .map(|f| {
                let v: Vec<Option<f64>> = runs.iter().map(|s| (f.get)(s)).collect();
                (f.key.to_string(), json!(v))
            })
            .collect();
        o["rounding_probe"] = json!({
            "seed": rounding::PROBE_SEED,
            "reruns": c.probe.len(),
            "line_sail": runs.iter().map(|s| s.line_sail).collect::<Vec<_>>(),
            "figures": figures,
        });
    }
    o
}

/// The page of a run and its checks as every face but the app makes it: `checks` are the
/// summaries of [`super::CheckCases::all`]'s runs in its order, `data` the measured data
/// to set the run against, `pictures` the deployment's (the renderer's, or
/// [`super::svg_pictures`]'s) with the film's.
#[allow(clippy::too_many_arguments)]
pub fn checked_run(
    title: &str,
    base: &Case,
    outcome: &Outcome,
    checks: &[Summary],
    data: Option<&Measured>,
    pictures: (Vec<Shot>, Option<Shot>),
    prov: &Provenance,
) -> String {
    let (rows, probe) = super::checks_from(&outcome.summary, checks);
    let comparison = data.map(|d| crate::measured::compare(d, &outcome.timeline, &outcome.case));
    let doc = RunDoc {
        title,
        base,
        outcome,
        checks: Some(Checks {
            resolution: &rows,
            probe: &probe,
        }),
        data: data.zip(comparison.as_ref()),
        pictures: pictures.0,
        film_picture: pictures.1,
    };
    run(&doc, prov)
}

/// A run's report as one HTML page.
pub fn run(doc: &RunDoc<'_>, prov: &Provenance) -> String {
    let out = doc.outcome;
    let s = &out.summary;
    let c = &out.case;
    let data = data_json(doc);
    let mut o = String::new();
    open_page(&mut o, doc.title);
    let _ = writeln!(o, "<h1>{}</h1>", escape(doc.title));
    let _ = writeln!(
        o,
        "<p>A lines-first deployment of <b>{}</b> computed by linesail {}: {} line and {} canopy nodes, time step {:.3e} s, {} steps, {} integration, {} node load, {} bag.</p>",
        escape(&c.name),
        escape(&prov.version),
        s.line_nodes,
        s.canopy_nodes,
        s.dt_s,
        s.steps,
        option_name(&c.solver.integrator),
        c.aero.node_load.name(),
        option_name(&c.bag.model)
    );
    warnings(&mut o, doc);
    summary_section(&mut o, s);
    trust_section(&mut o, doc);
    let _ = writeln!(o, "<h2 id=\"deployment\">The deployment</h2>");
    for p in &doc.pictures {
        shot(&mut o, p);
    }
    histories(&mut o, out);
    events_section(&mut o, s);
    if let Some((d, cmp)) = doc.data {
        let _ = writeln!(
            o,
            "<h2 id=\"measured\">Against measured data: {}</h2>",
            escape(&d.name)
        );
        if let Some(p) = &doc.film_picture {
            shot(&mut o, p);
        }
        let rows: Vec<Vec<String>> = cmp.rows().iter().map(|(k, v)| vec![th(k), td(v)]).collect();
        let mut rows = rows;
        if let Some(rms) = cmp.rms_all_ft {
            rows.insert(
                0,
                vec![
                    th("rms distance over every film point"),
                    figure_cell("/run/measured/rms_all_ft", Some(rms), "ft", "-"),
                ],
            );
        }
        html::table(&mut o, "", "", &[], &rows);
    }
    case_section(&mut o, doc.base, c);
    close_page(
        &mut o,
        prov,
        &[("case digest (SHA-256 of linesail case)", case_digest(c))],
        &data,
    );
    o
}

/// The warnings at the top: a figure the checks move past 5 %, a sailing case, a lone peak,
/// a margin below 0.
fn warnings(o: &mut String, doc: &RunDoc<'_>) {
    let s = &doc.outcome.summary;
    let mut w: Vec<String> = Vec::new();
    if s.line_sail {
        w.push(format!(
            "The lines sail (overshoot past the bag above {:.2} ft). A sailing chain is chaotic at its branch points: judge its figures by their distribution (the rounding band below, or a Monte Carlo study, linesail montecarlo), not by this one run.",
            s.line_sail_threshold_ft
        ));
    }
    if let Some(ch) = doc.checks {
        let flagged: Vec<&str> = ch
            .resolution
            .iter()
            .filter(|r| r.flagged)
            .map(|r| crate::study::Figure::by_key(r.figure).map_or(r.figure, |f| f.label))
            .collect();
        if !flagged.is_empty() {
            w.push(format!(
                "These figures move more than {:.0} % at twice the nodes or at half the step, and are not converged at this resolution: {}.",
                rounding::FLAG_CHANGE * 100.0,
                flagged.join(", ")
            ));
        }
    } else {
        w.push("The resolution check and the rounding probe were not made: nothing here says how far to trust these figures.".into());
    }
    for (name, set) in [
        ("raw", Some(&s.loads.raw)),
        ("filtered", s.loads.filtered.as_ref()),
    ] {
        if let Some(m) = set.and_then(|l| l.smallest_margin) {
            if m.margin < 0.0 {
                w.push(format!(
                    "The smallest {name} margin is below zero: {}.",
                    m.describe(s.line_nodes)
                ));
            }
        }
    }
    for text in &w {
        let _ = writeln!(o, "<div class=\"warning\">{}</div>", escape(text));
    }
    if w.is_empty() {
        let _ = writeln!(
            o,
            "<div class=\"ok\">No line sail; every figure holds within {:.0} % at twice the nodes and at half the step.</div>",
            rounding::FLAG_CHANGE * 100.0
        );
    }
}

fn peak_rows(
    rows: &mut Vec<Vec<String>>,
    name: &str,
    at: &str,
    set: &LoadSet,
    line_segments: usize,
) {
    let p = |field: &str| format!("/run/loads/{at}/{field}");
    let mut add = |label: &str, field: &str, v: Option<(f64, f64)>| {
        rows.push(vec![
            th(&format!("{label} ({name})")),
            figure_cell(
                &format!("{}/lb", p(field)),
                v.map(|x| x.0),
                "lb",
                "not reached",
            ),
            match v {
                Some((_, t)) => figure_cell(&format!("{}/t_s", p(field)), Some(t), "s", ""),
                None => td(""),
            },
        ]);
    };
    add(
        "peak riser tension",
        "peak_riser",
        Some((set.peak_riser.lb, set.peak_riser.t_s)),
    );
    add(
        "line-stretch snatch",
        "line_stretch_snatch",
        set.line_stretch_snatch.map(|x| (x.lb, x.t_s)),
    );
    add(
        "canopy-stretch snatch",
        "canopy_stretch_snatch",
        set.canopy_stretch_snatch.map(|x| (x.lb, x.t_s)),
    );
    let m = set.smallest_margin;
    rows.push(vec![
        th(&format!("smallest margin ({name})")),
        figure_cell(
            &p("smallest_margin/margin"),
            m.map(|m| m.margin),
            "",
            "no segment loaded",
        ),
        match m {
            Some(m) => {
                let text = m.describe(line_segments);
                if m.margin < 0.0 {
                    td_class("warn", &text)
                } else {
                    td(&text)
                }
            }
            None => td(""),
        },
    ]);
}

fn summary_section(o: &mut String, s: &Summary) {
    let _ = writeln!(o, "<h2 id=\"summary\">Events and loads</h2>");
    let mut rows = event_rows(s);
    peak_rows(&mut rows, "raw", "raw", &s.loads.raw, s.line_nodes);
    if let Some(f) = &s.loads.filtered {
        let name = format!(
            "filtered at {} Hz",
            s.loads
                .filter_hz
                .map_or_else(String::new, |h| format!("{h}"))
        );
        peak_rows(&mut rows, &name, "filtered", f, s.line_nodes);
    }
    if let Some(b) = s.peak_bridle_tension {
        rows.push(vec![
            th("peak bridle tension"),
            figure_cell("/run/peak_bridle_tension/lb", Some(b.lb), "lb", "-"),
            figure_cell("/run/peak_bridle_tension/t_s", Some(b.t_s), "s", ""),
        ]);
    }
    rows.push(vec![
        th("tie breaks"),
        html::data_cell(
            "num",
            "/run/tie_breaks",
            &s.tie_breaks.to_string(),
            &s.tie_breaks.to_string(),
        ),
        td(""),
    ]);
    html::table(o, "summary", "", &["figure", "value", "when, where"], &rows);
    if !s.loads.raw.lone_peaks.is_empty() {
        let _ = writeln!(
            o,
            "<p class=\"small\">Lone peaks (one segment's load that its neighbours do not carry, a snap of the lumped chain rather than a load of the line; docs/model/loads.md): segments {}.</p>",
            s.loads
                .raw
                .lone_peaks
                .iter()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
}

/// The summary table's rows of events and of the lines' shape and speeds.
fn event_rows(s: &Summary) -> Vec<Vec<String>> {
    let t = |label: &str, key: &str, v: Option<f64>| {
        vec![
            th(label),
            figure_cell(&format!("/run/{key}"), v, "s", "not reached"),
            td(""),
        ]
    };
    vec![
        t("line stretch", "line_stretch_s", s.line_stretch_s),
        t("lines taut", "lines_taut_s", s.lines_taut_s),
        t("canopy stretch", "canopy_stretch_s", s.canopy_stretch_s),
        vec![
            th("line sail"),
            html::data_cell(
                if s.line_sail { "warn" } else { "num" },
                "/run/line_sail",
                &s.line_sail.to_string(),
                if s.line_sail { "yes" } else { "no" },
            ),
            td(&format!(
                "overshoot past the bag above {:.2} ft is sail",
                s.line_sail_threshold_ft
            )),
        ],
        vec![
            th("largest bow (of the line length)"),
            figure_cell("/run/max_bow", s.max_bow, "", "-"),
            match s.max_bow_t_s {
                Some(t) => figure_cell("/run/max_bow_t_s", Some(t), "s", ""),
                None => td(""),
            },
        ],
        vec![
            th("largest overshoot"),
            figure_cell("/run/max_overshoot_ft", s.max_overshoot_ft, "ft", "-"),
            match s.max_overshoot_t_s {
                Some(t) => figure_cell("/run/max_overshoot_t_s", Some(t), "s", ""),
                None => td(""),
            },
        ],
        vec![
            th("bag speed at line stretch"),
            figure_cell(
                "/run/bag_speed_at_line_stretch_ft_s",
                s.bag_speed_at_line_stretch_ft_s,
                "ft/s",
                "-",
            ),
            td(""),
        ],
        vec![
            th("separation speed at canopy stretch"),
            figure_cell(
                "/run/separation_speed_at_canopy_stretch_ft_s",
                s.separation_speed_at_canopy_stretch_ft_s,
                "ft/s",
                "-",
            ),
            td(""),
        ],
    ]
}

fn trust_section(o: &mut String, doc: &RunDoc<'_>) {
    let _ = writeln!(o, "<h2 id=\"trust\">How far to trust them</h2>");
    let Some(ch) = doc.checks else {
        let _ = writeln!(o, "<p>Not checked: the report was made without the resolution check and the rounding probe.</p>");
        return;
    };
    let s = &doc.outcome.summary;
    let _ = writeln!(
        o,
        "<p>Each figure at twice the nodes (the step following the segments) and at half the step (the nodes as given), and its band over the rounding probe: {} reruns with the step moved by at most 1e-12 of itself (seed {}), which changes only how the arithmetic rounds. Red: past {:.0} %.</p>",
        ch.probe.len(),
        rounding::PROBE_SEED,
        rounding::FLAG_CHANGE * 100.0
    );
    let runs: Vec<&Summary> = std::iter::once(s).chain(ch.probe).collect();
    let rows: Vec<Vec<String>> = ch
        .resolution
        .iter()
        .enumerate()
        // A figure no run has (the filtered loads of a case that does not filter).
        .filter(|(_, r)| r.value.is_some() || r.nodes.is_some() || r.step.is_some())
        .map(|(i, r)| {
            let label = crate::study::Figure::by_key(r.figure).map_or(r.figure, |f| f.label);
            // The refined value and its change from the run's.
            let change = |refined: Option<f64>, field: &str| {
                let (text, flagged) = Change::of(r.value, refined).text();
                let shown = match refined {
                    Some(x) => format!("{} ({text})", number(x, r.unit)),
                    None => text,
                };
                html::data_cell(
                    if flagged { "num warn" } else { "num" },
                    &format!("/run/resolution/{i}/{field}"),
                    &refined.map_or_else(|| "null".into(), html::exact),
                    &shown,
                )
            };
            let values: Vec<Option<f64>> = crate::study::FIGURES
                .iter()
                .find(|f| f.key == r.figure)
                .map(|f| runs.iter().map(|x| (f.get)(x)).collect())
                .unwrap_or_default();
            let (band, band_flag) = rounding::probe_text(&values);
            vec![
                th(&format!("{label} ({})", r.unit)),
                figure_cell(&format!("/run/resolution/{i}/value"), r.value, r.unit, "-"),
                change(r.nodes, "nodes"),
                change(r.step, "step"),
                td_class(if band_flag { "num warn" } else { "num" }, &band),
            ]
        })
        .collect();
    let mut rows = rows;
    let sails: Vec<bool> = runs.iter().map(|x| x.line_sail).collect();
    let (sail_text, sail_flag) = rounding::probe_sail_text(&sails);
    rows.push(vec![
        th("line sail"),
        td(if s.line_sail { "yes" } else { "no" }),
        td(""),
        td(""),
        td_class(if sail_flag { "num warn" } else { "num" }, &sail_text),
    ]);
    html::table(
        o,
        "checks",
        "",
        &[
            "figure",
            "value",
            "at 2x nodes (change)",
            "at dt/2 (change)",
            "rounding band",
        ],
        &rows,
    );
}

fn histories(o: &mut String, out: &Outcome) {
    let _ = writeln!(o, "<h2 id=\"histories\">Time histories</h2>");
    let s = &out.summary;
    let samples = &out.timeline.samples;
    let mut marks = Vec::new();
    for (name, t) in [
        ("line stretch", s.line_stretch_s),
        ("lines taut", s.lines_taut_s),
        ("canopy stretch", s.canopy_stretch_s),
    ] {
        if let Some(t) = t {
            marks.push((t, name.to_string()));
        }
    }
    let line = |name: &str, f: &dyn Fn(&crate::sim::Sample) -> Option<f64>, dashed: bool| Series {
        name: name.into(),
        points: samples.iter().map(|x| f(x).map(|v| (x.t_s, v))).collect(),
        dashed,
        steps: false,
    };
    let chart = |title: &str, y: &str, series: Vec<Series>| Chart {
        title: title.into(),
        x_label: "time from release, s".into(),
        y_label: y.into(),
        series,
        marks: marks.clone(),
        from_zero: true,
    };
    figure(
        o,
        &chart(
            "Separation distance",
            "bag from forebody, ft",
            vec![line("separation", &|x| Some(x.separation_ft), false)],
        ),
        "The bag's distance from the forebody's attach point.",
    );
    figure(
        o,
        &chart(
            "Separation speed",
            "along the chord, ft/s",
            vec![line(
                "separation speed",
                &|x| Some(x.separation_speed_ft_s),
                false,
            )],
        ),
        "The bag's speed away from the forebody along the chord between them.",
    );
    let mut riser = vec![line("raw", &|x| Some(x.riser_tension_lb()), false)];
    if s.loads.filter_hz.is_some() {
        riser.push(line(
            &format!(
                "filtered at {} Hz",
                s.loads
                    .filter_hz
                    .map_or_else(String::new, |h| format!("{h}"))
            ),
            &|x| x.riser_tension_filtered_lb,
            true,
        ));
    }
    figure(
        o,
        &chart("Riser tension", "segment 0, lb", riser),
        "Riser tension at the forebody, as the steps give it and (where the case filters) through the telemetry filter.",
    );
    figure(
        o,
        &chart(
            "Bow",
            "bow, of line length",
            vec![line("bow", &|x| x.bow, false)],
        ),
        "The lines' bow: their largest distance from the chord over the deployed line length.",
    );
    figure(
        o,
        &chart(
            "Overshoot",
            "past the bag, ft",
            vec![line("overshoot", &|x| x.overshoot_ft, false)],
        ),
        &format!(
            "How far the lines reach past the bag; above {:.2} ft is line sail.",
            s.line_sail_threshold_ft
        ),
    );
    envelope(o, out);
}

/// The tension envelope along the chain, raw and filtered, against the strength.
fn envelope(o: &mut String, out: &Outcome) {
    let s = &out.summary;
    let seg = |v: &[f64]| -> Vec<Option<(f64, f64)>> {
        let mut p: Vec<Option<(f64, f64)>> = v
            .iter()
            .enumerate()
            .map(|(k, &x)| Some((k as f64, x)))
            .collect();
        if let Some(&last) = v.last() {
            p.push(Some((v.len() as f64, last)));
        }
        p
    };
    let mut series = vec![Series {
        name: "envelope, raw".into(),
        points: seg(&s.loads.raw.envelope_lb),
        dashed: false,
        steps: true,
    }];
    if let Some(f) = &s.loads.filtered {
        series.push(Series {
            name: "envelope, filtered".into(),
            points: seg(&f.envelope_lb),
            dashed: true,
            steps: true,
        });
    }
    if let Ok(m) = crate::model::Model::new(&out.case) {
        series.push(Series {
            name: "strength".into(),
            points: seg(&m.strength_lb),
            dashed: true,
            steps: true,
        });
    }
    figure(
        o,
        &Chart {
            title: "Tension envelope along the chain".into(),
            x_label: format!(
                "segment (0 to {}: lines; {} on: canopy)",
                s.line_nodes.saturating_sub(1),
                s.line_nodes
            ),
            y_label: "largest tension before canopy stretch, lb".into(),
            series,
            marks: vec![(s.line_nodes as f64, "skirt".into())],
            from_zero: true,
        },
        "Each segment's largest tension before canopy stretch (the whole bundle), against its strength.",
    );
}

fn events_section(o: &mut String, s: &Summary) {
    let _ = writeln!(o, "<h2 id=\"events\">Every event</h2>");
    let rows: Vec<Vec<String>> = s
        .events
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let what = match e.kind {
                EventKind::Deploy => "node left the bag".to_string(),
                EventKind::TieBreak { tie_lb } => format!("tie of {tie_lb} lb broke"),
                EventKind::LineStretch => "line stretch".into(),
                EventKind::CanopyStretch => "canopy stretch".into(),
            };
            vec![
                figure_cell(&format!("/run/events/{i}/t_s"), Some(e.t_s), "s", ""),
                td(&what),
                td_class("num", &e.node.to_string()),
                figure_cell(
                    &format!("/run/events/{i}/tension_lb"),
                    Some(e.tension_lb),
                    "lb",
                    "",
                ),
            ]
        })
        .collect();
    html::table(
        o,
        "long",
        "",
        &["time", "event", "node", "tension of the releasing segment"],
        &rows,
    );
}

/// The unit of a case field: its limit's where it has one, else its name's suffix.
pub fn field_unit(path: &str) -> &'static str {
    if let Some(l) = case::limit(path) {
        if !l.unit.is_empty() {
            return l.unit;
        }
    }
    let last = path.rsplit('.').next().unwrap_or(path);
    for (suffix, unit) in [
        ("_ft2", "ft^2"),
        ("_ft_s", "ft/s"),
        ("_ft", "ft"),
        ("_lb_ft2", "lb ft^2"),
        ("_lb", "lb"),
        ("_slug_ft", "slug/ft"),
        ("_slug", "slug"),
        ("_deg", "deg"),
        ("_rad", "rad"),
        ("_hz", "Hz"),
        ("_s", "s"),
    ] {
        if last.ends_with(suffix) {
            return unit;
        }
    }
    ""
}

fn case_section(o: &mut String, base: &Case, c: &Case) {
    let _ = writeln!(o, "<h2 id=\"case\">The case in full</h2>");
    let changed = case::changes(base, c);
    let _ = writeln!(
        o,
        "<p>Every field of <b>{}</b> with every default filled in (<code>linesail case</code>); {}.</p>",
        escape(&c.name),
        if changed.is_empty() {
            "no field was overridden".to_string()
        } else {
            format!("the {} overridden are marked", changed.len())
        }
    );
    let root = serde_json::to_value(c).expect("a case always serializes");
    let was = serde_json::to_value(base).expect("a case always serializes");
    let mut rows = Vec::new();
    for path in case::leaf_paths() {
        let get = |v: &Value| {
            path.split('.')
                .try_fold(v, |v, k| v.get(k))
                .cloned()
                .unwrap_or(Value::Null)
        };
        let (v, b) = (get(&root), get(&was));
        let set = changed.iter().any(|(p, _)| *p == path);
        let text = |v: &Value| match v {
            Value::String(s) => s.clone(),
            Value::Null => "none".into(),
            other => other.to_string(),
        };
        let cells = vec![
            format!("<th><code>{}</code></th>", escape(&path)),
            td(&text(&v)),
            td(field_unit(&path)),
            if set {
                td_class("warn", &format!("set (was {})", text(&b)))
            } else {
                td("")
            },
        ];
        rows.push((if set { "set" } else { "" }, cells));
    }
    let rows: Vec<(&str, &[String])> = rows.iter().map(|(c, r)| (*c, r.as_slice())).collect();
    html::table_classed(o, "long case", "", &["field", "value", "unit", ""], &rows);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fields_unit_is_its_limits_else_its_names() {
        assert_eq!(field_unit("flight.aoa_deg"), "deg");
        assert_eq!(field_unit("ties.strength_lb"), "lb");
        // Not in the limits table: by the name's suffix, the longest first.
        assert!(case::limit("ties.positions_ft").is_none());
        assert_eq!(field_unit("ties.positions_ft"), "ft");
        assert_eq!(field_unit("x.speed_ft_s"), "ft/s");
        assert_eq!(field_unit("flight.mach"), "");
    }

    #[test]
    fn options_are_named_as_a_case_file_writes_them() {
        let c = Case::default();
        assert_eq!(option_name(&c.bag.model), "body");
        assert_eq!(option_name(&c.solver.integrator), "symplectic");
    }
}
