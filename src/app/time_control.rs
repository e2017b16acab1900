//! Time control of the timeline: what time is shown, whether it plays, how fast, whether it
//! loops. The UI only sends [`TimeCommand`]s; this state is tested without any UI.

use serde::{Deserialize, Serialize};

/// Slowest and fastest playback, as a fraction of real time.
pub const SPEED_RANGE: (f64, f64) = (0.01, 2.0);

/// What the UI can ask of the timeline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TimeCommand {
    /// Start playing (from the start if at the end and not looping).
    Play,
    /// Stop playing.
    Pause,
    /// Play if paused, pause if playing.
    TogglePlay,
    /// Show this time, s (clamped to the recorded span).
    SetTime(f64),
    /// Move by this many samples (negative: back).
    Step(i64),
    /// Show the first sample.
    Start,
    /// Show the last sample.
    End,
    /// Playback speed, fraction of real time (clamped to [`SPEED_RANGE`]).
    SetSpeed(f64),
    /// Loop at the end.
    SetLoop(bool),
    /// The scrub bar is held: playback pauses until it is let go.
    BeginScrub,
    /// The scrub bar is let go.
    EndScrub,
}

/// The timeline's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeControl {
    /// Time shown, s.
    pub t_s: f64,
    /// Playing.
    pub playing: bool,
    /// Playback speed, fraction of real time. Default 0.1.
    pub speed: f64,
    /// Loop at the end. Default true.
    pub looping: bool,
    /// The scrub bar is held.
    #[serde(skip)]
    pub scrubbing: bool,
    /// Whether play resumes after the scrub.
    #[serde(skip)]
    resume_after_scrub: bool,
}

impl Default for TimeControl {
    fn default() -> Self {
        Self {
            t_s: 0.0,
            playing: false,
            speed: 0.1,
            looping: true,
            scrubbing: false,
            resume_after_scrub: false,
        }
    }
}

impl TimeControl {
    /// Applies a command; `samples` are the recorded sample times, increasing.
    pub fn apply(&mut self, cmd: TimeCommand, samples: &[f64]) {
        let (start, end) = span(samples);
        match cmd {
            TimeCommand::Play => {
                if self.t_s >= end && !self.looping {
                    self.t_s = start;
                }
                self.playing = true;
            }
            TimeCommand::Pause => self.playing = false,
            TimeCommand::TogglePlay => {
                let cmd = if self.playing {
                    TimeCommand::Pause
                } else {
                    TimeCommand::Play
                };
                self.apply(cmd, samples);
            }
            TimeCommand::SetTime(t) => self.t_s = t.clamp(start, end),
            TimeCommand::Step(n) => {
                self.playing = false;
                if samples.is_empty() {
                    return;
                }
                let i = nearest(samples, self.t_s) as i64 + n;
                self.t_s = samples[i.clamp(0, samples.len() as i64 - 1) as usize];
            }
            TimeCommand::Start => self.t_s = start,
            TimeCommand::End => self.t_s = end,
            TimeCommand::SetSpeed(s) => {
                self.speed = if s.is_finite() {
                    s.clamp(SPEED_RANGE.0, SPEED_RANGE.1)
                } else {
                    self.speed
                }
            }
            TimeCommand::SetLoop(on) => self.looping = on,
            TimeCommand::BeginScrub => {
                if !self.scrubbing {
                    self.resume_after_scrub = self.playing;
                    self.playing = false;
                    self.scrubbing = true;
                }
            }
            TimeCommand::EndScrub => {
                if self.scrubbing {
                    self.scrubbing = false;
                    self.playing = self.resume_after_scrub;
                }
            }
        }
    }

    /// Advances playback by `real_dt_s` seconds of wall time. At the end it loops to the
    /// start, or stops there. A paused time is left alone, even past the samples recorded so
    /// far: a run that is still arriving will reach it.
    pub fn tick(&mut self, real_dt_s: f64, samples: &[f64]) {
        let (start, end) = span(samples);
        if !self.playing || self.scrubbing || end <= start {
            return;
        }
        let t = self.t_s + real_dt_s.max(0.0) * self.speed;
        if t <= end {
            self.t_s = t;
        } else if self.looping {
            self.t_s = start + (t - end) % (end - start);
        } else {
            self.t_s = end;
            self.playing = false;
        }
    }
}

fn span(samples: &[f64]) -> (f64, f64) {
    match (samples.first(), samples.last()) {
        (Some(&a), Some(&b)) => (a, b),
        _ => (0.0, 0.0),
    }
}

fn nearest(samples: &[f64], t: f64) -> usize {
    let i = samples.partition_point(|&s| s < t);
    if i == 0 {
        0
    } else if i == samples.len() || t - samples[i - 1] <= samples[i] - t {
        i - 1
    } else {
        i
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use TimeCommand::*;

    fn samples() -> Vec<f64> {
        (0..=10).map(|i| i as f64 * 0.01).collect()
    }

    #[test]
    fn play_advances_at_the_chosen_speed_and_loops() {
        let s = samples();
        let mut tc = TimeControl::default();
        tc.apply(SetSpeed(0.5), &s);
        tc.apply(Play, &s);
        tc.tick(0.1, &s);
        assert!((tc.t_s - 0.05).abs() < 1e-12);
        tc.tick(0.14, &s); // 0.05 + 0.07 = 0.12: wraps to 0.02
        assert!((tc.t_s - 0.02).abs() < 1e-12, "{}", tc.t_s);
        assert!(tc.playing);
    }

    #[test]
    fn without_loop_playback_stops_at_the_end_and_play_restarts() {
        let s = samples();
        let mut tc = TimeControl::default();
        tc.apply(SetLoop(false), &s);
        tc.apply(SetSpeed(1.0), &s);
        tc.apply(Play, &s);
        tc.tick(1.0, &s);
        assert_eq!(tc.t_s, 0.1);
        assert!(!tc.playing);
        tc.apply(Play, &s);
        assert_eq!(tc.t_s, 0.0);
        assert!(tc.playing);
    }

    #[test]
    fn steps_move_by_samples_and_clamp() {
        let s = samples();
        let mut tc = TimeControl::default();
        tc.apply(SetTime(0.031), &s);
        tc.apply(Step(1), &s);
        assert_eq!(tc.t_s, 0.04);
        tc.apply(Step(-100), &s);
        assert_eq!(tc.t_s, 0.0);
        tc.apply(End, &s);
        assert_eq!(tc.t_s, 0.1);
        tc.apply(Start, &s);
        assert_eq!(tc.t_s, 0.0);
        tc.apply(SetTime(5.0), &s);
        assert_eq!(tc.t_s, 0.1);
    }

    #[test]
    fn speed_is_clamped() {
        let s = samples();
        let mut tc = TimeControl::default();
        tc.apply(SetSpeed(100.0), &s);
        assert_eq!(tc.speed, 2.0);
        tc.apply(SetSpeed(0.0), &s);
        assert_eq!(tc.speed, 0.01);
        tc.apply(SetSpeed(f64::NAN), &s);
        assert_eq!(tc.speed, 0.01);
    }

    #[test]
    fn scrubbing_pauses_and_resumes() {
        let s = samples();
        let mut tc = TimeControl::default();
        tc.apply(Play, &s);
        tc.apply(BeginScrub, &s);
        tc.apply(SetTime(0.07), &s);
        tc.tick(1.0, &s);
        assert_eq!(tc.t_s, 0.07, "no playback while scrubbing");
        tc.apply(EndScrub, &s);
        assert!(tc.playing);
        tc.apply(TogglePlay, &s);
        assert!(!tc.playing);
    }

    #[test]
    fn a_paused_time_waits_for_a_growing_timeline() {
        let mut tc = TimeControl::default();
        tc.apply(SetTime(0.05), &samples());
        tc.tick(0.5, &[0.0, 0.01]);
        assert_eq!(tc.t_s, 0.05);
    }
}
