//! Monte Carlo dispersions: a case run over draws of its uncertain inputs. Sample i's
//! random stream is derived from the seed and i alone, so the samples are the same whatever
//! the thread count or sharding.

use super::spread::Resolved;
use super::stats::{describe, wilson, Describe, Proportion};
use super::Item;
use crate::case::{with_overrides, Case};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// Most samples one study may have.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The figures a Monte Carlo summary describes.
pub const DESCRIBED: [&str; 5] = [
    "line_stretch_s",
    "canopy_stretch_s",
    "canopy_phase_s",
    "peak_riser_tension_lb",
    "max_overshoot_ft",
];

/// The random stream of sample `index`: ChaCha8 keyed by the seed, on stream `index`.
pub fn stream(seed: u64, index: usize) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index as u64);
    rng
}

/// The inputs of sample `index`, one per spread entry, in the spread's order.
pub fn draw(inputs: &[Resolved], seed: u64, index: usize) -> Result<Vec<f64>, String> {
    let mut rng = stream(seed, index);
    inputs.iter().map(|r| r.draw(&mut rng)).collect()
}

/// One sample: its drawn inputs and its run.
#[derive(Debug, Clone, PartialEq, serde::Deserialize, Serialize)]
pub struct Sample {
    /// The drawn value of each input, in the spread's order (empty if the draw failed).
    pub inputs: Vec<f64>,
    /// The run.
    pub item: Item,
}

/// The drawn inputs of sample `index` and its case: `case` with each input set to its draw
/// (written as the CSV and a `--set` would write it).
pub fn sample_case(
    case: &Case,
    inputs: &[Resolved],
    seed: u64,
    index: usize,
) -> Result<(Vec<f64>, Case), (Vec<f64>, String)> {
    let values = draw(inputs, seed, index).map_err(|e| (Vec::new(), e))?;
    let texts: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
    match with_overrides(
        case,
        inputs
            .iter()
            .zip(&texts)
            .map(|(r, t)| (r.path.as_str(), t.as_str())),
    ) {
        Ok(c) => Ok((values, c)),
        Err(e) => Err((values, e.to_string())),
    }
}

/// Draws and runs sample `index` of `case`.
pub fn run_sample(case: &Case, inputs: &[Resolved], seed: u64, index: usize) -> Sample {
    match sample_case(case, inputs, seed, index) {
        Ok((inputs, c)) => Sample {
            inputs,
            item: Item::run(&c),
        },
        Err((inputs, e)) => Sample {
            inputs,
            item: Item::failed(e),
        },
    }
}

/// What a Monte Carlo study found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct McSummary {
    /// Samples run.
    pub samples: usize,
    /// Samples whose run failed (they count in no figure).
    pub failed: usize,
    /// Each figure of [`DESCRIBED`], over the samples that reached it.
    pub figures: Vec<(String, Option<Describe>)>,
    /// Probability of line sail, over the samples that ran, with its 95 % interval.
    pub line_sail: Proportion,
}

/// Summarises `samples`.
pub fn summarise(samples: &[Sample]) -> McSummary {
    let ran: Vec<&Item> = samples
        .iter()
        .map(|s| &s.item)
        .filter(|i| i.error.is_none())
        .collect();
    let figures = DESCRIBED
        .iter()
        .map(|k| {
            let vals: Vec<f64> = ran.iter().filter_map(|i| i.figure(k)).collect();
            (k.to_string(), describe(&vals))
        })
        .collect();
    McSummary {
        samples: samples.len(),
        failed: samples.len() - ran.len(),
        figures,
        line_sail: wilson(ran.iter().filter(|i| i.line_sail).count(), ran.len()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sample_depends_on_the_seed_and_its_index_only() {
        let case = crate::case::builtin("f111").unwrap();
        let inputs = super::super::spread::parse(
            r#"Spread(inputs: [(path: "flight.aoa_deg", dist: Uniform(lo: 10.0, hi: 30.0)), (path: "pilot.cds_scale", dist: Normal(sd: 0.1), relative: true, truncate: (lo: 0.5, hi: 1.5))])"#,
            "s.ron",
            &case,
        )
        .unwrap();
        let a = draw(&inputs, 7, 3).unwrap();
        assert_eq!(a, draw(&inputs, 7, 3).unwrap());
        assert_ne!(a, draw(&inputs, 7, 4).unwrap());
        assert_ne!(a, draw(&inputs, 8, 3).unwrap());
        assert!((10.0..=30.0).contains(&a[0]) && (0.5..=1.5).contains(&a[1]));
        // The uniform's draws spread over its range: 2000 of them have about its mean and sd.
        let xs: Vec<f64> = (0..2000).map(|i| draw(&inputs, 1, i).unwrap()[0]).collect();
        let d = describe(&xs).unwrap();
        assert!((d.mean - 20.0).abs() < 0.5, "{}", d.mean);
        assert!((d.sd - 20.0 / 12f64.sqrt()).abs() < 0.3, "{}", d.sd);
    }
}
