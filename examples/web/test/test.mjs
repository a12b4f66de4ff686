// Headless test of the playground: Debian's chromium (CHROMIUM, default /usr/bin/chromium)
// driven by puppeteer-core loads examples/web/dist from a local server and checks the page.
//
//   node test/test.mjs --halton REF.json [--screenshots DIR]
//
// REF.json is what `cargo run --release --example reference` (examples/web/wasm) prints.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.join(here, '..', 'dist');
const args = process.argv.slice(2);
const arg = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const halton = JSON.parse(fs.readFileSync(arg('--halton'), 'utf8')).halton_256_seed_0_star_discrepancy;
const reference = JSON.parse(fs.readFileSync(path.join(here, 'reference.json'), 'utf8'));
const shotDir = arg('--screenshots', path.join(here, '..', '..', '..', 'target', 'web-screenshots'));
fs.mkdirSync(shotDir, { recursive: true });

// The significance level of every χ² check, and the variance below which a canvas is blank.
const ALPHA = 0.01;
const BLANK_VARIANCE = 20;

let passed = 0, failed = 0;
const check = (name, ok, detail) => {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}: ${detail}`);
};

// ---- a static server for dist/, on the loopback only ----
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png' };
const server = http.createServer((req, res) => {
  const file = path.join(dist, decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/^\/$/, '/index.html'));
  if (!file.startsWith(dist) || !fs.existsSync(file)) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { 'content-type': TYPES[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // Root in a container: no user namespaces for the sandbox.
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
  protocolTimeout: 120000,
});
const t0 = Date.now();
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  const consoleErrors = [], foreign = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()}`));
  page.on('request', (r) => { if (!r.url().startsWith(origin) && !r.url().startsWith('blob:') && !r.url().startsWith('data:')) foreign.push(r.url()); });
  await page.goto(`${origin}/index.html`, { waitUntil: 'load' });
  await page.evaluate(() => window.__vz.ready);

  // 1. The discrepancy shown for Halton, N = 256, seed 0, scrambled (the page's defaults).
  const shown = await page.evaluate(() => ({
    text: document.getElementById('pts-d-3').textContent,
    value: window.__vz.points.values[3],
    n: window.__vz.points.n, seed: window.__vz.points.seed, scramble: window.__vz.points.scramble,
  }));
  const expectedText = `D* = ${halton.toPrecision(6)}`;
  check('Halton N=256 discrepancy shown', shown.n === 256 && shown.seed === 0 && shown.scramble === 1 && shown.text === expectedText,
    `page "${shown.text}", Rust ${halton} → "${expectedText}"`);
  check('Halton N=256 discrepancy, all digits', shown.value === halton, `page ${shown.value}, Rust ${halton}`);

  // 2. The image panel's histogram against its pdf: Independent samples, fixed seed, as a
  // flat image (Discrete2D) and as an environment map (EnvMap).
  const N = 1 << 18;
  const sampleImage = (mode) => page.evaluate((n, m) => {
    window.__vz.image.setMode(m);
    const r = window.__vz.image.run({ sampler: 0, n, seed: 1 });
    return { mode: r.mode, width: r.width, height: r.height, block: r.block, n: r.n, hist: Array.from(r.hist), pmf: Array.from(r.pmf) };
  }, N, mode);
  const blockSums = (img, values) => {
    const bw = Math.ceil(img.width / img.block), bh = Math.ceil(img.height / img.block), out = new Float64Array(bw * bh);
    for (let y = 0; y < img.height; y++) for (let x = 0; x < img.width; x++) out[Math.floor(y / img.block) * bw + Math.floor(x / img.block)] += values[y * img.width + x];
    return out;
  };
  const chi2 = async (counts, probs, n) => {
    let stat = 0, bins = 0, pc = 0, pe = 0, impossible = 0;
    probs.forEach((p, i) => {
      const e = n * p;
      if (e <= 0) impossible += counts[i];
      else if (e < 5) { pc += counts[i]; pe += e; }
      else { stat += (counts[i] - e) ** 2 / e; bins++; }
    });
    if (pe > 0) { stat += (pc - pe) ** 2 / pe; bins++; }
    const dof = bins - 1;
    const p = impossible ? 0 : await page.evaluate((s, d) => window.__vz.chi2Survival(s, d), stat, dof);
    return { stat, dof, p };
  };
  for (const mode of [1, 0]) {
    const img = await sampleImage(mode);
    const what = mode ? 'EnvMap' : 'Discrete2D';
    const counts = blockSums(img, img.hist), probs = blockSums(img, img.pmf);
    const good = await chi2(counts, probs, img.n);
    check(`image histogram χ² against the page pdf (${what})`, img.mode === mode && img.n === N && good.p >= ALPHA,
      `${img.width}×${img.height} image, ${img.n} samples in ${probs.length} blocks of ${img.block}², χ² = ${good.stat.toFixed(1)}, ${good.dof} dof, p = ${good.p.toExponential(3)} (α = ${ALPHA})`);
    // The same test must reject a wrong pdf: 95 % of the page's pdf plus 5 % uniform.
    const wrong = img.pmf.map((p) => 0.95 * p + 0.05 / img.pmf.length);
    const bad = await chi2(counts, blockSums(img, wrong), img.n);
    check(`the χ² rejects a wrong pdf, 0.95·pdf + 0.05·uniform (${what})`, bad.p < ALPHA, `χ² = ${bad.stat.toFixed(1)}, ${bad.dof} dof, p = ${bad.p.toExponential(3)}`);
  }

  // The warp panel's χ² (Independent, N = 4096): the r = u disk is rejected, concentric is not.
  const warp = async (kind, theta = 60) => page.evaluate(async (k, t) => {
    for (const [id, v] of [['warp-kind', k], ['warp-theta', t], ['warp-sampler', 0], ['warp-n', 4096]]) {
      const el = document.getElementById(id); el.value = String(v); el.dispatchEvent(new Event('input'));
    }
    await new Promise((r) => setTimeout(r, 200));
    return window.__vz.warps;
  }, kind, theta);
  const wrongDisk = await warp(0);
  check('warp panel: r = u disk rejected', wrongDisk.kind === 0 && wrongDisk.chi2.p < ALPHA, `p = ${wrongDisk.chi2.p.toExponential(3)}`);
  const names = ['', 'polar disk', 'concentric disk', 'cosine hemisphere', 'Phong lobe, exponent 101', 'GGX visible normals, α = 0.525, θo = 60°'];
  for (const kind of [1, 2, 3, 4, 5]) {
    const w = await warp(kind);
    check(`warp panel: ${names[kind]} consistent with its pdf`, w.kind === kind && w.chi2.p >= ALPHA, `χ² = ${w.chi2.stat.toFixed(1)}, ${w.chi2.dof} dof, p = ${w.chi2.p.toExponential(3)}`);
  }
  const grazing = await warp(5, 85);
  check('warp panel: GGX visible normals, α = 0.525, θo = 85° consistent with its pdf', grazing.kind === 5 && grazing.chi2.p >= ALPHA,
    `χ² = ${grazing.chi2.stat.toFixed(1)}, ${grazing.chi2.dof} dof, p = ${grazing.chi2.p.toExponential(3)}`);
  await warp(3);

  // A dropped image: the file input with docs/cornell.png, then the same χ² on it.
  const input = await page.$('#img-file');
  await input.uploadFile(path.join(here, '..', '..', '..', 'docs', 'cornell.png'));
  await page.waitForFunction(() => window.__vz.image.last && window.__vz.image.last.width === 128 && window.__vz.image.last.height === 128, { timeout: 20000 });
  const dropped = await sampleImage(0);
  const droppedChi2 = await chi2(blockSums(dropped, dropped.hist), blockSums(dropped, dropped.pmf), dropped.n);
  check('image from a file (docs/cornell.png, downsampled to 128²): histogram χ²', dropped.width === 128 && droppedChi2.p >= ALPHA,
    `${dropped.n} samples, χ² = ${droppedChi2.stat.toFixed(1)}, ${droppedChi2.dof} dof, p = ${droppedChi2.p.toExponential(3)}`);
  await page.evaluate(() => window.__vz.image.useBuiltin('sky'));

  // 3. The progressive render: k passes of Sobol at 128², mean RGB within 2 % of the native render.
  const k = 16;
  const render = await page.evaluate((passes) => window.__vz.render.run({ sampler: 5, spp: passes, size: 128 }), k);
  const rel = render.mean.map((m, i) => Math.abs(m / reference.cornell_mean_rgb[i] - 1));
  check(`render after ${k} passes: mean RGB within 2 % of the native path tracer`, render.passes === k && rel.every((r) => r < 0.02),
    `(${render.mean.map((v) => v.toFixed(4)).join(', ')}) vs (${reference.cornell_mean_rgb.join(', ')}): ${rel.map((r) => (100 * r).toFixed(2) + ' %').join(' / ')}, ${(render.ms / 1000).toFixed(2)} s in the worker`);
  // Let the larger default render show for the screenshot.
  await page.evaluate(() => window.__vz.render.run({ sampler: 5, spp: 16, size: 256 }));

  // 4. No panel is blank, and a screenshot of each.
  const panels = ['panel-points', 'panel-warps', 'panel-image', 'panel-convergence', 'panel-render'];
  for (const id of panels) {
    const variances = await page.evaluate((pid) => [...document.querySelectorAll(`#${pid} canvas`)].map((c) => {
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let s = 0, s2 = 0;
      for (let i = 0; i < d.length; i += 4) { const l = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2]; s += l; s2 += l * l; }
      const n = d.length / 4;
      return s2 / n - (s / n) ** 2;
    }), id);
    check(`${id} not blank`, variances.length > 0 && variances.every((v) => v > BLANK_VARIANCE),
      `${variances.length} canvases, luminance variance min ${Math.min(...variances).toFixed(1)} (threshold ${BLANK_VARIANCE})`);
    const element = await page.$(`#${id}`);
    await element.screenshot({ path: path.join(shotDir, `web-${id.replace('panel-', '')}.png`) });
  }

  check('no console errors', consoleErrors.length === 0, consoleErrors.length ? consoleErrors.join(' | ') : 'none');
  check('no requests beyond the page origin', foreign.length === 0, foreign.length ? foreign.join(' ') : 'none');
} catch (e) {
  check('test ran to the end', false, e.stack || String(e));
} finally {
  await browser.close();
  server.close();
}
console.log(`headless page test: ${((Date.now() - t0) / 1000).toFixed(1)} s, screenshots in ${shotDir}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
