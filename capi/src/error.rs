//! Status codes: `VZOREK_OK`, one code per `vzorek::Error` kind, and the C-only failures
//! (null pointer, misaligned pointer, unknown kind), with their messages; the detail of a
//! bad table.

use core::ffi::{c_char, c_int};
use vzorek::Error;

/// Success.
pub const VZOREK_OK: c_int = 0;
/// A required pointer argument is `NULL`.
pub const VZOREK_ERROR_NULL_POINTER: c_int = 1;
/// An input array has no elements (`bins`, `columns` or `rows` is 0).
pub const VZOREK_ERROR_EMPTY: c_int = 2;
/// An input value is NaN or ±infinity.
pub const VZOREK_ERROR_NON_FINITE: c_int = 3;
/// An input value is negative where only non-negative ones make sense (a weight).
pub const VZOREK_ERROR_NEGATIVE: c_int = 4;
/// Every weight is zero: there is nothing to sample.
pub const VZOREK_ERROR_ZERO_TOTAL: c_int = 5;
/// The caller's storage is too small (see the `…_storage_words` functions), or an array is
/// larger than the address space.
pub const VZOREK_ERROR_CAPACITY_EXCEEDED: c_int = 6;
/// Two sizes that must agree do not.
pub const VZOREK_ERROR_SIZE_MISMATCH: c_int = 7;
/// A value lies outside its allowed range (a reflectance outside [0, 1], an exponent ≤ 0).
pub const VZOREK_ERROR_OUT_OF_RANGE: c_int = 8;
/// `diffuse + specular > 1` in a colour channel: the material would create energy.
pub const VZOREK_ERROR_ENERGY_NOT_CONSERVED: c_int = 9;
/// An argument is invalid for another reason (`samples_per_pixel == 0`, an unknown sampler
/// kind, selection, scramble or component value).
pub const VZOREK_ERROR_INVALID: c_int = 10;
/// A pointer is not aligned for its element type.
pub const VZOREK_ERROR_MISALIGNED: c_int = 11;
/// A `vzorek::Error` kind newer than this header (never returned by this version).
pub const VZOREK_ERROR_OTHER: c_int = 12;
/// A word of a table given to a `…_from_table` function breaks an invariant of the tables
/// the `…_init` functions write: the table is corrupted, or was written for another shape or
/// distribution. The function's `vzorek_table_error` names the word, its value and the
/// invariant.
pub const VZOREK_ERROR_BAD_TABLE: c_int = 13;

/// Bytes of `vzorek_table_error::reason`, its terminating NUL included.
pub const VZOREK_TABLE_ERROR_REASON_BYTES: usize = 96;

/// Where a table given to a `…_from_table` function is broken, written by the function when
/// it returns `VZOREK_ERROR_BAD_TABLE` (`vzorek::Error::BadTable`): the first word that
/// breaks an invariant, its value and the invariant. All zeros (`reason` empty) after any
/// other status.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct vzorek_table_error {
    /// Position of the offending word in the table: `table[index]`.
    pub index: usize,
    /// The offending word, `table[index]`.
    pub value: u32,
    /// The invariant it breaks (e.g. "the starts decrease"): English, UTF-8, NUL-terminated,
    /// cut at a character boundary if it were longer than the array.
    pub reason: [c_char; VZOREK_TABLE_ERROR_REASON_BYTES],
}

impl vzorek_table_error {
    /// No bad word: the detail of every status but `VZOREK_ERROR_BAD_TABLE`.
    pub(crate) const NONE: vzorek_table_error = vzorek_table_error {
        index: 0,
        value: 0,
        reason: [0; VZOREK_TABLE_ERROR_REASON_BYTES],
    };

    /// The detail of `error`: its word, value and reason for a `BadTable`, else [`Self::NONE`].
    pub(crate) fn of(error: &Error) -> vzorek_table_error {
        let mut detail = Self::NONE;
        if let Error::BadTable {
            index,
            value,
            reason,
            ..
        } = *error
        {
            detail.index = index;
            detail.value = value;
            // The longest prefix that leaves room for the NUL and ends on a character.
            let mut len = reason.len().min(VZOREK_TABLE_ERROR_REASON_BYTES - 1);
            while !reason.is_char_boundary(len) {
                len -= 1;
            }
            for (to, &from) in detail.reason.iter_mut().zip(&reason.as_bytes()[..len]) {
                *to = from as c_char;
            }
        }
        detail
    }
}

/// The code of a `vzorek::Error`.
pub(crate) fn code(error: &Error) -> c_int {
    match error {
        Error::Empty { .. } => VZOREK_ERROR_EMPTY,
        Error::NonFinite { .. } => VZOREK_ERROR_NON_FINITE,
        Error::Negative { .. } => VZOREK_ERROR_NEGATIVE,
        Error::ZeroTotal { .. } => VZOREK_ERROR_ZERO_TOTAL,
        Error::CapacityExceeded { .. } => VZOREK_ERROR_CAPACITY_EXCEEDED,
        Error::SizeMismatch { .. } => VZOREK_ERROR_SIZE_MISMATCH,
        Error::OutOfRange { .. } => VZOREK_ERROR_OUT_OF_RANGE,
        Error::EnergyNotConserved { .. } => VZOREK_ERROR_ENERGY_NOT_CONSERVED,
        Error::Invalid { .. } => VZOREK_ERROR_INVALID,
        Error::BadTable { .. } => VZOREK_ERROR_BAD_TABLE,
        _ => VZOREK_ERROR_OTHER,
    }
}

/// A static, NUL-terminated English description of a status code (`"ok"` for `VZOREK_OK`,
/// `"unknown status code"` for a value that is none of them). Never `NULL`; the string must
/// not be freed.
#[no_mangle]
pub extern "C" fn vzorek_error_message(code: c_int) -> *const c_char {
    let message: &'static [u8] = match code {
        VZOREK_OK => b"ok\0",
        VZOREK_ERROR_NULL_POINTER => b"a required pointer argument is NULL\0",
        VZOREK_ERROR_EMPTY => b"an input has no elements\0",
        VZOREK_ERROR_NON_FINITE => b"an input value is NaN or infinite\0",
        VZOREK_ERROR_NEGATIVE => b"an input value is negative\0",
        VZOREK_ERROR_ZERO_TOTAL => b"every weight is zero\0",
        VZOREK_ERROR_CAPACITY_EXCEEDED => b"the storage is too small for the input\0",
        VZOREK_ERROR_SIZE_MISMATCH => b"two sizes that must agree differ\0",
        VZOREK_ERROR_OUT_OF_RANGE => b"a value is outside its allowed range\0",
        VZOREK_ERROR_ENERGY_NOT_CONSERVED => {
            b"diffuse + specular exceeds 1 in a channel (the material creates energy)\0"
        }
        VZOREK_ERROR_INVALID => b"an argument is invalid\0",
        VZOREK_ERROR_MISALIGNED => b"a pointer is not aligned for its type\0",
        VZOREK_ERROR_OTHER => b"an error this version of the header does not name\0",
        VZOREK_ERROR_BAD_TABLE => {
            b"a word of the table breaks its invariants (corrupted, or written for another shape)\0"
        }
        _ => b"unknown status code\0",
    };
    // Every arm is a NUL-terminated byte string.
    message.as_ptr().cast()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_reason_is_cut_at_a_character_and_terminated() {
        // 32 three-byte characters and "ab" (98 bytes): 95 fit, and the character boundary
        // at or below 95 is 93.
        let reason: &'static str = "−−−−−−−−−−−−−−−−−−−−−−−−−−−−−−−−ab";
        let e = Error::BadTable {
            what: "table",
            index: 7,
            value: 9,
            reason,
        };
        assert_eq!(code(&e), VZOREK_ERROR_BAD_TABLE);
        let detail = vzorek_table_error::of(&e);
        assert_eq!((detail.index, detail.value), (7, 9));
        // SAFETY: `of` NUL-terminates within the array.
        let kept = unsafe { core::ffi::CStr::from_ptr(detail.reason.as_ptr()) };
        assert_eq!(kept.to_bytes(), &reason.as_bytes()[..93]);
        assert!(kept.to_str().is_ok());
        let other = Error::Empty { what: "table" };
        assert_eq!(vzorek_table_error::of(&other), vzorek_table_error::NONE);
    }
}
