//! The off-screen picture: golden images rendered here on the software adapter, the
//! pixel a known point lands on, and the same bytes run after run.
//!
//! A failing comparison leaves `NAME.new.png` and `NAME.diff.png` beside the reference in
//! `tests/golden/`. `LINESAIL_UPDATE_GOLDEN=1 cargo test --test render` rewrites the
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

fn golden(name: &str, img: &RgbaImage) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let reference = dir.join(format!("{name}.png"));
    if std::env::var_os("LINESAIL_UPDATE_GOLDEN").is_some() {
        std::fs::write(&reference, encode_png(img)).unwrap();
        return;
    }
    let want = image::open(&reference)
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (set LINESAIL_UPDATE_GOLDEN=1 to create it)",
                reference.display()
            )
        })
        .to_rgba8();
    assert_eq!(want.dimensions(), img.dimensions(), "{name}: size");
    let mut diff = RgbaImage::from_pixel(img.width(), img.height(), Rgba([255, 255, 255, 255]));
    let mut off = 0usize;
    let mut total = 0u64;
    for (x, y, p) in img.enumerate_pixels() {
        let q = want.get_pixel(x, y);
        let d = (0..4).map(|c| p[c].abs_diff(q[c])).max().unwrap();
        total += u64::from(d);
        if d > 24 {
            off += 1;
            diff.put_pixel(x, y, Rgba([255, 0, 0, 255]));
        }
    }
    let n = (img.width() * img.height()) as usize;
    let mean = total as f64 / n as f64;
    // Small tolerance: another build of the software rasterizer may move edges by a pixel.
    if off * 1000 > n || mean > 0.5 {
        std::fs::write(dir.join(format!("{name}.new.png")), encode_png(img)).unwrap();
        std::fs::write(dir.join(format!("{name}.diff.png")), encode_png(&diff)).unwrap();
        panic!("{name}: {off} of {n} pixels differ (mean {mean:.3}); see tests/golden/{name}.new.png and .diff.png");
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
    let rect = eframe::egui::Rect::from_min_size(
        Default::default(),
        [SIZE[0] as f32, SIZE[1] as f32].into(),
    );
    let map = mapping(rect, &scene, &ViewControl::default());
    let at = |p: glam::DVec2| {
        let s = map.to_screen(p);
        *img.get_pixel(s.x.floor() as u32, s.y.floor() as u32)
    };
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
            fit: None,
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
