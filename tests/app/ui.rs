//! The real app, driven through egui_kittest on the software adapter: sliders re-run the
//! model, the scrub bar and the keys move the time, play advances it, files open and save.

use eframe::egui::{self, Key, Modifiers};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use linesail::app::picker::Backend;
use linesail::app::timeline_bar::SCRUB_LABEL;
use linesail::app::LinesailApp;
use std::time::{Duration, Instant};

fn harness() -> Harness<'static, LinesailApp> {
    harness_stepping(0.25)
}

/// The app with frames `step_dt` seconds apart in its input clock.
fn harness_stepping(step_dt: f32) -> Harness<'static, LinesailApp> {
    let mut h = harness_unsettled(step_dt);
    settle(&mut h);
    h
}

/// The app before its first frame, its run not yet started.
fn harness_unsettled(step_dt: f32) -> Harness<'static, LinesailApp> {
    harness_sized(step_dt, egui::vec2(1500.0, 900.0))
}

/// The app in a window of `size` points, before its first frame.
fn harness_sized(step_dt: f32, size: egui::Vec2) -> Harness<'static, LinesailApp> {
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
fn pick_case(h: &mut Harness<'static, LinesailApp>, name: &str) {
    h.get_by_label("built-in cases").click();
    h.step();
    h.step();
    h.get_by_label(name).click();
    h.step();
}

/// A primary click at `at`: hover, press, release, a frame after each.
fn click(h: &mut Harness<'static, LinesailApp>, at: egui::Pos2) {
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
fn open_fields(h: &mut Harness<'static, LinesailApp>, section: &str) {
    h.get_by_label("All case fields").click();
    h.step();
    h.get_by_label(section).click();
    h.step();
    h.step();
}

/// Picks `model` in the editor's bag model combo (the bag's fields open).
fn choose_bag_model(h: &mut Harness<'static, LinesailApp>, model: &str) {
    h.get_by_label("model").click();
    h.step();
    h.step();
    h.get_by_label(model).click();
    h.step();
}

fn settle(h: &mut Harness<'static, LinesailApp>) {
    settle_until(h, |app| !app.live().busy(), "the run");
}

/// Steps frames until `done` holds of the app (at most a minute), then one more.
fn settle_until(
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

fn line_stretch(h: &Harness<'static, LinesailApp>) -> f64 {
    h.state()
        .live()
        .outcome
        .as_ref()
        .unwrap()
        .summary
        .line_stretch_s
        .unwrap()
}

#[test]
fn moving_a_slider_reruns_and_changes_the_summary() {
    let mut h = harness();
    let before = line_stretch(&h);
    assert_eq!(h.state().case().flight.aoa_deg, 20.0);
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "angle of attack")
        .set_value_accesskit(5.0);
    h.step();
    assert_eq!(h.state().case().flight.aoa_deg, 5.0);
    settle(&mut h);
    let after = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(after.case.flight.aoa_deg, 5.0);
    assert_ne!(after.summary.line_stretch_s.unwrap(), before);
    // The summary panel shows the new figure.
    let shown = format!("{:.4}", after.summary.line_stretch_s.unwrap());
    assert!(
        h.query_by_label(&shown).is_some(),
        "summary does not show {shown}"
    );
    // The view's title names what the slider set; Reset takes it back to the name.
    let title = h.state().scene().unwrap().title;
    assert_eq!(
        title,
        "F-111 release, Mach 1.28, 20 deg [set flight.aoa_deg = 5 deg]"
    );
    h.get_by_label("Reset").click();
    h.step();
    settle(&mut h);
    assert_eq!(
        h.state().scene().unwrap().title,
        "F-111 release, Mach 1.28, 20 deg"
    );
}

#[test]
fn scrubbing_changes_the_frame_shown() {
    let mut h = harness();
    // The paper's F-111, whose look stays put when the resolved model's numbers move (as in
    // the render goldens), with the plots closed: the snapshot is of the view and the
    // timeline, not of the model's figures.
    pick_case(&mut h, "f111_paper");
    settle(&mut h);
    h.get_by_label("Plots").click();
    h.step();
    let bar = h.get_by_label(SCRUB_LABEL).rect();
    let at = |f: f32| egui::pos2(bar.left() + f * bar.width(), bar.center().y);
    // Press at 30 % of the run: the time moves on press, before any release.
    h.hover_at(at(0.3));
    h.event(egui::Event::PointerButton {
        pos: at(0.3),
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    h.step();
    let end = *h.state().live().times.last().unwrap();
    let t = h.state().time().t_s;
    assert!((t - 0.3 * end).abs() < 0.01 * end, "t = {t}, end = {end}");
    assert!(h.state().time().scrubbing);
    let shown = h.state().scene().unwrap().instants[0].t_s;
    assert!(
        (shown - t).abs() <= 0.001,
        "the view shows {shown} s at {t} s"
    );
    h.event(egui::Event::PointerButton {
        pos: at(0.3),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    h.step();
    assert!(!h.state().time().scrubbing);
    h.remove_cursor();
    h.step();
    // The picture, compared with a snapshot rendered here, with the numbers that are not
    // the view's masked: the summary (from its table's header to the line under it) and
    // the run-time label, across the controls' tile.
    let layout = h.state().layout();
    let controls = linesail::app::layout::tile_of(layout, linesail::app::layout::Pane::Controls)
        .and_then(|id| layout.tiles.rect(id))
        .expect("the controls' tile is drawn");
    let panel_right = controls.right();
    let first = h.get_by_label("figure").rect();
    let last = h
        .get_by_label_contains("snatch loads: the largest riser tension")
        .rect();
    h.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, first.top() - 2.0),
        egui::pos2(panel_right, last.bottom() + 2.0),
    ));
    let label = h.get_by_label_contains("run took").rect();
    h.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, label.top()),
        egui::pos2(panel_right, label.bottom()),
    ));
    h.snapshot("app_scrubbed_to_30_percent");
}

#[test]
fn play_advances_time_at_the_chosen_speed_of_the_wall_clock() {
    let mut h = harness();
    h.get_by_label("Start").click();
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    let speed = h.state().time().speed;
    assert_eq!(speed, 0.1);
    // Playback runs on the wall clock between frames: the time shown after the last frame
    // is the speed times the wall time from the frame that started it to the last one. So
    // it lies between speed x (time between the two frames' calls) and speed x (time from
    // before the first call to after the last).
    let outer = Instant::now();
    h.get_by_label("Play").click();
    h.step();
    let inner = Instant::now();
    assert!(h.state().time().playing);
    std::thread::sleep(Duration::from_millis(300));
    h.step();
    let inner_s = inner.elapsed().as_secs_f64();
    h.step();
    let outer_s = outer.elapsed().as_secs_f64();
    let t = h.state().time().t_s;
    assert!(
        speed * inner_s <= t && t <= speed * outer_s,
        "t = {t} s after {inner_s:.3} to {outer_s:.3} s of wall time at {speed}x"
    );
    h.get_by_label("Pause").click();
    h.step();
    assert!(!h.state().time().playing);
    let paused = h.state().time().t_s;
    std::thread::sleep(Duration::from_millis(50));
    h.step();
    h.step();
    assert_eq!(h.state().time().t_s, paused, "a paused time stays put");
}

#[test]
fn the_keys_drive_the_timeline() {
    let mut h = harness();
    let times = h.state().live().times.clone();
    h.key_press(Key::Home);
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    h.key_press(Key::ArrowRight);
    h.step();
    assert_eq!(h.state().time().t_s, times[1]);
    h.key_press(Key::ArrowLeft);
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    h.key_press(Key::End);
    h.step();
    assert_eq!(h.state().time().t_s, *times.last().unwrap());
    h.key_press(Key::Space);
    h.step();
    assert!(h.state().time().playing);
    h.key_press(Key::Space);
    h.step();
    assert!(!h.state().time().playing);
}

/// Clicks a toolbar file button and chooses `path` in the file browser that opens: typed
/// into its file-name field, then Enter.
fn file_dialog(h: &mut Harness<'static, LinesailApp>, button: &str, path: &str) {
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
fn fill_file_browser(h: &mut Harness<'static, LinesailApp>, path: &str) {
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

#[test]
fn a_bad_case_file_shows_its_error_and_keeps_the_case() {
    let mut h = harness();
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.ron");
    std::fs::write(&bad, "Case(\n  flight: (mach: ),\n)").unwrap();
    let before = h.state().case().clone();
    file_dialog(&mut h, "Open case...", bad.to_str().unwrap());
    let status = h.state().status().expect("a status line").clone();
    assert!(status.error);
    assert!(
        status.text.contains(&format!("{}:2:", bad.display())),
        "{}",
        status.text
    );
    assert_eq!(h.state().case(), &before);
    assert!(
        h.query_by_label_contains("bad.ron:2:").is_some(),
        "the error is on screen"
    );
}

#[test]
fn save_and_reopen_gives_the_same_case() {
    let mut h = harness();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "tie strength")
        .set_value_accesskit(750.0);
    h.step();
    settle(&mut h);
    let saved = h.state().case().clone();
    assert_eq!(saved.ties.strength_lb, 750.0);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mine.ron");
    file_dialog(&mut h, "Save case as...", path.to_str().unwrap());
    assert!(path.exists());
    h.get_by_label("Reset").click();
    h.step();
    settle(&mut h);
    assert_eq!(h.state().case().ties.strength_lb, 150.0);
    file_dialog(&mut h, "Open case...", path.to_str().unwrap());
    settle(&mut h);
    assert_eq!(h.state().case(), &saved);
}

#[test]
fn exports_write_png_and_csv() {
    let mut h = harness();
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("view.png");
    let csv = dir.path().join("history.csv");
    file_dialog(&mut h, "Export PNG...", png.to_str().unwrap());
    assert!(
        !h.state().status().unwrap().error,
        "{:?}",
        h.state().status()
    );
    // The file is the view as shown (its scene and pan/zoom) drawn off-screen by the same
    // renderer the headless `render` uses, pixel for pixel.
    let img = crate::common::png_of_size(&png, (1600, 900));
    let scene = h.state().scene().unwrap();
    let t = h.state().time().t_s;
    assert!(
        (scene.instants[0].t_s - t).abs() <= 0.001,
        "the instant shown"
    );
    let mut gpu = linesail::render::Headless::new().unwrap();
    let want =
        linesail::render::render_scene(&mut gpu, &scene, *h.state().view(), [1600, 900]).unwrap();
    assert!(
        img == want,
        "the exported PNG is not the view rendered off-screen"
    );
    file_dialog(&mut h, "Export CSV...", csv.to_str().unwrap());
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), h.state().live().times.len() + 1);
}

#[test]
fn export_report_writes_the_page_the_command_line_writes() {
    let mut h = harness();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "tie strength")
        .set_value_accesskit(750.0);
    h.step();
    settle(&mut h);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("report.html");
    file_dialog(&mut h, "Export report...", path.to_str().unwrap());
    let status = h.state().status().unwrap();
    assert!(!status.error, "{status:?}");
    let html = std::fs::read_to_string(&path).unwrap();
    let p = crate::common::page::parse(&html);
    crate::common::page::check_figures(&p);
    assert_eq!(p.data["run"]["overrides"]["ties.strength_lb"], 750.0);
    assert_eq!(p.pngs.len(), 3, "the renderer's pictures");
    // The same page as `linesail report` of the same case and override, but for the lines
    // that say when, how long and by which command.
    let cli = dir.path().join("cli.html");
    let o = crate::common::linesail(&[
        "report",
        "f111",
        "--set",
        "ties.strength_lb=750",
        "--out",
        cli.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", crate::common::stderr(&o));
    let strip = |t: &str| {
        crate::common::page::without_date(t)
            .lines()
            .filter(|l| !l.starts_with("<tr><th>command</th>"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let (a, b) = (strip(&html), strip(&std::fs::read_to_string(&cli).unwrap()));
    let differ = a.lines().zip(b.lines()).position(|(x, y)| x != y);
    assert!(
        a == b,
        "the app's and the command line's reports differ first at line {differ:?}"
    );
}

#[test]
fn pinning_a_baseline_shows_its_values_and_the_difference() {
    let mut h = harness();
    let pinned = h.state().live().outcome.as_ref().unwrap().summary.clone();
    h.get_by_label("Pin baseline").click();
    h.step();
    assert!(h.state().has_baseline());
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "pilot drag area")
        .set_value_accesskit(4.0);
    h.step();
    settle(&mut h);
    let now = h.state().live().outcome.as_ref().unwrap().summary.clone();
    assert_eq!(now.line_nodes, pinned.line_nodes);
    assert!(h.query_by_label("baseline").is_some() && h.query_by_label("change").is_some());
    // The row of each figure: its value now, the baseline's, and the difference, as the
    // summary formats them (s to 4 places, lb and ft/s whole).
    type Row = (&'static str, Option<f64>, Option<f64>, fn(f64) -> String);
    let rows: [Row; 3] = [
        (
            "line stretch, s",
            now.line_stretch_s,
            pinned.line_stretch_s,
            |x| format!("{x:.4}"),
        ),
        (
            "canopy stretch, s",
            now.canopy_stretch_s,
            pinned.canopy_stretch_s,
            |x| format!("{x:.4}"),
        ),
        (
            "peak riser tension, lb",
            Some(now.peak_riser_tension_lb),
            Some(pinned.peak_riser_tension_lb),
            |x| format!("{x:.0}"),
        ),
    ];
    for (label, value, base, fmt) in rows {
        let row = h.get_by_label(label).rect();
        let in_row = |text: &str| {
            h.query_all_by_label(text)
                .any(|n| (n.rect().center().y - row.center().y).abs() < 4.0)
        };
        let (v, b) = (value.unwrap(), base.unwrap());
        assert_ne!(v, b, "{label}: the pilot change moved nothing");
        for text in [fmt(v), fmt(b), format!("{:+.4}", v - b)] {
            assert!(in_row(&text), "{label}: no {text} in its row");
        }
    }
}

#[test]
fn the_overlay_toggle_draws_several_instants() {
    let mut h = harness();
    assert_eq!(h.state().scene().unwrap().instants.len(), 1);
    h.get_by_label("Overlay").click();
    h.step();
    let scene = h.state().scene().unwrap();
    // Every 0.05 s before line stretch, and that instant: 0, 0.05, ..., line stretch.
    let ls = line_stretch(&h);
    let every = (0..).take_while(|k| f64::from(*k) * 0.05 < ls).count();
    assert!(every >= 3, "line stretch {ls} s");
    assert_eq!(
        scene.instants.len(),
        every + 1,
        "{:?}",
        scene.instants.iter().map(|i| i.t_s).collect::<Vec<_>>()
    );
}

/// A new app started with `store` as its storage, its first run in.
fn reopened(store: Memory) -> Harness<'static, LinesailApp> {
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
struct Memory(std::collections::HashMap<String, String>);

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

#[test]
fn the_last_case_and_playback_settings_persist() {
    use eframe::App;
    let mut h = harness();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "Mach")
        .set_value_accesskit(1.1);
    h.step();
    settle(&mut h);
    let mut store = Memory::default();
    h.state_mut().save(&mut store);
    let settings: linesail::app::settings::Settings =
        eframe::get_value(&store, eframe::APP_KEY).unwrap();
    let saved =
        linesail::case::from_ron(settings.last_case_ron.as_deref().unwrap(), "saved").unwrap();
    assert_eq!(&saved, h.state().case());
    assert_eq!(saved.flight.mach, 1.1);
    assert_eq!(settings.time.speed, h.state().time().speed);

    // A new app started with that storage opens the same case.
    let again = reopened(store);
    assert_eq!(again.state().case(), &saved);
}

#[test]
fn speed_loop_overlay_and_panels_set_in_the_ui_persist() {
    use eframe::App;
    use linesail::app::settings::Settings;
    let mut h = harness();
    let before = h.state().time().clone();
    assert!(before.looping && h.query_by_label_contains("separation, ft").is_some());
    assert_eq!(h.state().scene().unwrap().instants.len(), 1);
    h.get_by_label("Loop").click();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "x real time")
        .set_value_accesskit(0.5);
    h.get_by_label("Overlay").click();
    h.get_by_label("Plots").click();
    h.step();
    h.step();
    let mut store = Memory::default();
    h.state_mut().save(&mut store);
    let saved: Settings = eframe::get_value(&store, eframe::APP_KEY).unwrap();
    assert_eq!(
        (
            saved.time.speed,
            saved.time.looping,
            saved.overlay,
            linesail::app::layout::is_open(
                saved.layout.as_ref().unwrap(),
                linesail::app::layout::Pane::Plots
            )
        ),
        (0.5, false, true, false)
    );
    // A new app started with that storage reads them back and shows them.
    let mut again = reopened(store);
    let time = again.state().time();
    assert_eq!((time.speed, time.looping), (0.5, false));
    assert!(
        again.query_by_label_contains("separation, ft").is_none(),
        "the plots panel stays closed"
    );
    assert!(
        again.state().scene().unwrap().instants.len() > 1,
        "the overlay stays on"
    );
    // And the widgets hold them: the Loop box, clicked once more, turns looping back on.
    again.get_by_label("Loop").click();
    again.step();
    assert!(again.state().time().looping);
}

#[test]
fn clicking_a_plot_sets_the_time_under_the_click() {
    let mut h = harness();
    h.get_by_label("Start").click();
    h.step();
    assert_eq!(h.state().time().t_s, 0.0);
    // The separation plot's frame on screen and its time axis, from egui_plot's memory.
    let memory = egui_plot::PlotMemory::load(&h.ctx, linesail::app::plots::plot_id("separation"))
        .expect("the separation plot was drawn");
    let transform = memory.transform();
    let (frame, bounds) = (*transform.frame(), *transform.bounds());
    let (t0, t1) = (bounds.min()[0], bounds.max()[0]);
    let end = *h.state().live().times.last().unwrap();
    assert!(
        t0 <= 0.0 && t1 >= end,
        "the plot shows {t0}..{t1} s of a {end} s run"
    );
    // Click 60 % of the way across, below the legend (top left): the time is the click's x
    // read on that axis, to within one sample (1 ms).
    let x = frame.left() + 0.6 * frame.width();
    let at = egui::pos2(x, frame.top() + 0.75 * frame.height());
    let want = t0 + f64::from((x - frame.left()) / frame.width()) * (t1 - t0);
    click(&mut h, at);
    h.step();
    let t = h.state().time().t_s;
    assert!(
        (t - want).abs() <= 0.001,
        "clicked {want:.4} s, shows {t:.4} s"
    );
}

#[test]
fn the_field_editor_changes_any_case_field() {
    let mut h = harness();
    open_fields(&mut h, "bag");
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "ejection speed, ft/s")
        .set_value_accesskit(80.0);
    h.step();
    assert_eq!(h.state().case().bag.ejection_speed_ft_s, 80.0);
    settle(&mut h);
    assert_eq!(
        h.state()
            .live()
            .outcome
            .as_ref()
            .unwrap()
            .case
            .bag
            .ejection_speed_ft_s,
        80.0
    );
    // A value out of range is refused with its reason, and the case stays.
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "weight, lb")
        .set_value_accesskit(-3.0);
    h.step();
    h.step();
    assert_eq!(h.state().case().bag.weight_lb, 20.0);
    assert!(
        h.query_by_label_contains("must be > 0").is_some(),
        "the error is shown"
    );
}

#[test]
fn the_field_editor_turns_the_zigzag_control_on() {
    // A tall window, so that the lines' fields fit.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1700.0));
    settle(&mut h);
    open_fields(&mut h, "lines");
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "zigzag damping")
        .set_value_accesskit(0.3);
    h.step();
    assert_eq!(h.state().case().lines.zigzag_damping, 0.3);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(out.case.lines.zigzag_damping, 0.3);
    // The run is the library's for that case.
    let want = linesail::run(&out.case).unwrap();
    assert_eq!(out.summary.line_stretch_s, want.summary.line_stretch_s);
}

#[test]
fn the_case_picker_loads_a_builtin_case() {
    let mut h = harness();
    pick_case(&mut h, "ground");
    settle(&mut h);
    assert_eq!(h.state().case().name, "Ground ejection test");
    assert_eq!(
        h.state().live().outcome.as_ref().unwrap().case.name,
        "Ground ejection test"
    );
}

#[test]
fn the_event_buttons_jump_to_their_events() {
    let mut h = harness();
    let s = h.state().live().outcome.as_ref().unwrap().summary.clone();
    h.get_by_label("Canopy stretch").click();
    h.step();
    assert_eq!(h.state().time().t_s, s.canopy_stretch_s.unwrap());
    h.get_by_label("Line stretch").click();
    h.step();
    assert_eq!(h.state().time().t_s, s.line_stretch_s.unwrap());
    // The tie-break list: its first entry is the first tie that broke.
    let first_tie = s
        .events
        .iter()
        .find(|e| matches!(e.kind, linesail::sim::EventKind::TieBreak { .. }))
        .unwrap();
    h.get_by_label("jump to a tie break").click();
    h.step();
    h.step();
    h.get_by_label_contains(&format!("node {} at", first_tie.node))
        .click();
    h.step();
    assert_eq!(h.state().time().t_s, first_tie.t_s);
}

fn pointer(h: &Harness<'static, LinesailApp>, pos: egui::Pos2, pressed: bool) {
    h.event(egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
}

#[test]
fn the_view_pans_zooms_and_fits() {
    use linesail::view::paint::VIEW_LABEL;
    // Frames 50 ms apart, so that two clicks fit in egui's 0.3 s double-click delay.
    let mut h = harness_stepping(0.05);
    let opened = h
        .state()
        .view()
        .view_box
        .expect("framed on the chain at first");
    let centre = h.get_by_label(VIEW_LABEL).rect().center();
    // Drag 100 points right: the picture follows the pointer, so the box moves left.
    h.event(egui::Event::PointerMoved(centre));
    pointer(&h, centre, true);
    h.step();
    for k in 1..=5 {
        h.event(egui::Event::PointerMoved(
            centre + egui::vec2(20.0 * k as f32, 0.0),
        ));
        h.step();
    }
    pointer(&h, centre + egui::vec2(100.0, 0.0), false);
    h.step();
    let panned = h.state().view().view_box.expect("a pan keeps a view box");
    assert!(
        panned.center().x < opened.center().x - 1.0,
        "{panned:?} against {opened:?}"
    );
    // Scroll up over the view: zoom in (a smaller box).
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, 200.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: Modifiers::NONE,
    });
    for _ in 0..100 {
        h.step();
    }
    let zoomed = h.state().view().view_box.unwrap();
    assert!(
        zoomed.size().x < 0.8 * panned.size().x,
        "{zoomed:?} against {panned:?}"
    );
    // Double-click: the chain and bag at the time shown, filling the view.
    h.event(egui::Event::PointerMoved(centre));
    h.step();
    for _ in 0..2 {
        pointer(&h, centre, true);
        h.step();
        pointer(&h, centre, false);
        h.step();
    }
    let scene = h.state().scene().unwrap();
    assert_eq!(h.state().view().view_box, Some(scene.chain_box()));
    let fill = chain_fill(&h);
    assert!(
        fill[0] >= 0.6 || fill[1] >= 0.6,
        "the chain fills {fill:?} of the view"
    );
    // "Fit run": back to the whole run, in which this chain is small.
    h.get_by_label("Fit run").click();
    h.step();
    assert_eq!(h.state().view().view_box, None);
    let fill = chain_fill(&h);
    assert!(fill[0] < 0.6 && fill[1] < 0.6, "{fill:?}");
}

/// The fractions of the view's plot area, across and up, that the chain's bounding box
/// (attach point, nodes, bag and pilot at the time shown) covers on screen.
fn chain_fill(h: &Harness<'static, LinesailApp>) -> [f32; 2] {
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

#[test]
fn follow_keeps_the_bag_in_view_through_play() {
    use linesail::app::view_bar::FOLLOW_LABEL;
    use linesail::view::{Follow, Scene};
    let mut h = harness_stepping(0.05);
    h.get_by_label("Start").click();
    h.step();
    h.get_by_label(FOLLOW_LABEL).click();
    h.step();
    h.step();
    h.get_by_label("bag").click();
    h.step();
    h.step();
    assert_eq!(h.state().view().follow, Follow::Bag);
    let first = h.state().view().view_box.expect("following sets the box");
    h.get_by_label("Play").click();
    h.step();
    let out = h.state().live().outcome.clone().unwrap();
    let end = 0.9 * out.timeline.samples.last().unwrap().t_s;
    let start = Instant::now();
    let mut frames = 0;
    while h.state().time().t_s < end {
        assert!(start.elapsed() < Duration::from_secs(60), "play stalled");
        h.step();
        frames += 1;
        let t = h.state().time().t_s;
        let bag = Scene::at_times(&out, &[t]).unwrap().instants[0].bag;
        let shown = h.state().view().view_box.unwrap();
        assert!(
            (shown.min.cmple(bag) & bag.cmple(shown.max)).all(),
            "at {t} s the bag {bag} is outside the view {shown:?}"
        );
        assert!(
            (shown.size() - first.size()).length() < 1e-6,
            "the size holds"
        );
    }
    // The bag travelled out of the box the view began with: without the follow it would
    // have left the view.
    let bag = Scene::at_times(&out, &[h.state().time().t_s])
        .unwrap()
        .instants[0]
        .bag;
    assert!(!(first.min.cmple(bag) & bag.cmple(first.max)).all());
    assert!(frames >= 3, "{frames} frames");
    // A drag stops it.
    let centre = h
        .get_by_label(linesail::view::paint::VIEW_LABEL)
        .rect()
        .center();
    h.get_by_label("Pause").click();
    h.step();
    h.event(egui::Event::PointerMoved(centre));
    pointer(&h, centre, true);
    h.step();
    h.event(egui::Event::PointerMoved(centre + egui::vec2(40.0, 0.0)));
    h.step();
    pointer(&h, centre + egui::vec2(40.0, 0.0), false);
    h.step();
    assert_eq!(h.state().view().follow, Follow::Off);
}

#[test]
fn the_colour_list_colours_the_chain_by_tension_or_strain() {
    use linesail::app::view_bar::COLOUR_LABEL;
    use linesail::view::paint::ChainColour;
    let mut h = harness();
    for (name, want) in [
        ("tension", ChainColour::Tension),
        ("strain", ChainColour::Strain),
        ("instant", ChainColour::Instant),
    ] {
        h.get_by_label(COLOUR_LABEL).click();
        h.step();
        h.step();
        h.get_by_label(name).click();
        h.step();
        assert_eq!(h.state().view().colour, want);
    }
}

#[test]
fn the_bag_inset_is_switched_on_with_its_magnification() {
    let mut h = harness();
    assert_eq!(h.state().view().inset, None);
    h.get_by_label("bag inset").click();
    h.step();
    assert_eq!(h.state().view().inset, Some(4.0));
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "magnification")
        .set_value_accesskit(8.0);
    h.step();
    assert_eq!(h.state().view().inset, Some(8.0));
    h.get_by_label("bag inset").click();
    h.step();
    assert_eq!(h.state().view().inset, None);
}

#[test]
fn a_baseline_can_be_cleared() {
    let mut h = harness();
    h.get_by_label("Pin baseline").click();
    h.step();
    assert!(h.state().has_baseline());
    h.get_by_label("Clear baseline").click();
    h.step();
    assert!(!h.state().has_baseline());
}

/// The resolution check's text for a figure, as the summary shows it.
fn check_shown(
    h: &Harness<'static, LinesailApp>,
    get: fn(&linesail::Summary) -> Option<f64>,
) -> (String, bool) {
    let live = h.state().live();
    let run = &live.outcome.as_ref().unwrap().summary;
    let check = live.check.as_ref().unwrap().as_ref().unwrap();
    linesail::app::summary::check_text(get(run), get(check))
}

#[test]
fn the_summary_shows_the_resolution_check_at_twice_the_nodes() {
    let h = harness();
    let live = h.state().live();
    let check = live.check.as_ref().unwrap().as_ref().unwrap();
    let run = &live.outcome.as_ref().unwrap().summary;
    assert_eq!(
        (check.line_nodes, check.canopy_nodes),
        (2 * run.line_nodes, 2 * run.canopy_nodes)
    );
    for get in [
        (|s: &linesail::Summary| s.line_stretch_s) as fn(&linesail::Summary) -> Option<f64>,
        |s| s.canopy_stretch_s,
        |s| s.max_overshoot_ft,
    ] {
        let (text, _) = check_shown(&h, get);
        assert!(text.ends_with(" %"), "{text}");
        // Two figures may move by the same rounded amount: any node with the text.
        assert!(
            h.query_all_by_label(&text).next().is_some(),
            "the summary does not show {text}"
        );
    }
    // The resolved F-111 moves under 1 % in canopy stretch at 2x: not flagged.
    assert!(!check_shown(&h, |s| s.canopy_stretch_s).1);
}

#[test]
fn the_summary_shows_the_resolution_check_at_half_the_step() {
    let h = harness();
    let live = h.state().live();
    let half = live.check_step.as_ref().unwrap().as_ref().unwrap();
    let run = &live.outcome.as_ref().unwrap().summary;
    assert_eq!(
        (half.line_nodes, half.canopy_nodes),
        (run.line_nodes, run.canopy_nodes)
    );
    assert!((half.dt_s / run.dt_s - 0.5).abs() < 1e-12);
    assert!(h.query_by_label("dt/2").is_some(), "no dt/2 column");
    for get in [
        (|s: &linesail::Summary| s.line_stretch_s) as fn(&linesail::Summary) -> Option<f64>,
        |s| s.canopy_stretch_s,
    ] {
        let (text, _) = linesail::app::summary::check_text(get(run), get(half));
        assert!(text.ends_with(" %"), "{text}");
        assert!(
            h.query_all_by_label(&text).next().is_some(),
            "the summary does not show {text}"
        );
    }
}

/// The rounding floor's text for a figure, as the summary shows it.
fn probe_shown(
    h: &Harness<'static, LinesailApp>,
    get: fn(&linesail::Summary) -> Option<f64>,
) -> (String, bool) {
    let live = h.state().live();
    let run = &live.outcome.as_ref().unwrap().summary;
    let reruns = live.probe.as_ref().unwrap().as_ref().unwrap();
    let values: Vec<Option<f64>> = std::iter::once(run).chain(reruns).map(get).collect();
    linesail::app::summary::probe_text(&values)
}

#[test]
fn the_summary_shows_the_rounding_floor_over_reruns_that_move_only_the_rounding() {
    // A tall window, so that the editor's bag fields fit under the summary.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1700.0));
    settle(&mut h);
    let live = h.state().live();
    let run = &live.outcome.as_ref().unwrap().summary;
    let reruns = live.probe.as_ref().unwrap().as_ref().unwrap();
    assert_eq!(reruns.len(), linesail::study::rounding::PROBES);
    for r in reruns {
        assert_eq!(
            (r.line_nodes, r.canopy_nodes),
            (run.line_nodes, run.canopy_nodes)
        );
        assert!(r.courant != run.courant && (r.courant / run.courant - 1.0).abs() <= 1.0000001e-12);
    }
    assert!(h
        .query_by_label_contains("rounding floor: range over the median of the run and 12 reruns")
        .is_some());
    // The default F-111's (the body bag's) canopy stretch moves under 1 % and is not
    // flagged; every one of the 13 runs sails.
    let (text, flagged) = probe_shown(&h, |s| s.canopy_stretch_s);
    assert!(!flagged, "{text}");
    assert!(
        h.query_all_by_label(&text).next().is_some(),
        "the summary does not show {text}"
    );
    assert!(h.query_by_label("13 of 13").is_some());
    // With MODEL.md's point bag, set in the editor, the sailing F-111's peak riser tension
    // is decided by which tie breaks on which step: it spreads past 5 % over the reruns
    // (docs/validation/rounding.md) and is flagged.
    open_fields(&mut h, "bag");
    choose_bag_model(&mut h, "point");
    settle(&mut h);
    assert_eq!(h.state().case().bag.model, linesail::case::BagModel::Point);
    let (text, flagged) = probe_shown(&h, |s| Some(s.peak_riser_tension_lb));
    assert!(flagged, "{text}");
    assert!(text.ends_with(" %"), "{text}");
    assert!(
        h.query_all_by_label(&text).next().is_some(),
        "the summary does not show {text}"
    );
}

#[test]
fn hovering_the_rounding_floor_says_it_is_a_lower_bound() {
    use linesail::app::summary::PROBE_LOWER_BOUND;
    let mut h = harness();
    let label = "rounding floor: range over the median of the run and 12 reruns";
    assert!(h.query_by_label_contains(PROBE_LOWER_BOUND).is_none());
    let at = h.get_by_label_contains(label).rect().center();
    h.hover_at(at);
    // Past egui's tooltip delay.
    let start = Instant::now();
    while h.query_by_label_contains(PROBE_LOWER_BOUND).is_none() {
        h.step();
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "no hover text on the rounding floor's label"
        );
    }
    h.remove_cursor();
    h.run();
    assert!(h.query_by_label_contains(PROBE_LOWER_BOUND).is_none());
}

#[test]
fn the_check_and_the_probe_arriving_do_not_move_the_view() {
    // The summary's 2x and rounding columns fill in after the run is shown: the layout
    // must not jump when they do (a wider left panel would narrow the view, and a
    // picture exported then would not be the size of the view seen before).
    let mut h = harness_unsettled(0.25);
    let start = Instant::now();
    let mut frames_shown = 0;
    let before = loop {
        h.step();
        let live = h.state().live();
        if live.outcome.is_some() && live.probe.is_none() {
            frames_shown += 1;
            if frames_shown == 2 {
                break h.get_by_label(SCRUB_LABEL).rect();
            }
        } else {
            frames_shown = 0;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the run never came in before its probe"
        );
        std::thread::sleep(Duration::from_millis(1));
    };
    settle(&mut h);
    assert!(h.state().live().probe.as_ref().unwrap().is_ok());
    let after = h.get_by_label(SCRUB_LABEL).rect();
    assert_eq!(before, after, "the timeline (and the view above it) moved");
}

#[test]
fn the_ground_test_takes_one_path_whatever_the_rounding() {
    let mut h = harness();
    pick_case(&mut h, "ground");
    settle(&mut h);
    for get in [
        (|s: &linesail::Summary| s.line_stretch_s) as fn(&linesail::Summary) -> Option<f64>,
        |s| s.canopy_stretch_s,
        |s| Some(s.peak_riser_tension_lb),
    ] {
        let (text, flagged) = probe_shown(&h, get);
        assert!(!flagged, "{text}");
        assert!(
            h.query_all_by_label(&text).next().is_some(),
            "the summary does not show {text}"
        );
    }
}

#[test]
fn the_node_load_picker_reruns_with_the_paper_s_scheme_and_the_check_flags_it() {
    let mut h = harness();
    assert_eq!(
        h.state().case().aero.node_load,
        linesail::case::NodeLoad::Centred
    );
    h.get_by_label("node load").click();
    h.step();
    h.step();
    h.get_by_label("paper").click();
    h.step();
    assert_eq!(
        h.state().case().aero.node_load,
        linesail::case::NodeLoad::Paper
    );
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(out.case.aero.node_load, linesail::case::NodeLoad::Paper);
    // The paper's scheme on the resolved F-111 inputs: the largest overshoot moves by more
    // than 5 % at twice the nodes (7.4 %), and the summary shows it flagged.
    let (text, flagged) = check_shown(&h, |s| s.max_overshoot_ft);
    assert!(flagged, "{text}");
    assert!(
        h.query_by_label(&text).is_some(),
        "the summary does not show {text}"
    );
    // Back to the resolved scheme.
    h.get_by_label("node load").click();
    h.step();
    h.step();
    h.get_by_label("centred").click();
    h.step();
    settle(&mut h);
    let shown = &h.state().live().outcome.as_ref().unwrap().case;
    assert_eq!(shown.aero.node_load, linesail::case::NodeLoad::Centred);
}

#[test]
fn the_loads_show_in_the_summary_the_riser_plot_and_along_the_chain() {
    // A tall window, so that the editor's loads fields fit under the summary.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1300.0));
    settle(&mut h);
    let s = h.state().live().outcome.as_ref().unwrap().summary.clone();
    // The snatch loads and the smallest margin, raw, in the summary.
    let ls = s.loads.raw.line_stretch_snatch.unwrap().lb;
    let row = h.get_by_label("snatch at l.s., lb").rect();
    assert!(h
        .query_all_by_label(&format!("{ls:.0}"))
        .any(|n| (n.rect().center().y - row.center().y).abs() < 4.0));
    let m = s.loads.raw.smallest_margin.unwrap();
    assert!(h
        .query_by_label_contains(&format!(
            "smallest margin {:+.2} at segment {}",
            m.margin, m.segment
        ))
        .is_some());
    // On the sailing F-111 it is a lone peak near the riser, and the summary says so.
    assert!(m.lone_peak, "{m:?}");
    assert!(h
        .query_by_label_contains("a lone peak: one segment's, size to the filtered margin")
        .is_some());
    assert!(h.query_by_label("snatch at l.s., filtered, lb").is_none());
    // The tension along the chain: drawn with the strength (48 x 4000 lb on the lines).
    let chain = egui_plot::PlotMemory::load(&h.ctx, linesail::app::plots::plot_id("chain"))
        .expect("the chain plot was drawn");
    assert!(chain.bounds().max()[1] >= 192_000.0, "{:?}", chain.bounds());
    assert!(h.query_by_label_contains("largest so far").is_some());
    // Turn the telemetry filter on in the field editor: loads, filter, Hz.
    open_fields(&mut h, "loads");
    let field = h.get_by_label("filter, Hz");
    field.focus();
    h.step();
    h.key_press_modifiers(Modifiers::COMMAND, Key::A);
    h.get_by_label("filter, Hz").type_text("500");
    h.step();
    h.key_press(Key::Enter);
    h.step();
    assert_eq!(h.state().case().loads.filter_hz, Some(500.0));
    settle(&mut h);
    let f = h.state().live().outcome.as_ref().unwrap().summary.clone();
    let filtered = f.loads.filtered.as_ref().unwrap();
    let row = h.get_by_label("snatch at l.s., filtered, lb").rect();
    let want = format!("{:.0}", filtered.line_stretch_snatch.unwrap().lb);
    assert!(
        h.query_all_by_label(&want)
            .any(|n| (n.rect().center().y - row.center().y).abs() < 4.0),
        "no {want} in the filtered row"
    );
    // The riser plot shows the filtered reading when asked.
    assert!(h
        .query_by_label_contains("riser tension, filtered")
        .is_none());
    h.get_by_label(linesail::app::plots::FILTERED_LABEL).click();
    h.step();
    h.step();
    assert!(h
        .query_by_label_contains("riser tension, filtered")
        .is_some());
    assert!(h.query_by_label("riser tension, lb").is_none());
    // The choice persists with the other settings.
    let mut store = Memory::default();
    eframe::App::save(h.state_mut(), &mut store);
    let saved: linesail::app::settings::Settings =
        eframe::get_value(&store, eframe::APP_KEY).unwrap();
    assert!(saved.riser_filtered);
}

/// Steps frames until the Map panel has every cell.
fn map_complete(h: &mut Harness<'static, LinesailApp>) {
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

#[test]
fn the_map_panel_maps_the_case_and_a_click_loads_a_cell() {
    let mut h = harness();
    assert!(
        h.state().map_panel().spec().is_none(),
        "no map until the panel opens"
    );
    h.get_by_label("Map").click();
    h.step();
    map_complete(&mut h);
    let case = h.state().case().clone();
    let map = h.state().map_panel().map(&case).unwrap();
    // 9 angles x 11 pilot factors, each cell the library's run of its case.
    assert_eq!((map.spec.x.n, map.spec.y.n), (9, 11));
    for i in [0, 57, 98] {
        assert_eq!(map.items[i], map.spec.run_cell(&case, i), "cell {i}");
    }
    assert_eq!(map.point, Some([20.0, 1.0]));
    assert!(
        h.query_by_label_contains("At 20 deg: no line sail from pilot factor")
            .is_some(),
        "the panel gives the pilot factor without sail at the case's angle"
    );
    // The sizing answer over the map's angles: the largest per-angle smallest factor up to
    // the first angle at which every factor sails, said and its angle named.
    let sizing = map.sizing_answer().unwrap();
    let answers = map.pilot_answers().unwrap();
    let first_bad = answers
        .iter()
        .position(|a| a.grid.is_none())
        .unwrap_or(answers.len());
    assert!(first_bad > 0, "the F-111 at 0 deg does not sail");
    let worst = answers[..first_bad]
        .iter()
        .map(|a| a.grid.unwrap())
        .fold(f64::MIN, f64::max);
    let governing = sizing.answer.unwrap();
    assert_eq!(governing.grid, Some(worst));
    assert_eq!(sizing.up_to, Some(answers[first_bad - 1].at));
    let said = linesail::app::map_panel::sizing_text(0.0, &sizing);
    assert!(said.starts_with(&format!(
        "Sizing for no line sail over 0 to {:.0} deg: pilot factor {worst:.2}, governed by {:.0} deg",
        answers[first_bad - 1].at,
        governing.at
    )), "{said}");
    assert!(
        h.query_by_label_contains(&said).is_some(),
        "the panel says {said}"
    );
    // Click the cell at 30 deg and pilot factor 3.25 on the chart's own axes.
    let memory = egui_plot::PlotMemory::load(
        &h.ctx,
        linesail::charts::map::plot_id(linesail::app::MAP_ID),
    )
    .expect("the map chart was drawn");
    let at = memory
        .transform()
        .position_from_point(&egui_plot::PlotPoint::new(30.0, 3.25));
    click(&mut h, at);
    let clicked = h.state().case().clone();
    assert_eq!(
        (clicked.flight.aoa_deg, clicked.pilot.cds_scale),
        (30.0, 3.25)
    );
    // Only the mapped fields changed, so the map stays whole and only the point moves.
    assert!(!h.state().map_panel().pending());
    settle(&mut h);
    let live = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(live.summary, linesail::run(&clicked).unwrap().summary);
    assert_eq!(
        h.state().map_panel().map(&clicked).unwrap().point,
        Some([30.0, 3.25])
    );
    // Any other change renews the map: the Mach slider.
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "Mach")
        .set_value_accesskit(1.0);
    h.step();
    assert_eq!(h.state().map_panel().progress(), (0, 99));
    map_complete(&mut h);
    let case = h.state().case().clone();
    assert_eq!(case.flight.mach, 1.0);
    let map = h.state().map_panel().map(&case).unwrap();
    assert_eq!(map.items[40], map.spec.run_cell(&case, 40));
}

#[test]
fn a_case_change_cancels_the_map_in_flight() {
    let mut h = harness();
    h.get_by_label("Map").click();
    h.step();
    // Wait for the first cells, then change the case while the rest are being computed.
    let start = Instant::now();
    while h.state().map_panel().progress().0 < 3 {
        h.step();
        std::thread::sleep(Duration::from_millis(2));
        assert!(start.elapsed() < Duration::from_secs(60));
    }
    assert!(h.state().map_panel().pending());
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "tie strength")
        .set_value_accesskit(600.0);
    h.step();
    assert_eq!(h.state().map_panel().progress(), (0, 99));
    map_complete(&mut h);
    let case = h.state().case().clone();
    assert_eq!(case.ties.strength_lb, 600.0);
    let map = h.state().map_panel().map(&case).unwrap();
    // Every cell is of the new case, none left over from the cancelled map.
    for i in [0, 1, 2, 50] {
        assert_eq!(map.items[i], map.spec.run_cell(&case, i), "cell {i}");
    }
}

#[test]
fn export_animation_writes_the_run_as_a_gif_in_the_background() {
    let mut h = harness();
    // The ground test: a short run, few frames.
    pick_case(&mut h, "ground");
    settle(&mut h);
    let dir = tempfile::tempdir().unwrap();
    let gif_path = dir.path().join("run.gif");
    file_dialog(&mut h, "Export animation...", gif_path.to_str().unwrap());
    // The window stays live while the frames are drawn and encoded on their own thread.
    let start = Instant::now();
    let mut saw_progress = false;
    while h.state().exporting() {
        saw_progress |= h
            .state()
            .status()
            .is_some_and(|s| s.text.contains("exporting"));
        h.step();
        std::thread::sleep(Duration::from_millis(20));
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "the export never ended"
        );
    }
    let status = h.state().status().unwrap().clone();
    assert!(
        !status.error && status.text.starts_with("wrote"),
        "{status:?}"
    );
    assert!(saw_progress, "no progress was shown");
    // One frame per millisecond of the run, each 1280 x 720, played at 25 fps.
    let out = h.state().live().outcome.as_ref().unwrap();
    let want = linesail::view::scene::every_times(out, 0.001).len();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut d = opts
        .read_info(std::fs::File::open(&gif_path).unwrap())
        .unwrap();
    assert_eq!((d.width(), d.height()), (1280, 720));
    let mut frames = 0;
    while let Some(f) = d.read_next_frame().unwrap() {
        assert_eq!(f.delay, 4);
        frames += 1;
    }
    assert_eq!(frames, want);
    assert!(
        status.text.contains(&format!("wrote {want} frames")),
        "{status:?}"
    );
    // A wrong extension is refused on the status line, and nothing is written.
    let bad = dir.path().join("run.png");
    file_dialog(&mut h, "Export animation...", bad.to_str().unwrap());
    assert!(h.state().status().unwrap().error);
    assert!(!bad.exists());
}

fn ground_data() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ground_test.csv")
}

#[test]
fn measured_data_opens_from_the_toolbar_and_shows_its_fit_beside_the_model() {
    let mut h = harness();
    pick_case(&mut h, "ground");
    settle(&mut h);
    let path = ground_data();
    file_dialog(&mut h, "Open data...", path.to_str().unwrap());
    h.step();
    let data = h.state().data().expect("the data is loaded").clone();
    assert_eq!(data.frames.len(), 16);
    assert_eq!(data.events.len(), 2);
    // The panel's figures are the library's comparison with the run shown.
    let out = h.state().live().outcome.clone().unwrap();
    let want = linesail::measured::compare(&data, &out.timeline, &out.case);
    h.step();
    for (k, v) in want.rows() {
        assert!(
            h.query_all_by_label(&k).next().is_some(),
            "row {k} on screen"
        );
        assert!(h.query_by_label(&v).is_some(), "value {v} on screen");
    }
    // The view draws the film frame nearest to the time shown (line stretch at first).
    let t = h.state().time().t_s;
    let scene = h.state().scene().unwrap();
    let film = scene.film.first().expect("film points drawn");
    assert_eq!(film.t_s, data.nearest_frame(t).unwrap().t_s);
    assert!(h
        .query_by_label_contains(&format!("film frame {:.3} s", film.t_s))
        .is_some());
    assert_eq!(
        h.state().recent_files().first().map(String::as_str),
        path.to_str()
    );
}

#[test]
fn a_bad_data_file_says_where_and_keeps_the_data_loaded() {
    let mut h = harness();
    file_dialog(&mut h, "Open data...", ground_data().to_str().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "t_s,x_ft,y_ft\n0.1,1,2\n0.2,1,oops\n").unwrap();
    file_dialog(&mut h, "Open data...", bad.to_str().unwrap());
    let status = h.state().status().unwrap().clone();
    assert!(status.error);
    assert!(
        status.text.starts_with(&format!(
            "{}:3: column `y_ft`: `oops` is not a number",
            bad.display()
        )),
        "{}",
        status.text
    );
    assert_eq!(
        h.state().data().unwrap().name,
        ground_data().display().to_string(),
        "the good file stays"
    );
}

/// A file dropped on the window, as the desktop delivers it: a path.
#[derive(Debug)]
struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn case_and_data_files_dropped_on_the_window_open_and_join_the_recent_menu() {
    let mut h = harness();
    let case = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/ground.ron");
    for p in [case.clone(), ground_data()] {
        h.input_mut()
            .dropped_files
            .push(std::sync::Arc::new(Dropped(p)));
    }
    h.step();
    settle(&mut h);
    assert_eq!(h.state().case().name, "Ground ejection test");
    assert!(h.state().data().is_some());
    let recent = h.state().recent_files().to_vec();
    assert_eq!(
        recent,
        vec![
            ground_data().display().to_string(),
            case.display().to_string()
        ]
    );
    // A file of another kind is refused by name.
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped("notes.txt".into())));
    h.step();
    assert!(h
        .state()
        .status()
        .unwrap()
        .text
        .contains("notes.txt: linesail opens .ron case files and .csv measured-data files"));

    // The Recent menu reopens the case after another was picked.
    pick_case(&mut h, "f111");
    settle(&mut h);
    h.get_by_label("Recent").click();
    h.step();
    h.step();
    h.get_by_label(&case.display().to_string()).click();
    h.step();
    settle(&mut h);
    assert_eq!(h.state().case().name, "Ground ejection test");
}

/// The left panel on its own, outside the app: it owns its state, and each slider of the
/// case's slider table, moved, comes back as the case with that field changed.
#[test]
fn the_left_panel_alone_returns_each_slider_s_edit() {
    use linesail::app::controls::{ControlsPanel, RunShown};
    use linesail::app::live::LiveRun;
    use linesail::app::Action;
    use linesail::case::SLIDERS;
    let case = linesail::case::builtin("f111").unwrap();
    let live = LiveRun::new(0, case.clone());
    struct State {
        panel: ControlsPanel,
        case: linesail::Case,
        live: LiveRun,
        got: Option<Action>,
    }
    let mut h = Harness::builder()
        .with_context_setup(linesail::view::fonts::install)
        .build_ui_state(
            |ui, s: &mut State| {
                let run = RunShown {
                    live: &s.live,
                    shown_after: None,
                    baseline: None,
                };
                if let Some(a) = s.panel.show(ui, &s.case, run, false) {
                    s.got = Some(a);
                }
            },
            State {
                panel: ControlsPanel::default(),
                case: case.clone(),
                live,
                got: None,
            },
        );
    h.run();
    for sl in SLIDERS {
        let v = sl.range.0 + 0.25 * (sl.range.1 - sl.range.0);
        h.get_by_role_and_label(egui::accesskit::Role::Slider, sl.label)
            .set_value_accesskit(v);
        h.run();
        match h.state_mut().got.take() {
            Some(Action::SetCase(c)) => {
                let c = *c;
                assert!(
                    ((sl.get)(&c) - v).abs() <= 1e-9 * v.abs().max(1.0),
                    "{}",
                    sl.path
                );
                let mut back = c.clone();
                (sl.set)(&mut back, (sl.get)(&case));
                assert_eq!(back, case, "{} changed another field", sl.path);
            }
            other => panic!("{}: {other:?}", sl.path),
        }
    }
}

/// Writes `h`'s picture as an RGB PNG to `assets/NAME`.
fn picture(h: &mut Harness<'static, LinesailApp>, name: &str) {
    let img = h.render().expect("the app renders");
    let rgb = image::DynamicImage::ImageRgba8(img).to_rgb8();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(name);
    rgb.save(&path).unwrap();
}

/// Redraws the docs' pictures of the app (assets/app.png, app_map.png, app_data.png,
/// app_inspect.png, app_compare.png) from
/// the real app, as the other tests drive it; not a check, so run by hand after a change
/// that moves the figures (`cargo test --test app -- --ignored app_pictures`, beside
/// scripts/pictures.sh), then look at them.
#[test]
#[ignore]
fn app_pictures() {
    let mut h = harness();
    picture(&mut h, "app.png");
    h.get_by_label("Map").click();
    h.step();
    map_complete(&mut h);
    settle(&mut h);
    picture(&mut h, "app_map.png");
    h.get_by_label("Map").click();
    h.step();
    pick_case(&mut h, "ground");
    settle(&mut h);
    let path = ground_data();
    file_dialog(&mut h, "Open data...", path.to_str().unwrap());
    h.step();
    settle(&mut h);
    picture(&mut h, "app_data.png");
    // The F-111 at line stretch framed by its chain, the bag inset on, segment 20 pinned
    // and the pointer over node 24.
    h.get_by_label("Close data").click();
    h.step();
    pick_case(&mut h, "f111");
    settle(&mut h);
    h.get_by_label("Line stretch").click();
    h.step();
    h.get_by_label("Fit chain").click();
    h.step();
    h.get_by_label("bag inset").click();
    h.step();
    let inst = h.state().scene().unwrap().instants[0].clone();
    let at = on_screen(&h, 0.5 * (inst.line_nodes[19] + inst.line_nodes[20]));
    click(&mut h, at);
    h.hover_at(on_screen(&h, inst.line_nodes[23]));
    for _ in 0..4 {
        h.step();
    }
    picture(&mut h, "app_inspect.png");
    // Compare: the resolved F-111 above, the paper's below, at line stretch.
    h.get_by_label("bag inset").click();
    h.step();
    h.get_by_label(linesail::app::compare::MENU).click();
    h.step();
    h.step();
    h.get_by_label("f111_paper").click();
    h.step();
    settle_compare(&mut h);
    h.get_by_label("Fit run").click();
    h.step();
    h.hover_at(egui::pos2(5.0, 890.0));
    h.step();
    picture(&mut h, "app_compare.png");
}

#[test]
fn the_field_editor_makes_the_bag_a_body_and_sets_its_bridle() {
    use linesail::case::BagModel;
    // A tall window, so that the pilot's fields fit under the bag's.
    let mut h = harness_sized(0.25, egui::vec2(1500.0, 1700.0));
    settle(&mut h);
    // The default case's bag is a body; the editor makes it MODEL.md's point first.
    assert!(h.query_by_label("peak bridle tension, lb").is_some());
    open_fields(&mut h, "bag");
    choose_bag_model(&mut h, "point");
    assert_eq!(h.state().case().bag.model, BagModel::Point);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert!(out.timeline.samples.iter().all(|s| s.bag_body.is_none()));
    assert!(h.query_by_label("peak bridle tension, lb").is_none());
    choose_bag_model(&mut h, "body");
    assert_eq!(h.state().case().bag.model, BagModel::Body);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    assert_eq!(out.case.bag.model, BagModel::Body);
    assert!(out.timeline.samples.iter().all(|s| s.bag_body.is_some()));
    // The summary shows the bridle's peak tension, with its resolution check.
    assert!(h.query_by_label("peak bridle tension, lb").is_some());
    // The bridle's length in the pilot's section (the bag's closed first): the run's pilot
    // trails by the new length.
    h.get_by_label("bag").click();
    h.step();
    h.step();
    h.get_by_label("pilot").click();
    h.step();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "bridle length, ft")
        .set_value_accesskit(8.0);
    h.step();
    assert_eq!(h.state().case().pilot.bridle_length_ft, 8.0);
    settle(&mut h);
    let out = h.state().live().outcome.as_ref().unwrap();
    let first = &out.timeline.samples[0];
    let pose = first.bag_body.unwrap();
    let trail = (pose.pilot_pos - pose.back(first.bag_pos)).length();
    assert!((trail - 8.0).abs() < 1e-9, "{trail}");
    // A pilot as heavy as the whole bag is refused with its reason, and the case stays.
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "weight, lb")
        .set_value_accesskit(25.0);
    h.step();
    h.step();
    assert_eq!(h.state().case().pilot.weight_lb, 5.0);
    assert!(h.query_by_label_contains("a body of its own").is_some());
}

#[test]
fn a_box_zoom_on_one_plot_moves_every_plot_s_time_axis() {
    use linesail::app::plots::plot_id;
    let mut h = harness_stepping(0.05);
    let bounds = |h: &Harness<'static, LinesailApp>, name: &str| {
        let m = egui_plot::PlotMemory::load(&h.ctx, plot_id(name)).expect("the plot was drawn");
        let t = m.transform();
        (*t.frame(), t.bounds().min()[0], t.bounds().max()[0])
    };
    let (frame, t0, t1) = bounds(&h, "separation");
    // Before any zoom every time plot shows the same span, the bow's too (its data starts
    // with the second line node).
    for name in ["speed", "riser", "sail"] {
        let (_, a, b) = bounds(&h, name);
        assert!(
            (a - t0).abs() < 1e-9 && (b - t1).abs() < 1e-9,
            "{name} shows {a} to {b} s, separation {t0} to {t1} s"
        );
    }
    // Drag with the secondary button from 30 % to 50 % across the separation plot (and
    // from 30 % to 80 % down it: a box of no height zooms nothing).
    let at = |f: f32| {
        let down = 0.3 + 2.5 * (f - 0.3);
        egui::pos2(
            frame.left() + f * frame.width(),
            frame.top() + down * frame.height(),
        )
    };
    let want = |f: f32| t0 + f64::from(f) * (t1 - t0);
    let press = |h: &Harness<'static, LinesailApp>, pos: egui::Pos2, pressed: bool| {
        h.event(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Secondary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    };
    h.event(egui::Event::PointerMoved(at(0.3)));
    h.step();
    press(&h, at(0.3), true);
    h.step();
    for k in 1..=10 {
        h.event(egui::Event::PointerMoved(at(0.3 + 0.02 * k as f32)));
        h.step();
    }
    press(&h, at(0.5), false);
    h.step();
    h.step();
    // The box starts where egui first sees the drag, at the first move (32 %).
    for name in ["separation", "speed", "riser", "sail"] {
        let (_, a, b) = bounds(&h, name);
        let tol = 0.01 * (t1 - t0);
        assert!(
            (a - want(0.32)).abs() < tol && (b - want(0.5)).abs() < tol,
            "{name} shows {a:.4} to {b:.4} s, not {:.4} to {:.4} s",
            want(0.32),
            want(0.5)
        );
    }
}

/// The screen position in the view of a point (ft) of the scene shown.
fn on_screen(h: &Harness<'static, LinesailApp>, p: glam::DVec2) -> egui::Pos2 {
    use linesail::view::paint::{mapping, VIEW_LABEL};
    let rect = h.get_by_label(VIEW_LABEL).rect();
    let scene = h.state().scene().unwrap();
    mapping(rect, &scene, h.state().view()).to_screen(p)
}

#[test]
fn hovering_a_node_shows_the_library_s_numbers_and_a_click_pins_a_segment() {
    use linesail::app::inspector::Pick;
    use linesail::model::Model;
    use linesail::sim::inspect;
    let mut h = harness();
    h.get_by_label("Line stretch").click();
    h.step();
    h.get_by_label("Fit chain").click();
    h.step();
    let t = h.state().time().t_s;
    // The library's own run of the case, and its readings at the time shown.
    let out = linesail::run(&h.state().live().outcome.as_ref().unwrap().case).unwrap();
    let model = Model::new(&out.case).unwrap();
    let sample = out.timeline.nearest(t).unwrap();
    let j = 10;
    let want = inspect::node(&model, &out.timeline, sample, j).unwrap();
    let scene = h.state().scene().unwrap();
    let node = scene.instants[0].line_nodes[j - 1];
    h.hover_at(on_screen(&h, node));
    for _ in 0..4 {
        h.step();
    }
    assert!(h
        .query_by_label_contains(&format!("node {j} (line)"))
        .is_some());
    for text in [
        format!("crossflow Mach {:.3}", want.crossflow_mach),
        format!("speed {:.1} ft/s relative to the forebody", want.speed_ft_s),
        format!("out of the bag at {:.4} s", want.deployed_s.unwrap()),
    ] {
        assert!(h.query_by_label(&text).is_some(), "no `{text}` shown");
    }
    // A click on the middle of segment 12 pins it: the plots gain its tension history,
    // the library's, sample for sample.
    let i = 12;
    let inst = &scene.instants[0];
    let mid = 0.5 * (inst.line_nodes[i - 1] + inst.line_nodes[i]);
    let at = on_screen(&h, mid);
    click(&mut h, at);
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(h.state().pinned(), Some(Pick::Segment(i)));
    assert!(
        egui_plot::PlotMemory::load(&h.ctx, linesail::app::plots::plot_id("pinned")).is_some(),
        "the pinned plot is drawn"
    );
    let (name, points) = linesail::app::inspector::history(&model, &out.timeline, Pick::Segment(i));
    assert_eq!(name, format!("segment {i} tension, lb"));
    let want: Vec<[f64; 2]> = out
        .timeline
        .samples
        .iter()
        .filter_map(|s| s.tensions_lb.get(i).map(|&v| [s.t_s, v]))
        .collect();
    assert_eq!(points, want);
    assert!(points.iter().any(|p| p[1] > 0.0));
}

#[test]
fn every_plot_s_axis_label_fits_along_its_plot_at_1280x720_the_default_and_1920x1080() {
    use linesail::app::inspector::Pick;
    use linesail::app::plots::{plot_id, y_labels};
    // egui_plot writes a y label along its axis, centred, in the Body font: longer than
    // the plot is tall, it runs into the plots above and below.
    for size in [
        egui::vec2(1280.0, 720.0),
        egui::vec2(1500.0, 900.0),
        egui::vec2(1920.0, 1080.0),
    ] {
        let mut h = harness_sized(0.25, size);
        settle(&mut h);
        // Pin a segment at line stretch, so that the pinned plot is drawn too.
        h.get_by_label("Line stretch").click();
        h.step();
        h.get_by_label("Fit chain").click();
        h.step();
        // The longest line segment on screen, between nodes i and i+1.
        let inst = h.state().scene().unwrap().instants[0].clone();
        let n = &inst.line_nodes;
        let long = |k: usize| (on_screen(&h, n[k]) - on_screen(&h, n[k - 1])).length();
        let i = (1..n.len())
            .max_by(|&a, &b| long(a).total_cmp(&long(b)))
            .unwrap();
        let at = on_screen(&h, 0.5 * (n[i - 1] + n[i]));
        click(&mut h, at);
        h.step();
        h.step();
        assert_eq!(h.state().pinned(), Some(Pick::Segment(i)));
        let font = h.ctx.global_style().text_styles[&egui::TextStyle::Body].clone();
        for (name, label) in y_labels() {
            if name == "riser filtered" {
                continue; // drawn in the riser plot's place when chosen
            }
            let memory = egui_plot::PlotMemory::load(&h.ctx, plot_id(name))
                .unwrap_or_else(|| panic!("the {name} plot was drawn at {size:?}"));
            let tall = memory.transform().frame().height();
            let long = h.ctx.fonts_mut(|f| {
                f.layout_no_wrap(label.to_string(), font.clone(), egui::Color32::WHITE)
                    .size()
                    .x
            });
            assert!(
                long <= tall,
                "at {size:?} the {name} plot's label `{label}` is {long:.0} points long, the plot {tall:.0} tall"
            );
        }
    }
}

#[test]
fn the_shortcut_overlay_opens_on_its_key_and_its_button_and_lists_the_gestures() {
    use linesail::app::help::{SHORTCUTS, TITLE};
    let mut h = harness();
    assert!(!h.state().shortcuts_open());
    h.key_press(Key::Questionmark);
    h.step();
    h.step();
    assert!(h.state().shortcuts_open());
    assert!(h.query_by_label(TITLE).is_some(), "the window is drawn");
    for (key, what) in SHORTCUTS {
        assert!(h.query_by_label(key).is_some(), "{key} listed");
        assert!(h.query_by_label(what).is_some(), "{what} listed");
    }
    h.key_press(Key::Escape);
    h.step();
    h.step();
    assert!(!h.state().shortcuts_open());
    h.get_by_label("?").click();
    h.step();
    assert!(h.state().shortcuts_open());
}

#[test]
fn the_status_line_says_what_the_app_is_doing() {
    let mut h = harness();
    assert!(h
        .query_by_label("idle: the run and its checks are in")
        .is_some());
    // The map's cells come in after the run and its checks, counted on the line.
    h.get_by_label("Map").click();
    h.step();
    h.step();
    let (done, all) = h.state().map_panel().progress();
    assert!(done < all);
    assert!(
        h.query_by_label_contains(&format!(" of {all} cells"))
            .is_some(),
        "the map's progress is on the status line"
    );
}

#[test]
fn every_slider_s_tooltip_names_its_case_field_and_unit() {
    use linesail::case::SLIDERS;
    let mut h = harness();
    for sl in SLIDERS {
        let at = h
            .get_by_role_and_label(egui::accesskit::Role::Slider, sl.label)
            .rect()
            .center();
        h.hover_at(at);
        for _ in 0..4 {
            h.step();
        }
        let want = if sl.unit.is_empty() {
            sl.path.to_string()
        } else {
            format!("{} ({})", sl.path, sl.unit)
        };
        assert!(h.query_by_label(&want).is_some(), "no tooltip `{want}`");
    }
}

/// Steps frames until the Compare run and its checks are in.
fn settle_compare(h: &mut Harness<'static, LinesailApp>) {
    settle_until(
        h,
        |app| app.compare().is_some_and(|r| !r.live.busy()),
        "the compare run",
    );
}

#[test]
fn compare_runs_a_second_case_beside_the_live_one_and_its_summary_is_the_library_s() {
    use linesail::app::compare::{With, MENU};
    use linesail::view::paint::VIEW_LABEL;
    let mut h = harness();
    h.get_by_label(MENU).click();
    h.step();
    h.step();
    h.get_by_label("f111_paper").click();
    h.step();
    settle_compare(&mut h);
    let r = h.state().compare().unwrap();
    assert_eq!(r.with, With::Builtin("f111_paper".into()));
    let want = linesail::run(&linesail::case::builtin("f111_paper").unwrap()).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    let live = linesail::run(h.state().case()).unwrap();
    assert_eq!(
        h.state().live().outcome.as_ref().unwrap().summary,
        live.summary,
        "the live run is its own"
    );
    // Two views, one above the other, and the summary's compare column with the difference.
    assert_eq!(h.query_all_by_label(VIEW_LABEL).count(), 2);
    assert!(h.query_by_label("compare").is_some());
    let ls = |s: &linesail::Summary| s.line_stretch_s.unwrap();
    let diff = format!("{:+.4}", ls(&live.summary) - ls(&want.summary));
    assert!(
        h.query_by_label(&diff).is_some(),
        "the line stretch's difference {diff} is shown"
    );
    // The compare scene is at the live time.
    h.get_by_label("Line stretch").click();
    h.step();
    let t = h.state().time().t_s;
    let scene = h.state().compare_scene().unwrap();
    assert_eq!(scene.instants[0].t_s, want.timeline.nearest(t).unwrap().t_s);
    // Stop comparing: one view again.
    h.get_by_label_contains(MENU).click();
    h.step();
    h.step();
    h.get_by_label("Stop comparing").click();
    h.step();
    h.step();
    assert!(h.state().compare().is_none());
    assert_eq!(h.query_all_by_label(VIEW_LABEL).count(), 1);
}

#[test]
fn compare_with_one_field_changed_follows_the_live_case() {
    use linesail::app::compare::{With, CHANGED_LABEL, MENU};
    let mut h = harness();
    h.get_by_label(MENU).click();
    h.step();
    h.step();
    h.get_by_label(CHANGED_LABEL).click();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, CHANGED_LABEL)
        .type_text("aero.node_load=paper");
    h.step();
    h.get_by_label("Run").click();
    h.step();
    settle_compare(&mut h);
    let changed = |case: &linesail::Case| {
        linesail::case::with_overrides(case, [("aero.node_load", "paper")]).unwrap()
    };
    let r = h.state().compare().unwrap();
    assert_eq!(r.with, With::Changed("aero.node_load=paper".into()));
    let want = linesail::run(&changed(h.state().case())).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    // A slider moves the live case, and the second case with it.
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "angle of attack")
        .set_value_accesskit(10.0);
    h.step();
    settle(&mut h);
    settle_compare(&mut h);
    let r = h.state().compare().unwrap();
    assert_eq!(r.live.case.flight.aoa_deg, 10.0);
    let want = linesail::run(&changed(h.state().case())).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    // A field that does not exist is refused with its reason, and nothing is compared.
    h.get_by_label_contains(MENU).click();
    h.step();
    h.step();
    h.get_by_label("Stop comparing").click();
    h.step();
    h.step();
    h.get_by_label(MENU).click();
    h.step();
    h.step();
    let field = h.get_by_role_and_label(egui::accesskit::Role::TextInput, CHANGED_LABEL);
    field.click();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, CHANGED_LABEL)
        .type_text("X");
    h.step();
    h.get_by_label("Run").click();
    h.step();
    h.step();
    assert!(h.state().compare().is_none());
    assert!(h.query_by_label_contains("cannot compare").is_some());
}

#[test]
fn compare_takes_a_case_file_through_the_file_browser() {
    use linesail::app::compare::{FILE_LABEL, MENU};
    let mut h = harness();
    h.get_by_label(MENU).click();
    h.step();
    h.step();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/f111_paper.ron");
    h.get_by_label(FILE_LABEL).click();
    for _ in 0..3 {
        h.step();
    }
    assert!(h
        .query_by_label_contains("Compare with a case file")
        .is_some());
    fill_file_browser(&mut h, path.to_str().unwrap());
    settle_compare(&mut h);
    let r = h.state().compare().expect("comparing");
    let text = std::fs::read_to_string(&path).unwrap();
    let want = linesail::run(&linesail::case::from_ron(&text, "f111_paper.ron").unwrap()).unwrap();
    assert_eq!(r.live.outcome.as_ref().unwrap().summary, want.summary);
    assert_eq!(r.with.label(), want.case.name);
}

/// The screen rectangle of `pane`'s tile.
fn pane_rect(h: &Harness<'static, LinesailApp>, pane: linesail::app::layout::Pane) -> egui::Rect {
    let layout = h.state().layout();
    linesail::app::layout::tile_of(layout, pane)
        .and_then(|id| layout.tiles.rect(id))
        .unwrap_or_else(|| panic!("{pane:?} is drawn"))
}

/// A primary-button drag from `from` to `to` in ten moves, a frame each.
fn drag(h: &mut Harness<'static, LinesailApp>, from: egui::Pos2, to: egui::Pos2) {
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

#[test]
fn the_panes_are_tiles_that_resize_move_close_and_come_back_after_a_restart() {
    use eframe::App;
    use linesail::app::layout::{self, Pane};
    let mut h = harness_stepping(0.05);
    // The default: the controls on the left, the view largest, the plots on its right.
    let (c, v, p) = (
        pane_rect(&h, Pane::Controls),
        pane_rect(&h, Pane::View),
        pane_rect(&h, Pane::Plots),
    );
    assert!(c.center().x < v.center().x && v.center().x < p.center().x);
    assert!(v.width() > c.width() && v.width() > p.width());
    assert!(!layout::is_open(h.state().layout(), Pane::Map));
    assert!(
        !layout::is_open(h.state().layout(), Pane::Data),
        "until data is opened"
    );
    // Resize: the gap between the controls and the view dragged 120 points right.
    let gap = egui::pos2(0.5 * (c.right() + v.left()), v.center().y);
    drag(&mut h, gap, gap + egui::vec2(120.0, 0.0));
    let wider = pane_rect(&h, Pane::Controls);
    assert!(
        (wider.width() - c.width() - 120.0).abs() < 10.0,
        "{} wide, from {}",
        wider.width(),
        c.width()
    );
    // Move: the plots' tab dragged onto the left edge of the controls' tile.
    let tab = h.get_by_label(Pane::Plots.title()).rect().center();
    let onto = egui::pos2(wider.left() + 0.1 * wider.width(), wider.center().y);
    drag(&mut h, tab, onto);
    let (p, c) = (pane_rect(&h, Pane::Plots), pane_rect(&h, Pane::Controls));
    assert!(
        p.center().x < c.center().x,
        "the plots {p:?} now left of the controls {c:?}"
    );
    // Close the view's tab, and open it again from the View menu.
    h.get_by_label("View").click();
    h.step();
    h.step();
    assert!(
        h.query_by_label("Reset layout").is_some(),
        "the View menu is open"
    );
    let menu_entry = |h: &Harness<'static, LinesailApp>| {
        h.get_by_role_and_label(egui::accesskit::Role::CheckBox, Pane::View.title())
            .rect()
            .center()
    };
    let at = menu_entry(&h);
    click(&mut h, at);
    h.step();
    assert!(!layout::is_open(h.state().layout(), Pane::View));
    assert!(h
        .query_by_label(linesail::view::paint::VIEW_LABEL)
        .is_none());
    // The menu closed with the click; open it again.
    h.get_by_label("View").click();
    h.step();
    h.step();
    let at = menu_entry(&h);
    click(&mut h, at);
    h.step();
    h.step();
    assert!(layout::is_open(h.state().layout(), Pane::View));
    assert!(h
        .query_by_label(linesail::view::paint::VIEW_LABEL)
        .is_some());
    // A restart finds the same layout.
    let before = h.state().layout().clone();
    let shown = [Pane::Controls, Pane::View, Pane::Plots];
    let rects: Vec<_> = shown.iter().map(|&q| pane_rect(&h, q)).collect();
    let mut store = Memory::default();
    h.state_mut().save(&mut store);
    let mut again = reopened(store);
    again.step();
    assert!(again.state().layout() == &before, "the layout persists");
    let after: Vec<_> = shown.iter().map(|&q| pane_rect(&again, q)).collect();
    for (a, b) in rects.iter().zip(&after) {
        assert!(
            (a.min - b.min).length() < 1.0 && (a.max - b.max).length() < 1.0,
            "{a:?} {b:?}"
        );
    }
    // Reset layout: the default again.
    again.get_by_label("View").click();
    again.step();
    again.step();
    again.get_by_label("Reset layout").click();
    again.step();
    again.step();
    let (c2, v2) = (
        pane_rect(&again, Pane::Controls),
        pane_rect(&again, Pane::View),
    );
    assert!(c2.center().x < v2.center().x);
    assert!((c2.width() - c.width()).abs() < 140.0 && v2.width() > c2.width());
}

#[test]
fn no_plot_s_legend_covers_its_data() {
    use linesail::app::plots::plot_id;
    use linesail::sim::Sample;
    let h = harness();
    let out = h.state().live().outcome.clone().unwrap();
    type Get = fn(&Sample) -> Option<f64>;
    let plots: [(&str, &[(&str, Get)]); 4] = [
        (
            "separation",
            &[("separation, ft", |s| Some(s.separation_ft))],
        ),
        (
            "speed",
            &[("separation speed, ft/s", |s| Some(s.separation_speed_ft_s))],
        ),
        (
            "riser",
            &[("riser tension, lb", |s| Some(s.riser_tension_lb()))],
        ),
        (
            "sail",
            &[
                ("bow, s_L", |s| s.bow),
                ("overshoot, ft", |s| s.overshoot_ft),
            ],
        ),
    ];
    for (name, series) in plots {
        let memory = egui_plot::PlotMemory::load(&h.ctx, plot_id(name)).unwrap();
        let t = memory.transform();
        let frame = *t.frame();
        // The legend: its entries' rectangles inside this plot's frame.
        let legend = series
            .iter()
            .map(|(label, _)| {
                h.query_all_by_label(label)
                    .map(|n| n.rect())
                    .find(|r| frame.contains(r.center()))
                    .unwrap_or_else(|| panic!("{name}: no legend entry `{label}`"))
            })
            .reduce(|a, b| a.union(b))
            .unwrap();
        for (label, get) in series {
            for s in &out.timeline.samples {
                let Some(v) = get(s) else { continue };
                let p = t.position_from_point(&egui_plot::PlotPoint::new(s.t_s, v));
                assert!(
                    !(legend.x_range().contains(p.x) && p.y <= legend.bottom()),
                    "{name}: `{label}` at {} s ({v}) is under the legend {legend:?}",
                    s.t_s
                );
            }
        }
    }
    // The chain plot: the strength along the lines (48 x 4000 lb over the first 50 ft)
    // runs along its top; its key is a row above the frame, over none of it.
    let memory = egui_plot::PlotMemory::load(&h.ctx, plot_id("chain")).unwrap();
    let t = memory.transform();
    let frame = *t.frame();
    for label in ["strength", "largest so far (sampled)", "tension now"] {
        let r = h.get_by_label(label).rect();
        assert!(
            !frame.intersects(r),
            "chain: `{label}` at {r:?} is on the plot {frame:?}"
        );
    }
    let c = &out.case;
    let strength = c.lines.rated_strength_lb * f64::from(c.lines.count);
    let top = t.position_from_point(&egui_plot::PlotPoint::new(0.0, strength));
    assert!(
        frame.y_range().contains(top.y),
        "the strength is in the frame"
    );
}

/// The box Fit chain gives at the run's line stretch.
fn chain_box_at_line_stretch(h: &Harness<'static, LinesailApp>) -> linesail::view::ViewBox {
    let out = h.state().live().outcome.clone().unwrap();
    let t = out.summary.line_stretch_s.unwrap();
    linesail::view::Scene::at_times(&out, &[t])
        .unwrap()
        .chain_box()
}

#[test]
fn the_app_opens_framed_on_the_chain_at_line_stretch() {
    let mut h = harness();
    let expected = chain_box_at_line_stretch(&h);
    assert_eq!(h.state().view().view_box, Some(expected));
    // The chain fills the view one way (against a fraction of it, Fit run's).
    h.get_by_label("Line stretch").click();
    h.step();
    let fill = chain_fill(&h);
    assert!(fill[0] > 0.8 || fill[1] > 0.8, "{fill:?}");
    // Another case opens framed on its own chain.
    pick_case(&mut h, "ground");
    settle(&mut h);
    let ground = chain_box_at_line_stretch(&h);
    assert_ne!(ground, expected);
    assert_eq!(h.state().view().view_box, Some(ground));
}

#[test]
fn the_toolbar_and_the_summary_fit_at_1280x720() {
    let mut h = harness_sized(0.25, egui::vec2(1280.0, 720.0));
    settle(&mut h);
    settle_until(
        &mut h,
        |app| app.live().probe.is_some(),
        "the rounding probe",
    );
    // One row of buttons: the first and the last on one line.
    let first = h.get_by_label("built-in cases").rect();
    let last = h.get_by_label("View").rect();
    assert!(
        (first.center().y - last.center().y).abs() < 4.0,
        "{first:?} {last:?}"
    );
    assert!(last.right() <= 1280.0);
    // The summary's last column ends before the view's pane begins.
    let pane = h.get_by_label("Deployment").rect();
    for label in ["rounding", "13 of 13"] {
        let r = h.get_by_label(label).rect();
        assert!(
            r.right() <= pane.left(),
            "{label} at {r:?}, the view from {pane:?}"
        );
    }
}

#[test]
fn the_chain_plot_has_ticks_on_both_axes_and_its_key_above_it() {
    use linesail::app::plots::plot_id;
    let mut h = harness();
    h.step();
    let frame = *egui_plot::PlotMemory::load(&h.ctx, plot_id("chain"))
        .unwrap()
        .transform()
        .frame();
    let texts = linesail::render::text::texts(&h.output().shapes);
    let numbers = |below: bool| -> Vec<f64> {
        texts
            .iter()
            .filter(|(_, r)| {
                if below {
                    r.top() >= frame.bottom() - 1.0
                        && r.top() < frame.bottom() + 20.0
                        && frame.x_range().contains(r.center().x)
                } else {
                    r.right() <= frame.left() + 1.0 && frame.y_range().contains(r.center().y)
                }
            })
            .filter_map(|(s, _)| s.parse().ok())
            .collect()
    };
    let (x, y) = (numbers(true), numbers(false));
    assert!(x.len() >= 2 && x.iter().any(|&v| v > 0.0), "x ticks {x:?}");
    assert!(y.len() >= 2 && y.iter().any(|&v| v > 0.0), "y ticks {y:?}");
    for key in ["strength", "largest so far (sampled)", "tension now"] {
        let r = h.get_by_label(key).rect();
        assert!(
            r.bottom() <= frame.top() + 1.0,
            "{key} at {r:?} over the plot {frame:?}"
        );
    }
}
