//! The figures the docs quote, computed from fresh runs and recorded in
//! `docs/validation/results.md`: each test below makes one section of that file (its
//! title, the commands that give the same figures, then tables and statements), and fails
//! when the checked-in section differs. A deliberate change re-records the file with
//!
//! ```sh
//! LINESAIL_UPDATE_RESULTS=1 cargo test --test core results::
//! ```
//!
//! and the diff shows every figure that moved. `readme_figures_are_in_results` then holds
//! the README to the file: every figure the README states must appear in results.md, so a
//! stale number fails while the sentences stay free. Timings are not here: they are
//! measured by the benchmarks, never asserted (docs/performance/speed.md).
//!
//! The refined runs (16x and 32x the paper's nodes) make this the slowest module (about a
//! minute on two cores).

use crate::common::{line_stretch_fit, PAPER_PILOT_START};
use linesail::case::{self, with_overrides};
use linesail::study::fit;
use linesail::study::refined;
use linesail::{run, Summary};
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// A run: a built-in case, its overrides, and the node-count factor.
type Key = (&'static str, Vec<(&'static str, String)>, u32);

/// The summary of a run, computed once per test binary however many tests ask for it.
pub(crate) fn summary(name: &'static str, sets: &[(&'static str, &str)], factor: u32) -> Summary {
    static RUNS: OnceLock<Mutex<HashMap<Key, Arc<OnceLock<Summary>>>>> = OnceLock::new();
    let key: Key = (
        name,
        sets.iter().map(|&(p, v)| (p, v.to_string())).collect(),
        factor,
    );
    let cell = RUNS
        .get_or_init(Default::default)
        .lock()
        .unwrap()
        .entry(key)
        .or_default()
        .clone();
    cell.get_or_init(|| {
        let c = with_overrides(&case::builtin(name).unwrap(), sets.iter().copied()).unwrap();
        run(&refined(&c, factor).unwrap()).unwrap().summary
    })
    .clone()
}

/// Overrides of a case's fields, PATH=VALUE.
type Sets<'a> = &'a [(&'static str, &'a str)];
/// A run to make: case, overrides, node factor.
type Job<'a> = (&'static str, Sets<'a>, u32);

/// Runs these in parallel first (each test then finds them computed).
fn prefetch(runs: &[Job]) {
    runs.par_iter().for_each(|&(n, s, f)| {
        summary(n, s, f);
    });
}

/// The results file, from the crate's root.
pub(crate) const RESULTS: &str = "docs/validation/results.md";

/// The file's sections in order: each test's title.
const ORDER: [&str; 15] = [
    "The built-in cases",
    "linesail beside the paper",
    "The resolved model against the test",
    "Refinement",
    "The choice of the default node load",
    "Summary, pictures, fit and guard",
    "Hourglass damping, implicit tension and the step",
    "Loads",
    "The payout and the step",
    "The bag as a body",
    "Design studies",
    "Sizing",
    "Measured data",
    "The rounding floor",
    "The rounding probe is a lower bound",
];

const PREAMBLE: &str = "# Results

The figures the README and the docs quote, computed by `tests/core/results.rs` from fresh
runs of the built-in cases. Each section names the commands that give the same figures.
Generated: do not edit by hand; after a deliberate change re-record it with
`LINESAIL_UPDATE_RESULTS=1 cargo test --test core results::` and review the diff
(CONTRIBUTING.md, \"Re-recording\"). Units: s, ft, lb, ft/s; \"1x\" is the case's own node
count (30 + 20 for the F-111 cases), \"16x\" sixteen times that with the time step
following the segment (`study::refined`).
";

/// The columns of the paper comparison's tables.
const PAPER_COLUMNS: [&str; 7] = [
    "figure",
    "measured",
    "paper's model",
    "linesail, resolved (`f111`)",
    "resolution error (against 16x)",
    "linesail, paper's model (`f111_paper`)",
    "its resolution error (against 32x)",
];

/// One section of the results file being written.
struct Section {
    title: &'static str,
    text: String,
    in_table: bool,
}

impl Section {
    /// A section titled `title` (one of [`ORDER`]) whose figures `commands` give.
    fn new(title: &'static str, commands: &[&str]) -> Self {
        assert!(ORDER.contains(&title), "{title} is not in ORDER");
        let mut text = format!("## {title}\n\n");
        if !commands.is_empty() {
            text.push_str("```sh\n");
            for c in commands {
                text.push_str(c);
                text.push('\n');
            }
            text.push_str("```\n\n");
        }
        Self {
            title,
            text,
            in_table: false,
        }
    }

    /// Starts a table with these column headers.
    fn table(&mut self, header: &[&str]) {
        self.end_table();
        if !self.text.ends_with("\n\n") {
            self.text.push('\n');
        }
        self.text.push_str(&format!("| {} |\n", header.join(" | ")));
        self.text
            .push_str(&format!("|{}\n", "---|".repeat(header.len())));
        self.in_table = true;
    }

    fn end_table(&mut self) {
        if self.in_table {
            self.text.push('\n');
            self.in_table = false;
        }
    }

    /// A table row (text starting with `|`, inside a table) or a statement (a bullet).
    fn says(&mut self, text: impl AsRef<str>) {
        let t = text.as_ref().trim();
        if t.starts_with('|') {
            assert!(self.in_table, "{}: a row outside a table: {t}", self.title);
            self.text.push_str(t);
            self.text.push('\n');
        } else {
            self.end_table();
            self.text.push_str(&format!("- {t}\n"));
        }
    }

    /// Compares the section with the checked-in file, or records it there when
    /// `LINESAIL_UPDATE_RESULTS` is set.
    fn check(mut self) {
        self.end_table();
        let text = self.text.trim_end().to_string() + "\n";
        static FILE: Mutex<()> = Mutex::new(());
        let _one_at_a_time = FILE.lock().unwrap_or_else(|e| e.into_inner());
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(RESULTS);
        let old = std::fs::read_to_string(&path).unwrap_or_default();
        let mut sections = sections_of(&old);
        if std::env::var_os("LINESAIL_UPDATE_RESULTS").is_some() {
            sections.insert(self.title.to_string(), text);
            let mut out = PREAMBLE.to_string();
            for t in ORDER {
                if let Some(s) = sections.get(t) {
                    out.push('\n');
                    out.push_str(s);
                }
            }
            std::fs::write(&path, out).unwrap();
            return;
        }
        let Some(recorded) = sections.get(self.title) else {
            panic!(
                "{RESULTS} has no section \"{}\"; record it with LINESAIL_UPDATE_RESULTS=1",
                self.title
            );
        };
        if *recorded != text {
            let (was, now): (Vec<&str>, Vec<&str>) =
                (recorded.lines().collect(), text.lines().collect());
            let moved: Vec<String> = now
                .iter()
                .filter(|l| !was.contains(l))
                .map(|l| format!("now: {l}"))
                .chain(
                    was.iter()
                        .filter(|l| !now.contains(l))
                        .map(|l| format!("was: {l}")),
                )
                .collect();
            panic!(
                "{RESULTS}, section \"{}\", no longer holds what the runs give (a deliberate change: LINESAIL_UPDATE_RESULTS=1 cargo test --test core results::, then review the diff):\n{}",
                self.title,
                moved.join("\n")
            );
        }
    }
}

/// The file's sections by title, each from its `## ` heading to the next.
fn sections_of(text: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut current: Option<(String, String)> = None;
    for line in text.lines() {
        if let Some(title) = line.strip_prefix("## ") {
            if let Some((t, s)) = current.take() {
                out.insert(t, s.trim_end().to_string() + "\n");
            }
            current = Some((title.to_string(), String::new()));
        }
        if let Some((_, s)) = current.as_mut() {
            s.push_str(line);
            s.push('\n');
        }
    }
    if let Some((t, s)) = current {
        out.insert(t, s.trim_end().to_string() + "\n");
    }
    out
}

/// (a - b) / b, in %.
fn pct(a: f64, b: f64) -> f64 {
    (a - b) / b * 100.0
}

fn ls(s: &Summary) -> f64 {
    s.line_stretch_s.unwrap()
}
fn cs(s: &Summary) -> f64 {
    s.canopy_stretch_s.unwrap()
}
fn phase(s: &Summary) -> f64 {
    s.canopy_phase_s.unwrap()
}
fn os(s: &Summary) -> f64 {
    s.max_overshoot_ft.unwrap()
}

const NONE: &[(&str, &str)] = &[];

/// Line stretch of `base` with its pilot factor at each of `xs`, in parallel (what `fit`
/// evaluates).
fn line_stretch_with_pilot(base: &linesail::Case, xs: &[f64]) -> Vec<Option<f64>> {
    xs.par_iter()
        .map(|x| {
            let c = with_overrides(base, [("pilot.cds_scale", x.to_string().as_str())]).unwrap();
            run(&c).unwrap().summary.line_stretch_s
        })
        .collect()
}

/// Each summary's snatch at line stretch, lb: raw, or through its telemetry filter.
fn line_stretch_snatches(runs: &[Summary], filtered: bool) -> Vec<Option<f64>> {
    runs.iter()
        .map(|s| {
            let set = if filtered {
                s.loads.filtered.as_ref().unwrap()
            } else {
                &s.loads.raw
            };
            set.line_stretch_snatch.map(|p| p.lb)
        })
        .collect()
}

/// A load in lb as the docs write it.
fn lb_cell(p: Option<linesail::sim::Peak>) -> String {
    thousands(p.unwrap().lb.round() as u64)
}

/// A smallest margin and its segment as the docs write them.
fn margin_cell(m: Option<linesail::sim::Margin>) -> String {
    let m = m.unwrap();
    format!("{:+.2} ({})", m.margin, m.segment)
}

#[test]
fn the_builtin_cases() {
    let mut c = Section::new(
        "The built-in cases",
        &["linesail cases", "linesail case f111"],
    );
    c.table(&[
        "case",
        "Mach",
        "angle of attack, deg",
        "altitude, ft",
        "line + canopy nodes",
        "node load",
        "what",
    ]);
    for b in case::BUILTIN {
        let k = case::builtin(b.name).unwrap();
        c.says(format!(
            "| `{}` | {} | {} | {} | {} + {} | {} | {} |",
            b.name,
            k.flight.mach,
            k.flight.aoa_deg,
            k.flight.altitude_ft,
            k.lines.nodes,
            k.canopy.nodes,
            k.aero.node_load.name(),
            b.title
        ));
    }
    c.check();
}

#[test]
fn linesail_beside_the_paper() {
    prefetch(&[
        ("f111", NONE, 16),
        ("f111_pilot_x4", NONE, 16),
        ("f111_paper", NONE, 32),
        ("f111_pilot_x4_paper", NONE, 32),
        ("ground", NONE, 16),
    ]);
    let (f, f16) = (summary("f111", NONE, 1), summary("f111", NONE, 16));
    let (p, p32) = (
        summary("f111_paper", NONE, 1),
        summary("f111_paper", NONE, 32),
    );
    let (x4, x4_16) = (
        summary("f111_pilot_x4", NONE, 1),
        summary("f111_pilot_x4", NONE, 16),
    );
    let (px4, px4_32) = (
        summary("f111_pilot_x4_paper", NONE, 1),
        summary("f111_pilot_x4_paper", NONE, 32),
    );
    let shorter = |a: &Summary, b: &Summary| -pct(ls(b), ls(a));
    let mut c = Section::new(
        "linesail beside the paper",
        &[
            "linesail run f111 --json             # and f111_pilot_x4, f111_paper, f111_pilot_x4_paper, ground",
            "linesail converge f111 --levels 5    # 16x: the resolved cases' resolution error",
            "linesail converge f111_paper --levels 6   # 32x: the paper's model's",
        ],
    );
    c.table(&PAPER_COLUMNS);
    c.says(format!(
        "| F-111 line stretch | 0.33 +- 0.02 s | 0.29 s | {:.3} s | {:+.1} % (16x: {:.3} s) | {:.3} s (fitted) | {:+.0} % (32x: {:.3} s) |",
        ls(&f), pct(ls(&f), ls(&f16)), ls(&f16), ls(&p), pct(ls(&p), ls(&p32)), ls(&p32)
    ));
    c.says(format!(
        "| F-111 canopy stretch | 0.41 +- 0.02 s | 0.40 s | {:.3} s | {:+.1} % | {:.3} s | {:+.1} % |",
        cs(&f), pct(cs(&f), cs(&f16)), cs(&p), pct(cs(&p), cs(&p32))
    ));
    c.says(format!(
        "| F-111 canopy phase | 0.08 s | 0.11 s | {:.3} s | {:+.1} % | {:.3} s | {:+.0} % |",
        phase(&f),
        pct(phase(&f), phase(&f16)),
        phase(&p),
        pct(phase(&p), phase(&p32))
    ));
    assert!(f.line_sail && f16.line_sail && p.line_sail && p32.line_sail);
    c.says(format!(
        "| F-111 line sail | lines loop over and past the bag (about 0.30 s) | severe sail | severe: {:.1} ft past the bag at {:.2} s | {:+.1} ft (16x: {:.1} ft) | mild: {:.1} ft at {:.2} s | {:+.1} ft (32x: {:.1} ft) |",
        os(&f), f.max_overshoot_t_s.unwrap(), os(&f) - os(&f16), os(&f16),
        os(&p), p.max_overshoot_t_s.unwrap(), os(&p) - os(&p32), os(&p32)
    ));
    c.says(format!(
        "| pilot CDS x4: time to line stretch | 40 % shorter | 40 % shorter | {:.0} % shorter ({:.3} -> {:.3} s) | 16x: {:.0} % | {:.0} % shorter ({:.3} -> {:.3} s) | 32x: {:.0} % ({:.3} -> {:.3} s) |",
        shorter(&f, &x4), ls(&f), ls(&x4), shorter(&f16, &x4_16),
        shorter(&p, &px4), ls(&p), ls(&px4), shorter(&p32, &px4_32), ls(&p32), ls(&px4_32)
    ));
    assert!(!px4.line_sail && px4_32.line_sail);
    // Sail, or none, as the paper's table words it.
    let sail = |s: &Summary| {
        if s.line_sail {
            format!(
                "mild: {:.1} ft past the bag, over the {:.2} ft threshold",
                os(s),
                s.line_sail_threshold_ft
            )
        } else {
            format!(
                "none: overshoot {:.1} ft, under the {:.2} ft threshold",
                os(s),
                s.line_sail_threshold_ft
            )
        }
    };
    c.says(format!(
        "| pilot CDS x4: sail | none, a little bowing | none | {}, bow {:.3} s_L | 16x: {} | none: {:.1} ft | 32x: {:.1} ft past the bag, line sail |",
        sail(&x4), x4.max_bow.unwrap(), sail(&x4_16), os(&px4), os(&px4_32)
    ));
    // Practical ties: 0 to 2000 lb, every figure the same, all sailing.
    let figures = |s: &Summary| {
        linesail::study::FIGURES
            .iter()
            .map(|g| (g.get)(s))
            .collect::<Vec<_>>()
    };
    let strengths: Vec<String> = (0..=8).map(|i| (250 * i).to_string()).collect();
    let tied: Vec<Summary> = strengths
        .par_iter()
        .map(|v| summary("f111", &[("ties.strength_lb", v.as_str())], 1))
        .collect();
    assert!(tied
        .iter()
        .all(|s| s.line_sail && figures(s) == figures(&f)));
    // What the table says, in words.
    c.says(format!(
        "The paper's model at its own resolution (`f111_paper`): line stretch fitted to {:.3} s, canopy stretch {:.3} s, mild sail. Refined, the same model moves to line stretch {:.3} s, canopy stretch {:.3} s and a {:.0} ft loop, and its x4 pilot case then sails too ({:.1} ft past the bag) with line stretch only {:.0} % shorter",
        ls(&p), cs(&p), ls(&p32), cs(&p32), os(&p32), os(&px4_32), shorter(&p32, &px4_32)
    ));
    let span = |a: f64, b: f64| {
        let (lo, hi) = (format!("{:.2}", a.min(b)), format!("{:.2}", a.max(b)));
        if lo == hi {
            format!("{:.3} to {:.3}", a.min(b), a.max(b))
        } else {
            format!("{lo} to {hi}")
        }
    };
    c.says(format!(
        "The resolved model (`f111`, 1x and 16x): line stretch {} s against 0.33 s measured, canopy stretch {:.2} s against 0.41 s. It predicts a severe loop past the bag, like the film, but largest at {} s rather than around 0.30 s, and a pilot x4 that shortens line stretch by {:.0} to {:.0} %, not 40 %.",
        span(ls(&f), ls(&f16)),
        cs(&f),
        span(f.max_overshoot_t_s.unwrap(), f16.max_overshoot_t_s.unwrap()),
        shorter(&f16, &x4_16).min(shorter(&f, &x4)),
        shorter(&f16, &x4_16).max(shorter(&f, &x4)),
    ));
    assert!((cs(&f) - cs(&f16)).abs() < 0.005);
    c.says(format!(
        "The resolved model does not reproduce the F-111 test (line stretch {:.2} s against 0.33 s measured)",
        ls(&f)
    ));
    c.says(format!(
        "`f111_paper` has the look of the paper's Fig. 11: the lines hook up to {:.1} ft past the bag (at {:.2} s), line stretch at {:.3} s.",
        os(&p), p.max_overshoot_t_s.unwrap(), ls(&p)
    ));
    c.table(&PAPER_COLUMNS);
    c.says("| practical tie strengths | cannot remove the sail | cannot | 0 to 2000 lb ties all sail, identically |");
    // The ground test.
    let (g, g16) = (summary("ground", NONE, 1), summary("ground", NONE, 16));
    let sep = |s: &Summary| s.separation_speed_at_line_stretch_ft_s.unwrap();
    let drop = |s: &Summary| sep(s) - s.separation_speed_at_canopy_stretch_ft_s.unwrap();
    c.says(format!(
        "| ground test: separation speed while the lines pay out | constant | constant | 190 -> {:.1} ft/s (within 0.5 %) | {:.1} % |",
        sep(&g), pct(sep(&g), sep(&g16)).abs()
    ));
    c.says(format!(
        "| ground test: while the canopy pays out | falls linearly (1700 lb friction) | same | falls {:.0} ft/s in {:.3} s; friction over bag mass predicts it within 15 % | {:.1} % |",
        drop(&g), phase(&g), pct(drop(&g), drop(&g16)).abs()
    ));
    c.says(format!(
        "| ground test: ties on against off | identical | identical | identical to the time step (line stretch {:.4} s) |",
        ls(&g)
    ));
    c.check();
}

#[test]
fn the_resolved_model_against_the_test() {
    // Each row: the input, the same at 2x nodes, and the x4 pilot on top of it.
    let rows: [(&str, Sets, &str); 7] = [
        ("as estimated (unfitted)", &[], "4"),
        ("pilot table x0.5", &[("pilot.cds_scale", "0.5")], "2"),
        ("pilot table x2", &[("pilot.cds_scale", "2")], "8"),
        (
            "crossflow force x0.5 (`aero.flat_plate_cd: 1.0`)",
            &[("aero.flat_plate_cd", "1.0")],
            "4",
        ),
        (
            "ejection speed 25 ft/s",
            &[("bag.ejection_speed_ft_s", "25")],
            "4",
        ),
        (
            "ejection speed 100 ft/s",
            &[("bag.ejection_speed_ft_s", "100")],
            "4",
        ),
        (
            "bag friction on lines 300 lb",
            &[("lines.bag_friction_lb", "300")],
            "4",
        ),
    ];
    let with_x4 = |sets: &[(&'static str, &'static str)], x4: &'static str| {
        let mut v: Vec<(&'static str, &'static str)> = sets.to_vec();
        v.retain(|s| s.0 != "pilot.cds_scale");
        v.push(("pilot.cds_scale", x4));
        v
    };
    let mut c = Section::new(
        "The resolved model against the test",
        &[
            "linesail run f111 --set pilot.cds_scale=0.5      # each row's input; the x4 column adds pilot.cds_scale=4 (or 2, 8)",
            "linesail fit f111 --vary pilot.cds_scale=0.25:4 --target line_stretch_s=0.33+-0.02",
        ],
    );
    c.table(&[
        "input",
        "line stretch, s (change at 2x nodes)",
        "canopy stretch, s",
        "pilot x4: line stretch",
        "sail: largest overshoot",
    ]);
    let computed: Vec<_> = rows
        .par_iter()
        .map(|&(_, sets, x4)| {
            (
                summary("f111", sets, 1),
                summary("f111", sets, 2),
                summary("f111", &with_x4(sets, x4), 1),
            )
        })
        .collect();
    for ((label, _, _), (s, s2, s4)) in rows.iter().zip(&computed) {
        let at = if *label == "as estimated (unfitted)" {
            " at 2x"
        } else {
            ""
        };
        c.says(format!(
            "| {label} | {:.3} ({:+.1} %{at}) | {:.3} | {:+.0} % | {:.1} ft |",
            ls(s),
            pct(ls(s2), ls(s)),
            cs(s),
            pct(ls(s4), ls(s)),
            os(s)
        ));
    }
    let all = summary(
        "f111",
        &[
            ("pilot.cds_scale", "0.5"),
            ("aero.flat_plate_cd", "1.0"),
            ("bag.ejection_speed_ft_s", "25"),
            ("lines.bag_friction_lb", "300"),
        ],
        1,
    );
    c.says(format!(
        "| all three delaying inputs at their limits, and the pilot x0.5 | {:.3} | {:.3} | | {:.1} ft |",
        ls(&all), cs(&all), os(&all)
    ));
    // The measured canopy stretch, 0.41 +- 0.02 s.
    let past = cs(&all) - 0.43;
    c.says(format!(
        "With all four delaying inputs at their limits canopy stretch comes at {:.3} s, {}, and line stretch at {:.3} s against 0.31 s, the band's lower end",
        cs(&all),
        if past > 0.0 {
            format!("{past:.3} s past the measured band")
        } else {
            "inside the measured band".to_string()
        },
        ls(&all)
    ));
    // What each input alone would need: the pilot factor never lifts line stretch past the
    // unfitted run's, the crossflow off and the ejection speed at zero fall short, and 3000 lb
    // of line friction is not yet enough.
    let spec = line_stretch_fit(0.25, 4.0, 21, 8);
    let f111 = case::builtin("f111").unwrap();
    let pilot = fit(&spec, |xs| line_stretch_with_pilot(&f111, xs));
    let highest = pilot.points.iter().filter_map(|p| p.1).fold(0.0, f64::max);
    assert!(pilot.ranges.is_empty());
    c.says(format!(
        "`linesail fit` on the pilot factor: none in 0.25 to 4 brings line stretch into 0.33 +- 0.02 s (it never exceeds {highest:.3} s)"
    ));
    let calm = summary("f111", &[("aero.flat_plate_cd", "0")], 1);
    c.says(format!(
        "No crossflow force at all (`aero.flat_plate_cd=0`): line stretch {:.3} s",
        ls(&calm)
    ));
    c.says(format!(
        "The same to two places: the resolved F-111 line stretch without cross flow is {:.2} s",
        ls(&calm)
    ));
    let still = summary("f111", &[("bag.ejection_speed_ft_s", "0")], 1);
    c.says(format!(
        "The ejection speed would have to go below zero: {:.3} s at 0 ft/s",
        ls(&still)
    ));
    let rubbed = summary("f111", &[("lines.bag_friction_lb", "3000")], 1);
    assert!(
        ls(&rubbed) < 0.31,
        "3000 lb of line friction: {}",
        ls(&rubbed)
    );
    c.says(
        "The line friction would have to exceed 3000 lb (3000 lb gives line stretch under 0.31 s)",
    );
    c.check();
}

#[test]
fn the_refinement_table_and_its_reading() {
    let paper_scheme: &[(&str, &str)] = &[("aero.node_load", "paper")];
    let centred: &[(&str, &str)] = &[("aero.node_load", "centred")];
    let factors = [1, 2, 4, 8, 16, 32];
    let mut jobs = Vec::new();
    for f in factors {
        jobs.push(("f111", NONE, f));
        jobs.push(("f111", paper_scheme, f));
        jobs.push(("f111_paper", NONE, f));
    }
    jobs.push(("f111_paper", centred, 2));
    jobs.push(("f111_paper", centred, 4));
    prefetch(&jobs);
    let row = |name: &'static str, sets: &[(&'static str, &str)], get: fn(&Summary) -> String| {
        factors
            .iter()
            .map(|&f| get(&summary(name, sets, f)))
            .collect::<Vec<_>>()
            .join(" | ")
    };
    let mut c = Section::new(
        "Refinement",
        &[
            "linesail converge f111 --levels 6",
            "linesail converge f111 --levels 6 --set aero.node_load=paper",
            "linesail converge f111_paper --levels 6",
        ],
    );
    c.table(&["level", "1x", "2x", "4x", "8x", "16x", "32x"]);
    type Cell = fn(&Summary) -> String;
    let rows: [(&str, &'static str, Sets, Cell); 6] = [
        ("dt, s", "f111", NONE, |s| format!("{:.2e}", s.dt_s)),
        ("`f111` (centred) line stretch, s", "f111", NONE, |s| {
            format!("{:.4}", ls(s))
        }),
        ("`f111` canopy stretch, s", "f111", NONE, |s| {
            format!("{:.4}", cs(s))
        }),
        ("`f111` max overshoot, ft", "f111", NONE, |s| {
            format!("{:.2}", os(s))
        }),
        (
            "`f111` with the paper's scheme, line stretch, s",
            "f111",
            paper_scheme,
            |s| format!("{:.4}", ls(s)),
        ),
        ("`f111_paper`, line stretch, s", "f111_paper", NONE, |s| {
            format!("{:.4}", ls(s))
        }),
    ];
    for (label, name, sets, get) in rows {
        c.says(format!("| {label} | {} |", row(name, sets, get)));
    }
    let f = |k: u32| summary("f111", NONE, k);
    let change = |a: f64, b: f64| pct(b, a).abs();
    c.says(format!(
        "The default scheme moves {:.1} % in line stretch between 8x and 16x ({:.1} % between 16x and 32x), canopy stretch {:.1} %, overshoot {:.1} %. Between 2x and 4x this case's line stretch moves {:.1} %",
        change(ls(&f(8)), ls(&f(16))),
        change(ls(&f(16)), ls(&f(32))),
        change(cs(&f(8)), cs(&f(16))),
        change(os(&f(8)), os(&f(16))),
        change(ls(&f(2)), ls(&f(4))),
    ));
    let pc = |k: u32| summary("f111_paper", centred, k);
    c.says(format!(
        "`f111_paper` with `node_load: centred`: line stretch moves {:.1} % between 2x and 4x",
        change(ls(&pc(2)), ls(&pc(4)))
    ));
    // "The paper's scheme is still moving 3 to 6 % per level at 32x."
    for name in ["f111", "f111_paper"] {
        let sets = if name == "f111" { paper_scheme } else { NONE };
        let step = change(ls(&summary(name, sets, 16)), ls(&summary(name, sets, 32)));
        assert!((2.5..6.5).contains(&step), "{name}: {step} % at 32x");
    }
    c.says("The paper's scheme is still moving 3 to 6 % per level at 32x.");
    // The app's 2x check on f111.
    let (a, b) = (f(1), f(2));
    let ch = |get: fn(&Summary) -> Option<f64>| pct(get(&b).unwrap(), get(&a).unwrap());
    c.says(format!(
        "The app's 2x check on `f111`, the change at twice the nodes: line stretch {:+.1} %, lines taut {:+.1} %, canopy stretch {:+.1} %, canopy phase {:+.1} %, peak riser tension {:+.1} %, bow {:+.1} %, overshoot {:+.0} %.",
        ch(|s| s.line_stretch_s),
        ch(|s| s.lines_taut_s),
        ch(|s| s.canopy_stretch_s),
        ch(|s| s.canopy_phase_s),
        ch(|s| Some(s.peak_riser_tension_lb)),
        ch(|s| s.max_bow),
        ch(|s| s.max_overshoot_ft),
    ));
    let zig = |s: &Summary| s.shape_at_line_stretch.unwrap().zigzag_rms_deg;
    c.says(format!(
        "`f111` zigzag at line stretch (rms angle between consecutive line segments): {:.0} deg at 1x, {:.0} deg at 16x",
        zig(&f(1)),
        zig(&f(16))
    ));
    c.check();
}

#[test]
fn the_choice_of_the_default_scheme() {
    // "at the paper's 30 + 20 nodes, ... the closest of the three to its own fine answer (at
    // 16x) where the lines sail": each scheme's 1x against its own 16x, at three angles.
    let alphas = ["10", "20", "35"];
    let schemes = ["centred", "segment", "paper"];
    // Chosen on MODEL.md's point bag (docs/validation/convergence.md).
    let point = ("bag.model", "point");
    let sets: Vec<[(&'static str, &str); 3]> = alphas
        .iter()
        .flat_map(|&a| schemes.map(|s| [point, ("flight.aoa_deg", a), ("aero.node_load", s)]))
        .collect();
    let jobs: Vec<Job> = sets
        .iter()
        .flat_map(|s| [("f111", &s[..], 1), ("f111", &s[..], 16)])
        .collect();
    prefetch(&jobs);
    let mut c = Section::new(
        "The choice of the default node load",
        &["linesail converge f111 --levels 5 --set bag.model=point --set flight.aoa_deg=20 --compare aero.node_load=segment --compare aero.node_load=paper   # and at 10, 35 deg"],
    );
    let mut text = Vec::new();
    let mut worst_cs = 0.0;
    for s in schemes {
        let errs: Vec<(f64, f64)> = alphas
            .iter()
            .map(|&a| {
                let sets = [point, ("flight.aoa_deg", a), ("aero.node_load", s)];
                let (lo, hi) = (summary("f111", &sets, 1), summary("f111", &sets, 16));
                assert!(lo.line_sail, "{s} at {a} deg sails");
                (pct(ls(&lo), ls(&hi)).abs(), pct(cs(&lo), cs(&hi)).abs())
            })
            .collect();
        let (min, max) = errs
            .iter()
            .fold((f64::MAX, 0.0f64), |(a, b), e| (a.min(e.0), b.max(e.0)));
        let fmt = |x: f64| {
            if s == "paper" {
                format!("{x:.0}")
            } else {
                format!("{x:.1}")
            }
        };
        text.push(format!("{} to {} %", fmt(min), fmt(max)));
        if s == "centred" {
            worst_cs = errs.iter().map(|e| e.1).fold(0.0, f64::max);
        }
    }
    assert!(worst_cs < 2.0, "centred canopy stretch {worst_cs} %");
    c.says(format!(
        "Each scheme at 1x against its own 16x answer, `centred` (the default): {} in line stretch at 10, 20 and 35 deg (`segment`: {}, `paper`: {}), within {:.1} % in canopy stretch everywhere",
        text[0], text[1], text[2], worst_cs
    ));
    c.check();
}

#[test]
fn the_summary_pictures_fit_and_guard_figures() {
    let f = summary("f111", NONE, 1);
    let p = summary("f111_paper", NONE, 1);
    let x4 = summary("f111_pilot_x4", NONE, 1);
    let mut c = Section::new(
        "Summary, pictures, fit and guard",
        &[
            "linesail run f111 --events",
            "linesail render f111 --time 0.12 --time 0.131",
            "linesail fit f111_paper --set 'pilot.cds_ft2_vs_mach=[[0,9],[0.8,8.5],[1,7],[1.2,5],[1.4,4.5],[2,4]]' --vary pilot.cds_scale=0.4:0.7 --grid 61 --rounds 6 --target line_stretch_s=0.33+-0.02",
        ],
    );
    c.says(format!(
        "`f111`: lines taut (the first canopy node pulled out) at {:.3} s against line stretch at {:.3} s",
        f.lines_taut_s.unwrap(),
        ls(&f)
    ));
    c.says(format!(
        "The line-sail threshold is s_L / 30, the paper's segment, {:.2} ft for F-111",
        f.line_sail_threshold_ft
    ));
    c.says(format!(
        "`f111` at line stretch, {:.3} s (`linesail render f111 --time 0.12 --time {:.3}`): the lines hook back over the bag and lie {:.1} ft beyond it when the skirt leaves.",
        ls(&f), ls(&f), os(&f)
    ));
    c.says(format!("`f111_paper`: line stretch at {:.3} s.", ls(&p)));
    c.says(format!(
        "`f111_pilot_x4`: line stretch at {:.3} s, the lines {} past the bag at most ({} line sail at the {:.2} ft threshold).",
        ls(&x4),
        format_args!("{:.1} ft", os(&x4)),
        if x4.line_sail { "mild" } else { "no" },
        x4.line_sail_threshold_ft
    ));
    // The paper's fit reproduced: its windows and its run count.
    let start = PAPER_PILOT_START;
    let spec = line_stretch_fit(0.4, 0.7, 61, 6);
    let base = with_overrides(
        &case::builtin("f111_paper").unwrap(),
        [("pilot.cds_ft2_vs_mach", start)],
    )
    .unwrap();
    let r = fit(&spec, |xs| line_stretch_with_pilot(&base, xs));
    let windows: Vec<String> = r
        .ranges
        .iter()
        .map(|(a, b)| format!("{a:.4}-{b:.4}"))
        .collect();
    assert_eq!(windows.len(), 4, "{windows:?}");
    c.says(format!(
        "The paper's pilot fit reproduced: `linesail fit` finds four windows, {}, {}, {} and {} ({} runs)",
        windows[0],
        windows[1],
        windows[2],
        windows[3],
        r.points.len()
    ));
    c.says("The `_paper` cases keep 0.53, the middle of that set.");
    // Across the windows the line-stretch time sits on one of two branches.
    let (lo, hi) = (r.ranges[0].0, r.ranges[3].1);
    let inside: Vec<f64> = r
        .points
        .iter()
        .filter(|p| lo <= p.0 && p.0 <= hi)
        .filter_map(|p| p.1)
        .collect();
    // Each within 0.015 s of one branch, so the two never meet (0.295 to 0.300 s is empty).
    let near = |v: f64| inside.iter().filter(|&&x| (x - v).abs() < 0.015).count();
    assert_eq!(near(0.28) + near(0.315), inside.len(), "{inside:?}");
    assert!(near(0.28) > 0 && near(0.315) > 0);
    c.says("Across the windows line stretch jumps between two branches (about 0.28 s and 0.315 s)");
    assert!(
        r.ranges.iter().any(|&(a, b)| a <= 0.53 && 0.53 <= b) || {
            let (lo, hi) = (r.ranges[0].0, r.ranges[3].1);
            (0.53 - 0.5 * (lo + hi)).abs() < 0.01
        }
    );
    // The ties: the least tension at which a tied node leaves the bag.
    let least = f
        .events
        .iter()
        .filter_map(|e| match e.kind {
            linesail::sim::EventKind::TieBreak { .. } => Some(e.tension_lb),
            _ => None,
        })
        .fold(f64::INFINITY, f64::min);
    c.says(format!(
        "`f111`: every tied node leaves at {} lb or more",
        thousands(least.floor() as u64)
    ));
    // The runaway guard: its F-111 bound, and the fastest healthy built-in run at 1x..16x.
    c.says(format!(
        "The runaway guard's bound for F-111 is {:.0} ft/s.",
        f.runaway_bound_ft_s
    ));
    let mut jobs = Vec::new();
    for b in case::BUILTIN {
        for k in [1, 2, 4, 8, 16] {
            jobs.push((b.name, NONE, k));
        }
    }
    prefetch(&jobs);
    let (fastest, which, at) = jobs
        .iter()
        .map(|&(n, s, k)| (summary(n, s, k).max_relative_speed_ft_s, n, k))
        .fold((0.0, "", 0), |a, b| if b.0 > a.0 { b } else { a });
    let x4_16 = summary(which, NONE, at);
    let sum = x4_16.runaway_bound_ft_s / 2.0;
    c.says(format!(
        "The largest relative speed of any built-in case at 1x to 16x nodes is {fastest:.0} ft/s (`{which}` at {at}x), {:.2} of the sum and {:.0} % of the bound",
        fastest / sum,
        fastest / x4_16.runaway_bound_ft_s * 100.0
    ));
    c.check();
}

#[test]
fn hourglass_damping_and_implicit_tension_figures() {
    let f16 = summary("f111", NONE, 8);
    let hg = summary("f111", &[("lines.hourglass_damping", "0.1")], 8);
    let mut c = Section::new(
        "Hourglass damping, implicit tension and the step",
        &[
            "linesail run f111 --set lines.hourglass_damping=0.1 --set lines.nodes=240 --set canopy.nodes=160",
            "linesail run f111_paper --set solver.integrator=implicit_tension --set solver.courant=1",
            "linesail run ground --set bag.model=point --set solver.integrator=implicit_tension --set solver.courant=4",
        ],
    );
    c.says(format!(
        "`lines.hourglass_damping`: a tenth of critical at 8x delays the F-111 line stretch by {:.0} % and shrinks the loop from {:.1} to {:.1} ft",
        pct(ls(&hg), ls(&f16)),
        os(&f16),
        os(&hg)
    ));
    let p = summary("f111_paper", NONE, 1);
    let imp = summary(
        "f111_paper",
        &[("solver.integrator", "implicit_tension")],
        1,
    );
    c.says(format!(
        "`implicit_tension` at the same step on `f111_paper`: line stretch {:.4} s against {:.4} s, canopy stretch {:.4} s against {:.4} s",
        ls(&imp),
        ls(&p),
        cs(&imp),
        cs(&p)
    ));
    let imp1 = summary(
        "f111_paper",
        &[
            ("solver.integrator", "implicit_tension"),
            ("solver.courant", "1"),
        ],
        1,
    );
    c.says(format!(
        "`implicit_tension` at courant 1 on `f111_paper`: canopy stretch moves by {:.0} % ({:.4} s) and the sail is gone (largest overshoot {:.2} ft, under one segment)",
        pct(cs(&imp1), cs(&p)),
        cs(&imp1),
        os(&imp1)
    ));
    assert!(!imp1.line_sail && os(&imp1) < imp1.line_segment_ft);
    c.says(format!(
        "`f111_paper` with `implicit_tension` at courant 1 takes {} steps",
        thousands(imp1.steps)
    ));
    // The implicit step is the point bag's (a body bag is stepped explicitly).
    let g = summary("ground", &[("bag.model", "point")], 1);
    let gi = |courant: &'static str| {
        summary(
            "ground",
            &[
                ("bag.model", "point"),
                ("solver.integrator", "implicit_tension"),
                ("solver.courant", courant),
            ],
            1,
        )
    };
    c.says(format!(
        "The ground test's canopy stretch moves by {:.1} % at courant 1 and by {:.0} % at courant 4.",
        pct(cs(&gi("1")), cs(&g)).abs(),
        pct(cs(&gi("4")), cs(&g)).abs()
    ));
    // Bending stiffness at 4x nodes: EI 1000 lb ft^2 runs, 3000 runs away.
    let stiff = |ei: &str| {
        let c = with_overrides(
            &refined(&case::builtin("f111").unwrap(), 4).unwrap(),
            [("lines.bending_stiffness_lb_ft2", ei)],
        )
        .unwrap();
        run(&c).map(|o| o.summary)
    };
    assert!(stiff("1000").is_ok());
    assert!(matches!(
        stiff("3000"),
        Err(linesail::Error::Sim(linesail::SimError::Runaway { .. }))
    ));
    c.says("Bending stiffness of 3000 lb ft^2 at 4x nodes runs away and is stopped");
    c.says("In the joint form EI up to 1000 lb ft^2 does not run away");
    // The step and its stability limits.
    let m = linesail::model::Model::new(&case::builtin("f111_paper").unwrap()).unwrap();
    let wave = m.line.elastic.transit_s();
    use linesail::case::Integrator;
    c.says(format!(
        "`f111_paper`'s step: the line's wave speed of {} ft/s over a {:.2} ft segment is a transit of {:.1e} s, so dt at courant 0.25 is {:.1e} s. The explicit schemes are stable only to courant {:.2} (symplectic) or {:.2} (Euler at B0 = 0.425).",
        thousands((m.line_segment_ft() / wave / 1000.0).round() as u64 * 1000),
        m.line_segment_ft(),
        wave,
        m.dt_s,
        Integrator::Symplectic.courant_limit(0.425).unwrap(),
        Integrator::Euler.courant_limit(0.425).unwrap(),
    ));
    // The step counts the speed table quotes.
    let f = summary("f111", NONE, 1);
    c.says(format!(
        "Steps, start to canopy stretch: `f111` {} (30 + 20 nodes), `f111_paper` {}, `ground` {}",
        thousands(f.steps),
        thousands(p.steps),
        thousands(g.steps)
    ));
    // The work in the paper's run: live bodies (forebody, deployed nodes, bag) per step of
    // the deployment.
    let mut sim = linesail::Simulation::new(&case::builtin("f111_paper").unwrap()).unwrap();
    let mut bodies = 0u64;
    while !sim.is_finished() {
        bodies += sim.state().deployed as u64 + 2;
        sim.step().unwrap();
    }
    c.says(format!(
        "`f111_paper` averages {:.1} live bodies over its {} steps: {} 000 node-steps",
        bodies as f64 / p.steps as f64,
        thousands(p.steps),
        (bodies as f64 / 1000.0).round()
    ));
    c.check();
}

/// 14819 as "14 819".
fn thousands(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(ch);
    }
    out
}

#[test]
fn the_loads_table_and_its_reading() {
    // MODEL.md's point bag, as the loads page (docs/model/loads.md) states it.
    let filter: &[(&str, &str)] = &[("bag.model", "point"), ("loads.filter_hz", "200")];
    let factors = [1, 2, 4, 8, 16];
    let jobs: Vec<Job> = factors.iter().map(|&k| ("f111", filter, k)).collect();
    prefetch(&jobs);
    let at: Vec<Summary> = factors
        .iter()
        .map(|&k| summary("f111", filter, k))
        .collect();
    let raw = |s: &Summary| s.loads.raw.clone();
    let flt = |s: &Summary| s.loads.filtered.clone().unwrap();
    type Get = fn(&linesail::sim::LoadSet) -> String;
    let lb = |x: f64| thousands(x.round() as u64);
    let rows: [(&str, bool, Get); 8] = [
        (
            "raw: peak riser tension before canopy stretch, lb",
            false,
            |l| lb_cell(Some(l.peak_riser)),
        ),
        ("raw: snatch at line stretch, lb", false, |l| {
            lb_cell(l.line_stretch_snatch)
        }),
        ("raw: snatch at canopy stretch, lb", false, |l| {
            lb_cell(l.canopy_stretch_snatch)
        }),
        ("200 Hz: peak riser tension, lb", true, |l| {
            lb_cell(Some(l.peak_riser))
        }),
        ("200 Hz: snatch at line stretch, lb", true, |l| {
            lb_cell(l.line_stretch_snatch)
        }),
        ("200 Hz: snatch at canopy stretch, lb", true, |l| {
            lb_cell(l.canopy_stretch_snatch)
        }),
        ("raw: smallest margin (segment)", false, |l| {
            margin_cell(l.smallest_margin)
        }),
        ("200 Hz: smallest margin (segment)", true, |l| {
            margin_cell(l.smallest_margin)
        }),
    ];
    let mut c = Section::new(
        "Loads",
        &[
            "linesail converge f111 --levels 5 --set bag.model=point --set loads.filter_hz=200",
            "linesail converge f111 --levels 5 --set bag.model=point --set loads.filter_hz=200 --set bag.payout=discrete",
        ],
    );
    c.table(&["level", "1x", "2x", "4x", "8x", "16x"]);
    for (label, filtered, get) in rows {
        let cells: Vec<String> = at
            .iter()
            .map(|s| get(&if filtered { flt(s) } else { raw(s) }))
            .collect();
        c.says(format!("| {label} | {} |", cells.join(" | ")));
    }
    // The snatch at line stretch, raw and through the filter: what refinement does to it.
    let reading = |values: &[Option<f64>]| {
        let a = linesail::study::analyse(values);
        match (a.behaviour, a.limit) {
            (linesail::study::Behaviour::Converging, Some(limit)) => format!(
                "converges, to about {} lb by Richardson, and at the paper's 30 + 20 nodes is {:.1} times that limit",
                lb((limit / 100.0).round() * 100.0),
                values[0].unwrap() / limit
            ),
            (b, _) => format!("does not converge ({})", b.describe()),
        }
    };
    let (ls_raw, ls_flt) = (
        line_stretch_snatches(&at, false),
        line_stretch_snatches(&at, true),
    );
    let one = &at[0];
    c.says(format!(
        "The snatch at line stretch, raw, {}; through a 200 Hz filter it {}.",
        reading(&ls_raw),
        reading(&ls_flt)
    ));
    // The paper's release at the same levels: its node jerks, about 30 / line stretch a
    // second, inside the filter's band.
    let discrete: &[(&str, &str)] = &[
        ("bag.model", "point"),
        ("loads.filter_hz", "200"),
        ("bag.payout", "discrete"),
    ];
    prefetch(
        &factors
            .iter()
            .map(|&k| ("f111", discrete, k))
            .collect::<Vec<_>>(),
    );
    let d: Vec<Summary> = factors
        .iter()
        .map(|&k| summary("f111", discrete, k))
        .collect();
    let (d_raw, d_flt) = (
        line_stretch_snatches(&d, false),
        line_stretch_snatches(&d, true),
    );
    c.says(format!(
        "Under the paper's discrete release (`bag.payout=discrete`) the raw snatch at line stretch {}, the jerk of single nodes leaving the bag about {:.0} times a second; through 200 Hz it {}.",
        reading(&d_raw),
        30.0 / ls(&d[0]),
        reading(&d_flt)
    ));
    // The canopy-stretch snatch: its change from level to level, raw and filtered.
    let mut steps = Vec::new();
    for set in [raw, flt] {
        for w in at.windows(2) {
            let (x, y) = (
                set(&w[0]).canopy_stretch_snatch.unwrap().lb,
                set(&w[1]).canopy_stretch_snatch.unwrap().lb,
            );
            steps.push(pct(y, x));
        }
    }
    assert!(steps.iter().all(|&g| g > 0.0), "{steps:?}");
    let (lo, hi) = steps
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &g| (a.min(g), b.max(g)));
    c.says(format!(
        "The snatch at canopy stretch grows at every level, raw and filtered (by {lo:.0} to {hi:.0} % a level): no converged value."
    ));
    c.says(format!(
        "The peak riser tension before canopy stretch settles from 8x ({:.1} % between 8x and 16x).",
        pct(raw(&at[4]).peak_riser.lb, raw(&at[3]).peak_riser.lb).abs()
    ));
    assert!(at
        .iter()
        .all(|s| raw(s).smallest_margin.unwrap().margin < 0.0));
    c.says(format!(
        "Through 200 Hz the smallest margin moves from {:+.2} at 1x to {:+.2} at 16x.",
        flt(&at[0]).smallest_margin.unwrap().margin,
        flt(&at[4]).smallest_margin.unwrap().margin
    ));
    // The filter's record: every segment's tension at every step, deployment and run-on.
    let mut sim = linesail::Simulation::new(&case::builtin("f111").unwrap()).unwrap();
    let mut cells = 0usize;
    while !sim.is_finished() {
        sim.step().unwrap();
        cells += sim.tensions().len();
    }
    for _ in 0..sim.model().run_on_steps {
        sim.step_on().unwrap();
        cells += sim.tensions().len();
    }
    let bytes = 4.0 * cells as f64;
    c.says(format!(
        "The filter's record of every segment's tension at every step: F-111 holds {:.1} MB at 30 + 20 nodes, and the record grows as the square of the node factor (about {:.1} GB at 16x).",
        bytes / 1e6,
        bytes * 256.0 / 1e9
    ));
    c.says(format!(
        "The snatch window is the time a jerk takes to reach the riser and return from the far end ({:.1} ms for F-111)",
        one.loads.snatch_window_s * 1000.0
    ));
    // The window's parts, the filter's ceiling and the strength the margins are against.
    let f111 = case::builtin("f111").unwrap();
    let m = sim.model();
    let (c_l, c_c) = (
        m.line.elastic.wave_speed_ft_s,
        m.canopy.elastic.wave_speed_ft_s,
    );
    let window = 2.0 * (f111.lines.length_ft / c_l + f111.canopy.length_ft / c_c);
    assert!((window - one.loads.snatch_window_s).abs() < 1e-12);
    c.says(format!(
        "For F-111 the window is 2 ({:.0} / {} + {:.0} / {}) s = {:.1} ms; the filter's cut-off must be under half the step rate, {} Hz at 30 + 20 nodes; the canopy's total strength is {} lb.",
        f111.lines.length_ft,
        thousands(c_l.round() as u64),
        f111.canopy.length_ft,
        thousands(c_c.round() as u64),
        window * 1000.0,
        thousands((0.5 / m.dt_s).floor() as u64),
        thousands(f111.canopy.total_strength_lb.round() as u64)
    ));
    c.check();
}

/// `case` with these overrides and its step over `divisor`, run.
pub(crate) fn at_step(name: &str, sets: &[(&str, &str)], divisor: u32) -> Summary {
    let c = with_overrides(&case::builtin(name).unwrap(), sets.iter().copied()).unwrap();
    run(&linesail::study::refined_step(&c, divisor).unwrap())
        .unwrap()
        .summary
}

/// The study's variants of the bag (docs/validation/bag.md): MODEL.md's point bag, the body
/// (the default), the argued combination, and it with the hypothesised 300 lb line
/// restraint.
const BAG_VARIANTS: [(&str, &[(&str, &str)]); 4] = [
    (
        "point",
        &[("loads.filter_hz", "200"), ("bag.model", "point")],
    ),
    (
        "body (default)",
        &[("loads.filter_hz", "200"), ("bag.model", "body")],
    ),
    (
        "body, crossflow, lip 0.4, pilot fill 0.039 s",
        &[
            ("loads.filter_hz", "200"),
            ("bag.model", "body"),
            ("bag.crossflow", "cylinder"),
            ("bag.lip_friction", "0.4"),
            ("pilot.fill_time_s", "0.039"),
        ],
    ),
    (
        "the same, 300 lb line restraint",
        &[
            ("loads.filter_hz", "200"),
            ("bag.model", "body"),
            ("bag.crossflow", "cylinder"),
            ("bag.lip_friction", "0.4"),
            ("pilot.fill_time_s", "0.039"),
            ("lines.bag_friction_lb", "300"),
        ],
    ),
];

#[test]
fn the_bag_as_a_body_figures() {
    let mut c = Section::new(
        "The bag as a body",
        &[
            "bash docs/validation/bag/run.sh",
            "linesail converge f111 --set loads.filter_hz=200 --set bag.model=point --levels 4 --compare bag.model=body",
            "linesail converge f111 --set loads.filter_hz=200 --set bag.model=point --levels 4 --refine time --compare bag.model=body",
        ],
    );
    let with = |v: &[(&'static str, &'static str)], aoa: Option<&'static str>| {
        let mut sets = v.to_vec();
        if let Some(a) = aoa {
            sets.push(("flight.aoa_deg", a));
        }
        sets
    };
    // F-111 at 0 and 20 deg at 4x nodes, the ground test at 1x, under each variant.
    let jobs: Vec<(usize, &'static str, Option<&'static str>, u32)> = (0..BAG_VARIANTS.len())
        .flat_map(|i| {
            [
                (i, "f111", Some("0"), 4),
                (i, "f111", Some("20"), 4),
                (i, "ground", None, 1),
                (i, "f111", Some("20"), 8),
            ]
        })
        .collect();
    let sums: Vec<Summary> = jobs
        .par_iter()
        .map(|&(i, name, aoa, k)| summary(name, &with(BAG_VARIANTS[i].1, aoa), k))
        .collect();
    let get = |i: usize, j: usize| &sums[4 * i + j];
    let flt = |s: &Summary| s.loads.filtered.clone().unwrap();
    let snatch = |p: &Option<linesail::sim::Peak>| p.as_ref().unwrap().lb;
    let lb = |x: f64| thousands(x.round() as u64);
    c.table(&[
        "figure",
        BAG_VARIANTS[0].0,
        BAG_VARIANTS[1].0,
        BAG_VARIANTS[2].0,
        BAG_VARIANTS[3].0,
    ]);
    let row = |c: &mut Section, label: &str, cell: &dyn Fn(usize) -> String| {
        let cells: Vec<String> = (0..BAG_VARIANTS.len()).map(cell).collect();
        c.says(format!("| {label} | {} |", cells.join(" | ")));
    };
    row(&mut c, "F-111 line stretch at 0 deg, 4x nodes, s", &|i| {
        format!("{:.4}", ls(get(i, 0)))
    });
    row(&mut c, "F-111 line stretch at 20 deg, 4x nodes, s", &|i| {
        format!("{:.4}", ls(get(i, 1)))
    });
    row(&mut c, "sign test: 20 deg no sooner than 0 deg", &|i| {
        let (a, b) = (ls(get(i, 1)), ls(get(i, 0)));
        format!(
            "{}, {:+.1} %",
            if a >= b { "passes" } else { "fails" },
            pct(a, b)
        )
    });
    row(
        &mut c,
        "F-111 canopy stretch at 20 deg, 4x nodes, s",
        &|i| format!("{:.4}", cs(get(i, 1))),
    );
    row(&mut c, "ground line stretch, s", &|i| {
        format!("{:.4}", ls(get(i, 2)))
    });
    row(&mut c, "ground canopy stretch, s", &|i| {
        format!("{:.4}", cs(get(i, 2)))
    });
    row(
        &mut c,
        "F-111 filtered canopy-stretch snatch, 4x to 8x nodes, lb",
        &|i| {
            let (a, b) = (
                snatch(&flt(get(i, 1)).canopy_stretch_snatch),
                snatch(&flt(get(i, 3)).canopy_stretch_snatch),
            );
            format!("{} -> {} ({:+.1} %)", lb(a), lb(b), pct(b, a))
        },
    );
    row(
        &mut c,
        "F-111 filtered line-stretch snatch, 4x to 8x nodes, lb",
        &|i| {
            let (a, b) = (
                snatch(&flt(get(i, 1)).line_stretch_snatch),
                snatch(&flt(get(i, 3)).line_stretch_snatch),
            );
            format!("{} -> {} ({:+.1} %)", lb(a), lb(b), pct(b, a))
        },
    );
    // The step alone: the filtered line-stretch snatch at dt0 and dt0/8, 30 + 20 nodes.
    let steps: Vec<Summary> = [(0usize, 1u32), (0, 8), (1, 1), (1, 8)]
        .par_iter()
        .map(|&(i, d)| at_step("f111", BAG_VARIANTS[i].1, d))
        .collect();
    let ls_snatch = |s: &Summary| snatch(&flt(s).line_stretch_snatch);
    c.says(format!(
        "The step alone (30 + 20 nodes, dt0 to dt0/8), F-111's filtered line-stretch snatch: point bag {} -> {} lb ({:+.1} %), body bag {} -> {} lb ({:+.1} %); the body's line stretch {:.4} -> {:.4} s.",
        lb(ls_snatch(&steps[0])),
        lb(ls_snatch(&steps[1])),
        pct(ls_snatch(&steps[1]), ls_snatch(&steps[0])),
        lb(ls_snatch(&steps[2])),
        lb(ls_snatch(&steps[3])),
        pct(ls_snatch(&steps[3]), ls_snatch(&steps[2])),
        ls(&steps[2]),
        ls(&steps[3]),
    ));
    // What making the body the default moved, at each resolved case's own nodes and step.
    let moved = moved_between(&[("bag.model", "point")], NONE);
    c.says(moved_statement(
        "The body bag against the point bag",
        &moved,
    ));
    // The body's loads in the nodes by distribution: the rounding probe at 4x and 8x, 25
    // samples each, so that the median is a sample (docs/validation/bag.md).
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/rounding_probe.ron"
    ))
    .unwrap();
    let medians = |factor: u32| -> Vec<f64> {
        use linesail::study::montecarlo::run_sample;
        let body = with_overrides(
            &case::builtin("f111").unwrap(),
            [("bag.model", "body"), ("loads.filter_hz", "200")],
        )
        .unwrap();
        let c = refined(&body, factor).unwrap();
        let inputs = linesail::study::spread::parse(&text, "rounding_probe.ron", &c).unwrap();
        let samples: Vec<_> = (0..25)
            .into_par_iter()
            .map(|i| run_sample(&c, &inputs, 1, i))
            .collect();
        [
            "filtered_canopy_stretch_snatch_lb",
            "filtered_line_stretch_snatch_lb",
        ]
        .iter()
        .map(|key| {
            let at = linesail::study::FIGURES
                .iter()
                .position(|f| f.key == *key)
                .unwrap();
            let mut v: Vec<f64> = samples
                .iter()
                .map(|x| x.item.figures[at].unwrap())
                .collect();
            v.sort_by(f64::total_cmp);
            v[12]
        })
        .collect()
    };
    let (four, eight) = (medians(4), medians(8));
    c.says(format!(
        "The body bag's filtered snatch loads at 20 deg by distribution, the median of the rounding probe (25 samples) from 4x to 8x nodes: at canopy stretch {} -> {} lb ({:+.1} %), at line stretch {} -> {} lb ({:+.1} %).",
        lb(four[0]),
        lb(eight[0]),
        pct(eight[0], four[0]),
        lb(four[1]),
        lb(eight[1]),
        pct(eight[1], four[1])
    ));
    c.check();
}

/// The resolved cases in the order the "what moved" statements name them.
const RESOLVED: [&str; 4] = ["f111", "f111_pilot_x4", "ground", "mach124"];

/// Each resolved case's summary under `from` and under `to`, at its own nodes and step.
fn moved_between(from: Sets, to: Sets) -> Vec<(Summary, Summary)> {
    RESOLVED
        .par_iter()
        .map(|&n| (summary(n, from, 1), summary(n, to, 1)))
        .collect()
}

/// "a -> b s": a figure of a case before and after, to `digits` places.
fn arrow(pair: &(Summary, Summary), get: fn(&Summary) -> f64, digits: usize) -> String {
    format!(
        "{:.*} -> {:.*} s",
        digits,
        get(&pair.0),
        digits,
        get(&pair.1)
    )
}

/// What a change moved on the resolved cases (`moved_between`), as one statement.
fn moved_statement(what: &str, moved: &[(Summary, Summary)]) -> String {
    format!(
        "{what} on the resolved cases (30 + 20 nodes, the default step): `f111` line stretch {}, canopy stretch {}; `f111_pilot_x4` line stretch {} (overshoot {:.1} -> {:.1} ft); `ground` line stretch {} and canopy stretch {}; `mach124` line stretch {} and canopy stretch {}.",
        arrow(&moved[0], ls, 3),
        arrow(&moved[0], cs, 3),
        arrow(&moved[1], ls, 3),
        os(&moved[1].0),
        os(&moved[1].1),
        arrow(&moved[2], ls, 4),
        arrow(&moved[2], cs, 4),
        arrow(&moved[3], ls, 4),
        arrow(&moved[3], cs, 4)
    )
}

#[test]
fn the_payout_figures() {
    use linesail::case::Payout;
    use linesail::study::payout::{steady_payout, straight_payout_case};
    let payouts = [
        ("discrete", Payout::Discrete),
        ("crossing", Payout::Crossing),
        ("continuous", Payout::Continuous),
    ];
    let divisors = [1u32, 2, 4, 8];
    let mut c = Section::new(
        "The payout and the step",
        &[
            "linesail converge f111 --set bag.model=point --set bag.payout=discrete --compare bag.payout=crossing --compare bag.payout=continuous --levels 4 --refine time",
            "linesail converge f111 --levels 5 --set bag.model=point --set loads.filter_hz=200",
            "linesail converge f111 --levels 5 --set bag.model=point --set bag.payout=discrete --set loads.filter_hz=200",
            "linesail fit f111_paper --set 'pilot.cds_ft2_vs_mach=[[0,9],[0.8,8.5],[1,7],[1.2,5],[1.4,4.5],[2,4]]' --set solver.dt_s=2.597115331771926e-6 --vary pilot.cds_scale=0.1:1 --grid 37 --rounds 4 --target line_stretch_s=0.33+-0.02",
        ],
    );
    // The closed form: a straight line paid out from a bag at a steady speed, 4x nodes.
    let jobs: Vec<(usize, u32)> = (0..payouts.len())
        .flat_map(|p| divisors.iter().map(move |&d| (p, d)))
        .collect();
    let balances: Vec<_> = jobs
        .par_iter()
        .map(|&(p, d)| {
            let case = straight_payout_case(payouts[p].1, 4).unwrap();
            let case = linesail::study::refined_step(&case, d).unwrap();
            let s0 = case.lines.length_ft / f64::from(case.lines.nodes);
            (steady_payout(&case, 0.3, 0.9).unwrap(), s0)
        })
        .collect();
    c.table(&[
        "payout, step",
        "riser tension / lambda u^2",
        "force on the bag / lambda u^2",
        "power dissipated / (lambda u^3 / 2)",
        "energy dissipated a release / (m u^2 / 2)",
    ]);
    for ((p, d), (b, s0)) in jobs.iter().zip(&balances) {
        let per_release = b.dissipated_ft_lb_s * b.window_s / b.releases as f64;
        let half_m_u2 = 0.5 * b.lambda_slug_ft * s0 * b.speed_ft_s * b.speed_ft_s;
        c.says(format!(
            "| {}, dt0/{d} | {:.3} | {:+.3} | {:.3} | {:.3} |",
            payouts[*p].0,
            b.forebody_tension_lb / b.momentum_flux_lb(),
            b.bag_force_lb / b.momentum_flux_lb(),
            b.dissipated_ft_lb_s / b.stopping_power_ft_lb_s(),
            per_release / half_m_u2
        ));
    }
    let drag = -balances[0].0.bag_force_lb / balances[0].0.momentum_flux_lb();
    c.says(format!(
        "The closed form (a bag at a steady 190 ft/s paying out a straight line from a fixed forebody, no aerodynamics, no ties, 120 + 80 nodes): the paper's discrete release drags the bag by {:.2} lambda u^2 at the default step (Courant 0.25), halving with the step; the estimate lambda u^2 C (2 B0 + C / 2) gives {:.2}.",
        drag,
        0.25 * (2.0 * 0.425 + 0.125)
    ));
    // The sailing F-111 refined in the step alone, under each payout, and the paper's case.
    let runs: Vec<(usize, u32)> = (0..=payouts.len())
        .flat_map(|p| divisors.iter().map(move |&d| (p, d)))
        .collect();
    let sums: Vec<Summary> = runs
        .par_iter()
        .map(|&(p, d)| match payouts.get(p) {
            Some((name, _)) => at_step("f111", &[("bag.model", "point"), ("bag.payout", name)], d),
            None => at_step("f111_paper", &[], d),
        })
        .collect();
    c.table(&[
        "line stretch, s",
        "dt0",
        "dt0/2",
        "dt0/4",
        "dt0/8",
        "dt0 against dt0/8",
    ]);
    for (p, row) in sums.chunks(divisors.len()).enumerate() {
        let label = payouts
            .get(p)
            .map_or("`f111_paper` (discrete)".to_string(), |(n, _)| {
                format!("`f111`, {n}")
            });
        let cells: Vec<String> = row.iter().map(|s| format!("{:.4}", ls(s))).collect();
        c.says(format!(
            "| {label} | {} | {:+.1} % |",
            cells.join(" | "),
            pct(ls(&row[0]), ls(&row[3]))
        ));
    }
    // What the change of default moved, at each resolved case's own nodes and step.
    let moved = moved_between(
        &[("bag.model", "point"), ("bag.payout", "discrete")],
        &[("bag.model", "point")],
    );
    c.says(moved_statement(
        "The continuous payout against the paper's release, with the point bag,",
        &moved,
    ));
    // The paper's pilot fit at a converged step: f111_paper at dt0/8.
    let paper = case::builtin("f111_paper").unwrap();
    let eighth = linesail::study::refined_step(&paper, 8).unwrap();
    let base = with_overrides(&eighth, [("pilot.cds_ft2_vs_mach", PAPER_PILOT_START)]).unwrap();
    let r = fit(&line_stretch_fit(0.1, 1.0, 37, 4), |xs| {
        line_stretch_with_pilot(&base, xs)
    });
    let highest = r.points.iter().filter_map(|p| p.1).fold(f64::MIN, f64::max);
    assert!(r.ranges.is_empty(), "{:?}", r.ranges);
    c.says(format!(
        "The paper's reproduction rests on its step: `f111_paper` gives line stretch {:.3} s at Courant 0.25 and {:.3} s at dt0/8, and at dt0/8 no pilot factor from 0.1 to 1 brings it into 0.33 +- 0.02 s (`linesail fit` over {} runs; the latest is {:.3} s).",
        ls(&sums[sums.len() - 4]),
        ls(&sums[sums.len() - 1]),
        r.points.len(),
        highest
    ));
    // Refining the nodes with the step following them (the Courant number fixed).
    let filtered: &[(&str, &str)] = &[("bag.model", "point"), ("loads.filter_hz", "200")];
    let discrete: &[(&str, &str)] = &[
        ("bag.model", "point"),
        ("bag.payout", "discrete"),
        ("loads.filter_hz", "200"),
    ];
    let factors = [1, 2, 4, 8, 16];
    let mut all: Vec<Job> = factors.iter().map(|&k| ("f111", filtered, k)).collect();
    all.extend(factors.iter().map(|&k| ("f111", discrete, k)));
    prefetch(&all);
    let at: Vec<Summary> = factors
        .iter()
        .map(|&k| summary("f111", filtered, k))
        .collect();
    let times: Vec<String> = at.iter().map(|s| format!("{:.4}", ls(s))).collect();
    c.says(format!(
        "The continuous payout on `f111`: line stretch {}, {}, {}, {} and {} s at 1x to 16x",
        times[0], times[1], times[2], times[3], times[4]
    ));
    let raw = line_stretch_snatches(&at, false);
    let a = linesail::study::analyse(&raw);
    assert_eq!(a.behaviour, linesail::study::Behaviour::Converging);
    c.says(format!(
        "The continuous payout: the raw snatch at line stretch converges to about {} lb",
        thousands(((a.limit.unwrap() / 100.0).round() * 100.0) as u64)
    ));
    let flt = line_stretch_snatches(&at, true);
    let b = linesail::study::analyse(&flt);
    assert_eq!(b.behaviour, linesail::study::Behaviour::Converging);
    c.says(format!(
        "The continuous payout, through 200 Hz: the snatch at line stretch is {:.1} times its limit at 1x.",
        flt[0].unwrap() / b.limit.unwrap()
    ));
    let d: Vec<Summary> = factors
        .iter()
        .map(|&k| summary("f111", discrete, k))
        .collect();
    let dtimes: Vec<String> = d.iter().map(|s| format!("{:.4}", ls(s))).collect();
    c.says(format!(
        "The paper's discrete release on `f111`: line stretch {}, {}, {}, {} and {} s at 1x to 16x; its limit lies {:.0} % later than the continuous payout's (16x), the bag's drag that the Courant number, fixed under this refinement, keeps.",
        dtimes[0],
        dtimes[1],
        dtimes[2],
        dtimes[3],
        dtimes[4],
        pct(ls(&d[4]), ls(&at[4]))
    ));
    c.check();
}

/// The map of `case` over `x` and `y`, its cells run in parallel.
fn map_of(case: &linesail::Case, x: &str, y: &str) -> linesail::study::map::Map {
    use linesail::study::{map::MapSpec, Axis};
    let spec = MapSpec {
        x: Axis::parse(x, case).unwrap(),
        y: Axis::parse(y, case).unwrap(),
        metric: linesail::study::map::DEFAULT_METRIC.into(),
    };
    let items = (0..spec.len())
        .into_par_iter()
        .map(|i| spec.run_cell(case, i))
        .collect();
    linesail::study::map::Map::new(spec, case, items)
}

#[test]
fn the_design_study_figures() {
    use linesail::study::montecarlo::{run_sample, summarise};
    let f111 = case::builtin("f111").unwrap();
    let y = "pilot.cds_scale=0.25:8:32";
    let map = map_of(&f111, "flight.aoa_deg=0:40:21", y);
    let answers = map.pilot_answers().unwrap();
    let at = |a: f64| answers.iter().find(|p| p.at == a).copied().unwrap();
    let rows: Vec<String> = [0.0, 10.0, 20.0, 30.0, 40.0]
        .iter()
        .map(|&a| {
            let p = at(a);
            format!(
                "| {a} deg | {} | {} |",
                p.grid
                    .map_or("none: every factor sails".into(), |g| format!("{g}")),
                p.interpolated
                    .map_or("none: no cell sails".into(), |b| format!("{b:.3}"))
            )
        })
        .collect();
    // The boundary at 20 deg, at 1x, 2x and 4x the nodes.
    let boundary = |factor: u32| {
        let c = refined(&f111, factor).unwrap();
        map_of(&c, "flight.aoa_deg=20:21:1", y)
            .pilot_answers()
            .unwrap()[0]
            .interpolated
    };
    assert_eq!(boundary(1), at(20.0).interpolated);
    let shown = |b: Option<f64>| b.map_or("no boundary on the grid".into(), |b| format!("{b:.2}"));
    let mut claims = Section::new(
        "Design studies",
        &[
            "linesail map f111 --x flight.aoa_deg=0:40:21 --y pilot.cds_scale=0.25:8:32",
            "linesail montecarlo f111 --spread cases/f111_dispersions.ron --n 1000 --seed 1   # and --set pilot.cds_scale=4.5",
        ],
    );
    claims.table(&[
        "angle of attack",
        "smallest pilot factor without sail (grid of 0.25)",
        "the boundary",
    ]);
    for r in &rows {
        claims.says(r);
    }
    claims.says(format!(
        "The boundary at 20 deg lies at {} with 30 + 20 nodes, {} with twice and {} with four times the nodes",
        shown(boundary(1)),
        shown(boundary(2)),
        shown(boundary(4))
    ));
    // Monte Carlo: 1000 samples of the dispersions, seed 1, at the case's pilot and at the
    // map's boundary.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/f111_dispersions.ron"
    ))
    .unwrap();
    let mut mc_rows = Vec::new();
    for (label, pilot) in [("`f111`", "1"), ("`f111`, pilot factor 4.5", "4.5")] {
        let c = with_overrides(&f111, [("pilot.cds_scale", pilot)]).unwrap();
        let inputs = linesail::study::spread::parse(&text, "f111_dispersions.ron", &c).unwrap();
        let samples: Vec<_> = (0..1000)
            .into_par_iter()
            .map(|i| run_sample(&c, &inputs, 1, i))
            .collect();
        let s = summarise(&samples);
        assert_eq!(s.failed, 0);
        let d = |k: &str| s.figures.iter().find(|f| f.0 == k).unwrap().1.unwrap();
        let (ls, cs, rt) = (
            d("line_stretch_s"),
            d("canopy_stretch_s"),
            d("peak_riser_tension_lb"),
        );
        let p = s.line_sail;
        mc_rows.push(format!(
            "| {label} | {} of 1000, P = {:.3} (95 %: {:.3} to {:.3}) | {:.4} ({:.4} to {:.4}) | {:.4} ({:.4} to {:.4}) | {}, {} |",
            p.k, p.p, p.lo, p.hi, ls.mean, ls.p5, ls.p95, cs.mean, cs.p5, cs.p95,
            thousands(rt.p50.round() as u64), thousands(rt.p95.round() as u64)
        ));
    }
    claims.table(&[
        "case",
        "line sail",
        "line stretch, s (mean, 5-95 %)",
        "canopy stretch, s",
        "peak riser tension, lb (50 %, 95 %)",
    ]);
    for r in &mc_rows {
        claims.says(r);
    }
    claims.check();
}

/// A sizing of `case` as `linesail size` makes it (the lines side by side, each verdict's
/// runs on every core).
fn sizing_of(
    case: &linesail::Case,
    ask: linesail::study::size::SizeAsk<'_>,
) -> linesail::study::size::Sizing {
    use linesail::study::size::{search_line, Sizing};
    use linesail::study::Item;
    let spec = ask.spec(case).unwrap();
    let run = |cs: &[linesail::Case]| Some(cs.par_iter().map(Item::run).collect::<Vec<_>>());
    let points = (0..spec.lines())
        .into_par_iter()
        .map(|l| search_line(&spec, case, l, &run, || ()).unwrap())
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .map(|(_, a)| a)
        .collect();
    Sizing { spec, points }
}

#[test]
fn the_sizing_figures() {
    use linesail::study::size::{Better, SizeAsk};
    let f111 = case::builtin("f111").unwrap();
    let spread = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/f111_dispersions.ron"
    ))
    .unwrap();
    fn ask<'a>(
        better: Better,
        tol: Option<f64>,
        over: &'a [String],
        require: &'a [String],
    ) -> SizeAsk<'a> {
        SizeAsk {
            vary: "pilot.cds_scale=0.25:8",
            better,
            tol,
            over,
            require,
            spread: None,
            n: 300,
            p: 0.01,
            confidence: 0.9,
            seed: 1,
            probes: linesail::study::rounding::PROBES,
        }
    }
    let no_sail = ["no_sail".to_string()];
    let snatch = ["canopy_stretch_snatch_lb<=120000".to_string()];
    let aoa = ["flight.aoa_deg=0:30:7".to_string()];
    let paper = case::builtin("f111_paper").unwrap();
    let rows = [
        (
            "no sail at 20 deg",
            ask(Better::Smallest, Some(0.05), &[], &no_sail),
        ),
        (
            "no sail at 20 deg, the paper's model (`f111_paper`)",
            ask(Better::Smallest, Some(0.05), &[], &no_sail),
        ),
        (
            "no sail at 0 to 30 deg by 5",
            ask(Better::Smallest, None, &aoa, &no_sail),
        ),
        (
            "no sail at 20 deg, P < 0.01 at 90 % over 300 draws",
            SizeAsk {
                spread: Some((&spread, "cases/f111_dispersions.ron")),
                ..ask(Better::Smallest, None, &[], &no_sail)
            },
        ),
        (
            "raw canopy-stretch snatch at most 120 000 lb at 20 deg (the largest)",
            ask(Better::Largest, Some(0.05), &[], &snatch),
        ),
    ];
    let mut claims = Section::new(
        "Sizing",
        &[
            "linesail size f111 --vary pilot.cds_scale=0.25:8 --smallest --require no_sail --tol 0.05   # and f111_paper",
            "linesail size f111 --vary pilot.cds_scale=0.25:8 --smallest --over flight.aoa_deg=0:30:7 --require no_sail",
            "linesail size f111 --vary pilot.cds_scale=0.25:8 --smallest --require no_sail --spread cases/f111_dispersions.ron --n 300 --p 0.01 --confidence 0.9",
            "linesail size f111 --vary pilot.cds_scale=0.25:8 --largest --require 'canopy_stretch_snatch_lb<=120000' --tol 0.05",
        ],
    );
    claims.table(&[
        "sizing of the F-111 pilot factor",
        "answer",
        "tolerance",
        "governed by",
        "bracket (fails, holds)",
        "monotone",
        "runs",
        "the map's runs",
    ]);
    let mut notes = Vec::new();
    for (label, a) in rows {
        let sized = sizing_of(
            if label.contains("paper") {
                &paper
            } else {
                &f111
            },
            a,
        );
        for p in &sized.points {
            notes.extend(p.notes.iter().map(|n| format!("{label}: {n}")));
        }
        let answer = sized.answer().expect("the F-111 sizings have answers");
        let s = &sized.spec;
        let p = &sized.points[answer.point];
        let d = linesail::study::decimals_for(s.design.tolerance() / 10.0);
        claims.says(format!(
            "| {label} | {:.d$} | {:.d$} | {} | {} | {} | {} | {} |",
            answer.value,
            s.design.tolerance(),
            linesail::study::size::point_text(s, &answer.at),
            p.bracket
                .map_or("-".into(), |[f, h]| format!("{f:.d$}, {h:.d$}")),
            if sized.points.iter().all(|p| p.monotone) {
                "yes"
            } else {
                "no"
            },
            sized.runs(),
            s.map_runs()
        ));
    }
    for n in notes {
        claims.says(n);
    }
    // The paper's model near its boundary at 20 deg, by 0.05: which factors sail.
    let values = linesail::study::sweep_values("3.8:4.5:15").unwrap();
    let sails: Vec<(String, bool)> = values
        .par_iter()
        .map(|v| {
            let c = with_overrides(&paper, [("pilot.cds_scale", v.as_str())]).unwrap();
            (
                format!("{:.2}", v.parse::<f64>().unwrap()),
                run(&c).unwrap().summary.line_sail,
            )
        })
        .collect();
    let list = |sail: bool| {
        sails
            .iter()
            .filter(|(_, s)| *s == sail)
            .map(|(v, _)| v.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    claims.says(format!(
        "`f111_paper` at 20 deg, pilot factor 3.80 to 4.50 by 0.05: the lines sail at {}; they clear the threshold at {}",
        list(true),
        list(false)
    ));
    claims.check();
}

#[test]
fn the_measured_data_figures() {
    use linesail::measured::{self, Channel};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/ground_test.csv");
    let data = measured::from_csv(&std::fs::read_to_string(path).unwrap(), path).unwrap();
    let ground = case::builtin("ground").unwrap();
    let fits: Vec<measured::Comparison> = [1, 2]
        .iter()
        .map(|&f| {
            let out = run(&refined(&ground, f).unwrap()).unwrap();
            measured::compare(&data, &out.timeline, &out.case)
        })
        .collect();
    let hist = |c: &measured::Comparison, ch: Channel| {
        c.histories
            .iter()
            .find(|h| h.channel == ch)
            .cloned()
            .unwrap()
    };
    let event = |c: &measured::Comparison, i: usize| {
        let e = c.events[i];
        format!(
            "{:+.1} ms ({} the band)",
            e.error_s().unwrap() * 1000.0,
            if e.within_band().unwrap() {
                "inside"
            } else {
                "outside"
            }
        )
    };
    let row = |label: &str, cell: &dyn Fn(&measured::Comparison) -> String| {
        format!("| {label} | {} | {} |", cell(&fits[0]), cell(&fits[1]))
    };
    let rows = [
        row("film, all frames: rms distance", &|c| {
            format!("{:.3} ft", c.rms_all_ft.unwrap())
        }),
        row("separation distance: rms / largest difference", &|c| {
            let h = hist(c, Channel::Separation);
            format!("{:.3} / {:.3} ft", h.rms.unwrap(), h.max_abs.unwrap())
        }),
        row("separation speed: rms / largest difference", &|c| {
            let h = hist(c, Channel::SeparationSpeed);
            format!("{:.2} / {:.2} ft/s", h.rms.unwrap(), h.max_abs.unwrap())
        }),
        row("line stretch, model - measured", &|c| event(c, 0)),
        row("canopy stretch, model - measured", &|c| event(c, 1)),
    ];
    let mut claims = Section::new(
        "Measured data",
        &[
            "linesail run ground --data tests/data/ground_test.csv",
            "linesail run ground --data tests/data/ground_test.csv --set lines.nodes=60 --set canopy.nodes=40",
        ],
    );
    claims.table(&[
        "against the ground-test data",
        "30 + 20 nodes",
        "60 + 40 nodes",
    ]);
    for r in &rows {
        claims.says(r);
    }
    let late_ms = fits[0].events[1].error_s().unwrap() * 1000.0;
    claims.says(format!(
        "At 30 + 20 nodes canopy stretch comes {late_ms:.1} ms late, {} the 5 ms band, and the speed differs by up to {:.1} ft/s",
        if late_ms.abs() <= 5.0 { "inside" } else { "outside" },
        hist(&fits[0], Channel::SeparationSpeed).max_abs.unwrap()
    ));
    claims.check();
}

#[test]
fn the_rounding_floor_figures() {
    use linesail::study::montecarlo::{run_sample, summarise};
    use linesail::study::rounding::{probe_cases, spread_of, Spread, PROBES};
    use linesail::study::rounding::{probe_sail_text, probe_text};
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/rounding_probe.ron"
    ))
    .unwrap();
    let spread = |s: &linesail::study::stats::Describe| 100.0 * (s.p95 - s.p5) / s.p50;
    let mut rows = Vec::new();
    let mut f111 = None;
    for name in [
        "f111",
        "f111_paper",
        "f111_pilot_x4",
        "f111_pilot_x4_paper",
        "ground",
        "mach124",
    ] {
        let c = case::builtin(name).unwrap();
        let inputs = linesail::study::spread::parse(&text, "rounding_probe.ron", &c).unwrap();
        let samples: Vec<_> = (0..64)
            .into_par_iter()
            .map(|i| run_sample(&c, &inputs, 1, i))
            .collect();
        let s = summarise(&samples);
        assert_eq!(s.failed, 0, "{name}");
        let d = |k: &str| s.figures.iter().find(|f| f.0 == k).unwrap().1.unwrap();
        let (ls, cs, rt) = (
            d("line_stretch_s"),
            d("canopy_stretch_s"),
            d("peak_riser_tension_lb"),
        );
        rows.push(format!(
            "| `{name}` | {} | {:.4} to {:.4} ({:.1} %) | {:.4} to {:.4} ({:.1} %) | {} to {} ({:.1} %) |",
            s.line_sail.k,
            ls.p5,
            ls.p95,
            spread(&ls),
            cs.p5,
            cs.p95,
            spread(&cs),
            thousands(rt.p5.round() as u64),
            thousands(rt.p95.round() as u64),
            spread(&rt)
        ));
        if name == "f111" {
            f111 = Some((ls, rt));
        }
        // The runs that do not sail take one path under the probe.
        if name == "ground" {
            assert!(spread(&ls) < 1e-6 && spread(&rt) < 1e-3, "{name}");
        }
    }
    let (ls, rt) = f111.unwrap();
    // The same ensemble one ulp at a time: courant 0.25 stepped up 30 times.
    let base = case::builtin("f111").unwrap();
    let mut courant = 0.25_f64;
    let ulps: Vec<_> = (0..=30)
        .map(|_| {
            let c = with_overrides(&base, [("solver.courant", format!("{courant:?}").as_str())])
                .unwrap();
            courant = courant.next_up();
            c
        })
        .collect::<Vec<_>>()
        .into_par_iter()
        .map(|c| run(&c).unwrap().summary)
        .collect();
    let range = |f: &dyn Fn(&Summary) -> f64| {
        ulps.iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            })
    };
    let (t_lo, t_hi) = range(&|s| s.peak_riser_tension_lb);
    let (l_lo, l_hi) = range(&|s| s.line_stretch_s.unwrap());
    // The app's probe: the run itself and its 12 reruns, read as the summary reads them.
    let app_probe = |name: &str| -> Vec<Summary> {
        let c = case::builtin(name).unwrap();
        let mut cases = vec![c.clone()];
        cases.extend(probe_cases(&c, PROBES).unwrap());
        cases
            .into_par_iter()
            .map(|c| run(&c).unwrap().summary)
            .collect()
    };
    let f = app_probe("f111");
    let shown = |get: &dyn Fn(&Summary) -> Option<f64>| {
        probe_text(&f.iter().map(get).collect::<Vec<_>>()).0
    };
    let times: Vec<f64> = [
        (|s: &Summary| s.line_stretch_s) as fn(&Summary) -> Option<f64>,
        |s| s.lines_taut_s,
        |s| s.canopy_stretch_s,
        |s| s.canopy_phase_s,
    ]
    .iter()
    .map(
        |get| match spread_of(&f.iter().map(get).collect::<Vec<_>>()) {
            Spread::Relative(r) => 100.0 * r,
            other => panic!("{other:?}"),
        },
    )
    .collect();
    let (times_lo, times_hi) = times
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    // The ground test: the largest range of any figure the summary shows over its 13 runs.
    let g = app_probe("ground");
    let ground_figures: [fn(&Summary) -> Option<f64>; 11] = [
        |s| s.line_stretch_s,
        |s| s.lines_taut_s,
        |s| s.canopy_stretch_s,
        |s| s.canopy_phase_s,
        |s| Some(s.peak_riser_tension_lb),
        |s| s.max_bow,
        |s| s.max_overshoot_ft,
        |s| s.bag_speed_at_line_stretch_ft_s,
        |s| s.loads.raw.line_stretch_snatch.map(|p| p.lb),
        |s| s.loads.raw.canopy_stretch_snatch.map(|p| p.lb),
        |s| s.loads.raw.smallest_margin.map(|m| m.margin),
    ];
    let ground_widest = ground_figures
        .iter()
        .map(
            |get| match spread_of(&g.iter().map(get).collect::<Vec<_>>()) {
                Spread::Relative(r) => 100.0 * r,
                Spread::Absolute(a) => {
                    assert_eq!(a, 0.0, "a figure at 0 stays at 0");
                    0.0
                }
                other => panic!("{other:?}"),
            },
        )
        .fold(0.0, f64::max);
    assert!(g.iter().all(|s| !s.line_sail));
    let mut claims = Section::new(
        "The rounding floor",
        &[
            "linesail montecarlo f111 --spread cases/rounding_probe.ron --n 64 --seed 1   # each built-in case",
            "linesail          # the app: its summary's probe column, the run and 12 reruns",
        ],
    );
    claims.says(format!(
        "The app's probe (the run and 12 reruns) on `f111`: peak riser tension {}, snatch load at line stretch {} and at canopy stretch {}, overshoot {}, the event times {:.1} to {:.1} %, and {} sail.",
        shown(&|s| Some(s.peak_riser_tension_lb)),
        shown(&|s| s.loads.raw.line_stretch_snatch.map(|p| p.lb)),
        shown(&|s| s.loads.raw.canopy_stretch_snatch.map(|p| p.lb)),
        shown(&|s| s.max_overshoot_ft),
        times_lo,
        times_hi,
        probe_sail_text(&f.iter().map(|s| s.line_sail).collect::<Vec<_>>()).0
    ));
    claims.says(format!(
        "The app's probe on `ground`: no figure moves by more than {ground_widest:.0e} %."
    ));
    claims.says(format!(
        "The app's summary shows each figure's range over the 13 runs (\"{}\" for `f111`'s peak riser tension); a range, or a change at 2x nodes or at half the step, past {:.0} % is red",
        shown(&|s| Some(s.peak_riser_tension_lb)),
        linesail::study::rounding::FLAG_CHANGE * 100.0
    ));
    claims.table(&[
        "case",
        "line sail, of 64",
        "line stretch, s (5 to 95 %, and that range over the median)",
        "canopy stretch, s",
        "peak riser tension, lb",
    ]);
    for r in &rows {
        claims.says(r);
    }
    claims.says(format!(
        "The sailing `f111`'s peak riser tension spans {:.0} % of its median between the 5 and 95 % points, its line stretch {:.1} %",
        spread(&rt),
        spread(&ls)
    ));
    claims.says(format!(
        "`f111` with its courant number stepped one ulp at a time, 31 runs: peak riser tension {} to {} lb, line stretch {:.4} to {:.4} s",
        thousands((t_lo / 100.0).round() as u64 * 100),
        thousands((t_hi / 100.0).round() as u64 * 100),
        l_lo,
        l_hi
    ));
    claims.check();
}

/// The rounding probe is a lower bound: on `f111_paper` no 1e-12 change of the step or of
/// an input moves the peak riser tension off the extraction's peak, where a 1e-6 change
/// of the step reaches later, larger snatches (docs/validation/rounding.md).
#[test]
fn the_probe_is_a_lower_bound_figures() {
    use linesail::study::montecarlo::{run_sample, summarise, Sample};
    use linesail::study::spread::parse;
    let c = case::builtin("f111_paper").unwrap();
    let probe = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/rounding_probe.ron"
    ))
    .unwrap();
    // `path` moved by at most `e` of itself, as the probe moves the step.
    let moved = |path: &str, e: f64| {
        let text = format!(
            "Spread(inputs: [(path: \"{path}\", dist: Uniform(lo: {}, hi: {}), relative: true, \
             note: \"probe\")])",
            1.0 - e,
            1.0 + e
        );
        parse(&text, "probe.ron", &c).unwrap()
    };
    let samples = |inputs: &[_], n: usize, seed: u64| -> Vec<Sample> {
        (0..n)
            .into_par_iter()
            .map(|i| run_sample(&c, inputs, seed, i))
            .collect()
    };
    let peak = |s: &Sample| s.item.figure("peak_riser_tension_lb").unwrap();
    // Every sample of every 1e-12 probe, rounded to the pound as the docs write it.
    let mut tiny = samples(&parse(&probe, "rounding_probe.ron", &c).unwrap(), 400, 7);
    for path in ["flight.mach", "flight.aoa_deg", "bag.weight_lb"] {
        tiny.extend(samples(&moved(path, 1e-12), 200, 3));
    }
    let mut tiny: Vec<u64> = tiny.iter().map(|s| peak(s).round() as u64).collect();
    tiny.sort_unstable();
    tiny.dedup();
    let all = match tiny.as_slice() {
        [one] => format!("all gave {}", thousands(*one)),
        _ => format!("gave {} values", tiny.len()),
    };
    let wide = summarise(&samples(&moved("solver.courant", 1e-6), 200, 3));
    let t = wide
        .figures
        .iter()
        .find(|f| f.0 == "peak_riser_tension_lb")
        .unwrap()
        .1
        .unwrap();
    let mut claims = Section::new(
        "The rounding probe is a lower bound",
        &["linesail montecarlo f111_paper --spread cases/rounding_probe.ron --n 400 --seed 7"],
    );
    claims.says(format!(
        "`f111_paper`'s peak riser tension: 400 probe samples (and 200 each with the Mach number, the angle of attack or \
         the bag's weight moved by 1e-12 instead) {all}"
    ));
    claims.says(format!(
        "With the step moved by 1e-6 of itself instead, `f111_paper`'s peak riser tension spans {} to {} lb (5 to 95 %, 200 samples)",
        thousands(t.p5.round() as u64),
        thousands(t.p95.round() as u64)
    ));
    claims.check();
}

/// The figures a page states: decimals (0.181, 1.2e-6), numbers with a thousands
/// separator (40 208) and percentages (25 %), outside code (fenced blocks and inline
/// `code` are commands and inputs) and outside the benchmark tables, whose times come
/// from `cargo bench` with the machine they ran on (between `<!-- benchmarks -->` and
/// `<!-- /benchmarks -->`; docs/performance/speed.md).
pub(crate) fn figures_stated(page: &str) -> Vec<String> {
    let link = regex::Regex::new(r"\]\([^)]*\)").unwrap();
    let mut prose = String::new();
    let (mut fenced, mut bench) = (false, false);
    for line in page.lines() {
        let t = line.trim_start();
        if t.starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if t.starts_with("<!-- benchmarks -->") {
            bench = true;
        }
        if t.starts_with("<!-- /benchmarks -->") {
            bench = false;
        }
        if fenced || bench {
            continue;
        }
        // Inline code and link targets are not figures.
        let mut out = String::new();
        let mut code = false;
        for part in line.split('`') {
            if !code {
                out.push_str(part);
            }
            out.push(' ');
            code = !code;
        }
        prose.push_str(&link.replace_all(&out, "]"));
        prose.push('\n');
    }
    let number = regex::Regex::new(
        r"(?:^|[^\w.])([+-]?(?:\d{1,3}(?: \d{3})+(?:\.\d+)?(?: %)?|\d+\.\d+(?:e[+-]?\d+)?(?: %)?|\d+(?:e[+-]?\d+)? %))",
    )
    .unwrap();
    number
        .captures_iter(&prose)
        .filter(|c| {
            // A version or an address (0.21.14, 127.0.0.1) is not a figure.
            let rest = &prose[c.get(1).unwrap().end()..];
            let mut r = rest.chars();
            !(r.next() == Some('.') && r.next().is_some_and(|d| d.is_ascii_digit()))
        })
        .map(|c| c[1].to_string())
        .collect()
}

/// `s` with every run of white space as one space.
pub(crate) fn collapse(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Whether `figure` appears in `text` as a whole number (not inside a longer one).
pub(crate) fn appears(text: &str, figure: &str) -> bool {
    let bare = figure.trim_start_matches(['+', '-']);
    text.match_indices(bare).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + bare.len()..].chars().next();
        let digitish = |c: Option<char>| c.is_some_and(|c| c.is_ascii_digit() || c == '.');
        // "0.18" must not match inside "0.181"; a sentence's full stop may follow.
        let after_ok = match after {
            Some('.') => !text[i + bare.len() + 1..]
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_digit()),
            a => !digitish(a),
        };
        !digitish(before) && after_ok
    })
}

/// Every figure the README, the guide, the model pages and the rounding floor's page state
/// is in results.md (or in a benchmark block): a stale number fails here, while the
/// sentences are free to change. The refinement and loads studies' pages quote the tables
/// their own scripts write (docs/validation/convergence/, docs/model/loads/), and the
/// performance pages are benchmarks: those are not held here.
#[test]
fn readme_figures_are_in_results() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let results = std::fs::read_to_string(root.join(RESULTS)).unwrap();
    // The measured figures the file quotes beside the model's are in it too.
    let results = collapse(&results);
    let mut missing = Vec::new();
    let mut pages: Vec<String> = [
        "README.md",
        "docs/model/options.md",
        "docs/model/paper.md",
        "docs/model/test.md",
        "docs/model/runaway.md",
        "docs/validation/rounding.md",
    ]
    .map(String::from)
    .to_vec();
    let mut guide: Vec<String> = std::fs::read_dir(root.join("docs/guide"))
        .unwrap()
        .map(|e| format!("docs/guide/{}", e.unwrap().file_name().to_string_lossy()))
        .filter(|p| p.ends_with(".md"))
        .collect();
    guide.sort();
    assert!(guide.len() >= 6, "{guide:?}");
    pages.extend(guide);
    for page in &pages {
        let text = std::fs::read_to_string(root.join(page)).unwrap();
        for f in figures_stated(&text) {
            if !appears(&results, &f) {
                missing.push(format!("{page}: {f}"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "figures stated but not in {RESULTS} (rerun the results tests, or quote the file):\n{}",
        missing.join("\n")
    );
}

/// The file holds exactly the sections its tests make, in order: a section whose test is
/// gone (or renamed) would otherwise stay behind, stale.
#[test]
fn results_file_has_the_sections_in_order() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join(RESULTS)).unwrap();
    let titles: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("## ")).collect();
    assert_eq!(titles, ORDER, "{RESULTS}'s sections");
    assert!(text.starts_with(PREAMBLE), "{RESULTS}'s preamble");
}

#[test]
fn the_figure_reader_finds_what_a_page_states() {
    let page = "Line stretch 0.181 s (+7.6 %), 40 208 lb and 25 % of it; `linesail run --set x=0.5`;\n\
                trunk 0.21.14 on 127.0.0.1;\n\
                see [the file](docs/a_1.5.md).\n```sh\nlinesail map 0.25:4:16\n```\n\
                <!-- benchmarks -->\n| run | 5.02 ms |\n<!-- /benchmarks -->\n1.2e-6 relative, 30 + 20 nodes.";
    assert_eq!(
        figures_stated(page),
        ["0.181", "+7.6 %", "40 208", "25 %", "1.2e-6"]
    );
    assert!(appears("x 0.181 s", "0.181"));
    assert!(appears("ends at 0.18.", "0.18"));
    assert!(!appears("x 0.181 s", "0.18"));
    assert!(!appears("x 10.181 s", "0.181"));
    assert!(appears("a +7.6 % b", "+7.6 %"));
}
