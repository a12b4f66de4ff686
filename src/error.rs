//! The crate's one error type.
//!
//! Constructors validate their input and return `Result<_, Error>`; sampling calls never fail
//! (they clamp, see [`crate::fixed::clamp_unit`]). Every variant names *what* was wrong (the
//! argument, as a `&'static str`) and, where there is one, *where* (the index) and the
//! offending value, so a message reads like
//! `weights[17] is NaN` or `diffuse + specular exceeds 1 in channel 2 (0.7 + 0.4 = 1.1)`.
//!
//! ```
//! use vzorek::Error;
//! let e = Error::NonFinite { what: "weights", index: 17, value: f32::NAN };
//! assert_eq!(e.to_string(), "weights[17] is not finite (NaN)");
//! ```

use core::fmt;

/// What a constructor found wrong with its input.
///
/// `#[non_exhaustive]`: match with a wildcard arm; new checks may add variants.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The input (named by `what`) has no elements.
    Empty {
        /// The argument, e.g. `"weights"`.
        what: &'static str,
    },
    /// `what[index]` is NaN or ±infinity.
    NonFinite {
        /// The argument, e.g. `"weights"`.
        what: &'static str,
        /// Position of the offending element (0 for a scalar argument).
        index: usize,
        /// The offending value.
        value: f32,
    },
    /// `what[index]` is negative where only non-negative values make sense.
    Negative {
        /// The argument, e.g. `"weights"`.
        what: &'static str,
        /// Position of the offending element (0 for a scalar argument).
        index: usize,
        /// The offending value.
        value: f32,
    },
    /// Every element of `what` is zero, so there is nothing to normalise.
    ZeroTotal {
        /// The argument, e.g. `"weights"`.
        what: &'static str,
    },
    /// The input needs more room than the storage has (`heapless::Vec` capacity or a caller's
    /// buffer).
    CapacityExceeded {
        /// The storage, e.g. `"cdf buffer"`.
        what: &'static str,
        /// How many elements were needed.
        needed: usize,
        /// How many fit.
        capacity: usize,
    },
    /// Two sizes that must agree do not (e.g. `width × height` against a slice length).
    SizeMismatch {
        /// The argument, e.g. `"pixels"`.
        what: &'static str,
        /// The size implied by the other arguments.
        expected: usize,
        /// The size given.
        actual: usize,
    },
    /// `what[index] = value` lies outside `[min, max]`.
    OutOfRange {
        /// The argument, e.g. `"diffuse"`.
        what: &'static str,
        /// Position (channel, element) of the offending value; 0 for a scalar.
        index: usize,
        /// The offending value.
        value: f32,
        /// Smallest allowed value.
        min: f32,
        /// Largest allowed value.
        max: f32,
    },
    /// `ρ_d + ρ_s > 1` in one colour channel: the material would create energy.
    EnergyNotConserved {
        /// The channel (0 = red, 1 = green, 2 = blue).
        channel: usize,
        /// ρ_d in that channel.
        diffuse: f32,
        /// ρ_s in that channel.
        specular: f32,
    },
    /// `what[index]` holds `count` samples where an estimate needs at least `needed` (a
    /// stratum with one sample has no sample variance).
    TooFewSamples {
        /// The argument, e.g. `"stratum"`.
        what: &'static str,
        /// Position of the offending element.
        index: usize,
        /// How many samples it holds.
        count: u64,
        /// How many the estimate needs.
        needed: u64,
    },
    /// Word `index` of a table loaded with a distribution's `from_table` holds `value`, which
    /// breaks the invariant `reason` of the tables the distribution builds: the table is
    /// corrupted, or was built for another shape or distribution.
    BadTable {
        /// The table, e.g. `"table"`.
        what: &'static str,
        /// Position of the offending word in the table.
        index: usize,
        /// The offending word.
        value: u32,
        /// The invariant it breaks, e.g. `"the starts decrease"`.
        reason: &'static str,
    },
    /// An argument is invalid for a reason the other variants do not cover.
    Invalid {
        /// The argument.
        what: &'static str,
        /// Why it is invalid.
        reason: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::Empty { what } => write!(f, "{what} is empty"),
            Error::NonFinite { what, index, value } => {
                write!(f, "{what}[{index}] is not finite ({value})")
            }
            Error::Negative { what, index, value } => {
                write!(f, "{what}[{index}] is negative ({value})")
            }
            Error::ZeroTotal { what } => write!(f, "{what} are all zero"),
            Error::CapacityExceeded {
                what,
                needed,
                capacity,
            } => write!(
                f,
                "{what} holds {capacity} elements but {needed} are needed"
            ),
            Error::SizeMismatch {
                what,
                expected,
                actual,
            } => write!(f, "{what} has {actual} elements, expected {expected}"),
            Error::OutOfRange {
                what,
                index,
                value,
                min,
                max,
            } => write!(f, "{what}[{index}] = {value} is outside [{min}, {max}]"),
            Error::TooFewSamples {
                what,
                index,
                count,
                needed,
            } => write!(
                f,
                "{what}[{index}] holds {count} samples, at least {needed} are needed"
            ),
            Error::EnergyNotConserved {
                channel,
                diffuse,
                specular,
            } => write!(
                f,
                "diffuse + specular exceeds 1 in channel {channel} ({diffuse} + {specular} = {})",
                diffuse + specular
            ),
            Error::BadTable {
                what,
                index,
                value,
                reason,
            } => write!(f, "{what}[{index}] = {value:#010x}: {reason}"),
            Error::Invalid { what, reason } => write!(f, "{what}: {reason}"),
        }
    }
}

impl core::error::Error for Error {}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::string::ToString;

    #[test]
    fn messages_name_the_argument_index_and_value() {
        assert_eq!(
            Error::Negative {
                what: "weights",
                index: 3,
                value: -1.5
            }
            .to_string(),
            "weights[3] is negative (-1.5)"
        );
        assert_eq!(
            Error::CapacityExceeded {
                what: "cdf buffer",
                needed: 10,
                capacity: 4
            }
            .to_string(),
            "cdf buffer holds 4 elements but 10 are needed"
        );
        assert_eq!(
            Error::EnergyNotConserved {
                channel: 2,
                diffuse: 0.5,
                specular: 0.75
            }
            .to_string(),
            "diffuse + specular exceeds 1 in channel 2 (0.5 + 0.75 = 1.25)"
        );
    }
}
