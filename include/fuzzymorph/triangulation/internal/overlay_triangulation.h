// The always-succeeding step of the compatible triangulation
// (fuzzymorph/triangulation/compatible_triangulation.h): B. Aronov,
// R. Seidel and D. Souvaine, "On compatible triangulations of simple
// polygons", Computational Geometry 3 (1993) 27-35.
//
// Both polygons of a pair are triangulated on their own; the two
// triangulations are drawn on one convex polygon with the same vertex order,
// Q_i = (i, i^2) (integers in convex position, so everything stays exact),
// where diagonals are chords and two chords cross exactly when their ends
// interleave. The overlay of both chord sets, with the crossings as vertices,
// is triangulated (each face of the overlay is convex: the intersection of a
// source and a target triangle), and every vertex is mapped to each polygon by
// the affine map of the triangle it lies in: a crossing of source chord a-b
// at parameter t goes to S_a + t (S_b - S_a) in the source, and along its
// target chord in the target. The maps are orientation preserving on every
// triangle, so every overlay triangle is positive in both, exactly; only the
// final rounding of the Steiner points to double can spoil a sliver, which the
// caller checks and repairs.
//
// Steiner points: one per crossing, O(k^2) for k vertices, so this runs only
// on the pieces the Steiner-free steps leave.
#ifndef FUZZYMORPH_TRIANGULATION_INTERNAL_OVERLAY_TRIANGULATION_H
#define FUZZYMORPH_TRIANGULATION_INTERNAL_OVERLAY_TRIANGULATION_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/triangulation/internal/polygon_pieces.h>
#include <fuzzymorph/triangulation/internal/triangulation_geometry.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

namespace ct_detail {

/// Number of pairs (a in A, b in B) of chords of a k-gon that cross (their
/// ends interleave strictly), in O((|A| + |B|) log k) without listing them:
/// for a = (a1, a2), the B ends strictly between a1 and a2, minus twice the B
/// chords strictly inside, minus those inside with one end at a1 or a2.
inline std::uint64_t count_crossings(std::size_t k, const std::vector<Ct_edge>& a_chords,
                                     const std::vector<Ct_edge>& b_chords) {
  std::vector<std::uint64_t> ends_before(k + 1, 0);
  std::vector<std::vector<std::size_t>> neighbours(k);
  for (const auto& [u, v] : b_chords) {
    ++ends_before[u + 1], ++ends_before[v + 1];
    neighbours[u].push_back(v), neighbours[v].push_back(u);
  }
  for (std::size_t x = 0; x < k; ++x) ends_before[x + 1] += ends_before[x];
  for (auto& list : neighbours) std::sort(list.begin(), list.end());
  const auto between = [&](std::size_t x, std::size_t lo, std::size_t hi) {  // neighbours of x in (lo, hi)
    const auto& list = neighbours[x];
    return static_cast<std::uint64_t>(std::lower_bound(list.begin(), list.end(), hi) -
                                      std::upper_bound(list.begin(), list.end(), lo));
  };
  // Chords of B strictly inside each chord of A: offline dominance count.
  std::vector<std::size_t> order_a(a_chords.size()), order_b(b_chords.size());
  for (std::size_t i = 0; i < order_a.size(); ++i) order_a[i] = i;
  for (std::size_t i = 0; i < order_b.size(); ++i) order_b[i] = i;
  std::sort(order_a.begin(), order_a.end(), [&](std::size_t x, std::size_t y) { return a_chords[x].first > a_chords[y].first; });
  std::sort(order_b.begin(), order_b.end(), [&](std::size_t x, std::size_t y) { return b_chords[x].first > b_chords[y].first; });
  std::vector<std::uint64_t> tree(k + 1, 0);  // Fenwick tree over the second ends
  const auto add = [&](std::size_t x) { for (++x; x <= k; x += x & (~x + 1)) ++tree[x]; };
  const auto below = [&](std::size_t x) {  // entries < x
    std::uint64_t s = 0;
    for (; x > 0; x -= x & (~x + 1)) s += tree[x];
    return s;
  };
  std::uint64_t total = 0;
  std::size_t next_b = 0;
  for (const std::size_t i : order_a) {
    const auto [a1, a2] = a_chords[i];
    while (next_b < order_b.size() && b_chords[order_b[next_b]].first > a1) add(b_chords[order_b[next_b++]].second);
    const std::uint64_t ends = ends_before[a2] - ends_before[a1 + 1];
    const std::uint64_t inside = below(a2);
    total += ends - 2 * inside - between(a1, a1, a2) - between(a2, a1, a2);
  }
  return total;
}

}  // namespace ct_detail

/// Crossings a compatible overlay of `source` and `target` (triangulations of
/// one k-gon, cycle-local) needs: the Steiner points of
/// `ct_overlay_triangulation`.
inline std::uint64_t ct_overlay_steiner_count(std::size_t k, const std::vector<Ct_triangle>& source,
                                              const std::vector<Ct_triangle>& target) {
  return ct_detail::count_crossings(k, ct_diagonals(k, source), ct_diagonals(k, target));
}

/// Compatible triangulation of the polygon pair `cycle` by the overlay of its
/// triangulations `source_triangles` and `target_triangles` (cycle-local):
/// appends the Steiner points to `source` and `target` and the triangles
/// (global indices) to `out`.
inline void ct_overlay_triangulation(std::vector<Ct_point>& source, std::vector<Ct_point>& target,
                                     const std::vector<std::size_t>& cycle,
                                     const std::vector<Ct_triangle>& source_triangles,
                                     const std::vector<Ct_triangle>& target_triangles,
                                     std::vector<Ct_triangle>& out) {
  using Rational = CGAL::Exact_rational;
  using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
  // Exact integer cross products below need 64 bits, and mpq_class (CGAL
  // with GMPXX) takes long, not long long.
  static_assert(sizeof(long) >= 8, "the overlay needs a 64-bit long");
  const std::size_t k = cycle.size();
  if (k > 1'000'000) ct_internal_error("a piece of more than 10^6 vertices for the overlay");
  const std::vector<Ct_edge> a_chords = ct_diagonals(k, source_triangles), b_chords = ct_diagonals(k, target_triangles);

  // List the crossings: for chord (a1, a2), the B chords with one end strictly
  // between a1 and a2 and the other strictly outside, scanning the shorter side.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> b_at(k);  // (other end, chord)
  for (std::size_t c = 0; c < b_chords.size(); ++c) {
    b_at[b_chords[c].first].emplace_back(b_chords[c].second, c);
    b_at[b_chords[c].second].emplace_back(b_chords[c].first, c);
  }
  struct Crossing {
    std::size_t a, b;  // chords
    Rational t, s;     // parameters along a (from a1) and b (from b1)
  };
  std::vector<Crossing> crossings;
  const auto q = [](std::size_t i) {
    const auto x = static_cast<long>(i);
    return std::pair<long, long>(x, x * x);
  };
  for (std::size_t c = 0; c < a_chords.size(); ++c) {
    // Plain copies: C++17 lambdas cannot capture structured bindings.
    const std::size_t a1 = a_chords[c].first, a2 = a_chords[c].second;
    const bool scan_inside = a2 - a1 - 1 <= k - (a2 - a1) - 1;
    const auto visit = [&](std::size_t x) {
      for (const auto& [y, d] : b_at[x]) {
        const bool y_inside = a1 < y && y < a2;
        const bool y_outside = y < a1 || y > a2;
        if (scan_inside ? !y_outside : !y_inside) continue;
        // Q_a1 + t r = Q_b1 + s p, solved by cross products (|value| <= 2 k^3, exact in 64 bits).
        const auto [b1, b2] = b_chords[d];
        const auto qa1 = q(a1), qa2 = q(a2), qb1 = q(b1), qb2 = q(b2);
        const long rx = qa2.first - qa1.first, ry = qa2.second - qa1.second;
        const long px = qb2.first - qb1.first, py = qb2.second - qb1.second;
        const long wx = qb1.first - qa1.first, wy = qb1.second - qa1.second;
        const long denominator = rx * py - ry * px;
        if (denominator == 0) ct_internal_error("crossing chords are parallel");
        crossings.push_back({c, d, Rational(wx * py - wy * px) / Rational(denominator),
                             Rational(wx * ry - wy * rx) / Rational(denominator)});
      }
    };
    if (scan_inside) {
      for (std::size_t x = a1 + 1; x < a2; ++x) visit(x);
    } else {
      for (std::size_t x = 0; x < a1; ++x) visit(x);
      for (std::size_t x = a2 + 1; x < k; ++x) visit(x);
    }
  }

  // The overlay, triangulated in the convex image (exact kernel).
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epeck>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Epeck>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epeck, Tds, CGAL::No_constraint_intersection_tag>;
  std::vector<std::pair<Epeck::Point_2, std::size_t>> input;
  input.reserve(k + crossings.size());
  for (std::size_t i = 0; i < k; ++i) {
    const auto [x, y] = q(i);
    input.emplace_back(Epeck::Point_2(static_cast<double>(x), static_cast<double>(y)), i);
  }
  for (std::size_t c = 0; c < crossings.size(); ++c) {
    const auto [a1, a2] = a_chords[crossings[c].a];
    const auto qa1 = q(a1), qa2 = q(a2);
    const Rational& t = crossings[c].t;
    const Rational x = Rational(qa1.first) + t * Rational(qa2.first - qa1.first);
    const Rational y = Rational(qa1.second) + t * Rational(qa2.second - qa1.second);
    input.emplace_back(Epeck::Point_2(Epeck::FT(x), Epeck::FT(y)), k + c);
  }
  Cdt cdt;
  cdt.insert(input.begin(), input.end());
  std::vector<Cdt::Vertex_handle> handle(input.size());
  std::size_t found = 0;
  for (const auto v : cdt.finite_vertex_handles()) handle[v->info()] = v, ++found;
  if (found != input.size()) ct_internal_error("two crossings of the overlay coincide");
  // Each chord, cut at its crossings in order, is a chain of constraints.
  std::vector<std::vector<std::size_t>> on_a(a_chords.size()), on_b(b_chords.size());
  for (std::size_t c = 0; c < crossings.size(); ++c) on_a[crossings[c].a].push_back(c), on_b[crossings[c].b].push_back(c);
  const auto chain = [&](const Ct_edge& chord, std::vector<std::size_t>& on, bool along_a) {
    std::sort(on.begin(), on.end(), [&](std::size_t x, std::size_t y) {
      return along_a ? crossings[x].t < crossings[y].t : crossings[x].s < crossings[y].s;
    });
    std::size_t from = chord.first;
    for (const std::size_t c : on) cdt.insert_constraint(handle[from], handle[k + c]), from = k + c;
    cdt.insert_constraint(handle[from], handle[chord.second]);
  };
  for (std::size_t c = 0; c < a_chords.size(); ++c) chain(a_chords[c], on_a[c], true);
  for (std::size_t c = 0; c < b_chords.size(); ++c)  // a chord of both crosses nothing: inserted once
    if (!std::binary_search(a_chords.begin(), a_chords.end(), b_chords[c])) chain(b_chords[c], on_b[c], false);

  // Steiner points: exact rationals, rounded to double once.
  const std::size_t base = source.size();
  const auto along = [](const Ct_point& u, const Ct_point& v, const Rational& t) {
    Ct_point r;
    for (std::size_t d = 0; d < 2; ++d) r[d] = CGAL::to_double(Rational(u[d]) + t * (Rational(v[d]) - Rational(u[d])));
    return r;
  };
  for (const auto& crossing : crossings) {
    const auto [a1, a2] = a_chords[crossing.a];
    const auto [b1, b2] = b_chords[crossing.b];
    source.push_back(along(source[cycle[a1]], source[cycle[a2]], crossing.t));
    target.push_back(along(target[cycle[b1]], target[cycle[b2]], crossing.s));
  }
  const auto global = [&](std::size_t id) { return id < k ? cycle[id] : base + (id - k); };
  std::size_t faces = 0;
  for (const auto f : cdt.finite_face_handles()) {
    out.push_back({global(f->vertex(0)->info()), global(f->vertex(1)->info()), global(f->vertex(2)->info())});
    ++faces;
  }
  // Euler: a disk with k boundary and c interior vertices has k - 2 + 2c triangles.
  if (faces != k - 2 + 2 * crossings.size()) ct_internal_error("the overlay triangulation has the wrong size");
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_OVERLAY_TRIANGULATION_H
