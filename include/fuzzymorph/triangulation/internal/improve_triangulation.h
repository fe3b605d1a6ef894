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
/// to the best of a few candidates — toward the centroid of its neighbours
/// (full, half or a quarter step, Laplacian smoothing) and the centre of the
/// kernel of the polygon of its neighbours — where every incident triangle
/// stays positive (exactly) and their smallest angle in this embedding does
/// not drop (and rises, or their mean does). `rounds` Gauss-Seidel sweeps;
/// returns the moves made.
inline std::size_t ct_smooth_steiner_points(std::vector<Ct_point>& points, std::size_t boundary,
                                            const std::vector<Ct_triangle>& triangles, std::size_t rounds) {
  const ct_detail::Incidence around(points.size(), triangles);
  std::size_t moves = 0;
  std::vector<Ct_point> link;
  std::unordered_map<std::size_t, std::size_t> next;
  for (std::size_t round = 0; round < rounds; ++round) {
    std::size_t moved = 0;
    for (std::size_t v = boundary; v < points.size(); ++v) {
      const std::size_t first = around.start[v], last = around.start[v + 1];
      if (first == last) continue;
      // Smallest and mean smallest angle around v if it were at q; -1 when a
      // triangle is not positive.
      const auto score = [&](const Ct_point& q) {
        double worst = 10, sum = 0;
        for (std::size_t i = first; i < last; ++i) {
          const auto [a, b] = ct_detail::opposite(triangles[around.triangles[i]], v);
          if (!ct_left_turn(q, points[a], points[b])) return std::pair<double, double>(-1, -1);
          const double angle = ct_smallest_angle(q, points[a], points[b]);
          worst = std::min(worst, angle), sum += angle;
        }
        return std::pair<double, double>(worst, sum);
      };
      double cx = 0, cy = 0;
      next.clear();
      for (std::size_t i = first; i < last; ++i) {
        const auto [a, b] = ct_detail::opposite(triangles[around.triangles[i]], v);
        cx += points[a][0] + points[b][0], cy += points[a][1] + points[b][1];
        next[a] = b;
      }
      // Each neighbour of an interior vertex is counted twice.
      const double n = 2.0 * static_cast<double>(last - first);
      const Ct_point centroid{cx / n, cy / n}, old = points[v];
      std::vector<Ct_point> candidates;
      for (const double step : {1.0, 0.5, 0.25})
        candidates.push_back({old[0] + step * (centroid[0] - old[0]), old[1] + step * (centroid[1] - old[1])});
      link.clear();
      std::size_t u = next.begin()->first;
      do {
        link.push_back(points[u]);
        const auto it = next.find(u);
        if (it == next.end()) break;
        u = it->second;
      } while (u != next.begin()->first && link.size() <= next.size());
      if (link.size() == next.size() && link.size() >= 3)
        if (const auto centre = ct_kernel_point(link)) candidates.push_back(*centre);
      const auto current = score(old);
      auto best = current;
      Ct_point best_point = old;
      for (const auto& q : candidates) {
        if (q == old) continue;
        const auto s = score(q);
        if (s.first < current.first) continue;  // never lower the smallest angle
        if (s.first > best.first || (s.first == best.first && s.second > best.second)) best = s, best_point = q;
      }
      if (best_point != old && (best.first > current.first || best.second > current.second)) {
        points[v] = best_point, ++moved;
      }
    }
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

/// Splits interior edges of triangles whose smallest angle (worst of the two
/// embeddings) is below `threshold` radians at their midpoints in both
/// embeddings, in the spirit of Surazhsky and Gotsman's refinement: the edge
/// split is the longest interior edge of the triangle where it is worst, the
/// four new triangles must be positive in both (exact), and the new points
/// are interior. Adds at most `budget` points; returns how many it added.
/// Smoothing and flips afterwards move the new points off the edge.
inline std::size_t ct_split_bad_edges(std::vector<Ct_point>& source, std::vector<Ct_point>& target,
                                      std::vector<Ct_triangle>& triangles, double threshold, std::size_t budget) {
  if (budget == 0) return 0;
  const std::size_t count = source.size() + budget;  // keys stay unique as points are added
  std::unordered_map<std::uint64_t, std::size_t> by_edge;
  by_edge.reserve(3 * triangles.size() + 6 * budget);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) by_edge[ct_edge_key(triangles[t][e], triangles[t][(e + 1) % 3], count)] = t;
  std::vector<std::pair<double, std::size_t>> bad;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const double q = ct_smallest_angle(source, target, triangles[t]);
    if (q < threshold) bad.emplace_back(q, t);
  }
  std::sort(bad.begin(), bad.end());
  std::vector<char> touched(triangles.size(), 0);
  const auto length2 = [](const std::vector<Ct_point>& p, std::size_t a, std::size_t b) {
    return (p[a][0] - p[b][0]) * (p[a][0] - p[b][0]) + (p[a][1] - p[b][1]) * (p[a][1] - p[b][1]);
  };
  std::size_t added = 0;
  for (const auto& [quality, t1] : bad) {
    (void)quality;
    if (added == budget) break;
    if (touched[t1]) continue;  // changed in this round already
    const Ct_triangle tri = triangles[t1];
    const bool source_worse = ct_smallest_angle(source[tri[0]], source[tri[1]], source[tri[2]]) <=
                              ct_smallest_angle(target[tri[0]], target[tri[1]], target[tri[2]]);
    const std::vector<Ct_point>& worse = source_worse ? source : target;
    std::array<std::size_t, 3> order{0, 1, 2};  // edges by length where the triangle is worse
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return length2(worse, tri[x], tri[(x + 1) % 3]) > length2(worse, tri[y], tri[(y + 1) % 3]);
    });
    for (const std::size_t e : order) {
      const std::size_t a = tri[e], b = tri[(e + 1) % 3], c = tri[(e + 2) % 3];
      const auto twin = by_edge.find(ct_edge_key(b, a, count));
      if (twin == by_edge.end()) continue;  // a ring edge: Steiner points stay interior
      const std::size_t t2 = twin->second;
      if (touched[t2]) break;
      std::size_t d = triangles[t2][0];
      for (const std::size_t v : triangles[t2])
        if (v != a && v != b) d = v;
      const std::size_t m = source.size();
      source.push_back({(source[a][0] + source[b][0]) / 2, (source[a][1] + source[b][1]) / 2});
      target.push_back({(target[a][0] + target[b][0]) / 2, (target[a][1] + target[b][1]) / 2});
      const std::array<Ct_triangle, 4> split{Ct_triangle{a, m, c}, Ct_triangle{m, b, c}, Ct_triangle{b, m, d},
                                             Ct_triangle{m, a, d}};
      bool ok = true;
      for (const auto& n : split) ok = ok && ct_positive(source, n) && ct_positive(target, n);
      if (!ok) {
        source.pop_back(), target.pop_back();
        break;
      }
      by_edge.erase(ct_edge_key(a, b, count));
      by_edge.erase(ct_edge_key(b, a, count));
      const std::array<std::size_t, 4> slot{t1, triangles.size(), t2, triangles.size() + 1};
      triangles.push_back(split[1]), triangles.push_back(split[3]);
      triangles[t1] = split[0], triangles[t2] = split[2];
      touched.resize(triangles.size(), 0);
      for (std::size_t i = 0; i < 4; ++i) {
        touched[slot[i]] = 1;
        for (std::size_t f = 0; f < 3; ++f) by_edge[ct_edge_key(split[i][f], split[i][(f + 1) % 3], count)] = slot[i];
      }
      ++added;
      break;
    }
  }
  return added;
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
