// What each CGAL kernel costs for the same morph: correspondence (all
// starts), control triple, 11 frames, and the exact simplicity check of each
// frame. The ratios to Epick are printed by the main program's reporter
// (correspondence_benchmark.cpp) after the table.
#include "benchmark_support.h"

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>

#include <benchmark/benchmark.h>

namespace {

using namespace fuzzymorph;

template <class K>
CGAL::Polygon_2<K> in_kernel(const CGAL::Polygon_2<fuzzymorph::benchmark::Kernel>& p) {
  CGAL::Polygon_2<K> out;
  for (const auto& v : p) out.push_back(typename K::Point_2(v.x(), v.y()));
  return out;
}

template <class K>
void morph_in_kernel(::benchmark::State& state) {
  // Italy 1:10m and France 1:50m, 400 and 300 vertices.
  static const auto source = in_kernel<K>(fuzzymorph::benchmark::resampled("country_italy_10m", 400));
  static const auto target = in_kernel<K>(fuzzymorph::benchmark::resampled("country_france_50m", 300));
  for (auto _ : state) {
    const Polygon_morpher_2<K> morph(source, target, Morph_options::paper());
    std::size_t valid = 0;
    for (const auto& frame : morph.frames(11)) valid += check_outline(frame).is_valid() ? 1 : 0;
    ::benchmark::DoNotOptimize(valid);
  }
}
BENCHMARK(morph_in_kernel<CGAL::Simple_cartesian<double>>)->Name("kernel/morph_400x300/Simple_cartesian<double>")
    ->Unit(::benchmark::kMillisecond);
BENCHMARK(morph_in_kernel<CGAL::Exact_predicates_inexact_constructions_kernel>)->Name("kernel/morph_400x300/Epick")
    ->Unit(::benchmark::kMillisecond);
BENCHMARK(morph_in_kernel<CGAL::Exact_predicates_exact_constructions_kernel>)->Name("kernel/morph_400x300/Epeck")
    ->Unit(::benchmark::kMillisecond);
BENCHMARK(morph_in_kernel<CGAL::Simple_cartesian<CGAL::Exact_rational>>)
    ->Name("kernel/morph_400x300/Simple_cartesian<Exact_rational>")->Unit(::benchmark::kMillisecond);

}  // namespace
