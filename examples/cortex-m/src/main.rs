//! vzorek's golden vectors on bare-metal Cortex-M under QEMU, reported through semihosting.
//!
//! ```sh
//! cd examples/cortex-m
//! cargo run --release --target thumbv7em-none-eabihf   # QEMU mps2-an386, Cortex-M4F
//! cargo run --release --target thumbv6m-none-eabi      # QEMU microbit, Cortex-M0 (no FPU)
//! ```
//!
//! The image recomputes every value of `vzorek_golden::for_each_value`, compares it with
//! `tests/golden/vectors.txt` (compiled in as tables), and exits QEMU with status 0 if all match, or
//! prints the first difference and exits non-zero. No allocator is linked.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use panic_semihosting as _;

/// `tests/golden/vectors.txt` (the file the host and wasm32 checks read), compiled into
/// tables by `build.rs`.
mod stored {
    include!(concat!(env!("OUT_DIR"), "/stored_vectors.rs"));
}
/// The QEMU board this image is linked for (set by `build.rs`).
const MACHINE: &str = env!("VZOREK_QEMU_MACHINE");

#[entry]
fn main() -> ! {
    let values = (stored::NAME_INDEX.iter().zip(&stored::BITS))
        .enumerate()
        .map(|(i, (&name, &bits))| {
            (
                stored::FIRST_LINE + i,
                stored::NAMES[usize::from(name)],
                bits,
            )
        });
    let status = match vzorek_golden::check_values(values) {
        Ok(count) => {
            hprintln!("{}: all {} golden values match bit for bit", MACHINE, count);
            debug::EXIT_SUCCESS
        }
        Err(error) => {
            hprintln!("{}: golden vectors MISMATCH: {}", MACHINE, error);
            debug::EXIT_FAILURE
        }
    };
    debug::exit(status);
    #[allow(clippy::empty_loop)]
    loop {}
}
