//! vzorek for the browser and Node: a `no_std` `cdylib` for `wasm32-unknown-unknown` with a
//! C ABI, no allocator and no imports.
//!
//! Build: `cargo build --release --target wasm32-unknown-unknown` (in `examples/wasm`).
//! With feature `golden`, the module also exports `golden_run`, which recomputes every
//! golden vector of `vzorek-golden` and hands each one to the JS import
//! `vzorek_golden.golden_value(name_ptr, name_len, bits)`; `check-golden.mjs` compares them
//! with `tests/golden/vectors.txt`.
#![no_std]

#[cfg(feature = "golden")]
mod golden;

/// wasm32 has no unwinding here (`panic = "abort"`); a panic traps. The library's sampling
/// calls never panic, so this is only reachable through a bug.
#[panic_handler]
fn on_panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}
