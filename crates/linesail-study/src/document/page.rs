//! The page's shell: its head and style, its provenance and embedded JSON at the end, and
//! a figure or picture within it; a run's page and a study's share it.

use super::chart::Chart;
use super::html::{self, escape};
use super::{Picture, Provenance, Shot};
use serde_json::Value;
use std::fmt::Write;

/// Writes the page's head and opens its body.
pub(super) fn open_page(o: &mut String, title: &str) {
    let _ = writeln!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<meta name=\"generator\" content=\"linesail\"/>\n<title>{}</title>\n<style>{}</style>\n</head>\n<body>",
        escape(title),
        html::STYLE
    );
}

/// Writes the provenance section, the embedded JSON, and closes the page. The date and
/// the wall time are each one line of the file, the only lines that differ between two
/// reports of the same case made the same way.
pub(super) fn close_page(
    o: &mut String,
    prov: &Provenance,
    extra: &[(&str, String)],
    data: &Value,
) {
    let _ = writeln!(
        o,
        "<h2 id=\"provenance\">Provenance</h2>\n<table class=\"provenance\"><tbody>"
    );
    let mut row = |k: &str, v: &str| {
        let _ = writeln!(
            o,
            "<tr><th>{}</th><td><code>{}</code></td></tr>",
            escape(k),
            escape(v)
        );
    };
    row("linesail", &prov.version);
    row(
        "source revision",
        prov.revision
            .as_deref()
            .unwrap_or("not built from a git checkout"),
    );
    for (k, v) in extra {
        row(k, v);
    }
    row("command", &prov.command);
    row("machine", &prov.machine);
    let _ = writeln!(
        o,
        "<tr class=\"date\"><th>date</th><td><code>{}</code></td></tr>",
        escape(&prov.date)
    );
    let _ = writeln!(
        o,
        "<tr class=\"wall\"><th>wall time</th><td><code>{:.2} s</code></td></tr>",
        prov.wall_s
    );
    let _ = writeln!(
        o,
        "</tbody></table>\n<script type=\"application/json\" id=\"linesail-data\">{}</script>\n</body>\n</html>",
        html::script_json(data)
    );
}

pub(super) fn shot(o: &mut String, s: &Shot) {
    o.push_str("<figure>\n");
    match &s.picture {
        Picture::Png(bytes) => {
            use base64::Engine;
            let _ = writeln!(
                o,
                "<img alt=\"{}\" src=\"data:image/png;base64,{}\"/>",
                escape(&s.caption),
                base64::engine::general_purpose::STANDARD.encode(bytes)
            );
        }
        Picture::Svg(svg) => o.push_str(svg),
    }
    let _ = writeln!(
        o,
        "<figcaption>{}</figcaption>\n</figure>",
        escape(&s.caption)
    );
}

pub(super) fn figure(o: &mut String, c: &Chart, caption: &str) {
    let _ = writeln!(
        o,
        "<figure>\n{}<figcaption>{}</figcaption>\n</figure>",
        c.svg(),
        escape(caption)
    );
}
