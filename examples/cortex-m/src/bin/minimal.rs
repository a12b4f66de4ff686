//! What vzorek costs in firmware: a `static` Discrete1D (heapless storage, no allocator)
//! chosen by Halton points, and a cosine-weighted direction per choice. Its `.text` size is
//! the figure the README reports; it prints the choices and exits through semihosting.
//!
//! ```sh
//! cd examples/cortex-m
//! cargo run --release --target thumbv6m-none-eabi --bin minimal
//! ```
#![no_std]
#![no_main]

use core::cell::RefCell;
use cortex_m::interrupt::{self, Mutex};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use glam::Vec2;
use panic_semihosting as _;
use vzorek::distribution::{Discrete1DOwned, storage_words};
use vzorek::qmc::halton_f32;
use vzorek::warp::{pdf_cosine_hemisphere, sample_cosine_hemisphere};

/// Bins the static distribution has room for.
const MAX_BINS: usize = 8;
/// The light powers to choose between (one is off and must never be chosen).
const LIGHT_POWER: [f32; 5] = [4.0, 0.0, 1.0, 2.5, 0.5];

static LIGHTS: Mutex<RefCell<Option<Discrete1DOwned<{ storage_words(MAX_BINS) }>>>> =
    Mutex::new(RefCell::new(None));

#[entry]
fn main() -> ! {
    let Ok(lights) = Discrete1DOwned::new_owned(&LIGHT_POWER) else {
        hprintln!("the light powers do not build a distribution");
        debug::exit(debug::EXIT_FAILURE);
        #[allow(clippy::empty_loop)]
        loop {}
    };
    interrupt::free(|cs| LIGHTS.borrow(cs).replace(Some(lights)));
    let mut chosen = [0u32; LIGHT_POWER.len()];
    for index in 0..64u64 {
        let u = halton_f32(0, index);
        let Some(light) =
            interrupt::free(|cs| LIGHTS.borrow(cs).borrow().as_ref().map(|d| d.sample(u)))
        else {
            continue;
        };
        chosen[light.index] += 1;
        let u2 = Vec2::new(halton_f32(1, index), light.reused);
        let w = sample_cosine_hemisphere(u2);
        if index < 4 {
            // Thousandths as integers: `{}` on an f32 would link core's float formatting,
            // ~15 KB that has nothing to do with vzorek.
            let milli = |x: f32| (x * 1000.0) as i32;
            hprintln!(
                "sample {}: light {} (pmf {}/1000), direction ({}, {}, {})/1000, pdf {}/1000",
                index,
                light.index,
                milli(light.pmf),
                milli(w.x),
                milli(w.y),
                milli(w.z),
                milli(pdf_cosine_hemisphere(w))
            );
        }
    }
    hprintln!("lights chosen out of 64: {:?}", chosen);
    let status = if chosen[1] == 0 {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    };
    debug::exit(status);
    #[allow(clippy::empty_loop)]
    loop {}
}
