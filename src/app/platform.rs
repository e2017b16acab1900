//! What the desktop and the web do differently, in one place: the stepper (a background
//! thread, or a budget inside each frame), the case a link carries, and the web page's
//! report of its first draw. The rest of the app is one code path on both (ARCHITECTURE.md,
//! "The two seams"); the file actions' platform parts are in `files.rs`, which owns them.

use super::runner::{self, Stepper};
use crate::case::Case;
use crate::view::{Scene, ViewControl};
use eframe::egui;

/// The stepper: natively a named background thread that wakes the window when it has
/// news; on the web, where there are no threads, steps inside an 8 ms budget each frame.
pub fn stepper(ctx: egui::Context) -> Box<dyn Stepper> {
    #[cfg(not(target_arch = "wasm32"))]
    return Box::new(runner::ThreadStepper::new(move || ctx.request_repaint()));
    #[cfg(target_arch = "wasm32")]
    {
        let _ = ctx;
        Box::new(runner::FrameStepper::new(web_time::Duration::from_millis(
            8,
        )))
    }
}

/// The case to open instead of `case` (from `source`): on the web, the one the page's link
/// carries, if any. A bad link opens the default case and says why (the third part);
/// natively `case` as it is.
pub fn linked(case: Case, source: String) -> (Case, String, Option<String>) {
    #[cfg(target_arch = "wasm32")]
    return match super::web::linked_case() {
        Some(Ok(c)) => (c, "link".to_string(), None),
        Some(Err(e)) => (
            crate::case::builtin("f111").expect("built-in case"),
            "f111".to_string(),
            Some(e),
        ),
        None => (case, source, None),
    };
    #[cfg(not(target_arch = "wasm32"))]
    (case, source, None)
}

/// The case the page's link carries to compare with (`&compare=...`): on the web only.
pub fn linked_compare() -> Option<Result<Case, String>> {
    #[cfg(target_arch = "wasm32")]
    return super::web::linked_compare();
    #[cfg(not(target_arch = "wasm32"))]
    None
}

/// Where a view drawn in `rect` puts the first instant's nodes, points.
#[cfg(target_arch = "wasm32")]
fn node_pixels(rect: egui::Rect, scene: &Scene, control: &ViewControl) -> Vec<egui::Pos2> {
    let map = crate::view::paint::mapping(rect, scene, control);
    let first = &scene.instants[0];
    first
        .line_nodes
        .iter()
        .chain(&first.canopy_nodes)
        .map(|&p| map.to_screen(p))
        .collect()
}

/// Reports the compared case's view drawn whole (in `rect`) to the web page: where its
/// nodes landed. Nothing natively.
pub fn compare_drawn(rect: egui::Rect, scene: &Scene, control: &ViewControl) {
    #[cfg(target_arch = "wasm32")]
    super::web::report_compare_drawn(&node_pixels(rect, scene, control));
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (rect, scene, control);
}

/// Reports the first whole deployment drawn (run `generation`, in `rect`, the run having
/// taken `run_s` of wall time, as the summary says) to the web page, for its check and its
/// first-draw time: where each chain node landed. Nothing natively.
pub fn first_drawn(
    generation: u64,
    rect: egui::Rect,
    scene: &Scene,
    control: &ViewControl,
    run_s: f64,
) {
    #[cfg(target_arch = "wasm32")]
    if generation == 1 {
        let nodes = node_pixels(rect, scene, control);
        super::web::report_first_draw(super::web::since_page_load_ms(), rect, &nodes, run_s);
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (generation, rect, scene, control, run_s);
}
