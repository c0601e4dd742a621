//! Decimal and hexadecimal fields read from bytes without allocation.

/// Powers of ten exactly representable in f64.
const POW10: [f64; 16] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
];

/// A decimal number `[+-]digits[.digits]` (at least one digit, at most 15 in all), as the
/// nearest f64 of its exact value; `None` for anything else, an empty field included.
pub(crate) fn decimal(field: &[u8]) -> Option<f64> {
    let (negative, rest) = match field.split_first() {
        Some((b'-', r)) => (true, r),
        Some((b'+', r)) => (false, r),
        _ => (false, field),
    };
    let mut mantissa: u64 = 0;
    let (mut digits, mut fraction, mut point) = (0usize, 0usize, false);
    for &b in rest {
        match b {
            b'0'..=b'9' => {
                digits += 1;
                if digits > 15 {
                    return None;
                }
                mantissa = mantissa * 10 + u64::from(b - b'0');
                if point {
                    fraction += 1;
                }
            }
            b'.' if !point => point = true,
            _ => return None,
        }
    }
    if digits == 0 {
        return None;
    }
    // Both exact (mantissa < 10^15 < 2^53, the power from the table): one rounding.
    let value = mantissa as f64 / *POW10.get(fraction)?;
    Some(if negative { -value } else { value })
}

/// `x` modulo `period`, in [0, period) (libm's `fmod` keeps panic paths, and `%` on floats
/// calls compiler-builtins' `fmod`, which needs unwinding tables).
pub(crate) fn wrap(x: f64, period: f64) -> f64 {
    let r = x - period * libm::floor(x / period);
    if r >= period || r < 0.0 { 0.0 } else { r }
}

/// Unsigned decimal digits only (no sign, no point), e.g. TSS1's fixed-width fields.
pub(crate) fn digits(field: &[u8]) -> Option<u32> {
    if field.is_empty() || field.len() > 9 {
        return None;
    }
    let mut v: u32 = 0;
    for &b in field {
        if !b.is_ascii_digit() {
            return None;
        }
        v = v * 10 + u32::from(b - b'0');
    }
    Some(v)
}

/// One hexadecimal digit, either case.
pub(crate) fn hex_digit(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Unsigned hexadecimal digits (at most 8).
pub(crate) fn hex(field: &[u8]) -> Option<u32> {
    if field.is_empty() || field.len() > 8 {
        return None;
    }
    let mut v: u32 = 0;
    for &b in field {
        v = (v << 4) | u32::from(hex_digit(b)?);
    }
    Some(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_as_written() {
        assert_eq!(decimal(b"-0.30"), Some(-0.3));
        assert_eq!(decimal(b"+0.31"), Some(0.31));
        assert_eq!(decimal(b"158.09"), Some(158.09));
        assert_eq!(decimal(b"7"), Some(7.0));
        assert_eq!(decimal(b".5"), Some(0.5));
        assert_eq!(decimal(b"5."), Some(5.0));
        for bad in [
            &b""[..],
            b"-",
            b".",
            b"1.2.3",
            b"1e3",
            b" 1",
            b"1234567890123456",
        ] {
            assert_eq!(decimal(bad), None, "{:?}", core::str::from_utf8(bad));
        }
    }

    #[test]
    fn digits_and_hex() {
        assert_eq!(digits(b"0325"), Some(325));
        assert_eq!(digits(b"03 5"), None);
        assert_eq!(hex(b"FFCA"), Some(0xffca));
        assert_eq!(hex(b"0a"), Some(10));
        assert_eq!(hex(b"0g"), None);
    }
}
