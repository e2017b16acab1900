//! The deployment drawn as SVG on the CPU, for a build without the renderer: the chain in
//! the forebody's frame as the app's view draws it, line nodes as "+", canopy nodes as
//! circles, the bag and the pilot parachute, one or several instants overlaid.

use super::html::escape;
use crate::measured::Measured;
use crate::sim::{Outcome, Sample};
use glam::DVec2;
use std::fmt::Write;

/// The drawing's width, in its own units (the page scales it).
const WIDTH: f64 = 720.0;
/// Its height at most and at least: a chain lying flat is padded to the least.
const HEIGHT: [f64; 2] = [240.0, 560.0];
/// Space around what is drawn, as a fraction of its larger side.
const MARGIN: f64 = 0.06;

/// The instants' colours, earliest first: dark blue to orange, as the view's overlay ramp.
fn ramp(i: usize, n: usize) -> String {
    let f = if n > 1 {
        i as f64 / (n - 1) as f64
    } else {
        0.0
    };
    let (a, b) = ([11.0, 60.0, 140.0], [214.0, 96.0, 20.0]);
    let c: Vec<u8> = (0..3)
        .map(|k| (a[k] + (b[k] - a[k]) * f).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// What one instant puts on the drawing, in the forebody frame, ft.
struct Drawn {
    t_s: f64,
    chain: Vec<DVec2>,
    line_nodes: usize,
    bag: Vec<DVec2>,
    pilot: Option<DVec2>,
}

fn drawn(s: &Sample, line_nodes: usize) -> Drawn {
    let rel = |p: DVec2| p - s.forebody_pos;
    let mut chain = vec![DVec2::ZERO];
    chain.extend(s.nodes.iter().map(|&p| rel(p)));
    let bag_c = rel(s.bag_pos);
    let (bag, pilot) = match &s.bag_body {
        Some(b) => {
            let axis = DVec2::from_angle(b.angle_rad);
            let across = axis.perp() * (0.5 * b.diameter_ft);
            let (m, k) = (b.mouth(bag_c), b.back(bag_c));
            (
                vec![m - across, k - across, k + across, m + across],
                Some(rel(b.pilot_pos)),
            )
        }
        None => {
            let r = 0.4;
            (
                vec![
                    bag_c + DVec2::new(-r, -r),
                    bag_c + DVec2::new(r, -r),
                    bag_c + DVec2::new(r, r),
                    bag_c + DVec2::new(-r, r),
                ],
                None,
            )
        }
    };
    chain.push(bag_c);
    Drawn {
        t_s: s.t_s,
        chain,
        line_nodes,
        bag,
        pilot,
    }
}

/// The run at `times` (each drawn at the sample nearest to it), overlaid, framed on what
/// is drawn, with the film's points where `data` has frames at those instants.
pub fn svg(out: &Outcome, times: &[f64], title: &str, data: Option<&Measured>) -> String {
    let line_nodes = out.summary.line_nodes;
    let shown: Vec<Drawn> = times
        .iter()
        .filter_map(|&t| out.timeline.nearest(t))
        .map(|s| drawn(s, line_nodes))
        .collect();
    // The film's points of the frames at exactly the instants asked.
    let film: Vec<DVec2> = data
        .map(|d| {
            d.frames
                .iter()
                .filter(|f| times.contains(&f.t_s))
                .flat_map(|f| f.points.iter().map(|p| DVec2::new(p.x_ft, p.y_ft)))
                .collect()
        })
        .unwrap_or_default();
    let all = shown
        .iter()
        .flat_map(|d| d.chain.iter().chain(&d.bag).chain(d.pilot.iter()))
        .chain(&film);
    let frame = Frame::around(all);
    let (height, scale) = (frame.height, frame.scale);
    let px = |p: DVec2| frame.px(p);
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg viewBox=\"0 0 {WIDTH} {height:.2}\" width=\"{WIDTH}\" height=\"{height:.2}\" role=\"img\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"11\"><title>{}</title>",
        escape(title)
    );
    let _ = writeln!(
        o,
        "<rect x=\"0\" y=\"0\" width=\"{WIDTH}\" height=\"{height:.2}\" fill=\"#ffffff\" stroke=\"#bbbbbb\"/>"
    );
    // A 1 ft scale bar's worth: the round length nearest a sixth of the width.
    let bar_ft = super::chart::nice_step(WIDTH / scale, 6.0);
    let _ = writeln!(
        o,
        "<line x1=\"12\" y1=\"{y:.2}\" x2=\"{x2:.2}\" y2=\"{y:.2}\" stroke=\"#333\" stroke-width=\"2\"/><text x=\"12\" y=\"{ty:.2}\">{bar_ft} ft</text>",
        y = height - 12.0,
        x2 = 12.0 + bar_ft * scale,
        ty = height - 18.0
    );
    let (fx, fy) = px(DVec2::ZERO);
    // The label on the side with room: the forebody usually sits at the right edge.
    let (lx, anchor) = if fx > 0.8 * WIDTH {
        (fx - 7.0, "end")
    } else {
        (fx + 7.0, "start")
    };
    let _ = writeln!(
        o,
        "<circle cx=\"{fx:.2}\" cy=\"{fy:.2}\" r=\"5\" fill=\"#333\"/><text x=\"{lx:.2}\" y=\"{:.2}\" text-anchor=\"{anchor}\">forebody</text>",
        fy + 16.0
    );
    let n = shown.len();
    let mut labels: Vec<(f64, f64, f64)> = Vec::new();
    for (i, d) in shown.iter().enumerate() {
        instant(&mut o, d, &ramp(i, n), &frame, &mut labels);
    }
    for &p in &film {
        let (x, y) = px(p);
        let _ = writeln!(
            o,
            "<path d=\"M{:.2} {:.2}L{:.2} {:.2}M{:.2} {:.2}L{:.2} {:.2}\" stroke=\"#000\" stroke-width=\"1.2\"/>",
            x - 3.0,
            y - 3.0,
            x + 3.0,
            y + 3.0,
            x - 3.0,
            y + 3.0,
            x + 3.0,
            y - 3.0
        );
    }
    o.push_str("</svg>\n");
    o
}

/// The drawing's window, ft, and its scale, points per ft: what is drawn with a margin,
/// the width fixed and the height kept within the page's bounds (a taller drawing is
/// fitted to the height and centred across).
struct Frame {
    lo: DVec2,
    hi: DVec2,
    scale: f64,
    height: f64,
}

impl Frame {
    fn around<'a>(all: impl Iterator<Item = &'a DVec2>) -> Self {
        let (mut lo, mut hi) = (DVec2::splat(f64::MAX), DVec2::splat(f64::MIN));
        for &p in all {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        if lo.x > hi.x {
            (lo, hi) = (DVec2::splat(-1.0), DVec2::splat(1.0));
        }
        let span = (hi - lo).max_element().max(1.0);
        lo -= DVec2::splat(MARGIN * span);
        hi += DVec2::splat(MARGIN * span);
        let scale = WIDTH / (hi.x - lo.x);
        let mut height = (hi.y - lo.y) * scale;
        if height > HEIGHT[1] {
            // Taller than the page allows: fit the height, centre the width.
            let s2 = HEIGHT[1] / (hi.y - lo.y);
            let extra = (WIDTH / s2 - (hi.x - lo.x)) / 2.0;
            lo.x -= extra;
            hi.x += extra;
            height = HEIGHT[1];
        } else if height < HEIGHT[0] {
            let extra = (HEIGHT[0] / scale - (hi.y - lo.y)) / 2.0;
            lo.y -= extra;
            hi.y += extra;
            height = HEIGHT[0];
        }
        let scale = WIDTH / (hi.x - lo.x);
        Self {
            lo,
            hi,
            scale,
            height,
        }
    }

    /// Where `p` (ft) is on the drawing, points from its top left.
    fn px(&self, p: DVec2) -> (f64, f64) {
        (
            ((p.x - self.lo.x) * self.scale),
            (self.hi.y - p.y) * self.scale,
        )
    }
}

/// One instant in its colour `c`: the chain with its "+" line nodes and canopy circles,
/// the bag, the pilot on its bridle, and its time above the bag unless that would overlap
/// a label already placed (`labels`: each placed label's x, y and width).
fn instant(o: &mut String, d: &Drawn, c: &str, frame: &Frame, labels: &mut Vec<(f64, f64, f64)>) {
    let px = |p: DVec2| frame.px(p);
    // An SVG points list of `ps` on the drawing.
    let points = |ps: &[DVec2]| {
        ps.iter()
            .map(|&p| {
                let (x, y) = px(p);
                format!("{x:.2},{y:.2}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let _ = writeln!(
        o,
        "<g stroke=\"{c}\" fill=\"none\"><polyline points=\"{}\" stroke-width=\"1\"/>",
        points(&d.chain)
    );
    // Nodes 1..=k (the chain's first point is the attach point, its last the bag).
    for (j, &p) in d.chain[1..d.chain.len() - 1].iter().enumerate() {
        let (x, y) = px(p);
        if j < d.line_nodes {
            let _ = write!(
                o,
                "<path d=\"M{:.2} {y:.2}H{:.2}M{x:.2} {:.2}V{:.2}\" stroke-width=\"1.2\"/>",
                x - 3.5,
                x + 3.5,
                y - 3.5,
                y + 3.5
            );
        } else {
            let _ = write!(
                o,
                "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"3.5\" stroke-width=\"1.2\"/>"
            );
        }
    }
    let _ = write!(
        o,
        "\n<polygon points=\"{}\" stroke-width=\"1.6\" fill=\"{c}\" fill-opacity=\"0.15\"/>",
        points(&d.bag)
    );
    if let Some(p) = d.pilot {
        let (x, y) = px(p);
        let back = d.bag[1].midpoint(d.bag[2]);
        let (bx, by) = px(back);
        let _ = write!(
            o,
            "<line x1=\"{bx:.2}\" y1=\"{by:.2}\" x2=\"{x:.2}\" y2=\"{y:.2}\" stroke-width=\"0.8\"/><circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"6\" stroke-width=\"1.4\"/>"
        );
    }
    let top = d
        .bag
        .iter()
        .map(|&p| px(p))
        .fold((f64::MAX, f64::MAX), |a, b| (a.0.min(b.0), a.1.min(b.1)));
    o.push_str("</g>\n");
    // A time label above its bag, left out where it would overlap one already placed
    // (many instants close together: every instant keeps its colour).
    let text = format!("{:.3} s", d.t_s);
    let (x, y) = (top.0, (top.1 - 4.0).max(11.0));
    let w = 6.6 * text.len() as f64;
    if !labels
        .iter()
        .any(|&(lx, ly, lw): &(f64, f64, f64)| x < lx + lw && lx < x + w && (y - ly).abs() < 12.0)
    {
        labels.push((x, y, w));
        let _ = writeln!(
            o,
            "<text x=\"{x:.2}\" y=\"{y:.2}\" fill=\"{c}\">{text}</text>"
        );
    }
}
