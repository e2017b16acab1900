//! The deployment view as an egui widget: axes, grid, legend and labels through egui's
//! painter, markers and segments through the wgpu callback. The desktop app and the
//! off-screen renderer both call [`show`], so they draw the same picture.

use super::axes;
use super::frame::{Mapping, ViewBox};
use super::framing::Follow;
use super::gpu::{
    BackgroundCallback, DeploymentCallback, Instances, MarkerInstance, MarkerKind, SegmentInstance,
};
use super::scene::Scene;
use eframe::egui::{
    self, pos2, vec2, Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, StrokeKind, Ui,
};
use glam::DVec2;
use std::sync::Arc;

/// Margins around the plot area, points: left (y tick labels), right, top (title), bottom.
const MARGIN: [f32; 4] = [52.0, 14.0, 30.0, 38.0];
/// Marker sizes, points.
const NODE_PT: f32 = 7.0;
const BAG_PT: f32 = 11.0;
/// The mouth of a body bag, points.
const MOUTH_PT: f32 = 5.0;
const PILOT_PT: f32 = 13.0;

/// The view's accessible name (screen readers, UI tests).
pub const VIEW_LABEL: &str = "Deployment view";

/// What the user has done to the view.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ViewControl {
    /// An explicit view box (after a pan, a zoom or a double-click, or given on the command
    /// line); `None` fits.
    pub view_box: Option<ViewBox>,
    /// What "fit" shows: this box, or (`None`) the scene's own content. The app fits the
    /// whole run so that the picture holds still while the time moves.
    pub fit: Option<ViewBox>,
    /// What the view keeps in view at each instant (default: nothing, the box stays).
    pub follow: Follow,
    /// The bag inset's magnification over the view (`None`: no inset; the app offers 2 to
    /// 16, default 4).
    pub inset: Option<f64>,
    /// What colours the chain's segments (default: each instant's colour).
    pub colour: ChainColour,
}

/// What colours the chain's segments.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum ChainColour {
    /// Each instant's colour.
    #[default]
    Instant,
    /// Segment tension on viridis from 0 to the largest so far (up to the time shown),
    /// with a colour bar.
    Tension,
    /// Segment strain likewise (the segment paying out of the bag, whose rest length the
    /// sample does not keep, grey).
    Strain,
}

impl ChainColour {
    /// Every colouring, in the order menus list them.
    pub const ALL: [ChainColour; 3] = [
        ChainColour::Instant,
        ChainColour::Tension,
        ChainColour::Strain,
    ];

    /// Its name in the app and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ChainColour::Instant => "instant",
            ChainColour::Tension => "tension",
            ChainColour::Strain => "strain",
        }
    }

    /// The colouring named `s`.
    pub fn parse(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| format!("`{s}` is not a colouring: instant, tension or strain"))
    }

    /// The value of segment `i` of `inst` that it colours by, over its top (`None`:
    /// the instant's colour; NaN: no value).
    fn fraction(self, scene: &Scene, inst: &super::scene::Instant, i: usize) -> Option<f64> {
        let (value, top) = match self {
            ChainColour::Instant => return None,
            ChainColour::Tension => (inst.tensions_lb.get(i).copied(), scene.peak_tension_lb),
            ChainColour::Strain => (
                inst.strain(i, scene.n_lines, scene.segment_s0_ft),
                scene.peak_strain,
            ),
        };
        Some(match value {
            Some(v) if top > 0.0 => v.max(0.0) / top,
            _ => f64::NAN,
        })
    }
}

/// The bag inset's size as a fraction of the plot area's width and height.
pub const INSET_FRACTION: f32 = 0.3;

/// Colour of instant `i` of `n`: one dark colour alone, else a ramp from blue to orange.
pub fn instant_color(i: usize, n: usize) -> [f32; 4] {
    const RAMP: [[f32; 3]; 4] = [
        [0.05, 0.12, 0.55],
        [0.45, 0.10, 0.62],
        [0.82, 0.16, 0.30],
        [0.93, 0.50, 0.05],
    ];
    if n <= 1 {
        return [0.05, 0.10, 0.40, 1.0];
    }
    let f = i as f32 / (n - 1) as f32 * (RAMP.len() - 1) as f32;
    let lo = (f.floor() as usize).min(RAMP.len() - 2);
    let w = f - lo as f32;
    let c = |k: usize| RAMP[lo][k] + w * (RAMP[lo + 1][k] - RAMP[lo][k]);
    [c(0), c(1), c(2), 1.0]
}

fn color32(c: [f32; 4]) -> Color32 {
    let b = |x: f32| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
    Color32::from_rgba_unmultiplied(b(c[0]), b(c[1]), b(c[2]), b(c[3]))
}

fn faded(c: [f32; 4], alpha: f32) -> [f32; 4] {
    [c[0], c[1], c[2], c[3] * alpha]
}

/// The GPU instances of a scene under a mapping. `alpha` fades the whole scene (a pinned
/// baseline is drawn at reduced alpha under the live run); `colour` colours the chain's
/// segments.
pub fn instances(
    scene: &Scene,
    mapping: &Mapping,
    alpha: f32,
    colour: ChainColour,
    out: &mut Instances,
) {
    let pen = Pen {
        center: mapping.center,
    };
    // The forebody: a capsule of its diameter in ft, from the attach point to the nose.
    out.segments.push(SegmentInstance {
        width: scene.forebody_diameter_ft as f32,
        width_in_ft: 1.0,
        ..pen.seg(
            DVec2::ZERO,
            scene.forebody_nose(),
            0.0,
            0.0,
            faded([0.35, 0.37, 0.40, 1.0], alpha),
        )
    });
    let n = scene.instants.len();
    for (i, inst) in scene.instants.iter().enumerate() {
        let c = faded(instant_color(i, n), alpha);
        instant_instances(&pen, scene, inst, c, (colour, alpha), out);
    }
    out.markers.push(pen.mark(
        DVec2::ZERO,
        5.0,
        MarkerKind::Disc,
        0.0,
        faded([0.1, 0.1, 0.1, 1.0], alpha),
    ));
}

/// Makes instances at positions relative to the mapping's centre (f32 keeps the
/// resolution there, ft).
struct Pen {
    center: DVec2,
}

impl Pen {
    fn rel(&self, p: DVec2) -> [f32; 2] {
        let d = p - self.center;
        [d.x as f32, d.y as f32]
    }

    /// A segment from `a` to `b`, `width` points wide, dashed every `dash` points (0: solid).
    fn seg(&self, a: DVec2, b: DVec2, width: f32, dash: f32, color: [f32; 4]) -> SegmentInstance {
        SegmentInstance {
            a: self.rel(a),
            b: self.rel(b),
            width,
            width_in_ft: 0.0,
            dash_pt: dash,
            color,
        }
    }

    /// A marker at `p`, `size` points.
    fn mark(
        &self,
        p: DVec2,
        size: f32,
        kind: MarkerKind,
        fill: f32,
        color: [f32; 4],
    ) -> MarkerInstance {
        MarkerInstance {
            pos: self.rel(p),
            size_pt: size,
            kind: kind as u32,
            fill,
            color,
        }
    }
}

/// One instant's instances in its colour `c`: the chord to the bag, the chain's segments
/// (coloured by `colour`, faded by `alpha`), the bag and the bridle, and the markers.
fn instant_instances(
    pen: &Pen,
    scene: &Scene,
    inst: &super::scene::Instant,
    c: [f32; 4],
    (colour, alpha): (ChainColour, f32),
    out: &mut Instances,
) {
    out.segments
        .push(pen.seg(DVec2::ZERO, inst.bag, 1.0, 6.0, faded(c, 0.45)));
    let chain: Vec<DVec2> = inst.chain().collect();
    for (k, w) in chain.windows(2).enumerate() {
        match colour.fraction(scene, inst, k) {
            None => out
                .segments
                .push(pen.seg(w[0], w[1], 1.0, 0.0, faded(c, 0.8))),
            Some(f) => {
                let v = crate::charts::colormap::viridis(f);
                let rgb = v.to_array().map(|x| f32::from(x) / 255.0);
                let col = faded([rgb[0], rgb[1], rgb[2], 1.0], alpha);
                out.segments.push(pen.seg(w[0], w[1], 3.0, 0.0, col));
            }
        }
    }
    if let Some(b) = &inst.bag_body {
        // A body bag: a capsule of its diameter, darker the more is packed, its mouth
        // marked, and the bridle from its back to the pilot.
        out.segments.push(SegmentInstance {
            width: b.diameter_ft as f32,
            width_in_ft: 1.0,
            ..pen.seg(
                b.mouth,
                b.back,
                0.0,
                0.0,
                faded(c, 0.35 + 0.5 * inst.packed_fraction as f32),
            )
        });
        out.segments
            .push(pen.seg(b.back, inst.pilot, 0.8, 0.0, faded(c, 0.7)));
    } else {
        out.segments
            .push(pen.seg(inst.bag, inst.pilot, 0.8, 0.0, faded(c, 0.7)));
    }
    for &p in &inst.line_nodes {
        out.markers
            .push(pen.mark(p, NODE_PT, MarkerKind::Plus, 0.0, c));
    }
    for &p in &inst.canopy_nodes {
        out.markers
            .push(pen.mark(p, NODE_PT, MarkerKind::Ring, 0.0, c));
    }
    match &inst.bag_body {
        Some(b) => out
            .markers
            .push(pen.mark(b.mouth, MOUTH_PT, MarkerKind::Disc, 0.0, c)),
        None => out.markers.push(pen.mark(
            inst.bag,
            BAG_PT,
            MarkerKind::Bag,
            inst.packed_fraction as f32,
            c,
        )),
    }
    out.markers
        .push(pen.mark(inst.pilot, PILOT_PT, MarkerKind::Ring, 0.0, c));
}

/// The screen box of an instant's bag as the view draws it: a body bag's capsule, its
/// diameter across, or a point bag's marker. Its time label goes beside it, clear of it.
pub fn bag_rect(map: &Mapping, inst: &super::scene::Instant) -> Rect {
    match &inst.bag_body {
        Some(b) => {
            let r = (0.5 * b.diameter_ft * map.scale) as f32;
            Rect::from_two_pos(map.to_screen(b.mouth), map.to_screen(b.back)).expand(r.max(2.0))
        }
        None => Rect::from_center_size(map.to_screen(inst.bag), vec2(BAG_PT, BAG_PT)),
    }
}

/// The plot area inside a view rectangle.
pub fn plot_rect(rect: Rect) -> Rect {
    Rect::from_min_max(
        pos2(rect.left() + MARGIN[0], rect.top() + MARGIN[2]),
        pos2(rect.right() - MARGIN[1], rect.bottom() - MARGIN[3]),
    )
}

/// The mapping a view uses in `rect` for `scene`.
pub fn mapping(rect: Rect, scene: &Scene, control: &ViewControl) -> Mapping {
    let fit = || control.fit.unwrap_or_else(|| scene.fit());
    let shown = scene
        .followed(control.follow, control.view_box)
        .or(control.view_box)
        .unwrap_or_else(fit);
    Mapping::new(shown, plot_rect(rect))
}

/// The view's gestures, all of which end up as an explicit view box: a double click frames
/// the chain, a drag pans, the wheel zooms about the pointer. Panning stops a follow, and
/// so does zooming a followed chain (whose box is the chain's); a followed bag keeps the
/// zoomed size. `map` follows, for drawing this frame.
fn interact(
    ui: &Ui,
    response: &egui::Response,
    (rect, scene): (Rect, &Scene),
    control: &mut ViewControl,
    map: &mut Mapping,
) {
    if response.double_clicked() {
        control.follow = Follow::Off;
        control.view_box = Some(scene.chain_box());
        *map = mapping(rect, scene, control);
    } else {
        let mut changed = false;
        if response.dragged() {
            let d = response.drag_delta();
            map.center -= DVec2::new(f64::from(d.x), -f64::from(d.y)) / map.scale;
            control.follow = Follow::Off;
            changed = true;
        }
        if let Some(hover) = response.hover_pos() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                *map = map.zoomed((f64::from(scroll) / 200.0).exp(), map.to_frame(hover));
                if control.follow == Follow::Chain {
                    control.follow = Follow::Off;
                }
                changed = true;
            }
        }
        if changed || control.follow != Follow::Off {
            control.view_box = Some(map.visible());
        }
    }
}

/// Each instant's time beside its own bag, on white, clear of every bag and of the times
/// placed before it: the label is in its bag's colour, so over a bag it vanishes.
fn time_labels(clipped: &egui::Painter, map: &Mapping, scene: &Scene, small: &FontId) {
    let n = scene.instants.len();
    let bags: Vec<Rect> = scene.instants.iter().map(|s| bag_rect(map, s)).collect();
    let mut placed: Vec<Rect> = Vec::new();
    for (i, s) in scene.instants.iter().enumerate() {
        let galley = clipped.layout_no_wrap(
            format!("{:.3}", s.t_s),
            small.clone(),
            color32(instant_color(i, n)),
        );
        let size = galley.size();
        let bag = bags[i];
        let gap = 3.0;
        let candidates = [
            pos2(bag.center().x - 0.5 * size.x, bag.bottom() + gap),
            pos2(bag.center().x - 0.5 * size.x, bag.top() - gap - size.y),
            pos2(bag.right() + gap, bag.center().y - 0.5 * size.y),
            pos2(bag.left() - gap - size.x, bag.center().y - 0.5 * size.y),
        ];
        let clear = |at: &Pos2| {
            let r = Rect::from_min_size(*at, size);
            !bags.iter().chain(&placed).any(|b| b.intersects(r))
        };
        let at = candidates
            .iter()
            .copied()
            .find(clear)
            .unwrap_or(candidates[0]);
        let r = Rect::from_min_size(at, size);
        placed.push(r);
        clipped.rect_filled(r.expand(1.5), 2.0, Color32::from_white_alpha(210));
        clipped.galley(at, galley, Color32::PLACEHOLDER);
    }
}

/// Draws the deployment view of `scene` in all of `ui`'s available space, with `baseline`
/// (if any) faded beneath it. Drag pans, scroll zooms, double-click fits the chain at the
/// time shown (docs/guide/app.md, "Framing"). `key` tells this view's GPU buffers apart
/// from another view's in the same frame.
pub fn show(
    ui: &mut Ui,
    scene: &Scene,
    baseline: Option<&Scene>,
    control: &mut ViewControl,
    key: u64,
) -> egui::Response {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, VIEW_LABEL));
    let mut map = mapping(rect, scene, control);

    interact(ui, &response, (rect, scene), control, &mut map);

    let painter = ui.painter_at(rect);
    let plot = map.rect;
    painter.add(BackgroundCallback::shape(rect));
    draw_axes(&painter, &map);

    let mut inst = Instances::default();
    if let Some(b) = baseline {
        instances(b, &map, 0.25, ChainColour::Instant, &mut inst);
    }
    instances(scene, &map, 1.0, control.colour, &mut inst);
    painter.with_clip_rect(plot).add(
        DeploymentCallback {
            key,
            mapping: map,
            instances: Arc::new(inst),
        }
        .shape(plot),
    );

    if let (Some(k), Some(bag)) = (control.inset, scene.last_bag()) {
        draw_inset(&painter, scene, &map, k, bag, key, control.colour);
    }
    draw_colour_bar(&painter, plot, scene, control.colour);

    let text = Color32::from_gray(20);
    let small = FontId::proportional(11.0);
    let clipped = painter.with_clip_rect(plot);
    let n = scene.instants.len();
    if n > 1 {
        time_labels(&clipped, &map, scene, &small);
    }
    for film in &scene.film {
        draw_film(&clipped, &map, film);
    }
    draw_title(&painter, rect, scene, text);
    draw_wind(&painter, plot, text);
    draw_legend(&painter, plot, text, &scene.film, n);
    draw_milestones(&painter, plot, scene, text);
    response
}

/// The inset's screen rectangle in the plot area: its lower-left corner.
pub fn inset_rect(plot: Rect) -> Rect {
    let size = vec2(plot.width(), plot.height()) * INSET_FRACTION;
    Rect::from_min_size(pos2(plot.left() + 8.0, plot.bottom() - 8.0 - size.y), size)
}

/// The bag region magnified `k` times in the inset, and its outline on the view.
fn draw_inset(
    painter: &egui::Painter,
    scene: &Scene,
    map: &Mapping,
    k: f64,
    bag: DVec2,
    key: u64,
    colour: ChainColour,
) {
    let r = inset_rect(map.rect);
    let inset = Mapping {
        rect: r,
        center: bag,
        scale: map.scale * k,
    };
    let ink = Color32::from_gray(60);
    let seen = inset.visible();
    painter.with_clip_rect(map.rect).rect_stroke(
        Rect::from_two_pos(map.to_screen(seen.min), map.to_screen(seen.max)),
        0.0,
        Stroke::new(1.0, ink),
        StrokeKind::Middle,
    );
    painter.rect_filled(r, 0.0, Color32::WHITE);
    let mut inst = Instances::default();
    instances(scene, &inset, 1.0, colour, &mut inst);
    painter.with_clip_rect(r).add(
        DeploymentCallback {
            key: key ^ INSET_KEY,
            mapping: inset,
            instances: Arc::new(inst),
        }
        .shape(r),
    );
    painter.rect_stroke(r, 0.0, Stroke::new(1.0, ink), StrokeKind::Middle);
    let label = painter.layout_no_wrap(
        format!("bag x{k:.0}, {:.1} ft across", seen.size().x),
        FontId::proportional(11.0),
        ink,
    );
    let at = r.left_top() + vec2(0.0, -label.size().y - 3.0);
    painter.rect_filled(
        Rect::from_min_size(at, label.size() + vec2(6.0, 2.0)),
        2.0,
        Color32::from_white_alpha(230),
    );
    painter.galley(at + vec2(3.0, 1.0), label, ink);
}

/// The colour bar of a tension or strain colouring: viridis from 0 to the largest so far,
/// above the plot's bottom edge, centred.
fn draw_colour_bar(painter: &egui::Painter, plot: Rect, scene: &Scene, colour: ChainColour) {
    let (title, top) = match colour {
        ChainColour::Instant => return,
        ChainColour::Tension => (
            "segment tension, lb",
            format!("{:.0}", scene.peak_tension_lb),
        ),
        ChainColour::Strain => (
            "segment strain, %",
            format!("{:.2}", 100.0 * scene.peak_strain),
        ),
    };
    let ink = Color32::from_gray(40);
    let size = vec2(180.0, 10.0);
    let bar = Rect::from_min_size(
        pos2(plot.center().x - 0.5 * size.x, plot.bottom() - 30.0),
        size,
    );
    let back = bar.expand2(vec2(40.0, 18.0)).translate(vec2(0.0, 2.0));
    painter.rect_filled(back, 3.0, Color32::from_white_alpha(230));
    const STEPS: usize = 36;
    for i in 0..STEPS {
        let x0 = bar.left() + bar.width() * i as f32 / STEPS as f32;
        let x1 = bar.left() + bar.width() * (i + 1) as f32 / STEPS as f32;
        painter.rect_filled(
            Rect::from_min_max(pos2(x0, bar.top()), pos2(x1 + 0.5, bar.bottom())),
            0.0,
            crate::charts::colormap::viridis((i as f64 + 0.5) / STEPS as f64),
        );
    }
    painter.rect_stroke(bar, 0.0, Stroke::new(1.0, ink), StrokeKind::Middle);
    let font = FontId::proportional(11.0);
    painter.text(
        bar.left_center() - vec2(4.0, 0.0),
        Align2::RIGHT_CENTER,
        "0",
        font.clone(),
        ink,
    );
    painter.text(
        bar.right_center() + vec2(4.0, 0.0),
        Align2::LEFT_CENTER,
        top,
        font.clone(),
        ink,
    );
    painter.text(
        bar.center_top() - vec2(0.0, 2.0),
        Align2::CENTER_BOTTOM,
        title,
        font,
        ink,
    );
}

/// Told apart from its view's key, the inset's GPU buffers.
const INSET_KEY: u64 = 1 << 40;

fn draw_axes(painter: &egui::Painter, map: &Mapping) {
    let plot = map.rect;
    let vis = map.visible();
    let grid = Stroke::new(1.0, Color32::from_gray(230));
    let tick_font = FontId::proportional(11.0);
    let ink = Color32::from_gray(40);
    let step = axes::tick_step(
        vis.size().x.max(vis.size().y),
        f64::from(plot.width().max(plot.height())),
        70.0,
    );
    for x in axes::ticks(vis.min.x, vis.max.x, step) {
        let sx = map.to_screen(DVec2::new(x, 0.0)).x;
        painter.line_segment([pos2(sx, plot.top()), pos2(sx, plot.bottom())], grid);
        painter.line_segment(
            [pos2(sx, plot.bottom()), pos2(sx, plot.bottom() + 4.0)],
            Stroke::new(1.0, ink),
        );
        painter.text(
            pos2(sx, plot.bottom() + 6.0),
            Align2::CENTER_TOP,
            axes::label(x, step),
            tick_font.clone(),
            ink,
        );
    }
    for y in axes::ticks(vis.min.y, vis.max.y, step) {
        let sy = map.to_screen(DVec2::new(0.0, y)).y;
        painter.line_segment([pos2(plot.left(), sy), pos2(plot.right(), sy)], grid);
        painter.line_segment(
            [pos2(plot.left() - 4.0, sy), pos2(plot.left(), sy)],
            Stroke::new(1.0, ink),
        );
        painter.text(
            pos2(plot.left() - 6.0, sy),
            Align2::RIGHT_CENTER,
            axes::label(y, step),
            tick_font.clone(),
            ink,
        );
    }
    painter.rect_stroke(plot, 0.0, Stroke::new(1.0, ink), StrokeKind::Middle);
    painter.text(
        pos2(plot.center().x, plot.bottom() + 21.0),
        Align2::CENTER_TOP,
        "x, ft: forebody frame, flight direction to the right",
        FontId::proportional(12.0),
        ink,
    );
    painter.text(
        pos2(plot.left() - 6.0, plot.top() - 4.0),
        Align2::RIGHT_BOTTOM,
        "y, ft",
        FontId::proportional(12.0),
        ink,
    );
}

fn draw_title(painter: &egui::Painter, rect: Rect, scene: &Scene, color: Color32) {
    let when = match scene.instants.as_slice() {
        [one] => format!("t = {:.3} s", one.t_s),
        [first, .., last] => format!(
            "t = {:.3} to {:.3} s, {} instants",
            first.t_s,
            last.t_s,
            scene.instants.len(),
        ),
        [] => String::new(),
    };
    painter.text(
        pos2(rect.left() + MARGIN[0], rect.top() + 8.0),
        Align2::LEFT_TOP,
        format!("{}    {when}", scene.title),
        FontId::proportional(15.0),
        color,
    );
}

fn draw_wind(painter: &egui::Painter, plot: Rect, color: Color32) {
    // In the forebody's frame the air streams aft, toward -x.
    let start = pos2(plot.left() + 70.0, plot.top() + 16.0);
    painter.arrow(start, vec2(-50.0, 0.0), Stroke::new(1.5, color));
    painter.text(
        start + vec2(6.0, 0.0),
        Align2::LEFT_CENTER,
        "free stream",
        FontId::proportional(11.0),
        color,
    );
}

/// The colour of digitised film points: apart from every instant's colour.
pub const FILM_COLOR: Color32 = Color32::from_rgb(0, 150, 70);

/// An "x" of half-size `r` points: a digitised film point.
fn film_mark(painter: &egui::Painter, at: Pos2, r: f32) {
    let s = Stroke::new(2.0, FILM_COLOR);
    painter.line_segment([at - vec2(r, r), at + vec2(r, r)], s);
    painter.line_segment([at + vec2(-r, r), at + vec2(r, -r)], s);
}

fn draw_film(painter: &egui::Painter, map: &Mapping, film: &super::scene::FilmShown) {
    for &p in &film.points {
        film_mark(painter, map.to_screen(p), 4.5);
    }
}

fn legend_glyph(painter: &egui::Painter, at: Pos2, kind: u8, ink: Color32) {
    let s = Stroke::new(1.4, ink);
    let r = 3.5;
    match kind {
        6 => film_mark(painter, at, r),
        7 => {
            // The instants' colours, first to last.
            for k in 0..4 {
                let x = at.x - 10.0 + 5.0 * k as f32;
                painter.line_segment(
                    [pos2(x, at.y), pos2(x + 5.0, at.y)],
                    Stroke::new(4.0, color32(instant_color(k, 4))),
                );
            }
        }
        0 => {
            painter.line_segment([at - vec2(r, 0.0), at + vec2(r, 0.0)], s);
            painter.line_segment([at - vec2(0.0, r), at + vec2(0.0, r)], s);
        }
        1 => {
            painter.circle_stroke(at, r, s);
        }
        2 => {
            let b = Rect::from_center_size(at, vec2(9.0, 9.0));
            painter.rect_stroke(b, 0.0, s, StrokeKind::Middle);
            painter.rect_filled(
                Rect::from_min_max(pos2(b.left(), b.center().y), b.max),
                0.0,
                ink,
            );
        }
        3 => {
            painter.circle_stroke(at, 6.0, s);
        }
        4 => {
            for k in 0..3 {
                let x = at.x - 9.0 + 7.0 * k as f32;
                painter.line_segment([pos2(x, at.y), pos2(x + 4.0, at.y)], s);
            }
        }
        _ => {
            painter.line_segment(
                [at - vec2(9.0, 0.0), at + vec2(9.0, 0.0)],
                Stroke::new(5.0, Color32::from_gray(95)),
            );
        }
    }
}

fn draw_legend(
    painter: &egui::Painter,
    plot: Rect,
    ink: Color32,
    film: &[super::scene::FilmShown],
    instants: usize,
) {
    let mut entries = vec![];
    if instants > 1 {
        entries.push((
            7,
            "instants, first to last; time beside each bag".to_string(),
        ));
    }
    entries.extend([
        (0, "suspension-line node".to_string()),
        (1, "canopy node".to_string()),
        (2, "bag (fill: material still packed)".to_string()),
        (3, "pilot parachute".to_string()),
        (4, "chord, forebody to bag".to_string()),
        (5, "forebody".to_string()),
    ]);
    match film {
        [] => {}
        [one] => entries.push((6, format!("film point, frame {:.3} s", one.t_s))),
        _ => entries.push((6, "film points, nearest frames".to_string())),
    }
    let font = FontId::proportional(11.0);
    let row = 15.0;
    // Wide enough for the instants' entry where it is there.
    let width = if instants > 1 { 250.0 } else { 200.0 };
    let top_left = pos2(plot.right() - width - 8.0, plot.top() + 8.0);
    let frame = Rect::from_min_size(top_left, vec2(width, row * entries.len() as f32 + 8.0));
    painter.rect_filled(frame, 3.0, Color32::from_white_alpha(230));
    painter.rect_stroke(
        frame,
        3.0,
        Stroke::new(1.0, Color32::from_gray(180)),
        StrokeKind::Inside,
    );
    for (i, (kind, label)) in entries.iter().enumerate() {
        let y = top_left.y + 4.0 + row * (i as f32 + 0.5);
        legend_glyph(painter, pos2(top_left.x + 16.0, y), *kind, ink);
        painter.text(
            pos2(top_left.x + 32.0, y),
            Align2::LEFT_CENTER,
            label,
            font.clone(),
            ink,
        );
    }
}

fn draw_milestones(painter: &egui::Painter, plot: Rect, scene: &Scene, ink: Color32) {
    let now = scene.instants.last().map_or(0.0, |i| i.t_s);
    let font = FontId::proportional(12.0);
    let mut y = plot.bottom() - 8.0;
    for m in scene.milestones.iter().rev() {
        let (text, color) = match m.t_s {
            Some(t) if t <= now + 1e-12 => (format!("{} {:.3} s", m.label, t), ink),
            Some(t) => (
                format!("{} at {:.3} s (not yet)", m.label, t),
                Color32::from_gray(140),
            ),
            None => (format!("{}: not reached", m.label), Color32::from_gray(140)),
        };
        painter.text(
            pos2(plot.right() - 8.0, y),
            Align2::RIGHT_BOTTOM,
            text,
            font.clone(),
            color,
        );
        y -= 16.0;
    }
}
