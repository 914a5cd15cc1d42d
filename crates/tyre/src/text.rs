//! Numbers as text. Two rules, each used everywhere it applies:
//!
//! * [`fmt_num`], numbers in messages: every error and warning of the library prints its numbers
//!   through it, so that no message holds the 300 digits of `1e300` in positional notation;
//! * [`significant`], the significant-digit format shared by the warning texts of
//!   [`crate::coefficient_report`] and the tables of the front ends.

use std::borrow::Borrow;
use std::fmt;

/// Significant digits of a number in a message.
const DIGITS: usize = 6;

/// `x` for a message: at most 6 significant digits, trailing zeros dropped; positional between
/// `1e-4` and `1e6` (`0.034`, `-100000`), exponent form outside (`1e300`, `-2.5e-12`); `NaN`,
/// `inf` and `-inf` spelled out.
///
/// ```
/// use tyre::fmt_num;
/// assert_eq!(fmt_num(0.2285).to_string(), "0.2285");
/// assert_eq!(fmt_num(-1e5).to_string(), "-100000");
/// assert_eq!(fmt_num(1e300).to_string(), "1e300");
/// assert_eq!(fmt_num(1.0 / 3.0).to_string(), "0.333333");
/// assert_eq!(fmt_num(f64::NAN).to_string(), "NaN");
/// ```
pub fn fmt_num(x: impl Borrow<f64>) -> FmtNum {
    FmtNum(*x.borrow())
}

/// A number displayed by [`fmt_num`]'s rules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FmtNum(pub f64);

impl fmt::Display for FmtNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.pad("NaN");
        }
        if x.is_infinite() {
            return f.pad(if x > 0.0 { "inf" } else { "-inf" });
        }
        if x == 0.0 {
            return f.pad("0");
        }
        // Rounded once to DIGITS significant digits; its exponent decides the form.
        let sci = format!("{:.*e}", DIGITS - 1, x);
        let (mantissa, exponent) = sci.split_once('e').expect("`{:e}` has an exponent");
        let exponent: i32 = exponent.parse().expect("`{:e}` exponent is an integer");
        let text = if (-4..6).contains(&exponent) {
            let decimals = (DIGITS as i32 - 1 - exponent).max(0) as usize;
            trim_zeros(&format!("{x:.decimals$}")).to_string()
        } else {
            format!("{}e{exponent}", trim_zeros(mantissa))
        };
        f.pad(&text)
    }
}

/// `x` with `decimals` decimals (as `{:.decimals$}`) when it is below `1e6` in magnitude, else
/// as [`fmt_num`]: for the bounded ratios of warnings, whose usual form is kept.
pub(crate) fn fmt_fixed(x: f64, decimals: usize) -> String {
    if x.abs() < 1e6 {
        format!("{x:.decimals$}")
    } else {
        fmt_num(x).to_string()
    }
}

/// `text` without the trailing zeros of its fraction (and without a bare trailing `.`).
fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

/// Formats `x` with `sig` significant digits: fixed notation for 1e-3 ≤ |x| < 1e7 (trailing
/// zeros dropped), otherwise scientific. Non-finite values print as `undefined`.
pub fn significant(x: f64, sig: usize) -> String {
    if !x.is_finite() {
        return "undefined".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let exponent = x.abs().log10().floor() as i32;
    if (-3..7).contains(&exponent) {
        let decimals = (sig as i32 - 1 - exponent).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        format!("{x:.prec$e}", prec = sig.saturating_sub(1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(significant(0.2285, 6), "0.2285");
        assert_eq!(significant(220000.0, 6), "220000");
        assert_eq!(significant(-1234.56789, 6), "-1234.57");
        assert_eq!(significant(1.5e-5, 4), "1.500e-5");
        assert_eq!(significant(f64::NAN, 4), "undefined");
        assert_eq!(significant(0.0, 4), "0");
    }

    mod messages {
        use super::super::fmt_num;

        fn s(x: f64) -> String {
            fmt_num(x).to_string()
        }

        #[test]
        fn ordinary_numbers_print_as_before() {
            for (x, t) in [
                (0.0, "0"),
                (-0.0, "0"),
                (0.034, "0.034"),
                (116.6, "116.6"),
                (-0.2, "-0.2"),
                (300.0, "300"),
                (-100000.0, "-100000"),
                (2.2e5, "220000"),
                (0.0001, "0.0001"),
                (1.5e-3, "0.0015"),
            ] {
                assert_eq!(s(x), t, "{x:?}");
            }
        }

        #[test]
        fn long_and_extreme_numbers_are_short() {
            for (x, t) in [
                (1e300, "1e300"),
                (-1e-300, "-1e-300"),
                (1e6, "1e6"),
                (999999.7, "1e6"),
                (123456789.0, "1.23457e8"),
                (0.31350000000000003, "0.3135"),
                (1.0 / 3.0, "0.333333"),
                (2.5e-12, "2.5e-12"),
                (9.99e-5, "9.99e-5"),
                (f64::MAX, "1.79769e308"),
                (f64::MIN_POSITIVE / 4.0, "5.56268e-309"),
                (f64::NAN, "NaN"),
                (f64::INFINITY, "inf"),
                (f64::NEG_INFINITY, "-inf"),
            ] {
                assert_eq!(s(x), t, "{x:?}");
                assert!(s(x).len() <= 12, "{x:?}: {}", s(x));
            }
        }
    }
}
