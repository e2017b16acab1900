//! `linesail render` as a program: pictures, frame sequences and its errors.

mod common;

use common::{linesail, refused, stderr};
use std::process::Command;

#[test]
fn renders_one_instant_and_an_overlay() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.png");
    let o = linesail(&[
        "render",
        "f111_paper",
        "--time",
        "0.3",
        "--out",
        one.to_str().unwrap(),
        "--size",
        "640x360",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&one).unwrap();
    assert_eq!((img.width(), img.height()), (640, 360));

    let many = dir.path().join("many.png");
    let o = linesail(&[
        "render",
        "f111_paper",
        "--every",
        "0.1",
        "--time",
        "0.33",
        "--out",
        many.to_str().unwrap(),
        "--size",
        "640x360",
        "--view-box",
        "-80,-20,15,10",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_ne!(std::fs::read(&one).unwrap(), std::fs::read(&many).unwrap());
    // Only the two pictures, no temporary files.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn writes_a_numbered_frame_sequence() {
    let dir = tempfile::tempdir().unwrap();
    let frames = dir.path().join("frames");
    let o = linesail(&[
        "render",
        "ground",
        "--frames",
        frames.to_str().unwrap(),
        "--fps",
        "100",
        "--size",
        "320x180",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    // The ground test ends at 0.174 s: frames at 0, 0.01, ..., 0.17 and the end.
    assert_eq!(names.len(), 19, "{names:?}");
    assert_eq!(names[0], "frame_00000.png");
    assert_eq!(names[18], "frame_00018.png");
    let first = image::open(frames.join(&names[0])).unwrap();
    assert_eq!((first.width(), first.height()), (320, 180));
    assert_ne!(
        std::fs::read(frames.join(&names[0])).unwrap(),
        std::fs::read(frames.join(&names[18])).unwrap()
    );
}

#[test]
fn bad_render_requests_are_refused_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let out_s = out.to_str().unwrap();
    let jpg = dir.path().join("x.jpg");
    refused(
        &["render", "f111", "--time", "2.0", "--out", out_s],
        "outside the run",
    );
    refused(
        &[
            "render", "f111", "--time", "0.1", "--out", out_s, "--size", "20x10",
        ],
        "64 to 8192",
    );
    refused(
        &[
            "render",
            "f111",
            "--time",
            "0.1",
            "--out",
            "/no/such/folder/x.png",
        ],
        "/no/such/folder",
    );
    refused(&["render", "f111", "--out", out_s], "--time");
    refused(
        &["render", "f111", "--every", "1e-9", "--out", out_s],
        "at most 1000",
    );
    refused(
        &["render", "ground", "--frames", out_s, "--fps", "1e12"],
        "at most 100000",
    );
    refused(
        &[
            "render",
            "f111",
            "--time",
            "0.1",
            "--out",
            jpg.to_str().unwrap(),
        ],
        "must end in .png",
    );
    refused(
        &[
            "render",
            "f111",
            "--time",
            "0.1",
            "--out",
            out_s,
            "--view-box",
            "1,2,3",
        ],
        "XMIN,YMIN,XMAX,YMAX",
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "nothing written"
    );
}

#[test]
fn no_adapter_says_what_to_install() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    // DX12 does not exist on this platform: no adapter at all.
    let o = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args([
            "render",
            "ground",
            "--time",
            "0.1",
            "--out",
            out.to_str().unwrap(),
        ])
        .env("WGPU_BACKEND", "dx12")
        .output()
        .unwrap();
    if cfg!(target_os = "windows") {
        return;
    }
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("mesa-vulkan-drivers"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn converge_plot_draws_each_variant_against_node_spacing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("conv.png");
    let o = linesail(&[
        "converge",
        "ground",
        "--levels",
        "3",
        "--compare",
        "bag.ejection_speed_ft_s=150",
        "--plot",
        path.to_str().unwrap(),
        "--size",
        "1200x800",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&path).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (1200, 800));
    // A light page with both variants' colours on it (blue: the case as given, orange: the
    // compared variant), and nothing else left in the folder.
    let near = |c: [u8; 3]| {
        img.pixels()
            .filter(|p| (0..3).all(|k| p[k].abs_diff(c[k]) <= 12))
            .count()
    };
    assert!(near([255, 255, 255]) > 1200 * 800 / 3, "not a light page");
    assert!(near([30, 70, 170]) > 200, "no line of the case as given");
    assert!(
        near([200, 100, 20]) > 200,
        "no line of the compared variant"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}
