//! Numbers as text: the significant-digit format shared by the warning texts of the library
//! ([`crate::coefficient_report`]) and the tables of the front ends.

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
}
