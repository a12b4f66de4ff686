//! The parity checks: every family of `vzorek.wgsl` run on the GPU over golden-vector-style
//! inputs (edge values, then a fixed-seed PCG32 stream), compared with the Rust crate.
//!
//! Integer families must match bit for bit. Float warps must stay within the tolerance
//! stated for each ([`WARP_TOLERANCE`], [`ggx_tolerance`], [`envmap_tolerance`]), derived from
//! WGSL's accuracy rules (gpu/README.md).

use glam::{UVec2, Vec2, Vec3};
use vzorek::distribution::{Discrete1D, Discrete2D, EnvMap};
use vzorek::rng::Pcg32;
use vzorek::sampler::{
    Independent, SampleKey, SamplePattern, Sobol, ZSobolPattern, sobol_2d, sobol_4d,
};

use crate::Gpu;

/// One family's result.
#[derive(Debug, Clone)]
pub struct Family {
    /// What was compared.
    pub name: String,
    /// Output words (integers) or vector components (floats) compared.
    pub values: usize,
    /// Integer words that differ, or float components outside the tolerance.
    pub mismatches: usize,
    /// The first mismatch, described.
    pub first_mismatch: Option<String>,
    /// Floats: the largest |GPU − CPU| over all components.
    pub max_error: Option<f64>,
    /// Floats: the tolerance stated for the family.
    pub tolerance: Option<String>,
    /// Floats: the largest |GPU − CPU| divided by that component's tolerance, and where.
    pub worst: Option<(f64, String)>,
    /// Floats: where the largest |GPU − CPU| is, and that component's tolerance.
    pub largest: Option<String>,
}

impl Family {
    fn exact(name: &str, gpu: &[u32], cpu: &[u32], describe: impl Fn(usize) -> String) -> Family {
        assert_eq!(gpu.len(), cpu.len(), "{name}: output sizes");
        let mut mismatches = 0;
        let mut first = None;
        for (k, (g, c)) in gpu.iter().zip(cpu).enumerate() {
            if g != c {
                mismatches += 1;
                if first.is_none() {
                    first = Some(format!("{}: GPU {g:#010x}, CPU {c:#010x}", describe(k)));
                }
            }
        }
        Family {
            name: name.to_string(),
            values: cpu.len(),
            mismatches,
            first_mismatch: first,
            max_error: None,
            tolerance: None,
            worst: None,
            largest: None,
        }
    }
}

/// The PCG32 stream the inputs are drawn from (seed 2026, stream 20).
fn rng() -> Pcg32 {
    Pcg32::new(2026, 20)
}

/// Edge values of a `u32` input, then `random` draws.
fn u32_inputs(random: usize) -> Vec<u32> {
    let mut values = vec![
        0,
        1,
        2,
        3,
        0xff,
        0x100,
        0xffff,
        0x1_0000,
        0x7fff_ffff,
        0x8000_0000,
        0x8000_0001,
        0xffff_ff00,
        0xffff_ff7f,
        0xffff_ff80,
        0xffff_fffe,
        u32::MAX,
    ];
    let mut r = rng();
    values.extend((0..random).map(|_| r.next_u32()));
    values
}

/// `vz_to_f32` and `vz_from_f32` against `fixed::to_f32` / `fixed::from_f32`.
pub fn fixed_point(gpu: &Gpu) -> Vec<Family> {
    let xs = u32_inputs(1 << 16);
    let n = xs.len() as u32;
    let out = gpu.run(
        "output[i] = bitcast<u32>(vz_to_f32(input[i]));",
        n,
        &xs,
        &[],
        xs.len(),
    );
    let cpu: Vec<u32> = xs
        .iter()
        .map(|&x| vzorek::fixed::to_f32(x).to_bits())
        .collect();
    let to = Family::exact("vz_to_f32", &out, &cpu, |k| format!("x = {:#x}", xs[k]));
    // from_f32 over finite floats (WGSL implementations may assume no NaN or infinity).
    let mut floats: Vec<f32> = vec![
        0.0,
        -0.0,
        0.5,
        1.0,
        2.0,
        -1.0,
        vzorek::ONE_MINUS_EPSILON,
        f32::MIN_POSITIVE,
        f32::MAX,
        -f32::MAX,
        1.0e-30,
    ];
    let mut r = rng();
    floats.extend((0..1 << 16).map(|_| r.next_f32() * 1.25 - 0.125));
    let bits: Vec<u32> = floats.iter().map(|f| f.to_bits()).collect();
    let out = gpu.run(
        "output[i] = vz_from_f32(bitcast<f32>(input[i]));",
        bits.len() as u32,
        &bits,
        &[],
        bits.len(),
    );
    let cpu: Vec<u32> = floats.iter().map(|&f| vzorek::fixed::from_f32(f)).collect();
    let from = Family::exact("vz_from_f32", &out, &cpu, |k| {
        format!("u = {:e}", floats[k])
    });
    vec![to, from]
}

/// `vz_u64_to_f32` and `vz_u64_round(x, 53)` against Rust's `x as f32` and `x as f64`
/// (round to nearest, ties to even), at the rounding boundaries and at random.
pub fn u64_rounding(gpu: &Gpu) -> Family {
    let mut xs: Vec<u64> = vec![0, 1, u64::MAX, u64::MAX - 1, 1 << 63];
    for bits in [24u32, 25, 32, 53, 54, 63] {
        let p = 1u64 << bits;
        xs.extend([p - 1, p, p + 1, p + 2, p + 3, p - 2]);
        // Ties just above the significand: ...1 | 1000 and ...0 | 1000.
        if bits > 24 {
            let half = 1u64 << (bits - 24);
            xs.extend([p + half, p + 3 * half, p + half + 1, p + 3 * half - 1]);
        }
    }
    let mut r = rng();
    xs.extend((0..1 << 14).map(|_| r.next_u64() >> (r.next_u32() % 64)));
    let input: Vec<u32> = xs
        .iter()
        .flat_map(|&x| [x as u32, (x >> 32) as u32])
        .collect();
    let body = "let x = vec2<u32>(input[2u * i], input[2u * i + 1u]);\n\
        output[4u * i] = bitcast<u32>(vz_u64_to_f32(x));\n\
        let d = vz_u64_round(x, 53u);\n\
        output[4u * i + 1u] = d.x; output[4u * i + 2u] = d.y; output[4u * i + 3u] = d.z;";
    let out = gpu.run(body, xs.len() as u32, &input, &[], 4 * xs.len());
    let cpu: Vec<u32> = xs
        .iter()
        .flat_map(|&x| {
            // x as f64 = m · 2^e with m < 2^53, e = max(0, bit length − 53) (after a carry, +1).
            let d = x as f64;
            let (m, e) = if d == 0.0 {
                (0u64, 0u32)
            } else {
                let bits = d.to_bits();
                let exponent = ((bits >> 52) & 0x7ff) as i32 - 1075;
                let mantissa = (bits & ((1 << 52) - 1)) | 1 << 52;
                // Normalise to the smallest e ≥ 0 that keeps m an integer below 2^53.
                if exponent >= 0 {
                    (mantissa, exponent as u32)
                } else {
                    (mantissa >> (-exponent), 0)
                }
            };
            [(x as f32).to_bits(), m as u32, (m >> 32) as u32, e]
        })
        .collect();
    Family::exact(
        "u64 rounding (vz_u64_to_f32, vz_u64_round to 53 bits)",
        &out,
        &cpu,
        |k| format!("x = {:#x} word {}", xs[k / 4], k % 4),
    )
}

/// `vz_radical_inverse` against `qmc::radical_inverse` for bases 0 … 1100 (primes and not),
/// large bases up to `u32::MAX`, and indices at digit boundaries and at random.
pub fn radical_inverse(gpu: &Gpu) -> Family {
    let mut r = rng();
    let mut pairs: Vec<(u32, u32)> = Vec::new();
    let mut bases: Vec<u32> = (0..1100).collect();
    bases.extend([
        7919,
        8161,
        46_340,
        46_341,
        65_521,
        65_536,
        1 << 20,
        0x7fff_ffff,
        0x8000_0000,
        u32::MAX - 1,
        u32::MAX,
    ]);
    for &base in &bases {
        let mut indices = vec![0u32, 1, 2, u32::MAX, u32::MAX - 1];
        if base >= 2 {
            // b^k − 1, b^k, b^k + 1 for every power below 2^32.
            let mut power = base as u64;
            while power <= u32::MAX as u64 {
                for d in [-1i64, 0, 1] {
                    let v = power as i64 + d;
                    if (0..=u32::MAX as i64).contains(&v) {
                        indices.push(v as u32);
                    }
                }
                power *= base as u64;
            }
        }
        indices.extend((0..24).map(|_| r.next_u32()));
        indices.extend((0..8).map(|_| r.next_u32() & 0xffff));
        pairs.extend(indices.into_iter().map(|i| (base, i)));
    }
    let input: Vec<u32> = pairs.iter().flat_map(|&(b, i)| [b, i]).collect();
    let out = gpu.run(
        "output[i] = vz_radical_inverse(input[2u * i], input[2u * i + 1u]);",
        pairs.len() as u32,
        &input,
        &[],
        pairs.len(),
    );
    let cpu: Vec<u32> = pairs
        .iter()
        .map(|&(b, i)| vzorek::qmc::radical_inverse(b, i as u64))
        .collect();
    Family::exact("vz_radical_inverse", &out, &cpu, |k| {
        format!("base {} index {}", pairs[k].0, pairs[k].1)
    })
}

/// `vz_owen_scramble_base2` and `vz_owen_scramble_reversed` against the crate.
pub fn owen(gpu: &Gpu) -> Vec<Family> {
    let xs = u32_inputs(1 << 15);
    let seeds = u32_inputs(xs.len() - 16);
    let mut seeds = seeds;
    seeds.rotate_left(7);
    let input: Vec<u32> = xs.iter().zip(&seeds).flat_map(|(&x, &s)| [x, s]).collect();
    let n = xs.len();
    let out = gpu.run(
        "output[2u * i] = vz_owen_scramble_base2(input[2u * i], input[2u * i + 1u]);\n\
         output[2u * i + 1u] = vz_owen_scramble_reversed(input[2u * i], input[2u * i + 1u]);",
        n as u32,
        &input,
        &[],
        2 * n,
    );
    let mut base2 = (Vec::new(), Vec::new());
    let mut reversed = (Vec::new(), Vec::new());
    for k in 0..n {
        base2.0.push(out[2 * k]);
        reversed.0.push(out[2 * k + 1]);
        base2
            .1
            .push(vzorek::qmc::owen_scramble_base2(xs[k], seeds[k]));
        reversed
            .1
            .push(vzorek::qmc::owen_scramble_reversed(xs[k], seeds[k]));
    }
    let describe = |k: usize| format!("x {:#x} seed {:#x}", xs[k], seeds[k]);
    vec![
        Family::exact("vz_owen_scramble_base2", &base2.0, &base2.1, describe),
        Family::exact(
            "vz_owen_scramble_reversed",
            &reversed.0,
            &reversed.1,
            describe,
        ),
    ]
}

/// Unscrambled Sobol points, dimensions 0–3.
pub fn sobol_points(gpu: &Gpu) -> Family {
    let mut indices: Vec<u32> = (0..1 << 14).collect();
    indices.extend(u32_inputs(1 << 14));
    let n = indices.len();
    let out = gpu.run(
        "let p = vz_sobol_4d(input[i]);\nlet q = vz_sobol_2d(input[i]);\n\
         output[6u * i] = p.x; output[6u * i + 1u] = p.y; output[6u * i + 2u] = p.z;\n\
         output[6u * i + 3u] = p.w; output[6u * i + 4u] = q.x; output[6u * i + 5u] = q.y;",
        n as u32,
        &indices,
        &[],
        6 * n,
    );
    let cpu: Vec<u32> = indices
        .iter()
        .flat_map(|&i| {
            let p = sobol_4d(i);
            let q = sobol_2d(i);
            [p.x, p.y, p.z, p.w, q.x, q.y]
        })
        .collect();
    Family::exact("vz_sobol_2d / vz_sobol_4d", &out, &cpu, |k| {
        format!("index {} word {}", indices[k / 6], k % 6)
    })
}

/// The seeds the samplers are checked with.
const SEEDS: [u64; 5] = [0, 1, 7, 0x1234_5678_9abc_def0, u64::MAX];

/// The (pixel, index, dimension) keys the samplers are checked at.
fn sample_keys() -> Vec<SampleKey> {
    let mut keys = Vec::new();
    let pixels = [
        UVec2::new(0, 0),
        UVec2::new(1, 0),
        UVec2::new(0, 1),
        UVec2::new(3, 5),
        UVec2::new(255, 255),
        UVec2::new(256, 17),
        UVec2::new(1919, 1079),
        UVec2::new(65_535, 65_536),
        UVec2::new(u32::MAX, u32::MAX),
    ];
    for &pixel in &pixels {
        for index in [0u32, 1, 2, 3, 15, 16, 1000, u32::MAX] {
            for dimension in [0u32, 1, 2, 5, 64, u32::MAX - 1] {
                keys.push(SampleKey::new(pixel, index, dimension));
            }
        }
    }
    let mut r = rng();
    for _ in 0..4096 {
        let pixel = UVec2::new(r.next_u32() % 4096, r.next_u32() % 4096);
        keys.push(SampleKey::new(pixel, r.next_u32() % 256, r.next_u32() % 32));
    }
    keys
}

/// Inputs `[seed lo, seed hi, pixel x, pixel y, index, dimension, extra...]` per case.
fn sampler_input(seed: u64, keys: &[SampleKey], extra: &[u32]) -> Vec<u32> {
    keys.iter()
        .flat_map(|k| {
            let mut words = vec![
                seed as u32,
                (seed >> 32) as u32,
                k.pixel.x,
                k.pixel.y,
                k.index,
                k.dimension,
            ];
            words.extend_from_slice(extra);
            words
        })
        .collect()
}

/// A sampler family: 1D, 2D and 4D values per key, 7 output words per case.
fn sampler_family<P: SamplePattern>(
    gpu: &Gpu,
    name: &str,
    patterns: &[(P, u64, Vec<u32>, String)],
    setup: &str,
    call: &str,
    arg: &str,
) -> Family {
    let keys = sample_keys();
    let stride = 6 + patterns[0].2.len();
    let mut input = Vec::new();
    let mut cpu = Vec::new();
    let mut labels = Vec::new();
    for (pattern, seed, extra, label) in patterns {
        input.extend(sampler_input(*seed, &keys, extra));
        for k in &keys {
            let a = pattern.sample_1d_bits(*k);
            let b = pattern.sample_2d_bits(*k);
            let c = pattern.sample_4d_bits(*k);
            cpu.extend([a, b.x, b.y, c.x, c.y, c.z, c.w]);
            labels.push(format!("{label} {k:?}"));
        }
    }
    let n = labels.len();
    let body = format!(
        "let base = {stride}u * i;\n\
         let seed = vec2<u32>(input[base], input[base + 1u]);\n\
         let pixel = vec2<u32>(input[base + 2u], input[base + 3u]);\n\
         let index = input[base + 4u];\n\
         let dimension = input[base + 5u];\n\
         {setup}\n\
         let a = {call}_1d_bits({arg}, pixel, index, dimension);\n\
         let b = {call}_2d_bits({arg}, pixel, index, dimension);\n\
         let c = {call}_4d_bits({arg}, pixel, index, dimension);\n\
         output[7u * i] = a; output[7u * i + 1u] = b.x; output[7u * i + 2u] = b.y;\n\
         output[7u * i + 3u] = c.x; output[7u * i + 4u] = c.y; output[7u * i + 5u] = c.z;\n\
         output[7u * i + 6u] = c.w;"
    );
    let out = gpu.run(&body, n as u32, &input, &[], 7 * n);
    Family::exact(name, &out, &cpu, |k| {
        format!("{} word {}", labels[k / 7], k % 7)
    })
}

/// `Independent`: `vz_independent_{1d,2d,4d}_bits`.
pub fn independent(gpu: &Gpu) -> Family {
    let patterns: Vec<_> = SEEDS
        .iter()
        .map(|&s| {
            let p = *Independent::new(16, s).unwrap().pattern();
            (p, s, vec![], format!("seed {s:#x}"))
        })
        .collect();
    sampler_family(
        gpu,
        "Independent (1D, 2D, 4D bits)",
        &patterns,
        "",
        "vz_independent",
        "seed",
    )
}

/// `Sobol`: `vz_sobol_{1d,2d,4d}_bits` (the 2D one is the conformance `vz_sobol_2d_bits`).
pub fn sobol(gpu: &Gpu) -> Family {
    let patterns: Vec<_> = SEEDS
        .iter()
        .map(|&s| {
            let p = *Sobol::new(16, s).unwrap().pattern();
            (p, s, vec![], format!("seed {s:#x}"))
        })
        .collect();
    sampler_family(
        gpu,
        "Sobol (1D, 2D, 4D bits)",
        &patterns,
        "",
        "vz_sobol",
        "seed",
    )
}

/// `ZSobol`: `vz_zsobol_{1d,2d,4d}_bits` over sample counts and tile sizes.
pub fn zsobol(gpu: &Gpu) -> Family {
    let mut patterns = Vec::new();
    for &s in &SEEDS[..3] {
        for spp in [
            1u32,
            2,
            3,
            4,
            16,
            64,
            1000,
            1 << 20,
            (1 << 31) + 1,
            u32::MAX,
        ] {
            for log2_tile in [0u32, 3, 8, 16] {
                let p = ZSobolPattern::with_log2_tile(spp, s, log2_tile).unwrap();
                patterns.push((
                    p,
                    s,
                    vec![spp, log2_tile],
                    format!("seed {s:#x} spp {spp} log2_tile {log2_tile}"),
                ));
            }
        }
    }
    sampler_family(
        gpu,
        "ZSobol (1D, 2D, 4D bits)",
        &patterns,
        "let sampler = vz_zsobol(seed, input[base + 6u], input[base + 7u]);",
        "vz_zsobol",
        "sampler",
    )
}

/// The stream structs (`vz_*_stream`, `vz_*_next_*`) against the crate's `Sampler` over
/// `Stream`: per case the sequence `next_bits, next_2d_bits, next_4d_bits, next_1d, next_2d,
/// next_4d, next_bits` (15 words, the floats as bits), for Independent, Sobol and ZSobol.
pub fn streams(gpu: &Gpu) -> Family {
    use vzorek::sampler::{Sampler, Stream};
    fn sequence<P: SamplePattern>(stream: &mut Stream<P>, pixel: UVec2, index: u32) -> Vec<u32> {
        stream.start_pixel_sample(pixel, index);
        let mut words = vec![stream.next_bits()];
        words.extend(stream.next_2d_bits().to_array());
        words.extend(stream.next_4d_bits().to_array());
        words.push(stream.next_1d().to_bits());
        words.extend(stream.next_2d().to_array().map(f32::to_bits));
        words.extend(stream.next_4d().to_array().map(f32::to_bits));
        words.push(stream.next_bits());
        words
    }
    let mut r = rng();
    let mut input = Vec::new();
    let mut cpu = Vec::new();
    let mut labels = Vec::new();
    for kind in 0..3u32 {
        for &seed in &SEEDS {
            for _ in 0..256 {
                let pixel = UVec2::new(r.next_u32() % 2048, r.next_u32() % 2048);
                let index = match r.next_u32() % 4 {
                    0 => r.next_u32(),
                    _ => r.next_u32() % 64,
                };
                let spp = [1u32, 16, 100][(r.next_u32() % 3) as usize];
                input.extend([
                    kind,
                    seed as u32,
                    (seed >> 32) as u32,
                    pixel.x,
                    pixel.y,
                    index,
                    spp,
                ]);
                cpu.extend(match kind {
                    0 => sequence(&mut Independent::new(spp, seed).unwrap(), pixel, index),
                    1 => sequence(&mut Sobol::new(spp, seed).unwrap(), pixel, index),
                    _ => sequence(
                        &mut vzorek::sampler::ZSobol::new(spp, seed).unwrap(),
                        pixel,
                        index,
                    ),
                });
                labels.push(format!(
                    "kind {kind} seed {seed:#x} pixel {pixel} index {index} spp {spp}"
                ));
            }
        }
    }
    let body = "let b = 7u * i;\n\
        let seed = vec2<u32>(input[b + 1u], input[b + 2u]);\n\
        let pixel = vec2<u32>(input[b + 3u], input[b + 4u]);\n\
        let index = input[b + 5u];\n\
        var w: array<u32, 15>;\n\
        if (input[b] == 0u) {\n\
            var s = vz_independent_stream(seed, pixel, index);\n\
            w[0] = vz_independent_next_bits(&s);\n\
            let a = vz_independent_next_2d_bits(&s); w[1] = a.x; w[2] = a.y;\n\
            let c = vz_independent_next_4d_bits(&s); w[3] = c.x; w[4] = c.y; w[5] = c.z; w[6] = c.w;\n\
            w[7] = bitcast<u32>(vz_independent_next_1d(&s));\n\
            let e = bitcast<vec2<u32>>(vz_independent_next_2d(&s)); w[8] = e.x; w[9] = e.y;\n\
            let f = bitcast<vec4<u32>>(vz_independent_next_4d(&s)); w[10] = f.x; w[11] = f.y; w[12] = f.z; w[13] = f.w;\n\
            w[14] = vz_independent_next_bits(&s);\n\
        } else if (input[b] == 1u) {\n\
            var s = vz_sobol_stream(seed, pixel, index);\n\
            w[0] = vz_sobol_next_bits(&s);\n\
            let a = vz_sobol_next_2d_bits(&s); w[1] = a.x; w[2] = a.y;\n\
            let c = vz_sobol_next_4d_bits(&s); w[3] = c.x; w[4] = c.y; w[5] = c.z; w[6] = c.w;\n\
            w[7] = bitcast<u32>(vz_sobol_next_1d(&s));\n\
            let e = bitcast<vec2<u32>>(vz_sobol_next_2d(&s)); w[8] = e.x; w[9] = e.y;\n\
            let f = bitcast<vec4<u32>>(vz_sobol_next_4d(&s)); w[10] = f.x; w[11] = f.y; w[12] = f.z; w[13] = f.w;\n\
            w[14] = vz_sobol_next_bits(&s);\n\
        } else {\n\
            var s = vz_zsobol_stream(vz_zsobol_default(seed, input[b + 6u]), pixel, index);\n\
            w[0] = vz_zsobol_next_bits(&s);\n\
            let a = vz_zsobol_next_2d_bits(&s); w[1] = a.x; w[2] = a.y;\n\
            let c = vz_zsobol_next_4d_bits(&s); w[3] = c.x; w[4] = c.y; w[5] = c.z; w[6] = c.w;\n\
            w[7] = bitcast<u32>(vz_zsobol_next_1d(&s));\n\
            let e = bitcast<vec2<u32>>(vz_zsobol_next_2d(&s)); w[8] = e.x; w[9] = e.y;\n\
            let f = bitcast<vec4<u32>>(vz_zsobol_next_4d(&s)); w[10] = f.x; w[11] = f.y; w[12] = f.z; w[13] = f.w;\n\
            w[14] = vz_zsobol_next_bits(&s);\n\
        }\n\
        for (var k = 0u; k < 15u; k = k + 1u) { output[15u * i + k] = w[k]; }";
    let n = labels.len();
    let out = gpu.run(body, n as u32, &input, &[], 15 * n);
    Family::exact(
        "streams (vz_*_stream, next_{bits,2d_bits,4d_bits,1d,2d,4d})",
        &out,
        &cpu,
        |k| format!("{} word {}", labels[k / 15], k % 15),
    )
}

/// PCG32: `vz_pcg32_new`, `_from_seed`, `_next_u32`, `_advance`.
pub fn pcg32(gpu: &Gpu) -> Family {
    let mut r = rng();
    let mut cases: Vec<(u64, u64, u64)> = vec![
        (42, 54, 0),
        (0, 0, 1),
        (u64::MAX, u64::MAX, u64::MAX),
        (1, 2, 1000),
    ];
    cases.extend((0..2048).map(|_| {
        (
            r.next_u64(),
            r.next_u64(),
            r.next_u64() >> (r.next_u32() % 64),
        )
    }));
    let input: Vec<u32> = cases
        .iter()
        .flat_map(|&(s, t, d)| {
            [
                s as u32,
                (s >> 32) as u32,
                t as u32,
                (t >> 32) as u32,
                d as u32,
                (d >> 32) as u32,
            ]
        })
        .collect();
    let body = "let b = 6u * i;\n\
        var rng = vz_pcg32_new(vec2<u32>(input[b], input[b + 1u]), vec2<u32>(input[b + 2u], input[b + 3u]));\n\
        for (var k = 0u; k < 8u; k = k + 1u) { output[12u * i + k] = vz_pcg32_next_u32(&rng); }\n\
        vz_pcg32_advance(&rng, vec2<u32>(input[b + 4u], input[b + 5u]));\n\
        output[12u * i + 8u] = vz_pcg32_next_u32(&rng);\n\
        output[12u * i + 9u] = bitcast<u32>(vz_pcg32_next_f32(&rng));\n\
        var other = vz_pcg32_from_seed(vec2<u32>(input[b], input[b + 1u]));\n\
        output[12u * i + 10u] = vz_pcg32_next_u32(&other);\n\
        output[12u * i + 11u] = vz_pcg32_next_u32(&other);";
    let out = gpu.run(body, cases.len() as u32, &input, &[], 12 * cases.len());
    let cpu: Vec<u32> = cases
        .iter()
        .flat_map(|&(s, t, d)| {
            let mut rng = Pcg32::new(s, t);
            let mut words: Vec<u32> = (0..8).map(|_| rng.next_u32()).collect();
            rng.advance(d);
            words.push(rng.next_u32());
            words.push(rng.next_f32().to_bits());
            let mut other = Pcg32::from_seed(s);
            words.push(other.next_u32());
            words.push(other.next_u32());
            words
        })
        .collect();
    Family::exact(
        "PCG32 (new, next_u32, next_f32, advance, from_seed)",
        &out,
        &cpu,
        |k| format!("case {:?} word {}", cases[k / 12], k % 12),
    )
}

/// Weight sets the table families are built from (zeros, tiny weights, one bin, many bins).
fn weight_sets() -> Vec<Vec<f32>> {
    let mut r = rng();
    let mut sets = vec![
        vec![1.0],
        vec![0.0, 1.0, 0.0, 0.0, 3.0, 0.0],
        vec![1.0, 1e-30, 1e-38, 1.0],
        vec![f32::MAX, f32::MAX, 0.0],
        vec![1.0; 7],
    ];
    for n in [13usize, 100, 1000, 4096] {
        sets.push(
            (0..n)
                .map(|_| match r.next_u32() % 4 {
                    0 => 0.0,
                    1 => r.next_f32().powi(8),
                    _ => r.next_f32() * 100.0,
                })
                .collect(),
        );
    }
    sets
}

/// Sample bits for the table lookups: edges of every bin of `starts` and random words.
fn table_samples(random: usize) -> Vec<u32> {
    u32_inputs(random)
}

/// `vz_discrete1d_sample_bits` over the crate's own `Discrete1D` tables, uploaded as built.
pub fn discrete1d(gpu: &Gpu) -> Family {
    let mut tables = Vec::new();
    let mut input = Vec::new();
    let mut cpu = Vec::new();
    let mut labels = Vec::new();
    for (t, weights) in weight_sets().iter().enumerate() {
        let d = Discrete1D::new_in(weights, Vec::new()).unwrap();
        let base = tables.len() as u32;
        let n = weights.len();
        let mut us = table_samples(2048);
        // Every bin's first and last code point.
        for i in 0..n {
            let (start, end) = (d.cdf_bits(i) - d.pmf_bits(i), d.cdf_bits(i));
            if end > start {
                us.push(start as u32);
                us.push((end - 1) as u32);
            }
        }
        for &u in &us {
            input.extend([base, n as u32, u]);
            let s = d.sample_bits(u);
            let (index, reused) = d.sample_index_and_reused_bits(u);
            assert_eq!(index, s.index);
            cpu.extend([s.index as u32, s.pmf.to_bits(), s.reused.to_bits(), reused]);
            labels.push(format!("table {t} (n = {n}) u {u:#x}"));
        }
        tables.extend(d.into_storage());
    }
    let body = "let s = vz_discrete1d_sample_bits(input[3u * i], input[3u * i + 1u], input[3u * i + 2u]);\n\
        output[4u * i] = s.index; output[4u * i + 1u] = bitcast<u32>(s.pmf);\n\
        output[4u * i + 2u] = bitcast<u32>(s.reused); output[4u * i + 3u] = s.reused_bits;";
    let out = gpu.run(body, labels.len() as u32, &input, &tables, 4 * labels.len());
    Family::exact(
        "Discrete1D (index, pmf, reused, reused bits)",
        &out,
        &cpu,
        |k| format!("{} word {}", labels[k / 4], k % 4),
    )
}

/// Grids for the 2D families: `(columns, rows, weights)`.
fn grids() -> Vec<(usize, usize, Vec<f32>)> {
    let mut r = rng();
    let mut grids = vec![
        (1, 1, vec![1.0]),
        (2, 2, vec![1.0, 0.0, 1.0, 2.0]),
        (3, 2, vec![0.0, 0.0, 0.0, 1.0, 1e-30, 5.0]),
    ];
    for (w, h) in [(16usize, 8usize), (64, 32), (7, 300)] {
        grids.push((
            w,
            h,
            (0..w * h)
                .map(|_| match r.next_u32() % 5 {
                    0 => 0.0,
                    _ => r.next_f32() * 10.0,
                })
                .collect(),
        ));
    }
    grids
}

/// `vz_discrete2d_sample_index_and_reused_bits` (cell, reused bits, widths) and `vz_cell_pmf` (its `f32`
/// bits) over the crate's own `Discrete2D` tables.
pub fn discrete2d(gpu: &Gpu) -> Vec<Family> {
    let mut tables = Vec::new();
    let mut input = Vec::new();
    let mut cpu = Vec::new();
    let mut cpu_pmf = Vec::new();
    let mut labels = Vec::new();
    let mut r = rng();
    for (g, (columns, rows, weights)) in grids().into_iter().enumerate() {
        let d = Discrete2D::new_in(columns, rows, &weights, Vec::new()).unwrap();
        let base = tables.len() as u32;
        let mut us: Vec<UVec2> = vec![UVec2::ZERO, UVec2::MAX, UVec2::new(0, u32::MAX)];
        us.extend((0..4096).map(|_| UVec2::new(r.next_u32(), r.next_u32())));
        for &u in &us {
            input.extend([base, columns as u32, rows as u32, u.x, u.y]);
            let (cell, reused) = d.sample_index_and_reused_bits(u);
            let (rw, cw) = d.pmf_bits(cell.x as usize, cell.y as usize);
            cpu.extend([
                cell.x,
                cell.y,
                reused.x,
                reused.y,
                rw as u32,
                (rw >> 32) as u32,
                cw as u32,
                (cw >> 32) as u32,
            ]);
            cpu_pmf.push(d.pmf(cell.x as usize, cell.y as usize));
            labels.push(format!("grid {g} ({columns} x {rows}) u {u:?}"));
        }
        tables.extend(d.into_storage());
    }
    let body = "let b = 5u * i;\n\
        let s = vz_discrete2d_sample_index_and_reused_bits(input[b], input[b + 1u], input[b + 2u], vec2<u32>(input[b + 3u], input[b + 4u]));\n\
        let o = 9u * i;\n\
        output[o] = s.cell.x; output[o + 1u] = s.cell.y; output[o + 2u] = s.reused.x; output[o + 3u] = s.reused.y;\n\
        output[o + 4u] = s.row_width.x; output[o + 5u] = s.row_width.y;\n\
        output[o + 6u] = s.column_width.x; output[o + 7u] = s.column_width.y;\n\
        output[o + 8u] = bitcast<u32>(vz_cell_pmf(s));";
    let n = labels.len();
    let out = gpu.run(body, n as u32, &input, &tables, 9 * n);
    let ints: Vec<u32> = (0..n)
        .flat_map(|k| out[9 * k..9 * k + 8].to_vec())
        .collect();
    let exact = Family::exact("Discrete2D (cell, reused bits, widths)", &ints, &cpu, |k| {
        format!("{} word {}", labels[k / 8], k % 8)
    });
    let pmf_gpu: Vec<u32> = (0..n).map(|k| out[9 * k + 8]).collect();
    let pmf_cpu: Vec<u32> = cpu_pmf.iter().map(|p| p.to_bits()).collect();
    let pmf = Family::exact("Discrete2D pmf (f32 bits)", &pmf_gpu, &pmf_cpu, |k| {
        labels[k].clone()
    });
    vec![exact, pmf]
}

/// Per-component float comparison with a per-sample tolerance.
fn compare_floats(
    name: &str,
    tolerance_text: &str,
    gpu: &[f32],
    cpu: &[f32],
    width: usize,
    tolerance: impl Fn(usize) -> f64,
    describe: impl Fn(usize) -> String,
) -> Family {
    let mut family = Family {
        name: name.to_string(),
        values: cpu.len(),
        mismatches: 0,
        first_mismatch: None,
        max_error: Some(0.0),
        tolerance: Some(tolerance_text.to_string()),
        worst: None,
        largest: None,
    };
    for (k, (&g, &c)) in gpu.iter().zip(cpu).enumerate() {
        let error = (g as f64 - c as f64).abs();
        let tol = tolerance(k / width);
        let error = if error.is_nan() { f64::INFINITY } else { error };
        if error > family.max_error.unwrap() || family.largest.is_none() {
            family.largest = Some(format!(
                "{} component {}: GPU {g:e}, CPU {c:e}, tolerance {tol:.3e}",
                describe(k / width),
                k % width
            ));
        }
        family.max_error = Some(family.max_error.unwrap().max(error));
        let ratio = error / tol;
        if family.worst.as_ref().is_none_or(|w| ratio > w.0) {
            family.worst = Some((
                ratio,
                format!(
                    "{} component {}: GPU {g:e}, CPU {c:e}, tolerance {tol:.3e}",
                    describe(k / width),
                    k % width
                ),
            ));
        }
        if error > tol {
            family.mismatches += 1;
            if family.first_mismatch.is_none() {
                family.first_mismatch = Some(format!(
                    "{} component {}: GPU {g:e}, CPU {c:e}, |diff| {error:e} > {tol:e}",
                    describe(k / width),
                    k % width
                ));
            }
        }
    }
    family
}

/// The tolerance of the disk, hemisphere and sphere warps, per component: `2^-10`.
///
/// WGSL bounds `sin` and `cos` to an absolute `2^-11` on `[−π, π]` (the angles are reduced
/// into it); a point `r·(cos φ, sin φ)` with `r ≤ 1` is then off by at most `2^-11` per
/// component from the trig alone. Everything else (`sqrt` within a few ULP, one division
/// within 2.5 ULP, the angle's own rounding) adds below `2^-20` on values at most 1, so twice
/// the trig bound is a safe, stated bound.
pub const WARP_TOLERANCE: f64 = 1.0 / 1024.0;

/// The 2D inputs of the float warps: a (0, 2)-sequence prefix, the square's edges and corners.
fn warp_inputs() -> Vec<Vec2> {
    let mut us: Vec<Vec2> = (0..1u32 << 14)
        .map(|i| {
            let p = sobol_2d(i);
            Vec2::new(vzorek::fixed::to_f32(p.x), vzorek::fixed::to_f32(p.y))
        })
        .collect();
    let edges = [
        0.0,
        0.25,
        0.5,
        0.75,
        vzorek::ONE_MINUS_EPSILON,
        1.0,
        -1.0,
        2.0,
    ];
    for &a in &edges {
        for &b in &edges {
            us.push(Vec2::new(a, b));
        }
    }
    us
}

/// The disk, cosine-hemisphere and sphere warps within [`WARP_TOLERANCE`].
pub fn warps(gpu: &Gpu) -> Vec<Family> {
    let us = warp_inputs();
    let input: Vec<u32> = us
        .iter()
        .flat_map(|u| [u.x.to_bits(), u.y.to_bits()])
        .collect();
    let n = us.len();
    let body = "let u = vec2<f32>(bitcast<f32>(input[2u * i]), bitcast<f32>(input[2u * i + 1u]));\n\
        let o = 10u * i;\n\
        let a = vz_sample_uniform_disk_polar(u);\n\
        let b = vz_sample_uniform_disk_concentric(u);\n\
        let c = vz_sample_cosine_hemisphere(u);\n\
        let d = vz_sample_uniform_sphere(u);\n\
        output[o] = bitcast<u32>(a.x); output[o + 1u] = bitcast<u32>(a.y);\n\
        output[o + 2u] = bitcast<u32>(b.x); output[o + 3u] = bitcast<u32>(b.y);\n\
        output[o + 4u] = bitcast<u32>(c.x); output[o + 5u] = bitcast<u32>(c.y); output[o + 6u] = bitcast<u32>(c.z);\n\
        output[o + 7u] = bitcast<u32>(d.x); output[o + 8u] = bitcast<u32>(d.y); output[o + 9u] = bitcast<u32>(d.z);";
    let out: Vec<f32> = gpu
        .run(body, n as u32, &input, &[], 10 * n)
        .into_iter()
        .map(f32::from_bits)
        .collect();
    let pick = |offset: usize, width: usize| -> Vec<f32> {
        (0..n)
            .flat_map(|k| out[10 * k + offset..10 * k + offset + width].to_vec())
            .collect()
    };
    let text = "2^-10 per component";
    let describe = |k: usize| format!("u = {:?}", us[k]);
    use vzorek::warp::*;
    let polar: Vec<f32> = us
        .iter()
        .flat_map(|&u| sample_uniform_disk_polar(u).to_array())
        .collect();
    let concentric: Vec<f32> = us
        .iter()
        .flat_map(|&u| sample_uniform_disk_concentric(u).to_array())
        .collect();
    let cosine: Vec<f32> = us
        .iter()
        .flat_map(|&u| sample_cosine_hemisphere(u).to_array())
        .collect();
    let sphere: Vec<f32> = us
        .iter()
        .flat_map(|&u| sample_uniform_sphere(u).to_array())
        .collect();
    let tol = |_| WARP_TOLERANCE;
    vec![
        compare_floats("disk (polar)", text, &pick(0, 2), &polar, 2, tol, describe),
        compare_floats(
            "disk (concentric)",
            text,
            &pick(2, 2),
            &concentric,
            2,
            tol,
            describe,
        ),
        compare_floats(
            "cosine hemisphere",
            text,
            &pick(4, 3),
            &cosine,
            3,
            tol,
            describe,
        ),
        compare_floats(
            "uniform sphere",
            text,
            &pick(7, 3),
            &sphere,
            3,
            tol,
            describe,
        ),
    ]
}

/// The per-sample tolerance of the GGX visible-normal sampler at `(alpha, wo, u)`:
/// `2·α_max·√2·2^-11 / |S n| + 2^-16`.
///
/// `n = v + c` carries the trig error of the cap point `c` (at most `2^-11` in each of x and
/// y, so `√2·2^-11` in length); `S = diag(αx, αy, 1)` scales it by at most `max(α, 1)`; and
/// normalising `h = S n` turns an error `δ` into at most `2δ/|h|`. The `2^-16` covers the
/// few-ULP operations (sqrt, division, normalisation) on unit-sized values. `|S n|` is
/// recomputed here in `f64` from the same formula.
pub fn ggx_tolerance(alpha: Vec2, wo: Vec3, u: Vec2) -> f64 {
    let (ax, ay) = (alpha.x as f64, alpha.y as f64);
    let wo = {
        let w = [wo.x as f64, wo.y as f64, (wo.z as f64).max(0.0)];
        let l = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        [w[0] / l, w[1] / l, w[2] / l]
    };
    let s = [ax * wo[0], ay * wo[1], wo[2]];
    let sl = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    let v = [s[0] / sl, s[1] / sl, s[2] / sl];
    let u = vzorek::fixed::clamp_unit_vec2(u);
    let height = 1.0 + v[2];
    let t = u.y as f64 * height;
    let sin_theta = (t * (2.0 - t)).max(0.0).sqrt();
    let phi = 2.0 * std::f64::consts::PI * u.x as f64;
    let n = [
        sin_theta * phi.cos() + v[0],
        sin_theta * phi.sin() + v[1],
        (height - t).max(0.0),
    ];
    let h = [ax * n[0], ay * n[1], n[2]];
    let hl = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
    let amax = ax.max(ay).max(1.0);
    2.0 * amax * std::f64::consts::SQRT_2 / 2048.0 / hl + 1.0 / 65536.0
}

/// GGX visible normals within [`ggx_tolerance`].
pub fn ggx(gpu: &Gpu) -> Family {
    let alphas = [
        Vec2::new(1.0, 1.0),
        Vec2::new(0.5, 0.5),
        Vec2::new(0.1, 0.1),
        Vec2::new(0.05, 0.3),
        Vec2::new(0.8, 0.2),
    ];
    let wos = [
        Vec3::Z,
        Vec3::new(0.6, 0.0, 0.8),
        Vec3::new(-0.3, 0.5, 0.4),
        Vec3::new(0.9, -0.2, 0.1),
        Vec3::new(0.0, 0.99, 0.05),
        Vec3::new(2.0, 3.0, -1.0),
    ];
    let us: Vec<Vec2> = warp_inputs().into_iter().step_by(4).collect();
    let mut cases = Vec::new();
    for &a in &alphas {
        for &w in &wos {
            for &u in &us {
                cases.push((a, w, u));
            }
        }
    }
    let input: Vec<u32> = cases
        .iter()
        .flat_map(|(a, w, u)| [a.x, a.y, w.x, w.y, w.z, u.x, u.y].map(f32::to_bits))
        .collect();
    let body = "let b = 7u * i;\n\
        let f = array<f32, 7>(bitcast<f32>(input[b]), bitcast<f32>(input[b + 1u]), bitcast<f32>(input[b + 2u]),\n\
            bitcast<f32>(input[b + 3u]), bitcast<f32>(input[b + 4u]), bitcast<f32>(input[b + 5u]), bitcast<f32>(input[b + 6u]));\n\
        let h = vz_ggx_sample_visible_normal(vec2<f32>(f[0], f[1]), vec3<f32>(f[2], f[3], f[4]), vec2<f32>(f[5], f[6]));\n\
        output[3u * i] = bitcast<u32>(h.x); output[3u * i + 1u] = bitcast<u32>(h.y); output[3u * i + 2u] = bitcast<u32>(h.z);";
    let n = cases.len();
    let out: Vec<f32> = gpu
        .run(body, n as u32, &input, &[], 3 * n)
        .into_iter()
        .map(f32::from_bits)
        .collect();
    let cpu: Vec<f32> = cases
        .iter()
        .flat_map(|&(a, w, u)| {
            vzorek::microfacet::Ggx::new(a.x, a.y)
                .unwrap()
                .sample_visible_normal(w, u)
                .to_array()
        })
        .collect();
    let tolerances: Vec<f64> = cases
        .iter()
        .map(|&(a, w, u)| ggx_tolerance(a, w, u))
        .collect();
    let smallest = tolerances.iter().cloned().fold(f64::INFINITY, f64::min);
    let mut family = compare_floats(
        "GGX visible normals",
        "",
        &out,
        &cpu,
        3,
        |k| tolerances[k],
        |k| {
            format!(
                "alpha {:?} wo {:?} u {:?}",
                cases[k].0, cases[k].1, cases[k].2
            )
        },
    );
    family.tolerance = Some(format!(
        "per sample 2·α·√2·2^-11/|S n| + 2^-16 (smallest {smallest:.2e})"
    ));
    family
}

/// `vz_envmap_sample_bits` over the crate's own `EnvMap` tables: pixel and reused bits exact
/// (against `EnvMap::sample_index_and_reused_bits`), the direction within its tolerance.
pub fn envmap(gpu: &Gpu) -> Vec<Family> {
    let mut r = rng();
    let mut tables = Vec::new();
    let mut input = Vec::new();
    let mut cpu_ints = Vec::new();
    let mut cpu_dirs = Vec::new();
    let mut labels = Vec::new();
    let maps: Vec<(usize, usize, Vec<f32>)> = vec![
        (4, 2, vec![4.0, 4.0, 4.0, 4.0, 1.0, 1.0, 1.0, 1.0]),
        (32, 16, (0..512).map(|_| r.next_f32() * 3.0).collect()),
        (
            64,
            32,
            (0..2048)
                .map(|k| if k % 7 == 0 { 0.0 } else { r.next_f32() })
                .collect(),
        ),
    ];
    for (m, (w, h, lum)) in maps.iter().enumerate() {
        let env = EnvMap::new_in(*w, *h, lum, Vec::new()).unwrap();
        let base = tables.len() as u32;
        for _ in 0..4096 {
            let u = UVec2::new(r.next_u32(), r.next_u32());
            input.extend([base, *w as u32, *h as u32, u.x, u.y]);
            let (cell, reused) = env.sample_index_and_reused_bits(u);
            let s = env.sample_bits(u);
            assert_eq!(s.pixel, cell);
            cpu_ints.extend([cell.x, cell.y, reused.x, reused.y]);
            cpu_dirs.extend(s.direction.to_array());
            labels.push((format!("map {m} ({w} x {h}) u {u:?}"), *h));
        }
        tables.extend(env.into_storage());
    }
    let body = "let b = 5u * i;\n\
        let s = vz_envmap_sample_bits(input[b], input[b + 1u], input[b + 2u], vec2<u32>(input[b + 3u], input[b + 4u]));\n\
        let o = 7u * i;\n\
        output[o] = s.pixel.x; output[o + 1u] = s.pixel.y; output[o + 2u] = s.reused.x; output[o + 3u] = s.reused.y;\n\
        output[o + 4u] = bitcast<u32>(s.direction.x); output[o + 5u] = bitcast<u32>(s.direction.y); output[o + 6u] = bitcast<u32>(s.direction.z);";
    let n = labels.len();
    let out = gpu.run(body, n as u32, &input, &tables, 7 * n);
    let ints: Vec<u32> = (0..n)
        .flat_map(|k| out[7 * k..7 * k + 4].to_vec())
        .collect();
    let dirs: Vec<f32> = (0..n)
        .flat_map(|k| {
            out[7 * k + 4..7 * k + 7]
                .iter()
                .map(|&b| f32::from_bits(b))
                .collect::<Vec<_>>()
        })
        .collect();
    let exact = Family::exact("EnvMap (pixel, reused bits)", &ints, &cpu_ints, |k| {
        format!("{} word {}", labels[k / 4].0, k % 4)
    });
    let direction = compare_floats(
        "EnvMap direction",
        "per sample, see envmap_tolerance",
        &dirs,
        &cpu_dirs,
        3,
        |k| envmap_tolerance(cpu_dirs[3 * k + 2]),
        |k| labels[k].0.clone(),
    );
    vec![exact, direction]
}

/// The tolerance of an EnvMap direction with `cos θ = z`, per component:
/// `Δz = 2^-11 + 2^-20` (the boundary cosines' WGSL error, interpolated, and the f32 rounding),
/// `Δ sin θ ≤ min(√(2Δz), Δz / sin θ)` (the square root amplifies near the poles), and the
/// azimuth's trig error `2^-11` on top for x and y.
pub fn envmap_tolerance(z: f32) -> f64 {
    let dz: f64 = 1.0 / 2048.0 + 1.0 / 1_048_576.0;
    let sin = (1.0 - (z as f64) * (z as f64)).max(0.0).sqrt();
    let dsin = (2.0 * dz).sqrt().min(dz / sin.max(1e-30));
    (dsin + 1.0 / 2048.0 + dz).max(dz)
}

/// Every family, in the order of the BENCHMARKS.md table.
pub fn all(gpu: &Gpu) -> Vec<Family> {
    let mut families = Vec::new();
    families.extend(fixed_point(gpu));
    families.push(u64_rounding(gpu));
    families.push(radical_inverse(gpu));
    families.extend(owen(gpu));
    families.push(sobol_points(gpu));
    families.push(independent(gpu));
    families.push(sobol(gpu));
    families.push(zsobol(gpu));
    families.push(streams(gpu));
    families.push(pcg32(gpu));
    families.push(discrete1d(gpu));
    families.extend(discrete2d(gpu));
    families.extend(envmap(gpu));
    families.extend(warps(gpu));
    families.push(ggx(gpu));
    families
}

/// The families as a Markdown table (the BENCHMARKS.md section).
pub fn markdown(families: &[Family]) -> String {
    let mut text = String::from(
        "| family | values compared | mismatches | largest float difference | tolerance | largest difference / its tolerance |\n|---|---:|---:|---:|---|---:|\n",
    );
    for f in families {
        text.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |\n",
            f.name,
            f.values,
            f.mismatches,
            f.max_error
                .map_or("— (bit for bit)".to_string(), |e| format!("{e:.3e}")),
            f.tolerance.clone().unwrap_or_else(|| "exact".to_string()),
            f.worst
                .as_ref()
                .map_or("—".to_string(), |w| format!("{:.2e}", w.0)),
        ));
    }
    text
}
