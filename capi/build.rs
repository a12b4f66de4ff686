//! Gives the shared library its ELF soname (`libvzorek_c.so`), so programs linked against
//! it by path (as CMake does) record the name, not the build directory.
fn main() {
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if os == "linux" {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libvzorek_c.so");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
