//! vzorek for the browser and Node: a `no_std` `cdylib` for `wasm32-unknown-unknown` with a
//! C ABI, no allocator and no imports.
//!
//! Build (in `examples/wasm`): `cargo build --release --target wasm32-unknown-unknown`.
//!
//! | export | what it does |
//! |---|---|
//! | `vzorek_out() -> *const f32` | the 4-float result buffer the calls below write into |
//! | `vzorek_halton(dimension, index) -> f32` | Halton coordinate, base `PRIMES[dimension]` (0 for dimension ≥ 64) |
//! | `vzorek_sample_cosine_hemisphere(u0, u1) -> f32` | direction into `out[0..3]`, returns its pdf (per sr) |
//! | `vzorek_discrete1d_weights() -> *mut f32` | room for `VZOREK_DISCRETE1D_MAX_BINS` weights |
//! | `vzorek_discrete1d_build(len) -> i32` | builds from the first `len` weights; 0, or an error code |
//! | `vzorek_discrete1d_sample(u) -> i32` | bin index (−1 before a successful build); `out[0]` = pmf, `out[1]` = reused `u` |
//! | `vzorek_discrete1d_pmf(index) -> f32` | probability of `index` (0 if out of range or not built) |
//!
//! With feature `envmap`: `vzorek_envmap_pixels`, `vzorek_envmap_build(width, height)`,
//! `vzorek_envmap_sample(u0, u1)`, `vzorek_envmap_pdf(x, y, z)` (see `envmap-example.mjs`).
//! With feature `golden`: `golden_run`, which recomputes every golden vector of
//! `vzorek-golden` and hands each one to the JS import
//! `vzorek_golden.golden_value(name_ptr, name_len, bits)` (see `check-golden.mjs`).
//!
//! Error codes: 1 empty, 2 non-finite value, 3 negative value, 4 all zero, 5 capacity
//! exceeded, 6 size mismatch, 7 other.
#![no_std]

mod api;
#[cfg(feature = "envmap")]
mod envmap;
#[cfg(feature = "golden")]
mod golden;

use core::cell::UnsafeCell;

/// Module-level state, reachable from the exports.
///
/// `wasm32-unknown-unknown` without the `atomics` target feature has one thread and no
/// re-entrancy from JS into a running export, so no two accesses overlap.
pub(crate) struct Global<T>(UnsafeCell<T>);

// SAFETY: see the type's docs; this module is never built with shared-memory threads.
unsafe impl<T> Sync for Global<T> {}

impl<T> Global<T> {
    pub(crate) const fn new(value: T) -> Self {
        Self(UnsafeCell::new(value))
    }

    /// Runs `f` with exclusive access to the state.
    pub(crate) fn with<R>(&self, f: impl FnOnce(&mut T) -> R) -> R {
        // SAFETY: single-threaded, and no export calls another while holding the borrow.
        f(unsafe { &mut *self.0.get() })
    }

    /// The address of the state, for JS to read or fill through a typed-array view.
    pub(crate) fn as_ptr(&self) -> *mut T {
        self.0.get()
    }
}

/// The numeric code of a construction error, for JS.
pub(crate) fn error_code(error: &vzorek::Error) -> i32 {
    match error {
        vzorek::Error::Empty { .. } => 1,
        vzorek::Error::NonFinite { .. } => 2,
        vzorek::Error::Negative { .. } => 3,
        vzorek::Error::ZeroTotal { .. } => 4,
        vzorek::Error::CapacityExceeded { .. } => 5,
        vzorek::Error::SizeMismatch { .. } => 6,
        _ => 7,
    }
}

/// wasm32 has no unwinding here (`panic = "abort"`); a panic traps. The library's sampling
/// calls never panic, so this is only reachable through a bug.
#[panic_handler]
fn on_panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}
