//! The web app's "Export report...", in a Web Worker of its own (docs/guide/report.md,
//! "From the app and Python"). The page posts the shown case, the case as opened and the
//! measured data's CSV; the worker reruns the case and its checks (the resolution check
//! and the rounding probe, as the app did), builds the page with the CPU's SVG pictures
//! and posts it back. The page builder lives here, in a module of the headless crates
//! alone, because the main module has no room for it.

#[cfg(target_arch = "wasm32")]
mod worker {
    use linesail_core::case;
    use linesail_study::document::{self, CheckCases, Provenance};
    use linesail_study::measured;
    use wasm_bindgen::prelude::*;
    use wasm_bindgen::JsCast;

    /// What the app calls itself in the report's provenance.
    const COMMAND: &str = "linesail web app: Export report...";

    fn text(msg: &JsValue, key: &str) -> Option<String> {
        js_sys::Reflect::get(msg, &key.into()).ok()?.as_string()
    }

    /// The report of the message's case, or why there is none.
    fn report(msg: &JsValue) -> Result<String, String> {
        let started = js_sys::Date::now();
        let c = case::from_ron(&text(msg, "case").ok_or("no case")?, "the app's case")
            .map_err(|e| e.to_string())?;
        let base = case::from_ron(
            &text(msg, "original").ok_or("no original case")?,
            "the app's case as opened",
        )
        .map_err(|e| e.to_string())?;
        let data = match (text(msg, "data"), text(msg, "data_name")) {
            (Some(csv), Some(name)) => {
                Some(measured::from_csv(&csv, &name).map_err(|e| e.to_string())?)
            }
            _ => None,
        };
        let out = linesail_core::run(&c).map_err(|e| e.to_string())?;
        let checks = CheckCases::of(&c).map_err(|e| e.to_string())?;
        let rest = checks
            .all()
            .into_iter()
            .map(|k| linesail_core::run(k).map(|o| o.summary))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())?;
        let provenance = Provenance {
            version: env!("CARGO_PKG_VERSION").to_string(),
            revision: document::REVISION.map(str::to_string),
            command: COMMAND.into(),
            machine: text(msg, "machine").unwrap_or_else(|| "a web browser".into()),
            date: String::from(js_sys::Date::new_0().to_iso_string()),
            wall_s: (js_sys::Date::now() - started) / 1000.0,
        };
        let title = case::title(&base, &c, &[]);
        Ok(document::checked_run(
            &title,
            &base,
            &out,
            &rest,
            data.as_ref(),
            document::svg_pictures(&out, &title, data.as_ref()),
            &provenance,
        ))
    }

    /// Answers every message with `{html}` or `{error}`, once it has said `{ready}`: a
    /// message posted before the module is up would find no handler and be lost, so the
    /// page posts the case only when the worker says it listens.
    pub fn start() {
        let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
        let reply_to = scope.clone();
        let on_message =
            Closure::<dyn Fn(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
                let answer = js_sys::Object::new();
                let (key, value) = match report(&e.data()) {
                    Ok(html) => ("html", html),
                    Err(error) => ("error", error),
                };
                let _ = js_sys::Reflect::set(&answer, &key.into(), &value.into());
                let _ = reply_to.post_message(&answer);
            });
        scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        on_message.forget();
        let ready = js_sys::Object::new();
        let _ = js_sys::Reflect::set(&ready, &"ready".into(), &true.into());
        let _ = scope.post_message(&ready);
    }
}

fn main() {
    #[cfg(target_arch = "wasm32")]
    worker::start();
}
