// The inner loops of the band solvers, one row at a time: portable (SSE2 on
// x86-64, plain C++ elsewhere) and AVX2, chosen once at run time on x86 with
// GCC or Clang, so that one binary runs everywhere and uses the wider
// registers where the processor has them. Both give the same results bit
// for bit: min and + are exact per element whatever the vector width.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_BAND_ROW_KERNELS_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_BAND_ROW_KERNELS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define FUZZYMORPH_HAS_AVX2_KERNELS 1
#include <immintrin.h>
#endif

namespace fuzzymorph {
namespace internal {

/// out[t] = min(north_east[t], east[t]) + weights[t] for t < width, and bit
/// t of `bits` (64 cells a word) set where north-east is taken: ties go
/// north-east, to the lowest path.
using Band_row_kernel = void (*)(const double* north_east, const double* east, const double* weights,
                                 double* out, std::uint64_t* bits, std::size_t width);

/// Lane rows: cell t holds `Lanes` values at [t Lanes, (t + 1) Lanes);
/// out cell t = min(cell t - 1, cell t of the previous row) + weights[t],
/// lane by lane. `east` points at cell 0 of the previous row, and cell -1
/// must be readable.
template <std::size_t Lanes>
using Lane_row_kernel = void (*)(const double* east, const double* weights, double* out, std::size_t width);

/// Cells t..end-1 one at a time (the tail of a vector loop): their bits go
/// to `word`, bit t - base.
inline std::uint64_t band_cells_one_by_one(const double* north_east, const double* east, const double* weights,
                                           double* out, std::size_t t, std::size_t end, std::size_t base,
                                           std::uint64_t word) {
  for (; t < end; ++t) {
    const bool take_north_east = north_east[t] <= east[t];
    out[t] = (take_north_east ? north_east[t] : east[t]) + weights[t];
    word |= static_cast<std::uint64_t>(take_north_east) << (t - base);
  }
  return word;
}

inline void band_row_portable(const double* north_east, const double* east, const double* weights, double* out,
                              std::uint64_t* bits, std::size_t width) {
  // Bits gather in a register, 64 cells at a time: a read-modify-write of
  // memory per cell would chain every cell to the previous one.
  for (std::size_t base = 0; base < width; base += 64) {
    const std::size_t end = std::min(width, base + 64);
    std::uint64_t word = 0;
    std::size_t t = base;
#if defined(__SSE2__)
    // Two cells per instruction; min of equal values is that value, so only
    // the bit needs the tie rule.
    for (; t + 2 <= end; t += 2) {
      const __m128d a = _mm_loadu_pd(north_east + t), b = _mm_loadu_pd(east + t);
      _mm_storeu_pd(out + t, _mm_add_pd(_mm_min_pd(a, b), _mm_loadu_pd(weights + t)));
      word |= static_cast<std::uint64_t>(_mm_movemask_pd(_mm_cmple_pd(a, b))) << (t - base);
    }
#endif
    bits[base >> 6] = band_cells_one_by_one(north_east, east, weights, out, t, end, base, word);
  }
}

template <std::size_t Lanes>
void lane_row_portable(const double* east, const double* weights, double* out, std::size_t width) {
  for (std::size_t t = 0; t < width; ++t, east += Lanes, out += Lanes) {
    const double* north_east = east - Lanes;
#if defined(__SSE2__)
    const __m128d w = _mm_set1_pd(weights[t]);
    for (std::size_t l = 0; l < Lanes; l += 2)
      _mm_storeu_pd(out + l, _mm_add_pd(_mm_min_pd(_mm_loadu_pd(north_east + l), _mm_loadu_pd(east + l)), w));
#else
    for (std::size_t l = 0; l < Lanes; ++l) out[l] = std::min(north_east[l], east[l]) + weights[t];
#endif
  }
}

#if defined(FUZZYMORPH_HAS_AVX2_KERNELS)
__attribute__((target("avx2"))) inline void band_row_avx2(const double* north_east, const double* east,
                                                          const double* weights, double* out, std::uint64_t* bits,
                                                          std::size_t width) {
  for (std::size_t base = 0; base < width; base += 64) {
    const std::size_t end = std::min(width, base + 64);
    std::uint64_t word = 0;
    std::size_t t = base;
    for (; t + 4 <= end; t += 4) {
      const __m256d a = _mm256_loadu_pd(north_east + t), b = _mm256_loadu_pd(east + t);
      _mm256_storeu_pd(out + t, _mm256_add_pd(_mm256_min_pd(a, b), _mm256_loadu_pd(weights + t)));
      word |= static_cast<std::uint64_t>(_mm256_movemask_pd(_mm256_cmp_pd(a, b, _CMP_LE_OQ))) << (t - base);
    }
    bits[base >> 6] = band_cells_one_by_one(north_east, east, weights, out, t, end, base, word);
  }
}

template <std::size_t Lanes>
__attribute__((target("avx2"))) void lane_row_avx2(const double* east, const double* weights, double* out,
                                                  std::size_t width) {
  static_assert(Lanes % 4 == 0, "lanes come four to a register");
  for (std::size_t t = 0; t < width; ++t, east += Lanes, out += Lanes) {
    const double* north_east = east - Lanes;
    const __m256d w = _mm256_set1_pd(weights[t]);
    for (std::size_t l = 0; l < Lanes; l += 4)
      _mm256_storeu_pd(out + l,
                       _mm256_add_pd(_mm256_min_pd(_mm256_loadu_pd(north_east + l), _mm256_loadu_pd(east + l)), w));
  }
}

inline bool has_avx2() {
  static const bool result = __builtin_cpu_supports("avx2");
  return result;
}
#endif

inline Band_row_kernel band_row_kernel() {
#if defined(FUZZYMORPH_HAS_AVX2_KERNELS)
  if (has_avx2()) return band_row_avx2;
#endif
  return band_row_portable;
}

template <std::size_t Lanes>
Lane_row_kernel<Lanes> lane_row_kernel() {
#if defined(FUZZYMORPH_HAS_AVX2_KERNELS)
  if (has_avx2()) return lane_row_avx2<Lanes>;
#endif
  return lane_row_portable<Lanes>;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_BAND_ROW_KERNELS_H
