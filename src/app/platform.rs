//! What the desktop and the web do differently, in one place: the stepper (a background
//! thread, or a budget inside each frame), the case a link carries, and the web page's
//! report of its first draw. The rest of the app is one code path on both (ARCHITECTURE.md,
//! "The two seams"); the file actions' platform parts are in `files.rs`, which owns them.

#[cfg(not(target_arch = "wasm32"))]
use super::runner;
use super::runner::Stepper;
use crate::case::Case;
use crate::view::{Scene, ViewControl};
use eframe::egui;

/// The stepper: natively a named background thread that wakes the window when it has
/// news; on the web, the page's pool of Web Workers (`workers.rs`), which steps the same
/// jobs on the page between frames where workers cannot start.
pub fn stepper(ctx: egui::Context) -> Box<dyn Stepper> {
    #[cfg(not(target_arch = "wasm32"))]
    return Box::new(runner::ThreadStepper::new(move || ctx.request_repaint()));
    #[cfg(target_arch = "wasm32")]
    {
        Box::new(super::workers::WorkerStepper::new(
            super::workers::JsPool::new(move || ctx.request_repaint()),
        ))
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

/// Reports the compared case's view drawn whole (in `rect`, under the live one's in
/// `first`) to the web page: where its nodes landed, and where the live view is now.
/// Nothing natively.
pub fn compare_drawn(first: egui::Rect, rect: egui::Rect, scene: &Scene, control: &ViewControl) {
    #[cfg(target_arch = "wasm32")]
    super::web::report_compare_drawn(first, &node_pixels(rect, scene, control));
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (first, rect, scene, control);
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

/// Reports to the web page, for its check, what the app's runs stand at: the status
/// line's word on how runs are stepped (`data-stepper-notice`), the Map's cells in and
/// wanted (`data-map-cells`, "in/all"), and when the first run's checks and probe were all
/// in (`data-checks-ms`, ms after page load). Nothing natively.
pub fn progress(notice: Option<&str>, map: (usize, usize), checks_in: bool) {
    #[cfg(target_arch = "wasm32")]
    super::web::report_progress(notice, map, checks_in);
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (notice, map, checks_in);
}
