//! The GPU parity test: every family of `vzorek.wgsl` / `vzorek_tables.wgsl` dispatched as
//! compute shaders on the first Vulkan adapter (lavapipe in CI) and compared with the Rust
//! crate: integers bit for bit, floats within their stated tolerance (src/parity.rs).
//!
//! No adapter is a failure, not a skip: `gpu()` panics with what to install.

use std::sync::OnceLock;

use vzorek_gpu::parity::{self, Family};
use vzorek_gpu::{Gpu, points};

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let gpu = Gpu::new().unwrap_or_else(|e| {
            panic!("{e}\n(install a Vulkan driver: apt-get install mesa-vulkan-drivers libvulkan1)")
        });
        eprintln!("adapter: {}", gpu.adapter_name());
        gpu
    })
}

fn assert_matches(families: &[Family]) {
    for f in families {
        eprintln!(
            "{}: {} values, {} mismatches, largest float difference {:?} (tolerance {:?})",
            f.name, f.values, f.mismatches, f.max_error, f.tolerance
        );
        assert!(f.values > 0, "{}: nothing compared", f.name);
        assert_eq!(
            f.mismatches,
            0,
            "{}: {} of {} values differ; first: {}",
            f.name,
            f.mismatches,
            f.values,
            f.first_mismatch.as_deref().unwrap_or("")
        );
    }
}

#[test]
fn modules_validate_with_naga_and_have_no_entry_points() {
    let core = vzorek_gpu::validate_wgsl(&vzorek_gpu::VZOREK_WGSL).expect("vzorek.wgsl");
    assert!(core.entry_points.is_empty(), "vzorek.wgsl has entry points");
    assert!(
        core.global_variables.iter().next().is_none(),
        "vzorek.wgsl declares bindings"
    );
    // The tables module after the core and a declaration of `vz_tables`, as documented.
    let with_tables = format!(
        "@group(1) @binding(7) var<storage, read> vz_tables: array<u32>;\n{}\n{}",
        *vzorek_gpu::VZOREK_WGSL,
        *vzorek_gpu::VZOREK_TABLES_WGSL
    );
    let tables = vzorek_gpu::validate_wgsl(&with_tables).expect("vzorek_tables.wgsl");
    assert!(
        tables.entry_points.is_empty(),
        "vzorek_tables.wgsl has entry points"
    );
    // The naga_oil headers are there for Bevy.
    assert!(vzorek_gpu::VZOREK_WGSL_MODULE.starts_with("#define_import_path vzorek\n"));
    assert!(
        vzorek_gpu::VZOREK_TABLES_WGSL_MODULE.starts_with("#define_import_path vzorek::tables\n")
    );
    // The conformance names of DESIGN.md, with their signatures.
    for signature in [
        "fn vz_to_f32(x: u32) -> f32",
        "fn vz_radical_inverse(base: u32, index: u32) -> u32",
        "fn vz_owen_scramble_base2(x: u32, seed: u32) -> u32",
        "fn vz_sobol_2d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> vec2<u32>",
    ] {
        assert!(
            vzorek_gpu::VZOREK_WGSL_MODULE.contains(signature),
            "{signature}"
        );
    }
}

#[test]
fn a_broken_kernel_is_rejected_by_naga() {
    let source = vzorek_gpu::kernel_source(1, "output[i] = vz_no_such_function(1u);");
    assert!(vzorek_gpu::validate_wgsl(&source).is_err());
}

#[test]
fn fixed_point_is_bit_identical() {
    assert_matches(&parity::fixed_point(gpu()));
}

#[test]
fn u64_rounding_is_that_of_rust_casts() {
    assert_matches(&[parity::u64_rounding(gpu())]);
}

#[test]
fn radical_inverse_is_bit_identical() {
    assert_matches(&[parity::radical_inverse(gpu())]);
}

#[test]
fn owen_scrambles_are_bit_identical() {
    assert_matches(&parity::owen(gpu()));
}

#[test]
fn sobol_points_are_bit_identical() {
    assert_matches(&[parity::sobol_points(gpu())]);
}

#[test]
fn independent_sampler_is_bit_identical() {
    assert_matches(&[parity::independent(gpu())]);
}

#[test]
fn sobol_sampler_is_bit_identical() {
    assert_matches(&[parity::sobol(gpu())]);
}

#[test]
fn zsobol_sampler_is_bit_identical() {
    assert_matches(&[parity::zsobol(gpu())]);
}

#[test]
fn sampler_streams_are_bit_identical() {
    assert_matches(&[parity::streams(gpu())]);
}

#[test]
fn pcg32_is_bit_identical() {
    assert_matches(&[parity::pcg32(gpu())]);
}

#[test]
fn discrete1d_lookups_are_bit_identical() {
    assert_matches(&[parity::discrete1d(gpu())]);
}

#[test]
fn discrete2d_lookups_are_bit_identical() {
    assert_matches(&parity::discrete2d(gpu()));
}

#[test]
fn envmap_lookups_are_bit_identical_and_directions_within_tolerance() {
    assert_matches(&parity::envmap(gpu()));
}

#[test]
fn float_warps_are_within_tolerance() {
    assert_matches(&parity::warps(gpu()));
}

#[test]
fn ggx_visible_normals_are_within_tolerance() {
    assert_matches(&[parity::ggx(gpu())]);
}

#[test]
fn gpu_points_drawing_is_identical_to_the_cpu_one_and_to_the_committed_picture() {
    let gpu_image = points::gpu_image(gpu());
    let cpu_image = points::cpu_image();
    assert_eq!(gpu_image.len(), cpu_image.len());
    let differing = gpu_image
        .iter()
        .zip(&cpu_image)
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "{differing} pixels differ");
    // Each panel shows its points (not an empty drawing).
    let coloured = cpu_image
        .iter()
        .filter(|&&w| w != 0xff_20_20_20 && w != 0xff_60_60_60)
        .count();
    assert!(coloured > 12 * 64, "{coloured} coloured pixels");
    let (w, h, bytes) = points::side_by_side(&gpu_image, &cpu_image);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/gpu-points.png");
    let committed = points::read_png(&path)
        .expect("docs/gpu-points.png (cargo run --bin gpu-parity -- --write-png)");
    assert_eq!((committed.0, committed.1), (w, h));
    assert!(
        committed.2 == bytes,
        "docs/gpu-points.png is not this drawing; redraw it with cargo run --bin gpu-parity -- --write-png"
    );
}
