//! The browser's side of the app: start-up on a canvas, the file picker, downloads, and
//! the report that the first deployment is drawn (the page's CI test waits for it).

use super::LinesailApp;
use eframe::egui;
use eframe::wasm_bindgen::{closure::Closure, JsCast, JsValue};
use std::cell::RefCell;

thread_local! {
    static OPENED: RefCell<Option<Result<(String, String), String>>> = const { RefCell::new(None) };
}

fn js(e: JsValue) -> String {
    format!("{e:?}")
}

fn document() -> Result<web_sys::Document, String> {
    web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| "no document".to_string())
}

/// Starts the app on the canvas with this id.
pub fn start(canvas_id: &str) {
    let id = canvas_id.to_string();
    wasm_bindgen_futures::spawn_local(async move {
        let canvas = document()
            .ok()
            .and_then(|d| d.get_element_by_id(&id))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
            .expect("index.html has the canvas");
        let result = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| Ok(Box::new(LinesailApp::new(cc)))),
            )
            .await;
        if let Err(e) = result {
            if let Ok(d) = document() {
                d.set_title(&format!("linesail: failed to start: {e:?}"));
            }
        }
    });
}

/// Milliseconds since the page started loading.
pub fn since_page_load_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Tells the page that the first deployment is drawn: the title says so, with the time
/// since page load, and the body carries where the view is and where its nodes should be
/// drawn (CSS px), for the page's check to look at those pixels: `data-view-rect` is
/// "x,y,w,h" and `data-node-pixels` is "x,y x,y ..."; `data-run-ms` is the run's wall time
/// as the summary shows it.
pub fn report_first_draw(ms: f64, view: egui::Rect, nodes: &[egui::Pos2], run_s: f64) {
    if let Ok(d) = document() {
        if let Some(body) = d.body() {
            let rect = format!(
                "{:.1},{:.1},{:.1},{:.1}",
                view.left(),
                view.top(),
                view.width(),
                view.height()
            );
            let pixels: Vec<String> = nodes
                .iter()
                .map(|p| format!("{:.1},{:.1}", p.x, p.y))
                .collect();
            let _ = body.set_attribute("data-view-rect", &rect);
            let _ = body.set_attribute("data-node-pixels", &pixels.join(" "));
            let _ = body.set_attribute("data-run-ms", &format!("{:.1}", run_s * 1000.0));
        }
        d.set_title(&format!(
            "linesail: first deployment drawn {ms:.0} ms after page load"
        ));
    }
}

/// See `platform::progress`.
pub fn report_progress(notice: Option<&str>, map: (usize, usize), checks_in: bool) {
    let Some(body) = document().ok().and_then(|d| d.body()) else {
        return;
    };
    if let Some(n) = notice {
        let _ = body.set_attribute("data-stepper-notice", n);
    }
    let _ = body.set_attribute("data-map-cells", &format!("{}/{}", map.0, map.1));
    if checks_in && !body.has_attribute("data-checks-ms") {
        let _ = body.set_attribute("data-checks-ms", &format!("{:.0}", since_page_load_ms()));
    }
}

/// The case in the page's address (`#case=...`, see [`crate::case::link`]): `None` when the
/// address carries none. The page's body records the outcome for its check:
/// `data-link-case` is the case's name, `data-link-error` why it could not be read.
pub fn linked_case() -> Option<Result<crate::Case, String>> {
    linked(
        crate::case::link::FRAGMENT_KEY,
        "data-link-case",
        "data-link-error",
    )
}

/// The second case the address carries to compare with (`&compare=...`), recorded in
/// `data-compare-case` or `data-compare-error`.
pub fn linked_compare() -> Option<Result<crate::Case, String>> {
    linked(
        crate::case::link::COMPARE_KEY,
        "data-compare-case",
        "data-compare-error",
    )
}

fn linked(key: &str, name_attr: &str, error_attr: &str) -> Option<Result<crate::Case, String>> {
    let hash = web_sys::window()?.location().hash().ok()?;
    let payload = crate::case::link::part(&hash, key)?;
    let got = crate::case::link::decode(payload);
    if let Some(body) = document().ok().and_then(|d| d.body()) {
        let _ = match &got {
            Ok(c) => body.set_attribute(name_attr, &c.name),
            Err(e) => body.set_attribute(error_attr, e),
        };
    }
    Some(got)
}

/// Puts `case` (and the case compared with it, if any) in the page's address (without a
/// new history entry) and returns the link.
pub fn link_to(case: &crate::Case, compare: Option<&crate::Case>) -> Result<String, String> {
    let w = web_sys::window().ok_or("no window")?;
    let loc = w.location();
    let base = format!(
        "{}{}{}",
        loc.origin().map_err(js)?,
        loc.pathname().map_err(js)?,
        loc.search().map_err(js)?
    );
    let url = format!("{base}#{}", crate::case::link::fragment(case, compare));
    w.history()
        .map_err(js)?
        .replace_state_with_url(&JsValue::NULL, "", Some(&url))
        .map_err(js)?;
    Ok(url)
}

/// Tells the page that the compared case's view is drawn: `data-compare-pixels` holds
/// where its nodes should be (CSS px, "x,y x,y ..."), and `data-compare-first-rect` where
/// the live case's view is then, for the page's check.
pub fn report_compare_drawn(first: egui::Rect, nodes: &[egui::Pos2]) {
    if let Some(body) = document().ok().and_then(|d| d.body()) {
        let rect = format!(
            "{:.1},{:.1},{:.1},{:.1}",
            first.left(),
            first.top(),
            first.width(),
            first.height()
        );
        let _ = body.set_attribute("data-compare-first-rect", &rect);
        let pixels: Vec<String> = nodes
            .iter()
            .map(|p| format!("{:.1},{:.1}", p.x, p.y))
            .collect();
        let _ = body.set_attribute("data-compare-pixels", &pixels.join(" "));
    }
}

/// Names the page after the case shown (a case opened from a file says so in the title).
pub fn show_case_name(name: &str) {
    if let Ok(d) = document() {
        d.set_title(&format!("linesail: {name}"));
    }
}

/// Offers `bytes` as a download named `name`.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::new();
    parts.push(&array.buffer());
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(js)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js)?;
    let a: web_sys::HtmlAnchorElement = document()?
        .create_element("a")
        .map_err(js)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    web_sys::Url::revoke_object_url(&url).map_err(js)?;
    Ok(())
}

/// Marks the page with the data file just opened (`data-data-file`, its name) or the
/// error a bad one gave (`data-data-error`), for the browser check.
pub fn report_data(result: Result<&str, &str>) {
    let Some(body) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.body())
    else {
        return;
    };
    let _ = match result {
        Ok(name) => body.set_attribute("data-data-file", name),
        Err(e) => body.set_attribute("data-data-error", e),
    };
}

/// Reads a file dropped on the page in the background; it arrives through
/// [`take_opened`] like a picked one.
pub fn read_dropped(file: egui::DroppedFileHandle, ctx: egui::Context) {
    wasm_bindgen_futures::spawn_local(async move {
        let name = file
            .path()
            .file_name()
            .map_or_else(|| file.path().to_string_lossy(), |n| n.to_string_lossy())
            .into_owned();
        let got = file
            .bytes_async()
            .await
            .map_err(|e| format!("could not read {name}: {e}"))
            .and_then(|b| String::from_utf8(b).map_err(|_| format!("{name}: not UTF-8 text")))
            .map(|t| (name, t));
        OPENED.with(|o| *o.borrow_mut() = Some(got));
        ctx.request_repaint();
    });
}

/// Opens the browser's file picker for files matching `accept` (a case or a data file);
/// the file arrives later through [`take_opened`], and `ctx` is asked to repaint when it
/// does.
pub fn pick_file(ctx: egui::Context, accept: &str) -> Result<(), String> {
    let input: web_sys::HtmlInputElement = document()?
        .create_element("input")
        .map_err(js)?
        .dyn_into()
        .map_err(|_| "not an input".to_string())?;
    input.set_type("file");
    input.set_accept(accept);
    let picked = input.clone();
    let on_change = Closure::<dyn FnMut()>::new(move || {
        let Some(file) = picked.files().and_then(|f| f.get(0)) else {
            return;
        };
        let name = file.name();
        let Ok(reader) = web_sys::FileReader::new() else {
            return;
        };
        let done = reader.clone();
        let ctx = ctx.clone();
        let on_load = Closure::<dyn FnMut()>::new(move || {
            let text = done.result().ok().and_then(|v| v.as_string());
            let got = text
                .map(|t| (name.clone(), t))
                .ok_or_else(|| format!("could not read {name}"));
            OPENED.with(|o| *o.borrow_mut() = Some(got));
            ctx.request_repaint();
        });
        reader.set_onload(Some(on_load.as_ref().unchecked_ref()));
        on_load.forget();
        let _ = reader.read_as_text(&file);
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
    input.click();
    Ok(())
}

/// A file the picker or a drop has delivered: its name and text.
pub fn take_opened() -> Option<Result<(String, String), String>> {
    OPENED.with(|o| o.borrow_mut().take())
}

thread_local! {
    /// The measured-data file opened last, by name, with its text: the report worker reads
    /// the CSV itself (the main module has no writer for it).
    static DATA_TEXT: RefCell<Option<(String, String)>> = const { RefCell::new(None) };
}

/// Keeps the text of the data file just opened, for a report.
pub fn keep_data_text(name: &str, text: &str) {
    DATA_TEXT.with(|d| *d.borrow_mut() = Some((name.to_string(), text.to_string())));
}

/// Asks the page's report worker (index.html, `linesailReport`) for the report of `case`,
/// opened as `original`, with the measured data shown: the worker reruns the case and its
/// checks and the page downloads when it is done (docs/guide/report.md).
pub fn report(
    case: &crate::case::Case,
    original: &crate::case::Case,
    data: Option<&crate::measured::Measured>,
) -> Result<(), String> {
    let window = web_sys::window().ok_or("no window")?;
    let start: js_sys::Function = js_sys::Reflect::get(&window, &"linesailReport".into())
        .map_err(js)?
        .dyn_into()
        .map_err(|_| "this page has no report worker (index.html)".to_string())?;
    let msg = js_sys::Object::new();
    let set = |k: &str, v: &str| js_sys::Reflect::set(&msg, &k.into(), &v.into()).map(|_| ());
    set("case", &crate::case::to_ron(case)).map_err(js)?;
    set("original", &crate::case::to_ron(original)).map_err(js)?;
    if let Some(d) = data {
        DATA_TEXT
            .with(|t| match &*t.borrow() {
                Some((name, text)) if *name == d.name => {
                    set("data_name", name).and_then(|_| set("data", text))
                }
                _ => Ok(()),
            })
            .map_err(js)?;
    }
    start.call1(&JsValue::NULL, &msg).map_err(js)?;
    Ok(())
}
