//! The real app, driven through egui_kittest on the software adapter, a module a pane
//! (the controls, the timeline, the view, the summary, the plots, the Map, Compare, the
//! files and the window as a whole), with the harness and the helpers they share here.

use eframe::egui::{self, Key, Modifiers};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use linesail::app::picker::Backend;
use linesail::app::timeline_bar::SCRUB_LABEL;
use linesail::app::LinesailApp;
use std::time::{Duration, Instant};

mod compare;
mod controls;
mod files;
mod map;
mod plots;
mod summary;
mod timeline;
mod view;
mod window;

pub(super) fn harness() -> Harness<'static, LinesailApp> {
    harness_stepping(0.25)
}

/// The app with frames `step_dt` seconds apart in its input clock.
pub(super) fn harness_stepping(step_dt: f32) -> Harness<'static, LinesailApp> {
    let mut h = harness_unsettled(step_dt);
    settle(&mut h);
    h
}

/// The app before its first frame, its run not yet started.
pub(super) fn harness_unsettled(step_dt: f32) -> Harness<'static, LinesailApp> {
    harness_sized(step_dt, egui::vec2(1500.0, 900.0))
}

/// The app in a window of `size` points, before its first frame.
pub(super) fn harness_sized(step_dt: f32, size: egui::Vec2) -> Harness<'static, LinesailApp> {
    Harness::builder()
        .with_size(size)
        .with_step_dt(step_dt)
        .wgpu()
        .build_eframe(|cc| {
            let mut app = LinesailApp::new(cc);
            // The window's own file browser: the system's dialog is a process of its own
            // that no test can drive.
            app.set_file_dialogs(Backend::InApp);
            app
        })
}

/// Picks a built-in case from the toolbar's list.
pub(super) fn pick_case(h: &mut Harness<'static, LinesailApp>, name: &str) {
    h.get_by_label("built-in cases").click();
    h.step();
    h.step();
    h.get_by_label(name).click();
    h.step();
}

/// A primary click at `at`: hover, press, release, a frame after each.
pub(super) fn click(h: &mut Harness<'static, LinesailApp>, at: egui::Pos2) {
    h.hover_at(at);
    h.step();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
        h.step();
    }
}

/// Steps frames until the run in flight, its resolution check and its rounding probe have
/// arrived.
/// Opens the field editor ("All case fields") at one section of the case.
pub(super) fn open_fields(h: &mut Harness<'static, LinesailApp>, section: &str) {
    h.get_by_label("All case fields").click();
    h.step();
    h.get_by_label(section).click();
    h.step();
    h.step();
}

/// Picks `model` in the editor's bag model combo (the bag's fields open).
pub(super) fn choose_bag_model(h: &mut Harness<'static, LinesailApp>, model: &str) {
    h.get_by_label("model").click();
    h.step();
    h.step();
    h.get_by_label(model).click();
    h.step();
}

pub(super) fn settle(h: &mut Harness<'static, LinesailApp>) {
    settle_until(h, |app| !app.live().busy(), "the run");
}

/// Steps frames until `done` holds of the app (at most a minute), then one more.
pub(super) fn settle_until(
    h: &mut Harness<'static, LinesailApp>,
    done: impl Fn(&LinesailApp) -> bool,
    what: &str,
) {
    let start = Instant::now();
    loop {
        h.step();
        if done(h.state()) {
            h.step();
            return;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{what} never finished"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

pub(super) fn line_stretch(h: &Harness<'static, LinesailApp>) -> f64 {
    h.state()
        .live()
        .outcome
        .as_ref()
        .unwrap()
        .summary
        .line_stretch_s
        .unwrap()
}

/// Clicks a toolbar file button and chooses `path` in the file browser that opens: typed
/// into its file-name field, then Enter.
pub(super) fn file_dialog(h: &mut Harness<'static, LinesailApp>, button: &str, path: &str) {
    // The exports are in the toolbar's Export menu, which closes on the click.
    let in_menu = button.starts_with("Export ");
    if in_menu {
        h.get_by_label("Export").click();
        h.step();
        h.step();
    }
    h.get_by_label(button).click();
    // A new window takes a frame or two to size itself.
    h.step();
    h.step();
    h.step();
    let title = button.trim_end_matches("...");
    let button_left = usize::from(!in_menu);
    assert!(
        h.query_all_by_label_contains(title).count() > button_left,
        "the browser's window is titled {title}, like the button"
    );
    fill_file_browser(h, path);
}

/// Types `path` into the open file browser's file-name field and presses Enter.
pub(super) fn fill_file_browser(h: &mut Harness<'static, LinesailApp>, path: &str) {
    // The browser has the folder field at the top and the file-name field at the bottom.
    let field = |h: &Harness<'static, LinesailApp>| {
        h.get_all_by_role(egui::accesskit::Role::TextInput)
            .last()
            .expect("the file-name field")
            .rect()
    };
    let at = field(h);
    h.get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.rect() == at)
        .unwrap()
        .focus();
    h.step();
    h.get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.rect() == at)
        .unwrap()
        .set_text_value_accesskit(path);
    h.step();
    h.key_press(Key::Enter);
    h.step();
    h.step();
}

/// A new app started with `store` as its storage, its first run in.
pub(super) fn reopened(store: Memory) -> Harness<'static, LinesailApp> {
    let store: &'static Memory = Box::leak(Box::new(store));
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 900.0))
        .wgpu()
        .build_eframe(|cc| {
            cc.storage = Some(store);
            LinesailApp::new(cc)
        });
    settle(&mut h);
    h
}

/// eframe's storage, in memory.
#[derive(Default)]
pub(super) struct Memory(std::collections::HashMap<String, String>);

impl eframe::Storage for Memory {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_string(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}

pub(super) fn pointer(h: &Harness<'static, LinesailApp>, pos: egui::Pos2, pressed: bool) {
    h.event(egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
}

/// The fractions of the view's plot area, across and up, that the chain's bounding box
/// (attach point, nodes, bag and pilot at the time shown) covers on screen.
pub(super) fn chain_fill(h: &Harness<'static, LinesailApp>) -> [f32; 2] {
    use linesail::view::paint::{mapping, VIEW_LABEL};
    let rect = h.get_by_label(VIEW_LABEL).rect();
    let scene = h.state().scene().unwrap();
    let map = mapping(rect, &scene, h.state().view());
    let inst = scene.instants.last().unwrap();
    let pts: Vec<egui::Pos2> = inst
        .chain()
        .chain([inst.pilot])
        .map(|p| map.to_screen(p))
        .collect();
    let b = egui::Rect::from_points(&pts);
    assert!(
        map.rect.expand(1.0).contains_rect(b),
        "{b:?} in {:?}",
        map.rect
    );
    [b.width() / map.rect.width(), b.height() / map.rect.height()]
}

/// The resolution check's text for a figure, as the summary shows it.
pub(super) fn check_shown(
    h: &Harness<'static, LinesailApp>,
    get: fn(&linesail::Summary) -> Option<f64>,
) -> (String, bool) {
    let live = h.state().live();
    let run = &live.outcome.as_ref().unwrap().summary;
    let check = live.check.as_ref().unwrap().as_ref().unwrap();
    linesail::app::summary::check_text(get(run), get(check))
}

/// The rounding floor's text for a figure, as the summary shows it.
pub(super) fn probe_shown(
    h: &Harness<'static, LinesailApp>,
    get: fn(&linesail::Summary) -> Option<f64>,
) -> (String, bool) {
    let live = h.state().live();
    let run = &live.outcome.as_ref().unwrap().summary;
    let reruns = live.probe.as_ref().unwrap().as_ref().unwrap();
    let values: Vec<Option<f64>> = std::iter::once(run).chain(reruns).map(get).collect();
    linesail::app::summary::probe_text(&values)
}

/// Steps frames until the Map panel has every cell.
pub(super) fn map_complete(h: &mut Harness<'static, LinesailApp>) {
    let start = Instant::now();
    while h.state().map_panel().spec().is_none() || h.state().map_panel().pending() {
        h.step();
        std::thread::sleep(Duration::from_millis(5));
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "the map never finished: {:?}",
            h.state().map_panel().progress()
        );
    }
    h.step();
}

pub(super) fn ground_data() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ground_test.csv")
}

/// A file dropped on the window, as the desktop delivers it: a path.
#[derive(Debug)]
pub(super) struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// Writes `h`'s picture as an RGB PNG to `assets/NAME`.
pub(super) fn picture(h: &mut Harness<'static, LinesailApp>, name: &str) {
    let img = h.render().expect("the app renders");
    let rgb = image::DynamicImage::ImageRgba8(img).to_rgb8();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(name);
    rgb.save(&path).unwrap();
}

/// The screen position in the view of a point (ft) of the scene shown.
pub(super) fn on_screen(h: &Harness<'static, LinesailApp>, p: glam::DVec2) -> egui::Pos2 {
    use linesail::view::paint::{mapping, VIEW_LABEL};
    let rect = h.get_by_label(VIEW_LABEL).rect();
    let scene = h.state().scene().unwrap();
    mapping(rect, &scene, h.state().view()).to_screen(p)
}

/// Steps frames until the Compare run and its checks are in.
pub(super) fn settle_compare(h: &mut Harness<'static, LinesailApp>) {
    settle_until(
        h,
        |app| app.compare().is_some_and(|r| !r.live.busy()),
        "the compare run",
    );
}

/// The screen rectangle of `pane`'s tile.
pub(super) fn pane_rect(
    h: &Harness<'static, LinesailApp>,
    pane: linesail::app::layout::Pane,
) -> egui::Rect {
    let layout = h.state().layout();
    linesail::app::layout::tile_of(layout, pane)
        .and_then(|id| layout.tiles.rect(id))
        .unwrap_or_else(|| panic!("{pane:?} is drawn"))
}

/// A primary-button drag from `from` to `to` in ten moves, a frame each.
pub(super) fn drag(h: &mut Harness<'static, LinesailApp>, from: egui::Pos2, to: egui::Pos2) {
    h.event(egui::Event::PointerMoved(from));
    h.step();
    pointer(h, from, true);
    h.step();
    for k in 1..=10 {
        h.event(egui::Event::PointerMoved(
            from + (to - from) * (k as f32 / 10.0),
        ));
        h.step();
    }
    pointer(h, to, false);
    h.step();
    h.step();
}

/// The box Fit chain gives at the run's line stretch.
pub(super) fn chain_box_at_line_stretch(
    h: &Harness<'static, LinesailApp>,
) -> linesail::view::ViewBox {
    let out = h.state().live().outcome.clone().unwrap();
    let t = out.summary.line_stretch_s.unwrap();
    linesail::view::Scene::at_times(&out, &[t])
        .unwrap()
        .chain_box()
}
