//! The page's markup: escaping, numbers as the page shows them, and the figure cells that
//! carry their value from the embedded JSON (docs/guide/report.md, "Checking a report").
//!
//! The page is written as well-formed XML as well as HTML (every element closed, every
//! attribute quoted), so that any XML reader can check it and pick its figures out.

use serde_json::Value;
use std::fmt::Write;

/// `text` with `&`, `<`, `>` and `"` escaped for an element's text or an attribute.
pub fn escape(text: &str) -> String {
    let mut o = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            c => o.push(c),
        }
    }
    o
}

/// JSON made safe inside a `<script>` element: `<`, `>` and `&` only occur in JSON
/// strings, where their `\u` escapes mean the same.
pub fn script_json(v: &Value) -> String {
    serde_json::to_string(v)
        .expect("a JSON value always serializes")
        .replace('<', "\\u003c")
        .replace('>', "\\u003e")
        .replace('&', "\\u0026")
}

/// Decimals the page gives a value of this unit: times to the tenth of a millisecond,
/// loads to the pound, lengths to the hundredth of a foot; otherwise four significant
/// digits.
pub fn decimals(v: f64, unit: &str) -> usize {
    match unit {
        "s" => 4,
        "lb" | "ft/s" => 0,
        "ft" => 2,
        "deg" => 1,
        _ => {
            let a = v.abs();
            if a == 0.0 || !a.is_finite() {
                3
            } else {
                (3 - a.log10().floor() as i32).clamp(0, 6) as usize
            }
        }
    }
}

/// A value as the page shows it: fixed decimals ([`decimals`]) and its unit.
pub fn number(v: f64, unit: &str) -> String {
    let d = decimals(v, unit);
    // "-": the studies' mark of a figure without a unit.
    if unit.is_empty() || unit == "-" {
        format!("{v:.d$}")
    } else {
        format!("{v:.d$} {unit}")
    }
}

/// A cell that shows a figure of the embedded JSON: its class, the JSON pointer
/// (`data-json`), the exact value there as text (`data-value`: the number, `true`/`false`,
/// or `null`), and what the page shows.
pub fn data_cell(class: &str, pointer: &str, value: &str, shown: &str) -> String {
    format!(
        "<td class=\"{class}\" data-json=\"{}\" data-value=\"{}\">{}</td>",
        escape(pointer),
        escape(value),
        escape(shown)
    )
}

/// A figure's cell ([`data_cell`]): the value as shown ([`number`]), or `absent` where the
/// figure is `None`.
pub fn figure_cell(pointer: &str, v: Option<f64>, unit: &str, absent: &str) -> String {
    match v {
        Some(x) => data_cell("num", pointer, &exact(x), &number(x, unit)),
        None => data_cell("num", pointer, "null", absent),
    }
}

/// The shortest decimal that reads back as `v` (as serde_json writes it).
pub fn exact(v: f64) -> String {
    serde_json::Number::from_f64(v).map_or_else(|| "null".into(), |n| n.to_string())
}

/// A plain table: a caption, headings, and rows of ready cells (each a whole `<td>` or
/// `<th>`).
pub fn table(o: &mut String, class: &str, caption: &str, headings: &[&str], rows: &[Vec<String>]) {
    let rows: Vec<(&str, &[String])> = rows.iter().map(|r| ("", r.as_slice())).collect();
    table_classed(o, class, caption, headings, &rows);
}

/// [`table`] with a class for each row (`""`: none).
pub fn table_classed(
    o: &mut String,
    class: &str,
    caption: &str,
    headings: &[&str],
    rows: &[(&str, &[String])],
) {
    let _ = writeln!(o, "<table class=\"{class}\">");
    if !caption.is_empty() {
        let _ = writeln!(o, "<caption>{}</caption>", escape(caption));
    }
    if !headings.is_empty() {
        o.push_str("<thead><tr>");
        for h in headings {
            let _ = write!(o, "<th>{}</th>", escape(h));
        }
        o.push_str("</tr></thead>\n");
    }
    o.push_str("<tbody>\n");
    for (row_class, cells) in rows {
        if row_class.is_empty() {
            o.push_str("<tr>");
        } else {
            let _ = write!(o, "<tr class=\"{row_class}\">");
        }
        for c in *cells {
            o.push_str(c);
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</tbody></table>\n");
}

/// A text cell.
pub fn td(text: &str) -> String {
    format!("<td>{}</td>", escape(text))
}

/// A text cell of a class (`warn`, `num`, ...).
pub fn td_class(class: &str, text: &str) -> String {
    format!("<td class=\"{class}\">{}</td>", escape(text))
}

/// A row heading.
pub fn th(text: &str) -> String {
    format!("<th>{}</th>", escape(text))
}

/// The page's style: one column the width of A4's and Letter's printable area, tables and
/// figures kept whole across page breaks, warnings in red.
pub const STYLE: &str = r#"
@page { margin: 14mm 14mm 16mm 14mm; }
html { font-family: "DejaVu Sans", "Helvetica", "Arial", sans-serif; font-size: 10pt; color: #111; }
body { max-width: 178mm; margin: 0 auto; padding: 6mm 0; }
h1 { font-size: 16pt; margin: 0 0 2mm 0; }
h2 { font-size: 12.5pt; margin: 6mm 0 2mm 0; border-bottom: 0.4pt solid #888; break-after: avoid; }
h3 { font-size: 10.5pt; margin: 4mm 0 1mm 0; break-after: avoid; }
p { margin: 1mm 0 2mm 0; }
table { border-collapse: collapse; margin: 1mm 0 3mm 0; break-inside: avoid; }
table.long { break-inside: auto; }
caption { text-align: left; font-weight: bold; padding-bottom: 1mm; }
th, td { padding: 0.6mm 2.4mm 0.6mm 0; text-align: left; vertical-align: top; border-bottom: 0.3pt solid #ddd; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.summary td:nth-child(3) { text-align: left; }
td.warn, .warn { color: #b00000; font-weight: bold; }
tr.set td, tr.set th { background: #fff4cc; }
figure { margin: 2mm 0 4mm 0; break-inside: avoid; }
figure svg, figure img { display: block; width: 100%; height: auto; max-height: 120mm; }
figcaption { font-size: 9pt; color: #333; margin-top: 1mm; }
div.warning { border: 0.8pt solid #b00000; color: #b00000; padding: 1.5mm 2.5mm; margin: 2mm 0; break-inside: avoid; }
div.ok { border: 0.8pt solid #2a7a2a; color: #1d5e1d; padding: 1.5mm 2.5mm; margin: 2mm 0; break-inside: avoid; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 9pt; }
.small { font-size: 8.5pt; color: #444; }
"#;
