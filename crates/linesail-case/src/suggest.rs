//! "Did you mean" for a mistyped name: the nearest of the names allowed, by Jaro-Winkler
//! similarity (strsim), the measure clap uses for its subcommands. A case name, a field
//! path and an option's value all take their suggestion from here.

/// Least similarity (0 to 1) for a name to be offered: below it a name is more likely
/// another word than a slip of the fingers (the unit tests hold both sides of it).
pub const LEAST_SIMILARITY: f64 = 0.8;

/// The allowed name nearest `given`, if one is near enough ([`LEAST_SIMILARITY`]); the first
/// in order among equals. Case does not count: `F111` suggests `f111`.
pub fn nearest<'a>(given: &str, allowed: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let given = given.to_lowercase();
    let mut best: Option<(&str, f64)> = None;
    for name in allowed {
        let score = strsim::jaro_winkler(&given, &name.to_lowercase());
        if score >= LEAST_SIMILARITY && best.is_none_or(|(_, b)| score > b) {
            best = Some((name, score));
        }
    }
    best.map(|(name, _)| name)
}

/// `; did you mean `NAME`?` for the nearest allowed name, or nothing.
pub fn did_you_mean<'a>(given: &str, allowed: impl IntoIterator<Item = &'a str>) -> String {
    nearest(given, allowed).map_or(String::new(), |n| format!("; did you mean `{n}`?"))
}

/// The suggestion for a serde or RON message about a name that is not allowed: "unknown
/// variant `eulr`, expected one of `euler`, `verlet`", "unknown field `aoa`, expected ...",
/// and RON's "Unexpected variant named `eulr` in enum ..., expected one of ...". Empty when
/// the message is of another kind or no allowed name is near.
pub fn for_message(message: &str) -> String {
    let Some((given, rest)) = [
        "unknown variant `",
        "unknown field `",
        "Unexpected variant named `",
        "Unexpected field named `",
        "No such variant `",
    ]
    .iter()
    .find_map(|start| {
        let at = message.find(start)? + start.len();
        let (given, rest) = message[at..].split_once('`')?;
        Some((given, rest))
    }) else {
        return String::new();
    };
    let Some(list) = rest.find("expected").map(|at| &rest[at..]) else {
        return String::new();
    };
    // The names are the back-quoted words after "expected".
    let allowed: Vec<&str> = list.split('`').skip(1).step_by(2).collect();
    did_you_mean(given, allowed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_names_are_offered_and_far_ones_not() {
        let cases = ["f111", "f111_paper", "mach124", "ground"];
        assert_eq!(nearest("f11", cases), Some("f111"));
        assert_eq!(nearest("F111", cases), Some("f111"));
        assert_eq!(nearest("mach12", cases), Some("mach124"));
        assert_eq!(nearest("grund", cases), Some("ground"));
        assert_eq!(nearest("parachute", cases), None);
        assert_eq!(
            nearest("flight.aoa", ["flight.mach", "flight.aoa_deg"]),
            Some("flight.aoa_deg")
        );
    }

    #[test]
    fn messages_about_names_get_their_suggestion() {
        assert_eq!(
            for_message("unknown variant `eulr`, expected one of `semi_implicit`, `euler`"),
            "; did you mean `euler`?"
        );
        assert_eq!(
            for_message("unknown variant `eulr`, expected `semi_implicit` or `euler`"),
            "; did you mean `euler`?"
        );
        assert_eq!(for_message("invalid type: string \"x\", expected f64"), "");
        assert_eq!(for_message("unknown variant `zzz`, expected `euler`"), "");
    }
}
