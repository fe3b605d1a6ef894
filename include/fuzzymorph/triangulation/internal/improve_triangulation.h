// Improvement and repair of a compatible triangulation
// (fuzzymorph/triangulation/compatible_triangulation.h), in the spirit of
// V. Surazhsky and C. Gotsman, "High quality compatible triangulations",
// Engineering with Computers 20 (2004) 147-156: edge flips and Steiner point
// smoothing that keep every triangle positive in both embeddings (checked
// exactly) and raise the smallest angle, the worst of the two embeddings.
#ifndef FUZZYMORPH_TRIANGULATION_INTERNAL_IMPROVE_TRIANGULATION_H
#define FUZZYMORPH_TRIANGULATION_INTERNAL_IMPROVE_TRIANGULATION_H

#include <fuzzymorph/triangulation/internal/compatible_ears.h>
#include <fuzzymorph/triangulation/internal/triangulation_geometry.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Flips interior edges while a flip raises the smaller of the two triangles'
/// smallest angles (worst of both embeddings) and both new triangles are
/// positive in both. Returns the number of flips. Each flip strictly raises
/// the sorted vector of smallest angles, so this ends; `max_flips` bounds it
/// anyway.
inline std::size_t ct_flip_edges(const std::vector<Ct_point>& source, const std::vector<Ct_point>& target,
                                 std::vector<Ct_triangle>& triangles, std::size_t max_flips) {
  const std::size_t count = source.size();
  std::unordered_map<std::uint64_t, std::size_t> by_edge;
  by_edge.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) by_edge[ct_edge_key(triangles[t][e], triangles[t][(e + 1) % 3], count)] = t;
  std::vector<Ct_edge> stack;
  for (const auto& t : triangles)
    for (std::size_t e = 0; e < 3; ++e)
      if (t[e] < t[(e + 1) % 3]) stack.emplace_back(t[e], t[(e + 1) % 3]);
  std::vector<double> quality(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) quality[t] = ct_smallest_angle(source, target, triangles[t]);
  const auto third = [](const Ct_triangle& t, std::size_t a, std::size_t b) {
    for (const std::size_t v : t)
      if (v != a && v != b) return v;
    return t[0];
  };
  std::size_t flips = 0;
  while (!stack.empty() && flips < max_flips) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const auto i1 = by_edge.find(ct_edge_key(a, b, count));
    const auto i2 = by_edge.find(ct_edge_key(b, a, count));
    if (i1 == by_edge.end() || i2 == by_edge.end()) continue;  // boundary, or flipped away
    const std::size_t t1 = i1->second, t2 = i2->second;
    const std::size_t c = third(triangles[t1], a, b), d = third(triangles[t2], a, b);
    if (by_edge.count(ct_edge_key(c, d, count))) continue;
    // (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c).
    const Ct_triangle n1{a, d, c}, n2{d, b, c};
    const double before = std::min(quality[t1], quality[t2]);
    const double q1 = ct_smallest_angle(source, target, n1), q2 = ct_smallest_angle(source, target, n2);
    if (!(std::min(q1, q2) > before * (1 + 1e-12) + 1e-15)) continue;
    if (!ct_positive(source, n1) || !ct_positive(target, n1) || !ct_positive(source, n2) || !ct_positive(target, n2))
      continue;
    by_edge.erase(ct_edge_key(a, b, count));
    by_edge.erase(ct_edge_key(b, a, count));
    triangles[t1] = n1, triangles[t2] = n2, quality[t1] = q1, quality[t2] = q2;
    for (std::size_t e = 0; e < 3; ++e) {
      by_edge[ct_edge_key(n1[e], n1[(e + 1) % 3], count)] = t1;
      by_edge[ct_edge_key(n2[e], n2[(e + 1) % 3], count)] = t2;
    }
    ++flips;
    for (const auto& [u, v] : {Ct_edge(a, d), Ct_edge(d, b), Ct_edge(b, c), Ct_edge(c, a)})
      stack.emplace_back(std::min(u, v), std::max(u, v));
  }
  return flips;
}

namespace ct_detail {

/// The triangles around each vertex (compressed rows).
struct Incidence {
  std::vector<std::size_t> start, triangles;
  Incidence(std::size_t count, const std::vector<Ct_triangle>& all) : start(count + 1, 0) {
    for (const auto& t : all)
      for (const std::size_t v : t) ++start[v + 1];
    for (std::size_t v = 0; v < count; ++v) start[v + 1] += start[v];
    triangles.resize(start[count]);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < all.size(); ++t)
      for (const std::size_t v : all[t]) triangles[fill[v]++] = t;
  }
};

/// The two other vertices of triangle t, counter-clockwise after v.
inline std::pair<std::size_t, std::size_t> opposite(const Ct_triangle& t, std::size_t v) {
  const std::size_t e = t[0] == v ? 0 : t[1] == v ? 1 : 2;
  return {t[(e + 1) % 3], t[(e + 2) % 3]};
}

}  // namespace ct_detail

/// Moves each Steiner point (index >= `boundary`) of one embedding `points`
/// toward the centroid of its neighbours (full, half or a quarter step) when
/// every incident triangle stays positive (exactly) and their smallest angle
/// in this embedding does not drop. `rounds` Gauss-Seidel sweeps; returns the
/// moves made.
inline std::size_t ct_smooth_steiner_points(std::vector<Ct_point>& points, std::size_t boundary,
                                            const std::vector<Ct_triangle>& triangles, std::size_t rounds) {
  const ct_detail::Incidence around(points.size(), triangles);
  std::size_t moves = 0;
  for (std::size_t round = 0; round < rounds; ++round) {
    std::size_t moved = 0;
    for (std::size_t v = boundary; v < points.size(); ++v) {
      const std::size_t first = around.start[v], last = around.start[v + 1];
      if (first == last) continue;
      double cx = 0, cy = 0, worst = 10;
      for (std::size_t i = first; i < last; ++i) {
        const auto [a, b] = ct_detail::opposite(triangles[around.triangles[i]], v);
        cx += points[a][0] + points[b][0], cy += points[a][1] + points[b][1];
        worst = std::min(worst, ct_smallest_angle(points[v], points[a], points[b]));
      }
      // Each neighbour of an interior vertex is counted twice.
      const double n = 2.0 * static_cast<double>(last - first);
      const Ct_point centroid{cx / n, cy / n}, old = points[v];
      for (const double step : {1.0, 0.5, 0.25}) {
        const Ct_point candidate{old[0] + step * (centroid[0] - old[0]), old[1] + step * (centroid[1] - old[1])};
        if (candidate == old) break;
        bool ok = true;
        double after = 10;
        for (std::size_t i = first; i < last && ok; ++i) {
          const auto [a, b] = ct_detail::opposite(triangles[around.triangles[i]], v);
          ok = ct_left_turn(candidate, points[a], points[b]);
          after = std::min(after, ct_smallest_angle(candidate, points[a], points[b]));
        }
        if (ok && after >= worst) {
          points[v] = candidate, ++moved;
          break;
        }
      }
    }
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

/// Puts every Steiner point of `points` that has a triangle around it that is
/// not positive into the kernel of the polygon of its neighbours (then all its
/// triangles are positive), for the slivers the rounding of the overlay's
/// crossings to double may turn over. Returns the number of triangles still
/// not positive.
inline std::size_t ct_repair_embedding(std::vector<Ct_point>& points, std::size_t boundary,
                                       const std::vector<Ct_triangle>& triangles, std::size_t* repaired = nullptr) {
  const auto bad_count = [&] {
    return static_cast<std::size_t>(std::count_if(triangles.begin(), triangles.end(),
                                                  [&](const Ct_triangle& t) { return !ct_positive(points, t); }));
  };
  std::size_t bad = bad_count();
  if (bad == 0) return 0;
  const ct_detail::Incidence around(points.size(), triangles);
  for (std::size_t round = 0; round < 8 && bad > 0; ++round) {
    for (const auto& t : triangles) {
      if (ct_positive(points, t)) continue;
      for (const std::size_t v : t) {
        if (v < boundary) continue;
        // The link of v, in order: (v, a, b) counter-clockwise gives a -> b.
        std::unordered_map<std::size_t, std::size_t> next;
        for (std::size_t i = around.start[v]; i < around.start[v + 1]; ++i) {
          const auto [a, b] = ct_detail::opposite(triangles[around.triangles[i]], v);
          next[a] = b;
        }
        std::vector<Ct_point> link;
        std::size_t u = next.begin()->first;
        do {
          link.push_back(points[u]);
          const auto it = next.find(u);
          if (it == next.end()) break;
          u = it->second;
        } while (u != next.begin()->first && link.size() <= next.size());
        if (link.size() != next.size()) continue;
        if (const auto p = ct_kernel_point(link)) {
          points[v] = *p;
          if (repaired) ++*repaired;
          break;
        }
      }
    }
    bad = bad_count();
  }
  return bad;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_IMPROVE_TRIANGULATION_H
