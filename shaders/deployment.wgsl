// The deployment view's markers and segments: one instanced quad each, shaped in the
// fragment shader by a signed distance in pixels. Vertex buffers only (no storage buffers),
// so that the same pipeline runs on WebGL2.

struct Uniforms {
    // Frame (ft, relative to the view centre) to clip space.
    scale: vec2<f32>,
    offset: vec2<f32>,
    // One pixel in clip space.
    px_to_clip: vec2<f32>,
    // Pixels per ft.
    px_per_ft: f32,
    // Pixels per egui point: marker sizes and strokes are given in points.
    px_per_point: f32,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

// Corner k of two triangles covering [-1, 1]^2, for vertex 0..5.
fn corner(vi: u32) -> vec2<f32> {
    let k = array<u32, 6>(0u, 1u, 2u, 0u, 2u, 3u)[vi];
    let x = select(-1.0, 1.0, k == 1u || k == 2u);
    let y = select(-1.0, 1.0, k >= 2u);
    return vec2<f32>(x, y);
}

fn coverage(d: f32) -> f32 {
    return clamp(0.5 - d, 0.0, 1.0);
}

// ---- markers ----

struct MarkerIn {
    @location(0) pos: vec2<f32>,
    @location(1) size_pt: f32,
    @location(2) kind: u32,
    @location(3) fill: f32,
    @location(4) color: vec4<f32>,
};

struct MarkerOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) px: vec2<f32>,
    @location(1) @interpolate(flat) kind: u32,
    @location(2) radius: f32,
    @location(3) fill: f32,
    @location(4) color: vec4<f32>,
    @location(5) stroke: f32,
};

@vertex
fn vs_marker(@builtin(vertex_index) vi: u32, m: MarkerIn) -> MarkerOut {
    let c = corner(vi);
    let size_px = m.size_pt * u.px_per_point;
    let half = 0.5 * size_px + 1.5;
    var out: MarkerOut;
    let centre = m.pos * u.scale + u.offset;
    out.clip = vec4<f32>(centre + c * half * u.px_to_clip, 0.0, 1.0);
    out.px = c * half;
    out.kind = m.kind;
    out.radius = 0.5 * size_px;
    out.fill = m.fill;
    out.color = m.color;
    out.stroke = STROKE * u.px_per_point;
    return out;
}

const STROKE: f32 = 0.8; // half the stroke width, points

@fragment
fn fs_marker(in: MarkerOut) -> @location(0) vec4<f32> {
    let p = in.px;
    let r = in.radius;
    let w = in.stroke;
    var d = 0.0;
    switch in.kind {
        // "+": a line node
        case 0u: {
            let a = max(abs(p.x) - r, abs(p.y) - w);
            let b = max(abs(p.y) - r, abs(p.x) - w);
            d = min(a, b);
        }
        // ring: a canopy node, or the pilot parachute
        case 1u: {
            d = abs(length(p) - r) - w;
        }
        // bag: a square outline, filled from the bottom by the packed fraction
        case 2u: {
            let box = max(abs(p.x), abs(p.y)) - r;
            let outline = abs(box) - w;
            let level = -r + 2.0 * r * in.fill;
            let packed = max(box, p.y - level);
            d = min(outline, packed);
        }
        // disc: the forebody's attach point
        default: {
            d = length(p) - r;
        }
    }
    let a = in.color.a * coverage(d);
    return vec4<f32>(in.color.rgb * a, a);
}

// ---- segments (capsules) ----

struct SegmentIn {
    @location(0) a: vec2<f32>,
    @location(1) b: vec2<f32>,
    // width in points, or in ft when width_in_ft > 0.5
    @location(2) width: f32,
    @location(3) width_in_ft: f32,
    // dash period in points (0: solid)
    @location(4) dash_px: f32,
    @location(5) color: vec4<f32>,
};

struct SegmentOut {
    @builtin(position) clip: vec4<f32>,
    // position along (from the midpoint) and across the segment, px
    @location(0) local: vec2<f32>,
    @location(1) half_len: f32,
    @location(2) radius: f32,
    @location(3) dash_px: f32,
    @location(4) color: vec4<f32>,
};

@vertex
fn vs_segment(@builtin(vertex_index) vi: u32, s: SegmentIn) -> SegmentOut {
    let c = corner(vi);
    // Work in pixels: clip = px * px_to_clip.
    let a = (s.a * u.scale + u.offset) / u.px_to_clip;
    let b = (s.b * u.scale + u.offset) / u.px_to_clip;
    let d = b - a;
    let len = length(d);
    let dir = select(vec2<f32>(1.0, 0.0), d / max(len, 1e-6), len > 1e-6);
    let nrm = vec2<f32>(-dir.y, dir.x);
    let width = select(s.width * u.px_per_point, s.width * u.px_per_ft, s.width_in_ft > 0.5);
    let radius = 0.5 * max(width, 1.0);
    let ext = radius + 1.5;
    let along = c.x * (0.5 * len + ext);
    let across = c.y * ext;
    let px = 0.5 * (a + b) + dir * along + nrm * across;
    var out: SegmentOut;
    out.clip = vec4<f32>(px * u.px_to_clip, 0.0, 1.0);
    out.local = vec2<f32>(along, across);
    out.half_len = 0.5 * len;
    out.radius = radius;
    out.dash_px = s.dash_px * u.px_per_point;
    out.color = s.color;
    return out;
}

@fragment
fn fs_segment(in: SegmentOut) -> @location(0) vec4<f32> {
    let q = vec2<f32>(max(abs(in.local.x) - in.half_len, 0.0), in.local.y);
    let d = length(q) - in.radius;
    var a = in.color.a * coverage(d);
    if (in.dash_px > 0.0) {
        let phase = fract((in.local.x + in.half_len) / in.dash_px);
        a = a * select(0.0, 1.0, phase < 0.55);
    }
    return vec4<f32>(in.color.rgb * a, a);
}

// ---- background: the view's white page, one quad over the callback's viewport ----
// (egui's own shader converts every fragment to gamma space, which a software rasterizer
// pays dearly for over a whole picture; this one writes a constant.)

@vertex
fn vs_fill(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    return vec4<f32>(corner(vi), 0.0, 1.0);
}

@fragment
fn fs_fill() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0, 1.0, 1.0, 1.0);
}
