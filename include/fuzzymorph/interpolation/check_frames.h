// check_frames: is every in-between a valid outline, decided exactly.
//
// Each frame is checked by `check_outline` on the frame's own coordinates
// (the doubles the morph produced, converted exactly): simplicity, distinct
// vertices and non-zero area are decided with exact predicates, so "valid"
// is a certificate, not an estimate. An invalid frame reports why, with the
// first two edges that meet (indices into the frame's vertices).
//
// Works with any morpher that has `polygon_at(t)` (Polygon_morpher_2,
// Curve_morpher_2).
#ifndef FUZZYMORPH_INTERPOLATION_CHECK_FRAMES_H
#define FUZZYMORPH_INTERPOLATION_CHECK_FRAMES_H

#include <fuzzymorph/polygon/check_outline.h>

#include <cstddef>
#include <vector>

namespace fuzzymorph {

/// The verdict on one frame.
struct Frame_check {
  double t = 0;
  Outline_check check;
  bool is_valid() const noexcept { return check.is_valid(); }
};

/// The verdicts on a sequence of frames, in the order of their t.
struct Frames_check {
  std::vector<Frame_check> frames;

  std::size_t invalid_count() const noexcept {
    std::size_t count = 0;
    for (const Frame_check& f : frames) count += f.is_valid() ? 0 : 1;
    return count;
  }
  bool all_valid() const noexcept { return invalid_count() == 0; }
  /// The first invalid frame, or nullptr.
  const Frame_check* first_invalid() const noexcept {
    for (const Frame_check& f : frames)
      if (!f.is_valid()) return &f;
    return nullptr;
  }
};

/// Checks the frame of `morpher` at every t of `ts`.
template <class Morpher>
Frames_check check_frames(const Morpher& morpher, const std::vector<double>& ts) {
  Frames_check result;
  result.frames.reserve(ts.size());
  for (const double t : ts) result.frames.push_back({t, check_outline(morpher.polygon_at(t))});
  return result;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_CHECK_FRAMES_H
