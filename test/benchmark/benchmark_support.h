// Inputs of the benchmarks: real outlines resampled to a given vertex count,
// and random weights.
#ifndef FUZZYMORPH_BENCHMARK_SUPPORT_H
#define FUZZYMORPH_BENCHMARK_SUPPORT_H

#include <fuzzymorph/io/read_wkt_polygon.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <string>
#include <vector>

namespace fuzzymorph::benchmark {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

inline std::string data_path(const std::string& name) {
  return std::string(FUZZYMORPH_BENCHMARK_DATA_DIR) + "/" + name + ".wkt";
}

/// `count` points evenly spaced by arc length along the outline.
inline CGAL::Polygon_2<Kernel> resampled(const std::string& name, std::size_t count) {
  const auto polygon = read_wkt_polygon_file<Kernel>(data_path(name));
  const std::size_t n = polygon.size();
  std::vector<double> length(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    length[k + 1] = length[k] + std::sqrt(CGAL::squared_distance(polygon[k], polygon[(k + 1) % n]));
  CGAL::Polygon_2<Kernel> out;
  std::size_t edge = 0;
  for (std::size_t q = 0; q < count; ++q) {
    const double at = length[n] * static_cast<double>(q) / static_cast<double>(count);
    while (length[edge + 1] < at) ++edge;
    const double f = (at - length[edge]) / (length[edge + 1] - length[edge]);
    const auto& a = polygon[edge];
    const auto& b = polygon[(edge + 1) % n];
    out.push_back(Kernel::Point_2(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y())));
  }
  return out;
}

}  // namespace fuzzymorph::benchmark

#endif  // FUZZYMORPH_BENCHMARK_SUPPORT_H
