// A light table built offline and checked in: the `Discrete1D` table of `LIGHT_POWER`
// (`Discrete1D::from_weights(&LIGHT_POWER)?.table()`), kept as a `static` so it lives in
// `.rodata` (flash) and the firmware links no table builder. `tests/distribution_table.rs`
// checks it is exactly the table the powers build, and prints the new words if not.
// Plain comments, not `//!`: the host test `include!`s this file.

/// The power of each of 16 lights (light 5 is switched off: it must never be chosen).
pub const LIGHT_POWER: [f32; 16] = [
    4.0, 0.5, 1.0, 2.5, 0.25, 0.0, 3.0, 1.5, 0.125, 6.0, 1.0, 0.75, 2.0, 0.5, 1e-6, 5.0,
];

/// The table of [`LIGHT_POWER`]: `storage_words(16) = 34` words, laid out as the
/// distribution module documents: 16 starts (0.32 fixed point), 16 guide entries, the last
/// positive bin and the search's first step.
#[rustfmt::skip]
pub static LIGHT_TABLE: [u32; 34] = [
    // starts
    0x0000_0000, 0x2468_acdb, 0x28f5_c276, 0x320f_edad,
    0x48d1_59b6, 0x4b17_e484, 0x4b17_e484, 0x6666_6629,
    0x740d_a6fb, 0x7530_ec62, 0xabcd_efab, 0xb4e8_1ae2,
    0xbbbb_bb4b, 0xcdf0_11b9, 0xd27d_2754, 0xd27d_27ed,
    // guide
    0, 0, 0, 2, 3, 6, 6, 7, 9, 9, 9, 10, 12, 13, 15, 15,
    // last positive bin, first search step
    15, 2,
];
