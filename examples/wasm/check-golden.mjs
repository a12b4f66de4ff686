// The wasm32 half of vzorek's cross-target check: loads a vzorek-wasm module built with
// feature `golden`, recomputes every golden vector inside it, and compares the bits with
// tests/golden/vectors.txt. Exits 1 on the first difference.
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
