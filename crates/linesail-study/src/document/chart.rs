//! Charts drawn for the page as SVG: lines over a grid with ticks at round steps, a key,
//! and marks at the run's events. Drawn from numbers alone, with no GPU and no font
//! metrics beyond a fixed estimate, so that a headless build draws the same chart.

use super::html::escape;
use std::fmt::Write;

/// Width and height of every chart's drawing, in its own units (the page scales it).
pub const SIZE: [f64; 2] = [720.0, 300.0];
const LEFT: f64 = 70.0;
const RIGHT: f64 = 16.0;
const TOP: f64 = 34.0;
const BOTTOM: f64 = 46.0;

/// The colours of a chart's lines, in order (distinct in print and for the common colour
/// blindnesses).
pub const COLOURS: [&str; 6] = [
    "#0b5fa5", "#d1495b", "#2a9d3a", "#7b4bb3", "#e08a00", "#555555",
];

/// One line of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Its name in the key.
    pub name: String,
    /// Its points (x, y) in the axes' units; a `None` breaks the line.
    pub points: Vec<Option<(f64, f64)>>,
    /// Drawn dashed.
    pub dashed: bool,
    /// Drawn as steps, level to the next point (a value per segment along the chain).
    pub steps: bool,
}

/// A chart: title, axis labels, its lines and its vertical marks.
#[derive(Debug, Clone, Default)]
pub struct Chart {
    /// The title above the chart.
    pub title: String,
    /// The x axis' label with its unit.
    pub x_label: String,
    /// The y axis' label with its unit.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Vertical marks at these x values, each with its label (the run's events).
    pub marks: Vec<(f64, String)>,
    /// The y axis starts at 0 however the data lie.
    pub from_zero: bool,
}

/// A round step (1, 2 or 5 times a power of ten) that cuts `span` into about `parts`.
pub fn nice_step(span: f64, parts: f64) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    round_step(span / parts)
}

/// The smallest round number (1, 2 or 5 times a power of ten) at or above `raw` (> 0): the
/// view's axes take their ticks from it too.
pub fn round_step(raw: f64) -> f64 {
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let k = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    k * p
}

/// Decimals that show every tick of `step` apart.
fn tick_decimals(step: f64) -> usize {
    if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()).max(0.0) as usize
    }
}

/// The ticks of an axis over lo..hi: the range widened to whole steps, and each tick.
fn ticks(lo: f64, hi: f64) -> (f64, f64, Vec<f64>, usize) {
    let (lo, hi) = if hi > lo {
        (lo, hi)
    } else if lo == 0.0 {
        (0.0, 1.0)
    } else {
        (lo - lo.abs() * 0.1, hi + lo.abs() * 0.1)
    };
    let step = nice_step(hi - lo, 5.0);
    let a = (lo / step).floor() * step;
    let b = (hi / step).ceil() * step;
    let n = ((b - a) / step).round() as usize;
    let t = (0..=n).map(|i| a + i as f64 * step).collect();
    (a, b, t, tick_decimals(step))
}

/// Where the chart's plot area is and what it spans: data to page units.
struct Frame {
    /// The axes' ends after rounding to ticks, data units.
    x: (f64, f64),
    y: (f64, f64),
    /// The plot area's width and height, px.
    pw: f64,
    ph: f64,
}

impl Frame {
    fn sx(&self, x: f64) -> f64 {
        LEFT + (x - self.x.0) / (self.x.1 - self.x.0) * self.pw
    }

    fn sy(&self, y: f64) -> f64 {
        TOP + self.ph - (y - self.y.0) / (self.y.1 - self.y.0) * self.ph
    }
}

impl Chart {
    /// The chart as an `<svg>` element sized to the page's width.
    pub fn svg(&self) -> String {
        let [w, h] = SIZE;
        let pts = || self.series.iter().flat_map(|s| s.points.iter().flatten());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in pts() {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
        if x0 > x1 {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if self.from_zero {
            y0 = y0.min(0.0);
        }
        let (xa, xb, xt, xd) = ticks(x0, x1);
        let (ya, yb, yt, yd) = ticks(y0, y1);
        let f = Frame {
            x: (xa, xb),
            y: (ya, yb),
            pw: w - LEFT - RIGHT,
            ph: h - TOP - BOTTOM,
        };
        let mut o = String::new();
        let _ = writeln!(
            o,
            "<svg viewBox=\"0 0 {w} {h}\" width=\"{w}\" height=\"{h}\" role=\"img\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\"><title>{}</title>",
            escape(&self.title)
        );
        let _ = writeln!(
            o,
            "<text x=\"{LEFT}\" y=\"16\" font-size=\"14\" font-weight=\"bold\">{}</text>",
            escape(&self.title)
        );
        self.axes(&mut o, &f, (&xt, xd), (&yt, yd));
        self.event_marks(&mut o, &f);
        self.lines(&mut o, &f);
        self.key(&mut o, &f);
        o.push_str("</svg>\n");
        o
    }

    /// The grid and its ticks (`xd`, `yd` decimals), the frame, and the axes' labels.
    fn axes(
        &self,
        o: &mut String,
        f: &Frame,
        (xt, xd): (&[f64], usize),
        (yt, yd): (&[f64], usize),
    ) {
        let [_, h] = SIZE;
        let (pw, ph) = (f.pw, f.ph);
        for &x in xt {
            let px = f.sx(x);
            let _ = writeln!(
                o,
                "<line x1=\"{px:.2}\" y1=\"{TOP}\" x2=\"{px:.2}\" y2=\"{:.2}\" stroke=\"#e3e3e3\" stroke-width=\"1\"/><text x=\"{px:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{x:.xd$}</text>",
                TOP + ph,
                TOP + ph + 16.0
            );
        }
        for &y in yt {
            let py = f.sy(y);
            let _ = writeln!(
                o,
                "<line x1=\"{LEFT}\" y1=\"{py:.2}\" x2=\"{:.2}\" y2=\"{py:.2}\" stroke=\"#e3e3e3\" stroke-width=\"1\"/><text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"end\">{y:.yd$}</text>",
                LEFT + pw,
                LEFT - 6.0,
                py + 4.0
            );
        }
        let _ = writeln!(
            o,
            "<rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#444\" stroke-width=\"1\"/>"
        );
        let _ = writeln!(
            o,
            "<text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{}</text>",
            LEFT + pw / 2.0,
            h - 8.0,
            escape(&self.x_label)
        );
        let _ = writeln!(
            o,
            "<text transform=\"translate(14 {:.2}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
            TOP + ph / 2.0,
            escape(&self.y_label)
        );
    }

    /// Event marks, labelled along the top edge inside the frame: right of the mark, or
    /// left of it in the frame's last quarter.
    fn event_marks(&self, o: &mut String, f: &Frame) {
        for (i, (x, label)) in self.marks.iter().enumerate() {
            if !(f.x.0..=f.x.1).contains(x) {
                continue;
            }
            let px = f.sx(*x);
            let (tx, anchor) = if px > LEFT + 0.75 * f.pw {
                (px - 3.0, "end")
            } else {
                (px + 3.0, "start")
            };
            let _ = writeln!(
                o,
                "<line x1=\"{px:.2}\" y1=\"{TOP}\" x2=\"{px:.2}\" y2=\"{:.2}\" stroke=\"#999\" stroke-dasharray=\"2 3\"/><text x=\"{tx:.2}\" y=\"{:.2}\" font-size=\"10\" fill=\"#555\" text-anchor=\"{anchor}\">{}</text>",
                TOP + f.ph,
                TOP + 12.0 + 12.0 * (i % 2) as f64,
                escape(label)
            );
        }
    }

    /// The series' lines, a polyline per unbroken run of points.
    fn lines(&self, o: &mut String, f: &Frame) {
        for (i, s) in self.series.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let dash = if s.dashed {
                " stroke-dasharray=\"6 4\""
            } else {
                ""
            };
            for run in s.points.split(Option::is_none) {
                let run: Vec<(f64, f64)> = run.iter().flatten().copied().collect();
                if run.is_empty() {
                    continue;
                }
                let mut d = String::new();
                for (j, &(x, y)) in run.iter().enumerate() {
                    if s.steps && j > 0 {
                        let _ = write!(d, "{:.2},{:.2} ", f.sx(x), f.sy(run[j - 1].1));
                    }
                    let _ = write!(d, "{:.2},{:.2} ", f.sx(x), f.sy(y));
                }
                let _ = writeln!(
                    o,
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.6\"{dash}/>",
                    d.trim_end()
                );
            }
        }
    }

    /// The key, above the frame on the title's line, right-aligned, one entry per line.
    fn key(&self, o: &mut String, f: &Frame) {
        let mut kx = LEFT + f.pw;
        for (i, s) in self.series.iter().enumerate().rev() {
            let colour = COLOURS[i % COLOURS.len()];
            kx -= s.name.chars().count() as f64 * 6.6 + 34.0;
            let dash = if s.dashed {
                " stroke-dasharray=\"6 4\""
            } else {
                ""
            };
            let _ = writeln!(
                o,
                "<line x1=\"{kx:.2}\" y1=\"12\" x2=\"{:.2}\" y2=\"12\" stroke=\"{colour}\" stroke-width=\"2\"{dash}/><text x=\"{:.2}\" y=\"16\">{}</text>",
                kx + 22.0,
                kx + 28.0,
                escape(&s.name)
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_one_two_or_five_times_a_power_of_ten() {
        assert_eq!(nice_step(0.3, 5.0), 0.1);
        assert_eq!(nice_step(90_000.0, 5.0), 20_000.0);
        assert_eq!(nice_step(7.0, 5.0), 2.0);
        assert_eq!(nice_step(1.0, 5.0), 0.2);
        assert_eq!(tick_decimals(0.05), 2);
        assert_eq!(tick_decimals(20_000.0), 0);
    }

    #[test]
    fn a_chart_spans_its_data_in_whole_steps() {
        let (a, b, t, d) = ticks(0.013, 0.284);
        assert_eq!((a, d), (0.0, 1));
        assert!((b - 0.3).abs() < 1e-12);
        assert_eq!(t.len(), 4);
    }
}
