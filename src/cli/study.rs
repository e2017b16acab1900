//! `linesail converge` and `linesail sweep`: several runs of one case, in parallel.

use super::{classify, load, CaseArgs, Failure};
use linesail::study::{self, Variant, FIGURES};
use linesail::{Case, Summary};
use rayon::prelude::*;
use serde_json::json;

fn run_all(variants: &[Variant]) -> Result<Vec<Summary>, Failure> {
    variants
        .par_iter()
        .map(|v| {
            linesail::run(&v.case)
                .map(|o| o.summary)
                .map_err(|e| match classify(e) {
                    Failure::Run(e) => Failure::Run(e.context(v.label.clone())),
                    other => other,
                })
        })
        .collect()
}

fn fmt(v: Option<f64>) -> String {
    v.map_or("-".into(), |x| {
        if x.abs() >= 100.0 {
            format!("{x:.1}")
        } else {
            format!("{x:.4}")
        }
    })
}

pub fn converge(args: &CaseArgs, as_json: bool) -> Result<(), Failure> {
    let case: Case = load::load_case(&args.case, &args.set).map_err(Failure::input)?;
    let base_dt = linesail::model::Model::new(&case)
        .map_err(Failure::input)?
        .dt_s;
    let variants = study::refinement_variants(&case, base_dt).map_err(Failure::input)?;
    let sums = run_all(&variants)?;
    if as_json {
        let rows: Vec<_> = variants
            .iter()
            .zip(&sums)
            .map(|(v, s)| {
                let mut o = serde_json::Map::new();
                o.insert("variant".into(), json!(v.label));
                o.insert("line_nodes".into(), json!(s.line_nodes));
                o.insert("canopy_nodes".into(), json!(s.canopy_nodes));
                o.insert("dt_s".into(), json!(s.dt_s));
                for f in FIGURES {
                    o.insert(f.key.into(), json!((f.get)(s)));
                }
                serde_json::Value::Object(o)
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&rows).expect("json"));
        return Ok(());
    }
    println!("{}: refinement study", case.name);
    print!("  {:<34}", "figure");
    for v in &variants {
        print!(" {:>14}", v.label);
    }
    println!("   largest change");
    print!("  {:<34}", "dt, s");
    for s in &sums {
        print!(" {:>14.3e}", s.dt_s);
    }
    println!();
    for f in FIGURES {
        print!("  {:<34}", format!("{} ({})", f.key, f.unit));
        let base = (f.get)(&sums[0]);
        let mut worst: Option<f64> = None;
        for s in &sums {
            let v = (f.get)(s);
            print!(" {:>14}", fmt(v));
            if let (Some(b), Some(x)) = (base, v) {
                if b != 0.0 {
                    let rel = (x - b) / b.abs() * 100.0;
                    worst =
                        Some(worst.map_or(rel, |w: f64| if rel.abs() > w.abs() { rel } else { w }));
                }
            }
        }
        println!("   {}", worst.map_or("-".into(), |w| format!("{w:+.1} %")));
    }
    Ok(())
}

pub fn sweep(args: &CaseArgs, vary: &(String, String), as_json: bool) -> Result<(), Failure> {
    let case: Case = load::load_case(&args.case, &args.set).map_err(Failure::input)?;
    let values = study::sweep_values(&vary.1)
        .map_err(|e| Failure::input(anyhow::anyhow!("--vary {}={}: {e}", vary.0, vary.1)))?;
    let variants = study::sweep_variants(&case, &vary.0, &values).map_err(Failure::input)?;
    let sums = run_all(&variants)?;
    if as_json {
        let rows: Vec<_> = values
            .iter()
            .zip(&sums)
            .map(|(v, s)| {
                let mut o = serde_json::Map::new();
                o.insert(vary.0.clone(), json!(v));
                o.insert("line_sail".into(), json!(s.line_sail));
                for f in FIGURES {
                    o.insert(f.key.into(), json!((f.get)(s)));
                }
                serde_json::Value::Object(o)
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&rows).expect("json"));
        return Ok(());
    }
    println!("{}: sweep of {}", case.name, vary.0);
    print!("  {:>12}", vary.0.rsplit('.').next().unwrap_or(&vary.0));
    for f in FIGURES {
        print!(
            " {:>14}",
            f.key.trim_end_matches("_ft_s").trim_end_matches("_s")
        );
    }
    println!("  line sail");
    for (v, s) in values.iter().zip(&sums) {
        print!("  {v:>12}");
        for f in FIGURES {
            print!(" {:>14}", fmt((f.get)(s)));
        }
        println!("  {}", if s.line_sail { "yes" } else { "no" });
    }
    Ok(())
}
