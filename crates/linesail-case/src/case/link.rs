//! A case in a link: the case as compact RON, deflated and written in base64url, for the
//! web app's URL fragment (`#case=...`), so that a link opens the same case; and with a
//! second case to compare it with (`#case=...&compare=...`).

use super::{from_ron, Case};
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;

/// What the fragment's payload follows: `#case=PAYLOAD`.
pub const FRAGMENT_KEY: &str = "case=";

/// What the second case's payload follows: `&compare=PAYLOAD`.
pub const COMPARE_KEY: &str = "compare=";

/// A link's fragment (without its `#`): `case=` and `case`'s payload, and `&compare=` and
/// the second case's when there is one.
pub fn fragment(case: &Case, compare: Option<&Case>) -> String {
    let mut f = format!("{FRAGMENT_KEY}{}", encode(case));
    if let Some(c) = compare {
        f.push('&');
        f.push_str(COMPARE_KEY);
        f.push_str(&encode(c));
    }
    f
}

/// The payload of `key` in a fragment (with or without its `#`; parts joined by `&`).
pub fn part<'a>(fragment: &'a str, key: &str) -> Option<&'a str> {
    fragment
        .trim_start_matches('#')
        .split('&')
        .find_map(|p| p.strip_prefix(key))
}

/// Most bytes a link's case may inflate to (a case is a few kilobytes).
const MAX_INFLATED: usize = 1 << 20;

/// The link payload of `case`: compact RON, raw deflate (level 9), base64url without padding.
pub fn encode(case: &Case) -> String {
    let ron = ron::to_string(case).expect("a case is plain data and always serializes");
    URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(ron.as_bytes(), 9))
}

/// The case of a link's payload (with or without its `case=`), or what is wrong with it.
pub fn decode(payload: &str) -> Result<Case, String> {
    let payload = payload.trim().trim_start_matches('#');
    let payload = payload.strip_prefix(FRAGMENT_KEY).unwrap_or(payload);
    let bytes = URL_SAFE_NO_PAD
        .decode(payload)
        .map_err(|e| format!("the link's case is not base64url text ({e})"))?;
    let ron = miniz_oxide::inflate::decompress_to_vec_with_limit(&bytes, MAX_INFLATED)
        .map_err(|e| format!("the link's case is not deflated data ({e:?})"))?;
    let text =
        String::from_utf8(ron).map_err(|_| "the link's case is not UTF-8 text".to_string())?;
    from_ron(&text, "the link's case").map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_case_round_trips_through_a_link() {
        for b in super::super::BUILTIN {
            let c = super::super::builtin(b.name).unwrap();
            let link = encode(&c);
            assert!(link.len() < 2000, "{}: {} characters", b.name, link.len());
            assert!(link
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || ch == '-' || ch == '_'));
            assert_eq!(decode(&link).unwrap(), c, "{}", b.name);
            assert_eq!(decode(&format!("#case={link}")).unwrap(), c);
            assert_eq!(encode(&c), link, "the same case gives the same link");
        }
    }

    #[test]
    fn a_fragment_carries_a_second_case_to_compare() {
        let a = super::super::builtin("f111").unwrap();
        let b = super::super::builtin("f111_paper").unwrap();
        let f = fragment(&a, Some(&b));
        assert_eq!(decode(part(&f, FRAGMENT_KEY).unwrap()).unwrap(), a);
        assert_eq!(decode(part(&f, COMPARE_KEY).unwrap()).unwrap(), b);
        assert_eq!(part(&format!("#{f}"), COMPARE_KEY), part(&f, COMPARE_KEY));
        let alone = fragment(&a, None);
        assert_eq!(alone, format!("case={}", encode(&a)));
        assert_eq!(part(&alone, COMPARE_KEY), None);
    }

    #[test]
    fn a_partial_case_in_a_link_takes_the_defaults() {
        let ron = "Case(name: \"Linked\", flight: (aoa_deg: 12.0))";
        let link = URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(ron.as_bytes(), 6));
        let c = decode(&link).unwrap();
        assert_eq!((c.name.as_str(), c.flight.aoa_deg), ("Linked", 12.0));
    }

    #[test]
    fn bad_links_say_what_is_wrong() {
        assert!(decode("not a link!").unwrap_err().contains("base64url"));
        assert!(decode("AAAA").unwrap_err().contains("deflated"));
        let bad = URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(
            b"Case(flight: (mach: ))",
            6,
        ));
        let e = decode(&bad).unwrap_err();
        assert!(e.starts_with("the link's case:1:"), "{e}");
        let range = URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(
            b"Case(flight: (mach: 99.0))",
            6,
        ));
        assert!(decode(&range).unwrap_err().contains("flight.mach"));
    }
}
