//! Picks the memory map of the QEMU board for the target being built and hands it to
//! cortex-m-rt's `link.x` as `memory.x`.

use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    let (machine, memory) = match target.as_str() {
        // QEMU `mps2-an386` (Cortex-M4 with FPU): 4 MiB of code memory at 0, 4 MiB of RAM.
        "thumbv7em-none-eabihf" => (
            "mps2-an386 (Cortex-M4F)",
            "MEMORY\n{\n  FLASH : ORIGIN = 0x00000000, LENGTH = 4M\n  RAM : ORIGIN = 0x20000000, LENGTH = 4M\n}\n",
        ),
        // QEMU `microbit` (nRF51822, Cortex-M0, no FPU): 256 KiB flash, 16 KiB RAM.
        "thumbv6m-none-eabi" => (
            "microbit (Cortex-M0)",
            "MEMORY\n{\n  FLASH : ORIGIN = 0x00000000, LENGTH = 256K\n  RAM : ORIGIN = 0x20000000, LENGTH = 16K\n}\n",
        ),
        other => panic!(
            "vzorek-cortex-m builds for thumbv7em-none-eabihf or thumbv6m-none-eabi, not `{other}`"
        ),
    };
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::write(out.join("memory.x"), memory).expect("OUT_DIR is writable");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-env=VZOREK_QEMU_MACHINE={machine}");
    println!("cargo:rerun-if-changed=build.rs");
}
