//! The off-screen picture: every marker on the pixel the mapping predicts (a shifted or blank
//! picture fails), one view box across a frame sequence, the same bytes run after run, and
//! golden images. The golden images are regression guards, not the paper's figures: they
//! were rendered here on the software adapter, and their tolerance (`CHANGED_PIXELS`) is
//! small enough that one node moved by a few pixels fails.
//!
//! A failing comparison leaves `NAME.new.png` and `NAME.diff.png` beside the reference in
//! `tests/golden/`. `LINESAIL_UPDATE_GOLDEN=1 cargo test --test app render::` rewrites the
//! references (look at them before committing).

use image::{Rgba, RgbaImage};
use linesail::render::{encode_png, render_scene, Headless};
use linesail::view::paint::{instant_color, mapping};
use linesail::view::{Scene, ViewControl};
use linesail::{case, run, Outcome};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

const SIZE: [u32; 2] = [960, 540];

/// The paper's F-111 run: its look (the paper's Fig. 11) and its timing stay put when the
/// resolved model's numbers move, so the pictures test the drawing alone.
fn f111() -> &'static Outcome {
    static OUT: OnceLock<Outcome> = OnceLock::new();
    OUT.get_or_init(|| run(&case::builtin("f111_paper").unwrap()).unwrap())
}

/// One renderer for the whole test binary (adapters are slow to open).
fn gpu() -> std::sync::MutexGuard<'static, Headless> {
    static GPU: OnceLock<Mutex<Headless>> = OnceLock::new();
    GPU.get_or_init(|| {
        Mutex::new(Headless::new().expect("a graphics adapter: install mesa-vulkan-drivers"))
    })
    .lock()
    .unwrap_or_else(|e| e.into_inner())
}

fn picture(scene: &Scene) -> RgbaImage {
    render_scene(&mut gpu(), scene, ViewControl::default(), SIZE).unwrap()
}

/// The pixel of `img` (a [`picture`] of `scene`) where the view's mapping puts `p` (ft).
fn pixel_at(img: &RgbaImage, scene: &Scene, p: glam::DVec2) -> Rgba<u8> {
    let rect = eframe::egui::Rect::from_min_size(
        Default::default(),
        [SIZE[0] as f32, SIZE[1] as f32].into(),
    );
    let s = mapping(rect, scene, &ViewControl::default()).to_screen(p);
    *img.get_pixel(s.x.floor() as u32, s.y.floor() as u32)
}

/// The reference picture `name` in `tests/golden/`.
fn reference(name: &str) -> RgbaImage {
    let path = golden_dir().join(format!("{name}.png"));
    image::open(&path)
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (set LINESAIL_UPDATE_GOLDEN=1 to create it)",
                path.display()
            )
        })
        .to_rgba8()
}

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// A channel differing by more than this counts the pixel as changed (blending noise is a
/// few levels).
const PIXEL_TOLERANCE: u8 = 24;
/// Changed pixels a golden image allows. The references are regression guards rendered here
/// on lavapipe, which draws the same bytes run after run; one node marker moved by a few
/// pixels changes over a hundred (`the_golden_comparison_catches_one_node_moved`), so the
/// allowance stays well under that while leaving another rasterizer build room to move an
/// antialiased edge.
const CHANGED_PIXELS: usize = 40;

/// Compares `img` with a reference: `Err` with the count when more than
/// [`CHANGED_PIXELS`] pixels changed, and the changed pixels in red.
fn compare(want: &RgbaImage, img: &RgbaImage) -> Result<(), (usize, RgbaImage)> {
    assert_eq!(want.dimensions(), img.dimensions(), "size");
    let mut diff = RgbaImage::from_pixel(img.width(), img.height(), Rgba([255, 255, 255, 255]));
    let mut off = 0usize;
    for (x, y, p) in img.enumerate_pixels() {
        let q = want.get_pixel(x, y);
        if (0..4).any(|c| p[c].abs_diff(q[c]) > PIXEL_TOLERANCE) {
            off += 1;
            diff.put_pixel(x, y, Rgba([255, 0, 0, 255]));
        }
    }
    if off > CHANGED_PIXELS {
        Err((off, diff))
    } else {
        Ok(())
    }
}

/// The golden-image regression guard: `img` against `tests/golden/NAME.png`.
fn golden(name: &str, img: &RgbaImage) {
    let dir = golden_dir();
    if std::env::var_os("LINESAIL_UPDATE_GOLDEN").is_some() {
        std::fs::write(dir.join(format!("{name}.png")), encode_png(img)).unwrap();
        return;
    }
    if let Err((off, diff)) = compare(&reference(name), img) {
        std::fs::write(dir.join(format!("{name}.new.png")), encode_png(img)).unwrap();
        std::fs::write(dir.join(format!("{name}.diff.png")), encode_png(&diff)).unwrap();
        panic!("{name}: {off} pixels changed (at most {CHANGED_PIXELS} may); see tests/golden/{name}.new.png and .diff.png");
    }
}

#[test]
fn golden_f111_at_0_30_s() {
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    golden("f111_paper_t0300", &picture(&scene));
}

#[test]
fn golden_f111_overlay_every_0_05_s() {
    let scene = Scene::every(f111(), 0.05).unwrap();
    assert_eq!(scene.instants.len(), 10);
    golden("f111_paper_every0050", &picture(&scene));
}

#[test]
fn known_points_land_on_their_pixels() {
    // The GPU draws with the same mapping the egui overlay uses: the bag's centre (mostly
    // packed, so filled) and the forebody's mid-body carry their colours at the mapped pixel.
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    let img = picture(&scene);
    let at = |p: glam::DVec2| pixel_at(&img, &scene, p);
    let inst = &scene.instants[0];
    assert!(inst.packed_fraction > 0.6);
    let c = instant_color(0, 1);
    let want = |v: f32| (v * 255.0).round() as i32;
    let bag = at(inst.bag);
    for k in 0..3 {
        assert!(
            (i32::from(bag[k]) - want(c[k])).abs() <= 3,
            "bag pixel {bag:?}"
        );
    }
    let body = at(0.5 * scene.forebody_nose());
    assert!(
        (i32::from(body[0]) - 89).abs() <= 3 && (i32::from(body[2]) - 102).abs() <= 3,
        "forebody pixel {body:?}"
    );
    // And a point 3 ft above the bag is background.
    let clear = at(inst.bag + glam::DVec2::new(0.0, 3.0));
    assert!(
        clear[0] > 200 && clear[1] > 200 && clear[2] > 200,
        "background {clear:?}"
    );
}

#[test]
fn the_same_inputs_give_the_same_bytes() {
    let scene = Scene::every(f111(), 0.1).unwrap();
    let a = encode_png(&picture(&scene));
    let b = encode_png(&picture(&scene));
    assert_eq!(a, b);
}

#[test]
fn an_explicit_view_box_moves_the_picture() {
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    let fit = picture(&scene);
    let boxed = render_scene(
        &mut gpu(),
        &scene,
        ViewControl {
            view_box: Some(linesail::view::ViewBox::parse("-45,-8,-35,2").unwrap()),
            ..ViewControl::default()
        },
        SIZE,
    )
    .unwrap();
    assert_ne!(fit, boxed);
}

#[test]
fn a_time_outside_the_run_is_refused() {
    let end = f111().timeline.samples.last().unwrap().t_s;
    let e = Scene::at_times(f111(), &[end + 0.1])
        .unwrap_err()
        .to_string();
    assert!(e.contains("outside the run"), "{e}");
}

#[test]
fn the_golden_comparison_catches_one_node_moved() {
    // The scene of the 0.30 s reference with one line node (the 15th) moved 0.25 ft sideways,
    // a few pixels at this scale: the guard must refuse it, and pass the scene as it is.
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    let want = reference("f111_paper_t0300");
    assert!(compare(&want, &picture(&scene)).is_ok());
    let mut moved = scene.clone();
    moved.instants[0].line_nodes[15] += glam::DVec2::new(0.0, 0.25);
    let px = mapping(full_rect(), &scene, &ViewControl::default()).scale * 0.25;
    assert!((2.0..5.0).contains(&px), "0.25 ft is {px} px");
    match compare(&want, &picture(&moved)) {
        Err((off, _)) => assert!(off > 2 * CHANGED_PIXELS, "only {off} pixels changed"),
        Ok(()) => panic!("a moved node passed the golden comparison"),
    }
}

fn full_rect() -> eframe::egui::Rect {
    eframe::egui::Rect::from_min_size(Default::default(), [SIZE[0] as f32, SIZE[1] as f32].into())
}

/// How many of `points` have a pixel within `r` px of where the mapping puts them that is
/// within 40 levels of `color` (the marker, or the chain through it, over the white ground).
fn points_on_their_pixels(
    img: &RgbaImage,
    map: &linesail::view::frame::Mapping,
    points: &[glam::DVec2],
    color: [f32; 4],
    r: i64,
) -> usize {
    let want: Vec<i32> = (0..3).map(|k| (color[k] * 255.0).round() as i32).collect();
    points
        .iter()
        .filter(|&&p| {
            let s = map.to_screen(p);
            let (cx, cy) = (s.x.floor() as i64, s.y.floor() as i64);
            (-r..=r).any(|dx| {
                (-r..=r).any(|dy| {
                    let (x, y) = (cx + dx, cy + dy);
                    if x < 0 || y < 0 || x >= img.width() as i64 || y >= img.height() as i64 {
                        return false;
                    }
                    let q = img.get_pixel(x as u32, y as u32);
                    (0..3).all(|k| (i32::from(q[k]) - want[k]).abs() <= 40)
                })
            })
        })
        .count()
}

#[test]
fn every_node_lands_where_the_mapping_puts_it_and_a_shifted_picture_fails() {
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    let img = picture(&scene);
    let map = mapping(full_rect(), &scene, &ViewControl::default());
    let inst = &scene.instants[0];
    let color = instant_color(0, 1);
    let nodes: Vec<_> = inst
        .line_nodes
        .iter()
        .chain(&inst.canopy_nodes)
        .copied()
        .collect();
    assert!(nodes.len() > 20);
    // Every "+" has its centre stroke on the point (within a pixel of rounding); a ring's
    // outline lies NODE_PT / 2 = 3.5 px out, within 5 px.
    let plus = points_on_their_pixels(&img, &map, &inst.line_nodes, color, 1);
    assert_eq!(plus, inst.line_nodes.len(), "line markers on their pixels");
    let rings = points_on_their_pixels(&img, &map, &inst.canopy_nodes, color, 5);
    assert_eq!(
        rings,
        inst.canopy_nodes.len(),
        "canopy markers near their pixels"
    );
    // The same picture moved 12 px right, or a blank one, loses most of them.
    let mut shifted = RgbaImage::from_pixel(img.width(), img.height(), Rgba([255, 255, 255, 255]));
    for (x, y, p) in img.enumerate_pixels() {
        if x + 12 < img.width() {
            shifted.put_pixel(x + 12, y, *p);
        }
    }
    let on_shifted = points_on_their_pixels(&shifted, &map, &nodes, color, 1);
    assert!(
        on_shifted * 2 < nodes.len(),
        "{on_shifted} of {} still on a shifted picture",
        nodes.len()
    );
    let blank = RgbaImage::from_pixel(img.width(), img.height(), Rgba([255, 255, 255, 255]));
    assert_eq!(points_on_their_pixels(&blank, &map, &nodes, color, 5), 0);
}

#[test]
fn a_frame_sequence_keeps_one_view_box_for_the_whole_run() {
    // `render --frames` writes each instant in the run's box: every frame is the picture of
    // its instant drawn in fit_run's box, byte for byte, and not its own fit (which would
    // make the picture jump from frame to frame).
    let dir = tempfile::tempdir().unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(["render", "ground", "--frames"])
        .arg(dir.path())
        .args(["--fps", "50", "--size", "320x180"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = run(&case::builtin("ground").unwrap()).unwrap();
    let times = linesail::view::scene::every_times(&out, 1.0 / 50.0);
    assert_eq!(times.len(), 10);
    let run_box = ViewControl {
        view_box: Some(linesail::view::scene::fit_run(&out)),
        ..ViewControl::default()
    };
    let mut jumps = 0;
    for (i, &t) in times.iter().enumerate() {
        let frame = image::open(dir.path().join(format!("frame_{i:05}.png")))
            .unwrap()
            .to_rgba8();
        let scene = Scene::at_times(&out, &[t]).unwrap();
        let want = render_scene(&mut gpu(), &scene, run_box, [320, 180]).unwrap();
        assert!(
            frame == want,
            "frame {i} at {t} s is not drawn in the run's box"
        );
        let own = render_scene(&mut gpu(), &scene, ViewControl::default(), [320, 180]).unwrap();
        jumps += usize::from(own != frame);
    }
    assert!(
        jumps >= 9,
        "its own fit differs from the run's box in only {jumps} frames"
    );
}

/// The resolved F-111 with the bag as a body (docs/model/bag.md).
fn f111_body() -> &'static Outcome {
    static OUT: OnceLock<Outcome> = OnceLock::new();
    OUT.get_or_init(|| {
        let c = case::with_overrides(&case::builtin("f111").unwrap(), [("bag.model", "body")]);
        run(&c.unwrap()).unwrap()
    })
}

#[test]
fn a_body_bag_is_drawn_along_its_axis_with_its_mouth_and_its_bridle() {
    let out = f111_body();
    let scene = Scene::at_times(out, &[0.12]).unwrap();
    let inst = &scene.instants[0];
    let shape = inst.bag_body.expect("a body bag has a shape");
    let pose = out.timeline.nearest(0.12).unwrap().bag_body.unwrap();
    // The capsule runs the bag's length along its axis, centred on the bag; the chain ends
    // at the mouth, and the pilot is where the run has it, on its bridle.
    let axis = glam::DVec2::from_angle(pose.angle_rad);
    assert!(((shape.back - shape.mouth) - pose.length_ft * axis).length() < 1e-9);
    assert!((0.5 * (shape.back + shape.mouth) - inst.bag).length() < 1e-9);
    assert_eq!(inst.chain().last(), Some(shape.mouth));
    let fore = out.timeline.nearest(0.12).unwrap().forebody_pos;
    assert!((inst.pilot - (pose.pilot_pos - fore)).length() < 1e-9);
    let bridle = (inst.pilot - shape.back).length();
    assert!(bridle > 14.0 && bridle < 16.0, "bridle {bridle} ft");
    // Pixels: the bag's body away from its centre, the mouth, and the bridle's middle carry
    // ink; a point a bag's length off the axis is background.
    let img = picture(&scene);
    let at = |p: glam::DVec2| pixel_at(&img, &scene, p);
    let inked = |p: Rgba<u8>| p[0] < 200 || p[1] < 200 || p[2] < 200;
    let quarter = 0.25 * (shape.back - shape.mouth);
    for (what, p) in [
        ("the bag's body", inst.bag + quarter),
        ("the mouth", shape.mouth),
        ("the bridle's middle", 0.5 * (shape.back + inst.pilot)),
    ] {
        assert!(inked(at(p)), "{what}: {:?}", at(p));
    }
    let off = inst.bag + pose.length_ft * axis.perp();
    assert!(!inked(at(off)), "off the bag: {:?}", at(off));
    golden("f111_body_t0120", &img);
}

#[test]
fn the_bag_inset_draws_the_bag_region_magnified_where_its_mapping_puts_it() {
    use linesail::view::frame::Mapping;
    use linesail::view::paint::inset_rect;
    // The inset is the view again, centred on the bag at k times the view's scale, in the
    // plot's lower left: the nodes inside its region land on the pixels its mapping puts
    // them at, and without the inset those pixels are not drawn.
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    let control = ViewControl {
        inset: Some(2.0),
        ..ViewControl::default()
    };
    let img = render_scene(&mut gpu(), &scene, control, SIZE).unwrap();
    let map = mapping(full_rect(), &scene, &control);
    let inst = &scene.instants[0];
    let inset = Mapping {
        rect: inset_rect(map.rect),
        center: inst.bag,
        scale: 2.0 * map.scale,
    };
    // Nodes at least 8 px inside the inset's edges (its label is in the top left).
    let inner = inset.rect.shrink(8.0);
    let inside = |p: &&glam::DVec2| {
        let s = inset.to_screen(**p);
        inner.contains(s) && s.y > inset.rect.top() + 18.0
    };
    let line: Vec<_> = inst.line_nodes.iter().filter(inside).copied().collect();
    let canopy: Vec<_> = inst.canopy_nodes.iter().filter(inside).copied().collect();
    assert!(line.len() + canopy.len() >= 2, "{line:?} {canopy:?}");
    let color = instant_color(0, 1);
    let on = points_on_their_pixels(&img, &inset, &line, color, 1)
        + points_on_their_pixels(&img, &inset, &canopy, color, 5);
    assert_eq!(
        on,
        line.len() + canopy.len(),
        "inset markers on their pixels"
    );
    let plain = picture(&scene);
    let off = points_on_their_pixels(&plain, &inset, &line, color, 1)
        + points_on_their_pixels(&plain, &inset, &canopy, color, 5);
    assert!(off * 2 < on, "{off} of {on} drawn without the inset");
}

#[test]
fn colouring_by_tension_draws_each_segment_in_its_fraction_of_the_running_peak() {
    use linesail::view::paint::ChainColour;
    // Each segment between two deployed nodes is drawn in viridis at its tension over the
    // largest so far; at its midpoint (clear of the markers) the pixel is that colour. Drawn
    // in the instant's colour, the same pixels are not.
    let scene = Scene::at_times(f111(), &[0.30]).unwrap();
    let control = ViewControl {
        colour: ChainColour::Tension,
        ..ViewControl::default()
    };
    let img = render_scene(&mut gpu(), &scene, control, SIZE).unwrap();
    let plain = picture(&scene);
    let map = mapping(full_rect(), &scene, &control);
    let inst = &scene.instants[0];
    let pts: Vec<glam::DVec2> = inst.chain().collect();
    let k = inst.line_nodes.len() + inst.canopy_nodes.len();
    let (mut on, mut on_plain, mut tried) = (0, 0, 0);
    for i in 1..k {
        let mid = 0.5 * (pts[i] + pts[i + 1]);
        // Far enough from the nodes' markers (7 pt), and long enough to draw.
        if (map.to_screen(pts[i]) - map.to_screen(pts[i + 1])).length() < 20.0 {
            continue;
        }
        tried += 1;
        let f = inst.tensions_lb[i] / scene.peak_tension_lb;
        let c = linesail::charts::colormap::viridis(f).to_array();
        let want = [c[0], c[1], c[2], 255].map(|x| f32::from(x) / 255.0);
        let one = [mid];
        on += points_on_their_pixels(&img, &map, &one, want, 1);
        on_plain += points_on_their_pixels(&plain, &map, &one, want, 1);
    }
    assert!(tried >= 10, "{tried} segments long enough");
    assert!(
        on * 10 >= tried * 9,
        "{on} of {tried} segments in their colour"
    );
    assert!(
        on_plain * 2 < tried,
        "{on_plain} of {tried} in that colour uncoloured"
    );
    // The running peak is the largest tension up to the instant.
    let want = f111()
        .timeline
        .samples
        .iter()
        .take_while(|s| s.t_s <= 0.30 + 1e-9)
        .flat_map(|s| s.tensions_lb.iter().copied())
        .fold(0.0, f64::max);
    assert_eq!(scene.peak_tension_lb, want);
}
