// physical_correspondence: the vertex correspondence of least physical work
// (Sederberg and Greenwood 1992, "A physically based approach to 2D shape
// blending", SIGGRAPH '92), a second method beside the fuzzy correspondence
// (`compute_vertex_correspondence`), with the same result type, so
// `Polygon_morpher_2` (the constructor taking pairs) morphs along it
// unchanged.
//
//   fuzzymorph::Vertex_correspondence c =
//       fuzzymorph::physical_correspondence(source, target);
//   fuzzymorph::Polygon_morpher_2<K> morph(source, target, c.pairs);
//
// One outline is thought of as a piece of wire bent and stretched into the
// other; the correspondence is the one that costs the least work.
//
// The model. Both outlines are validated and normalized (`normalize_outline`:
// counter-clockwise, consecutive duplicates merged), and every length is
// divided by its outline's perimeter, so the stretching and bending work does
// not depend on the size of either outline (nor on its position or rotation).
// The larger outline has M vertices, the smaller N (M >= N; when the source is
// the smaller one the roles swap, and the pairs are swapped back at the end).
// A correspondence is a cyclic path of M pairs (k, j_k), k = 0..M-1 over the
// larger outline's vertices in order, j advancing by 0 (an east step) or 1 (a
// north-east step) from one pair to the next, the closing step from pair M-1
// back to pair 0 included, with exactly N north-east steps among the M steps:
// every vertex of both outlines is used, the same legal set as the fuzzy
// search. The step into
// pair (k, j) costs
//
//   stretching: the larger outline's edge (k-1 -> k), of length L0, against
//     the smaller outline's edge (j-1 -> j) after a north-east step, or
//     against an edge of length 0 after an east step (the edge collapses):
//       W_s = k_s (L1 - L0)^2 / ((1 - c_s) min(L0, L1) + c_s max(L0, L1))
//     (0 when both lengths are 0), Sederberg and Greenwood's stretching work
//     with exponent e_s = 2;
//   bending: the turning angle theta0 at vertex k of the larger outline (the
//     signed exterior angle in (-pi, pi], positive for a left turn, i.e. a
//     convex vertex of the counter-clockwise ring) against the smaller
//     outline's turning angle theta1 at j after a north-east step (j newly
//     reached), or 0 after an east step (j repeated: a point on a straight
//     stretch):
//       W_b = k_b (dtheta + m_b dtheta*)^2,  dtheta = |theta1 - theta0|,
//     where dtheta* = dtheta when both turns are non-zero and of opposite
//     signs (a convex vertex becoming a reflex one or the other way round),
//     else 0: their bending work with exponent e_b = 2. The sign of a turn is
//     decided by an exact orientation predicate, its size in double;
//   displacement (not in Sederberg and Greenwood; 0 unless k_d > 0): after
//     either step, the distance between the two paired vertices P_k and Q_j
//     once each outline is moved to have its area centroid at the origin and
//     scaled to unit area (the input's axes kept: the frame of reference both
//     outlines share, less where each is and how large):
//       W_d = k_d |P_k - Q_j|^2 / ell^2,  ell = the mean of the two perimeters
//     (in those units). With it the work knows where on the outline a vertex
//     is: for two outlines drawn upright (two scales of one coastline, a
//     glyph in two fonts, two states: not `outlines_turned`) the pairs stay
//     where they are instead of drifting along the outline, which the shape
//     terms alone allow wherever it stretches and bends a little less, and a
//     moved or resized copy still pairs every vertex with its image. It is
//     invariant to moving and scaling either outline, not to turning one
//     against the other. Each pair costs the distance
//     to its partner vertex, also in a run on one vertex that the morph then
//     spreads along the edges next to it (`Collapse_rule::spread`): measured
//     on the four generalization pairs of the shared shapes, the distance to
//     those half edges instead pulled the pairs less close, both to the
//     vertices and to the spread points (a run on Q_j then ends about halfway
//     to its neighbours, where the spreading ends it).
//
// The total work is the sum over the M steps; every edge of both outlines is
// stretched once, every vertex of the smaller outline bent once (at the first
// pair of its run), every vertex of the larger outline once, and every pair
// displaced once. The search minimizes it over all starts (the vertex of the
// smaller outline paired with vertex 0 of the larger one), or over the paths
// through a known pair, with one dynamic program per start over the band of
// legal cells, min(M - N + 1, N + 1) a row. With k_d > 0 the search over all
// starts is a branch and bound, exact: a lower bound of every step's work
// (its least over all columns and both kinds) bounds each start before its
// search and each row of the search from below, and a start is skipped, or
// its search given up, as soon as it cannot come within the tie tolerance of
// the best so far. The starts are tried in the order of their bounds (where
// the first and the last step cost least), which cuts most of the others
// early (Italy 1:110m to 1:10m: 5 times faster than every start in full);
// the result is that of searching every start in full, to the last bit
// (unless three starts tie in a chain, each within the tolerance of the next
// but the ends not: then the order may decide). With k_d = 0 every start is
// searched in full, in order, as before. Searches of more than 2e9 cells, counting M (M - N + 1)
// a start and every start, are refused at once (`Invalid_argument_error`,
// naming the size). Ties are broken deterministically: between the two steps
// into a cell the north-east one wins; between starts whose works agree up to
// rounding (1e-12 M relative, or both below 1e-24 M), the one whose
// smaller-outline vertex has the smallest input index.
//
// The result is laid out exactly as the fuzzy one: one pair per vertex of the
// larger outline, in its counter-clockwise order, input indices, source
// first, `pairs.front() == start` (the known pair, or vertex 0 of the larger
// outline with the best start). Two fields differ in meaning:
//   - `cost` is the minimal total work (not a sum of 1 - sim_t);
//   - `similarity` is the fuzzy sim_p of these pairs (mean sim_t of the vertex
//     triangles, default `Similarity_weights`, as `polygon_similarity`
//     computes it), so both methods can be compared on the same scale.
//
// Everything is computed in double: the kernel only supplies the points
// (`CGAL::to_double`) and the orientation predicate, so every kernel gives the
// same correspondence for the same double coordinates.
//
// Kernel requirements: those of `normalize_outline` and `vertex_triangles`.
#ifndef FUZZYMORPH_CORRESPONDENCE_PHYSICAL_CORRESPONDENCE_H
#define FUZZYMORPH_CORRESPONDENCE_PHYSICAL_CORRESPONDENCE_H

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/correspondence/correspondence_options.h>
#include <fuzzymorph/correspondence/internal/cyclic_path.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fuzzymorph {

/// Throws `Invalid_argument_error` unless the weights lie in their domains.
inline void check_physical_work_weights(const Physical_work_weights& w) {
  const auto fail = [](const std::string& what, double value) {
    std::ostringstream message;
    message << "physical work weights: " << what << ", got " << value;
    throw Invalid_argument_error(message.str());
  };
  if (!std::isfinite(w.stretching) || w.stretching < 0) fail("stretching (k_s) must be finite and >= 0", w.stretching);
  if (!std::isfinite(w.bending) || w.bending < 0) fail("bending (k_b) must be finite and >= 0", w.bending);
  if (!std::isfinite(w.sign_change) || w.sign_change < 0)
    fail("sign_change (m_b) must be finite and >= 0", w.sign_change);
  if (!std::isfinite(w.displacement) || w.displacement < 0)
    fail("displacement (k_d) must be finite and >= 0", w.displacement);
  if (!(w.stretch_blend > 0 && w.stretch_blend <= 1))
    fail("stretch_blend (c_s) must lie in (0, 1]; with 0 collapsing an edge would cost infinite work",
         w.stretch_blend);
}

namespace internal {

/// Searches of more cells than this are refused (see the header comment).
constexpr double physical_max_cells = 2e9;

/// Cells the search visits for outlines of m >= n vertices: m (m - n + 1) per
/// start, one start with a known pair, n without.
inline double physical_correspondence_cells(std::size_t m, std::size_t n, bool known_pair) {
  return (known_pair ? 1.0 : static_cast<double>(n)) * static_cast<double>(m) * static_cast<double>(m - n + 1);
}

/// Per vertex of a normalized ring: the length of the edge arriving at it as
/// a fraction of the perimeter, and its turning angle in (-pi, pi]; and, for
/// the displacement work, its coordinates with the area centroid at the
/// origin and unit area, and the perimeter in them.
struct Physical_outline {
  std::vector<double> arriving_edge;
  std::vector<double> turn;
  std::vector<double> x, y;
  double perimeter = 0;
};

template <class K>
Physical_outline physical_outline(const CGAL::Polygon_2<K>& ring) {
  const std::size_t n = ring.size();
  Physical_outline result;
  std::vector<double>& x = result.x;
  std::vector<double>& y = result.y;
  x.resize(n);
  y.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = CGAL::to_double(ring[k].x());
    y[k] = CGAL::to_double(ring[k].y());
  }
  result.arriving_edge.resize(n);
  result.turn.resize(n);
  double perimeter = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t p = k == 0 ? n - 1 : k - 1;
    result.arriving_edge[k] = std::hypot(x[k] - x[p], y[k] - y[p]);
    perimeter += result.arriving_edge[k];
  }
  result.perimeter = perimeter;
  constexpr double pi = 3.14159265358979323846;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t p = k == 0 ? n - 1 : k - 1;
    const std::size_t q = k + 1 == n ? 0 : k + 1;
    // Unit directions of the arriving and the leaving edge (distinct vertices:
    // neither difference is zero).
    const double ax = x[k] - x[p], ay = y[k] - y[p], la = std::hypot(ax, ay);
    const double bx = x[q] - x[k], by = y[q] - y[k], lb = std::hypot(bx, by);
    const double ux = ax / la, uy = ay / la, vx = bx / lb, vy = by / lb;
    const double cross = ux * vy - uy * vx;
    const double dot = ux * vx + uy * vy;
    // The sign (whether the turn changes sign decides the m_b term) is exact.
    const CGAL::Orientation side = CGAL::orientation(to_predicate_kernel<K>(ring[p]), to_predicate_kernel<K>(ring[k]),
                                                     to_predicate_kernel<K>(ring[q]));
    double turn = 0;
    if (side == CGAL::COLLINEAR) {
      // Straight on, or doubling back (which `check_outline` rejects).
      turn = CGAL::angle(to_predicate_kernel<K>(ring[p]), to_predicate_kernel<K>(ring[k]),
                         to_predicate_kernel<K>(ring[q])) == CGAL::OBTUSE ? 0.0 : pi;
    } else {
      double size = std::atan2(std::abs(cross), dot);  // [0, pi]
      // Keep a strict turn off the values reserved for exact collinearity.
      if (size == 0.0) size = std::numeric_limits<double>::denorm_min();
      if (size >= pi && side == CGAL::RIGHT_TURN) size = std::nextafter(pi, 0.0);
      turn = side == CGAL::LEFT_TURN ? size : -size;
    }
    result.turn[k] = turn;
    result.arriving_edge[k] /= perimeter;
  }
  // The displacement work's frame: the area centroid at the origin and unit
  // area, so that moving or scaling either outline leaves it unchanged.
  double area2 = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t q = k + 1 == n ? 0 : k + 1;
    const double ax = x[k] - x[0], ay = y[k] - y[0], bx = x[q] - x[0], by = y[q] - y[0];
    const double cross = ax * by - ay * bx;
    area2 += cross;
    cx += (ax + bx) * cross;
    cy += (ay + by) * cross;
  }
  if (area2 != 0 && std::isfinite(area2)) {
    const double ox = x[0] + cx / (3 * area2), oy = y[0] + cy / (3 * area2);
    const double unit = 1 / std::sqrt(0.5 * std::abs(area2));
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = (x[k] - ox) * unit;
      y[k] = (y[k] - oy) * unit;
    }
    result.perimeter = perimeter * unit;
  }
  return result;
}

/// W_s of an edge of length l0 against one of length l1 (e_s = 2).
inline double physical_stretching_work(double l0, double l1, const Physical_work_weights& w) {
  const double low = std::min(l0, l1), high = std::max(l0, l1);
  if (high == 0) return 0;
  const double d = l1 - l0;
  return w.stretching * d * d / ((1 - w.stretch_blend) * low + w.stretch_blend * high);
}

/// W_b of a turn t0 against a turn t1 (e_b = 2).
inline double physical_bending_work(double t0, double t1, const Physical_work_weights& w) {
  double d = std::abs(t1 - t0);
  if ((t0 > 0 && t1 < 0) || (t0 < 0 && t1 > 0)) d += w.sign_change * d;
  return w.bending * d * d;
}

/// The work of every step, for one rotation of the larger outline's rows.
/// Step i (i = 1..M) leads into pair i, pair M being pair 0 again; its larger
/// vertex is row i mod M, shifted by `row_shift`. The smaller outline's
/// measures are stored twice over so that column start + c needs no modulo.
class Physical_steps {
public:
  Physical_steps(const Physical_outline& larger, const Physical_outline& smaller, std::size_t row_shift,
                 const Physical_work_weights& w)
      : m_(larger.turn.size()), n_(smaller.turn.size()), w_(w), positional_(w.displacement > 0) {
    edge0_.resize(m_);
    turn0_.resize(m_);
    east_.resize(m_);
    for (std::size_t i = 1; i <= m_; ++i) {
      const std::size_t row = (i + row_shift) % m_;
      edge0_[i - 1] = larger.arriving_edge[row];
      turn0_[i - 1] = larger.turn[row];
      east_[i - 1] = physical_stretching_work(edge0_[i - 1], 0.0, w) + physical_bending_work(turn0_[i - 1], 0.0, w);
    }
    edge1_.resize(2 * n_);
    turn1_.resize(2 * n_);
    for (std::size_t j = 0; j < 2 * n_; ++j) {
      edge1_[j] = smaller.arriving_edge[j % n_];
      turn1_[j] = smaller.turn[j % n_];
    }
    if (!positional_) return;
    // The length scale: the mean perimeter, so that moving both outlines
    // together (a similarity) leaves the work unchanged.
    const double scale = 0.5 * (larger.perimeter + smaller.perimeter);
    displacement_scale_ = w.displacement / (scale * scale);
    x0_.resize(m_);
    y0_.resize(m_);
    for (std::size_t i = 1; i <= m_; ++i) {
      const std::size_t row = (i + row_shift) % m_;
      x0_[i - 1] = larger.x[row];
      y0_[i - 1] = larger.y[row];
    }
    x1_ = smaller.x;
    y1_ = smaller.y;
  }

  std::size_t rows() const noexcept { return m_; }
  std::size_t columns() const noexcept { return n_; }
  /// Work of the east step i into column `column` (< 2N, unreduced): the
  /// larger edge collapses, the smaller outline holds still.
  double east(std::size_t i, std::size_t column) const {
    return positional_ ? east_[i - 1] + displacement(i, column) : east_[i - 1];
  }
  /// Work of the north-east step i reaching column `column` (< 2N, unreduced).
  double north_east(std::size_t i, std::size_t column) const {
    const double shape = physical_stretching_work(edge0_[i - 1], edge1_[column], w_) +
                         physical_bending_work(turn0_[i - 1], turn1_[column], w_);
    return positional_ ? shape + displacement(i, column) : shape;
  }
  /// k_d |P - Q|^2 / ell^2 of the pair step i leads into: P its larger
  /// vertex, Q the smaller vertex `column`.
  double displacement(std::size_t i, std::size_t column) const {
    const std::size_t j = column < n_ ? column : column - n_;
    const double dx = x0_[i - 1] - x1_[j], dy = y0_[i - 1] - y1_[j];
    return displacement_scale_ * (dx * dx + dy * dy);
  }

  /// The least work of step i over every column and both kinds of step: a
  /// lower bound of its work on any path.
  double least_step(std::size_t i) const {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n_; ++j) least = std::min({least, east(i, j), north_east(i, j)});
    return least;
  }

private:
  std::size_t m_, n_;
  Physical_work_weights w_;
  bool positional_;
  double displacement_scale_ = 0;
  std::vector<double> edge0_, turn0_, east_, edge1_, turn1_;
  std::vector<double> x0_, y0_, x1_, y1_;  // input coordinates, larger ones in step order
};

/// The least-work legal cyclic path from column `start` in row 0. In row i
/// the column offset c = j - start lies in [max(0, i - (M - N)), min(i, N)];
/// D[i][c] = min(D[i-1][c] + east(i, start + c), D[i-1][c-1] + north_east(i,
/// start + c)), ties going to the north-east step; the work is D[M][N]. With
/// `keep_path` false only the work is computed, in O(N) memory. With
/// `remaining` (remaining[i]: a lower bound of the work of steps i + 1..M, as
/// the sum of `Physical_steps::least_step`), the search gives up
/// (cost infinity) as soon as every path from this start is sure to cost more
/// than `give_up_above`: the least work of a row plus what is left at least.
inline Cyclic_path least_work_cyclic_path(const Physical_steps& steps, std::size_t start, bool keep_path,
                                          double give_up_above = std::numeric_limits<double>::infinity(),
                                          const std::vector<double>* remaining = nullptr) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const std::size_t m = steps.rows(), n = steps.columns();
  const std::size_t slack = m - n;  // number of east steps
  const auto lowest = [&](std::size_t i) { return i > slack ? i - slack : std::size_t{0}; };
  const auto highest = [&](std::size_t i) { return std::min(i, n); };
  const std::size_t width = slack + 1;
  // The sums of the search and of the bound round differently: a margin far
  // below the tie tolerance of the starts (1e-12 M relative).
  const double rounding = 1.0 - 1e-14 * static_cast<double>(m + 1);
  const bool may_give_up = remaining != nullptr && give_up_above < infinity;

  Cyclic_path path;
  path.start = start;
  std::vector<double> previous(n + 1, infinity), current(n + 1, infinity);
  std::vector<bool> came_north_east;  // [(i - 1) * width + c - lowest(i)], one bit a cell
  if (keep_path) came_north_east.assign(m * width, false);
  previous[0] = 0.0;
  for (std::size_t i = 1; i <= m; ++i) {
    const std::size_t lo = lowest(i), hi = highest(i);
    const std::size_t previous_lo = lowest(i - 1), previous_hi = highest(i - 1);
    double row_least = infinity;
    for (std::size_t c = lo; c <= hi; ++c) {
      const double east = c <= previous_hi ? previous[c] + steps.east(i, start + c) : infinity;
      const double north_east =
          c >= 1 && c - 1 >= previous_lo ? previous[c - 1] + steps.north_east(i, start + c) : infinity;
      const bool take_north_east = north_east <= east;
      current[c] = take_north_east ? north_east : east;
      row_least = std::min(row_least, current[c]);
      if (keep_path && take_north_east) came_north_east[(i - 1) * width + (c - lo)] = true;
    }
    for (std::size_t c = previous_lo; c <= previous_hi; ++c) previous[c] = infinity;
    for (std::size_t c = lo; c <= hi; ++c) previous[c] = current[c];
    if (may_give_up && (row_least + (*remaining)[i]) * rounding > give_up_above) return path;  // cost infinity
  }

  path.cost = previous[n];
  if (!keep_path) return path;
  path.column.assign(m, 0);
  std::size_t c = n;
  for (std::size_t i = m; i >= 1; --i) {
    const bool north_east = came_north_east[(i - 1) * width + (c - lowest(i))];
    if (north_east) --c;
    std::size_t column = start + c;
    if (column >= n) column -= n;
    path.column[i - 1] = column;  // pair i - 1
  }
  return path;
}

/// The worker behind `physical_correspondence`.
template <class K>
class Physical_correspondence_2 {
public:
  Physical_correspondence_2(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                            const Physical_work_weights& weights)
      : weights_(checked(weights)), source_(internal::normalize_named(source, "source")),
        target_(internal::normalize_named(target, "target")), swapped_(source_.size() < target_.size()),
        larger_measures_(physical_outline(larger().polygon)), smaller_measures_(physical_outline(smaller().polygon)) {}

  Vertex_correspondence solve(const std::optional<Vertex_pair>& hint) const {
    const std::size_t m = larger().size(), n = smaller().size();
    const double cells = physical_correspondence_cells(m, n, hint.has_value());
    if (cells > physical_max_cells) {
      std::ostringstream message;
      message.precision(3);
      message << "physical_correspondence: outlines of " << m << " and " << n << " vertices need " << cells
              << " cells of dynamic programming (" << m << " x " << (m - n + 1) << " a start, "
              << (hint ? 1 : n) << (hint ? " start" : " starts") << "), the limit is " << physical_max_cells
              << "; simplify the outlines" << (hint ? "" : " or give a known pair (one start)");
      throw Invalid_argument_error(message.str());
    }
    const internal::Search_starts search = internal::search_starts(hint, source_, target_, swapped_);
    const std::size_t row_shift = search.row_shift;
    const std::vector<std::size_t>& starts = search.starts;
    const Physical_steps steps(larger_measures_, smaller_measures_, row_shift, weights_);
    Cyclic_path best;
    if (starts.size() == 1) {
      best = least_work_cyclic_path(steps, starts.front(), true);
      return to_result(best, row_shift);
    }
    if (!(weights_.displacement > 0)) {
      // Sederberg and Greenwood's model: every start in full, in order.
      // (The bounds below cut little here, and cost as much as the whole
      // search when M = N.)
      for (std::size_t s : starts) {
        Cyclic_path candidate = least_work_cyclic_path(steps, s, false);
        if (is_better(best, candidate, m)) best = std::move(candidate);
      }
      best = least_work_cyclic_path(steps, best.start, true);
      return to_result(best, row_shift);
    }
    // With displacement, a branch and bound over the starts, exact: a start
    // is skipped, or its search given up, only once it is sure to cost more
    // than the best so far beyond the tie tolerance, so it could not have
    // been chosen.
    std::vector<double> least(m + 1, 0.0), remaining(m + 1, 0.0);
    for (std::size_t i = 1; i <= m; ++i) least[i] = steps.least_step(i);
    for (std::size_t i = m; i >= 1; --i) remaining[i - 1] = remaining[i] + least[i];
    double middle = 0;  // steps 2..M-1
    for (std::size_t i = 2; i < m; ++i) middle += least[i];
    const auto start_bound = [&](std::size_t s) {
      // Step 1 leaves column s, step M ends in it (as column s + N).
      return std::min(steps.east(1, s), steps.north_east(1, s + 1)) + middle +
             std::min(steps.east(m, s + n), steps.north_east(m, s + n));
    };
    std::vector<double> bound(n);
    for (std::size_t s : starts) bound[s] = start_bound(s);
    // The nearest starts are the likely best: tried first, they cut the
    // others early.
    std::vector<std::size_t> order = starts;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bound[a] < bound[b]; });
    const double rounding = 1.0 - 1e-14 * static_cast<double>(m + 1);
    for (std::size_t s : order) {
      const double limit = std::isinf(best.cost) ? best.cost : best.cost + tie_tolerance(best.cost, m);
      if (bound[s] * rounding > limit) continue;
      Cyclic_path candidate = least_work_cyclic_path(steps, s, false, limit, &remaining);
      if (is_better(best, candidate, m)) best = std::move(candidate);
    }
    best = least_work_cyclic_path(steps, best.start, true);
    return to_result(best, row_shift);
  }

private:
  static const Physical_work_weights& checked(const Physical_work_weights& w) {
    check_physical_work_weights(w);
    return w;
  }


  const Normalized_outline<K>& larger() const { return swapped_ ? target_ : source_; }
  const Normalized_outline<K>& smaller() const { return swapped_ ? source_ : target_; }


  /// Works equal up to rounding (1e-12 M relative, or both below 1e-24 M)
  /// are a tie, going to the start of smallest input index.
  static double tie_tolerance(double best_cost, std::size_t m) {
    return 1e-12 * static_cast<double>(m) * std::max(best_cost, 1e-12);
  }

  bool is_better(const Cyclic_path& best, const Cyclic_path& candidate, std::size_t m) const {
    if (std::isinf(best.cost)) return true;
    const double tolerance = tie_tolerance(best.cost, m);
    const auto input_of = [&](std::size_t s) { return smaller().input_index[s]; };
    return candidate.cost < best.cost - tolerance ||
           (candidate.cost <= best.cost + tolerance && input_of(candidate.start) < input_of(best.start));
  }

  Vertex_correspondence to_result(const Cyclic_path& path, std::size_t row_shift) const {
    const std::size_t m = larger().size();
    const std::vector<Vertex_triangle> larger_triangles = vertex_triangles(larger().polygon);
    const std::vector<Vertex_triangle> smaller_triangles = vertex_triangles(smaller().polygon);
    const Similarity_weights similarity_weights{};
    Vertex_correspondence result;
    result.pairs.reserve(m);
    double dissimilarity = 0;
    for (std::size_t i = 0; i < m; ++i) {
      std::size_t row = i + row_shift;
      if (row >= m) row -= m;
      const std::size_t column = path.column[i];
      dissimilarity += 1 - triangle_similarity(larger_triangles[row], smaller_triangles[column], similarity_weights);
      const std::size_t big = larger().input_index[row];
      const std::size_t small = smaller().input_index[column];
      result.pairs.push_back(swapped_ ? Vertex_pair{small, big} : Vertex_pair{big, small});
    }
    result.cost = path.cost;
    result.similarity = 1.0 - dissimilarity / static_cast<double>(m);
    result.start = result.pairs.front();
    result.source_vertices = source_.size();
    result.target_vertices = target_.size();
    return result;
  }

  Physical_work_weights weights_;
  Normalized_outline<K> source_;
  Normalized_outline<K> target_;
  bool swapped_;
  Physical_outline larger_measures_;
  Physical_outline smaller_measures_;
};

}  // namespace internal

/// The correspondence of least stretching and bending work from `source` to
/// `target` (see the header comment for the model), through `hint` when given
/// (input indices, source first), otherwise over all starts. Throws
/// `Invalid_outline_error` for an outline `check_outline` rejects (the reason
/// prefixed by "source: " or "target: ") and `Invalid_argument_error` for
/// weights outside their domains, a hint out of range, or outlines too large
/// for the exact search (more than 2e9 cells).
template <class K>
Vertex_correspondence physical_correspondence(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                                              const Physical_work_weights& weights = {},
                                              const std::optional<Vertex_pair>& hint = std::nullopt) {
  return internal::Physical_correspondence_2<K>(source, target, weights).solve(hint);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_PHYSICAL_CORRESPONDENCE_H
