/* Typed error codes for every bad input of the C ABI, and the neutral values of calls on
 * NULL, zeroed or failed objects. C11 and C++17 (shared by both test programs). */
#include "errors.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vzorek.h"

static int failed_checks;

static void expect_code(const char *what, int actual, int expected) {
  if (actual != expected) {
    fprintf(stderr, "errors: %s returned %d (%s), expected %d (%s)\n", what, actual,
            vzorek_error_message(actual), expected, vzorek_error_message(expected));
    failed_checks++;
  }
}

static void expect_true(const char *what, int condition) {
  if (!condition) {
    fprintf(stderr, "errors: %s does not hold\n", what);
    failed_checks++;
  }
}

static vzorek_vec3 vec3(float x, float y, float z) {
  vzorek_vec3 v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

static void sampler_errors(void) {
  vzorek_sampler s;
  vzorek_sampler zeroed;
  vzorek_vec2 u;
  memset(&zeroed, 0, sizeof zeroed);
  expect_code("sampler_init(NULL)", vzorek_sampler_init(NULL, VZOREK_SAMPLER_SOBOL, 16, 1),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("sampler_init(spp 0)", vzorek_sampler_init(&s, VZOREK_SAMPLER_SOBOL, 0, 1),
              VZOREK_ERROR_INVALID);
  expect_true("a failed sampler is empty", vzorek_sampler_kind_of(&s) == UINT32_MAX);
  expect_true("a failed sampler gives 0", vzorek_sampler_next_1d(&s) == 0.0f);
  expect_code("sampler_init(kind 6)", vzorek_sampler_init(&s, 6, 16, 1), VZOREK_ERROR_INVALID);
  expect_code("sampler_init(kind UINT32_MAX)", vzorek_sampler_init(&s, UINT32_MAX, 16, 1),
              VZOREK_ERROR_INVALID);
  expect_code("sampler_init_halton(spp 0)",
              vzorek_sampler_init_halton(&s, 0, 1, 64, 64, VZOREK_HALTON_SCRAMBLE_OWEN),
              VZOREK_ERROR_INVALID);
  expect_code("sampler_init_halton(width 0)",
              vzorek_sampler_init_halton(&s, 16, 1, 0, 64, VZOREK_HALTON_SCRAMBLE_OWEN),
              VZOREK_ERROR_EMPTY);
  expect_code("sampler_init_halton(scramble 3)", vzorek_sampler_init_halton(&s, 16, 1, 64, 64, 3),
              VZOREK_ERROR_INVALID);
  expect_code("sampler_init_stratified(spp 0)", vzorek_sampler_init_stratified(&s, 0, 1, true),
              VZOREK_ERROR_INVALID);
  expect_code("sampler_init_stratified(NULL)", vzorek_sampler_init_stratified(NULL, 4, 1, true),
              VZOREK_ERROR_NULL_POINTER);
  /* Calls on NULL and on a zeroed sampler do nothing and give zeros. */
  vzorek_sampler_start_pixel_sample(NULL, 1, 2, 3);
  vzorek_sampler_start_pixel_sample(&zeroed, 1, 2, 3);
  u = vzorek_sampler_next_2d(&zeroed);
  expect_true("zeroed sampler next_2d is (0, 0)", u.x == 0.0f && u.y == 0.0f);
  u = vzorek_sampler_next_2d(NULL);
  expect_true("NULL sampler next_2d is (0, 0)", u.x == 0.0f && u.y == 0.0f);
  expect_true("NULL sampler next_bits is 0", vzorek_sampler_next_bits(NULL) == 0);
  expect_true("NULL sampler next_2d_bits is 0", vzorek_sampler_next_2d_bits(NULL).x == 0);
  expect_true("NULL sampler spp is 0", vzorek_sampler_samples_per_pixel(NULL) == 0);
  expect_code("sampler_init(Sobol)", vzorek_sampler_init(&s, VZOREK_SAMPLER_SOBOL, 16, 1),
              VZOREK_OK);
  {
    vzorek_vec2 filled[5];
    int k, same = 1;
    vzorek_sampler_start_pixel_sample(&s, 9, 4, 3);
    expect_true("fill_2d writes count values", vzorek_sampler_fill_2d(&s, filled, 5) == 5);
    vzorek_sampler_start_pixel_sample(&s, 9, 4, 3);
    for (k = 0; k < 5; k++) {
      vzorek_vec2 v = vzorek_sampler_next_2d(&s);
      same = same && memcmp(&v, &filled[k], sizeof v) == 0;
    }
    expect_true("fill_2d gives the values of next_2d", same);
    expect_true("fill_2d(NULL out) writes nothing", vzorek_sampler_fill_2d(&s, NULL, 5) == 0);
    expect_true("fill_2d(NULL sampler) writes nothing", vzorek_sampler_fill_2d(NULL, filled, 5) == 0);
    expect_true("fill_2d(empty sampler) writes nothing", vzorek_sampler_fill_2d(&zeroed, filled, 5) == 0);
  }
  expect_true("kind_of(Sobol)", vzorek_sampler_kind_of(&s) == VZOREK_SAMPLER_SOBOL);
}

static void discrete_errors(void) {
  static const float good[3] = {1.0f, 0.0f, 3.0f};
  float nan_weights[3] = {1.0f, NAN, 2.0f};
  float inf_weights[3] = {1.0f, 2.0f, INFINITY};
  float negative[3] = {1.0f, -0.5f, 2.0f};
  float zeros[3] = {0.0f, 0.0f, -0.0f};
  float grid[6] = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f};
  uint32_t storage[64];
  unsigned char bytes[64 * sizeof(float)];
  vzorek_discrete1d d;
  vzorek_discrete2d d2;
  vzorek_discrete_sample s;
  size_t words = vzorek_discrete1d_storage_words(3);

  expect_true("storage_words(3) == 8", words == 8);
  expect_true("storage_words(SIZE_MAX) saturates", vzorek_discrete1d_storage_words(SIZE_MAX) == SIZE_MAX);
  expect_code("discrete1d_init(d NULL)", vzorek_discrete1d_init(NULL, good, 3, storage, words),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("discrete1d_init(weights NULL)", vzorek_discrete1d_init(&d, NULL, 3, storage, words),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("discrete1d_init(storage NULL)", vzorek_discrete1d_init(&d, good, 3, NULL, words),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("discrete1d_init(0 bins)", vzorek_discrete1d_init(&d, good, 0, storage, words),
              VZOREK_ERROR_EMPTY);
  expect_code("discrete1d_init(NaN weight)",
              vzorek_discrete1d_init(&d, nan_weights, 3, storage, words), VZOREK_ERROR_NON_FINITE);
  expect_code("discrete1d_init(inf weight)",
              vzorek_discrete1d_init(&d, inf_weights, 3, storage, words), VZOREK_ERROR_NON_FINITE);
  expect_code("discrete1d_init(negative weight)",
              vzorek_discrete1d_init(&d, negative, 3, storage, words), VZOREK_ERROR_NEGATIVE);
  expect_code("discrete1d_init(zero sum)", vzorek_discrete1d_init(&d, zeros, 3, storage, words),
              VZOREK_ERROR_ZERO_TOTAL);
  expect_code("discrete1d_init(storage too small)",
              vzorek_discrete1d_init(&d, good, 3, storage, words - 1),
              VZOREK_ERROR_CAPACITY_EXCEEDED);
  expect_code("discrete1d_init(storage 0 words)", vzorek_discrete1d_init(&d, good, 3, storage, 0),
              VZOREK_ERROR_CAPACITY_EXCEEDED);
  /* A float array one byte off its alignment. */
  memset(bytes, 0, sizeof bytes);
  expect_code("discrete1d_init(misaligned weights)",
              vzorek_discrete1d_init(&d, (const float *)(const void *)(bytes + 1), 3, storage, words),
              VZOREK_ERROR_MISALIGNED);
  expect_code("discrete1d_init(SIZE_MAX bins)",
              vzorek_discrete1d_init(&d, good, SIZE_MAX, storage, words),
              VZOREK_ERROR_CAPACITY_EXCEEDED);
  /* d is empty after the failure: neutral values. */
  s = vzorek_discrete1d_sample_bits(&d, 0x12345678u);
  expect_true("empty discrete1d samples {0, 0, 0}", s.index == 0 && s.pmf == 0.0f && s.reused == 0.0f);
  s = vzorek_discrete1d_sample(NULL, 0.5f);
  expect_true("NULL discrete1d samples {0, 0, 0}", s.index == 0 && s.pmf == 0.0f);
  expect_true("NULL discrete1d pmf is 0", vzorek_discrete1d_pmf(NULL, 0) == 0.0f);
  expect_true("NULL discrete1d len is 0", vzorek_discrete1d_len(NULL) == 0);
  expect_code("discrete1d_init(good)", vzorek_discrete1d_init(&d, good, 3, storage, words), VZOREK_OK);
  expect_true("pmf(2) == 0.75", vzorek_discrete1d_pmf(&d, 2) == 0.75f);
  expect_true("pmf(out of range) == 0", vzorek_discrete1d_pmf(&d, 99) == 0.0f);
  expect_true("sample(NaN) picks bin 0", vzorek_discrete1d_sample(&d, NAN).index == 0);
  expect_true("a zero weight is never drawn", vzorek_discrete1d_sample_bits(&d, 0x40000000u).index == 2);

  expect_code("discrete2d_init(NULL)", vzorek_discrete2d_init(NULL, 3, 2, grid, storage, 64),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("discrete2d_init(0 columns)", vzorek_discrete2d_init(&d2, 0, 2, grid, storage, 64),
              VZOREK_ERROR_EMPTY);
  expect_code("discrete2d_init(columns·rows overflows)",
              vzorek_discrete2d_init(&d2, SIZE_MAX, 2, grid, storage, 64),
              VZOREK_ERROR_CAPACITY_EXCEEDED);
  expect_code("discrete2d_init(storage too small)",
              vzorek_discrete2d_init(&d2, 3, 2, grid, storage, vzorek_discrete2d_storage_words(3, 2) - 1),
              VZOREK_ERROR_CAPACITY_EXCEEDED);
  grid[4] = NAN;
  expect_code("discrete2d_init(NaN)", vzorek_discrete2d_init(&d2, 3, 2, grid, storage, 64),
              VZOREK_ERROR_NON_FINITE);
  expect_true("empty discrete2d pmf is 0", vzorek_discrete2d_pmf(&d2, 0, 0) == 0.0f);
  grid[4] = 5.0f;
  expect_code("discrete2d_init(good)", vzorek_discrete2d_init(&d2, 3, 2, grid, storage, 64), VZOREK_OK);
}

static void envmap_errors(void) {
  float luminance[8] = {1, 2, 3, 4, 0, 0, 0, 0};
  float black[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  float rgb[24];
  uint32_t storage[64];
  vzorek_envmap env;
  vzorek_uvec2 pixel;
  size_t i, words = vzorek_discrete2d_storage_words(4, 2);
  for (i = 0; i < 24; i++) rgb[i] = 0.25f;
  expect_code("envmap_init(NULL)", vzorek_envmap_init(NULL, 4, 2, luminance, storage, words),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("envmap_init(luminance NULL)", vzorek_envmap_init(&env, 4, 2, NULL, storage, words),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("envmap_init(height 0)", vzorek_envmap_init(&env, 4, 0, luminance, storage, words),
              VZOREK_ERROR_EMPTY);
  expect_code("envmap_init(black)", vzorek_envmap_init(&env, 4, 2, black, storage, words),
              VZOREK_ERROR_ZERO_TOTAL);
  expect_code("envmap_init(storage too small)",
              vzorek_envmap_init(&env, 4, 2, luminance, storage, words - 1),
              VZOREK_ERROR_CAPACITY_EXCEEDED);
  expect_true("empty envmap pdf is 0", vzorek_envmap_pdf(&env, vec3(0, 0, 1)) == 0.0f);
  expect_true("empty envmap has no pixel", !vzorek_envmap_pixel(&env, vec3(0, 0, 1), &pixel));
  rgb[7] = -1.0f;
  expect_code("envmap_init_rgb(negative)", vzorek_envmap_init_rgb(&env, 4, 2, rgb, storage, words),
              VZOREK_ERROR_NEGATIVE);
  rgb[7] = INFINITY;
  expect_code("envmap_init_rgb(inf)", vzorek_envmap_init_rgb(&env, 4, 2, rgb, storage, words),
              VZOREK_ERROR_NON_FINITE);
  rgb[7] = 0.25f;
  expect_code("envmap_init_rgb(good)", vzorek_envmap_init_rgb(&env, 4, 2, rgb, storage, words), VZOREK_OK);
  expect_code("envmap_init(good)", vzorek_envmap_init(&env, 4, 2, luminance, storage, words), VZOREK_OK);
  expect_true("envmap pixel(+z) is in row 0",
              vzorek_envmap_pixel(&env, vec3(0, 0, 1), &pixel) && pixel.y == 0);
  expect_true("envmap pixel(NULL out) is false", !vzorek_envmap_pixel(&env, vec3(0, 0, 1), NULL));
  {
    vzorek_vec2 texel, back;
    vzorek_vec3 a, b;
    texel.x = 2.75f;
    texel.y = 1.25f;
    a = vzorek_envmap_texel_direction(&env, texel);
    b = vzorek_latlong_texel_direction(texel, 4, 2);
    expect_true("texel_direction of the map = latlong_texel_direction", memcmp(&a, &b, sizeof a) == 0);
    expect_true("texel_position inverts texel_direction",
                vzorek_envmap_texel_position(&env, a, &back) && fabsf(back.x - texel.x) < 1e-5f &&
                    fabsf(back.y - texel.y) < 1e-5f);
    expect_true("latlong_texel_position agrees",
                vzorek_latlong_texel_position(a, 4, 2, &back) && fabsf(back.x - texel.x) < 1e-5f);
    expect_true("texel_position(0) is false", !vzorek_envmap_texel_position(&env, vec3(0, 0, 0), &back));
    expect_true("texel_position(NULL out) is false", !vzorek_latlong_texel_position(a, 4, 2, NULL));
    expect_true("texel_position on an empty map is false",
                !vzorek_envmap_texel_position(NULL, a, &back));
  }
}

static void phong_errors(void) {
  vzorek_phong p;
  vzorek_brdf_sample s;
  vzorek_vec2 u;
  float c_d, c_s;
  u.x = 0.3f;
  u.y = 0.6f;
  expect_code("phong_init(NULL)", vzorek_phong_init(NULL, vec3(0.5f, 0.5f, 0.5f), vec3(0, 0, 0), 1.0f),
              VZOREK_ERROR_NULL_POINTER);
  expect_code("phong_init(energy)", vzorek_phong_init(&p, vec3(0.2f, 0.7f, 0.1f), vec3(0.4f, 0.4f, 0.4f), 10.0f),
              VZOREK_ERROR_ENERGY_NOT_CONSERVED);
  expect_code("phong_init(negative diffuse)",
              vzorek_phong_init(&p, vec3(0.5f, -0.1f, 0.5f), vec3(0, 0, 0), 1.0f),
              VZOREK_ERROR_OUT_OF_RANGE);
  expect_code("phong_init(NaN exponent)", vzorek_phong_init(&p, vec3(0, 0, 0), vec3(0, 0, 0), NAN),
              VZOREK_ERROR_NON_FINITE);
  expect_true("empty phong samples nothing",
              !vzorek_phong_sample(&p, vec3(0, 0, 1), vec3(0, 0, 1), 0.5f, u, VZOREK_SELECTION_REFLECTANCE, &s));
  expect_code("phong_init(good)", vzorek_phong_init(&p, vec3(0.5f, 0.5f, 0.5f), vec3(0.3f, 0.3f, 0.3f), 20.0f),
              VZOREK_OK);
  expect_true("phong sample with an unknown selection is false",
              !vzorek_phong_sample(&p, vec3(0, 0, 1), vec3(0, 0, 1), 0.5f, u, 3, &s));
  expect_true("phong sample with NULL out is false",
              !vzorek_phong_sample(&p, vec3(0, 0, 1), vec3(0, 0, 1), 0.5f, u, VZOREK_SELECTION_REFLECTANCE, NULL));
  expect_true("phong sample (good)",
              vzorek_phong_sample(&p, vec3(0, 0, 1), vec3(0, 0, 1), 0.5f, u, VZOREK_SELECTION_REFLECTANCE, &s) &&
                  s.pdf > 0.0f);
  expect_true("phong pdf with an unknown selection is 0",
              vzorek_phong_pdf(&p, vec3(0, 0, 1), s.wi, vec3(0, 0, 1), 7) == 0.0f);
  expect_true("selection probabilities with NULL out are false",
              !vzorek_phong_selection_probabilities(&p, VZOREK_SELECTION_VALUE, &c_d, NULL));
  expect_true("selection probabilities sum to 1 under Reflectance",
              vzorek_phong_selection_probabilities(&p, VZOREK_SELECTION_REFLECTANCE, &c_d, &c_s) &&
                  fabsf(c_d + c_s - 1.0f) < 1e-6f);
  expect_true("unknown component is 0",
              vzorek_phong_pdf_component(&p, 2, vec3(0, 0, 1), s.wi, vec3(0, 0, 1)) == 0.0f);
}

static void messages(void) {
  int code, other;
  for (code = VZOREK_OK; code <= VZOREK_ERROR_BAD_TABLE; code++) {
    const char *message = vzorek_error_message(code);
    expect_true("every code has a message", message != NULL && message[0] != '\0');
    for (other = VZOREK_OK; other < code; other++) {
      expect_true("messages are distinct", strcmp(message, vzorek_error_message(other)) != 0);
    }
  }
  expect_true("to_f32 of the top code is VZOREK_ONE_MINUS_EPSILON",
              vzorek_to_f32(0xFFFFFFFFu) == VZOREK_ONE_MINUS_EPSILON && VZOREK_ONE_MINUS_EPSILON < 1.0f);
  expect_true("unknown codes have a message",
              strcmp(vzorek_error_message(-1), "unknown status code") == 0 &&
                  strcmp(vzorek_error_message(1000), "unknown status code") == 0);
}

int errors_check(void) {
  failed_checks = 0;
  sampler_errors();
  discrete_errors();
  envmap_errors();
  phong_errors();
  messages();
  return failed_checks;
}
