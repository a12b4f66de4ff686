//! The wasm32 half of the golden-vector check.

#[link(wasm_import_module = "vzorek_golden")]
unsafe extern "C" {
    /// Receives one golden value: its name as UTF-8 at `name_ptr .. name_ptr + name_len`
    /// in this module's memory, and its bits.
    fn golden_value(name_ptr: *const u8, name_len: usize, bits: u32);
}

/// Recomputes every golden vector, in order, calling `golden_value` for each; returns the
/// count.
#[unsafe(no_mangle)]
pub extern "C" fn golden_run() -> u32 {
    let mut count = 0;
    vzorek_golden::for_each_value(|name, bits| {
        // SAFETY: the import only reads `name_len` bytes at `name_ptr`, which point into
        // a `&'static str` in this module's memory.
        unsafe { golden_value(name.as_ptr(), name.len(), bits) };
        count += 1;
    });
    count
}
