// linear_in_between: the baseline in-between, every vertex on a straight line
// from its source position to its target position.
//
//   X_k(t) = X1_k + t (X2_k - X1_k)
//
// Known to shrink shapes that turn (a rotation by 180 degrees passes through
// a point) and to fold thin parts; the quality benchmark measures how much.
// The end frames are the given positions exactly.
#ifndef FUZZYMORPH_INTERPOLATION_LINEAR_IN_BETWEEN_H
#define FUZZYMORPH_INTERPOLATION_LINEAR_IN_BETWEEN_H

#include <fuzzymorph/exceptions.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fuzzymorph {

/// Positions at t of the corresponding points `source[k]` -> `target[k]`
/// (same length, one per corresponding pair).
inline std::vector<std::array<double, 2>> linear_in_between(const std::vector<std::array<double, 2>>& source,
                                                            const std::vector<std::array<double, 2>>& target,
                                                            double t) {
  if (source.size() != target.size())
    throw Invalid_argument_error("linear_in_between: " + std::to_string(source.size()) + " source points but " +
                                 std::to_string(target.size()) + " target points");
  if (t == 0.0) return source;
  if (t == 1.0) return target;
  std::vector<std::array<double, 2>> out(source.size());
  for (std::size_t k = 0; k < source.size(); ++k)
    out[k] = {source[k][0] + t * (target[k][0] - source[k][0]), source[k][1] + t * (target[k][1] - source[k][1])};
  return out;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_LINEAR_IN_BETWEEN_H
