// Sampling an environment map from JavaScript with vzorek's wasm module: a 16 × 8
// latitude-longitude map (sky, dark ground, one very bright sun pixel), importance-sampled
// with Halton points, estimating ∫ L dω over the sphere.
//
//   (cd examples/wasm && cargo build --release --target wasm32-unknown-unknown --features envmap)
//   node examples/wasm/envmap-example.mjs examples/wasm/target/wasm32-unknown-unknown/release/vzorek_wasm.wasm
import { readFileSync } from "node:fs";

const { instance } = await WebAssembly.instantiate(readFileSync(process.argv[2]), {});
const vz = instance.exports;
const [width, height, sun] = [16, 8, 2 * 16 + 5]; // the sun is pixel (column 5, row 2)

// Fill the module's pixel buffer in place (row-major, row 0 at the +z pole) and build.
const luminance = new Float32Array(vz.memory.buffer, vz.vzorek_envmap_pixels(), width * height);
luminance.forEach((_, p) => (luminance[p] = Math.floor(p / width) < height / 2 ? 1.0 : 0.05));
luminance[sun] = 5000;
const status = vz.vzorek_envmap_build(width, height);
if (status !== 0) throw new Error(`vzorek_envmap_build failed with code ${status}`);

// Each sample: a direction in out[0..3], its pixel in out[3], and its pdf per steradian.
const samples = 1024;
let estimate = 0;
let sunHits = 0;
for (let i = 0; i < samples; i++) {
  const pdf = vz.vzorek_envmap_sample(vz.vzorek_halton(0, i), vz.vzorek_halton(1, i));
  const [x, y, z, pixel] = new Float32Array(vz.memory.buffer, vz.vzorek_out(), 4);
  if (Math.abs(Math.hypot(x, y, z) - 1) > 1e-5) throw new Error("not a unit direction");
  estimate += luminance[pixel] / pdf / samples;
  sunHits += pixel === sun ? 1 : 0;
}

// The exact value: Σ L · Ω over pixels, Ω(row) = (2π/W)(cos θ_row − cos θ_row+1).
let exact = 0;
let sunShare = 0;
luminance.forEach((value, p) => {
  const row = Math.floor(p / width);
  const solidAngle =
    ((2 * Math.PI) / width) * (Math.cos((Math.PI * row) / height) - Math.cos((Math.PI * (row + 1)) / height));
  exact += value * solidAngle;
  if (p === sun) sunShare = value * solidAngle;
});
sunShare /= exact;

console.log(`∫ L dω ≈ ${estimate.toFixed(4)} from ${samples} samples; exact ${exact.toFixed(4)}`);
console.log(`the sun pixel drew ${((100 * sunHits) / samples).toFixed(1)} % of the samples ` +
  `(its share of the energy: ${(100 * sunShare).toFixed(1)} %)`);
// Sampling a piecewise-constant map in proportion to L·Ω has zero variance: every
// L / pdf equals the integral, up to f32 rounding.
if (Math.abs(estimate - exact) > 1e-4 * exact) throw new Error("estimate is off");
