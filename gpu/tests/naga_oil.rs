//! The Bevy route: the modules composed by naga_oil (Bevy's shader composer) through their
//! `#define_import_path` / `#import` headers, with the tables' buffer in a module of the
//! user's at `vzorek::tables_binding`, then run through wgpu and compared with the crate.

use std::borrow::Cow;

use glam::UVec2;
use naga_oil::compose::{
    ComposableModuleDescriptor, Composer, NagaModuleDescriptor, ShaderLanguage,
};
use vzorek::distribution::Discrete1D;
use vzorek::rng::Pcg32;
use vzorek::sampler::{SampleKey, SamplePattern, Sobol, ZSobol};

/// The user's binding module, as gpu/README.md describes it.
const TABLES_BINDING: &str = "#define_import_path vzorek::tables_binding\n\
    @group(0) @binding(2) var<storage, read> vz_tables: array<u32>;\n";

/// A user shader importing items from both modules, naga_oil style.
const SHADER: &str = r#"
#import vzorek::{vz_sobol_2d_bits, vz_zsobol_4d_bits, vz_zsobol_default, vz_to_f32}
#import vzorek::tables::vz_discrete1d_sample_bits

@group(0) @binding(0) var<storage, read> input: array<u32>;
@group(0) @binding(1) var<storage, read_write> output: array<u32>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&input) / 4u) { return; }
    let seed = vec2<u32>(7u, 0u);
    let pixel = vec2<u32>(input[4u * i], input[4u * i + 1u]);
    let index = input[4u * i + 2u];
    let a = vz_sobol_2d_bits(seed, pixel, index, 3u);
    let b = vz_zsobol_4d_bits(vz_zsobol_default(seed, 16u), pixel, index, 0u);
    let s = vz_discrete1d_sample_bits(0u, max(input[4u * i + 3u] >> 28u, 1u), b.x);
    output[8u * i] = a.x;
    output[8u * i + 1u] = a.y;
    output[8u * i + 2u] = b.y;
    output[8u * i + 3u] = b.w;
    output[8u * i + 4u] = s.index;
    output[8u * i + 5u] = s.reused_bits;
    output[8u * i + 6u] = bitcast<u32>(s.pmf);
    output[8u * i + 7u] = bitcast<u32>(vz_to_f32(a.x));
}
"#;

#[test]
fn naga_oil_composes_the_modules_and_the_result_matches_the_crate() {
    let mut composer = Composer::default();
    for (path, source) in [
        ("vzorek.wgsl", vzorek_gpu::VZOREK_WGSL_MODULE),
        ("tables_binding.wgsl", TABLES_BINDING),
        ("vzorek_tables.wgsl", vzorek_gpu::VZOREK_TABLES_WGSL_MODULE),
    ] {
        let added = composer.add_composable_module(ComposableModuleDescriptor {
            source,
            file_path: path,
            language: ShaderLanguage::Wgsl,
            ..Default::default()
        });
        if let Err(e) = added {
            panic!("{path}: {}", e.emit_to_string(&composer));
        }
    }
    let module = composer
        .make_naga_module(NagaModuleDescriptor {
            source: SHADER,
            file_path: "user.wgsl",
            ..Default::default()
        })
        .unwrap_or_else(|e| panic!("user.wgsl: {}", e.emit_to_string(&composer)));

    // The case's fourth word picks the bin count n = max(word >> 28, 1) of a prefix of these
    // weights; one dispatch per n, with that table at base 0.
    let weights: Vec<f32> = (0..16)
        .map(|k| if k % 5 == 3 { 0.0 } else { 1.0 + k as f32 })
        .collect();
    let mut r = Pcg32::new(20, 26);
    let cases: Vec<[u32; 4]> = (0..4096)
        .map(|_| {
            [
                r.next_u32() % 640,
                r.next_u32() % 480,
                r.next_u32() % 64,
                r.next_u32(),
            ]
        })
        .collect();
    let n_of = |word: u32| (word >> 28).max(1);
    let sobol = *Sobol::new(16, 7).unwrap().pattern();
    let zsobol = *ZSobol::new(16, 7).unwrap().pattern();
    let gpu = vzorek_gpu::Gpu::new().unwrap_or_else(|e| panic!("{e}"));
    let mut compared = 0;
    for n in 1..=15u32 {
        let chosen: Vec<[u32; 4]> = cases.iter().copied().filter(|c| n_of(c[3]) == n).collect();
        if chosen.is_empty() {
            continue;
        }
        let d = Discrete1D::new_in(&weights[..n as usize], Vec::new()).unwrap();
        let cpu: Vec<u32> = chosen
            .iter()
            .flat_map(|c| {
                let pixel = UVec2::new(c[0], c[1]);
                let a = sobol.sample_2d_bits(SampleKey::new(pixel, c[2], 3));
                let b = zsobol.sample_4d_bits(SampleKey::new(pixel, c[2], 0));
                let (index, reused) = d.sample_index_and_reused_bits(b.x);
                let s = d.sample_bits(b.x);
                [
                    a.x,
                    a.y,
                    b.y,
                    b.w,
                    index as u32,
                    reused,
                    s.pmf.to_bits(),
                    vzorek::fixed::to_f32(a.x).to_bits(),
                ]
            })
            .collect();
        let tables = d.into_storage();
        let input: Vec<u32> = chosen.iter().flatten().copied().collect();
        let out = gpu.run_shader(
            wgpu::ShaderSource::Naga(Cow::Owned(module.clone())),
            chosen.len() as u32,
            &input,
            &tables,
            cpu.len(),
        );
        assert_eq!(out, cpu, "n = {n}");
        compared += cpu.len();
    }
    assert!(compared > 10_000, "{compared}");
}
