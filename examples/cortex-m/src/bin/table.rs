//! A light table in flash: the `Discrete1D` of 16 light powers, built offline and checked in
//! as a `static` (`src/light_table.rs`, so it sits in `.rodata`), loaded at start-up with the
//! validating `Discrete1D::from_table(&LIGHT_TABLE[..])` over the read-only `&'static [u32]`,
//! and sampled with Halton bits. No table builder is linked: compare its `.text` with
//! `minimal`'s, which builds its table at start-up. A copy of the table with one word
//! corrupted must be rejected. Prints the choices and exits through semihosting.
//!
//! ```sh
//! cd examples/cortex-m
//! cargo run --release --target thumbv6m-none-eabi --bin table
//! ```
#![no_std]
#![no_main]

#[path = "../light_table.rs"]
mod light_table;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use light_table::{LIGHT_POWER, LIGHT_TABLE};
use panic_semihosting as _;
use vzorek::distribution::Discrete1D;
use vzorek::qmc::radical_inverse;

/// Halton points (base 2) drawn.
const SAMPLES: u64 = 1024;

fn fail(message: &str) -> ! {
    hprintln!("{}", message);
    debug::exit(debug::EXIT_FAILURE);
    #[allow(clippy::empty_loop)]
    loop {}
}

#[entry]
fn main() -> ! {
    let table: &'static [u32] = &LIGHT_TABLE;
    let Ok(lights) = Discrete1D::from_table(table) else {
        fail("the table in flash does not validate");
    };
    // A corrupted copy (in RAM) is an error naming the word, never a table to sample.
    let mut corrupted = LIGHT_TABLE;
    corrupted[20] ^= 1 << 3;
    match Discrete1D::from_table(&corrupted[..]) {
        Err(vzorek::Error::BadTable { index: 20, .. }) => {}
        _ => fail("a corrupted guide word was not reported"),
    }
    let mut chosen = [0u32; LIGHT_POWER.len()];
    for index in 0..SAMPLES {
        let light = lights.sample_index_bits(radical_inverse(2, index));
        chosen[light] += 1;
    }
    hprintln!(
        "{} lights from a {}-word table in flash; chosen out of {}: {:?}",
        lights.len(),
        lights.table().len(),
        SAMPLES,
        chosen
    );
    // The radical inverse is stratified: each light is chosen within one of pmf · N times,
    // and the switched-off light 5 never.
    let ok = chosen.iter().enumerate().all(|(i, &count)| {
        let expected = lights.pmf_bits(i) * SAMPLES;
        let count = count as u64;
        (count << 32) + (1 << 32) > expected && expected + (1 << 32) > count << 32
    }) && chosen[5] == 0;
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    #[allow(clippy::empty_loop)]
    loop {}
}
