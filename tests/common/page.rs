//! Reading a report's page (docs/guide/report.md, "Checking a report"): the page parsed
//! as XML, its figure cells, its embedded JSON and its pictures, and the checks every
//! report's tests make of them.

use base64::Engine;
use quick_xml::events::Event;
use quick_xml::Reader;
use serde_json::Value;

/// A figure cell: where in the embedded JSON it points, the exact value it carries and
/// the text it shows.
#[derive(Debug)]
pub struct Cell {
    pub pointer: String,
    pub value: String,
    pub text: String,
}

/// What a page holds.
#[derive(Debug)]
pub struct Page {
    pub cells: Vec<Cell>,
    pub data: Value,
    pub svgs: usize,
    pub pngs: Vec<Vec<u8>>,
}

/// Parses a page as XML (every element closed and nested, every attribute quoted),
/// panicking at the first fault with its position.
pub fn parse(html: &str) -> Page {
    let body = html
        .strip_prefix("<!DOCTYPE html>\n")
        .expect("the page opens with <!DOCTYPE html>");
    let mut r = Reader::from_str(body);
    r.config_mut().check_end_names = true;
    let (mut cells, mut svgs, mut pngs) = (Vec::new(), 0, Vec::new());
    let mut open: Option<(String, String, usize, String)> = None;
    let mut depth = 0usize;
    let mut in_data = false;
    let mut data = String::new();
    loop {
        let ev = r.read_event().unwrap_or_else(|e| {
            panic!(
                "the page is not well formed at byte {}: {e}",
                r.buffer_position()
            )
        });
        match ev {
            Event::Start(e) => {
                depth += 1;
                let attrs = attributes(&e);
                if e.name().as_ref() == b"svg" {
                    svgs += 1;
                }
                if e.name().as_ref() == b"script"
                    && attrs.iter().any(|(k, v)| k == "id" && v == "linesail-data")
                {
                    in_data = true;
                }
                let get = |k: &str| attrs.iter().find(|(a, _)| a == k).map(|(_, v)| v.clone());
                if let (Some(p), Some(v)) = (get("data-json"), get("data-value")) {
                    open = Some((p, v, depth, String::new()));
                }
            }
            Event::Empty(e) => {
                let attrs = attributes(&e);
                if e.name().as_ref() == b"img" {
                    let src = attrs
                        .iter()
                        .find(|(k, _)| k == "src")
                        .map(|(_, v)| v.clone())
                        .expect("an img has a src");
                    let b64 = src
                        .strip_prefix("data:image/png;base64,")
                        .unwrap_or_else(|| {
                            panic!(
                                "an img that is not an embedded PNG: {}",
                                &src[..40.min(src.len())]
                            )
                        });
                    pngs.push(
                        base64::engine::general_purpose::STANDARD
                            .decode(b64)
                            .expect("the embedded PNG is base64"),
                    );
                }
            }
            Event::Text(t) => {
                let s = t.decode().expect("UTF-8 text").into_owned();
                if in_data {
                    data.push_str(&s);
                }
                if let Some(o) = open.as_mut() {
                    o.3.push_str(&s);
                }
            }
            Event::GeneralRef(g) => {
                let s = match &*g {
                    b"amp" => "&",
                    b"lt" => "<",
                    b"gt" => ">",
                    b"quot" => "\"",
                    other => panic!("an unknown entity &{};", String::from_utf8_lossy(other)),
                };
                if let Some(o) = open.as_mut() {
                    o.3.push_str(s);
                }
            }
            Event::End(_) => {
                if let Some((p, v, d, text)) = open.take() {
                    if d == depth {
                        cells.push(Cell {
                            pointer: p,
                            value: v,
                            text,
                        });
                    } else {
                        open = Some((p, v, d, text));
                    }
                }
                in_data = false;
                depth -= 1;
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(depth, 0, "every element closed");
    let data = serde_json::from_str(&data).expect("the embedded JSON parses");
    Page {
        cells,
        data,
        svgs,
        pngs,
    }
}

fn attributes(e: &quick_xml::events::BytesStart<'_>) -> Vec<(String, String)> {
    e.attributes()
        .map(|a| {
            let a = a.expect("a well-formed attribute");
            (
                String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                    .expect("an attribute's value")
                    .into_owned(),
            )
        })
        .collect()
}

/// Asserts that every figure cell carries exactly the value its pointer names in the
/// page's JSON, and shows it rounded to the decimals it shows; returns how many cells.
pub fn check_figures(page: &Page) -> usize {
    assert!(!page.cells.is_empty(), "the page has figure cells");
    for c in &page.cells {
        let at = page
            .data
            .pointer(&c.pointer)
            .unwrap_or_else(|| panic!("{}: no such place in the page's JSON", c.pointer));
        match at {
            Value::Null => assert_eq!(c.value, "null", "{}", c.pointer),
            Value::Bool(b) => assert_eq!(c.value, b.to_string(), "{}", c.pointer),
            Value::Number(n) => {
                let v = n.as_f64().unwrap();
                let carried: f64 = c
                    .value
                    .parse()
                    .unwrap_or_else(|_| panic!("{}: {}", c.pointer, c.value));
                assert_eq!(
                    carried.to_bits(),
                    v.to_bits(),
                    "{}: carries {} for {v}",
                    c.pointer,
                    c.value
                );
                let shown = leading_number(&c.text)
                    .unwrap_or_else(|| panic!("{}: shows no number: {:?}", c.pointer, c.text));
                let (x, decimals) = shown;
                // A fraction shown in percent.
                let percent = c
                    .text
                    .trim()
                    .split_once(' ')
                    .is_some_and(|(_, rest)| rest.starts_with('%'));
                let (x, v) = if percent { (x, v * 100.0) } else { (x, v) };
                let half = if decimals.1 {
                    // Scientific: half a unit of the mantissa's last digit.
                    0.5 * 10f64.powi(-(decimals.0 as i32)) * 10f64.powf(v.abs().log10().floor())
                } else {
                    0.5 * 10f64.powi(-(decimals.0 as i32))
                };
                assert!(
                    (x - v).abs() <= half * (1.0 + 1e-9) + 1e-300,
                    "{}: shows {:?} for {v}",
                    c.pointer,
                    c.text
                );
            }
            other => panic!("{}: points at {other}", c.pointer),
        }
    }
    page.cells.len()
}

/// The number a cell's text starts with, and its decimals (and whether it is written
/// with an exponent).
fn leading_number(text: &str) -> Option<(f64, (usize, bool))> {
    let t = text.trim();
    let end = t
        .char_indices()
        .find(|&(i, ch)| {
            !(ch.is_ascii_digit()
                || ch == '.'
                || ((ch == '-' || ch == '+') && (i == 0 || t[..i].ends_with('e')))
                || ch == 'e')
        })
        .map_or(t.len(), |(i, _)| i);
    let num = &t[..end];
    let x: f64 = num.parse().ok()?;
    let mantissa = num.split('e').next().unwrap();
    let decimals = mantissa.split('.').nth(1).map_or(0, str::len);
    Some((x, (decimals, num.contains('e'))))
}

/// Asserts that the page reaches nothing outside itself: no address with a scheme, no
/// protocol-relative one, no CSS import or url(), every src an embedded picture.
pub fn assert_self_contained(html: &str) {
    for needle in [
        "http:", "https:", "ftp:", "file:", "@import", "url(", "src=\"//", "href=\"",
    ] {
        assert!(!html.contains(needle), "the page holds {needle:?}");
    }
    for (i, _) in html.match_indices("src=\"") {
        assert!(
            html[i + 5..].starts_with("data:image/png;base64,"),
            "a src that is not an embedded picture at byte {i}"
        );
    }
}

/// The page with the lines that may differ between two reports of the same case (the
/// date and the wall time) taken out.
pub fn without_date(html: &str) -> String {
    html.lines()
        .filter(|l| !l.starts_with("<tr class=\"date\">") && !l.starts_with("<tr class=\"wall\">"))
        .collect::<Vec<_>>()
        .join("\n")
}
