//! The corpus and its mutations: the built-in cases, the Monte Carlo spread and the ground
//! test's measured data as they ship, changed byte by byte and token by token, and JSON
//! values changed leaf by leaf.

use proptest::prelude::*;
use serde_json::Value;

/// Tokens an adversary tries: extreme and non-finite numbers, integers past their type,
/// RON's own punctuation and words, and a very long number.
pub fn tokens() -> Vec<String> {
    [
        "1e300",
        "-1e300",
        "5e-324",
        "2.3e-308",
        "1e-9",
        "-1",
        "0",
        "0.0",
        "1",
        "inf",
        "-inf",
        "NaN",
        "Some(inf)",
        "Some(nan)",
        "None",
        "4294967295",
        "4294967296",
        "18446744073709551615",
        "-9223372036854775808",
        "true",
        "\"x\"",
        "(",
        ")",
        "[",
        "]",
        ",",
        ":",
        "//",
        "/*",
        "\n",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain(["9".repeat(400)])
    .collect()
}

/// One edit of a text.
#[derive(Debug, Clone)]
pub enum Edit {
    /// Set the byte at (a fraction of) the length.
    Byte(u32, u8),
    /// Insert a token there.
    Insert(u32, usize),
    /// Delete up to n bytes there.
    Delete(u32, u8),
    /// Replace the k-th number in the text with a token.
    Number(u32, usize),
    /// Copy up to n bytes from one place to another.
    Duplicate(u32, u8, u32),
}

/// Up to six edits.
pub fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let n = tokens().len();
    let edit = prop_oneof![
        (any::<u32>(), any::<u8>()).prop_map(|(p, b)| Edit::Byte(p, b)),
        (any::<u32>(), 0..n).prop_map(|(p, t)| Edit::Insert(p, t)),
        (any::<u32>(), 1u8..64).prop_map(|(p, k)| Edit::Delete(p, k)),
        (any::<u32>(), 0..n).prop_map(|(k, t)| Edit::Number(k, t)),
        (any::<u32>(), 1u8..64, any::<u32>()).prop_map(|(p, k, q)| Edit::Duplicate(p, k, q)),
    ];
    prop::collection::vec(edit, 1..6)
}

fn at(p: u32, len: usize) -> usize {
    if len == 0 {
        0
    } else {
        p as usize % (len + 1)
    }
}

/// The byte ranges of the numbers in `text` (a digit run with its sign, point and
/// exponent).
fn numbers(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        if text[i].is_ascii_digit() {
            let start = if i > 0 && text[i - 1] == b'-' {
                i - 1
            } else {
                i
            };
            let mut j = i;
            while j < text.len() && (text[j].is_ascii_alphanumeric() || b".+-".contains(&text[j])) {
                j += 1;
            }
            out.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// `text` with `edits` applied in order (bytes: the result may not be UTF-8, and is read
/// lossily, as a file of bytes would be).
pub fn apply(text: &str, edits: &[Edit]) -> String {
    let toks = tokens();
    let mut b = text.as_bytes().to_vec();
    for e in edits {
        match *e {
            Edit::Byte(p, v) => {
                if !b.is_empty() {
                    let i = p as usize % b.len();
                    b[i] = v;
                }
            }
            Edit::Insert(p, t) => {
                let i = at(p, b.len());
                b.splice(i..i, toks[t].bytes());
            }
            Edit::Delete(p, k) => {
                let i = at(p, b.len());
                let j = (i + k as usize).min(b.len());
                b.drain(i..j);
            }
            Edit::Number(k, t) => {
                let nums = numbers(&b);
                if !nums.is_empty() {
                    let (i, j) = nums[k as usize % nums.len()];
                    b.splice(i..j, toks[t].bytes());
                }
            }
            Edit::Duplicate(p, k, q) => {
                let i = at(p, b.len());
                let j = (i + k as usize).min(b.len());
                let piece: Vec<u8> = b[i..j].to_vec();
                let d = at(q, b.len());
                b.splice(d..d, piece);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// The built-in cases' RON texts.
pub fn cases() -> Vec<&'static str> {
    linesail::case::BUILTIN.iter().map(|b| b.ron).collect()
}

/// The shipped Monte Carlo spread.
pub const SPREAD: &str = include_str!("../../cases/f111_dispersions.ron");

/// The ground test's measured data.
pub const MEASURED: &str = include_str!("../data/ground_test.csv");

/// One edit of a JSON value: the k-th leaf set to a replacement.
#[derive(Debug, Clone)]
pub struct Leaf(pub u32, pub usize);

/// Replacements for a JSON leaf: numbers at and past every bound, other types.
pub fn leaves() -> Vec<Value> {
    serde_json::from_str(
        r#"[0, 1, -1, 2, 1000001, 4294967295, 18446744073709551615, 1e300, -1e300, 5e-324,
           0.5, 1e10, "", "nope.x", "flight.aoa_deg", null, true, [], {}, [0, 0],
           [100000, 100000], [1, 2, 3]]"#,
    )
    .expect("valid JSON")
}

/// Up to four leaf edits.
pub fn leaf_edits() -> impl Strategy<Value = Vec<Leaf>> {
    let n = leaves().len();
    prop::collection::vec((any::<u32>(), 0..n).prop_map(|(k, v)| Leaf(k, v)), 1..4)
}

fn leaf_count(v: &Value) -> usize {
    match v {
        Value::Array(a) => a.iter().map(leaf_count).sum::<usize>().max(1),
        Value::Object(m) => m.values().map(leaf_count).sum::<usize>().max(1),
        _ => 1,
    }
}

fn set_leaf(v: &mut Value, mut k: usize, new: &Value) -> usize {
    match v {
        Value::Array(a) if !a.is_empty() => {
            for x in a {
                k = set_leaf(x, k, new);
                if k == usize::MAX {
                    return k;
                }
            }
            k
        }
        Value::Object(m) if !m.is_empty() => {
            for x in m.values_mut() {
                k = set_leaf(x, k, new);
                if k == usize::MAX {
                    return k;
                }
            }
            k
        }
        _ => {
            if k == 0 {
                *v = new.clone();
                usize::MAX
            } else {
                k - 1
            }
        }
    }
}

/// `v` with each leaf edit applied in order.
pub fn apply_leaves(v: &Value, edits: &[Leaf]) -> Value {
    let subs = leaves();
    let mut out = v.clone();
    for Leaf(k, s) in edits {
        let n = leaf_count(&out);
        set_leaf(&mut out, *k as usize % n, &subs[*s]);
    }
    out
}
