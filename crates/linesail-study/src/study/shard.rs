//! Studies split across machines: shard I of N runs the work items whose index mod N is I
//! and writes a part; a merge of every part reassembles the whole study. A part carries the
//! study's fingerprint (the resolved case, the study's parameters, the linesail version), so
//! that parts of different studies are never mixed.

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Which work items this process runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// This shard, 0..count.
    pub index: usize,
    /// How many shards the study is split into (>= 1).
    pub count: usize,
}

impl Shard {
    /// The whole study in one shard.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Whether item `i` is this shard's.
    pub fn owns(&self, i: usize) -> bool {
        i % self.count == self.index
    }

    /// Parses `I/N` (0 <= I < N).
    pub fn parse(spec: &str) -> Result<Shard, String> {
        let (i, n) = spec
            .split_once('/')
            .ok_or_else(|| format!("`{spec}` is not I/N or auto"))?;
        let index: usize = i
            .trim()
            .parse()
            .map_err(|_| format!("bad shard index `{i}` in `{spec}`: a whole number"))?;
        let count: usize = n
            .trim()
            .parse()
            .map_err(|_| format!("bad shard count `{n}` in `{spec}`: a whole number"))?;
        Shard::new(index, count)
    }

    /// Shard `index` of `count`, checked.
    pub fn new(index: usize, count: usize) -> Result<Shard, String> {
        if count == 0 {
            return Err("the shard count must be at least 1".into());
        }
        if index >= count {
            return Err(format!(
                "shard index {index} must be below the count {count} (0 to {})",
                count - 1
            ));
        }
        Ok(Shard { index, count })
    }

    /// The shard a cluster's job array assigns, read through `var` (the environment):
    /// Slurm's SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (the index counted from
    /// SLURM_ARRAY_TASK_MIN, so `--array=1-8` works), else Kubernetes' JOB_COMPLETION_INDEX
    /// of an Indexed Job with the count given as `shards`.
    pub fn auto(
        var: impl Fn(&str) -> Option<String>,
        shards: Option<usize>,
    ) -> Result<Shard, String> {
        let num = |name: &str| -> Result<Option<usize>, String> {
            match var(name) {
                None => Ok(None),
                Some(v) => v
                    .trim()
                    .parse()
                    .map(Some)
                    .map_err(|_| format!("{name}={v} is not a whole number")),
            }
        };
        if let Some(id) = num("SLURM_ARRAY_TASK_ID")? {
            let count = num("SLURM_ARRAY_TASK_COUNT")?.ok_or(
                "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not (run as a job array, --array=0-N)",
            )?;
            let min = num("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            let index = id.checked_sub(min).ok_or_else(|| {
                format!("SLURM_ARRAY_TASK_ID {id} is below SLURM_ARRAY_TASK_MIN {min}")
            })?;
            if let Some(n) = shards {
                if n != count {
                    return Err(format!(
                        "--shards {n} disagrees with SLURM_ARRAY_TASK_COUNT {count}"
                    ));
                }
            }
            return Shard::new(index, count)
                .map_err(|e| format!("from SLURM_ARRAY_TASK_ID {id}: {e}"));
        }
        if let Some(index) = num("JOB_COMPLETION_INDEX")? {
            let count = shards.ok_or(
                "JOB_COMPLETION_INDEX is set: give the Indexed Job's completions as --shards N",
            )?;
            return Shard::new(index, count)
                .map_err(|e| format!("from JOB_COMPLETION_INDEX {index}: {e}"));
        }
        Err("--shard auto found neither SLURM_ARRAY_TASK_ID (a Slurm job array) nor JOB_COMPLETION_INDEX (a Kubernetes Indexed Job)".into())
    }
}

/// What makes two parts parts of the same study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fingerprint {
    /// The study's kind: `map`, `montecarlo` or `sweep`.
    pub study: String,
    /// The linesail version that ran it.
    pub version: String,
    /// The resolved case, every default filled in.
    pub case: Value,
    /// The study's parameters (axes, metric, spread, seed, ...).
    pub params: Value,
}

impl Fingerprint {
    /// The fingerprint of a study of this linesail.
    pub fn new(study: &str, case: &crate::Case, params: Value) -> Fingerprint {
        Fingerprint {
            study: study.to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            case: serde_json::to_value(case).expect("a case serializes"),
            params,
        }
    }
}

/// A part file: the items one shard ran.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Part {
    /// The study.
    pub fingerprint: Fingerprint,
    /// Which shard wrote it.
    pub shard: Shard,
    /// Items in the whole study.
    pub total: usize,
    /// (index, result) of each item this shard ran, in index order.
    pub items: Vec<(usize, Value)>,
}

/// Most items a study may have, and so a part file may claim: a map's 1000 x 1000 cells, a
/// Monte Carlo's million samples.
pub const MAX_ITEMS: usize = 1_000_000;

/// Checks one part on its own before anything is allocated for it: its shard is one of its
/// count, its total is from 1 to [`MAX_ITEMS`], and its items are in index order, each
/// below the total and owned by its shard.
pub fn check_part(name: &str, p: &Part) -> Result<(), String> {
    Shard::new(p.shard.index, p.shard.count).map_err(|e| format!("{name}: shard: {e}"))?;
    if !(1..=MAX_ITEMS).contains(&p.total) {
        return Err(format!(
            "{name}: total must be from 1 to {MAX_ITEMS} items, got {}",
            p.total
        ));
    }
    let mut last = None;
    for (i, _) in &p.items {
        if *i >= p.total {
            return Err(format!(
                "{name}: item {i} is past the study's {} items",
                p.total
            ));
        }
        if !p.shard.owns(*i) {
            return Err(format!(
                "{name}: item {i} is not shard {}/{}'s (its items are those whose index mod {} is {})",
                p.shard.index, p.shard.count, p.shard.count, p.shard.index
            ));
        }
        if last.is_some_and(|l| *i <= l) {
            return Err(format!("{name}: item {i} is out of index order"));
        }
        last = Some(*i);
    }
    Ok(())
}

/// Reassembles the items of every part, in index order. Refuses a part that does not hold
/// together ([`check_part`]), parts of different studies, an item in two parts and missing
/// items, naming them.
pub fn merge(parts: &[(String, Part)]) -> Result<(Fingerprint, Vec<Value>), String> {
    let Some((first_name, first)) = parts.first() else {
        return Err("no part files given".into());
    };
    for (name, p) in parts {
        check_part(name, p)?;
    }
    for (name, p) in &parts[1..] {
        let (a, b) = (&first.fingerprint, &p.fingerprint);
        let field = if a.study != b.study {
            Some(format!("study ({} against {})", b.study, a.study))
        } else if a.version != b.version {
            Some(format!(
                "linesail version ({} against {})",
                b.version, a.version
            ))
        } else if a.case != b.case {
            Some("case".to_string())
        } else if a.params != b.params {
            Some("study parameters".to_string())
        } else if p.total != first.total {
            Some(format!("item count ({} against {})", p.total, first.total))
        } else {
            None
        };
        if let Some(field) = field {
            return Err(format!(
                "{name} is a part of a different study than {first_name}: its {field} differs"
            ));
        }
    }
    let mut slots: Vec<Option<(usize, Value)>> = vec![None; first.total];
    for (k, (name, p)) in parts.iter().enumerate() {
        for (i, v) in &p.items {
            let Some(slot) = slots.get_mut(*i) else {
                return Err(format!(
                    "{name}: item {i} is past the study's {} items",
                    first.total
                ));
            };
            if let Some((other, _)) = slot {
                return Err(format!(
                    "item {i} is in both {} and {name}: a shard was run twice or with another shard count",
                    parts[*other].0
                ));
            }
            *slot = Some((k, v.clone()));
        }
    }
    let missing: Vec<usize> = (0..first.total).filter(|&i| slots[i].is_none()).collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(20).map(|i| i.to_string()).collect();
        let more = if missing.len() > 20 {
            format!(" and {} more", missing.len() - 20)
        } else {
            String::new()
        };
        let count = first.shard.count;
        let shards: std::collections::BTreeSet<usize> = missing.iter().map(|i| i % count).collect();
        return Err(format!(
            "{} of {} items are missing: {}{more} (shards {} of {count} by the first part's count)",
            missing.len(),
            first.total,
            shown.join(", "),
            shards
                .iter()
                .map(|s| format!("{s}/{count}"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    Ok((
        first.fingerprint.clone(),
        slots.into_iter().map(|s| s.expect("checked").1).collect(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |k| pairs.iter().find(|p| p.0 == k).map(|p| p.1.to_string())
    }

    #[test]
    fn shards_parse_and_partition() {
        let s = Shard::parse("1/4").unwrap();
        assert_eq!(
            (0..10).filter(|&i| s.owns(i)).collect::<Vec<_>>(),
            [1, 5, 9]
        );
        assert!(Shard::parse("4/4").unwrap_err().contains("0 to 3"));
        assert!(Shard::parse("0/0").is_err());
        assert!(Shard::parse("a/2").is_err());
        assert!(Shard::parse("2").is_err());
    }

    #[test]
    fn auto_reads_slurm_and_kubernetes() {
        let slurm = [
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
        ];
        assert_eq!(
            Shard::auto(env(&slurm), None).unwrap(),
            Shard { index: 3, count: 8 }
        );
        let from_one = [
            ("SLURM_ARRAY_TASK_ID", "8"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
        ];
        assert_eq!(Shard::auto(env(&from_one), None).unwrap().index, 7);
        let k8s = [("JOB_COMPLETION_INDEX", "2")];
        assert_eq!(
            Shard::auto(env(&k8s), Some(4)).unwrap(),
            Shard { index: 2, count: 4 }
        );
        assert!(Shard::auto(env(&k8s), None)
            .unwrap_err()
            .contains("--shards"));
        assert!(Shard::auto(env(&k8s), Some(2)).is_err());
        assert!(Shard::auto(env(&[]), Some(2))
            .unwrap_err()
            .contains("neither"));
    }

    fn part(index: usize, count: usize, total: usize, seed: u64) -> (String, Part) {
        let case = crate::case::builtin("ground").unwrap();
        let shard = Shard { index, count };
        (
            format!("p{index}.json"),
            Part {
                fingerprint: Fingerprint::new("map", &case, json!({"seed": seed})),
                shard,
                total,
                items: (0..total)
                    .filter(|&i| shard.owns(i))
                    .map(|i| (i, json!(i)))
                    .collect(),
            },
        )
    }

    #[test]
    fn merge_reassembles_and_refuses_what_does_not_fit() {
        let parts: Vec<_> = (0..3).map(|i| part(i, 3, 10, 1)).collect();
        let (_, items) = merge(&parts).unwrap();
        assert_eq!(items, (0..10).map(|i| json!(i)).collect::<Vec<_>>());
        let e = merge(&[part(0, 3, 10, 1), part(1, 3, 10, 2)]).unwrap_err();
        assert!(e.contains("p1.json") && e.contains("parameters"), "{e}");
        let e = merge(&[part(0, 3, 10, 1), part(0, 3, 10, 1)]).unwrap_err();
        assert!(e.contains("item 0 is in both"), "{e}");
        let mut bad = part(0, 3, 10, 1);
        bad.1.shard.count = 0;
        assert!(merge(&[bad])
            .unwrap_err()
            .contains("shard count must be at least 1"));
        let mut bad = part(0, 1, 10, 1);
        bad.1.total = 0;
        bad.1.items.clear();
        assert!(merge(&[bad]).unwrap_err().contains("total must be from 1"));
        let mut bad = part(0, 1, 10, 1);
        bad.1.total = usize::MAX;
        assert!(merge(&[bad])
            .unwrap_err()
            .contains("total must be from 1 to 1000000"));
        let mut bad = part(1, 3, 10, 1);
        bad.1.items[0].0 = 2;
        assert!(merge(&[bad]).unwrap_err().contains("not shard 1/3's"));
        let e = merge(&[part(0, 3, 10, 1), part(2, 3, 10, 1)]).unwrap_err();
        assert!(
            e.contains("3 of 10 items are missing: 1, 4, 7") && e.contains("1/3"),
            "{e}"
        );
    }
}
