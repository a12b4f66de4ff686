// Loads the playground's wasm module (built from examples/web/wasm) and wraps its exports:
// typed-array views on linear memory, which never grows (the module has no allocator).
export const SAMPLERS = ['Independent', 'Stratified', 'LatinHypercube', 'Halton', 'Hammersley', 'Sobol', 'ZSobol', 'Lattice'];

export async function loadVzorek(url = new URL('./vzorek_web.wasm', import.meta.url)) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`fetching ${url}: HTTP ${response.status}`);
  const bytes = await response.arrayBuffer();
  const { instance } = await WebAssembly.instantiate(bytes, {});
  const x = instance.exports;
  const buf = () => x.memory.buffer;
  return {
    x,
    f32: (ptr, n) => new Float32Array(buf(), ptr, n),
    f64: (ptr, n) => new Float64Array(buf(), ptr, n),
    u32: (ptr, n) => new Uint32Array(buf(), ptr, n),
    u8: (ptr, n) => new Uint8ClampedArray(buf(), ptr, n),
    out: (n) => new Float64Array(buf(), x.vz_out_ptr(), n),
    bytes: bytes.byteLength,
  };
}

// The scene JSON (scenes/cornell-box.json conventions) as parallelograms for vz_scene_ptr:
// per shape corner, edge 1, edge 2, unit front normal, reflectance, emission (18 floats).
export function sceneToShapes(scene) {
  const shapes = [];
  const apply = (m, p, w) => [0, 1, 2].map((r) => m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] * w);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const unit = (a) => { const l = Math.hypot(...a); return a.map((v) => v / l); };
  for (const s of scene.shapes) {
    const m = s.to_world;
    const col = (j) => [m[0][j], m[1][j], m[2][j]];
    const det = dot(col(0), cross(col(1), col(2)));
    const material = scene.materials[s.material];
    if (!material || material.type !== 'diffuse') throw new Error(`shape ${s.name}: only diffuse materials are supported`);
    const emission = s.emission || [0, 0, 0];
    const push = (cornerLocal, e1Local, e2Local, normalSign) => {
      const e1 = apply(m, e1Local, 0), e2 = apply(m, e2Local, 0);
      // The normal maps by the inverse transpose: ∝ sign(det) · (e1 × e2) here.
      const n = unit(cross(e1, e2)).map((v) => v * Math.sign(det) * normalSign);
      shapes.push(...apply(m, cornerLocal, 1), ...e1, ...e2, ...n, ...material.reflectance, ...emission);
    };
    if (s.type === 'rectangle') {
      push([-1, -1, 0], [2, 0, 0], [0, 2, 0], 1);
    } else if (s.type === 'cube') {
      for (let a = 0; a < 3; a++) {
        const b = (a + 1) % 3, c = (a + 2) % 3;
        for (const sign of [-1, 1]) {
          const corner = [0, 0, 0]; corner[a] = sign; corner[b] = -1; corner[c] = -1;
          const e1 = [0, 0, 0]; e1[b] = 2;
          const e2 = [0, 0, 0]; e2[c] = 2;
          // e_b × e_c = e_a, so the outward normal is sign · (e1 × e2) in local space.
          push(corner, e1, e2, sign);
        }
      }
    } else {
      throw new Error(`shape ${s.name}: type ${s.type} is not supported`);
    }
  }
  return new Float32Array(shapes);
}
