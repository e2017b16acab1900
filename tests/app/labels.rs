//! The pictures' text as laid out for them, without a GPU: no label on another in the map
//! chart and in the overlay of instants (`render --every`), the map's axes spanning its
//! data, and each instant's time clear of the bags.

use linesail::charts::{self, map::Mark};
use linesail::render::text::{overlaps, text_boxes};
use linesail::study::map::{Map, MapSpec};
use linesail::study::Axis;
use linesail::view::paint::{bag_rect, mapping};
use linesail::view::scene::every_times;
use linesail::view::{self, Scene, ViewControl};
use linesail::{case, run};

/// A small map of the ground test over the angle of attack and the pilot factor: the
/// axes of the README's map, its tick labels and titles.
fn ground_map() -> Map {
    let c = case::builtin("ground").unwrap();
    let spec = MapSpec {
        x: Axis::parse("flight.aoa_deg=0:20:5", &c).unwrap(),
        y: Axis::parse("pilot.cds_scale=0.25:8:32", &c).unwrap(),
        metric: "max_overshoot_ft".into(),
    };
    let items = (0..spec.len()).map(|i| spec.run_cell(&c, i)).collect();
    Map::new(spec, &c, items)
}

#[test]
fn the_map_chart_s_labels_do_not_overlap() {
    let map = ground_map();
    let marks = [Mark {
        label: "test".into(),
        at: [10.0, 2.0],
    }];
    for size in [[1400.0, 900.0], [900.0, 600.0]] {
        let boxes = text_boxes(size, charts::PASSES, |ui| {
            charts::page(ui, &mut |ui| {
                charts::map::show(ui, "labels", "a map", &map, &marks);
            })
        });
        let titles = ["pilot CDS factor", "flight aoa, deg"];
        for t in titles {
            assert!(
                boxes.iter().any(|(s, _)| s.starts_with(t)),
                "{t}: {boxes:?}"
            );
        }
        assert!(boxes.len() > 12, "{boxes:?}");
        let clash = overlaps(&boxes, 0.5);
        assert!(clash.is_empty(), "{size:?}: {clash:?}");
    }
}

#[test]
fn the_map_chart_s_axes_span_its_tiles_and_no_more() {
    let map = ground_map();
    let boxes = text_boxes([1400.0, 900.0], charts::PASSES, |ui| {
        charts::page(ui, &mut |ui| {
            charts::map::show(ui, "span", "a map", &map, &[]);
        })
    });
    // The y ticks: whole numbers from the tiles' edges 0.125 to 8.125, so 1 to 8; no
    // tick past the data (-1, 9).
    let ticks: Vec<f64> = boxes
        .iter()
        .filter(|(_, r)| r.left() < 60.0)
        .filter_map(|(s, _)| s.parse::<f64>().ok())
        .collect();
    assert!(ticks.contains(&1.0) && ticks.contains(&8.0), "{ticks:?}");
    assert!(
        ticks.iter().all(|&t| (0.0..=8.125).contains(&t)),
        "{ticks:?}"
    );
}

#[test]
fn the_overlay_s_labels_are_clear_of_each_other_and_of_the_bags() {
    let out = run(&case::builtin("f111").unwrap()).unwrap();
    let scene = Scene::at_times(&out, &every_times(&out, 0.05)).unwrap();
    assert_eq!(scene.instants.len(), 7);
    let mut bags = Vec::new();
    let boxes = text_boxes([1600.0, 900.0], 1, |ui| {
        let mut control = ViewControl::default();
        let map = mapping(ui.available_rect_before_wrap(), &scene, &control);
        bags = scene.instants.iter().map(|i| bag_rect(&map, i)).collect();
        view::show(ui, &scene, None, &mut control, 0);
    });
    let clash = overlaps(&boxes, 0.5);
    assert!(clash.is_empty(), "{clash:?}");
    // Each instant's time, once, and on no bag.
    for i in &scene.instants {
        let label = format!("{:.3}", i.t_s);
        let at: Vec<_> = boxes.iter().filter(|(s, _)| *s == label).collect();
        assert_eq!(at.len(), 1, "{label}: {boxes:?}");
        for b in &bags {
            assert!(
                !at[0].1.intersects(*b),
                "{label} at {:?} on a bag at {b:?}",
                at[0].1
            );
        }
    }
    // The legend names the instants' colours, and the title counts them.
    assert!(boxes
        .iter()
        .any(|(s, _)| s.starts_with("instants, first to last")));
    let (first, last) = (&scene.instants[0], scene.instants.last().unwrap());
    let when = format!("t = {:.3} to {:.3} s, 7 instants", first.t_s, last.t_s);
    assert!(
        boxes.iter().any(|(s, _)| s.contains(&when)),
        "{when}: {boxes:?}"
    );
}
