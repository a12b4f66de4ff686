//! The wasm module of the vzorek playground (`examples/web`): a `no_std` `cdylib` for
//! `wasm32-unknown-unknown` with a plain C ABI, no allocator and no imports. Every number the
//! page shows is computed here, by the library; JS only draws.
//!
//! Buffers are statics in linear memory (the memory never grows, so the page's typed-array
//! views stay valid); each `*_ptr` export returns the address of one.
//!
//! | module | exports |
//! |---|---|
//! | [`points`] | `vz_points`, `vz_discrepancy`, `vz_l2_discrepancy`, `vz_points_ptr` |
//! | [`warps`] | `vz_warp`, `vz_warp_cells`, `vz_warped_ptr`, `vz_cells_ptr` |
//! | [`image`] | `vz_image_pixels_ptr`, `vz_image_build`, `vz_image_sample`, `vz_image_pmf`, … |
//! | [`convergence`] | `vz_rmse`, `vz_error_image`, `vz_spectrum` |
//! | [`render`] | `vz_scene_ptr`, `vz_render_setup`, `vz_render_pass`, `vz_render_mean`, … |
//! | here | `vz_out_ptr`, `vz_chi2_survival` |
//!
//! Samplers by number: 0 Independent, 1 Stratified, 2 LatinHypercube, 3 Halton,
//! 4 Hammersley, 5 Sobol, 6 ZSobol, 7 Lattice (see [`samplers::AnySampler`]).
#![cfg_attr(all(target_arch = "wasm32", not(test)), no_std)]

pub mod convergence;
pub mod image;
pub mod points;
pub mod render;
pub mod samplers;
pub mod warps;

use core::cell::UnsafeCell;

/// Module-level state reachable from the exports.
///
/// `wasm32-unknown-unknown` without the `atomics` feature has one thread, and no export calls
/// back into JS, so no two accesses overlap. On the host (the reference example) the state is
/// only touched from one thread as well.
pub struct Global<T>(UnsafeCell<T>);

// SAFETY: see the type's docs.
unsafe impl<T> Sync for Global<T> {}

impl<T> Global<T> {
    /// Wraps `value`.
    pub const fn new(value: T) -> Self {
        Self(UnsafeCell::new(value))
    }

    /// Runs `f` with exclusive access to the state.
    pub fn with<R>(&self, f: impl FnOnce(&mut T) -> R) -> R {
        // SAFETY: single-threaded, and no `with` closure re-enters the same global.
        f(unsafe { &mut *self.0.get() })
    }

    /// The address of the state, for JS typed-array views.
    pub fn as_ptr(&self) -> *mut T {
        self.0.get()
    }
}

/// A small result buffer for calls that return more than one number.
pub static OUT: Global<[f64; 8]> = Global::new([0.0; 8]);

/// Address of the 8-`f64` result buffer.
#[unsafe(no_mangle)]
pub extern "C" fn vz_out_ptr() -> *const f64 {
    OUT.as_ptr().cast()
}

/// `P(χ²_k ≥ statistic)`, the library's [`vzorek::chi2::chi2_survival`].
#[unsafe(no_mangle)]
pub extern "C" fn vz_chi2_survival(statistic: f64, degrees_of_freedom: u32) -> f64 {
    vzorek::chi2::chi2_survival(statistic, degrees_of_freedom as usize)
}

/// wasm32 has no unwinding here (`panic = "abort"`); a panic traps. The exports clamp their
/// inputs, so this is only reachable through a bug.
#[cfg(all(target_arch = "wasm32", not(test)))]
#[panic_handler]
fn on_panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}
