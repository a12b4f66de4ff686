//! 1. Picks the memory map of the QEMU board for the target being built and hands it to
//!    cortex-m-rt's `link.x` as `memory.x`.
//! 2. Compiles `tests/golden/vectors.txt` into compact tables (each distinct name once, a
//!    `u16` name index and the `u32` bits per value): the text is ~250 KB, more than the
//!    micro:bit's 256 KiB of flash can hold next to the code.

use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

fn main() {
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    write_memory_map(&out);
    write_stored_vectors(&out);
    println!("cargo:rerun-if-changed=build.rs");
}

fn write_memory_map(out: &std::path::Path) {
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
    fs::write(out.join("memory.x"), memory).expect("OUT_DIR is writable");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-env=VZOREK_QEMU_MACHINE={machine}");
}

fn write_stored_vectors(out: &std::path::Path) {
    let path = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"))
        .join("../../tests/golden/vectors.txt");
    println!("cargo:rerun-if-changed={}", path.display());
    let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut names: Vec<&str> = Vec::new();
    let (mut name_index, mut bits) = (String::new(), String::new());
    let (mut first_line, mut count) = (0, 0);
    // Feature `microfacet-part`: only the values from the first `microfacet.` name on (the
    // golden crate's `Part::Microfacet`); otherwise only those before it (`Part::Core`).
    let microfacet_part = env::var_os("CARGO_FEATURE_MICROFACET_PART").is_some();
    let mut in_microfacet = false;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            assert!(
                count == 0,
                "vectors.txt:{}: comments only before the values",
                i + 1
            );
            continue;
        }
        let parsed = line.split_once(' ').and_then(|(name, hex)| {
            let value = u32::from_str_radix(hex.strip_prefix("0x")?, 16).ok()?;
            Some((name, value))
        });
        let (name, value) = parsed.unwrap_or_else(|| panic!("vectors.txt:{}: `{line}`", i + 1));
        in_microfacet |= name.starts_with("microfacet.");
        if in_microfacet != microfacet_part {
            continue;
        }
        let index = names.iter().position(|&n| n == name).unwrap_or_else(|| {
            names.push(name);
            names.len() - 1
        });
        if count == 0 {
            first_line = i + 1;
        }
        write!(name_index, "{index},").unwrap();
        write!(bits, "{value:#x},").unwrap();
        count += 1;
    }
    assert!(
        names.len() <= usize::from(u16::MAX),
        "too many distinct names"
    );
    let name_list: String = names.iter().map(|n| format!("{n:?},")).collect();
    let source = format!(
        "/// Line of `vectors.txt` holding the first value (the values are contiguous).\n\
         pub const FIRST_LINE: usize = {first_line};\n\
         /// The distinct names, in order of first appearance.\n\
         pub static NAMES: [&str; {}] = [{name_list}];\n\
         /// Per value: its name's position in `NAMES`.\n\
         pub static NAME_INDEX: [u16; {count}] = [{name_index}];\n\
         /// Per value: its bits.\n\
         pub static BITS: [u32; {count}] = [{bits}];\n",
        names.len()
    );
    fs::write(out.join("stored_vectors.rs"), source).expect("OUT_DIR is writable");
}
