//! The text a frame draws and where, laid out as the off-screen renderer lays it out but
//! without a GPU: what the tests hold to no two labels overlapping.

use eframe::egui;

/// Every piece of text `draw` puts on a frame of `size` points, with its box (a rotated
/// label's box turned with it), after `passes` frames (at least one), as
/// [`super::Headless::render_passes`] draws them.
pub fn text_boxes(
    size: [f32; 2],
    passes: usize,
    mut draw: impl FnMut(&mut egui::Ui),
) -> Vec<(String, egui::Rect)> {
    let ctx = egui::Context::default();
    crate::view::fonts::install(&ctx);
    let input = || egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(size[0], size[1]),
        )),
        ..Default::default()
    };
    let mut frame = || {
        let mut o = ctx.run_ui(input(), |ui| draw(ui));
        // No GPU takes the font atlas: its upload is dropped on purpose.
        o.textures_delta.clear();
        o
    };
    let mut output = frame();
    for _ in 1..passes {
        output = frame();
    }
    texts(&output.shapes)
}

/// Every piece of text among a frame's shapes, with its box (a rotated label's box turned
/// with it).
pub fn texts(shapes: &[egui::epaint::ClippedShape]) -> Vec<(String, egui::Rect)> {
    let mut out = Vec::new();
    for clipped in shapes {
        collect(&clipped.shape, &mut out);
    }
    out
}

fn collect(shape: &egui::Shape, out: &mut Vec<(String, egui::Rect)>) {
    match shape {
        egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| collect(s, out)),
        egui::Shape::Text(t) if !t.galley.text().trim().is_empty() => {
            let local = t.galley.rect;
            let rot = egui::emath::Rot2::from_angle(t.angle);
            let corners = [
                local.left_top(),
                local.right_top(),
                local.left_bottom(),
                local.right_bottom(),
            ]
            .map(|c| t.pos + rot * c.to_vec2());
            out.push((
                t.galley.text().to_string(),
                egui::Rect::from_points(&corners),
            ));
        }
        _ => {}
    }
}

/// The pairs of texts whose boxes overlap by more than `slack` points each way.
pub fn overlaps(boxes: &[(String, egui::Rect)], slack: f32) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (i, (a, ra)) in boxes.iter().enumerate() {
        for (b, rb) in &boxes[i + 1..] {
            if ra.shrink(slack).intersects(rb.shrink(slack)) {
                out.push((a.clone(), b.clone()));
            }
        }
    }
    out
}
