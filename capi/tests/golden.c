/* Replays the golden vectors of the Rust tests (tests/golden/vectors.txt, read at run time)
 * through the C ABI: for every routine vzorek.h exposes, the same inputs as the generator
 * (the files of examples/golden/src; the sample inputs themselves come from the file's `inputs.*`
 * lines), compared bit for bit. Written in the common subset of C11 and C++17.
 *
 * Each name's values are consumed in stream order; a name the replay claims must be
 * consumed completely, so a routine that emits more or fewer values than here fails. If you
 * change a loop in examples/golden for a routine listed here, change it here too (and run
 * bash .ci/capi.sh). */
#include "golden.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vzorek.h"

#define MAX_VALUES (1u << 17)
#define MAX_NAMES 1024u
#define NAME_LEN 64u

typedef struct {
  char name[NAME_LEN];
  size_t cursor;   /* index into `values` from which to look for the next value */
  size_t taken;    /* values consumed */
  size_t stored;   /* values in the file */
  int claimed;     /* the replay checks this name */
} name_entry;

static name_entry names[MAX_NAMES];
static size_t name_count;
static uint16_t value_name[MAX_VALUES];
static uint32_t value_bits[MAX_VALUES];
static size_t value_count;

static size_t compared;
static size_t failures;
static char first_failure[256];

static size_t find_name(const char *name) {
  size_t i;
  for (i = 0; i < name_count; i++) {
    if (strcmp(names[i].name, name) == 0) return i;
  }
  return (size_t)-1;
}

int golden_load(const char *path) {
  char line[256];
  unsigned long line_number = 0;
  FILE *file = fopen(path, "r");
  name_count = value_count = compared = failures = 0;
  memset(names, 0, sizeof names);
  first_failure[0] = '\0';
  if (file == NULL) {
    fprintf(stderr, "cannot open %s\n", path);
    return 1;
  }
  while (fgets(line, sizeof line, file) != NULL) {
    char name[NAME_LEN];
    unsigned int bits;
    size_t id;
    line_number++;
    if (line[0] == '#' || line[0] == '\n') continue;
    if (sscanf(line, "%63s 0x%8x", name, &bits) != 2) {
      fprintf(stderr, "%s:%lu: malformed line\n", path, line_number);
      fclose(file);
      return 1;
    }
    id = find_name(name);
    if (id == (size_t)-1) {
      if (name_count == MAX_NAMES) {
        fprintf(stderr, "more than %u names\n", MAX_NAMES);
        fclose(file);
        return 1;
      }
      id = name_count++;
      strcpy(names[id].name, name);
    }
    if (value_count == MAX_VALUES) {
      fprintf(stderr, "more than %u values\n", MAX_VALUES);
      fclose(file);
      return 1;
    }
    names[id].stored++;
    value_name[value_count] = (uint16_t)id;
    value_bits[value_count] = (uint32_t)bits;
    value_count++;
  }
  fclose(file);
  return 0;
}

int golden_next(const char *name, uint32_t *bits) {
  size_t id = find_name(name);
  size_t i;
  if (id == (size_t)-1) return 0;
  names[id].claimed = 1;
  for (i = names[id].cursor; i < value_count; i++) {
    if (value_name[i] == id) {
      names[id].cursor = i + 1;
      names[id].taken++;
      *bits = value_bits[i];
      return 1;
    }
  }
  names[id].cursor = value_count;
  return 0;
}

/* ---- comparisons (no stdio: the replay may run inside the no-allocation window) ---- */

static void append(char *out, size_t *at, const char *text) {
  while (*text != '\0' && *at + 1 < sizeof first_failure) out[(*at)++] = *text++;
  out[*at] = '\0';
}

static void append_hex(char *out, size_t *at, uint32_t bits) {
  char hex[11];
  int k;
  hex[0] = '0';
  hex[1] = 'x';
  for (k = 0; k < 8; k++) hex[2 + k] = "0123456789abcdef"[(bits >> (28 - 4 * k)) & 15u];
  hex[10] = '\0';
  append(out, at, hex);
}

static void check_u32(const char *name, uint32_t actual) {
  uint32_t expected = 0;
  int found = golden_next(name, &expected);
  compared++;
  if (!found || expected != actual) {
    if (failures++ == 0) {
      size_t at = 0;
      append(first_failure, &at, name);
      append(first_failure, &at, found ? ": stored " : ": (no stored value) ");
      append_hex(first_failure, &at, expected);
      append(first_failure, &at, ", through the C ABI ");
      append_hex(first_failure, &at, actual);
    }
  }
}

static uint32_t f32_bits(float x) {
  uint32_t bits;
  memcpy(&bits, &x, sizeof bits);
  return bits;
}

static void check_f32(const char *name, float x) { check_u32(name, f32_bits(x)); }

static void check_u64(const char *name, uint64_t x) {
  check_u32(name, (uint32_t)(x >> 32));
  check_u32(name, (uint32_t)x);
}

static void check_f64(const char *name, double x) {
  uint64_t bits;
  memcpy(&bits, &x, sizeof bits);
  check_u64(name, bits);
}

static void check_usize(const char *name, size_t x) {
  check_u32(name, x > 0xffffffffu ? 0xffffffffu : (uint32_t)x);
}

static void check_vec2(const char *name, vzorek_vec2 v) {
  check_f32(name, v.x);
  check_f32(name, v.y);
}

static void check_vec3(const char *name, vzorek_vec3 v) {
  check_f32(name, v.x);
  check_f32(name, v.y);
  check_f32(name, v.z);
}

static vzorek_vec2 v2(float x, float y) {
  vzorek_vec2 v;
  v.x = x;
  v.y = y;
  return v;
}

static vzorek_vec3 v3(float x, float y, float z) {
  vzorek_vec3 v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

static float from_bits(uint32_t bits) {
  float x;
  memcpy(&x, &bits, sizeof x);
  return x;
}

/* ---- the inputs (examples/golden/src/inputs.rs) ---- */

static const uint32_t UNIT_BITS[16] = {
    0x00000000u, 0x00000001u, 0x000000FFu, 0x00000100u, 0x01234567u, 0x20000000u,
    0x55555555u, 0x7FFFFFFFu, 0x80000000u, 0x9E3779B9u, 0xAAAAAAAAu, 0xC0000001u,
    0xDEADBEEFu, 0xFFFFFEFFu, 0xFFFFFF00u, 0xFFFFFFFFu};
static float unit_f32[64];
static size_t unit_f32_count;
static vzorek_vec2 unit_pairs[64];
static size_t unit_pair_count;
static float weights_1d[64];
static size_t weights_1d_count;

static void read_inputs(void) {
  uint32_t x, y;
  unit_f32_count = unit_pair_count = weights_1d_count = 0;
  while (unit_f32_count < 64 && golden_next("inputs.unit_f32", &x)) {
    unit_f32[unit_f32_count++] = from_bits(x);
  }
  while (unit_pair_count < 64 && golden_next("inputs.unit_pair", &x) &&
         golden_next("inputs.unit_pair", &y)) {
    unit_pairs[unit_pair_count++] = v2(from_bits(x), from_bits(y));
  }
  while (weights_1d_count < 64 && golden_next("inputs.weights_1d", &x)) {
    weights_1d[weights_1d_count++] = from_bits(x);
  }
}

/* ---- foundation.rs and qmc.rs ---- */

static void replay_fixed(void) {
  size_t i;
  for (i = 0; i < 16; i++) check_f32("fixed.to_f32", vzorek_to_f32(UNIT_BITS[i]));
  for (i = 0; i < unit_f32_count; i++) check_u32("fixed.from_f32", vzorek_from_f32(unit_f32[i]));
}

static const uint32_t QMC_BASES[8] = {2, 3, 5, 7, 13, 127, 8161, 0};
static const uint64_t QMC_INDICES[10] = {0,    1,     2,           7,
                                         8,    100,   4095,        65537,
                                         UINT64_C(1) << 40, UINT64_MAX};
static const uint32_t QMC_SEEDS[3] = {0, 1, 0x9E3779B9u};

static void replay_radical_inverse(void) {
  size_t b, i, s;
  for (b = 0; b < 8; b++) {
    uint32_t base = QMC_BASES[b];
    uint32_t resolvable = 0;
    uint32_t digits;
    /* The generator's digit count, min(resolvable_digits(base), 12), from its own record. */
    if (!golden_next("qmc.resolvable_digits", &resolvable)) resolvable = 0;
    digits = resolvable < 12 ? resolvable : 12;
    for (i = 0; i < 10; i++) {
      uint64_t index = QMC_INDICES[i];
      uint32_t fraction = vzorek_radical_inverse(base, index);
      check_u32("qmc.radical_inverse", fraction);
      check_f32("qmc.radical_inverse_f32", vzorek_radical_inverse_f32(base, index));
      check_u64("qmc.inverse_radical_inverse",
                vzorek_inverse_radical_inverse(base, fraction, digits));
      for (s = 0; s < 3; s++) {
        check_u32("qmc.radical_inverse_permuted",
                  vzorek_radical_inverse_permuted(base, index, QMC_SEEDS[s]));
        check_u32("qmc.radical_inverse_owen",
                  vzorek_radical_inverse_owen(base, index, QMC_SEEDS[s]));
      }
    }
  }
}

static void replay_scrambles_and_halton(void) {
  static const size_t dims[6] = {0, 1, 2, 5, 31, 1023};
  size_t i, s, d;
  uint64_t index;
  for (i = 0; i < 16; i++) {
    for (s = 0; s < 3; s++) {
      check_u32("qmc.owen_scramble_base2", vzorek_owen_scramble_base2(UNIT_BITS[i], QMC_SEEDS[s]));
    }
  }
  for (d = 0; d < 8; d++) {
    for (index = 0; index < 16; index++) {
      check_f32("halton.f32", vzorek_radical_inverse_f32(vzorek_halton_base(d), index));
    }
  }
  for (i = 0; i < 20; i++) {
    index = i < 16 ? (uint64_t)i : (uint64_t)(1000000 + i - 16);
    for (d = 0; d < 6; d++) {
      uint32_t base = vzorek_halton_base(dims[d]);
      check_u32("halton.permuted", vzorek_radical_inverse_permuted(base, index, 7));
      check_u32("halton.owen", vzorek_radical_inverse_owen(base, index, 7));
    }
  }
}

static void replay_points(void) {
  static const size_t dims[7] = {0, 1, 2, 7, 100, 1023, 5000};
  static const uint64_t indices[7] = {0, 1, 2, 3, 100, 123456789, UINT64_MAX};
  static const uint32_t hammersley[7][2] = {{0, 16}, {5, 16},  {15, 16},  {16, 16},
                                            {3, 0},  {7, 1},   {1000, 4096}};
  static const uint32_t sobol[9] = {0, 1, 2, 3, 4, 17, 255, 65535, 0xFFFFFFFFu};
  size_t d, i;
  for (d = 0; d < 7; d++) {
    for (i = 0; i < 7; i++) {
      check_f32("qmc.halton_f32", vzorek_halton_f32(dims[d], indices[i]));
      check_u32("qmc.halton_fixed", vzorek_halton_fixed(dims[d], indices[i]));
    }
  }
  for (i = 0; i < 7; i++) {
    check_vec2("qmc.hammersley_2d", vzorek_hammersley_2d(hammersley[i][0], hammersley[i][1]));
  }
  for (i = 0; i < 9; i++) {
    vzorek_uvec2 p = vzorek_sobol_2d(sobol[i]);
    check_u32("sampler.sobol_2d", p.x);
    check_u32("sampler.sobol_2d", p.y);
  }
}

/* ---- warp.rs ---- */

/* glam's Vec3::normalize_or: v / |v| when 1/|v| is finite and positive, else the fallback
 * (dot product summed left to right, one sqrt: the same operations, so the same bits). */
static vzorek_vec3 normalize_or(vzorek_vec3 v, vzorek_vec3 fallback) {
  float dot = v.x * v.x + v.y * v.y + v.z * v.z;
  float rcp = 1.0f / sqrtf(dot);
  if (isfinite(rcp) && rcp > 0.0f) return v3(v.x * rcp, v.y * rcp, v.z * rcp);
  return fallback;
}

static void replay_warps_at(vzorek_vec2 u) {
  static const float exponents[6] = {1.0f, 20.0f, 1000.0f, -3.0f, NAN, INFINITY};
  static const float cones[4] = {0.5f, 0.999f, -1.0f, 1.0f};
  vzorek_vec2 p;
  vzorek_vec3 w, n, local, world;
  vzorek_frame frame;
  size_t k;

  p = vzorek_sample_uniform_disk_polar(u);
  check_vec2("warp.sample_uniform_disk_polar", p);
  check_f32("warp.pdf_uniform_disk", vzorek_pdf_uniform_disk(p));
  check_vec2("warp.invert_uniform_disk_polar", vzorek_invert_uniform_disk_polar(p));
  p = vzorek_sample_uniform_disk_concentric(u);
  check_vec2("warp.sample_uniform_disk_concentric", p);
  check_vec2("warp.invert_uniform_disk_concentric", vzorek_invert_uniform_disk_concentric(p));

  w = vzorek_sample_uniform_hemisphere(u);
  check_vec3("warp.sample_uniform_hemisphere", w);
  check_f32("warp.pdf_uniform_hemisphere", vzorek_pdf_uniform_hemisphere(w));
  check_vec2("warp.invert_uniform_hemisphere", vzorek_invert_uniform_hemisphere(w));
  w = vzorek_sample_cosine_hemisphere(u);
  check_vec3("warp.sample_cosine_hemisphere", w);
  check_f32("warp.pdf_cosine_hemisphere", vzorek_pdf_cosine_hemisphere(w));
  check_vec2("warp.invert_cosine_hemisphere", vzorek_invert_cosine_hemisphere(w));
  w = vzorek_sample_cosine_hemisphere_polar(u);
  check_vec3("warp.sample_cosine_hemisphere_polar", w);
  check_vec2("warp.invert_cosine_hemisphere_polar", vzorek_invert_cosine_hemisphere_polar(w));

  w = vzorek_sample_uniform_sphere(u);
  check_vec3("warp.sample_uniform_sphere", w);
  check_f32("warp.pdf_uniform_sphere", vzorek_pdf_uniform_sphere(w));
  check_vec2("warp.invert_uniform_sphere", vzorek_invert_uniform_sphere(w));
  w = vzorek_sample_uniform_triangle(u);
  check_vec3("warp.sample_uniform_triangle", w);
  check_f32("warp.pdf_uniform_triangle", vzorek_pdf_uniform_triangle(w));
  check_vec2("warp.invert_uniform_triangle", vzorek_invert_uniform_triangle(w));

  for (k = 0; k < 6; k++) {
    w = vzorek_sample_phong_lobe(u, exponents[k]);
    check_vec3("warp.sample_phong_lobe", w);
    check_f32("warp.pdf_phong_lobe", vzorek_pdf_phong_lobe(w, exponents[k]));
    check_vec2("warp.invert_phong_lobe", vzorek_invert_phong_lobe(w, exponents[k]));
  }
  for (k = 0; k < 4; k++) {
    w = vzorek_sample_uniform_cone(u, cones[k]);
    check_vec3("warp.sample_uniform_cone", w);
    check_f32("warp.pdf_uniform_cone", vzorek_pdf_uniform_cone(w, cones[k]));
    check_vec2("warp.invert_uniform_cone", vzorek_invert_uniform_cone(w, cones[k]));
  }

  n = normalize_or(v3(u.x - 0.5f, 0.3f - u.y, u.x * u.y - 0.2f), v3(0.0f, 0.0f, 1.0f));
  frame = vzorek_frame_from_normal(n);
  check_vec3("frame.x", frame.x);
  check_vec3("frame.y", frame.y);
  local = vzorek_sample_cosine_hemisphere(u);
  world = vzorek_frame_to_world(frame, local);
  check_vec3("frame.to_world", world);
  check_vec3("frame.to_local", vzorek_frame_to_local(frame, world));
}

/* ---- warp_family.rs ---- */

static void check_trio(const char *sample_name, const char *pdf_name, const char *invert_name, float x,
                       float pdf, float u) {
  check_f32(sample_name, x);
  check_f32(pdf_name, pdf);
  check_f32(invert_name, u);
}

static void replay_warp_family_1d(float a, float b, float u) {
  float lo = -b, hi = 3.0f * a, x;
  x = vzorek_sample_linear(a, b, u);
  check_trio("warp.sample_linear", "warp.pdf_linear", "warp.invert_linear", x, vzorek_pdf_linear(a, b, x),
             vzorek_invert_linear(a, b, x));
  x = vzorek_sample_tent(b, u);
  check_trio("warp.sample_tent", "warp.pdf_tent", "warp.invert_tent", x, vzorek_pdf_tent(b, x),
             vzorek_invert_tent(b, x));
  x = vzorek_sample_exponential(a, u);
  check_trio("warp.sample_exponential", "warp.pdf_exponential", "warp.invert_exponential", x,
             vzorek_pdf_exponential(a, x), vzorek_invert_exponential(a, x));
  x = vzorek_sample_trimmed_exponential(a, b, u);
  check_trio("warp.sample_trimmed_exponential", "warp.pdf_trimmed_exponential", "warp.invert_trimmed_exponential",
             x, vzorek_pdf_trimmed_exponential(a, b, x), vzorek_invert_trimmed_exponential(a, b, x));
  x = vzorek_sample_normal(b, a, u);
  check_trio("warp.sample_normal", "warp.pdf_normal", "warp.invert_normal", x, vzorek_pdf_normal(b, a, x),
             vzorek_invert_normal(b, a, x));
  x = vzorek_sample_logistic(a, u);
  check_trio("warp.sample_logistic", "warp.pdf_logistic", "warp.invert_logistic", x, vzorek_pdf_logistic(a, x),
             vzorek_invert_logistic(a, x));
  x = vzorek_sample_smoothstep(a, b, u);
  check_trio("warp.sample_smoothstep", "warp.pdf_smoothstep", "warp.invert_smoothstep", x,
             vzorek_pdf_smoothstep(a, b, x), vzorek_invert_smoothstep(a, b, x));
  x = vzorek_sample_visible_wavelength(u);
  check_trio("warp.sample_visible_wavelength", "warp.pdf_visible_wavelength", "warp.invert_visible_wavelength", x,
             vzorek_pdf_visible_wavelength(x), vzorek_invert_visible_wavelength(x));
  x = vzorek_sample_trimmed_logistic(a, lo, hi, u);
  check_trio("warp.sample_trimmed_logistic", "warp.pdf_trimmed_logistic", "warp.invert_trimmed_logistic", x,
             vzorek_pdf_trimmed_logistic(a, lo, hi, x), vzorek_invert_trimmed_logistic(a, lo, hi, x));
}

static void replay_warp_family(void) {
  static const size_t inputs[7] = {0, 4, 6, 8, 11, 12, 19};
  const float pairs[2][2] = {{0.7f, 2.5f}, {NAN, INFINITY}};
  const float gs[2] = {0.7f, -0.999f}, kappas[2] = {3.0f, 1.0e8f};
  vzorek_vec4 corners[2];
  size_t p, k, i;
  corners[0].x = 1.0f, corners[0].y = 2.0f, corners[0].z = 0.0f, corners[0].w = 4.0f;
  corners[1].x = NAN, corners[1].y = -1.0f, corners[1].z = 0.0f, corners[1].w = INFINITY;
  for (p = 0; p < 2; p++) {
    for (k = 0; k < 7; k++) {
      if (inputs[k] < unit_f32_count) replay_warp_family_1d(pairs[p][0], pairs[p][1], unit_f32[inputs[k]]);
    }
  }
  for (i = 0; i < 10 && i < unit_pair_count; i++) {
    vzorek_vec2 u = unit_pairs[i];
    for (p = 0; p < 2; p++) {
      vzorek_vec2 q = vzorek_sample_bilinear(corners[p], u);
      vzorek_vec3 d;
      check_vec2("warp.sample_bilinear", q);
      check_f32("warp.pdf_bilinear", vzorek_pdf_bilinear(corners[p], q));
      check_vec2("warp.invert_bilinear", vzorek_invert_bilinear(corners[p], q));
      d = vzorek_sample_henyey_greenstein(gs[p], u);
      check_vec3("warp.sample_henyey_greenstein", d);
      check_f32("warp.pdf_henyey_greenstein", vzorek_pdf_henyey_greenstein(gs[p], d.z));
      check_vec2("warp.invert_henyey_greenstein", vzorek_invert_henyey_greenstein(gs[p], d));
      d = vzorek_sample_von_mises_fisher(kappas[p], u);
      check_vec3("warp.sample_von_mises_fisher", d);
      check_f32("warp.pdf_von_mises_fisher", vzorek_pdf_von_mises_fisher(kappas[p], d));
      check_vec2("warp.invert_von_mises_fisher", vzorek_invert_von_mises_fisher(kappas[p], d));
    }
  }
}

/* ---- distribution.rs ---- */

static void replay_discrete_1d(void) {
  uint32_t storage[64];
  vzorek_discrete1d d;
  size_t i, words = vzorek_discrete1d_storage_words(weights_1d_count);
  if (words > 64 ||
      vzorek_discrete1d_init(&d, weights_1d, weights_1d_count, storage, words) != VZOREK_OK) {
    check_u32("discrete1d.build_failed", 0xFFFFFFFFu);
    return;
  }
  for (i = 0; i < weights_1d_count; i++) {
    check_f32("discrete1d.pmf", vzorek_discrete1d_pmf(&d, i));
    check_u64("discrete1d.cdf_bits", vzorek_discrete1d_cdf_bits(&d, i));
    check_u32("discrete1d.invert_bits", vzorek_discrete1d_invert_bits(&d, i, 0x80000000u));
  }
  for (i = 0; i < 16; i++) {
    vzorek_discrete_sample s = vzorek_discrete1d_sample_bits(&d, UNIT_BITS[i]);
    uint32_t reused = 0;
    size_t index;
    check_usize("discrete1d.sample_bits.index", s.index);
    check_f32("discrete1d.sample_bits.pmf", s.pmf);
    check_f32("discrete1d.sample_bits.reused", s.reused);
    index = vzorek_discrete1d_sample_index_and_reused_bits(&d, UNIT_BITS[i], &reused);
    check_usize("discrete1d.sample_index_and_reused_bits", index);
    check_u32("discrete1d.sample_index_and_reused_bits", reused);
  }
  for (i = 0; i < unit_f32_count; i++) {
    vzorek_discrete_sample s = vzorek_discrete1d_sample(&d, unit_f32[i]);
    check_usize("discrete1d.sample.index", s.index);
    check_f32("discrete1d.sample.reused", s.reused);
    check_f32("discrete1d.invert", vzorek_discrete1d_invert(&d, s.index, s.reused));
  }
}

static void replay_discrete_2d(void) {
  static const float weights[15] = {1.0f, 0.0f,   2.0f, 0.5f, 0.25f, 0.0f, 0.0f, 0.0f,
                                    0.0f, 0.0f,   3.0f, 1.0e-6f, 0.0f, 4.0f, 1.0f};
  uint32_t storage[64];
  vzorek_discrete2d d;
  size_t row, column, i, words = vzorek_discrete2d_storage_words(5, 3);
  if (words > 64 || vzorek_discrete2d_init(&d, 5, 3, weights, storage, words) != VZOREK_OK) {
    check_u32("discrete2d.build_failed", 0xFFFFFFFFu);
    return;
  }
  for (row = 0; row < 3; row++) {
    check_f32("discrete2d.row_pmf", vzorek_discrete2d_row_pmf(&d, row));
    for (column = 0; column < 5; column++) {
      check_f32("discrete2d.pmf", vzorek_discrete2d_pmf(&d, column, row));
    }
  }
  for (i = 0; i < unit_pair_count; i++) {
    vzorek_cell_sample s = vzorek_discrete2d_sample(&d, unit_pairs[i]);
    check_usize("discrete2d.sample.column", s.column);
    check_usize("discrete2d.sample.row", s.row);
    check_f32("discrete2d.sample.pmf", s.pmf);
    check_vec2("discrete2d.sample.reused", s.reused);
    check_vec2("discrete2d.invert", vzorek_discrete2d_invert(&d, s.column, s.row, s.reused));
    s = vzorek_discrete2d_sample_reusing(&d, unit_pairs[i].x);
    check_usize("discrete2d.sample_reusing.column", s.column);
    check_usize("discrete2d.sample_reusing.row", s.row);
    check_vec2("discrete2d.sample_reusing.reused", s.reused);
  }
  for (i = 0; i < 16; i++) {
    uint32_t x = UNIT_BITS[i];
    vzorek_uvec2 u;
    vzorek_cell_sample s;
    u.x = x;
    u.y = (x << 13) | (x >> 19);
    s = vzorek_discrete2d_sample_bits(&d, u);
    check_usize("discrete2d.sample_bits.column", s.column);
    check_usize("discrete2d.sample_bits.row", s.row);
  }
}

static void replay_envmap(void) {
  float luminance[8 * 4];
  uint32_t storage[128];
  vzorek_envmap env;
  vzorek_vec3 fixed[5];
  size_t i, words = vzorek_discrete2d_storage_words(8, 4);
  for (i = 0; i < 32; i++) {
    size_t column = i % 8, row = i / 8;
    luminance[i] = row == 3 ? 0.0f : 0.5f + (float)column * 0.125f;
  }
  luminance[8 + 2] = 500.0f;
  if (words > 128 || vzorek_envmap_init(&env, 8, 4, luminance, storage, words) != VZOREK_OK) {
    check_u32("envmap.build_failed", 0xFFFFFFFFu);
    return;
  }
  for (i = 0; i < 4; i++) check_f64("envmap.pixel_solid_angle", vzorek_envmap_pixel_solid_angle(&env, i));
  for (i = 0; i < unit_pair_count; i++) {
    vzorek_direction_sample s = vzorek_envmap_sample(&env, unit_pairs[i]);
    check_vec3("envmap.sample.direction", s.direction);
    check_f32("envmap.sample.pdf", s.pdf);
    check_u32("envmap.sample.pixel", s.pixel.x);
    check_u32("envmap.sample.pixel", s.pixel.y);
    check_f32("envmap.pdf", vzorek_envmap_pdf(&env, s.direction));
    check_vec2("envmap.invert", vzorek_envmap_invert(&env, s.direction));
  }
  fixed[0] = v3(0.0f, 0.0f, 1.0f);
  fixed[1] = v3(-0.0f, -0.0f, -1.0f);
  fixed[2] = v3(1.0f, 0.0f, 0.0f);
  fixed[3] = v3(0.3f, -0.4f, 0.2f);
  fixed[4] = v3(0.0f, 0.0f, 0.0f);
  for (i = 0; i < 5; i++) {
    vzorek_uvec2 pixel;
    check_f32("envmap.pdf.fixed_direction", vzorek_envmap_pdf(&env, fixed[i]));
    if (!vzorek_envmap_pixel(&env, fixed[i], &pixel)) pixel.x = pixel.y = 0xFFFFFFFFu;
    check_u32("envmap.pixel", pixel.x);
    check_u32("envmap.pixel", pixel.y);
    check_vec2("envmap.invert.fixed_direction", vzorek_envmap_invert(&env, fixed[i]));
  }
}

/* ---- sampler.rs ---- */

static void replay_stream(const char *name, vzorek_sampler *s) {
  static const uint32_t pixels[4][2] = {{0, 0}, {3, 5}, {130, 64}, {4000, 2999}};
  static const uint32_t indices[5] = {0, 7, 15, 16, 1000};
  size_t p, i;
  check_u32(name, vzorek_sampler_samples_per_pixel(s));
  for (p = 0; p < 4; p++) {
    for (i = 0; i < 5; i++) {
      vzorek_sampler_start_pixel_sample(s, pixels[p][0], pixels[p][1], indices[i]);
      check_f32(name, vzorek_sampler_next_1d(s));
      check_vec2(name, vzorek_sampler_next_2d(s));
      check_f32(name, vzorek_sampler_next_1d(s));
      check_vec2(name, vzorek_sampler_next_2d(s));
      check_u32(name, vzorek_sampler_next_bits(s));
    }
  }
}

/* Sobol's own 4D request: after a 2D one, a 4D value as floats, then the next one's bits. */
static void replay_4d(const char *name, vzorek_sampler *s) {
  static const uint32_t pixels[4][2] = {{0, 0}, {3, 5}, {130, 64}, {4000, 2999}};
  static const uint32_t indices[3] = {0, 15, 1000};
  size_t p, i;
  for (p = 0; p < 4; p++) {
    for (i = 0; i < 3; i++) {
      vzorek_vec4 v;
      vzorek_uvec4 b;
      vzorek_sampler_start_pixel_sample(s, pixels[p][0], pixels[p][1], indices[i]);
      (void)vzorek_sampler_next_2d_bits(s);
      v = vzorek_sampler_next_4d(s);
      check_f32(name, v.x);
      check_f32(name, v.y);
      check_f32(name, v.z);
      check_f32(name, v.w);
      b = vzorek_sampler_next_4d_bits(s);
      check_u32(name, b.x);
      check_u32(name, b.y);
      check_u32(name, b.z);
      check_u32(name, b.w);
    }
  }
}

static void replay_samplers(void) {
  const uint32_t spp = 16;
  const uint64_t seed = UINT64_C(0x5EED000000000007);
  vzorek_sampler s;
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_INDEPENDENT, spp, seed) == VZOREK_OK) {
    replay_stream("sampler.independent", &s);
  }
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_STRATIFIED, spp, seed) == VZOREK_OK) {
    replay_stream("sampler.stratified", &s);
  }
  if (vzorek_sampler_init_stratified(&s, spp, seed, false) == VZOREK_OK) {
    replay_stream("sampler.stratified.no_jitter", &s);
  }
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_LATIN_HYPERCUBE, spp, seed) == VZOREK_OK) {
    replay_stream("sampler.latin_hypercube", &s);
  }
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_HALTON, spp, seed) == VZOREK_OK) {
    replay_stream("sampler.halton", &s);
  }
  if (vzorek_sampler_init_halton(&s, spp, seed, 128, 128, VZOREK_HALTON_SCRAMBLE_NONE) == VZOREK_OK) {
    replay_stream("sampler.halton.unscrambled", &s);
  }
  if (vzorek_sampler_init_halton(&s, spp, seed, 128, 128,
                                 VZOREK_HALTON_SCRAMBLE_DIGIT_PERMUTATION) == VZOREK_OK) {
    replay_stream("sampler.halton.digit_permutation", &s);
  }
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_HAMMERSLEY, spp, seed) == VZOREK_OK) {
    replay_stream("sampler.hammersley", &s);
  }
  if (vzorek_sampler_init(&s, VZOREK_SAMPLER_SOBOL, spp, seed) == VZOREK_OK) {
    replay_stream("sampler.sobol", &s);
    replay_4d("sampler.sobol.4d", &s);
  }
}

/* ---- brdf.rs ---- */

static void replay_phong_sample(const vzorek_phong *phong, vzorek_vec3 wo, vzorek_vec3 n,
                                float u_select, vzorek_vec2 u, vzorek_selection selection) {
  vzorek_brdf_sample s;
  if (vzorek_phong_sample(phong, wo, n, u_select, u, selection, &s)) {
    check_vec3("brdf.sample.wi", s.wi);
    check_f32("brdf.sample.pdf", s.pdf);
    check_vec3("brdf.sample.value", s.value);
    check_f32("brdf.sample.cos_theta", s.cos_theta);
    check_u32("brdf.sample.component", s.component == VZOREK_COMPONENT_GLOSSY ? 1u : 0u);
    check_vec3("brdf.eval", vzorek_phong_eval(phong, wo, s.wi, n));
    check_f32("brdf.pdf", vzorek_phong_pdf(phong, wo, s.wi, n, selection));
  } else {
    check_u32("brdf.sample.none", 0);
  }
}

static void replay_brdf(void) {
  static const float materials[3][7] = {{0.5f, 0.4f, 0.3f, 0.3f, 0.3f, 0.3f, 20.0f},
                                        {0.8f, 0.8f, 0.8f, 0.0f, 0.0f, 0.0f, 1.0f},
                                        {0.05f, 0.05f, 0.1f, 0.9f, 0.85f, 0.8f, 2000.0f}};
  static const float geometries[3][6] = {{0.0f, 0.6f, 0.8f, 0.0f, 0.0f, 1.0f},
                                         {0.999f, 0.0f, 0.0447f, 0.0f, 0.0f, 1.0f},
                                         {-0.3f, 0.2f, 0.933f, 0.2f, -0.1f, 2.0f}};
  static const vzorek_selection selections[3] = {VZOREK_SELECTION_REFLECTANCE,
                                                 VZOREK_SELECTION_REFLECTANCE_WITH_ABSORPTION,
                                                 VZOREK_SELECTION_VALUE};
  static const float exponents[3] = {1.0f, 20.0f, 2000.0f};
  static const float cosines[3] = {1.0f, 0.5f, 0.05f};
  size_t m, g, s, k;
  for (m = 0; m < 3; m++) {
    const float *mat = materials[m];
    vzorek_phong phong;
    if (vzorek_phong_init(&phong, v3(mat[0], mat[1], mat[2]), v3(mat[3], mat[4], mat[5]),
                          mat[6]) != VZOREK_OK) {
      check_u32("brdf.phong.new_failed", 0xFFFFFFFFu);
      continue;
    }
    for (g = 0; g < 3; g++) {
      vzorek_vec3 wo = v3(geometries[g][0], geometries[g][1], geometries[g][2]);
      vzorek_vec3 n = v3(geometries[g][3], geometries[g][4], geometries[g][5]);
      check_vec3("brdf.albedo", vzorek_phong_albedo(&phong, wo, n));
      for (s = 0; s < 3; s++) {
        float c_d = -1.0f, c_s = -1.0f;
        vzorek_phong_selection_probabilities(&phong, selections[s], &c_d, &c_s);
        check_f32("brdf.selection_probabilities", c_d);
        check_f32("brdf.selection_probabilities", c_s);
      }
      for (k = 0; k < 8 && k < unit_pair_count; k++) {
        vzorek_vec2 u = unit_pairs[k];
        float u_select = unit_f32[(3 * k + 5) % unit_f32_count];
        vzorek_vec3 wi;
        for (s = 0; s < 3; s++) replay_phong_sample(&phong, wo, n, u_select, u, selections[s]);
        if (vzorek_phong_sample_component(&phong, VZOREK_COMPONENT_GLOSSY, wo, n, u, &wi)) {
          check_vec3("brdf.sample_component.glossy", wi);
          check_vec3("brdf.eval_component.glossy",
                     vzorek_phong_eval_component(&phong, VZOREK_COMPONENT_GLOSSY, wo, wi, n));
          check_f32("brdf.pdf_component.glossy",
                    vzorek_phong_pdf_component(&phong, VZOREK_COMPONENT_GLOSSY, wo, wi, n));
        } else {
          check_u32("brdf.sample_component.glossy.none", 0);
        }
      }
    }
  }
  for (m = 0; m < 3; m++) {
    for (k = 0; k < 3; k++) check_f32("brdf.glossy_albedo", vzorek_glossy_albedo(exponents[m], cosines[k]));
  }
}

size_t golden_replay(void) {
  size_t i;
  compared = 0;
  read_inputs();
  replay_fixed();
  replay_radical_inverse();
  replay_scrambles_and_halton();
  replay_points();
  for (i = 0; i < unit_pair_count; i++) replay_warps_at(unit_pairs[i]);
  replay_warp_family();
  replay_discrete_1d();
  replay_discrete_2d();
  replay_envmap();
  replay_samplers();
  replay_brdf();
  return compared;
}

int golden_report(void) {
  size_t i, exposed = 0, skipped = 0, skipped_values = 0;
  int problems = 0;
  if (failures > 0) {
    fprintf(stderr, "golden: %lu of %lu values differ; the first: %s\n", (unsigned long)failures,
            (unsigned long)compared, first_failure);
    problems++;
  }
  for (i = 0; i < name_count; i++) {
    if (!names[i].claimed) {
      skipped++;
      skipped_values += names[i].stored;
    } else {
      exposed++;
      if (names[i].taken != names[i].stored) {
        fprintf(stderr, "golden: %s: the replay consumed %lu of %lu stored values\n", names[i].name,
                (unsigned long)names[i].taken, (unsigned long)names[i].stored);
        problems++;
      }
    }
  }
  printf("golden: %lu values of %lu names replayed through the C ABI: %s\n", (unsigned long)compared,
         (unsigned long)exposed, problems ? "FAILED" : "all equal bit for bit");
  printf("golden: %lu names (%lu values) are of Rust routines vzorek.h does not expose\n",
         (unsigned long)skipped, (unsigned long)skipped_values);
  return problems;
}
