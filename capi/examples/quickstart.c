/* The C quick start of the README: pick a light by power, sample a cosine-weighted bounce
 * with a Sobol stream, in caller-owned storage (nothing allocates).
 *
 *   cc -std=c11 quickstart.c $(pkg-config --cflags --libs vzorek)
 */
#include <stdio.h>

#include "vzorek.h"

int main(void) {
  static const float power[4] = {10.0f, 0.0f, 250.0f, 40.0f};
  uint32_t storage[16]; /* >= vzorek_discrete1d_storage_words(4) */
  vzorek_discrete1d lights;
  vzorek_sampler sampler;
  uint32_t index;
  int status = vzorek_discrete1d_init(&lights, power, 4, storage, sizeof storage / sizeof storage[0]);
  if (status != VZOREK_OK) {
    fprintf(stderr, "lights: %s\n", vzorek_error_message(status));
    return 1;
  }
  status = vzorek_sampler_init(&sampler, VZOREK_SAMPLER_SOBOL, 16, 7);
  if (status != VZOREK_OK) {
    fprintf(stderr, "sampler: %s\n", vzorek_error_message(status));
    return 1;
  }
  for (index = 0; index < 4; index++) {
    vzorek_discrete_sample light;
    vzorek_vec3 wi;
    vzorek_sampler_start_pixel_sample(&sampler, 3, 5, index);
    light = vzorek_discrete1d_sample_bits(&lights, vzorek_sampler_next_bits(&sampler));
    wi = vzorek_sample_cosine_hemisphere(vzorek_sampler_next_2d(&sampler));
    printf("sample %u: light %zu (pmf %.6f), direction (%.6f, %.6f, %.6f), pdf %.6f\n", (unsigned)index,
           light.index, light.pmf, wi.x, wi.y, wi.z, vzorek_pdf_cosine_hemisphere(wi));
  }
  return 0;
}
