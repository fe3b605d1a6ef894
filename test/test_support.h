// Shared helpers of the test suite: the kernels every algorithm test runs on,
// test data, transformations, random outlines and an independent brute-force
// oracle for the correspondence.
#ifndef FUZZYMORPH_TEST_SUPPORT_H
#define FUZZYMORPH_TEST_SUPPORT_H

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/io/read_wkt_polygon.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace fuzzymorph::test {

using Cartesian_double = CGAL::Simple_cartesian<double>;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

/// Exact rational arithmetic (GMP) with no filtering: every construction exact.
using Cartesian_rational = CGAL::Simple_cartesian<CGAL::Exact_rational>;

/// The kernels each algorithm test is instantiated for.
using Kernels = std::tuple<Cartesian_double, Epick, Epeck, Cartesian_rational>;

using Ring = std::vector<std::array<double, 2>>;

/// `part` occurs in `text` (messages in tests).
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::string data_path(const std::string& name) {
  return std::string(FUZZYMORPH_TEST_DATA_DIR) + "/" + name;
}

/// A shape from test/data as plain doubles (exactly as in the file).
inline Ring load_ring(const std::string& name) {
  const auto polygon = read_wkt_polygon_file<Epick>(data_path(name + ".wkt"));
  Ring ring;
  for (const auto& p : polygon) ring.push_back({p.x(), p.y()});
  return ring;
}

template <class K>
CGAL::Polygon_2<K> to_polygon(const Ring& ring) {
  CGAL::Polygon_2<K> polygon;
  for (const auto& p : ring) polygon.push_back(typename K::Point_2(p[0], p[1]));
  return polygon;
}

/// The vertices of `polygon` as doubles, in order (the inverse of to_polygon).
template <class K>
Ring ring_of(const CGAL::Polygon_2<K>& polygon) {
  Ring ring;
  for (const auto& p : polygon) ring.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return ring;
}

template <class K>
CGAL::Polygon_2<K> load(const std::string& name) {
  return to_polygon<K>(load_ring(name));
}

/// x -> scale R(degrees) x + (dx, dy), in double.
inline Ring similarity_transform(const Ring& ring, double scale, double degrees, double dx,
                                 double dy) {
  const double c = std::cos(degrees * M_PI / 180.0) * scale;
  const double s = std::sin(degrees * M_PI / 180.0) * scale;
  Ring out;
  for (const auto& p : ring) out.push_back({c * p[0] - s * p[1] + dx, s * p[0] + c * p[1] + dy});
  return out;
}

/// out[j] = ring[(j + shift) % n]: the same outline, numbered from another vertex.
inline Ring cyclic_shift(const Ring& ring, std::size_t shift) {
  Ring out;
  for (std::size_t j = 0; j < ring.size(); ++j) out.push_back(ring[(j + shift) % ring.size()]);
  return out;
}

/// The ring traversed the other way, still starting at vertex 0.
inline Ring reversed(const Ring& ring) {
  Ring out{ring.front()};
  for (std::size_t k = ring.size() - 1; k >= 1; --k) out.push_back(ring[k]);
  return out;
}

/// A random star-shaped (hence simple) counter-clockwise polygon.
inline Ring random_star_polygon(std::size_t n, std::mt19937& random) {
  std::uniform_real_distribution<double> jitter(0.15, 0.85), radius(0.4, 1.6);
  Ring ring;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * (static_cast<double>(k) + jitter(random)) / static_cast<double>(n);
    const double r = radius(random);
    ring.push_back({r * std::cos(angle), r * std::sin(angle)});
  }
  return ring;
}

inline Ring regular_polygon(std::size_t n, double radius = 1.0) {
  Ring ring;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * static_cast<double>(k) / static_cast<double>(n);
    ring.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return ring;
}

/// The cheapest legal complete path by enumerating every one of them: all
/// start columns (or `only_start`), all placements of the N north-east steps
/// among the M steps. Independent of the solvers; exponential, for M <= 12.
struct Brute_force_optimum {
  double cost = std::numeric_limits<double>::infinity();
  std::size_t paths = 0;
};

inline Brute_force_optimum brute_force_optimum(const Similarity_matrix& matrix,
                                               std::size_t row_shift = 0,
                                               long only_start = -1) {
  const std::size_t m = matrix.rows(), n = matrix.columns();
  Brute_force_optimum best;
  for (std::size_t s = 0; s < n; ++s) {
    if (only_start >= 0 && s != static_cast<std::size_t>(only_start)) continue;
    for (unsigned mask = 0; mask < (1u << m); ++mask) {
      if (static_cast<std::size_t>(__builtin_popcount(mask)) != n) continue;
      // Bit k set: step k (row k -> row k + 1) is north-east.
      double cost = matrix.cost(row_shift % m, s);
      std::size_t column = s;
      for (std::size_t row = 1; row < m; ++row) {
        if (mask & (1u << (row - 1))) ++column;
        cost += matrix.cost((row + row_shift) % m, column % n);
      }
      ++best.paths;
      if (cost < best.cost) best.cost = cost;
    }
  }
  return best;
}

/// Checks, independently of the library, that `pairs` is a legal complete
/// correspondence of outlines with `source` and `target` vertices whose
/// input order is counter-clockwise with no duplicates: every vertex of the
/// larger outline once, in cyclic order; the other side advancing by 0 or 1
/// per pair and once around in total. Returns an empty string when legal.
inline std::string legality_problem(const std::vector<Vertex_pair>& pairs, std::size_t source,
                                    std::size_t target) {
  const bool source_larger = source >= target;
  const std::size_t m = std::max(source, target), n = std::min(source, target);
  if (pairs.size() != m) return "expected " + std::to_string(m) + " pairs, got " + std::to_string(pairs.size());
  std::size_t advance = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const Vertex_pair& a = pairs[k];
    const Vertex_pair& b = pairs[(k + 1) % m];
    const std::size_t big_a = source_larger ? a.source : a.target;
    const std::size_t big_b = source_larger ? b.source : b.target;
    const std::size_t small_a = source_larger ? a.target : a.source;
    const std::size_t small_b = source_larger ? b.target : b.source;
    if (big_a >= m || small_a >= n) return "index out of range at pair " + std::to_string(k);
    if ((big_a + 1) % m != big_b) return "larger side does not advance by one at pair " + std::to_string(k);
    const std::size_t step = (small_b + n - small_a) % n;
    if (step > 1 && !(n == 1)) return "smaller side jumps at pair " + std::to_string(k);
    advance += step;
  }
  // With N >= 2 each full turn of the smaller side advances by exactly N.
  if (advance != n) return "smaller side advances " + std::to_string(advance) + " times, not " + std::to_string(n);
  return "";
}

}  // namespace fuzzymorph::test

#endif  // FUZZYMORPH_TEST_SUPPORT_H
