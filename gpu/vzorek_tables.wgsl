#define_import_path vzorek::tables
#import vzorek::{vz_fraction_div, vz_scale_to_range, vz_to_f32, vz_u64_mul, vz_u64_round, vz_u64_to_f32, VZ_PI, VZ_TWO_PI}
// vzorek_tables.wgsl: Discrete1D / Discrete2D / EnvMap lookups over the crate's own u32 tables.
//
// The tables are built on the CPU by the crate (`Discrete1D::from_weights(weights)?.table()`,
// likewise Discrete2D and EnvMap) and uploaded as they are; one storage
// buffer may hold many tables, each addressed by its first word `base`. Sampling here gives the
// same bin, the same cell and the same reused fraction bits as the CPU.
//
// Include order: (1) your declaration of the buffer, at any group and binding,
//     @group(0) @binding(3) var<storage, read> vz_tables: array<u32>;
// (2) vzorek.wgsl, (3) this file. (WGSL functions cannot take a storage pointer as a parameter
// without the unimplemented `unrestricted_pointer_parameters` extension, so the lookups read
// the global `vz_tables` by name.) With Bevy / naga_oil, put the declaration in a module of
// your own at the import path `vzorek::tables_binding`; this file imports it from there.
#import vzorek::tables_binding::vz_tables

// A table of n bins (src/distribution/table.rs), 2n + 2 words from `base`:
//   start[i] (n words) | guide[j] (n words) | last | half.
// Bin i owns [start[i], end[i]), end = start[i + 1], or 2^32 for the last positive bin.

// The bin owning code point u, with its range: index, start, and end as a u64 (lo, hi).
struct VzFound {
    index: u32,
    start: u32,
    end: vec2<u32>,
}

// table::find: the largest i ≤ last with start[i] ≤ u, by the guide table and the same
// branch-free steps and binary lifting as the CPU.
fn vz_table_find(base: u32, n: u32, u: u32) -> VzFound {
    let last = min(vz_tables[base + 2u * n], n - 1u);
    let half0 = vz_tables[base + 2u * n + 1u];
    let cell = vz_scale_to_range(u, n);
    var b = min(vz_tables[base + n + cell], last);
    for (var step = 0u; step < 2u; step = step + 1u) {
        let next = min(b + 1u, last);
        b = select(b, next, vz_tables[base + next] <= u);
    }
    let next = min(b + 1u, last);
    if (!(next == b || vz_tables[base + next] > u)) {
        var half = max(half0, 1u);
        loop {
            let probe = min(b + half, last);
            b = select(b, probe, vz_tables[base + probe] <= u);
            half = half >> 1u;
            if (half == 0u) {
                break;
            }
        }
    }
    var end = vec2<u32>(0u, 1u); // 2^32
    if (b < last) {
        end = vec2<u32>(vz_tables[base + b + 1u], 0u);
    }
    return VzFound(b, vz_tables[base + b], end);
}

// The bin's width end − start as a u64 (1 ..= 2^32).
fn vz_found_width(f: VzFound) -> vec2<u32> {
    let low = f.end.x - f.start;
    return vec2<u32>(low, f.end.y - select(0u, 1u, f.end.x < f.start));
}

// Found::reused_bits: floor((u − start) · 2^32 / width), the sample stretched back to [0, 1)
// inside its bin, exactly.
fn vz_found_reused_bits(f: VzFound, u: u32) -> u32 {
    return vz_fraction_div(vec2<u32>(u - f.start, 0u), vz_found_width(f));
}

// What Discrete1D::sample_bits returns, and the reused fraction's bits.
struct VzDiscreteSample {
    index: u32,
    // width · 2^-32 rounded to f32 (bit-identical to the CPU's `pmf`)
    pmf: f32,
    // to_f32(reused_bits) (bit-identical to the CPU's `reused`)
    reused: f32,
    reused_bits: u32,
}

// Discrete1D::sample_bits(u) over the table of n bins at `base`.
fn vz_discrete1d_sample_bits(base: u32, n: u32, u: u32) -> VzDiscreteSample {
    let f = vz_table_find(base, n, u);
    let reused = vz_found_reused_bits(f, u);
    let pmf = vz_u64_to_f32(vz_found_width(f)) * (1.0 / 4294967296.0);
    return VzDiscreteSample(f.index, pmf, vz_to_f32(reused), reused);
}

// What Discrete2D::sample_index_and_reused_bits returns, with the cell's code-point widths.
struct VzCellSample {
    // (column, row)
    cell: vec2<u32>,
    // (column's reused bits, row's reused bits)
    reused: vec2<u32>,
    // the row's width in the marginal, the column's in the row's conditional (u64 each)
    row_width: vec2<u32>,
    column_width: vec2<u32>,
}

// Discrete2D (src/distribution/discrete2d.rs) of columns × rows at `base`: the marginal table
// (2·rows + 2 words), then per row its conditional table (2·columns + 2 words) and two words
// of the row's weight sum.
fn vz_discrete2d_sample_index_and_reused_bits(base: u32, columns: u32, rows: u32, u: vec2<u32>) -> VzCellSample {
    let row = vz_table_find(base, rows, u.y);
    let conditional = base + 2u * rows + 2u + row.index * (2u * columns + 4u);
    let column = vz_table_find(conditional, columns, u.x);
    return VzCellSample(
        vec2<u32>(column.index, row.index),
        vec2<u32>(vz_found_reused_bits(column, u.x), vz_found_reused_bits(row, u.y)),
        vz_found_width(row),
        vz_found_width(column));
}

// Discrete2D::pmf of the sampled cell, bit for bit: the CPU computes
// ((row_width as f64 · column_width as f64) · 2^-64) as f32, i.e. the exact product P of the
// two widths (at most 2^64) rounded to 53 bits, then to 24, then scaled; so does this, in
// integers.
fn vz_cell_pmf(s: VzCellSample) -> f32 {
    if (s.row_width.y == 1u && s.column_width.y == 1u) {
        return 1.0; // both widths 2^32: P = 2^64
    }
    let product = vz_u64_mul(s.row_width, s.column_width); // < 2^64 otherwise: exact
    let f64_like = vz_u64_round(product, 53u);
    let f32_like = vz_u64_round(f64_like.xy, 24u);
    return ldexp(f32(f32_like.x), i32(f64_like.z + f32_like.z) - 64);
}

// What EnvMap::sample_bits gives: the pixel and reused bits exactly, the direction in f32.
struct VzEnvMapSample {
    direction: vec3<f32>,
    pixel: vec2<u32>,
    reused: vec2<u32>,
}

// cos(π k / height), exact at the poles (the angle is in [0, π], where WGSL bounds cos).
fn vz_envmap_boundary_cos(k: u32, height: u32) -> f32 {
    if (k == 0u) {
        return 1.0;
    }
    if (k >= height) {
        return -1.0;
    }
    return cos(VZ_PI * (f32(k) / f32(height)));
}

// EnvMap::sample_bits(u) for a width × height lat-long map at `base` (+z up, φ from +x
// towards +y, row 0 at the top): the cell by the Discrete2D table, then φ = 2π (c + ξx)/W and
// cos θ = cos θ_r + ξy (cos θ_{r+1} − cos θ_r), uniform in solid angle inside the texel. The CPU
// works in f64; here f32 with WGSL's cos/sin (absolute error 2^-11): the direction agrees
// within 2^-9 per component (gpu/README.md). The density is the CPU's pmf / Ω_row, to be
// looked up by `pixel`.
fn vz_envmap_sample_bits(base: u32, width: u32, height: u32, u: vec2<u32>) -> VzEnvMapSample {
    let s = vz_discrete2d_sample_index_and_reused_bits(base, width, height, u);
    let within = vec2<f32>(vz_to_f32(s.reused.x), vz_to_f32(s.reused.y));
    let turn = (f32(s.cell.x) + within.x) / f32(width);
    let reduced = select(turn, turn - 1.0, turn >= 0.5);
    let phi = VZ_TWO_PI * reduced;
    let z_top = vz_envmap_boundary_cos(s.cell.y, height);
    let z_bottom = vz_envmap_boundary_cos(s.cell.y + 1u, height);
    let z = z_top + within.y * (z_bottom - z_top);
    let sin_theta = sqrt(max((1.0 - z) * (1.0 + z), 0.0));
    return VzEnvMapSample(vec3<f32>(sin_theta * cos(phi), sin_theta * sin(phi), z), s.cell, s.reused);
}
