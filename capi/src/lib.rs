//! # vzorek-capi: the C ABI of vzorek
//!
//! Every function here is `extern "C"` with a `vzorek_` prefix; `cbindgen` turns this crate
//! into `capi/include/vzorek.h` (regenerate with `bash .ci/capi.sh --regenerate`, CI fails
//! when the committed header differs). The libraries are `libvzorek_c.a` and
//! `libvzorek_c.so`.
//!
//! ## Principles (the Rust API's, carried across the boundary)
//!
//! * **No allocation.** Every object is a plain struct the caller owns: a sampler, a Phong
//!   material, a frame by value; a distribution in caller storage whose size the header
//!   gives (`vzorek_discrete1d_storage_words`). Nothing in this crate allocates, and the C
//!   test runs under a `malloc` interposer that fails if the library calls it.
//! * **A layout of its own.** The C structs are words (`uint64_t opaque[N]`), not Rust's
//!   layout: each Rust object is written into them, and a compile-time assertion
//!   (`opaque.rs`) proves that it fits and is aligned. So the Rust side can change its
//!   fields without changing the ABI.
//! * **Total.** Constructors return `int` codes (`VZOREK_OK = 0`, one per `vzorek::Error`
//!   kind, plus null pointer and bad alignment); `vzorek_error_message` names them. Sampling
//!   calls accept every value; given a null or uninitialised object they return a documented
//!   neutral value (0, the zero vector) instead of crashing. Values of the `…_kind`,
//!   `…_selection` and `…_component` types are plain `uint32_t` in the ABI, so an unknown
//!   value is an error code, not undefined behaviour.
//! * **Same bits.** Each entry point calls the Rust function of the same name; the C test
//!   replays the golden vectors of `tests/golden/vectors.txt` through them.
//! * **No unwinding into C.** The entry points cannot panic (no indexing without a check, no
//!   `unwrap`); the shipped libraries are built with the `capi` profile (`panic = "abort"`),
//!   and even a `panic = "unwind"` build aborts at an `extern "C"` boundary (Rust ≥ 1.81).
//!
//! `unsafe` lives in this crate only (the library keeps `forbid(unsafe_code)`): every block
//! dereferences a pointer the C caller handed in, and says why that is sound in a `SAFETY:`
//! comment.
#![cfg_attr(target_os = "none", no_std)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]
// The C names are the ABI: `vzorek_sampler`, not `VzorekSampler`.
#![allow(non_camel_case_types)]

// In this order in the header.
pub mod brdf;
pub mod distribution;
pub mod error;
pub mod frame;
mod opaque;
pub mod qmc;
pub mod sampler;
pub mod types;
pub mod warp;
pub mod warp_family;

/// Bare-metal builds (`thumbv7em-none-eabihf` and friends) have no `std` to provide one. The
/// entry points never panic; if one did, the core stops here: a permanently undefined
/// instruction on Arm (a HardFault a debugger shows at once), a spin loop elsewhere.
#[cfg(target_os = "none")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        #[cfg(target_arch = "arm")]
        // SAFETY: `udf` takes no operands and touches no memory; it raises the
        // UsageFault/HardFault exception the firmware's handler deals with.
        unsafe {
            core::arch::asm!("udf #0xfe", options(nomem, nostack));
        }
        core::hint::spin_loop();
    }
}
