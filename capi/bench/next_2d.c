/* The C side of the per-call overhead measurement: the loop of benches/sampler.rs
 * (`draw`: start a pixel sample with pixels and indices varying, draw four 2D values),
 * through the C ABI (64 samples per pixel, seed 1, as there), one noinline function per sampler so callgrind counts each by name.
 * run.sh compares the inclusive counts with the Rust bench's `sampler::draw_*`.
 *
 *   next_2d [iterations]   (4096 by default, as the Rust bench's instruction mode) */
#include <stdio.h>
#include <stdlib.h>

#include "vzorek.h"

static vzorek_vec2 draw(vzorek_sampler *s, uint32_t first, uint32_t iterations) {
  vzorek_vec2 acc = {0.0f, 0.0f};
  uint32_t i, k;
  for (i = first; i != first + iterations; i++) {
    vzorek_sampler_start_pixel_sample(s, i & 63u, (i >> 6) & 63u, i >> 12);
    for (k = 0; k < 4; k++) {
      vzorek_vec2 u = vzorek_sampler_next_2d(s);
      acc.x += u.x;
      acc.y += u.y;
    }
  }
  return acc;
}

/* The same loop with one vzorek_sampler_fill_2d call for the four values. */
static vzorek_vec2 draw_filled(vzorek_sampler *s, uint32_t first, uint32_t iterations) {
  vzorek_vec2 acc = {0.0f, 0.0f}, u[4];
  uint32_t i, k;
  for (i = first; i != first + iterations; i++) {
    vzorek_sampler_start_pixel_sample(s, i & 63u, (i >> 6) & 63u, i >> 12);
    vzorek_sampler_fill_2d(s, u, 4);
    for (k = 0; k < 4; k++) {
      acc.x += u[k].x;
      acc.y += u[k].y;
    }
  }
  return acc;
}

#define NAMED_DRAW(name, loop)                                                                  \
  __attribute__((noinline)) vzorek_vec2 name(vzorek_sampler *s, uint32_t first, uint32_t n); \
  __attribute__((noinline)) vzorek_vec2 name(vzorek_sampler *s, uint32_t first, uint32_t n) { \
    __asm__ volatile("" ::: "memory");                                                     \
    return loop(s, first, n);                                                              \
  }
NAMED_DRAW(c_draw_independent, draw)
NAMED_DRAW(c_draw_halton_owen, draw)
NAMED_DRAW(c_draw_sobol, draw)
NAMED_DRAW(c_fill_independent, draw_filled)
NAMED_DRAW(c_fill_halton_owen, draw_filled)
NAMED_DRAW(c_fill_sobol, draw_filled)

int main(int argc, char **argv) {
  uint32_t iterations = argc > 1 ? (uint32_t)strtoul(argv[1], NULL, 10) : 4096u;
  vzorek_sampler s;
  vzorek_vec2 acc;
  float total = 0.0f;
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_INDEPENDENT, 64, 1) != VZOREK_OK) return 1;
  acc = c_draw_independent(&s, 0, iterations);
  total += acc.x + acc.y;
  acc = c_fill_independent(&s, 0, iterations);
  total += acc.x + acc.y;
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_HALTON, 64, 1) != VZOREK_OK) return 1;
  acc = c_draw_halton_owen(&s, 0, iterations);
  total += acc.x + acc.y;
  acc = c_fill_halton_owen(&s, 0, iterations);
  total += acc.x + acc.y;
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_SOBOL, 64, 1) != VZOREK_OK) return 1;
  acc = c_draw_sobol(&s, 0, iterations);
  total += acc.x + acc.y;
  acc = c_fill_sobol(&s, 0, iterations);
  total += acc.x + acc.y;
  printf("checksum %f\n", (double)total);
  return 0;
}
