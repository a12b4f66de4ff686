// The playground's page: every value comes from the wasm module (vz.js); this file draws.
import { SAMPLERS, loadVzorek, sceneToShapes } from './vz.js';

const $ = (id) => document.getElementById(id);
// A hook for the headless test (examples/web/test/test.mjs) and for the console.
const hook = (window.__vz = {});
let readyResolve, readyReject;
hook.ready = new Promise((resolve, reject) => { readyResolve = resolve; readyReject = reject; });

// Viridis-like colour map, t in [0, 1].
const STOPS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
function colour(t) {
  t = Math.min(1, Math.max(0, t)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(t)), f = t - i;
  return STOPS[i].map((c, k) => Math.round(c + f * (STOPS[i + 1][k] - c)));
}

function debounce(fn, ms = 60) {
  let timer;
  return (...args) => { clearTimeout(timer); timer = setTimeout(() => fn(...args), ms); };
}

// Pearson's χ² of counts against probabilities (cells with expected < 5 pooled into one);
// the survival function is the library's vzorek::chi2::chi2_survival.
function chi2(vz, counts, probs, n) {
  let stat = 0, bins = 0, pooledCount = 0, pooledExpected = 0, impossible = 0;
  for (let i = 0; i < probs.length; i++) {
    const e = n * probs[i];
    if (e <= 0) { impossible += counts[i]; continue; }
    if (e < 5) { pooledCount += counts[i]; pooledExpected += e; continue; }
    stat += (counts[i] - e) ** 2 / e; bins++;
  }
  if (pooledExpected > 0) { stat += (pooledCount - pooledExpected) ** 2 / pooledExpected; bins++; }
  const dof = Math.max(1, bins - 1);
  const p = impossible > 0 ? 0 : vz.x.vz_chi2_survival(stat, dof);
  return { stat, dof, p, impossible, n };
}

function fillSamplerSelects() {
  for (const select of document.querySelectorAll('.sampler-select')) {
    for (const [k, name] of SAMPLERS.entries()) select.add(new Option(name, String(k)));
  }
  $('warp-sampler').value = '0';
  $('img-sampler').value = '0';
  $('err-sampler').value = '6';
  $('render-sampler').value = '5';
}

// ---- 1 · point sets ----
function setupPoints(vz) {
  const grid = $('pts-grid');
  const canvases = SAMPLERS.map((name, k) => {
    const fig = document.createElement('figure');
    fig.innerHTML = `<canvas id="pts-canvas-${k}" width="170" height="170"></canvas><figcaption>${name}<br><span id="pts-d-${k}" class="dstar"></span><br><span id="pts-l2-${k}" class="l2"></span></figcaption>`;
    grid.append(fig);
    return fig.querySelector('canvas');
  });
  hook.points = { values: [] };
  const update = () => {
    const n = +$('pts-n').value, seed = Number($('pts-seed').value) >>> 0, scramble = $('pts-scramble').checked ? 1 : 0;
    $('pts-n-out').value = n;
    hook.points = { n, seed, scramble, values: [] };
    for (const [k, canvas] of canvases.entries()) {
      const got = vz.x.vz_points(k, n, seed, scramble);
      const ctx = canvas.getContext('2d');
      ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, canvas.width, canvas.height);
      if (got < 0) { $(`pts-d-${k}`).textContent = 'not available'; continue; }
      const pts = vz.f32(vz.x.vz_points_ptr(), 2 * got);
      const s = canvas.width, r = n > 1024 ? 1 : 1.6;
      ctx.fillStyle = '#1f4e99';
      for (let i = 0; i < got; i++) {
        ctx.beginPath(); ctx.arc(pts[2 * i] * s, (1 - pts[2 * i + 1]) * s, r, 0, 2 * Math.PI); ctx.fill();
      }
      const d = vz.x.vz_discrepancy();
      hook.points.values[k] = d;
      $(`pts-d-${k}`).textContent = `D* = ${d.toPrecision(6)}`;
      $(`pts-l2-${k}`).textContent = `T = ${vz.x.vz_l2_discrepancy().toPrecision(4)}`;
    }
  };
  const later = debounce(update, 120);
  for (const id of ['pts-n', 'pts-seed', 'pts-scramble']) $(id).addEventListener('input', later);
  hook.points.update = update;
  update();
}

// ---- 2 · warps ----
function setupWarps(vz) {
  const RES = 24;
  const param = () => {
    const v = +$('warp-param').value, kind = +$('warp-kind').value;
    if (kind === 4) return { value: 1 + 2 * v, text: `exponent ${1 + 2 * v}` };
    if (kind === 5) return { value: 0.05 + 0.0095 * v, text: `α = ${(0.05 + 0.0095 * v).toFixed(3)}` };
    return { value: 1, text: '(none)' };
  };
  const update = () => {
    const kind = +$('warp-kind').value, sampler = +$('warp-sampler').value, n = +$('warp-n').value;
    const { value, text } = param();
    $('warp-param-out').value = text;
    $('warp-param').disabled = kind < 4;
    const theta = +$('warp-theta').value;
    $('warp-theta-out').value = `${theta}°`;
    $('warp-theta').disabled = kind !== 5;
    vz.x.vz_points(sampler, n, 0, 1);
    vz.x.vz_warp(kind, n, value, theta);
    const pts = vz.f32(vz.x.vz_warped_ptr(), 2 * n);
    vz.x.vz_warp_cells(kind, value, theta, RES);
    const probs = vz.f32(vz.x.vz_cells_ptr(), RES * RES).slice();
    const counts = new Float64Array(RES * RES);
    for (let i = 0; i < n; i++) {
      const cx = Math.floor((pts[2 * i] + 1) / 2 * RES), cy = Math.floor((pts[2 * i + 1] + 1) / 2 * RES);
      if (cx >= 0 && cx < RES && cy >= 0 && cy < RES) counts[cy * RES + cx]++;
    }
    // Points.
    const pc = $('warp-points'), ctx = pc.getContext('2d'), s = pc.width / 2;
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, pc.width, pc.height);
    ctx.strokeStyle = '#999'; ctx.beginPath(); ctx.arc(s, s, s - 1, 0, 2 * Math.PI); ctx.stroke();
    ctx.fillStyle = '#1f4e99';
    for (let i = 0; i < n; i++) ctx.fillRect(s + pts[2 * i] * (s - 1) - 0.75, s - pts[2 * i + 1] * (s - 1) - 0.75, 1.5, 1.5);
    // Histogram and pdf on one colour scale.
    let top = 0;
    for (let i = 0; i < RES * RES; i++) top = Math.max(top, probs[i], counts[i] / n);
    for (const [id, values] of [['warp-hist', counts.map((c) => c / n)], ['warp-pdf', probs]]) {
      const c = $(id), g = c.getContext('2d'), cell = c.width / RES;
      g.fillStyle = '#fff'; g.fillRect(0, 0, c.width, c.height);
      for (let row = 0; row < RES; row++) for (let col = 0; col < RES; col++) {
        const v = values[row * RES + col];
        if (!(v > 0)) continue;
        const [r, gg, b] = colour(v / top);
        g.fillStyle = `rgb(${r},${gg},${b})`;
        const x0 = Math.round(col * cell), y0 = Math.round((RES - 1 - row) * cell);
        g.fillRect(x0, y0, Math.round((col + 1) * cell) - x0, Math.round((RES - row) * cell) - y0);
      }
    }
    const t = chi2(vz, counts, probs, n);
    const verdict = t.p >= 0.01 ? '<span class="pass">consistent</span>' : '<span class="fail">rejected</span>';
    $('warp-stats').innerHTML = `χ² = ${t.stat.toFixed(1)}, ${t.dof} dof, p = ${t.p.toExponential(2)}: ${verdict} at α = 0.01` +
      ` (${RES}² cells, expected < 5 pooled; the test assumes independent samples, so it is only a test for Independent)` +
      (kind === 0 ? '\nThe r = u warp crowds the centre: its true density is 1/(2πr), not the 1/π it claims.' : '');
    hook.warps = { kind, n, chi2: t };
  };
  for (const id of ['warp-kind', 'warp-param', 'warp-theta', 'warp-sampler', 'warp-n']) $(id).addEventListener('input', debounce(update, 40));
  update();
}

// ---- 3 · image importance sampling ----
function builtinImage(which) {
  const w = 128, h = which === 'sky' ? 64 : 128;
  const lum = new Float32Array(w * h), rgb = new Float32Array(3 * w * h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    let c;
    if (which === 'sky') {
      const v = (y + 0.5) / h;
      c = v < 0.55 ? [0.25 + 0.5 * (1 - v), 0.45 + 0.55 * (1 - v), 0.9 + 0.4 * (1 - v)] : [0.06, 0.05, 0.04];
      // A small sun, 600× brighter than the sky: the HDR part.
      const d2 = (x + 0.5 - 92) ** 2 + (y + 0.5 - 15) ** 2;
      const sun = 600 * Math.exp(-d2 / (2 * 1.2 * 1.2));
      c = [c[0] + sun, c[1] + 0.9 * sun, c[2] + 0.7 * sun];
      // Lit windows on the ground.
      if (v > 0.7 && (x % 16) < 4 && (y % 8) < 3) c = [4, 3, 1.5];
    } else {
      const r = Math.hypot(x + 0.5 - 64, y + 0.5 - 64);
      const t = 0.02 + (0.5 + 0.5 * Math.cos(r * 0.45)) * Math.exp(-r / 50);
      c = [t, 0.8 * t, 0.5 * t];
    }
    rgb.set(c, 3 * (y * w + x));
    lum[y * w + x] = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  }
  return { w, h, lum, rgb };
}

function imageFromElement(img) {
  const scale = Math.min(1, 128 / Math.max(img.naturalWidth, img.naturalHeight));
  const w = Math.max(1, Math.round(img.naturalWidth * scale)), h = Math.max(1, Math.round(img.naturalHeight * scale));
  const c = new OffscreenCanvas(w, h), g = c.getContext('2d');
  g.drawImage(img, 0, 0, w, h);
  const data = g.getImageData(0, 0, w, h).data;
  const lin = (v) => { v /= 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
  const lum = new Float32Array(w * h), rgb = new Float32Array(3 * w * h);
  for (let i = 0; i < w * h; i++) {
    const c3 = [lin(data[4 * i]), lin(data[4 * i + 1]), lin(data[4 * i + 2])];
    rgb.set(c3, 3 * i);
    lum[i] = 0.2126 * c3[0] + 0.7152 * c3[1] + 0.0722 * c3[2];
  }
  return { w, h, lum, rgb };
}

function setupImage(vz) {
  const BLOCK = 8;
  let image = builtinImage('sky');
  let built = null;
  const build = () => {
    vz.f32(vz.x.vz_image_pixels_ptr(), image.w * image.h).set(image.lum);
    const mode = +$('img-mode').value;
    const code = vz.x.vz_image_build(image.w, image.h, mode);
    if (code !== 0) { built = null; $('img-stats').textContent = `Discrete2D::new_in rejected the image (error code ${code}: an all-black image?)`; return false; }
    built = { w: image.w, h: image.h, mode, pmf: vz.f32(vz.x.vz_image_pmf_ptr(), image.w * image.h).slice() };
    return true;
  };
  // Block sums of per-pixel arrays, for the χ² test and the histogram view.
  const blocks = (values, w, h) => {
    const bw = Math.ceil(w / BLOCK), bh = Math.ceil(h / BLOCK), out = new Float64Array(bw * bh);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) out[Math.floor(y / BLOCK) * bw + Math.floor(x / BLOCK)] += values[y * w + x];
    return out;
  };
  const run = ({ sampler, n, seed }) => {
    if (!built) return null;
    const got = vz.x.vz_image_sample(sampler, n, seed);
    const hist = vz.u32(vz.x.vz_image_histogram_ptr(), built.w * built.h).slice();
    const shown = vz.f32(vz.x.vz_image_samples_ptr(), 2 * Math.min(got, 8192)).slice();
    return { width: built.w, height: built.h, mode: built.mode, pmf: built.pmf, hist, shown, n: got, block: BLOCK };
  };
  const draw = () => {
    if (!built && !build()) return;
    const sampler = +$('img-sampler').value, n = +$('img-n').value, seed = Number($('img-seed').value) >>> 0;
    const r = run({ sampler, n, seed });
    const { width: w, height: h } = r;
    // The image, tone-mapped x / (1 + x), at the canvas size.
    const img = new ImageData(w, h);
    for (let i = 0; i < w * h; i++) for (let k = 0; k < 3; k++) {
      const v = image.rgb[3 * i + k] / (1 + image.rgb[3 * i + k]);
      img.data[4 * i + k] = 255 * Math.sqrt(v); img.data[4 * i + 3] = 255;
    }
    const off = new OffscreenCanvas(w, h); off.getContext('2d').putImageData(img, 0, 0);
    for (const id of ['img-samples', 'img-pdf', 'img-hist']) { const c = $(id); c.height = Math.round(c.width * h / w); }
    const sc = $('img-samples'), g = sc.getContext('2d'), k = sc.width / w;
    g.imageSmoothingEnabled = false; g.drawImage(off, 0, 0, sc.width, sc.height);
    g.fillStyle = 'rgba(230, 30, 30, 0.8)';
    for (let i = 0; i < r.shown.length / 2; i++) g.fillRect(r.shown[2 * i] * k - 0.75, r.shown[2 * i + 1] * k - 0.75, 1.5, 1.5);
    // The pdf relative to uniform, log scale, over the image in grey.
    const pc = $('img-pdf'), pg = pc.getContext('2d');
    const pdfImg = new ImageData(w, h);
    let lo = Infinity, hi = -Infinity;
    for (const p of r.pmf) if (p > 0) { lo = Math.min(lo, Math.log(p)); hi = Math.max(hi, Math.log(p)); }
    for (let i = 0; i < w * h; i++) {
      const p = r.pmf[i];
      const [cr, cg, cb] = p > 0 ? colour((Math.log(p) - lo) / Math.max(1e-9, hi - lo)) : [0, 0, 0];
      const grey = img.data[4 * i];
      pdfImg.data.set([0.75 * cr + 0.25 * grey, 0.75 * cg + 0.25 * grey, 0.75 * cb + 0.25 * grey, 255], 4 * i);
    }
    const off2 = new OffscreenCanvas(w, h); off2.getContext('2d').putImageData(pdfImg, 0, 0);
    pg.imageSmoothingEnabled = false; pg.drawImage(off2, 0, 0, pc.width, pc.height);
    // The histogram as a density per pixel, on the pdf's colour scale.
    const hc = $('img-hist'), hg = hc.getContext('2d'), histImg = new ImageData(w, h);
    for (let i = 0; i < w * h; i++) {
      const q = r.hist[i] / r.n;
      const [cr, cg, cb] = q > 0 ? colour((Math.log(q) - lo) / Math.max(1e-9, hi - lo)) : [0, 0, 0];
      histImg.data.set([cr, cg, cb, 255], 4 * i);
    }
    const off3 = new OffscreenCanvas(w, h); off3.getContext('2d').putImageData(histImg, 0, 0);
    hg.imageSmoothingEnabled = false; hg.drawImage(off3, 0, 0, hc.width, hc.height);
    // χ² over 8 × 8-pixel blocks.
    const t = chi2(vz, blocks(r.hist, w, h), blocks(r.pmf, w, h), r.n);
    const verdict = t.p >= 0.01 ? '<span class="pass">consistent</span>' : '<span class="fail">rejected</span>';
    $('img-stats').innerHTML = `${r.mode ? 'EnvMap' : 'Discrete2D'}, ${w} × ${h} pixels, ${r.n} samples: χ² over ${BLOCK} × ${BLOCK}-pixel blocks = ${t.stat.toFixed(1)}, ${t.dof} dof, p = ${t.p.toExponential(2)}: ${verdict} at α = 0.01` +
      `\npdf range ${Math.exp(hi - lo).toExponential(2)} : 1 (max : min positive); pixel pmf from Discrete2D::pmf`;
    hook.image.last = { chi2: t, width: w, height: h };
  };
  hook.image = {
    run, blocks,
    useBuiltin: (name) => { image = builtinImage(name); built = null; draw(); },
    setMode: (mode) => { $('img-mode').value = String(mode); built = null; draw(); },
  };
  $('img-mode').addEventListener('input', () => { built = null; draw(); });
  $('img-builtin').addEventListener('input', () => hook.image.useBuiltin($('img-builtin').value));
  for (const id of ['img-n', 'img-sampler', 'img-seed']) $(id).addEventListener('input', debounce(draw, 60));
  const load = (file) => {
    if (!file) return;
    const url = URL.createObjectURL(file), img = new Image();
    img.onload = () => { image = imageFromElement(img); URL.revokeObjectURL(url); built = null; draw(); };
    img.onerror = () => { $('img-stats').textContent = `could not decode ${file.name}`; };
    img.src = url;
  };
  $('img-file').addEventListener('change', (e) => load(e.target.files[0]));
  const drop = $('img-drop');
  for (const ev of ['dragenter', 'dragover']) document.addEventListener(ev, (e) => { e.preventDefault(); drop.classList.add('over'); });
  document.addEventListener('dragleave', () => drop.classList.remove('over'));
  document.addEventListener('drop', (e) => { e.preventDefault(); drop.classList.remove('over'); load(e.dataTransfer.files[0]); });
  draw();
}

// ---- 4 · convergence and error spectrum ----
const PLOT_COLOURS = ['#888', '#e6194b', '#f58231', '#3cb44b', '#911eb4', '#4363d8', '#000', '#0aa6c9'];
function logPlot(canvas, series, { xLabel, yLabel }) {
  const g = canvas.getContext('2d'), W = canvas.width, H = canvas.height, L = 58, B = 30, T = 8, R = 22;
  g.fillStyle = '#fff'; g.fillRect(0, 0, W, H);
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const s of series) for (const [x, y] of s.points) if (x > 0 && y > 0) {
    x0 = Math.min(x0, Math.log10(x)); x1 = Math.max(x1, Math.log10(x)); y0 = Math.min(y0, Math.log10(y)); y1 = Math.max(y1, Math.log10(y));
  }
  if (!isFinite(x0)) return;
  y0 = Math.floor(y0); y1 = Math.ceil(y1); if (y1 === y0) y1++;
  if (x1 === x0) x1 = x0 + 1;
  const px = (x) => L + (Math.log10(x) - x0) / (x1 - x0) * (W - L - R);
  const py = (y) => T + (y1 - Math.log10(y)) / (y1 - y0) * (H - T - B);
  g.strokeStyle = '#ddd'; g.fillStyle = '#444'; g.font = '11px sans-serif';
  for (let e = y0; e <= y1; e++) { const y = py(10 ** e); g.beginPath(); g.moveTo(L, y); g.lineTo(W - R, y); g.stroke(); g.fillText(`1e${e}`, 20, y + 4); }
  for (let e = Math.ceil(x0); e <= Math.floor(x1); e++) { const x = px(10 ** e); g.beginPath(); g.moveTo(x, T); g.lineTo(x, H - B); g.stroke(); g.fillText(`${10 ** e}`, x - 8, H - B + 14); }
  g.fillText(xLabel, W / 2 - 10, H - 4); g.save(); g.translate(12, H / 2 + 16); g.rotate(-Math.PI / 2); g.fillText(yLabel, 0, 0); g.restore();
  series.forEach((s, i) => {
    g.strokeStyle = s.colour; g.lineWidth = s.width || 1.6; g.setLineDash(s.dash || []); g.beginPath();
    s.points.filter(([x, y]) => x > 0 && y > 0).forEach(([x, y], j) => (j ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y))));
    g.stroke(); g.setLineDash([]);
    if (s.label) { g.fillStyle = s.colour; g.fillText(s.label, W - R - 150, T + 12 + 13 * i); }
  });
}

function setupConvergence(vz) {
  const box = $('conv-samplers');
  const defaults = new Set([0, 1, 3, 5, 6, 7]);
  SAMPLERS.forEach((name, k) => {
    const label = document.createElement('label');
    label.innerHTML = `<input type="checkbox" value="${k}" ${defaults.has(k) ? 'checked' : ''}> <span style="color:${PLOT_COLOURS[k]}">${name}</span>`;
    box.append(label);
  });
  const Ns = Array.from({ length: 11 }, (_, i) => 2 ** i);
  const updatePlot = () => {
    const f = +$('conv-f').value;
    const chosen = [...box.querySelectorAll('input:checked')].map((c) => +c.value);
    const series = [], slopes = [];
    for (const k of chosen) {
      const points = Ns.map((n) => [n, vz.x.vz_rmse(k, f, n, 64, 1)]);
      // Least-squares slope of log RMSE on log N over N ≥ 16.
      const tail = points.filter(([n, e]) => n >= 16 && e > 0).map(([n, e]) => [Math.log(n), Math.log(e)]);
      const mx = tail.reduce((a, p) => a + p[0], 0) / tail.length, my = tail.reduce((a, p) => a + p[1], 0) / tail.length;
      const slope = tail.reduce((a, p) => a + (p[0] - mx) * (p[1] - my), 0) / tail.reduce((a, p) => a + (p[0] - mx) ** 2, 0);
      slopes.push(`${SAMPLERS[k]} ${slope.toFixed(2)}`);
      series.push({ points, colour: PLOT_COLOURS[k], label: `${SAMPLERS[k]} (N^${slope.toFixed(2)})` });
    }
    const first = series.length ? series[0].points[0][1] : 0.1;
    series.push({ points: Ns.map((n) => [n, first / Math.sqrt(n)]), colour: '#bbb', dash: [4, 4], width: 1 });
    series.push({ points: Ns.map((n) => [n, first / n]), colour: '#bbb', dash: [2, 3], width: 1 });
    logPlot($('conv-plot'), series, { xLabel: 'N', yLabel: 'RMSE' });
    $('conv-stats').textContent = `RMSE slopes (N ≥ 16; dashed: N^-1/2 and N^-1): ${slopes.join(', ')}`;
    hook.convergence = { slopes };
  };
  const updateError = () => {
    const f = +$('conv-f').value, k = +$('err-sampler').value, spp = +$('err-spp').value, RES = 128;
    // Independent first, as the white-noise reference of the spectrum plot.
    vz.x.vz_error_image(0, f, spp, RES, 0);
    vz.x.vz_spectrum(RES);
    const white = vz.f32(vz.x.vz_radial_ptr(), RES / 2).slice();
    const rmse = vz.x.vz_error_image(k, f, spp, RES, 0);
    const err = vz.f32(vz.x.vz_error_ptr(), RES * RES).slice();
    vz.x.vz_spectrum(RES);
    const radial = vz.f32(vz.x.vz_radial_ptr(), RES / 2).slice();
    const c = $('conv-error'), g = c.getContext('2d'), img = new ImageData(RES, RES);
    const scale = 3 * Math.max(rmse, 1e-12);
    for (let i = 0; i < RES * RES; i++) {
      const v = 128 + 127 * Math.max(-1, Math.min(1, err[i] / scale));
      img.data.set([v, v, v, 255], 4 * i);
    }
    const off = new OffscreenCanvas(RES, RES); off.getContext('2d').putImageData(img, 0, 0);
    g.imageSmoothingEnabled = false; g.drawImage(off, 0, 0, c.width, c.height);
    $('conv-spp-text').textContent = `${SAMPLERS[k]}, ${spp} spp, RMSE ${rmse.toExponential(2)} (grey ±3 RMSE)`;
    const freq = (arr) => Array.from(arr, (p, r) => [r, p]).slice(1);
    logPlot($('conv-spectrum'), [
      { points: freq(white), colour: '#aaa', label: 'Independent (white)' },
      { points: freq(radial), colour: PLOT_COLOURS[k], label: SAMPLERS[k] },
    ], { xLabel: 'frequency', yLabel: 'power' });
  };
  $('conv-f').addEventListener('input', () => { updatePlot(); updateError(); });
  box.addEventListener('input', debounce(updatePlot, 60));
  for (const id of ['err-sampler', 'err-spp']) $(id).addEventListener('input', updateError);
  updatePlot();
  updateError();
}

// ---- 5 · progressive render ----
async function setupRender() {
  const response = await fetch('cornell-box.json');
  const scene = await response.json();
  if (scene.camera.fov_axis !== 'smaller') throw new Error('only fov_axis "smaller" is supported');
  const shapes = sceneToShapes(scene);
  const camera = scene.camera.to_world.flat();
  const worker = new Worker(new URL('worker.js', import.meta.url), { type: 'module' });
  let jobId = 0, pending = null;
  const canvas = $('render-canvas'), g = canvas.getContext('2d');
  worker.onmessage = (e) => {
    const m = e.data;
    if (m.type === 'error') { $('render-stats').textContent = m.message; console.error(m.message); return; }
    if (m.id !== jobId) return;
    const off = new OffscreenCanvas(m.width, m.height);
    off.getContext('2d').putImageData(new ImageData(m.rgba, m.width, m.height), 0, 0);
    g.imageSmoothingEnabled = false; g.drawImage(off, 0, 0, canvas.width, canvas.height);
    $('render-stats').textContent = `${m.passes} / ${m.spp} spp · ${(m.ms / 1000).toFixed(2)} s · ${m.width}² · mean RGB (${m.mean.map((v) => v.toFixed(4)).join(', ')})`;
    hook.render.last = m;
    if (m.done && pending) { pending(m); pending = null; }
  };
  const run = ({ sampler, spp, size, passes = spp, seed = 0 }) => {
    jobId++;
    worker.postMessage({ type: 'start', id: jobId, shapes, camera, fov: scene.camera.fov_degrees, width: size, height: size, sampler, spp, passes, seed, maxDepth: scene.integrator.max_depth });
    return new Promise((resolve) => (pending = (m) => resolve({ passes: m.passes, ms: m.ms, mean: m.mean, size })));
  };
  hook.render = { run };
  $('render-go').addEventListener('click', () => hook.render.run({ sampler: +$('render-sampler').value, spp: +$('render-spp').value, size: +$('render-size').value }));
}

async function main() {
  const t0 = performance.now();
  const vz = await loadVzorek();
  hook.vz = vz;
  hook.chi2Survival = (stat, dof) => vz.x.vz_chi2_survival(stat, dof);
  $('wasm-size').textContent = `${(vz.bytes / 1024).toFixed(0)} KiB`;
  fillSamplerSelects();
  setupPoints(vz);
  setupWarps(vz);
  setupImage(vz);
  setupConvergence(vz);
  await setupRender();
  $('status').textContent = `Ready in ${((performance.now() - t0) / 1000).toFixed(2)} s.`;
  readyResolve();
  hook.render.run({ sampler: 5, spp: 64, size: 256 });
}

main().catch((e) => { $('status').textContent = `Error: ${e.message}`; console.error(e); readyReject(e); });
