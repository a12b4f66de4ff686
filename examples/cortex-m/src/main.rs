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
//! prints the first difference and exits non-zero. It then rebuilds the stored Discrete1D
//! in a `static` (heapless storage inside: no allocator is linked) and replays its stored
//! samples through it.
#![no_std]
#![no_main]

use core::cell::RefCell;
use cortex_m::interrupt::{self, Mutex};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use panic_semihosting as _;
use vzorek::distribution::{Discrete1DOwned, storage_words};

/// `tests/golden/vectors.txt` (the file the host and wasm32 checks read), compiled into
/// tables by `build.rs`.
mod stored {
    include!(concat!(env!("OUT_DIR"), "/stored_vectors.rs"));
}
/// The QEMU board this image is linked for (set by `build.rs`).
const MACHINE: &str = env!("VZOREK_QEMU_MACHINE");

/// Which part of the golden values this image checks: the Cortex-M0's flash holds one at a
/// time (`.ci/targets.sh` runs both on both boards).
#[cfg(not(feature = "microfacet-part"))]
const PART: vzorek_golden::Part = vzorek_golden::Part::Core;
#[cfg(feature = "microfacet-part")]
const PART: vzorek_golden::Part = vzorek_golden::Part::Microfacet;

/// Bins the static distribution has room for.
const MAX_BINS: usize = 16;

/// A distribution in a `static`, as firmware keeps one: its CDF lives in a
/// `heapless::Vec` inside the value, so nothing is allocated.
static DISTRIBUTION: Mutex<RefCell<Option<Discrete1DOwned<{ storage_words(MAX_BINS) }>>>> =
    Mutex::new(RefCell::new(None));

/// The stored bits of every value named `name`, in order.
fn stored_family(name: &'static str) -> impl Iterator<Item = u32> {
    (stored::NAME_INDEX.iter().zip(&stored::BITS))
        .filter(move |&(&index, _)| stored::NAMES[usize::from(index)] == name)
        .map(|(_, &bits)| bits)
}

/// Builds the golden Discrete1D (from the stored `inputs.weights_1d`) into [`DISTRIBUTION`],
/// samples it at the stored `inputs.unit_f32` and compares index and reused fraction with
/// the stored ones. Returns how many samples matched.
fn replay_static_discrete1d() -> Result<usize, &'static str> {
    let mut weights = heapless::Vec::<f32, MAX_BINS>::new();
    for bits in stored_family("inputs.weights_1d") {
        weights
            .push(f32::from_bits(bits))
            .map_err(|_| "more stored weights than MAX_BINS")?;
    }
    let built =
        Discrete1DOwned::new_owned(&weights).map_err(|_| "the stored weights do not build")?;
    interrupt::free(|cs| DISTRIBUTION.borrow(cs).replace(Some(built)));
    let expected =
        stored_family("discrete1d.sample.index").zip(stored_family("discrete1d.sample.reused"));
    let mut matched = 0;
    for (u, (index, reused)) in stored_family("inputs.unit_f32").zip(expected) {
        let sample = interrupt::free(|cs| {
            let distribution = DISTRIBUTION.borrow(cs).borrow();
            distribution.as_ref().map(|d| d.sample(f32::from_bits(u)))
        });
        let sample = sample.ok_or("the static distribution is empty")?;
        if sample.index as u32 != index || sample.reused.to_bits() != reused {
            return Err("a sample of the static Discrete1D differs from the stored one");
        }
        matched += 1;
    }
    if matched == 0 {
        Err("no stored Discrete1D samples")
    } else {
        Ok(matched)
    }
}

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
    let status = match vzorek_golden::check_values_of(PART, values) {
        Ok(count) => {
            hprintln!("{}: all {} golden values match bit for bit", MACHINE, count);
            // The static Discrete1D replays the core part's stored weights.
            let replay = if PART == vzorek_golden::Part::Core {
                replay_static_discrete1d()
            } else {
                Ok(0)
            };
            match replay {
                Ok(matched) => {
                    hprintln!(
                        "{}: static heapless Discrete1D: {} samples match",
                        MACHINE,
                        matched
                    );
                    debug::EXIT_SUCCESS
                }
                Err(why) => {
                    hprintln!("{}: MISMATCH: {}", MACHINE, why);
                    debug::EXIT_FAILURE
                }
            }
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
