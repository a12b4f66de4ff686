//! Quasi-Monte Carlo: exact radical inverses, Halton and Hammersley points, scrambling.
//!
//! Everything here computes 0.32 fixed-point fractions (`u32`, see [`crate::fixed`]) exactly
//! in integers; the `_f32` functions are views through [`crate::fixed::to_f32`] and are
//! always `< 1`.
//!
//! | item | formula |
//! |---|---|
//! | [`radical_inverse`] | `⌊Φ_b(i)·2³²⌋`, `Φ_b(Σ a_j b^j) = Σ a_j b^(-j-1)` |
//! | [`inverse_radical_inverse`] | the `i < b^m` whose `Φ_b(i)` has given leading digits |
//! | [`permute`] | a hashed permutation of `0..len` (Kensler 2013) |
//! | [`radical_inverse_permuted`] | random digit permutations per base and position |
//! | [`radical_inverse_affine`] | one b-adic affine map of the leading digits (fast Halton scramble) |
//! | [`radical_inverse_owen`], [`owen_scramble_base2`], [`owen_scramble_reversed`] | Owen's nested uniform scramble |
//! | [`cranley_patterson`] | `(x + offset) mod 1` |
//! | [`van_der_corput`] | `Φ₂(i)` |
//! | [`halton`], [`halton_f32`] | `(Φ₂(i), Φ₃(i), Φ₅(i), …)` |
//! | [`hammersley_2d`], [`hammersley`] | `(i/N, Φ₂(i), Φ₃(i), …)` |
//!
//! ```
//! use vzorek::qmc::{radical_inverse, radical_inverse_f32};
//! assert_eq!(radical_inverse_f32(2, 1), 0.5);
//! assert_eq!(radical_inverse(3, 2), 0xAAAA_AAAA); // ⌊2/3 · 2³²⌋
//! ```

pub(crate) mod affine;
mod points;
mod primes;
mod radical_inverse;
mod scramble;

pub(crate) use scramble::{LAINE_KARRAS_MULTIPLIERS, mix32};

pub use affine::radical_inverse_affine;
pub use points::{
    halton, halton_base, halton_f32, halton_fixed, halton_point_fixed, hammersley, hammersley_2d,
    hammersley_first_fixed, van_der_corput, van_der_corput_f32,
};
pub use primes::{PRIME_COUNT, PRIMES};
pub use radical_inverse::{
    inverse_radical_inverse, radical_inverse, radical_inverse_base, radical_inverse_f32,
    radical_inverse_f64, radical_inverse_u64, resolvable_digits, reverse_digits,
};
pub use scramble::{
    cranley_patterson, owen_scramble_base2, owen_scramble_reversed, permute, radical_inverse_owen,
    radical_inverse_permuted,
};
