#define_import_path vzorek
// vzorek.wgsl: the vzorek crate's sampling in WGSL, bit for bit.
//
// Every integer function here returns exactly the bits of the Rust function it names (the
// parity test of gpu/ checks them on a real Vulkan driver), using only 32-bit integer
// operations (WGSL has no u64: a 64-bit value is a vec2<u32>, x = low word, y = high word).
// The float warps at the end are ports whose error against the CPU is bounded by WGSL's
// accuracy rules; the bounds are stated where each warp is defined and in gpu/README.md.
//
// Include it (no entry points, no bindings):
//   * Bevy / naga_oil: register this file; `#import vzorek::{vz_sobol_2d_bits, vz_to_f32}`.
//   * plain wgpu / WebGPU: prepend the text with the `#define_import_path` line removed
//     (`vzorek_gpu::VZOREK_WGSL` is the text ready to prepend).
// The table lookups (Discrete1D, Discrete2D, EnvMap) are in vzorek_tables.wgsl, included after
// this file and after your declaration of the storage buffer `vz_tables` (see that file).
//
// Conformance names (../shared/DESIGN.md): vz_to_f32, vz_radical_inverse,
// vz_owen_scramble_base2, vz_sobol_2d_bits.

// ---------------------------------------------------------------------------------------
// 0.32 fixed point (src/fixed.rs)
// ---------------------------------------------------------------------------------------

// The largest f32 below one, 0x1.fffffep-1 (vzorek::ONE_MINUS_EPSILON).
const VZ_ONE_MINUS_EPSILON: f32 = 0.99999994;

// vzorek::fixed::to_f32: (x >> 8) · 2^-24. Exact (a 24-bit integer converts exactly and the
// scaling is by a power of two), so it is bit-identical on every WGSL implementation, and < 1.
fn vz_to_f32(x: u32) -> f32 {
    return f32(x >> 8u) * (1.0 / 16777216.0);
}

fn vz_to_f32_2(x: vec2<u32>) -> vec2<f32> {
    return vec2<f32>(vz_to_f32(x.x), vz_to_f32(x.y));
}

fn vz_to_f32_4(x: vec4<u32>) -> vec4<f32> {
    return vec4<f32>(vz_to_f32(x.x), vz_to_f32(x.y), vz_to_f32(x.z), vz_to_f32(x.w));
}

// vzorek::fixed::clamp_unit: u into [0, ONE_MINUS_EPSILON]; NaN (where the implementation
// keeps NaN at all) and negatives become 0.
fn vz_clamp_unit(u: f32) -> f32 {
    if (u > 0.0) {
        return min(u, VZ_ONE_MINUS_EPSILON);
    }
    return 0.0;
}

fn vz_clamp_unit_2(u: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(vz_clamp_unit(u.x), vz_clamp_unit(u.y));
}

// vzorek::fixed::from_f32: floor(clamp_unit(u) · 2^32). The product is exact (a power of two)
// and below 2^32, and the conversion truncates.
fn vz_from_f32(u: f32) -> u32 {
    return u32(vz_clamp_unit(u) * 4294967296.0);
}

// vzorek::fixed::scale_to_range: floor(x · n / 2^32), the high word of the 64-bit product.
fn vz_scale_to_range(x: u32, n: u32) -> u32 {
    return vz_mul_wide(x, n).y;
}

// ---------------------------------------------------------------------------------------
// 64-bit integers as vec2<u32> (x = low word, y = high word)
// ---------------------------------------------------------------------------------------

// The full 64-bit product a · b, from 16-bit halves.
fn vz_mul_wide(a: u32, b: u32) -> vec2<u32> {
    let a0 = a & 0xffffu;
    let a1 = a >> 16u;
    let b0 = b & 0xffffu;
    let b1 = b >> 16u;
    let p00 = a0 * b0;
    let p01 = a0 * b1;
    let p10 = a1 * b0;
    let p11 = a1 * b1;
    let middle = (p00 >> 16u) + (p01 & 0xffffu) + (p10 & 0xffffu);
    let high = p11 + (p01 >> 16u) + (p10 >> 16u) + (middle >> 16u);
    return vec2<u32>(a * b, high);
}

fn vz_u64_add(a: vec2<u32>, b: vec2<u32>) -> vec2<u32> {
    let low = a.x + b.x;
    return vec2<u32>(low, a.y + b.y + select(0u, 1u, low < a.x));
}

fn vz_u64_sub(a: vec2<u32>, b: vec2<u32>) -> vec2<u32> {
    return vec2<u32>(a.x - b.x, a.y - b.y - select(0u, 1u, a.x < b.x));
}

// The low 64 bits of a · b.
fn vz_u64_mul(a: vec2<u32>, b: vec2<u32>) -> vec2<u32> {
    let low = vz_mul_wide(a.x, b.x);
    return vec2<u32>(low.x, low.y + a.x * b.y + a.y * b.x);
}

// a ≥ b.
fn vz_u64_ge(a: vec2<u32>, b: vec2<u32>) -> bool {
    return a.y > b.y || (a.y == b.y && a.x >= b.x);
}

// floor(r · 2^32 / d) for r < d (d ≥ 1), which is < 2^32: restoring long division, one
// quotient bit per step. The remainder stays below d; doubling it may carry out of 64 bits,
// and then it certainly exceeds d, and the wrapped difference is the true one.
fn vz_fraction_div(r: vec2<u32>, d: vec2<u32>) -> u32 {
    var remainder = r;
    var quotient = 0u;
    for (var bit = 0u; bit < 32u; bit = bit + 1u) {
        let carry = remainder.y >> 31u;
        remainder = vec2<u32>(remainder.x << 1u, (remainder.y << 1u) | (remainder.x >> 31u));
        quotient = quotient << 1u;
        if (carry == 1u || vz_u64_ge(remainder, d)) {
            remainder = vz_u64_sub(remainder, d);
            quotient = quotient | 1u;
        }
    }
    return quotient;
}

// x << s and x >> s for s in 0 ..= 63.
fn vz_u64_shl(x: vec2<u32>, s: u32) -> vec2<u32> {
    if (s == 0u) {
        return x;
    }
    if (s >= 32u) {
        return vec2<u32>(0u, x.x << (s - 32u));
    }
    return vec2<u32>(x.x << s, (x.y << s) | (x.x >> (32u - s)));
}

fn vz_u64_shr(x: vec2<u32>, s: u32) -> vec2<u32> {
    if (s == 0u) {
        return x;
    }
    if (s >= 32u) {
        return vec2<u32>(x.y >> (s - 32u), 0u);
    }
    return vec2<u32>((x.x >> s) | (x.y << (32u - s)), x.y >> s);
}

// The number of significant bits of x (0 for 0).
fn vz_u64_bit_length(x: vec2<u32>) -> u32 {
    if (x.y != 0u) {
        return 64u - countLeadingZeros(x.y);
    }
    return 32u - countLeadingZeros(x.x);
}

// x rounded to `bits` significant bits (1 ..= 63), to nearest, ties to even, as m · 2^e:
// (m.lo, m.hi, e), with m < 2^bits. This is IEEE 754 rounding of an integer to a `bits`-bit
// significand, done in integers, so it does not depend on how an implementation converts.
fn vz_u64_round(x: vec2<u32>, bits: u32) -> vec3<u32> {
    let length = vz_u64_bit_length(x);
    if (length <= bits) {
        return vec3<u32>(x, 0u);
    }
    var shift = length - bits;
    var m = vz_u64_shr(x, shift);
    let rest = vz_u64_sub(x, vz_u64_shl(m, shift));
    let half = vz_u64_shl(vec2<u32>(1u, 0u), shift - 1u);
    let above = vz_u64_ge(rest, half) && any(rest != half);
    let tie = all(rest == half);
    if (above || (tie && (m.x & 1u) == 1u)) {
        m = vz_u64_add(m, vec2<u32>(1u, 0u));
        if (vz_u64_bit_length(m) > bits) {
            m = vz_u64_shr(m, 1u);
            shift = shift + 1u;
        }
    }
    return vec3<u32>(m, shift);
}

// The u64 x rounded to the nearest f32, ties to even (what Rust's `x as f32` does).
fn vz_u64_to_f32(x: vec2<u32>) -> f32 {
    let r = vz_u64_round(x, 24u);
    return ldexp(f32(r.x), i32(r.z)); // r.x < 2^24 converts exactly; ldexp is exact here
}

// ---------------------------------------------------------------------------------------
// Radical inverse and scrambling (src/qmc/radical_inverse.rs, src/qmc/scramble.rs)
// ---------------------------------------------------------------------------------------

// vzorek::qmc::radical_inverse(base, index) for a u32 index: floor(Φ_base(index) · 2^32),
// exactly. With index = Σ a_j b^j (n digits), Φ = R / b^n, R = the digits reversed; R < b^n ≤
// b · index < 2^64, so both fit 64 bits, and vz_fraction_div divides exactly. Base 2 is the bit
// reversal; bases 0 and 1 give 0.
fn vz_radical_inverse(base: u32, index: u32) -> u32 {
    if (base < 2u) {
        return 0u;
    }
    if (base == 2u) {
        return reverseBits(index);
    }
    var reversed = vec2<u32>(0u, 0u);
    var power = vec2<u32>(1u, 0u);
    var rest = index;
    let b = vec2<u32>(base, 0u);
    while (rest != 0u) {
        let next = rest / base;
        let digit = rest - next * base;
        reversed = vz_u64_add(vz_u64_mul(reversed, b), vec2<u32>(digit, 0u));
        power = vz_u64_mul(power, b);
        rest = next;
    }
    return vz_fraction_div(reversed, power);
}

// C. Wellons' lowbias32 (the crate's mix32).
fn vz_mix32(x0: u32) -> u32 {
    var x = x0;
    x = x ^ (x >> 16u);
    x = x * 0x7feb352du;
    x = x ^ (x >> 15u);
    x = x * 0x846ca68bu;
    x = x ^ (x >> 16u);
    return x;
}

// vzorek::qmc::owen_scramble_reversed: the Laine–Karras permutation (bit k of the result
// depends on the seed and bits 0..k of v only), with the crate's even multipliers.
fn vz_owen_scramble_reversed(v0: u32, seed: u32) -> u32 {
    var v = v0;
    v = v ^ (v * 0x745ef2acu);
    v = v + seed;
    v = v * ((seed >> 16u) | 1u);
    v = v ^ (v * 0x4d4f172cu);
    v = v ^ (v * 0xa9190b34u);
    return v;
}

// vzorek::qmc::owen_scramble_base2: reverse(LK(reverse(x), mix32(seed))).
fn vz_owen_scramble_base2(x: u32, seed: u32) -> u32 {
    return reverseBits(vz_owen_scramble_reversed(reverseBits(x), vz_mix32(seed)));
}

// ---------------------------------------------------------------------------------------
// Sobol points (src/sampler/sobol.rs)
// ---------------------------------------------------------------------------------------

// ⊕ over the index bits j ⊇ i at every bit position i: the reversed second coordinate.
fn vz_superset_xor(index: u32) -> u32 {
    var d = index;
    d = d ^ ((d >> 1u) & 0x55555555u);
    d = d ^ ((d >> 2u) & 0x33333333u);
    d = d ^ ((d >> 4u) & 0x0f0f0f0fu);
    d = d ^ ((d >> 8u) & 0x00ff00ffu);
    d = d ^ ((d >> 16u) & 0x0000ffffu);
    return d;
}

// Reversed direction numbers of Sobol dimensions 2 and 3 (Joe–Kuo new-joe-kuo-6.21201, d = 3,
// 4), entry k for index bit k: reverse(v_k · 2^32).
const VZ_SOBOL_REVERSED_2 = array<u32, 32>(
    0x00000001u, 0x00000003u, 0x00000006u, 0x00000009u, 0x00000017u, 0x0000003au, 0x00000071u,
    0x000000a3u, 0x00000116u, 0x00000339u, 0x00000677u, 0x000009aau, 0x00001601u, 0x00003903u,
    0x00007706u, 0x0000aa09u, 0x00010117u, 0x0003033au, 0x00060671u, 0x000909a3u, 0x00171616u,
    0x003a3939u, 0x00717777u, 0x00a3aaaau, 0x01170001u, 0x033a0003u, 0x06710006u, 0x09a30009u,
    0x16160017u, 0x3939003au, 0x77770071u, 0xaaaa00a3u);
const VZ_SOBOL_REVERSED_3 = array<u32, 32>(
    0x00000001u, 0x00000003u, 0x00000004u, 0x0000000au, 0x0000001fu, 0x0000002eu, 0x00000045u,
    0x000000c9u, 0x0000011bu, 0x000002a4u, 0x0000079au, 0x00000b67u, 0x0000101eu, 0x0000302du,
    0x00004041u, 0x0000a0c3u, 0x0001f104u, 0x0002e28au, 0x000457dfu, 0x000c9baeu, 0x0011a105u,
    0x002a7289u, 0x0079e7dbu, 0x00b6dba4u, 0x0100011au, 0x030002a7u, 0x0400079eu, 0x0a000b6du,
    0x1f001001u, 0x2e003003u, 0x45004004u, 0xc900a00au);

// The reversed coordinates (reverse(x_0), reverse(x_1)) of the Sobol index reverse(r).
fn vz_sobol_reversed_01(r: u32) -> vec2<u32> {
    let index = reverseBits(r);
    return vec2<u32>(index, vz_superset_xor(index));
}

// The reversed coordinates (reverse(x_2), reverse(x_3)) of the Sobol index reverse(r): the XOR
// of the direction numbers of the set index bits.
fn vz_sobol_reversed_23(r: u32) -> vec2<u32> {
    var low = 0u;
    var high = 0u;
    var bits = r;
    while (bits != 0u) {
        let k = 31u - firstTrailingBit(bits); // bit t of r is index bit 31 − t
        low = low ^ VZ_SOBOL_REVERSED_2[k];
        high = high ^ VZ_SOBOL_REVERSED_3[k];
        bits = bits & (bits - 1u);
    }
    return vec2<u32>(low, high);
}

// vzorek::sampler::sobol_2d: the unscrambled point `index` of Sobol dimensions 0–1.
fn vz_sobol_2d(index: u32) -> vec2<u32> {
    return vec2<u32>(reverseBits(index), reverseBits(vz_superset_xor(index)));
}

// vzorek::sampler::sobol_4d: the unscrambled point `index` of Sobol dimensions 0–3.
fn vz_sobol_4d(index: u32) -> vec4<u32> {
    let r = reverseBits(index);
    let b = vz_sobol_reversed_23(r);
    return vec4<u32>(vz_sobol_2d(index), reverseBits(b.x), reverseBits(b.y));
}

// ---------------------------------------------------------------------------------------
// The samplers' hashing (src/sampler/hash.rs)
// ---------------------------------------------------------------------------------------

const VZ_GOLDEN: u32 = 0x9e3779b9u;
const VZ_SALT_INDEPENDENT: u32 = 0x1d8e4e27u;
const VZ_SALT_SOBOL: u32 = 0x510e527fu;
const VZ_SALT_SOBOL_COORDINATES: u32 = 0x9b05688cu;
const VZ_SALT_ZSOBOL: u32 = 0x8a91f2c3u;

fn vz_rotate_left(x: u32, k: u32) -> u32 {
    return (x << (k & 31u)) | (x >> ((32u - k) & 31u));
}

fn vz_rotate_right(x: u32, k: u32) -> u32 {
    return (x >> (k & 31u)) | (x << ((32u - k) & 31u));
}

// fold_seed(seed, salt) = mix32(mix32(hi ⊕ salt) ⊕ lo); seed.x = low 32 bits, seed.y = high.
fn vz_fold_seed(seed: vec2<u32>, salt: u32) -> u32 {
    return vz_mix32(vz_mix32(seed.y ^ salt) ^ seed.x);
}

// pixel_key(s, pixel) = mix32(s ⊕ x ⊕ rotl(y, 16)).
fn vz_pixel_key(pattern_seed: u32, pixel: vec2<u32>) -> u32 {
    return vz_mix32(pattern_seed ^ pixel.x ^ vz_rotate_left(pixel.y, 16u));
}

// sample_key(k, index) = mix32(k ⊕ mix32(index)).
fn vz_sample_key(key: u32, index: u32) -> u32 {
    return vz_mix32(key ^ vz_mix32(index));
}

// dimension_hash(k, d) = mix32(k + d · 0x9e3779b9).
fn vz_dimension_hash(key: u32, dimension: u32) -> u32 {
    return vz_mix32(key + dimension * VZ_GOLDEN);
}

// Two reversed coordinates Owen-scrambled with seeds a, b and reversed back.
fn vz_scramble_pair(pair: vec2<u32>, a: u32, b: u32) -> vec2<u32> {
    return vec2<u32>(
        reverseBits(vz_owen_scramble_reversed(pair.x, a)),
        reverseBits(vz_owen_scramble_reversed(pair.y, b)));
}

// ---------------------------------------------------------------------------------------
// Independent (src/sampler/independent.rs): Independent::new(_, seed) at (pixel, index),
// the value(s) at `dimension` — what `sample_1d_bits` / `_2d_bits` / `_4d_bits` return.
// ---------------------------------------------------------------------------------------

fn vz_independent_key(seed: vec2<u32>, pixel: vec2<u32>, index: u32) -> u32 {
    return vz_sample_key(vz_pixel_key(vz_fold_seed(seed, VZ_SALT_INDEPENDENT), pixel), index);
}

// The values at `dimension` from the key q = vz_independent_key(seed, pixel, index).
fn vz_independent_keyed_1d_bits(q: u32, dimension: u32) -> u32 {
    return vz_dimension_hash(q, dimension);
}

fn vz_independent_keyed_2d_bits(q: u32, dimension: u32) -> vec2<u32> {
    return vec2<u32>(vz_dimension_hash(q, dimension), vz_dimension_hash(q, dimension + 1u));
}

fn vz_independent_keyed_4d_bits(q: u32, dimension: u32) -> vec4<u32> {
    return vec4<u32>(
        vz_dimension_hash(q, dimension), vz_dimension_hash(q, dimension + 1u),
        vz_dimension_hash(q, dimension + 2u), vz_dimension_hash(q, dimension + 3u));
}

fn vz_independent_1d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> u32 {
    return vz_independent_keyed_1d_bits(vz_independent_key(seed, pixel, index), dimension);
}

fn vz_independent_2d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> vec2<u32> {
    return vz_independent_keyed_2d_bits(vz_independent_key(seed, pixel, index), dimension);
}

fn vz_independent_4d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> vec4<u32> {
    return vz_independent_keyed_4d_bits(vz_independent_key(seed, pixel, index), dimension);
}

// ---------------------------------------------------------------------------------------
// Sobol (src/sampler/sobol.rs): padded, Owen-scrambled; Sobol::new(_, seed) at (pixel, index).
// ---------------------------------------------------------------------------------------

// The per-(pixel, index) key (k, rev(index)).
fn vz_sobol_key(seed: vec2<u32>, pixel: vec2<u32>, index: u32) -> vec2<u32> {
    return vec2<u32>(vz_pixel_key(vz_fold_seed(seed, VZ_SALT_SOBOL), pixel), reverseBits(index));
}

// The request at `dimension`: (r = LK(rev(index), h), g = h ⊕ 0x9b05688c).
fn vz_sobol_request(key: vec2<u32>, dimension: u32) -> vec2<u32> {
    let h = vz_dimension_hash(key.x, dimension);
    return vec2<u32>(vz_owen_scramble_reversed(key.y, h), h ^ VZ_SALT_SOBOL_COORDINATES);
}

// The values at `dimension` from the key vz_sobol_key(seed, pixel, index).
fn vz_sobol_keyed_1d_bits(key: vec2<u32>, dimension: u32) -> u32 {
    let rg = vz_sobol_request(key, dimension);
    return reverseBits(vz_owen_scramble_reversed(reverseBits(rg.x), rg.y));
}

fn vz_sobol_keyed_2d_bits(key: vec2<u32>, dimension: u32) -> vec2<u32> {
    let rg = vz_sobol_request(key, dimension);
    return vz_scramble_pair(vz_sobol_reversed_01(rg.x), rg.y, vz_rotate_right(rg.y, 8u));
}

fn vz_sobol_keyed_4d_bits(key: vec2<u32>, dimension: u32) -> vec4<u32> {
    let rg = vz_sobol_request(key, dimension);
    let g = rg.y;
    let a = vz_scramble_pair(vz_sobol_reversed_01(rg.x), g, vz_rotate_right(g, 8u));
    let b = vz_scramble_pair(vz_sobol_reversed_23(rg.x), vz_rotate_right(g, 16u), vz_rotate_right(g, 24u));
    return vec4<u32>(a, b);
}

fn vz_sobol_1d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> u32 {
    return vz_sobol_keyed_1d_bits(vz_sobol_key(seed, pixel, index), dimension);
}

// Conformance: = Sobol::new(_, seed) at (pixel, index), the 2D value drawn at `dimension`.
fn vz_sobol_2d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> vec2<u32> {
    return vz_sobol_keyed_2d_bits(vz_sobol_key(seed, pixel, index), dimension);
}

fn vz_sobol_4d_bits(seed: vec2<u32>, pixel: vec2<u32>, index: u32, dimension: u32) -> vec4<u32> {
    return vz_sobol_keyed_4d_bits(vz_sobol_key(seed, pixel, index), dimension);
}

// ---------------------------------------------------------------------------------------
// ZSobol (src/sampler/zsobol.rs): Morton-ordered Sobol with blue-noise error.
// ---------------------------------------------------------------------------------------

// ZSobolPattern's parameters: the folded seed σ, M = ⌈log2 spp⌉, the tile's log2 r and the
// digit marks of the index scramble.
struct VzZSobol {
    seed: u32,
    log2_samples: u32,
    log2_tile: u32,
    digit_marks: u32,
}

// The lower bit of each Morton digit in rev(z << M | s): positions 30 − M − 2i, i < r.
fn vz_zsobol_digit_marks(r: u32, m: u32) -> u32 {
    var marks = 0u;
    for (var i = 0u; i < r; i = i + 1u) {
        marks = marks | (1u << (30u - m - 2u * i));
    }
    return marks;
}

// ZSobolPattern::with_log2_tile(samples_per_pixel, seed, log2_tile) for a valid input
// (samples_per_pixel ≥ 1, log2_tile ≤ 16; the CPU constructor rejects the others).
fn vz_zsobol(seed: vec2<u32>, samples_per_pixel: u32, log2_tile: u32) -> VzZSobol {
    let m = 32u - countLeadingZeros(max(samples_per_pixel, 1u) - 1u);
    let r = min(log2_tile, (32u - m) / 2u);
    return VzZSobol(vz_fold_seed(seed, VZ_SALT_ZSOBOL), m, r, vz_zsobol_digit_marks(r, m));
}

// ZSobol::new(samples_per_pixel, seed): tiles of 2^8 pixels.
fn vz_zsobol_default(seed: vec2<u32>, samples_per_pixel: u32) -> VzZSobol {
    return vz_zsobol(seed, samples_per_pixel, 8u);
}

// `>>` that gives 0 for a shift of 32 or more (Rust's checked_shr(..).unwrap_or(0)).
fn vz_shr_or_zero(x: u32, k: u32) -> u32 {
    return select(x >> (k & 31u), 0u, k >= 32u);
}

// `<<` that gives 0 for a shift of 32 or more.
fn vz_shl_or_zero(x: u32, k: u32) -> u32 {
    return select(x << (k & 31u), 0u, k >= 32u);
}

// The key (tile-and-round key k = κ ⊕ mix32(q), reversed index rev(z << M | s)).
fn vz_zsobol_key(p: VzZSobol, pixel: vec2<u32>, index: u32) -> vec2<u32> {
    let r = p.log2_tile;
    let m = p.log2_samples;
    let tile = vec2<u32>(pixel.x >> r, pixel.y >> r);
    let local_mask = (1u << r) - 1u;
    let round = vz_shr_or_zero(index, m);
    let sample_mask = select(0xffffffffu >> ((32u - m) & 31u), 0u, m == 0u);
    let sample = index & sample_mask;
    let morton = vz_morton_2d(pixel.x & local_mask, pixel.y & local_mask);
    return vec2<u32>(
        vz_pixel_key(p.seed, tile) ^ vz_mix32(round),
        reverseBits(vz_shl_or_zero(morton, m) | sample));
}

fn vz_spread_bits(v0: u32) -> u32 {
    var v = v0 & 0xffffu;
    v = (v | (v << 8u)) & 0x00ff00ffu;
    v = (v | (v << 4u)) & 0x0f0f0f0fu;
    v = (v | (v << 2u)) & 0x33333333u;
    return (v | (v << 1u)) & 0x55555555u;
}

// Interleaves the low 16 bits of x (even bits) and y (odd bits).
fn vz_morton_2d(x: u32, y: u32) -> u32 {
    return vz_spread_bits(x) | (vz_spread_bits(y) << 1u);
}

// The nested base-4 scramble of a reversed index (owen_scramble_reversed_base4 in
// src/sampler/zsobol.rs): the Laine–Karras steps with a digit-coupling step after the first
// and the third, on the digits marked in `digits`.
fn vz_owen_scramble_reversed_base4(v0: u32, seed: u32, digits: u32) -> u32 {
    var v = v0;
    v = v ^ (v * 0x745ef2acu);
    v = v ^ ((v >> 1u) & (v << 1u) & digits);
    v = v + seed;
    v = v * ((seed >> 16u) | 1u);
    v = v ^ ((v >> 1u) & (v << 1u) & digits);
    v = v ^ (v * 0x4d4f172cu);
    v = v ^ (v * 0xa9190b34u);
    return v;
}

fn vz_zsobol_request(p: VzZSobol, key: vec2<u32>, dimension: u32) -> vec2<u32> {
    let h = vz_dimension_hash(key.x, dimension);
    return vec2<u32>(
        vz_owen_scramble_reversed_base4(key.y, h, p.digit_marks),
        h ^ VZ_SALT_SOBOL_COORDINATES);
}

// The values at `dimension` from the key vz_zsobol_key(p, pixel, index).
fn vz_zsobol_keyed_1d_bits(p: VzZSobol, key: vec2<u32>, dimension: u32) -> u32 {
    let rg = vz_zsobol_request(p, key, dimension);
    return reverseBits(vz_owen_scramble_reversed(reverseBits(rg.x), rg.y));
}

fn vz_zsobol_keyed_2d_bits(p: VzZSobol, key: vec2<u32>, dimension: u32) -> vec2<u32> {
    let rg = vz_zsobol_request(p, key, dimension);
    return vz_scramble_pair(vz_sobol_reversed_01(rg.x), rg.y, vz_rotate_right(rg.y, 8u));
}

fn vz_zsobol_keyed_4d_bits(p: VzZSobol, key: vec2<u32>, dimension: u32) -> vec4<u32> {
    let rg = vz_zsobol_request(p, key, dimension);
    let g = rg.y;
    let a = vz_scramble_pair(vz_sobol_reversed_01(rg.x), g, vz_rotate_right(g, 8u));
    let b = vz_scramble_pair(vz_sobol_reversed_23(rg.x), vz_rotate_right(g, 16u), vz_rotate_right(g, 24u));
    return vec4<u32>(a, b);
}

fn vz_zsobol_1d_bits(p: VzZSobol, pixel: vec2<u32>, index: u32, dimension: u32) -> u32 {
    return vz_zsobol_keyed_1d_bits(p, vz_zsobol_key(p, pixel, index), dimension);
}

fn vz_zsobol_2d_bits(p: VzZSobol, pixel: vec2<u32>, index: u32, dimension: u32) -> vec2<u32> {
    return vz_zsobol_keyed_2d_bits(p, vz_zsobol_key(p, pixel, index), dimension);
}

fn vz_zsobol_4d_bits(p: VzZSobol, pixel: vec2<u32>, index: u32, dimension: u32) -> vec4<u32> {
    return vz_zsobol_keyed_4d_bits(p, vz_zsobol_key(p, pixel, index), dimension);
}

// ---------------------------------------------------------------------------------------
// Streams (src/sampler/stream.rs): the samplers as a renderer consumes them, like
// `Sampler`: start at (pixel, index) with dimension 0; each next_1d takes one dimension,
// next_2d two, next_4d four. The key is derived once per start.
// ---------------------------------------------------------------------------------------

struct VzIndependentStream {
    key: u32,
    dimension: u32,
}

// Independent::new(_, seed), start_pixel_sample(pixel, index).
fn vz_independent_stream(seed: vec2<u32>, pixel: vec2<u32>, index: u32) -> VzIndependentStream {
    return VzIndependentStream(vz_independent_key(seed, pixel, index), 0u);
}

fn vz_independent_next_bits(s: ptr<function, VzIndependentStream>) -> u32 {
    let bits = vz_independent_keyed_1d_bits((*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 1u;
    return bits;
}

fn vz_independent_next_2d_bits(s: ptr<function, VzIndependentStream>) -> vec2<u32> {
    let bits = vz_independent_keyed_2d_bits((*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 2u;
    return bits;
}

fn vz_independent_next_4d_bits(s: ptr<function, VzIndependentStream>) -> vec4<u32> {
    let bits = vz_independent_keyed_4d_bits((*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 4u;
    return bits;
}

fn vz_independent_next_1d(s: ptr<function, VzIndependentStream>) -> f32 {
    return vz_to_f32(vz_independent_next_bits(s));
}

fn vz_independent_next_2d(s: ptr<function, VzIndependentStream>) -> vec2<f32> {
    return vz_to_f32_2(vz_independent_next_2d_bits(s));
}

fn vz_independent_next_4d(s: ptr<function, VzIndependentStream>) -> vec4<f32> {
    return vz_to_f32_4(vz_independent_next_4d_bits(s));
}

struct VzSobolStream {
    key: vec2<u32>,
    dimension: u32,
}

// Sobol::new(_, seed), start_pixel_sample(pixel, index).
fn vz_sobol_stream(seed: vec2<u32>, pixel: vec2<u32>, index: u32) -> VzSobolStream {
    return VzSobolStream(vz_sobol_key(seed, pixel, index), 0u);
}

fn vz_sobol_next_bits(s: ptr<function, VzSobolStream>) -> u32 {
    let bits = vz_sobol_keyed_1d_bits((*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 1u;
    return bits;
}

fn vz_sobol_next_2d_bits(s: ptr<function, VzSobolStream>) -> vec2<u32> {
    let bits = vz_sobol_keyed_2d_bits((*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 2u;
    return bits;
}

fn vz_sobol_next_4d_bits(s: ptr<function, VzSobolStream>) -> vec4<u32> {
    let bits = vz_sobol_keyed_4d_bits((*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 4u;
    return bits;
}

fn vz_sobol_next_1d(s: ptr<function, VzSobolStream>) -> f32 {
    return vz_to_f32(vz_sobol_next_bits(s));
}

fn vz_sobol_next_2d(s: ptr<function, VzSobolStream>) -> vec2<f32> {
    return vz_to_f32_2(vz_sobol_next_2d_bits(s));
}

fn vz_sobol_next_4d(s: ptr<function, VzSobolStream>) -> vec4<f32> {
    return vz_to_f32_4(vz_sobol_next_4d_bits(s));
}

struct VzZSobolStream {
    params: VzZSobol,
    key: vec2<u32>,
    dimension: u32,
}

// ZSobol (parameters from vz_zsobol / vz_zsobol_default), start_pixel_sample(pixel, index).
fn vz_zsobol_stream(p: VzZSobol, pixel: vec2<u32>, index: u32) -> VzZSobolStream {
    return VzZSobolStream(p, vz_zsobol_key(p, pixel, index), 0u);
}

fn vz_zsobol_next_bits(s: ptr<function, VzZSobolStream>) -> u32 {
    let bits = vz_zsobol_keyed_1d_bits((*s).params, (*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 1u;
    return bits;
}

fn vz_zsobol_next_2d_bits(s: ptr<function, VzZSobolStream>) -> vec2<u32> {
    let bits = vz_zsobol_keyed_2d_bits((*s).params, (*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 2u;
    return bits;
}

fn vz_zsobol_next_4d_bits(s: ptr<function, VzZSobolStream>) -> vec4<u32> {
    let bits = vz_zsobol_keyed_4d_bits((*s).params, (*s).key, (*s).dimension);
    (*s).dimension = (*s).dimension + 4u;
    return bits;
}

fn vz_zsobol_next_1d(s: ptr<function, VzZSobolStream>) -> f32 {
    return vz_to_f32(vz_zsobol_next_bits(s));
}

fn vz_zsobol_next_2d(s: ptr<function, VzZSobolStream>) -> vec2<f32> {
    return vz_to_f32_2(vz_zsobol_next_2d_bits(s));
}

fn vz_zsobol_next_4d(s: ptr<function, VzZSobolStream>) -> vec4<f32> {
    return vz_to_f32_4(vz_zsobol_next_4d_bits(s));
}

// ---------------------------------------------------------------------------------------
// PCG32 (src/rng.rs): XSH-RR 64/32, O'Neill 2014; 64-bit state as vec2<u32>.
// ---------------------------------------------------------------------------------------

struct VzPcg32 {
    state: vec2<u32>,
    inc: vec2<u32>,
}

// 6364136223846793005
const VZ_PCG_MULTIPLIER = vec2<u32>(0x4c957f2du, 0x5851f42du);

// Pcg32::new(seed, stream), like the reference pcg32_srandom_r.
fn vz_pcg32_new(seed: vec2<u32>, stream: vec2<u32>) -> VzPcg32 {
    let inc = vec2<u32>((stream.x << 1u) | 1u, (stream.y << 1u) | (stream.x >> 31u));
    var state = inc; // 0 · MULTIPLIER + inc
    state = vz_u64_add(state, seed);
    state = vz_u64_add(vz_u64_mul(state, VZ_PCG_MULTIPLIER), inc);
    return VzPcg32(state, inc);
}

// Pcg32::from_seed(seed): the default stream 0xda3e39cb94b95bdb >> 1.
fn vz_pcg32_from_seed(seed: vec2<u32>) -> VzPcg32 {
    return vz_pcg32_new(seed, vec2<u32>(0xca5cadedu, 0x6d1f1ce5u));
}

// Pcg32::next_u32.
fn vz_pcg32_next_u32(rng: ptr<function, VzPcg32>) -> u32 {
    let old = (*rng).state;
    (*rng).state = vz_u64_add(vz_u64_mul(old, VZ_PCG_MULTIPLIER), (*rng).inc);
    // ((old >> 18) ^ old) >> 27, low 32 bits
    let s = vec2<u32>(old.x ^ ((old.x >> 18u) | (old.y << 14u)), old.y ^ (old.y >> 18u));
    let xorshifted = (s.x >> 27u) | (s.y << 5u);
    return vz_rotate_right(xorshifted, old.y >> 27u);
}

// Pcg32::next_f32: to_f32(next_u32()).
fn vz_pcg32_next_f32(rng: ptr<function, VzPcg32>) -> f32 {
    return vz_to_f32(vz_pcg32_next_u32(rng));
}

// Pcg32::advance(delta): delta steps in O(log delta) (F. Brown 1994).
fn vz_pcg32_advance(rng: ptr<function, VzPcg32>, delta: vec2<u32>) {
    var acc_mult = vec2<u32>(1u, 0u);
    var acc_plus = vec2<u32>(0u, 0u);
    var cur_mult = VZ_PCG_MULTIPLIER;
    var cur_plus = (*rng).inc;
    var d = delta;
    while (d.x != 0u || d.y != 0u) {
        if ((d.x & 1u) != 0u) {
            acc_mult = vz_u64_mul(acc_mult, cur_mult);
            acc_plus = vz_u64_add(vz_u64_mul(acc_plus, cur_mult), cur_plus);
        }
        cur_plus = vz_u64_mul(vz_u64_add(cur_mult, vec2<u32>(1u, 0u)), cur_plus);
        cur_mult = vz_u64_mul(cur_mult, cur_mult);
        d = vec2<u32>((d.x >> 1u) | (d.y << 31u), d.y >> 1u);
    }
    (*rng).state = vz_u64_add(vz_u64_mul(acc_mult, (*rng).state), acc_plus);
}

// ---------------------------------------------------------------------------------------
// Float warps (src/warp/, src/microfacet/visible.rs): ports, not bit-identical.
//
// WGSL's accuracy rules (WGSL spec §"Floating Point Accuracy"): +, −, × are correctly
// rounded; x / y is within 2.5 ULP; sqrt is inherited from 1 / inverseSqrt (2 ULP, then the
// division); sin and cos are within an *absolute* 2^-11 on [−π, π] and unspecified outside.
// So every angle here is reduced into [−π, π] before sin/cos, and the per-component error of
// a point r·(cos φ, sin φ) is at most r · 2^-11 plus a few ULP: the parity test allows 2^-10
// for the disk, hemisphere and sphere warps (see gpu/README.md). FMA contraction is allowed
// in WGSL, which only moves results by an ULP or so, inside the same bound.
// ---------------------------------------------------------------------------------------

const VZ_PI: f32 = 3.14159265358979;
const VZ_TWO_PI: f32 = 6.28318530717959;
const VZ_FRAC_PI_2: f32 = 1.57079632679490;
const VZ_FRAC_PI_4: f32 = 0.785398163397448;
// 1 − 2^-21, the largest radius the crate's disk warps return.
const VZ_RADIUS_MAX: f32 = 0.99999952;

// (cos 2πt, sin 2πt) for t in [0, 1), with the angle reduced into [−π, π) (t − 1 is exact for
// t ≥ ½, Sterbenz), where WGSL bounds sin and cos.
fn vz_unit_circle_point(t: f32) -> vec2<f32> {
    let turn = select(t, t - 1.0, t >= 0.5);
    let phi = VZ_TWO_PI * turn;
    return vec2<f32>(cos(phi), sin(phi));
}

// vzorek::warp::sample_uniform_disk_polar: θ = 2πu₁, r = √u₂.
fn vz_sample_uniform_disk_polar(u0: vec2<f32>) -> vec2<f32> {
    let u = vz_clamp_unit_2(u0);
    let r = min(sqrt(u.y), VZ_RADIUS_MAX);
    return vz_unit_circle_point(u.x) * r;
}

// The concentric map's signed radius and angle (φ in [−π/4, 3π/4], inside [−π, π]).
fn vz_concentric_radius_angle(u0: vec2<f32>) -> vec2<f32> {
    let u = vz_clamp_unit_2(u0);
    let a = 2.0 * u.x - 1.0;
    let b = 2.0 * u.y - 1.0;
    if (a == 0.0 && b == 0.0) {
        return vec2<f32>(0.0, 0.0);
    }
    var r: f32;
    var phi: f32;
    if (abs(a) > abs(b)) {
        r = a;
        phi = VZ_FRAC_PI_4 * (b / a);
    } else {
        r = b;
        phi = VZ_FRAC_PI_2 - VZ_FRAC_PI_4 * (a / b);
    }
    return vec2<f32>(clamp(r, -VZ_RADIUS_MAX, VZ_RADIUS_MAX), phi);
}

// vzorek::warp::sample_uniform_disk_concentric (Shirley and Chiu 1997).
fn vz_sample_uniform_disk_concentric(u: vec2<f32>) -> vec2<f32> {
    let rp = vz_concentric_radius_angle(u);
    return vec2<f32>(cos(rp.y), sin(rp.y)) * rp.x;
}

// vzorek::warp::sample_cosine_hemisphere (Malley's method over the concentric disk); +z up.
fn vz_sample_cosine_hemisphere(u: vec2<f32>) -> vec3<f32> {
    let rp = vz_concentric_radius_angle(u);
    let radius = abs(rp.x);
    let z = sqrt((1.0 - radius) * (1.0 + radius));
    return vec3<f32>(rp.x * cos(rp.y), rp.x * sin(rp.y), z);
}

// vzorek::warp::sample_uniform_sphere: cos θ = 1 − 2u₁, φ = 2πu₂.
fn vz_sample_uniform_sphere(u0: vec2<f32>) -> vec3<f32> {
    let u = vz_clamp_unit_2(u0);
    let cos_theta = 1.0 - 2.0 * u.x;
    let sin_theta = 2.0 * sqrt(u.x * (1.0 - u.x));
    let ring = vz_unit_circle_point(u.y) * sin_theta;
    return vec3<f32>(ring, cos_theta);
}

// vzorek::microfacet::Ggx::sample_visible_normal (Dupuy and Benyoub 2023, the spherical cap
// form of Heitz 2018's VNDF): φ = 2πu₁, c_z = 1 − u₂(1 + v_z), n = v + c, h = normalize(S n),
// with v = S wo / |S wo|, S = diag(αx, αy, 1). `wo` below the horizon is raised to it; a zero
// wo counts as +z. The error is the trig error 2^-11 of c, amplified by |S| / |S n| through the
// normalisation (the parity test's per-sample bound, gpu/README.md).
fn vz_ggx_sample_visible_normal(alpha: vec2<f32>, wo0: vec3<f32>, u0: vec2<f32>) -> vec3<f32> {
    var wo = vec3<f32>(wo0.xy, max(wo0.z, 0.0));
    let wo_length = length(wo);
    if (!(wo_length > 0.0)) {
        wo = vec3<f32>(0.0, 0.0, 1.0);
    } else {
        wo = wo / wo_length;
    }
    let stretched = normalize(vec3<f32>(alpha * wo.xy, wo.z));
    let u = vz_clamp_unit_2(u0);
    let height = 1.0 + stretched.z;
    let t = u.y * height;
    let sin_theta = sqrt(max(t * (2.0 - t), 0.0));
    let ring = vz_unit_circle_point(u.x) * sin_theta;
    let nz = (height - t);
    let n = vec3<f32>(ring + stretched.xy, max(nz, 0.0));
    let h = vec3<f32>(alpha * n.xy, n.z);
    let h_length = length(h);
    if (h_length > 0.0) {
        let hn = h / h_length;
        if (hn.z > 0.0 && dot(wo, hn) > 1.0e-6) {
            return hn;
        }
    }
    // The cap's top c = +z, as the CPU does where v + c cancels to noise.
    return normalize(vec3<f32>(alpha * stretched.xy, stretched.z + 1.0));
}
