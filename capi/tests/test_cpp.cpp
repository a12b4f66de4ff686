// The C++17 test of the C ABI: the golden replay and the error checks compiled as C++
// (golden.c and errors.c), then vzorek.hpp: every wrapper against the C call it wraps, over
// the golden inputs, with allocation forbidden (when linked with no_malloc.c), and its
// statuses and views.
//
//   test_cpp path/to/tests/golden/vectors.txt
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "errors.h"
#include "golden.h"
#include "tables.h"
#include "vzorek.hpp"

namespace {

int failures = 0;

void expect(bool condition, const char *what) {
  if (!condition) {
    std::fprintf(stderr, "hpp: %s does not hold\n", what);
    failures++;
  }
}

bool same(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(vzorek::vec2 a, vzorek::vec2 b) { return same(a.x, b.x) && same(a.y, b.y); }
bool same(vzorek::vec3 a, vzorek::vec3 b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }

float from_bits(std::uint32_t bits) {
  float x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// The wrappers give the C functions' bits, over the golden 2D inputs.
void warps_match(const std::vector<vzorek::vec2> &pairs) {
  for (vzorek::vec2 u : pairs) {
    vzorek::vec3 w = vzorek::sample_cosine_hemisphere(u);
    expect(same(w, ::vzorek_sample_cosine_hemisphere(u)), "sample_cosine_hemisphere");
    expect(same(vzorek::pdf_cosine_hemisphere(w), ::vzorek_pdf_cosine_hemisphere(w)), "pdf_cosine_hemisphere");
    expect(same(vzorek::invert_cosine_hemisphere(w), ::vzorek_invert_cosine_hemisphere(w)),
           "invert_cosine_hemisphere");
    w = vzorek::sample_phong_lobe(u, 20.0f);
    expect(same(w, ::vzorek_sample_phong_lobe(u, 20.0f)), "sample_phong_lobe");
    expect(same(vzorek::pdf_phong_lobe(w, 20.0f), ::vzorek_pdf_phong_lobe(w, 20.0f)), "pdf_phong_lobe");
    expect(same(vzorek::sample_uniform_disk_concentric(u), ::vzorek_sample_uniform_disk_concentric(u)),
           "sample_uniform_disk_concentric");
    expect(same(vzorek::sample_uniform_cone(u, 0.5f), ::vzorek_sample_uniform_cone(u, 0.5f)), "sample_uniform_cone");
    vzorek::frame f = vzorek::frame_from_normal(vzorek::vec3{u.x - 0.5f, 0.25f, 1.0f});
    expect(same(vzorek::frame_to_world(f, w), ::vzorek_frame_to_world(f, w)), "frame_to_world");
  }
  for (vzorek::vec2 u : pairs) {
    expect(same(vzorek::sample_normal(0.5f, 2.0f, u.x), ::vzorek_sample_normal(0.5f, 2.0f, u.x)), "sample_normal");
    expect(same(vzorek::sample_henyey_greenstein(0.3f, u), ::vzorek_sample_henyey_greenstein(0.3f, u)),
           "sample_henyey_greenstein");
    const vzorek::vec4 w{1.0f, 2.0f, 3.0f, 4.0f};
    expect(same(vzorek::sample_bilinear(w, u), ::vzorek_sample_bilinear(w, u)), "sample_bilinear");
  }
  expect(vzorek::radical_inverse(3, 5) == ::vzorek_radical_inverse(3, 5), "radical_inverse");
  expect(vzorek::sobol_2d(17).y == ::vzorek_sobol_2d(17).y, "sobol_2d");
  expect(same(vzorek::to_f32(0xFFFFFFFFu), VZOREK_ONE_MINUS_EPSILON), "to_f32 of the top code is 1 - eps");
}

void samplers_match() {
  const vzorek::sampler_kind kinds[] = {vzorek::sampler_kind::independent, vzorek::sampler_kind::stratified,
                                        vzorek::sampler_kind::latin_hypercube, vzorek::sampler_kind::halton,
                                        vzorek::sampler_kind::hammersley, vzorek::sampler_kind::sobol};
  for (vzorek::sampler_kind kind : kinds) {
    vzorek::sampler s;
    ::vzorek_sampler c;
    expect(s.init(kind, 16, 99) == vzorek::status::ok, "sampler init");
    expect(::vzorek_sampler_init(&c, static_cast<std::uint32_t>(kind), 16, 99) == VZOREK_OK, "C sampler init");
    expect(s.kind() == kind && s.samples_per_pixel() == 16, "sampler kind and spp");
    for (std::uint32_t index = 0; index < 20; index++) {
      s.start_pixel_sample(7, 11, index);
      ::vzorek_sampler_start_pixel_sample(&c, 7, 11, index);
      expect(same(s.next_2d(), ::vzorek_sampler_next_2d(&c)), "sampler next_2d");
      expect(same(s.next_1d(), ::vzorek_sampler_next_1d(&c)), "sampler next_1d");
      expect(s.next_bits() == ::vzorek_sampler_next_bits(&c), "sampler next_bits");
      vzorek_vec4 a = s.next_4d(), b = ::vzorek_sampler_next_4d(&c);
      expect(std::memcmp(&a, &b, sizeof a) == 0, "sampler next_4d");
      vzorek::vec2 filled[3];
      expect(s.fill_2d(filled) == 3, "sampler fill_2d");
      for (vzorek::vec2 v : filled) expect(same(v, ::vzorek_sampler_next_2d(&c)), "sampler fill_2d values");
    }
  }
  vzorek::sampler s;
  expect(s.init(vzorek::sampler_kind::sobol, 0, 1) == vzorek::status::invalid, "spp 0 is invalid");
  expect(s.init(static_cast<vzorek::sampler_kind>(42), 4, 1) == vzorek::status::invalid, "unknown kind is invalid");
  expect(s.init_halton(4, 1, 0, 4, vzorek::halton_scramble::owen) == vzorek::status::empty, "Halton width 0");
  expect(s.init_stratified(4, 1, false) == vzorek::status::ok, "stratified without jitter");
}

void distributions_match() {
  // A span from std::vector, std::array and a C array.
  std::vector<float> weights = {0.0f, 1.0f, 3.5f, 0.0f, 2.0f};
  std::array<std::uint32_t, 12> words{};
  vzorek::discrete1d d;
  expect(vzorek::discrete1d::storage_words(5) == 12, "storage_words(5)");
  expect(d.init(weights, words) == vzorek::status::ok, "discrete1d from std::vector and std::array");
  expect(d.size() == 5 && d.weight_sum() == 6.5, "discrete1d size and sum");
  for (std::uint32_t u : {0u, 1u, 0x80000000u, 0xDEADBEEFu, 0xFFFFFFFFu}) {
    vzorek::discrete_sample a = d.sample_bits(u);
    ::vzorek_discrete_sample b = ::vzorek_discrete1d_sample_bits(d.raw(), u);
    expect(a.index == b.index && same(a.pmf, b.pmf) && same(a.reused, b.reused), "discrete1d sample_bits");
  }
  std::array<std::uint32_t, 4> small{};
  vzorek::discrete1d e;
  expect(e.init(weights, small) == vzorek::status::capacity_exceeded, "too-small storage");
  float nan_weights[] = {1.0f, NAN};
  expect(e.init(nan_weights, words) == vzorek::status::non_finite, "NaN weight");
  float zero_weights[] = {0.0f, 0.0f};
  expect(e.init(zero_weights, words) == vzorek::status::zero_total, "zero total");
  expect(e.init(vzorek::span<const float>(), words) == vzorek::status::null_pointer, "empty span is NULL");
  expect(std::strcmp(vzorek::message(vzorek::status::zero_total), "every weight is zero") == 0, "message");

  float grid[6] = {1, 2, 3, 4, 5, 6};
  std::uint32_t grid_words[64];
  vzorek::discrete2d d2;
  expect(d2.init(3, 2, grid, grid_words) == vzorek::status::ok, "discrete2d");
  expect(d2.init(4, 2, grid, grid_words) == vzorek::status::size_mismatch, "discrete2d size mismatch");
  vzorek::envmap env;
  std::vector<float> sky(8 * 4, 1.0f);
  std::vector<std::uint32_t> env_words(vzorek::envmap::storage_words(8, 4));
  expect(env.init(8, 4, sky, env_words) == vzorek::status::ok, "envmap");
  vzorek::direction_sample s = env.sample(vzorek::vec2{0.3f, 0.6f});
  expect(same(env.pdf(s.direction), s.pdf), "envmap pdf at its own sample");
  vzorek::uvec2 pixel{};
  expect(env.pixel(s.direction, pixel) && pixel.x == s.pixel.x && pixel.y == s.pixel.y, "envmap pixel");
  expect(env.texel_index(pixel) == pixel.y * 8 + pixel.x, "envmap texel_index");

  // Tables written out and loaded back through the wrappers.
  std::vector<std::uint32_t> written(d.table().data(), d.table().data() + d.table().size());
  vzorek::discrete1d loaded;
  expect(written.size() == 12 && loaded.from_table(written) == vzorek::status::ok, "discrete1d from_table");
  expect(loaded.table().data() == written.data() && loaded.size() == 5, "discrete1d table of a loaded one");
  for (std::uint32_t u : {0u, 1u, 0x80000000u, 0xDEADBEEFu, 0xFFFFFFFFu}) {
    vzorek::discrete_sample a = d.sample_bits(u), b = loaded.sample_bits(u);
    expect(a.index == b.index && same(a.pmf, b.pmf) && same(a.reused, b.reused), "loaded discrete1d sample_bits");
  }
  written[0] = 7;  // the first bin must start at 0
  vzorek::table_error bad{};
  expect(loaded.from_table(written, &bad) == vzorek::status::bad_table && bad.index == 0 && bad.value == 7,
         "discrete1d bad_table names word 0");
  expect(std::strcmp(bad.reason, "the first bin does not start at 0") == 0, "bad_table reason");
  expect(loaded.size() == 0 && loaded.table().size() == 0, "a failed load is empty");
  vzorek::discrete2d d2_loaded;
  expect(d2_loaded.from_table(3, 2, d2.table()) == vzorek::status::ok &&
             same(d2_loaded.pmf(2, 1), d2.pmf(2, 1)),
         "discrete2d from_table");
  vzorek::envmap env_loaded;
  expect(env_loaded.from_table(8, 4, env.table()) == vzorek::status::ok, "envmap from_table");
  expect(env.set_orientation(vzorek::mitsuba_to_world()) == vzorek::status::ok &&
             env_loaded.set_orientation(env.orientation()) == vzorek::status::ok,
         "envmap set_orientation");
  vzorek::direction_sample a = env.sample(vzorek::vec2{0.3f, 0.6f}), b = env_loaded.sample(vzorek::vec2{0.3f, 0.6f});
  expect(same(a.direction, b.direction) && same(a.pdf, b.pdf) && a.direction.y != s.direction.y,
         "oriented loaded envmap samples as the built one");
  vzorek::frame skewed = vzorek::mitsuba_to_world();
  skewed.z.y = 3.0f;
  expect(env_loaded.set_orientation(skewed) == vzorek::status::out_of_range, "not orthonormal");
  expect(std::strcmp(vzorek::message(vzorek::status::bad_table), vzorek::message(vzorek::status::other)) != 0,
         "bad_table has its own message");
}

void phong_matches() {
  vzorek::phong p;
  expect(p.init(vzorek::vec3{0.5f, 0.4f, 0.3f}, vzorek::vec3{0.3f, 0.3f, 0.3f}, 20.0f) == vzorek::status::ok,
         "phong init");
  expect(p.init(vzorek::vec3{0.8f, 0.8f, 0.8f}, vzorek::vec3{0.3f, 0.3f, 0.3f}, 20.0f) ==
             vzorek::status::energy_not_conserved,
         "energy");
  expect(p.init(vzorek::vec3{0.5f, 0.4f, 0.3f}, vzorek::vec3{0.3f, 0.3f, 0.3f}, 20.0f) == vzorek::status::ok,
         "phong re-init");
  vzorek::brdf_sample s{};
  const vzorek::vec3 wo{0.0f, 0.6f, 0.8f}, n{0.0f, 0.0f, 1.0f};
  expect(p.sample(wo, n, 0.3f, vzorek::vec2{0.2f, 0.7f}, vzorek::selection::reflectance, s), "phong sample");
  expect(same(p.pdf(wo, s.wi, n, vzorek::selection::reflectance), s.pdf), "phong pdf = sample pdf (Reflectance)");
  std::array<float, 2> c = p.selection_probabilities(vzorek::selection::reflectance_with_absorption);
  float c_d = -1.0f, c_s = -1.0f;
  expect(::vzorek_phong_selection_probabilities(
             p.raw(), VZOREK_SELECTION_REFLECTANCE_WITH_ABSORPTION, &c_d, &c_s),
         "C selection probabilities");
  expect(same(c[0], c_d) && same(c[1], c_s) && c[0] + c[1] <= 1.0f, "selection probabilities (Russian roulette)");
}

std::vector<vzorek::vec2> golden_pairs() {
  std::vector<vzorek::vec2> pairs;
  std::uint32_t x, y;
  while (golden_next("inputs.unit_pair", &x) && golden_next("inputs.unit_pair", &y)) {
    pairs.push_back(vzorek::vec2{from_bits(x), from_bits(y)});
  }
  return pairs;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s vectors.txt\n", argv[0]);
    return 2;
  }
  if (golden_load(argv[1]) != 0) return 1;
  std::printf("C++17 test of vzorek.h and vzorek.hpp\n");
  std::fflush(stdout);
  alloc_guard(1);
  std::size_t compared = golden_replay();
  alloc_guard(0);
  int problems = golden_report();
  alloc_guard(1);
  problems += errors_check();
  problems += tables_check();
  alloc_guard(0);

  // The golden pairs were consumed by the replay; reload them for the wrapper checks.
  if (golden_load(argv[1]) != 0) return 1;
  std::vector<vzorek::vec2> pairs = golden_pairs();
  alloc_guard(1);
  warps_match(pairs);
  samplers_match();
  alloc_guard(0);
  distributions_match();  // std::vector allocates: outside the guard
  alloc_guard(1);
  phong_matches();
  alloc_guard(0);

  problems += failures;
  if (compared == 0 || pairs.empty()) problems++;
  std::printf("%s\n", problems == 0 ? "C++17 test: ok" : "C++17 test: FAILED");
  return problems == 0 ? 0 : 1;
}
