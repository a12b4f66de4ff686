// Panel 5's Web Worker: runs vz_render_pass one pass at a time and posts the tone-mapped
// image, the passes, the time and the mean RGB.
import { loadVzorek } from './vz.js';

const vzPromise = loadVzorek();
let job = 0;

self.onmessage = async (event) => {
  const msg = event.data;
  const vz = await vzPromise;
  if (msg.type === 'stop') { job++; return; }
  if (msg.type !== 'start') return;
  const id = ++job;
  const { x } = vz;
  vz.f32(x.vz_scene_ptr(), msg.shapes.length).set(msg.shapes);
  vz.f32(x.vz_camera_ptr(), 16).set(msg.camera);
  const code = x.vz_render_setup(msg.shapes.length / 18, msg.width, msg.height, msg.fov, msg.sampler, msg.spp, msg.seed, msg.maxDepth);
  if (code !== 0) { self.postMessage({ type: 'error', message: `vz_render_setup returned ${code}` }); return; }
  const start = performance.now();
  let lastPost = -Infinity;
  const post = (passes, done) => {
    x.vz_render_tonemap();
    x.vz_render_mean();
    const out = vz.out(3);
    const rgba = vz.u8(x.vz_render_rgba_ptr(), 4 * msg.width * msg.height).slice();
    self.postMessage({ type: 'frame', id: msg.id, rgba, width: msg.width, height: msg.height, passes, spp: msg.spp, ms: performance.now() - start, mean: [out[0], out[1], out[2]], done }, [rgba.buffer]);
    lastPost = performance.now();
  };
  const step = () => {
    if (id !== job) return;
    const passes = x.vz_render_pass();
    const done = passes >= msg.passes;
    if (done || performance.now() - lastPost > 150) post(passes, done);
    if (!done) setTimeout(step, 0);
  };
  step();
};
