//! The fixed inputs every golden computation draws from.

use glam::Vec2;
use vzorek::rng::Pcg32;

/// 0.32 fixed-point sample inputs: the edges (0, the smallest codes, the f32-view boundary
/// 0xFF/0x100, one half, the top codes) and a few interior values.
pub const UNIT_BITS: [u32; 16] = [
    0x0000_0000,
    0x0000_0001,
    0x0000_00FF,
    0x0000_0100,
    0x0123_4567,
    0x2000_0000,
    0x5555_5555,
    0x7FFF_FFFF,
    0x8000_0000,
    0x9E37_79B9,
    0xAAAA_AAAA,
    0xC000_0001,
    0xDEAD_BEEF,
    0xFFFF_FEFF,
    0xFFFF_FF00,
    0xFFFF_FFFF,
];

/// `f32` sample inputs: in-range values and every kind of out-of-range value a caller can
/// pass (NaN, ±inf, ±0, subnormals, 1 − ε, 1, > 1, negatives), which routines must clamp.
pub const UNIT_F32: [f32; 20] = [
    0.0,
    -0.0,
    f32::from_bits(1), // smallest subnormal
    f32::MIN_POSITIVE,
    1.0e-7,
    0.1,
    0.25,
    1.0 / 3.0,
    0.5,
    0.618_034,
    0.75,
    0.9,
    0.999_999,
    vzorek::ONE_MINUS_EPSILON,
    1.0,
    1.5,
    -0.25,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
];

/// How many pseudo-random pairs [`unit_pairs`] adds after the edge pairs.
const RANDOM_PAIRS: usize = 24;

/// 2D sample inputs: edge pairs (corners, centre, NaN and out-of-range coordinates) and
/// then `RANDOM_PAIRS` pairs from `Pcg32::new(2026, 9)`. The same sequence on every call.
pub fn unit_pairs() -> impl Iterator<Item = Vec2> {
    const EDGES: [(f32, f32); 12] = [
        (0.0, 0.0),
        (0.0, 0.5),
        (0.5, 0.0),
        (0.5, 0.5),
        (0.25, 0.75),
        (vzorek::ONE_MINUS_EPSILON, vzorek::ONE_MINUS_EPSILON),
        (1.0, 1.0),
        (0.999_999, 1.0e-7),
        (f32::NAN, 0.3),
        (0.3, f32::NAN),
        (-1.0, 2.0),
        (f32::INFINITY, f32::NEG_INFINITY),
    ];
    let mut rng = Pcg32::new(2026, 9);
    let random = (0..RANDOM_PAIRS).map(move |_| {
        let x = rng.next_f32();
        Vec2::new(x, rng.next_f32())
    });
    EDGES.iter().map(|&(x, y)| Vec2::new(x, y)).chain(random)
}
