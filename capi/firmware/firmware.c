/* A C program that uses the C ABI the way firmware would (static storage, no heap, no libc):
 * a light-selection distribution, built in RAM and loaded from a table in flash, a Sobol
 * stream warped to cosine-weighted directions, a Phong bounce and the error path. It prints `name 0xBITS` lines through platform_write.
 *
 * Built twice by .ci/capi.sh: for the Cortex-M4F (arm-none-eabi-gcc, with startup.c, linked
 * against the thumbv7em-none-eabihf libvzorek_c.a, run under QEMU mps2-an386 with
 * semihosting) and for the host (with host.c, against the x86_64 library). The two outputs
 * must be identical: the same bits through the C ABI on both targets. */
#include <stddef.h>
#include <stdint.h>

#include "vzorek.h"

void platform_write(const char *text);

static void put_hex(const char *name, uint32_t bits) {
  char line[96];
  size_t at = 0;
  int k;
  while (*name != '\0' && at < sizeof line - 13) line[at++] = *name++;
  line[at++] = ' ';
  line[at++] = '0';
  line[at++] = 'x';
  for (k = 0; k < 8; k++) line[at++] = "0123456789abcdef"[(bits >> (28 - 4 * k)) & 15u];
  line[at++] = '\n';
  line[at] = '\0';
  platform_write(line);
}

static uint32_t bits_of(float x) {
  union {
    float f;
    uint32_t u;
  } v;
  v.f = x;
  return v.u;
}

static void put_vec3(const char *name, vzorek_vec3 v) {
  put_hex(name, bits_of(v.x));
  put_hex(name, bits_of(v.y));
  put_hex(name, bits_of(v.z));
}

/* Light powers: zero and tiny ones included (a tiny one must stay reachable). */
static const float light_power[6] = {0.0f, 120.0f, 1.0e-20f, 35.5f, 0.0f, 800.0f};
static uint32_t light_storage[16];
/* The table vzorek_discrete1d_init writes for light_power (vzorek_discrete1d_table), kept in
 * flash (.rodata) and read there by vzorek_discrete1d_from_table. */
static const uint32_t light_table[14] = {
    0x00000000u, 0x00000000u, 0x202694b2u, 0x202694b3u, 0x29a97605u, 0x29a97605u, 0x00000001u,
    0x00000005u, 0x00000005u, 0x00000005u, 0x00000005u, 0x00000005u, 0x00000005u, 0x00000004u};

int firmware_main(void) {
  vzorek_discrete1d lights, flash_lights;
  vzorek_table_error bad;
  vzorek_sampler sampler;
  vzorek_phong phong;
  vzorek_vec3 diffuse, specular, wo, n;
  uint32_t pixel, index, differ;
  int status, table_status;

  status = vzorek_discrete1d_init(&lights, light_power, 6, light_storage,
                                  vzorek_discrete1d_storage_words(6));
  put_hex("discrete1d_init", (uint32_t)status);
  table_status = vzorek_discrete1d_from_table(&flash_lights, light_table, 14, &bad);
  put_hex("discrete1d_from_table", (uint32_t)table_status);
  {
    size_t words = 0, k;
    const uint32_t *built = vzorek_discrete1d_table(&lights, &words);
    differ = built == NULL || words != 14;
    for (k = 0; k < words && k < 14; k++) differ |= built[k] != light_table[k];
    put_hex("discrete1d_table.differs_from_flash", differ);
  }
  status = vzorek_sampler_init(&sampler, VZOREK_SAMPLER_SOBOL, 16, 2026);
  put_hex("sampler_init", (uint32_t)status);
  put_hex("sampler_init.spp0", (uint32_t)vzorek_sampler_init(NULL, VZOREK_SAMPLER_SOBOL, 16, 1));
  diffuse.x = 0.5f, diffuse.y = 0.4f, diffuse.z = 0.3f;
  specular.x = specular.y = specular.z = 0.3f;
  put_hex("phong_init", (uint32_t)vzorek_phong_init(&phong, diffuse, specular, 20.0f));
  wo.x = 0.0f, wo.y = 0.6f, wo.z = 0.8f;
  n.x = 0.0f, n.y = 0.0f, n.z = 1.0f;

  for (pixel = 0; pixel < 3; pixel++) {
    for (index = 0; index < 4; index++) {
      vzorek_discrete_sample light, flash_light;
      vzorek_brdf_sample bounce;
      uint32_t u_light;
      vzorek_vec2 u;
      vzorek_sampler_start_pixel_sample(&sampler, pixel * 17, pixel + 3, index);
      u_light = vzorek_sampler_next_bits(&sampler);
      light = vzorek_discrete1d_sample_bits(&lights, u_light);
      put_hex("light.index", (uint32_t)light.index);
      put_hex("light.pmf", bits_of(light.pmf));
      flash_light = vzorek_discrete1d_sample_bits(&flash_lights, u_light);
      put_hex("flash_light.index", (uint32_t)flash_light.index);
      put_hex("flash_light.pmf", bits_of(flash_light.pmf));
      u = vzorek_sampler_next_2d(&sampler);
      put_vec3("cosine_hemisphere", vzorek_sample_cosine_hemisphere(u));
      u = vzorek_sampler_next_2d(&sampler);
      if (vzorek_phong_sample(&phong, wo, n, vzorek_sampler_next_1d(&sampler), u,
                              VZOREK_SELECTION_REFLECTANCE, &bounce)) {
        put_vec3("phong.wi", bounce.wi);
        put_hex("phong.pdf", bits_of(bounce.pdf));
      } else {
        put_hex("phong.none", 0);
      }
    }
  }
  put_hex("halton_f32", bits_of(vzorek_halton_f32(3, 12345)));
  put_hex("radical_inverse", vzorek_radical_inverse(7, 987654321u));
  return status == VZOREK_OK && table_status == VZOREK_OK && differ == 0 ? 0 : 1;
}
