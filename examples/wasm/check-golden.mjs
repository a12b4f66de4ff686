// The wasm32 half of vzorek's cross-target check: loads a vzorek-wasm module built with
// feature `golden`, recomputes every golden vector inside it and compares the bits with
// tests/golden/vectors.txt; then replays the module's C-ABI exports (Halton, cosine
// hemisphere, Discrete1D) from JS over the stored inputs and compares those bits too, so
// the f32 round trip through the JS boundary is covered. Exits 1 on the first difference.
//
//   node examples/wasm/check-golden.mjs path/to/vzorek_wasm.wasm [tests/golden/vectors.txt]
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";

const wasmPath = process.argv[2];
const storedPath =
  process.argv[3] ?? fileURLToPath(new URL("../../tests/golden/vectors.txt", import.meta.url));
if (!wasmPath) {
  console.error("usage: node check-golden.mjs module.wasm [vectors.txt]");
  process.exit(2);
}

const stored = [];
readFileSync(storedPath, "utf8")
  .split("\n")
  .forEach((raw, i) => {
    const text = raw.trim();
    if (text === "" || text.startsWith("#")) return;
    const match = /^(\S+) 0x([0-9a-f]{8})$/.exec(text);
    if (!match) throw new Error(`${storedPath}:${i + 1}: malformed line \`${text}\``);
    stored.push({ line: i + 1, name: match[1], bits: parseInt(match[2], 16) >>> 0 });
  });

const module = new WebAssembly.Module(readFileSync(wasmPath));
const imports = WebAssembly.Module.imports(module).map((i) => `${i.module}.${i.name}`);
if (imports.join() !== "vzorek_golden.golden_value") {
  console.error(`unexpected imports: ${imports.join(", ")}`);
  process.exit(1);
}

const hex = (bits) => "0x" + bits.toString(16).padStart(8, "0");
const decoder = new TextDecoder();
let memory;
let index = 0;
let firstError = null;
const instance = new WebAssembly.Instance(module, {
  vzorek_golden: {
    golden_value(namePtr, nameLen, bits) {
      if (firstError === null) {
        const name = decoder.decode(new Uint8Array(memory.buffer, namePtr, nameLen));
        const actual = bits >>> 0;
        const expected = stored[index];
        if (expected === undefined) {
          firstError = `value #${index} (${name} ${hex(actual)}) is not stored`;
        } else if (expected.name !== name || expected.bits !== actual) {
          firstError =
            `value #${index} (${name}) is ${hex(actual)}, ` +
            `but line ${expected.line} stores ${expected.name} ${hex(expected.bits)}`;
        }
      }
      index += 1;
    },
  },
});
memory = instance.exports.memory;
const count = instance.exports.golden_run() >>> 0;

if (firstError === null && count !== stored.length) {
  firstError = `computed ${count} values, but ${stored.length} are stored`;
}
if (firstError !== null) {
  console.error(`wasm32 golden vectors: MISMATCH: ${firstError}`);
  process.exit(1);
}
console.log(`wasm32 golden vectors: all ${count} values match bit for bit`);

// ---- the C-ABI exports, called from JS over the stored inputs ----
const byName = new Map();
for (const { name, bits } of stored) {
  if (!byName.has(name)) byName.set(name, []);
  byName.get(name).push(bits);
}
const values = (name) => byName.get(name) ?? [];
const scratch = new DataView(new ArrayBuffer(4));
const fromBits = (bits) => (scratch.setUint32(0, bits, true), scratch.getFloat32(0, true));
const toBits = (x) => (scratch.setFloat32(0, x, true), scratch.getUint32(0, true));
const e = instance.exports;
let replayed = 0;
const expectBits = (what, actual, expected) => {
  replayed += 1;
  if (actual !== expected) {
    console.error(`wasm32 exports: MISMATCH: ${what} is ${hex(actual)}, stored ${hex(expected)}`);
    process.exit(1);
  }
};
const out = () => new Float32Array(memory.buffer, e.vzorek_out(), 4);

const halton = values("halton.f32"); // dimensions 0..8 × indices 0..16, dimension-major
for (let k = 0; k < halton.length; k++) {
  const [dimension, index] = [Math.floor(k / 16), k % 16];
  expectBits(`vzorek_halton(${dimension}, ${index})`, toBits(e.vzorek_halton(dimension, index)), halton[k]);
}

const pairs = values("inputs.unit_pair");
const directions = values("warp.sample_cosine_hemisphere");
const pdfs = values("warp.pdf_cosine_hemisphere");
for (let k = 0; 2 * k < pairs.length; k++) {
  const pdf = e.vzorek_sample_cosine_hemisphere(fromBits(pairs[2 * k]), fromBits(pairs[2 * k + 1]));
  const w = out();
  for (let c = 0; c < 3; c++) {
    expectBits(`vzorek_sample_cosine_hemisphere #${k} [${c}]`, toBits(w[c]), directions[3 * k + c]);
  }
  expectBits(`vzorek_sample_cosine_hemisphere #${k} pdf`, toBits(pdf), pdfs[k]);
}

const weights = values("inputs.weights_1d").map(fromBits);
new Float32Array(memory.buffer, e.vzorek_discrete1d_weights(), weights.length).set(weights);
expectBits("vzorek_discrete1d_build status", e.vzorek_discrete1d_build(weights.length), 0);
const pmfs = values("discrete1d.pmf");
for (let i = 0; i < weights.length; i++) {
  expectBits(`vzorek_discrete1d_pmf(${i})`, toBits(e.vzorek_discrete1d_pmf(i)), pmfs[i]);
}
const units = values("inputs.unit_f32");
const indices = values("discrete1d.sample.index");
const reused = values("discrete1d.sample.reused");
for (let k = 0; k < units.length; k++) {
  const index = e.vzorek_discrete1d_sample(fromBits(units[k]));
  expectBits(`vzorek_discrete1d_sample #${k} index`, index >>> 0, indices[k]);
  expectBits(`vzorek_discrete1d_sample #${k} reused`, toBits(out()[1]), reused[k]);
}
// Construction errors come back as codes, and leave nothing to sample from.
new Float32Array(memory.buffer, e.vzorek_discrete1d_weights(), 2).set([1, NaN]);
expectBits("vzorek_discrete1d_build([1, NaN]) status", e.vzorek_discrete1d_build(2), 2);
expectBits("vzorek_discrete1d_sample after a failed build", e.vzorek_discrete1d_sample(0.5), -1);
if (replayed < 200) {
  console.error(`wasm32 exports: only ${replayed} values replayed; the stored inputs are missing`);
  process.exit(1);
}
console.log(`wasm32 exports: all ${replayed} values replayed from JS match bit for bit`);
