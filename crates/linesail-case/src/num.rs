//! Numbers and echoed text as messages print them: short enough to read.

/// A number in its shortest round-trip digits, in exponent form where that is much shorter:
/// `0.25`, `1000`, `0.0001`, `13672`, `1e6`, `1e300`, `2.3e-308`, `inf`.
pub fn short(v: f64) -> String {
    let plain = format!("{v}");
    let exp = format!("{v:e}");
    if exp.len() + 3 < plain.len() {
        exp
    } else {
        plain
    }
}

/// A derived number to two significant digits, as [`short`] prints it: `5e-9`, `2.3e8`,
/// `0.018`.
pub fn short_sig(v: f64) -> String {
    short(format!("{v:.1e}").parse().unwrap_or(v))
}

/// Most characters of a user's input a message echoes.
pub const ECHO_CHARS: usize = 40;

/// `text` cut to [`ECHO_CHARS`] characters, with `...` and its full length where cut, so that
/// a message quoting a 5 MB cell stays one line.
pub fn clip(text: &str) -> String {
    clip_to(text, ECHO_CHARS)
}

/// `text` cut to `most` characters, as [`clip`] cuts.
pub fn clip_to(text: &str, most: usize) -> String {
    let n = text.chars().count();
    if n <= most {
        text.to_string()
    } else {
        let head: String = text.chars().take(most).collect();
        format!("{head}... ({n} characters)")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(2.3e-308), "2.3e-308");
        assert_eq!(short(0.25), "0.25");
        assert_eq!(short(13672.0), "13672");
        assert_eq!(short(-180.0), "-180");
        assert_eq!(short(1e6), "1e6");
        assert_eq!(short(1000.0), "1000");
        assert_eq!(short(1e-4), "0.0001");
        assert_eq!(short(1e-9), "1e-9");
        assert_eq!(short(f64::INFINITY), "inf");
        assert_eq!(short(f64::NAN), "NaN");
    }

    #[test]
    fn clipped_echo() {
        assert_eq!(clip("abc"), "abc");
        let long = "x".repeat(5000);
        let c = clip(&long);
        assert!(c.starts_with(&"x".repeat(40)));
        assert!(c.ends_with("... (5000 characters)"), "{c}");
    }
}
