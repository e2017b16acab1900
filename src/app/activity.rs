//! The status line's account of what the app is doing: the run, its 2x and dt/2 checks,
//! the rounding probe, the map, in the order the stepper does them, with progress where
//! it is known.

use super::live::LiveRun;

/// What the app is doing.
#[derive(Debug, Clone, PartialEq)]
pub struct Activity {
    /// In words.
    pub text: String,
    /// How far along, 0 to 1, where that is known.
    pub progress: Option<f32>,
    /// Whether anything is under way.
    pub busy: bool,
}

/// A run estimated past this (at the reference rate) shows its estimate, s.
pub const LONG_RUN_S: f64 = 2.0;

fn busy(text: impl Into<String>, progress: Option<f32>) -> Activity {
    Activity {
        text: text.into(),
        progress,
        busy: true,
    }
}

/// What the app is doing now for `live` and (if the Map panel is open) the map's cells in
/// and of all.
pub fn activity(live: &LiveRun, map: Option<(usize, usize)>) -> Activity {
    if live.error.is_some() {
        return Activity {
            text: "the run failed (see the status line)".into(),
            progress: None,
            busy: false,
        };
    }
    if live.running() {
        let f = live.fraction.clamp(0.0, 1.0);
        // A long run says how long it should take in all, as the command line's bar does.
        let estimate = live
            .estimate_s
            .filter(|&s| s > LONG_RUN_S)
            .map(|s| format!(", at most {} in all", crate::model::work::duration(s)))
            .unwrap_or_default();
        return busy(
            format!("running the case: {:.0} % of its time{estimate}", 100.0 * f),
            Some(f as f32),
        );
    }
    let probe = format!(
        "rounding probe: {} reruns, the step moved by at most 1e-12 of itself",
        crate::study::rounding::PROBES
    );
    let step = [
        (
            live.check.is_none(),
            "2x check: the case at twice the nodes".to_string(),
        ),
        (
            live.check_step.is_none(),
            "dt/2 check: the case at half the step".to_string(),
        ),
        (live.probe.is_none(), probe),
    ];
    if let Some((_, what)) = step.into_iter().find(|(pending, _)| *pending) {
        return busy(what, None);
    }
    match map {
        Some((done, all)) if done < all => busy(
            format!("map: {done} of {all} cells"),
            Some(done as f32 / all.max(1) as f32),
        ),
        _ => Activity {
            text: "idle: the run and its checks are in".into(),
            progress: None,
            busy: false,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::runner::{FrameStepper, Stepper};
    use web_time::Duration;

    #[test]
    fn it_names_each_job_in_the_stepper_s_order_then_idles() {
        let case = crate::case::builtin("ground").unwrap();
        let mut live = LiveRun::new(1, case.clone());
        let mut stepper = FrameStepper::new(Duration::from_millis(1));
        stepper.start(1, case);
        let mut seen: Vec<String> = Vec::new();
        let mut progress = Vec::new();
        for _ in 0..100_000 {
            for u in stepper.poll() {
                live.absorb(u);
            }
            let a = activity(&live, None);
            let head = a.text.split(':').next().unwrap().to_string();
            if seen.last() != Some(&head) {
                seen.push(head);
            }
            if let Some(p) = a.progress {
                progress.push(p);
            }
            if !a.busy {
                break;
            }
        }
        assert_eq!(
            seen,
            [
                "running the case",
                "2x check",
                "dt/2 check",
                "rounding probe",
                "idle"
            ]
        );
        assert!(
            progress.windows(2).all(|w| w[0] <= w[1]),
            "progress only grows"
        );
        // The map comes last, with its cells.
        let a = activity(&live, Some((10, 99)));
        assert_eq!(a.text, "map: 10 of 99 cells");
        assert_eq!(a.progress, Some(10.0 / 99.0));
        assert!(!activity(&live, Some((99, 99))).busy);
    }

    #[test]
    fn a_long_run_shows_its_estimate_and_a_short_one_does_not() {
        let short = LiveRun::new(1, crate::case::builtin("ground").unwrap());
        let a = activity(&short, None);
        assert_eq!(a.text, "running the case: 0 % of its time");
        // f111 at 1000 line nodes to t_end: 1.7e9 node-steps, at most 17 s at the
        // reference rate (the run ends at canopy stretch, in about 5 s).
        let c = crate::case::with_overrides(
            &crate::case::builtin("f111").unwrap(),
            [("lines.nodes", "1000")],
        )
        .unwrap();
        let mut long = LiveRun::new(1, c);
        long.fraction = 0.25;
        let a = activity(&long, None);
        assert_eq!(
            a.text,
            "running the case: 25 % of its time, at most 17 s in all"
        );
        assert_eq!(a.progress, Some(0.25));
    }
}
