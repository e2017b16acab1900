//! The files: open, save, the exports (PNG, CSV, report, animation), measured data, and files dropped on the window.

use super::*;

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
