//! The web app's worker: a second WebAssembly module of the headless crates alone, started
//! in a pool of Web Workers by the page (index.html, `linesailPool`), and once more for a
//! report. Two kinds of message:
//!
//! - `{job: "run" | "summary", id, case}`: a job of the app's worker stepper (a run, a
//!   resolution check, a rerun of the rounding probe, a Map cell; docs/guide/web.md,
//!   "Workers"). The replies are `linesail_study::job`'s, each `{id, kind, ..., last}`, their
//!   flat records as `Float64Array`s whose buffers are transferred.
//! - `{job: "digest", case | builtin}`: the bits guard's digest of a run made as a job, for
//!   the web check.
//! - `{job: "report", case, original, data, data_name, machine}`: the web app's "Export
//!   report..." (docs/guide/report.md, "From the app and Python"). The worker reruns the case
//!   and its checks (the resolution check and the rounding probe, as the app did), builds the
//!   page with the CPU's SVG pictures and posts `{html}` or `{error}` back. The page builder
//!   lives here because the main module has no room for it.

#[cfg(target_arch = "wasm32")]
mod worker {
    use linesail_core::case;
    use linesail_core::sim::{flat, Event, Sample, Summary, Timeline};
    use linesail_study::document::{self, CheckCases, Provenance};
    use linesail_study::job;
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

    fn set(o: &js_sys::Object, key: &str, value: &JsValue) {
        let _ = js_sys::Reflect::set(o, &key.into(), value);
    }

    /// Posts one reply of job `id`, its flat lists' buffers transferred.
    fn post(scope: &web_sys::DedicatedWorkerGlobalScope, id: &JsValue, reply: job::Reply) {
        let (o, transfer) = reply_object(id, reply);
        let _ = scope.post_message_with_transfer(&o, &transfer);
    }

    /// One reply of job `id` as the message a worker posts, `{id, kind, ..., last}`, and the
    /// buffers of its flat lists, to transfer.
    pub fn reply_object(id: &JsValue, reply: job::Reply) -> (js_sys::Object, js_sys::Array) {
        let o = js_sys::Object::new();
        let transfer = js_sys::Array::new();
        let list = |key: &str, xs: &[f64]| {
            let a = js_sys::Float64Array::from(xs);
            transfer.push(&a.buffer());
            set(&o, key, &a);
        };
        set(&o, "id", id);
        set(&o, "last", &reply.is_last().into());
        let kind = match &reply {
            job::Reply::Progress {
                samples,
                events,
                fraction,
            } => {
                list("samples", samples);
                list("events", events);
                set(&o, "fraction", &(*fraction).into());
                "progress"
            }
            job::Reply::Done { filtered, summary } => {
                list("filtered", filtered);
                list("summary", summary);
                "done"
            }
            job::Reply::Summary(summary) => {
                list("summary", summary);
                "summary"
            }
            job::Reply::Failed(e) => {
                set(&o, "error", &e.as_str().into());
                "failed"
            }
        };
        set(&o, "kind", &kind.into());
        (o, transfer)
    }

    /// The bits guard's digest (tests/guard/bits.rs, `record_digest`: FNV-1a of the
    /// timeline's and the summary's JSON) of the run of the message's case, or of the
    /// built-in case `builtin`, made as the app's worker stepper gets it: streamed as flat
    /// records and read back. The web check holds it to the recorded bits.
    fn digest(msg: &JsValue) -> Result<String, String> {
        let ron = match text(msg, "builtin") {
            Some(name) => case::to_ron(&case::builtin(&name).map_err(|e| e.to_string())?),
            None => text(msg, "case").ok_or("no case")?,
        };
        let mut replies = Vec::new();
        job::work(job::Job::Run, &ron, |r| replies.push(r));
        let mut timeline = Timeline::default();
        let mut summary = None;
        for r in replies {
            match r {
                job::Reply::Progress {
                    samples, events, ..
                } => {
                    let s: Vec<Sample> = flat::decode(&samples).map_err(|e| e.to_string())?;
                    let e: Vec<Event> = flat::decode(&events).map_err(|e| e.to_string())?;
                    timeline.samples.extend(s);
                    timeline.events.extend(e);
                }
                job::Reply::Done {
                    filtered,
                    summary: s,
                } => {
                    let f: Vec<Option<f64>> = flat::decode(&filtered).map_err(|e| e.to_string())?;
                    for (sample, f) in timeline.samples.iter_mut().zip(f) {
                        sample.riser_tension_filtered_lb = f;
                    }
                    summary = Some(flat::decode::<Summary>(&s).map_err(|e| e.to_string())?);
                }
                job::Reply::Failed(e) => return Err(e),
                job::Reply::Summary(_) => {}
            }
        }
        let summary = summary.ok_or("the run gave no summary")?;
        let mut record = serde_json::to_string(&timeline).map_err(|e| e.to_string())?;
        record.push_str(&serde_json::to_string(&summary).map_err(|e| e.to_string())?);
        let h = record.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        });
        Ok(format!("{h:016x}"))
    }

    /// Answers every message, once it has said `{ready}`: a message posted before the
    /// module is up would find no handler and be lost, so the page posts a job only when
    /// the worker says it listens.
    /// Loaded on the page instead (where workers cannot start), it listens to nothing: the
    /// page steps [`super::PageJob`]s itself.
    pub fn start() {
        let Ok(scope) = js_sys::global().dyn_into::<web_sys::DedicatedWorkerGlobalScope>() else {
            return;
        };
        let reply_to = scope.clone();
        let on_message =
            Closure::<dyn Fn(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
                let msg = e.data();
                let kind = text(&msg, "job").unwrap_or_default();
                if let Some(kind) = job::Job::from_name(&kind) {
                    let id = js_sys::Reflect::get(&msg, &"id".into()).unwrap_or_default();
                    let case = text(&msg, "case").unwrap_or_default();
                    job::work(kind, &case, |r| post(&reply_to, &id, r));
                    return;
                }
                let answer = js_sys::Object::new();
                let made = if kind == "digest" {
                    digest(&msg).map(|d| ("digest", d))
                } else {
                    report(&msg).map(|html| ("html", html))
                };
                let (key, value) = match made {
                    Ok(made) => made,
                    Err(error) => ("error", error),
                };
                set(&answer, key, &value.into());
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

/// The same jobs on the page's own thread, where workers cannot start: the page loads this
/// module there too (`linesailPool` in index.html) and steps a [`PageJob`] a chunk at a
/// time between frames, so the view stays live.
#[cfg(target_arch = "wasm32")]
pub use page::PageJob;

#[cfg(target_arch = "wasm32")]
mod page {
    use linesail_study::job::{Job, Working};
    use wasm_bindgen::prelude::*;

    /// A job under way on the page's thread.
    #[wasm_bindgen]
    pub struct PageJob {
        id: f64,
        working: Working,
    }

    #[wasm_bindgen]
    impl PageJob {
        /// Job `id`: `job` ("run" or "summary") on the case written as RON.
        #[wasm_bindgen(constructor)]
        pub fn new(id: f64, job: &str, case: &str) -> PageJob {
            let job = Job::from_name(job).unwrap_or(Job::Summary);
            PageJob {
                id,
                working: Working::new(job, case),
            }
        }

        /// Steps one chunk; its reply as a worker would post it, or `undefined`.
        pub fn step(&mut self) -> JsValue {
            match self.working.chunk() {
                Some(r) => super::worker::reply_object(&JsValue::from(self.id), r)
                    .0
                    .into(),
                None => JsValue::UNDEFINED,
            }
        }

        /// Whether the job's last word is said.
        pub fn over(&self) -> bool {
            self.working.is_over()
        }
    }
}
