//! The plots: a click sets the time, a box zoom moves every time axis, and their labels, legends and ticks fit.

use super::*;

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
