//! Comparing [`for_each_value`](crate::for_each_value) with a stored copy, without `std`.
//!
//! The stored format (`tests/golden/vectors.txt`) is one value per line, `name 0xXXXXXXXX`,
//! in the order [`for_each_value`](crate::for_each_value) produces them; blank lines and
//! lines starting with `#` are ignored.

use core::fmt;

/// Why a stored copy does not match what this target computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CheckError<'a> {
    /// The value at `index` differs (in name or bits) from line `line` of the stored copy.
    Mismatch {
        /// 0-based position in the value stream.
        index: usize,
        /// 1-based line in the stored copy.
        line: usize,
        /// The name computed here.
        name: &'static str,
        /// The bits computed here.
        actual: u32,
        /// The stored name.
        expected_name: &'a str,
        /// The stored bits.
        expected: u32,
    },
    /// The stored copy ends before the value stream does.
    Missing {
        /// 0-based position of the first value with no stored line.
        index: usize,
        /// Its name.
        name: &'static str,
        /// Its bits.
        actual: u32,
    },
    /// The stored copy has lines after the value stream ended.
    Extra {
        /// 1-based line in the stored copy.
        line: usize,
    },
    /// A stored line is not `name 0xXXXXXXXX`.
    Malformed {
        /// 1-based line in the stored copy.
        line: usize,
        /// Its text.
        text: &'a str,
    },
}

impl fmt::Display for CheckError<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CheckError::Mismatch {
                index,
                line,
                name,
                actual,
                expected_name,
                expected,
            } => write!(
                f,
                "value #{index} ({name}) is {actual:#010x}, \
                 but line {line} stores {expected_name} {expected:#010x}"
            ),
            CheckError::Missing {
                index,
                name,
                actual,
            } => {
                write!(f, "value #{index} ({name} {actual:#010x}) is not stored")
            }
            CheckError::Extra { line } => {
                write!(
                    f,
                    "line {line}: stored values continue past the computed ones"
                )
            }
            CheckError::Malformed { line, text } => {
                write!(f, "line {line}: `{text}` is not `name 0xXXXXXXXX`")
            }
        }
    }
}

/// The stored values of `expected`: `(1-based line, name, bits)` of every data line.
fn stored_values(
    expected: &str,
) -> impl Iterator<Item = Result<(usize, &str, u32), CheckError<'_>>> {
    expected
        .lines()
        .enumerate()
        .map(|(i, text)| (i + 1, text.trim()))
        .filter(|(_, text)| !text.is_empty() && !text.starts_with('#'))
        .map(|(line, text)| parse_line(line, text))
}

fn parse_line(line: usize, text: &str) -> Result<(usize, &str, u32), CheckError<'_>> {
    let malformed = CheckError::Malformed { line, text };
    let (name, hex) = text.split_once(' ').ok_or(malformed)?;
    let digits = hex.trim().strip_prefix("0x").ok_or(malformed)?;
    if digits.len() != 8 {
        return Err(malformed);
    }
    let bits = u32::from_str_radix(digits, 16).map_err(|_| malformed)?;
    Ok((line, name, bits))
}

/// Compares every value of [`for_each_value`](crate::for_each_value) with `expected` (the
/// text of `tests/golden/vectors.txt`) and returns how many matched, or the first
/// difference.
///
/// ```
/// let mut text = String::new();
/// vzorek_golden::for_each_value(|name, bits| text += &format!("{name} {bits:#010x}\n"));
/// assert_eq!(vzorek_golden::check(&text), Ok(vzorek_golden::value_count()));
/// assert!(vzorek_golden::check("").is_err());
/// ```
pub fn check(expected: &str) -> Result<usize, CheckError<'_>> {
    compare(stored_values(expected), None)
}

/// [`check`] for stored values already parsed (e.g. compiled into a table, as the Cortex-M
/// harness does to fit the Cortex-M0's flash): `(1-based line, name, bits)` in order.
///
/// ```
/// let mut values = Vec::new();
/// vzorek_golden::for_each_value(|name, bits| values.push((values.len() + 1, name, bits)));
/// assert_eq!(vzorek_golden::check_values(values.iter().copied()), Ok(values.len()));
/// values[3].2 ^= 1;
/// assert!(vzorek_golden::check_values(values.iter().copied()).is_err());
/// ```
pub fn check_values<'a>(
    stored: impl IntoIterator<Item = (usize, &'a str, u32)>,
) -> Result<usize, CheckError<'a>> {
    compare(stored.into_iter().map(Ok), None)
}

/// [`check_values`] for one [`crate::Part`] of the values, against the stored values of that
/// part only.
pub fn check_values_of<'a>(
    part: crate::Part,
    stored: impl IntoIterator<Item = (usize, &'a str, u32)>,
) -> Result<usize, CheckError<'a>> {
    compare(stored.into_iter().map(Ok), Some(part))
}

fn compare<'a>(
    mut stored: impl Iterator<Item = Result<(usize, &'a str, u32), CheckError<'a>>>,
    part: Option<crate::Part>,
) -> Result<usize, CheckError<'a>> {
    let mut first_error = None;
    let mut index = 0;
    let mut each = |name: &'static str, actual: u32| {
        if first_error.is_none() {
            first_error = match stored.next() {
                None => Some(CheckError::Missing {
                    index,
                    name,
                    actual,
                }),
                Some(Err(malformed)) => Some(malformed),
                Some(Ok((line, expected_name, expected))) => {
                    let same = expected_name == name && expected == actual;
                    (!same).then_some(CheckError::Mismatch {
                        index,
                        line,
                        name,
                        actual,
                        expected_name,
                        expected,
                    })
                }
            };
        }
        index += 1;
    };
    match part {
        None => crate::for_each_value(&mut each),
        Some(part) => crate::for_each_value_of(part, &mut each),
    }
    if let Some(error) = first_error {
        return Err(error);
    }
    match stored.next() {
        None => Ok(index),
        Some(Err(malformed)) => Err(malformed),
        Some(Ok((line, _, _))) => Err(CheckError::Extra { line }),
    }
}
