//! A recorded run: steps a [`Simulation`] to its end, samples it into a [`Timeline`] and
//! keeps the figures a report needs.

use super::loads::{LoadRecorder, Loads};
use super::measures::{measure, shape, Measures, Shape};
use super::simulation::{Deployment, Simulation};
use super::timeline::{Event, EventKind, Sample, Timeline};
use crate::case::Case;
use crate::error::{CaseError, Error, SimError};
use serde::Serialize;

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum End {
    /// The vent left the bag.
    CanopyStretch,
    /// `solver.t_end_s` came first.
    TEnd,
}

/// The figures of a finished run (MODEL.md section 7).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Time of line stretch, s (`None` if not reached).
    pub line_stretch_s: Option<f64>,
    /// Time the first canopy node (n_L + 1) left the bag, s: the lines are taut enough to
    /// pull on the canopy. With line sail this comes well after `line_stretch_s`, because
    /// sailing lines pull themselves out of the bag before they are stretched.
    pub lines_taut_s: Option<f64>,
    /// Time of canopy stretch, s (`None` if not reached).
    pub canopy_stretch_s: Option<f64>,
    /// Canopy stretch minus line stretch, s.
    pub canopy_phase_s: Option<f64>,
    /// How the run ended.
    pub end: End,
    /// Peak riser (segment 0) tension before canopy stretch, lb.
    pub peak_riser_tension_lb: f64,
    /// When the riser tension peaked, s.
    pub peak_riser_tension_t_s: f64,
    /// Peak tension of each segment 0..M-1, lb.
    pub peak_tension_lb: Vec<f64>,
    /// `bag.model: body`: the bridle's peak tension before canopy stretch, lb, and when
    /// (`None` for a point bag).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_bridle_tension: Option<super::Peak>,
    /// Largest bow (over s_L) before line stretch.
    pub max_bow: Option<f64>,
    /// When the bow was largest, s.
    pub max_bow_t_s: Option<f64>,
    /// Largest overshoot past the bag before line stretch, ft.
    pub max_overshoot_ft: Option<f64>,
    /// When the overshoot was largest, s.
    pub max_overshoot_t_s: Option<f64>,
    /// The overshoot exceeded `line_sail_threshold_ft`: the lines looped past the bag.
    pub line_sail: bool,
    /// The overshoot that counts as line sail, ft (default s_L / 30).
    pub line_sail_threshold_ft: f64,
    /// One line segment s0_L, ft.
    pub line_segment_ft: f64,
    /// Shape of the lines at line stretch: tortuosity, zigzag and slack (the resolution
    /// diagnostics).
    pub shape_at_line_stretch: Option<Shape>,
    /// Bag speed relative to the forebody at line stretch, ft/s.
    pub bag_speed_at_line_stretch_ft_s: Option<f64>,
    /// Bag speed relative to the forebody at canopy stretch, ft/s.
    pub bag_speed_at_canopy_stretch_ft_s: Option<f64>,
    /// Separation speed along the chord at line stretch, ft/s.
    pub separation_speed_at_line_stretch_ft_s: Option<f64>,
    /// Separation speed along the chord at canopy stretch, ft/s.
    pub separation_speed_at_canopy_stretch_ft_s: Option<f64>,
    /// Largest speed of any body relative to the forebody during the run (the loads' run-on
    /// past canopy stretch included), ft/s.
    pub max_relative_speed_ft_s: f64,
    /// The runaway guard's bound on that speed, ft/s.
    pub runaway_bound_ft_s: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// The time step over the fastest segment's wave transit time.
    pub courant: f64,
    /// Steps taken to the end of the deployment (canopy stretch or t_end), not counting
    /// the run-on past canopy stretch that the loads' snatch window needs.
    pub steps: u64,
    /// Line segment count n_L.
    pub line_nodes: usize,
    /// Canopy segment count n_C.
    pub canopy_nodes: usize,
    /// Number of tie breaks.
    pub tie_breaks: usize,
    /// Every event.
    pub events: Vec<Event>,
    /// The loads: snatch loads after line stretch and canopy stretch, the tension envelope
    /// and its margins, raw and through the telemetry filter.
    pub loads: Loads,
}

/// What a run keeps between steps besides the timeline.
#[derive(Debug, Clone)]
struct Tracker {
    peak_riser: (f64, f64),
    peak_bridle: Option<(f64, f64)>,
    peak_tension: Vec<f64>,
    max_bow: Option<(f64, f64)>,
    max_overshoot: Option<(f64, f64)>,
    line_stretch: Option<(f64, f64, f64)>,
    lines_taut: Option<f64>,
    canopy_stretch: Option<(f64, f64, f64)>,
    shape_at_line_stretch: Option<Shape>,
    next_mark: u64,
    /// Steps of the deployment (the run-on past canopy stretch not counted).
    deploy_steps: u64,
}

/// A run in progress. Advance it in chunks with [`Run::advance`] (a thread or a frame budget
/// decides how many steps), read the timeline as it grows, and take the summary at the end.
#[derive(Debug, Clone)]
pub struct Run {
    case: Case,
    sim: Simulation,
    timeline: Timeline,
    tracker: Tracker,
    loads: LoadRecorder,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The case that was run.
    pub case: Case,
    /// Its recorded history.
    pub timeline: Timeline,
    /// Its figures.
    pub summary: Summary,
}

/// Runs a case start to end.
///
/// ```
/// let case = linesail_core::case::builtin("ground").unwrap();
/// let out = linesail_core::run(&case).unwrap();
/// assert!(out.summary.canopy_stretch_s.is_some());
/// println!("line stretch at {:.3} s", out.summary.line_stretch_s.unwrap());
/// ```
pub fn run(case: &Case) -> Result<Outcome, Error> {
    let mut r = Run::new(case)?;
    while !r.is_finished() {
        r.advance(u64::MAX)?;
    }
    Ok(r.into_outcome())
}

impl Run {
    /// A run of `case` at t = 0 with its first sample recorded.
    pub fn new(case: &Case) -> Result<Self, CaseError> {
        let sim = Simulation::new(case)?;
        let segments = sim.model().m;
        let loads = LoadRecorder::new(sim.model());
        let mut r = Self {
            case: case.clone(),
            sim,
            timeline: Timeline::default(),
            tracker: Tracker {
                peak_riser: (0.0, 0.0),
                peak_bridle: None,
                peak_tension: vec![0.0; segments],
                max_bow: None,
                max_overshoot: None,
                line_stretch: None,
                lines_taut: None,
                canopy_stretch: None,
                shape_at_line_stretch: None,
                next_mark: 1,
                deploy_steps: 0,
            },
            loads,
        };
        let m = r.measures();
        r.record(&m);
        Ok(r)
    }

    /// The case being run.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The simulation being stepped.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The timeline recorded so far.
    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    /// Whether the run has ended: the deployment, and after canopy stretch the run-on that
    /// fills the snatch window.
    pub fn is_finished(&self) -> bool {
        self.sim.is_finished() && !self.running_on()
    }

    /// Past canopy stretch with run-on steps still to take.
    fn running_on(&self) -> bool {
        self.loads
            .steps_past_canopy_stretch()
            .is_some_and(|n| (n as u64) < self.sim.model().run_on_steps)
    }

    /// Fraction of the way to t_end (a run may end sooner at canopy stretch).
    pub fn progress(&self) -> f64 {
        self.sim.state().step as f64 / self.sim.model().max_steps as f64
    }

    /// Takes up to `max_steps` steps; returns how many were taken.
    pub fn advance(&mut self, max_steps: u64) -> Result<u64, SimError> {
        let mut n = 0;
        while n < max_steps && !self.is_finished() {
            n += 1;
            if self.sim.is_finished() {
                self.sim.step_on()?;
                self.loads.record(self.sim.tensions());
                continue;
            }
            let dep = self.sim.step()?;
            self.loads.record(self.sim.tensions());
            self.tracker.deploy_steps += 1;
            self.after_step(dep);
        }
        Ok(n)
    }

    fn measures(&self) -> Measures {
        let st = self.sim.state();
        let model = self.sim.model();
        let mut m = measure(
            (st.forebody_pos(), st.forebody_vel()),
            (st.bag_pos, st.bag_vel),
            st.deployed_nodes(),
            model.n_lines,
            model.line_length_ft,
            model.deploy_dir,
        );
        // A body bag's separation is measured to its mouth, where the lines end: the point
        // MODEL.md's point bag stands for, so it reads as the paper's and the film's do. Bow
        // and overshoot stay measured from its centre (docs/model/bag.md).
        if model.bag_body.is_some() {
            let (p, v) = st.mouth(model);
            let chord = p - st.forebody_pos();
            m.separation_ft = chord.length();
            let u = chord.try_normalize().unwrap_or(model.deploy_dir);
            m.separation_speed_ft_s = (v - st.forebody_vel()).dot(u);
        }
        m
    }

    fn after_step(&mut self, dep: Option<Deployment>) {
        let t = self.sim.state().t_s;
        let model = self.sim.model();
        let (n_lines, m, interval) = (model.n_lines, model.m, model.sample_interval_s);
        let tensions = self.sim.tensions();
        let bridle = self.sim.bridle_tension_lb();
        let tr = &mut self.tracker;
        // Every step's tensions come from its start, before any canopy stretch it ends in.
        if tensions[0] > tr.peak_riser.0 {
            tr.peak_riser = (tensions[0], t);
        }
        if let Some(b) = bridle.filter(|&b| tr.peak_bridle.is_none_or(|(p, _)| b > p)) {
            tr.peak_bridle = Some((b, t));
        }
        // A select, not f64::max: the same largest value for the finite tensions a step
        // gives (the step fails before a NaN reaches here), and it runs packed.
        for (peak, &ti) in tr.peak_tension.iter_mut().zip(tensions) {
            *peak = if ti > *peak { ti } else { *peak };
        }
        let before_line_stretch = tr.line_stretch.is_none();
        let mut event = false;
        if let Some(d) = dep {
            event = true;
            let ev = |kind| Event {
                t_s: t,
                kind,
                node: d.node,
                tension_lb: d.tension_lb,
            };
            self.timeline.events.push(ev(EventKind::Deploy));
            if let Some(tie_lb) = d.tie_lb {
                self.timeline
                    .events
                    .push(ev(EventKind::TieBreak { tie_lb }));
            }
            if d.node == n_lines {
                self.timeline.events.push(ev(EventKind::LineStretch));
                self.loads.mark_line_stretch();
            }
            if d.node == m {
                self.timeline.events.push(ev(EventKind::CanopyStretch));
                self.loads.mark_canopy_stretch();
            }
        }
        let mark_t = self.tracker.next_mark as f64 * interval;
        let sample_due = t >= mark_t - 1e-9 * self.sim.model().dt_s;
        let finished = self.sim.is_finished();
        // The sail measures are tracked every step until line stretch, and at samples after.
        if !(before_line_stretch || sample_due || event || finished) {
            return;
        }
        let ms = self.measures();
        let tr = &mut self.tracker;
        if before_line_stretch {
            if let Some(b) = ms.bow {
                if tr.max_bow.is_none_or(|(mb, _)| b > mb) {
                    tr.max_bow = Some((b, t));
                }
            }
            if let Some(o) = ms.overshoot_ft {
                if tr.max_overshoot.is_none_or(|(mo, _)| o > mo) {
                    tr.max_overshoot = Some((o, t));
                }
            }
        }
        if let Some(d) = dep {
            let st = self.sim.state();
            let rel = (st.bag_vel - st.forebody_vel()).length();
            let at = Some((t, rel, ms.separation_speed_ft_s));
            if d.node == n_lines {
                tr.line_stretch = at;
            }
            if d.node == n_lines + 1 {
                tr.lines_taut = Some(t);
            }
            if d.node == m {
                tr.canopy_stretch = at;
            }
        }
        if sample_due || event || finished {
            if sample_due {
                // Saturating: an interval of 1e-307 s puts t / interval past u64, and then
                // every step is a sample (the timeline's size is bounded by the steps).
                tr.next_mark = ((t / interval + 1e-9).floor() as u64).saturating_add(1);
            }
            self.record(&ms);
            if dep.is_some_and(|d| d.node == n_lines) {
                let sample = self.timeline.samples.last().expect("just recorded");
                self.tracker.shape_at_line_stretch = sample.shape;
            }
        }
    }

    fn record(&mut self, ms: &Measures) {
        let st = self.sim.state();
        let model = self.sim.model();
        self.timeline.samples.push(Sample {
            t_s: st.t_s,
            deployed: st.deployed,
            forebody_pos: st.forebody_pos(),
            forebody_vel: st.forebody_vel(),
            bag_pos: st.bag_pos,
            bag_vel: st.bag_vel,
            bag_mass_slug: st.bag_mass_slug,
            nodes: st.deployed_nodes().to_vec(),
            tensions_lb: self.sim.tensions().to_vec(),
            separation_ft: ms.separation_ft,
            separation_speed_ft_s: ms.separation_speed_ft_s,
            bow: ms.bow,
            overshoot_ft: ms.overshoot_ft,
            shape: shape(
                st.forebody_pos(),
                st.deployed_nodes(),
                model.n_lines,
                model.line_segment_ft(),
            ),
            riser_tension_filtered_lb: None,
            bag_body: self.sim.bridle_tension_lb().and_then(|tension| {
                let b = model.bag_body?;
                Some(super::timeline::BagPose {
                    angle_rad: st.bag_angle_rad,
                    length_ft: b.length_ft(st.bag_mass_slug),
                    diameter_ft: b.diameter_ft,
                    pilot_pos: st.pilot_pos,
                    bridle_tension_lb: tension,
                })
            }),
            node_vels: st.vel[1..=st.deployed].to_vec(),
            pilot_vel: (!st.bag_released).then_some(match model.bag_body {
                Some(_) => st.pilot_vel,
                None => st.bag_vel,
            }),
        });
    }

    /// The summary of the run so far (final once [`Run::is_finished`]).
    pub fn summary(&self) -> Summary {
        let tr = &self.tracker;
        let model = self.sim.model();
        let line = tr.line_stretch;
        let canopy = tr.canopy_stretch;
        let s0 = model.line_segment_ft();
        Summary {
            line_stretch_s: line.map(|x| x.0),
            lines_taut_s: tr.lines_taut,
            canopy_stretch_s: canopy.map(|x| x.0),
            canopy_phase_s: line.zip(canopy).map(|(l, c)| c.0 - l.0),
            end: if self.sim.canopy_stretched() {
                End::CanopyStretch
            } else {
                End::TEnd
            },
            peak_riser_tension_lb: tr.peak_riser.0,
            peak_riser_tension_t_s: tr.peak_riser.1,
            peak_tension_lb: tr.peak_tension.clone(),
            peak_bridle_tension: tr.peak_bridle.map(|(lb, t_s)| super::Peak { lb, t_s }),
            max_bow: tr.max_bow.map(|x| x.0),
            max_bow_t_s: tr.max_bow.map(|x| x.1),
            max_overshoot_ft: tr.max_overshoot.map(|x| x.0),
            max_overshoot_t_s: tr.max_overshoot.map(|x| x.1),
            line_sail: tr
                .max_overshoot
                .is_some_and(|x| x.0 > model.line_sail_threshold_ft),
            line_sail_threshold_ft: model.line_sail_threshold_ft,
            line_segment_ft: s0,
            shape_at_line_stretch: tr.shape_at_line_stretch,
            bag_speed_at_line_stretch_ft_s: line.map(|x| x.1),
            bag_speed_at_canopy_stretch_ft_s: canopy.map(|x| x.1),
            separation_speed_at_line_stretch_ft_s: line.map(|x| x.2),
            separation_speed_at_canopy_stretch_ft_s: canopy.map(|x| x.2),
            max_relative_speed_ft_s: self.sim.max_relative_speed_ft_s(),
            runaway_bound_ft_s: model.runaway_speed_ft_s,
            dt_s: model.dt_s,
            courant: model.courant,
            steps: tr.deploy_steps,
            line_nodes: model.n_lines,
            canopy_nodes: model.n_canopy,
            tie_breaks: self
                .timeline
                .events
                .iter()
                .filter(|e| matches!(e.kind, EventKind::TieBreak { .. }))
                .count(),
            events: self.timeline.events.clone(),
            loads: self.loads.loads(model, &tr.peak_tension),
        }
    }

    /// The timeline with the filtered riser tension filled in at every sample (once the
    /// run is over; the filter runs over the whole record).
    fn finished_timeline(&self, mut timeline: Timeline) -> Timeline {
        if self.is_finished() {
            let times: Vec<f64> = timeline.samples.iter().map(|s| s.t_s).collect();
            if let Some(f) = self.loads.filtered_riser_at(self.sim.model(), &times) {
                for (s, v) in timeline.samples.iter_mut().zip(f) {
                    s.riser_tension_filtered_lb = Some(v);
                }
            }
        }
        timeline
    }

    /// A copy of the run's case, timeline and summary (the simulation state stays behind).
    pub fn outcome(&self) -> Outcome {
        Outcome {
            case: self.case.clone(),
            timeline: self.finished_timeline(self.timeline.clone()),
            summary: self.summary(),
        }
    }

    /// The finished run's case, timeline and summary.
    pub fn into_outcome(mut self) -> Outcome {
        let summary = self.summary();
        let recorded = std::mem::take(&mut self.timeline);
        let timeline = self.finished_timeline(recorded);
        Outcome {
            case: self.case,
            timeline,
            summary,
        }
    }
}
