// The C quick start (capi/examples/quickstart.c) through vzorek.hpp; prints the same lines.
#include <array>
#include <cstdint>
#include <cstdio>

#include "vzorek.hpp"

int main() {
  const std::array<float, 4> power = {10.0f, 0.0f, 250.0f, 40.0f};
  std::array<std::uint32_t, 16> storage{};
  vzorek::discrete1d lights;
  if (vzorek::status s = lights.init(power, storage); s != vzorek::status::ok) {
    std::fprintf(stderr, "lights: %s\n", vzorek::message(s));
    return 1;
  }
  vzorek::sampler sampler;
  if (vzorek::status s = sampler.init(vzorek::sampler_kind::sobol, 16, 7); s != vzorek::status::ok) {
    std::fprintf(stderr, "sampler: %s\n", vzorek::message(s));
    return 1;
  }
  for (std::uint32_t index = 0; index < 4; index++) {
    sampler.start_pixel_sample(3, 5, index);
    vzorek::discrete_sample light = lights.sample_bits(sampler.next_bits());
    vzorek::vec3 wi = vzorek::sample_cosine_hemisphere(sampler.next_2d());
    std::printf("sample %u: light %zu (pmf %.6f), direction (%.6f, %.6f, %.6f), pdf %.6f\n",
                static_cast<unsigned>(index), light.index, light.pmf, wi.x, wi.y, wi.z,
                vzorek::pdf_cosine_hemisphere(wi));
  }
  return 0;
}
