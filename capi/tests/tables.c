/* Tables written out by one build and loaded back with the ..._from_table functions: the
 * loaded object gives the same bits as the built one from every call; a corrupted word is
 * VZOREK_ERROR_BAD_TABLE naming that word and its value; the environment map's orientation
 * and texel index. C11 and C++17 (shared by both test programs). */
#include "tables.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vzorek.h"

static int failed_checks;

static void expect_true(const char *what, int condition) {
  if (!condition) {
    fprintf(stderr, "tables: %s does not hold\n", what);
    failed_checks++;
  }
}

static void expect_code(const char *what, int actual, int expected) {
  if (actual != expected) {
    fprintf(stderr, "tables: %s returned %d (%s), expected %d (%s)\n", what, actual,
            vzorek_error_message(actual), expected, vzorek_error_message(expected));
    failed_checks++;
  }
}

/* `status` is VZOREK_ERROR_BAD_TABLE and `*e` names word `index` holding `value`, with a
 * reason. */
static void expect_bad_word(const char *what, int status, const vzorek_table_error *e, size_t index,
                            uint32_t value) {
  if (status != VZOREK_ERROR_BAD_TABLE || e->index != index || e->value != value || e->reason[0] == '\0' ||
      memchr(e->reason, '\0', sizeof e->reason) == NULL) {
    fprintf(stderr,
            "tables: %s returned %d (%s) naming word %zu = 0x%08x (\"%.*s\"), expected "
            "VZOREK_ERROR_BAD_TABLE naming word %zu = 0x%08x\n",
            what, status, vzorek_error_message(status), e->index, (unsigned)e->value,
            (int)sizeof e->reason, e->reason, index, (unsigned)value);
    failed_checks++;
  }
}

/* The detail after any status but VZOREK_ERROR_BAD_TABLE: all zeros. */
static int no_bad_word(const vzorek_table_error *e) {
  return e->index == 0 && e->value == 0 && e->reason[0] == '\0';
}

/* Garbage, so that a detail the call forgot to write is seen. */
static void scribble(vzorek_table_error *e) { memset(e, 0x5A, sizeof *e); }

static int same_f32(float a, float b) { return memcmp(&a, &b, sizeof a) == 0; }
static int same_vec2(vzorek_vec2 a, vzorek_vec2 b) { return same_f32(a.x, b.x) && same_f32(a.y, b.y); }
static int same_vec3(vzorek_vec3 a, vzorek_vec3 b) {
  return same_f32(a.x, b.x) && same_f32(a.y, b.y) && same_f32(a.z, b.z);
}
/* Field by field: the struct has padding. */
static int same_cell(vzorek_cell_sample a, vzorek_cell_sample b) {
  return a.column == b.column && a.row == b.row && same_f32(a.pmf, b.pmf) && same_vec2(a.reused, b.reused);
}
static int same_frame(vzorek_frame a, vzorek_frame b) {
  return same_vec3(a.x, b.x) && same_vec3(a.y, b.y) && same_vec3(a.z, b.z);
}
static int near_vec3(vzorek_vec3 a, float x, float y, float z) {
  return fabsf(a.x - x) < 1e-6f && fabsf(a.y - y) < 1e-6f && fabsf(a.z - z) < 1e-6f;
}

/* The probes: the ends of the 0.32 range, then a Weyl sequence over it. */
#define PROBES 4096
static uint32_t probe(size_t k) {
  static const uint32_t ends[6] = {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFEu, 0xFFFFFFFFu};
  return k < 6 ? ends[k] : (uint32_t)k * 0x9E3779B9u;
}
static vzorek_uvec2 probe_2d(size_t k) {
  vzorek_uvec2 u;
  u.x = probe(k);
  u.y = probe(k * 7 + 3);
  return u;
}
static vzorek_vec2 probe_unit_2d(size_t k) {
  vzorek_uvec2 bits = probe_2d(k);
  vzorek_vec2 u;
  u.x = vzorek_to_f32(bits.x);
  u.y = vzorek_to_f32(bits.y);
  return u;
}

static void discrete1d_tables(void) {
  /* Discrete1D::from_table's documented table, as a table in read-only memory: weights 1, 2, 1. */
  static const uint32_t lights[8] = {0u, 0x40000000u, 0xC0000000u, 0u, 1u, 1u, 2u, 1u};
  /* Zero weights inside and at the end, and one that owns a single code point. */
  static const float weights[7] = {0.5f, 0.0f, 3.0f, 1e-30f, 0.0f, 2.0f, 0.0f};
  uint32_t storage[16], copy[16], corrupted[8];
  unsigned char bytes[sizeof copy + 1];
  vzorek_discrete1d built, loaded, flash;
  vzorek_table_error error;
  const uint32_t *table;
  size_t words = 0, k, i;
  int same = 1;

  expect_code("discrete1d_init", vzorek_discrete1d_init(&built, weights, 7, storage, 16), VZOREK_OK);
  table = vzorek_discrete1d_table(&built, &words);
  expect_true("discrete1d_table is the first storage_words(7) words of the storage",
              table == storage && words == vzorek_discrete1d_storage_words(7));
  memcpy(copy, table, words * sizeof *copy);
  scribble(&error);
  expect_code("discrete1d_from_table(written table)", vzorek_discrete1d_from_table(&loaded, copy, words, &error),
              VZOREK_OK);
  expect_true("no bad word after VZOREK_OK", no_bad_word(&error));
  for (k = 0; k < PROBES; k++) {
    uint32_t u = probe(k), reused_built = 0, reused_loaded = 1;
    vzorek_discrete_sample a = vzorek_discrete1d_sample_bits(&built, u);
    vzorek_discrete_sample b = vzorek_discrete1d_sample_bits(&loaded, u);
    same = same && a.index == b.index && same_f32(a.pmf, b.pmf) && same_f32(a.reused, b.reused);
    a = vzorek_discrete1d_sample(&built, vzorek_to_f32(u));
    b = vzorek_discrete1d_sample(&loaded, vzorek_to_f32(u));
    same = same && a.index == b.index && same_f32(a.pmf, b.pmf) && same_f32(a.reused, b.reused);
    same = same && vzorek_discrete1d_sample_index_and_reused_bits(&built, u, &reused_built) ==
                       vzorek_discrete1d_sample_index_and_reused_bits(&loaded, u, &reused_loaded) &&
           reused_built == reused_loaded;
  }
  for (i = 0; i <= 7; i++) {
    same = same && same_f32(vzorek_discrete1d_pmf(&built, i), vzorek_discrete1d_pmf(&loaded, i)) &&
           vzorek_discrete1d_cdf_bits(&built, i) == vzorek_discrete1d_cdf_bits(&loaded, i) &&
           vzorek_discrete1d_invert_bits(&built, i, 0x12345678u) == vzorek_discrete1d_invert_bits(&loaded, i, 0x12345678u) &&
           same_f32(vzorek_discrete1d_invert(&built, i, 0.625f), vzorek_discrete1d_invert(&loaded, i, 0.625f));
  }
  expect_true("a loaded discrete1d gives the built one's bits (sample, pmf, cdf, invert)", same);
  expect_true("loaded discrete1d: 7 bins, weight sum 1",
              vzorek_discrete1d_len(&loaded) == 7 && vzorek_discrete1d_weight_sum(&loaded) == 1.0);
  table = vzorek_discrete1d_table(&loaded, &words);
  expect_true("a loaded discrete1d's table is the one it was loaded from", table == copy && words == 16);

  /* A static const table, as one kept in flash. */
  expect_code("discrete1d_from_table(static const)", vzorek_discrete1d_from_table(&flash, lights, 8, NULL),
              VZOREK_OK);
  expect_true("the static table's pmf is 1/4, 1/2, 1/4",
              vzorek_discrete1d_pmf(&flash, 0) == 0.25f && vzorek_discrete1d_pmf(&flash, 1) == 0.5f &&
                  vzorek_discrete1d_pmf(&flash, 2) == 0.25f);
  expect_true("the static table draws bin 1 at 1/4", vzorek_discrete1d_sample_bits(&flash, 0x40000000u).index == 1);
  {
    const float w[3] = {1.0f, 2.0f, 1.0f};
    vzorek_discrete1d d;
    uint32_t s[8];
    expect_true("weights 1, 2, 1 build the static table",
                vzorek_discrete1d_init(&d, w, 3, s, 8) == VZOREK_OK && memcmp(s, lights, sizeof lights) == 0);
  }

  /* One corrupted word each: the error names it (layout: starts 0..2, guide 3..5, the last
   * positive bin 6, the search step 7). */
  {
    static const size_t at[5] = {2, 0, 5, 6, 7};
    static const uint32_t value[5] = {0x30000000u, 5u, 2u, 3u, 9u};
    for (i = 0; i < 5; i++) {
      char what[64];
      memcpy(corrupted, lights, sizeof lights);
      corrupted[at[i]] = value[i];
      snprintf(what, sizeof what, "discrete1d_from_table(word %zu = 0x%x)", at[i], (unsigned)value[i]);
      scribble(&error);
      expect_bad_word(what, vzorek_discrete1d_from_table(&flash, corrupted, 8, &error), &error, at[i], value[i]);
      expect_true("a failed load is empty", vzorek_discrete1d_len(&flash) == 0 &&
                                                vzorek_discrete1d_table(&flash, &words) == NULL && words == 0);
    }
  }
  scribble(&error);
  expect_code("discrete1d_from_table(7 words)", vzorek_discrete1d_from_table(&flash, lights, 7, &error),
              VZOREK_ERROR_SIZE_MISMATCH);
  expect_true("no bad word after VZOREK_ERROR_SIZE_MISMATCH", no_bad_word(&error));
  expect_code("discrete1d_from_table(2 words)", vzorek_discrete1d_from_table(&flash, lights, 2, NULL),
              VZOREK_ERROR_SIZE_MISMATCH);
  scribble(&error);
  expect_code("discrete1d_from_table(table NULL)", vzorek_discrete1d_from_table(&flash, NULL, 8, &error),
              VZOREK_ERROR_NULL_POINTER);
  expect_true("no bad word after VZOREK_ERROR_NULL_POINTER", no_bad_word(&error));
  expect_code("discrete1d_from_table(d NULL)", vzorek_discrete1d_from_table(NULL, lights, 8, NULL),
              VZOREK_ERROR_NULL_POINTER);
  memcpy(bytes + 1, lights, sizeof lights);
  expect_code("discrete1d_from_table(misaligned)",
              vzorek_discrete1d_from_table(&flash, (const uint32_t *)(const void *)(bytes + 1), 8, NULL),
              VZOREK_ERROR_MISALIGNED);
  expect_true("NULL discrete1d has no table",
              vzorek_discrete1d_table(NULL, &words) == NULL && words == 0 && vzorek_discrete1d_table(NULL, NULL) == NULL);
}

static void discrete2d_tables(void) {
  /* 3 × 2, the second row all zero (never drawn). Layout: the marginal 0..5, row 0's table
   * 6..13 and sum 14..15, row 1's 16..25. */
  static const float weights[6] = {1.0f, 0.0f, 2.5f, 0.0f, 0.0f, 0.0f};
  uint32_t storage[26], copy[26], corrupted[26];
  vzorek_discrete2d built, loaded;
  vzorek_table_error error;
  const uint32_t *table;
  size_t words = 0, k, row, column;
  int same = 1;

  expect_true("discrete2d_storage_words(3, 2) == 26", vzorek_discrete2d_storage_words(3, 2) == 26);
  expect_code("discrete2d_init", vzorek_discrete2d_init(&built, 3, 2, weights, storage, 26), VZOREK_OK);
  table = vzorek_discrete2d_table(&built, &words);
  expect_true("discrete2d_table is the storage", table == storage && words == 26);
  memcpy(copy, table, sizeof copy);
  scribble(&error);
  expect_code("discrete2d_from_table(written table)",
              vzorek_discrete2d_from_table(&loaded, 3, 2, copy, 26, &error), VZOREK_OK);
  expect_true("no bad word after VZOREK_OK", no_bad_word(&error));
  for (k = 0; k < PROBES; k++) {
    vzorek_cell_sample a = vzorek_discrete2d_sample_bits(&built, probe_2d(k));
    vzorek_cell_sample b = vzorek_discrete2d_sample_bits(&loaded, probe_2d(k));
    same = same && same_cell(a, b);
    a = vzorek_discrete2d_sample(&built, probe_unit_2d(k));
    b = vzorek_discrete2d_sample(&loaded, probe_unit_2d(k));
    same = same && same_cell(a, b);
    a = vzorek_discrete2d_sample_reusing(&built, vzorek_to_f32(probe(k)));
    b = vzorek_discrete2d_sample_reusing(&loaded, vzorek_to_f32(probe(k)));
    same = same && same_cell(a, b);
    same = same && same_vec2(vzorek_discrete2d_invert(&built, k % 3, k % 2, probe_unit_2d(k)),
                             vzorek_discrete2d_invert(&loaded, k % 3, k % 2, probe_unit_2d(k)));
  }
  for (row = 0; row < 2; row++) {
    same = same && same_f32(vzorek_discrete2d_row_pmf(&built, row), vzorek_discrete2d_row_pmf(&loaded, row));
    for (column = 0; column < 3; column++) {
      same = same && same_f32(vzorek_discrete2d_pmf(&built, column, row), vzorek_discrete2d_pmf(&loaded, column, row));
    }
  }
  expect_true("a loaded discrete2d gives the built one's bits (sample, pmf, invert)", same);
  expect_true("the zero row is never drawn from the loaded table", vzorek_discrete2d_row_pmf(&loaded, 1) == 0.0f);

  memcpy(corrupted, copy, sizeof copy);
  corrupted[6] = 1u; /* row 0's first start */
  scribble(&error);
  expect_bad_word("discrete2d_from_table(row 0 starts at 1)",
                  vzorek_discrete2d_from_table(&loaded, 3, 2, corrupted, 26, &error), &error, 6, 1u);
  memcpy(corrupted, copy, sizeof copy);
  corrupted[15] = 0xFFF80000u; /* the high half of row 0's sum: a NaN */
  expect_bad_word("discrete2d_from_table(row 0's sum NaN)",
                  vzorek_discrete2d_from_table(&loaded, 3, 2, corrupted, 26, &error), &error, 14, copy[14]);
  expect_true("a failed 2D load is empty", vzorek_discrete2d_pmf(&loaded, 0, 0) == 0.0f &&
                                               vzorek_discrete2d_table(&loaded, &words) == NULL);
  scribble(&error);
  expect_code("discrete2d_from_table(2 × 3 for a 3 × 2 table)",
              vzorek_discrete2d_from_table(&loaded, 2, 3, copy, 26, &error), VZOREK_ERROR_SIZE_MISMATCH);
  expect_true("no bad word after VZOREK_ERROR_SIZE_MISMATCH", no_bad_word(&error));
  expect_code("discrete2d_from_table(0 columns)", vzorek_discrete2d_from_table(&loaded, 0, 2, copy, 26, NULL),
              VZOREK_ERROR_EMPTY);
  expect_code("discrete2d_from_table(NULL)", vzorek_discrete2d_from_table(NULL, 3, 2, copy, 26, NULL),
              VZOREK_ERROR_NULL_POINTER);
}

static void envmap_tables(void) {
  /* 8 × 4. Layout: the marginal over the 4 rows 0..9 (starts 0..3, guide 4..7, last 8,
   * search step 9), then the rows. */
  float luminance[32];
  uint32_t storage[90], copy[90], corrupted[90];
  vzorek_envmap built, loaded, zeroed;
  vzorek_table_error error;
  vzorek_frame identity, mitsuba, skewed, zero_frame;
  vzorek_vec2 texel;
  const uint32_t *table;
  size_t words = 0, k, row, pass;
  int same = 1;

  for (k = 0; k < 32; k++) luminance[k] = (float)(1 + (k * 5) % 7);
  luminance[9] = 40.0f; /* a sun in pixel (1, 1) */
  memset(&zeroed, 0, sizeof zeroed);
  memset(&zero_frame, 0, sizeof zero_frame);
  expect_true("storage_words(8, 4) == 90", vzorek_discrete2d_storage_words(8, 4) == 90);
  expect_code("envmap_init", vzorek_envmap_init(&built, 8, 4, luminance, storage, 90), VZOREK_OK);
  table = vzorek_envmap_table(&built, &words);
  expect_true("envmap_table is the storage", table == storage && words == 90);
  memcpy(copy, table, sizeof copy);
  scribble(&error);
  expect_code("envmap_from_table(written table)", vzorek_envmap_from_table(&loaded, 8, 4, copy, 90, &error),
              VZOREK_OK);
  expect_true("no bad word after VZOREK_OK", no_bad_word(&error));

  identity = vzorek_envmap_orientation(&loaded);
  expect_true("a loaded map's orientation is the identity",
              near_vec3(identity.x, 1, 0, 0) && near_vec3(identity.y, 0, 1, 0) && near_vec3(identity.z, 0, 0, 1));
  mitsuba = vzorek_mitsuba_to_world();
  for (pass = 0; pass < 2; pass++) {
    if (pass == 1) {
      /* Both maps oriented as Mitsuba reads them: still the same bits. */
      expect_code("set_orientation(built, Mitsuba)", vzorek_envmap_set_orientation(&built, mitsuba), VZOREK_OK);
      expect_code("set_orientation(loaded, Mitsuba)", vzorek_envmap_set_orientation(&loaded, mitsuba), VZOREK_OK);
    }
    for (k = 0; k < PROBES; k++) {
      vzorek_direction_sample a = vzorek_envmap_sample(&built, probe_unit_2d(k));
      vzorek_direction_sample b = vzorek_envmap_sample(&loaded, probe_unit_2d(k));
      vzorek_uvec2 pa, pb;
      vzorek_vec2 ta, tb;
      int found_a, found_b;
      same = same && same_vec3(a.direction, b.direction) && same_f32(a.pdf, b.pdf) && a.pixel.x == b.pixel.x &&
             a.pixel.y == b.pixel.y;
      same = same && same_f32(vzorek_envmap_pdf(&built, a.direction), vzorek_envmap_pdf(&loaded, a.direction));
      same = same && same_vec2(vzorek_envmap_invert(&built, a.direction), vzorek_envmap_invert(&loaded, a.direction));
      found_a = vzorek_envmap_pixel(&built, a.direction, &pa);
      found_b = vzorek_envmap_pixel(&loaded, a.direction, &pb);
      same = same && found_a && found_b && pa.x == pb.x && pa.y == pb.y;
      found_a = vzorek_envmap_texel_position(&built, a.direction, &ta);
      found_b = vzorek_envmap_texel_position(&loaded, a.direction, &tb);
      same = same && found_a && found_b && same_vec2(ta, tb);
      same = same && same_vec3(vzorek_envmap_texel_direction(&built, ta), vzorek_envmap_texel_direction(&loaded, ta));
      same = same && vzorek_envmap_texel_index(&built, a.pixel) == vzorek_envmap_texel_index(&loaded, a.pixel) &&
             vzorek_envmap_texel_index(&loaded, a.pixel) == a.pixel.y * 8 + a.pixel.x;
    }
  }
  for (row = 0; row < 4; row++) {
    double a = vzorek_envmap_pixel_solid_angle(&built, row), b = vzorek_envmap_pixel_solid_angle(&loaded, row);
    same = same && memcmp(&a, &b, sizeof a) == 0;
  }
  expect_true("a loaded envmap gives the built one's bits, unoriented and oriented", same);

  /* MITSUBA_TO_WORLD's documented directions: the image's top edge is +y, its left edge at
   * mid height −z, a quarter of the way across +x. */
  expect_true("orientation() gives back the frame set", same_frame(vzorek_envmap_orientation(&loaded), mitsuba));
  texel.x = 3.0f;
  texel.y = 0.0f;
  expect_true("Mitsuba: the top edge is +y", near_vec3(vzorek_envmap_texel_direction(&loaded, texel), 0, 1, 0));
  texel.x = 0.0f;
  texel.y = 2.0f;
  expect_true("Mitsuba: the left edge is -z", near_vec3(vzorek_envmap_texel_direction(&loaded, texel), 0, 0, -1));
  texel.x = 2.0f;
  expect_true("Mitsuba: a quarter across is +x", near_vec3(vzorek_envmap_texel_direction(&loaded, texel), 1, 0, 0));
  skewed = mitsuba;
  skewed.x.z *= 2.0f;
  expect_code("set_orientation(not orthonormal)", vzorek_envmap_set_orientation(&loaded, skewed),
              VZOREK_ERROR_OUT_OF_RANGE);
  expect_true("a rejected orientation keeps the old one", same_frame(vzorek_envmap_orientation(&loaded), mitsuba));
  skewed = mitsuba;
  skewed.y.x = NAN;
  expect_code("set_orientation(NaN axis)", vzorek_envmap_set_orientation(&loaded, skewed), VZOREK_ERROR_OUT_OF_RANGE);
  expect_code("set_orientation(NULL)", vzorek_envmap_set_orientation(NULL, mitsuba), VZOREK_ERROR_NULL_POINTER);
  expect_code("set_orientation(empty map)", vzorek_envmap_set_orientation(&zeroed, mitsuba), VZOREK_ERROR_INVALID);
  expect_true("NULL and empty maps have the zero orientation",
              same_frame(vzorek_envmap_orientation(NULL), zero_frame) &&
                  same_frame(vzorek_envmap_orientation(&zeroed), zero_frame));
  {
    vzorek_uvec2 p;
    p.x = 1;
    p.y = 1;
    expect_true("texel_index(1, 1) == 9", vzorek_envmap_texel_index(&loaded, p) == 9);
    p.x = 100;
    p.y = UINT32_MAX;
    expect_true("texel_index clamps into the map", vzorek_envmap_texel_index(&loaded, p) == 31);
    expect_true("texel_index of NULL and empty maps is 0",
                vzorek_envmap_texel_index(NULL, p) == 0 && vzorek_envmap_texel_index(&zeroed, p) == 0);
  }

  memcpy(corrupted, copy, sizeof copy);
  corrupted[9] = copy[9] + 1u; /* the marginal's search step */
  scribble(&error);
  expect_bad_word("envmap_from_table(the marginal's step)",
                  vzorek_envmap_from_table(&loaded, 8, 4, corrupted, 90, &error), &error, 9, copy[9] + 1u);
  expect_true("a failed envmap load is empty", vzorek_envmap_table(&loaded, &words) == NULL && words == 0);
  expect_code("envmap_from_table(4 × 8 for an 8 × 4 table)", vzorek_envmap_from_table(&loaded, 4, 8, copy, 90, NULL),
              VZOREK_ERROR_SIZE_MISMATCH);
}

int tables_check(void) {
  failed_checks = 0;
  discrete1d_tables();
  discrete2d_tables();
  envmap_tables();
  return failed_checks;
}
