// vzorek.hpp: a thin C++17 layer over vzorek.h. Value types only (no RAII, no exceptions,
// no allocation): every object is the C struct inside a class with member functions, so it
// can live on the stack, in arrays or in your own containers, and be copied freely.
//
// * Constructors report errors as `vzorek::status` ([[nodiscard]]), never by throwing.
// * Arrays are passed as `vzorek::span<T>`, a two-word view (pointer + size) that converts
//   implicitly from C arrays, std::array, std::vector and anything with data()/size(), and
//   from std::span when the standard library has it (C++20). std::span itself is C++20, so
//   this header keeps its own view to stay C++17.
// * The results are the same bits as the C functions (and the Rust API).
//
// Written by hand (it is not generated); keep it in step with vzorek.h.
#ifndef VZOREK_HPP
#define VZOREK_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#if defined(__has_include)
#if __has_include(<version>)
#include <version>
#endif
#endif
#if defined(__cpp_lib_span)
#include <span>
#endif

#include "vzorek.h"

namespace vzorek {

using vec2 = ::vzorek_vec2;
using vec3 = ::vzorek_vec3;
using uvec2 = ::vzorek_uvec2;
using frame = ::vzorek_frame;
using discrete_sample = ::vzorek_discrete_sample;
using cell_sample = ::vzorek_cell_sample;
using direction_sample = ::vzorek_direction_sample;
using brdf_sample = ::vzorek_brdf_sample;
/// Which word of a table `from_table` rejected (`status::bad_table`), its value and why.
using table_error = ::vzorek_table_error;

/// The status of a constructor: `status::ok` or the error's kind (the VZOREK_ERROR_… codes).
enum class status : int {
  ok = VZOREK_OK,
  null_pointer = VZOREK_ERROR_NULL_POINTER,
  empty = VZOREK_ERROR_EMPTY,
  non_finite = VZOREK_ERROR_NON_FINITE,
  negative = VZOREK_ERROR_NEGATIVE,
  zero_total = VZOREK_ERROR_ZERO_TOTAL,
  capacity_exceeded = VZOREK_ERROR_CAPACITY_EXCEEDED,
  size_mismatch = VZOREK_ERROR_SIZE_MISMATCH,
  out_of_range = VZOREK_ERROR_OUT_OF_RANGE,
  energy_not_conserved = VZOREK_ERROR_ENERGY_NOT_CONSERVED,
  invalid = VZOREK_ERROR_INVALID,
  misaligned = VZOREK_ERROR_MISALIGNED,
  other = VZOREK_ERROR_OTHER,
  bad_table = VZOREK_ERROR_BAD_TABLE,
};

/// A static English description of `s` (never null).
[[nodiscard]] inline const char *message(status s) noexcept {
  return ::vzorek_error_message(static_cast<int>(s));
}

/// A non-owning view of `size` contiguous `T`s: the C++17 stand-in for std::span.
template <class T>
class span {
 public:
  constexpr span() noexcept = default;
  constexpr span(T *data, std::size_t size) noexcept : data_(data), size_(size) {}
  template <std::size_t N>
  constexpr span(T (&array)[N]) noexcept : data_(array), size_(N) {}
  /// From std::array, std::vector or any contiguous container with data() and size() whose
  /// elements convert to T* (so a container of float gives a span<const float>).
  template <class C, class = std::enable_if_t<std::is_convertible_v<
                         decltype(std::declval<C &>().data()), T *>>>
  constexpr span(C &container) noexcept : data_(container.data()), size_(container.size()) {}
#if defined(__cpp_lib_span)
  template <class U, std::size_t E>
  constexpr span(std::span<U, E> s) noexcept : data_(s.data()), size_(s.size()) {}
#endif
  [[nodiscard]] constexpr T *data() const noexcept { return data_; }
  [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }

 private:
  T *data_ = nullptr;
  std::size_t size_ = 0;
};

// ---- fixed point and QMC points ----

[[nodiscard]] inline float to_f32(std::uint32_t fraction) noexcept { return ::vzorek_to_f32(fraction); }
[[nodiscard]] inline std::uint32_t from_f32(float u) noexcept { return ::vzorek_from_f32(u); }
[[nodiscard]] inline std::uint32_t radical_inverse(std::uint32_t base, std::uint64_t index) noexcept {
  return ::vzorek_radical_inverse(base, index);
}
[[nodiscard]] inline float radical_inverse_f32(std::uint32_t base, std::uint64_t index) noexcept {
  return ::vzorek_radical_inverse_f32(base, index);
}
[[nodiscard]] inline std::uint64_t inverse_radical_inverse(std::uint32_t base, std::uint32_t fraction,
                                                           std::uint32_t digits) noexcept {
  return ::vzorek_inverse_radical_inverse(base, fraction, digits);
}
[[nodiscard]] inline std::uint32_t radical_inverse_permuted(std::uint32_t base, std::uint64_t index,
                                                            std::uint32_t seed) noexcept {
  return ::vzorek_radical_inverse_permuted(base, index, seed);
}
[[nodiscard]] inline std::uint32_t radical_inverse_owen(std::uint32_t base, std::uint64_t index,
                                                        std::uint32_t seed) noexcept {
  return ::vzorek_radical_inverse_owen(base, index, seed);
}
[[nodiscard]] inline std::uint32_t owen_scramble_base2(std::uint32_t fraction, std::uint32_t seed) noexcept {
  return ::vzorek_owen_scramble_base2(fraction, seed);
}
[[nodiscard]] inline std::uint32_t halton_base(std::size_t dimension) noexcept { return ::vzorek_halton_base(dimension); }
[[nodiscard]] inline float halton_f32(std::size_t dimension, std::uint64_t index) noexcept {
  return ::vzorek_halton_f32(dimension, index);
}
[[nodiscard]] inline std::uint32_t halton_fixed(std::size_t dimension, std::uint64_t index) noexcept {
  return ::vzorek_halton_fixed(dimension, index);
}
[[nodiscard]] inline vec2 hammersley_2d(std::uint32_t index, std::uint32_t count) noexcept {
  return ::vzorek_hammersley_2d(index, count);
}
[[nodiscard]] inline uvec2 sobol_2d(std::uint32_t index) noexcept { return ::vzorek_sobol_2d(index); }

// ---- warps (local frame, z = normal) ----

#define VZOREK_HPP_WARP(ret, name, params, args) \
  [[nodiscard]] inline ret name params noexcept { return ::vzorek_##name args; }
VZOREK_HPP_WARP(vec2, sample_uniform_disk_polar, (vec2 u), (u))
VZOREK_HPP_WARP(float, pdf_uniform_disk, (vec2 p), (p))
VZOREK_HPP_WARP(vec2, invert_uniform_disk_polar, (vec2 p), (p))
VZOREK_HPP_WARP(vec2, sample_uniform_disk_concentric, (vec2 u), (u))
VZOREK_HPP_WARP(vec2, invert_uniform_disk_concentric, (vec2 p), (p))
VZOREK_HPP_WARP(vec3, sample_uniform_hemisphere, (vec2 u), (u))
VZOREK_HPP_WARP(float, pdf_uniform_hemisphere, (vec3 w), (w))
VZOREK_HPP_WARP(vec2, invert_uniform_hemisphere, (vec3 w), (w))
VZOREK_HPP_WARP(vec3, sample_cosine_hemisphere, (vec2 u), (u))
VZOREK_HPP_WARP(float, pdf_cosine_hemisphere, (vec3 w), (w))
VZOREK_HPP_WARP(vec2, invert_cosine_hemisphere, (vec3 w), (w))
VZOREK_HPP_WARP(vec3, sample_cosine_hemisphere_polar, (vec2 u), (u))
VZOREK_HPP_WARP(vec2, invert_cosine_hemisphere_polar, (vec3 w), (w))
VZOREK_HPP_WARP(vec3, sample_uniform_sphere, (vec2 u), (u))
VZOREK_HPP_WARP(float, pdf_uniform_sphere, (vec3 w), (w))
VZOREK_HPP_WARP(vec2, invert_uniform_sphere, (vec3 w), (w))
VZOREK_HPP_WARP(vec3, sample_uniform_triangle, (vec2 u), (u))
VZOREK_HPP_WARP(float, pdf_uniform_triangle, (vec3 b), (b))
VZOREK_HPP_WARP(vec2, invert_uniform_triangle, (vec3 b), (b))
VZOREK_HPP_WARP(vec3, sample_phong_lobe, (vec2 u, float exponent), (u, exponent))
VZOREK_HPP_WARP(float, pdf_phong_lobe, (vec3 w, float exponent), (w, exponent))
VZOREK_HPP_WARP(vec2, invert_phong_lobe, (vec3 w, float exponent), (w, exponent))
VZOREK_HPP_WARP(vec3, sample_uniform_cone, (vec2 u, float cos_theta_max), (u, cos_theta_max))
VZOREK_HPP_WARP(float, pdf_uniform_cone, (vec3 w, float cos_theta_max), (w, cos_theta_max))
VZOREK_HPP_WARP(vec2, invert_uniform_cone, (vec3 w, float cos_theta_max), (w, cos_theta_max))
VZOREK_HPP_WARP(frame, frame_from_normal, (vec3 n), (n))
VZOREK_HPP_WARP(vec3, frame_to_local, (frame f, vec3 v), (f, v))
VZOREK_HPP_WARP(vec3, frame_to_world, (frame f, vec3 v), (f, v))
VZOREK_HPP_WARP(float, glossy_albedo, (float exponent, float cos_theta_o), (exponent, cos_theta_o))
// The analytic family.
using vec4 = ::vzorek_vec4;
VZOREK_HPP_WARP(float, sample_linear, (float a, float b, float u), (a, b, u))
VZOREK_HPP_WARP(float, pdf_linear, (float a, float b, float x), (a, b, x))
VZOREK_HPP_WARP(float, invert_linear, (float a, float b, float x), (a, b, x))
VZOREK_HPP_WARP(vec2, sample_bilinear, (vec4 w, vec2 u), (w, u))
VZOREK_HPP_WARP(float, pdf_bilinear, (vec4 w, vec2 p), (w, p))
VZOREK_HPP_WARP(vec2, invert_bilinear, (vec4 w, vec2 p), (w, p))
VZOREK_HPP_WARP(float, sample_tent, (float radius, float u), (radius, u))
VZOREK_HPP_WARP(float, pdf_tent, (float radius, float x), (radius, x))
VZOREK_HPP_WARP(float, invert_tent, (float radius, float x), (radius, x))
VZOREK_HPP_WARP(float, sample_exponential, (float rate, float u), (rate, u))
VZOREK_HPP_WARP(float, pdf_exponential, (float rate, float x), (rate, x))
VZOREK_HPP_WARP(float, invert_exponential, (float rate, float x), (rate, x))
VZOREK_HPP_WARP(float, sample_trimmed_exponential, (float rate, float x_max, float u), (rate, x_max, u))
VZOREK_HPP_WARP(float, pdf_trimmed_exponential, (float rate, float x_max, float x), (rate, x_max, x))
VZOREK_HPP_WARP(float, invert_trimmed_exponential, (float rate, float x_max, float x), (rate, x_max, x))
VZOREK_HPP_WARP(float, sample_normal, (float mean, float sigma, float u), (mean, sigma, u))
VZOREK_HPP_WARP(float, pdf_normal, (float mean, float sigma, float x), (mean, sigma, x))
VZOREK_HPP_WARP(float, invert_normal, (float mean, float sigma, float x), (mean, sigma, x))
VZOREK_HPP_WARP(float, sample_logistic, (float scale, float u), (scale, u))
VZOREK_HPP_WARP(float, pdf_logistic, (float scale, float x), (scale, x))
VZOREK_HPP_WARP(float, invert_logistic, (float scale, float x), (scale, x))
VZOREK_HPP_WARP(float, sample_trimmed_logistic, (float scale, float a, float b, float u), (scale, a, b, u))
VZOREK_HPP_WARP(float, pdf_trimmed_logistic, (float scale, float a, float b, float x), (scale, a, b, x))
VZOREK_HPP_WARP(float, invert_trimmed_logistic, (float scale, float a, float b, float x), (scale, a, b, x))
VZOREK_HPP_WARP(float, sample_smoothstep, (float a, float b, float u), (a, b, u))
VZOREK_HPP_WARP(float, pdf_smoothstep, (float a, float b, float x), (a, b, x))
VZOREK_HPP_WARP(float, invert_smoothstep, (float a, float b, float x), (a, b, x))
VZOREK_HPP_WARP(float, sample_visible_wavelength, (float u), (u))
VZOREK_HPP_WARP(float, pdf_visible_wavelength, (float lambda), (lambda))
VZOREK_HPP_WARP(float, invert_visible_wavelength, (float lambda), (lambda))
VZOREK_HPP_WARP(vec3, sample_henyey_greenstein, (float g, vec2 u), (g, u))
VZOREK_HPP_WARP(float, pdf_henyey_greenstein, (float g, float cos_theta), (g, cos_theta))
VZOREK_HPP_WARP(vec2, invert_henyey_greenstein, (float g, vec3 w), (g, w))
VZOREK_HPP_WARP(vec3, sample_von_mises_fisher, (float kappa, vec2 u), (kappa, u))
VZOREK_HPP_WARP(float, pdf_von_mises_fisher, (float kappa, vec3 w), (kappa, w))
VZOREK_HPP_WARP(vec2, invert_von_mises_fisher, (float kappa, vec3 w), (kappa, w))
VZOREK_HPP_WARP(vec3, latlong_texel_direction, (vec2 texel, std::size_t width, std::size_t height),
                (texel, width, height))
#undef VZOREK_HPP_WARP

// ---- samplers ----

enum class sampler_kind : std::uint32_t {
  independent = VZOREK_SAMPLER_INDEPENDENT,
  stratified = VZOREK_SAMPLER_STRATIFIED,
  latin_hypercube = VZOREK_SAMPLER_LATIN_HYPERCUBE,
  halton = VZOREK_SAMPLER_HALTON,
  hammersley = VZOREK_SAMPLER_HAMMERSLEY,
  sobol = VZOREK_SAMPLER_SOBOL,
};

enum class halton_scramble : std::uint32_t {
  owen = VZOREK_HALTON_SCRAMBLE_OWEN,
  digit_permutation = VZOREK_HALTON_SCRAMBLE_DIGIT_PERMUTATION,
  none = VZOREK_HALTON_SCRAMBLE_NONE,
};

/// A per-pixel sample stream of any kind (a `vzorek_sampler` by value). Empty until an
/// `init` succeeds; an empty sampler returns zeros.
class sampler {
 public:
  [[nodiscard]] status init(sampler_kind kind, std::uint32_t samples_per_pixel, std::uint64_t seed) noexcept {
    return static_cast<status>(
        ::vzorek_sampler_init(&raw_, static_cast<std::uint32_t>(kind), samples_per_pixel, seed));
  }
  [[nodiscard]] status init_halton(std::uint32_t samples_per_pixel, std::uint64_t seed, std::uint32_t width,
                                   std::uint32_t height, halton_scramble scramble) noexcept {
    return static_cast<status>(::vzorek_sampler_init_halton(&raw_, samples_per_pixel, seed, width, height,
                                                            static_cast<std::uint32_t>(scramble)));
  }
  [[nodiscard]] status init_stratified(std::uint32_t samples_per_pixel, std::uint64_t seed, bool jitter) noexcept {
    return static_cast<status>(::vzorek_sampler_init_stratified(&raw_, samples_per_pixel, seed, jitter));
  }
  void start_pixel_sample(std::uint32_t x, std::uint32_t y, std::uint32_t index) noexcept {
    ::vzorek_sampler_start_pixel_sample(&raw_, x, y, index);
  }
  [[nodiscard]] float next_1d() noexcept { return ::vzorek_sampler_next_1d(&raw_); }
  [[nodiscard]] vec2 next_2d() noexcept { return ::vzorek_sampler_next_2d(&raw_); }
  /// The next `out.size()` 2D values in one call; returns how many were written.
  std::size_t fill_2d(span<vec2> out) noexcept { return ::vzorek_sampler_fill_2d(&raw_, out.data(), out.size()); }
  [[nodiscard]] ::vzorek_vec4 next_4d() noexcept { return ::vzorek_sampler_next_4d(&raw_); }
  [[nodiscard]] ::vzorek_uvec4 next_4d_bits() noexcept { return ::vzorek_sampler_next_4d_bits(&raw_); }
  [[nodiscard]] std::uint32_t next_bits() noexcept { return ::vzorek_sampler_next_bits(&raw_); }
  [[nodiscard]] uvec2 next_2d_bits() noexcept { return ::vzorek_sampler_next_2d_bits(&raw_); }
  [[nodiscard]] std::uint32_t samples_per_pixel() const noexcept {
    return ::vzorek_sampler_samples_per_pixel(&raw_);
  }
  /// The kind, or UINT32_MAX (as a sampler_kind) while empty.
  [[nodiscard]] sampler_kind kind() const noexcept {
    return static_cast<sampler_kind>(::vzorek_sampler_kind_of(&raw_));
  }
  [[nodiscard]] ::vzorek_sampler *raw() noexcept { return &raw_; }

 private:
  ::vzorek_sampler raw_{};
};

// ---- distributions in caller storage ----

/// `columns × rows` is representable and differs from `values` (the C call reports a zero
/// dimension or an overflowing product itself, before reading any value).
[[nodiscard]] constexpr bool cells_differ(std::size_t columns, std::size_t rows, std::size_t values) noexcept {
  return columns != 0 && rows != 0 && rows <= SIZE_MAX / columns && columns * rows != values;
}

/// The `envmap::set_orientation` frame that reads a lat-long image as Mitsuba 3 and
/// Blender do, with world +y up.
[[nodiscard]] inline frame mitsuba_to_world() noexcept { return ::vzorek_mitsuba_to_world(); }

/// A discrete distribution whose table lives in a caller's `uint32_t` array (which must
/// outlive it and stay unwritten).
class discrete1d {
 public:
  [[nodiscard]] static std::size_t storage_words(std::size_t bins) noexcept {
    return ::vzorek_discrete1d_storage_words(bins);
  }
  [[nodiscard]] status init(span<const float> weights, span<std::uint32_t> storage) noexcept {
    return static_cast<status>(
        ::vzorek_discrete1d_init(&raw_, weights.data(), weights.size(), storage.data(), storage.size()));
  }
  /// Loads a table an earlier build wrote out (`table()`), in place: it must outlive the
  /// object and stay unwritten (a `static const` array in flash, say). `error`, when given,
  /// names the bad word of a `status::bad_table`.
  [[nodiscard]] status from_table(span<const std::uint32_t> table, table_error *error = nullptr) noexcept {
    return static_cast<status>(::vzorek_discrete1d_from_table(&raw_, table.data(), table.size(), error));
  }
  /// The words `from_table` loads back (empty for an empty object).
  [[nodiscard]] span<const std::uint32_t> table() const noexcept {
    std::size_t words = 0;
    const std::uint32_t *data = ::vzorek_discrete1d_table(&raw_, &words);
    return span<const std::uint32_t>(data, words);
  }
  [[nodiscard]] discrete_sample sample(float u) const noexcept { return ::vzorek_discrete1d_sample(&raw_, u); }
  [[nodiscard]] discrete_sample sample_bits(std::uint32_t u) const noexcept {
    return ::vzorek_discrete1d_sample_bits(&raw_, u);
  }
  [[nodiscard]] float pmf(std::size_t index) const noexcept { return ::vzorek_discrete1d_pmf(&raw_, index); }
  [[nodiscard]] std::uint64_t cdf_bits(std::size_t index) const noexcept {
    return ::vzorek_discrete1d_cdf_bits(&raw_, index);
  }
  [[nodiscard]] float invert(std::size_t index, float within) const noexcept {
    return ::vzorek_discrete1d_invert(&raw_, index, within);
  }
  [[nodiscard]] std::uint32_t invert_bits(std::size_t index, std::uint32_t within) const noexcept {
    return ::vzorek_discrete1d_invert_bits(&raw_, index, within);
  }
  [[nodiscard]] std::size_t size() const noexcept { return ::vzorek_discrete1d_len(&raw_); }
  [[nodiscard]] double weight_sum() const noexcept { return ::vzorek_discrete1d_weight_sum(&raw_); }
  [[nodiscard]] const ::vzorek_discrete1d *raw() const noexcept { return &raw_; }

 private:
  ::vzorek_discrete1d raw_{};
};

/// A discrete distribution over a `columns × rows` grid, in caller storage.
class discrete2d {
 public:
  [[nodiscard]] static std::size_t storage_words(std::size_t columns, std::size_t rows) noexcept {
    return ::vzorek_discrete2d_storage_words(columns, rows);
  }
  [[nodiscard]] status init(std::size_t columns, std::size_t rows, span<const float> weights,
                            span<std::uint32_t> storage) noexcept {
    if (cells_differ(columns, rows, weights.size())) return status::size_mismatch;
    return static_cast<status>(
        ::vzorek_discrete2d_init(&raw_, columns, rows, weights.data(), storage.data(), storage.size()));
  }
  /// Loads the `columns × rows` table an earlier build wrote out (`table()`), in place.
  [[nodiscard]] status from_table(std::size_t columns, std::size_t rows, span<const std::uint32_t> table,
                                  table_error *error = nullptr) noexcept {
    return static_cast<status>(::vzorek_discrete2d_from_table(&raw_, columns, rows, table.data(), table.size(), error));
  }
  /// The words `from_table` loads back (empty for an empty object).
  [[nodiscard]] span<const std::uint32_t> table() const noexcept {
    std::size_t words = 0;
    const std::uint32_t *data = ::vzorek_discrete2d_table(&raw_, &words);
    return span<const std::uint32_t>(data, words);
  }
  [[nodiscard]] cell_sample sample(vec2 u) const noexcept { return ::vzorek_discrete2d_sample(&raw_, u); }
  [[nodiscard]] cell_sample sample_bits(uvec2 u) const noexcept { return ::vzorek_discrete2d_sample_bits(&raw_, u); }
  [[nodiscard]] cell_sample sample_reusing(float u) const noexcept {
    return ::vzorek_discrete2d_sample_reusing(&raw_, u);
  }
  [[nodiscard]] float pmf(std::size_t column, std::size_t row) const noexcept {
    return ::vzorek_discrete2d_pmf(&raw_, column, row);
  }
  [[nodiscard]] float row_pmf(std::size_t row) const noexcept { return ::vzorek_discrete2d_row_pmf(&raw_, row); }
  [[nodiscard]] vec2 invert(std::size_t column, std::size_t row, vec2 within) const noexcept {
    return ::vzorek_discrete2d_invert(&raw_, column, row, within);
  }

  [[nodiscard]] const ::vzorek_discrete2d *raw() const noexcept { return &raw_; }

 private:
  ::vzorek_discrete2d raw_{};
};

/// Importance sampling of directions by a lat-long environment map, in caller storage.
class envmap {
 public:
  [[nodiscard]] static std::size_t storage_words(std::size_t width, std::size_t height) noexcept {
    return ::vzorek_discrete2d_storage_words(width, height);
  }
  [[nodiscard]] status init(std::size_t width, std::size_t height, span<const float> luminance,
                            span<std::uint32_t> storage) noexcept {
    if (cells_differ(width, height, luminance.size())) return status::size_mismatch;
    return static_cast<status>(
        ::vzorek_envmap_init(&raw_, width, height, luminance.data(), storage.data(), storage.size()));
  }
  /// From `r g b` triples (`3 · width · height` floats).
  [[nodiscard]] status init_rgb(std::size_t width, std::size_t height, span<const float> rgb,
                                span<std::uint32_t> storage) noexcept {
    if (rgb.size() % 3 != 0 || cells_differ(width, height, rgb.size() / 3)) return status::size_mismatch;
    return static_cast<status>(
        ::vzorek_envmap_init_rgb(&raw_, width, height, rgb.data(), storage.data(), storage.size()));
  }
  /// Loads the `width × height` table an earlier build wrote out (`table()`), in place; the
  /// orientation is the identity (it is not in the table).
  [[nodiscard]] status from_table(std::size_t width, std::size_t height, span<const std::uint32_t> table,
                                  table_error *error = nullptr) noexcept {
    return static_cast<status>(::vzorek_envmap_from_table(&raw_, width, height, table.data(), table.size(), error));
  }
  /// The words `from_table` loads back (empty for an empty object).
  [[nodiscard]] span<const std::uint32_t> table() const noexcept {
    std::size_t words = 0;
    const std::uint32_t *data = ::vzorek_envmap_table(&raw_, &words);
    return span<const std::uint32_t>(data, words);
  }
  /// Orients the map in the world (map → world); `status::out_of_range` for a frame that is
  /// not orthonormal (the orientation is kept).
  [[nodiscard]] status set_orientation(frame to_world) noexcept {
    return static_cast<status>(::vzorek_envmap_set_orientation(&raw_, to_world));
  }
  [[nodiscard]] frame orientation() const noexcept { return ::vzorek_envmap_orientation(&raw_); }
  /// `row · width + column` of `pixel` (clamped into the map): where its radiance is.
  [[nodiscard]] std::size_t texel_index(uvec2 pixel) const noexcept { return ::vzorek_envmap_texel_index(&raw_, pixel); }
  [[nodiscard]] direction_sample sample(vec2 u) const noexcept { return ::vzorek_envmap_sample(&raw_, u); }
  [[nodiscard]] float pdf(vec3 direction) const noexcept { return ::vzorek_envmap_pdf(&raw_, direction); }
  [[nodiscard]] vec2 invert(vec3 direction) const noexcept { return ::vzorek_envmap_invert(&raw_, direction); }
  /// The pixel `direction` looks up; false for a zero or non-finite direction.
  [[nodiscard]] bool pixel(vec3 direction, uvec2 &out) const noexcept {
    return ::vzorek_envmap_pixel(&raw_, direction, &out);
  }
  [[nodiscard]] vec3 texel_direction(vec2 texel) const noexcept { return ::vzorek_envmap_texel_direction(&raw_, texel); }
  /// The continuous texel coordinates of `direction`; false for a zero or non-finite one.
  [[nodiscard]] bool texel_position(vec3 direction, vec2 &out) const noexcept {
    return ::vzorek_envmap_texel_position(&raw_, direction, &out);
  }
  [[nodiscard]] double pixel_solid_angle(std::size_t row) const noexcept {
    return ::vzorek_envmap_pixel_solid_angle(&raw_, row);
  }

  [[nodiscard]] const ::vzorek_envmap *raw() const noexcept { return &raw_; }

 private:
  ::vzorek_envmap raw_{};
};

// ---- the Phong BRDF ----

enum class selection : std::uint32_t {
  reflectance = VZOREK_SELECTION_REFLECTANCE,
  reflectance_with_absorption = VZOREK_SELECTION_REFLECTANCE_WITH_ABSORPTION,
  value = VZOREK_SELECTION_VALUE,
};

enum class component : std::uint32_t {
  diffuse = VZOREK_COMPONENT_DIFFUSE,
  glossy = VZOREK_COMPONENT_GLOSSY,
};

/// A physically plausible Phong material (`diffuse + specular ≤ 1` per channel).
class phong {
 public:
  [[nodiscard]] status init(vec3 diffuse, vec3 specular, float exponent) noexcept {
    return static_cast<status>(::vzorek_phong_init(&raw_, diffuse, specular, exponent));
  }
  /// A sampled direction into `out`; false when absorbed (out untouched).
  [[nodiscard]] bool sample(vec3 wo, vec3 n, float u_select, vec2 u, selection s, brdf_sample &out) const noexcept {
    return ::vzorek_phong_sample(&raw_, wo, n, u_select, u, static_cast<std::uint32_t>(s), &out);
  }
  [[nodiscard]] vec3 eval(vec3 wo, vec3 wi, vec3 n) const noexcept { return ::vzorek_phong_eval(&raw_, wo, wi, n); }
  [[nodiscard]] float pdf(vec3 wo, vec3 wi, vec3 n, selection s) const noexcept {
    return ::vzorek_phong_pdf(&raw_, wo, wi, n, static_cast<std::uint32_t>(s));
  }
  [[nodiscard]] vec3 albedo(vec3 wo, vec3 n) const noexcept { return ::vzorek_phong_albedo(&raw_, wo, n); }
  /// `{c_d, c_s}`, or `{0, 0}` while empty.
  [[nodiscard]] std::array<float, 2> selection_probabilities(selection s) const noexcept {
    std::array<float, 2> p{0.0f, 0.0f};
    if (!::vzorek_phong_selection_probabilities(&raw_, static_cast<std::uint32_t>(s), &p[0], &p[1])) {
      p = {0.0f, 0.0f};
    }
    return p;
  }
  [[nodiscard]] bool sample_component(component c, vec3 wo, vec3 n, vec2 u, vec3 &wi) const noexcept {
    return ::vzorek_phong_sample_component(&raw_, static_cast<std::uint32_t>(c), wo, n, u, &wi);
  }
  [[nodiscard]] vec3 eval_component(component c, vec3 wo, vec3 wi, vec3 n) const noexcept {
    return ::vzorek_phong_eval_component(&raw_, static_cast<std::uint32_t>(c), wo, wi, n);
  }
  [[nodiscard]] float pdf_component(component c, vec3 wo, vec3 wi, vec3 n) const noexcept {
    return ::vzorek_phong_pdf_component(&raw_, static_cast<std::uint32_t>(c), wo, wi, n);
  }

  [[nodiscard]] const ::vzorek_phong *raw() const noexcept { return &raw_; }

 private:
  ::vzorek_phong raw_{};
};

}  // namespace vzorek

#endif
