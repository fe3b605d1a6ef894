// Speed of the correspondence solvers and of frame generation (Google
// Benchmark). Targets are stated as ratios against baselines measured in the
// same run; the ratios are printed after the table.
//
//   cmake --workflow --preset bench   (or build the bench preset and run
//   build/bench/test/benchmark/fuzzymorph_benchmarks)
#include "benchmark_support.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

namespace {

using namespace fuzzymorph;
using fuzzymorph::benchmark::Kernel;
using fuzzymorph::benchmark::resampled;

// 2000 and 1500 vertices: Italy 1:10m and France 1:50m resampled by arc length.
const Fuzzy_correspondence_2<Kernel>& real_problem() {
  static const Fuzzy_correspondence_2<Kernel> problem(resampled("country_italy_10m", 2000),
                                                      resampled("country_france_50m", 1500));
  return problem;
}

// Uniform random weights, stored as the library stores its own (the banded
// tiles of Similarity_matrix), so that only the weights differ from the
// real case.
struct Random_costs {
  internal::Banded_value_table table;
  Random_costs(std::size_t m, std::size_t n, unsigned seed) : table(m, n) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(0, 1);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) table(i, j) = uniform(random);
  }
  double operator()(std::size_t i, std::size_t j) const { return table(i, j); }
  double at(std::size_t i, std::size_t j) const { return table(i, j); }
  void fill(std::size_t i, std::size_t from, std::size_t to, double* out) const {
    table.fill(i, from, to, out, [](double v) { return v; });
  }
};

const Random_costs& random_costs() {
  static const Random_costs costs(2000, 1500, 1);
  return costs;
}

void all_starts_real(::benchmark::State& state) {
  const auto& problem = real_problem();
  for (auto _ : state) {
    const Vertex_correspondence c = problem.solve(std::nullopt, Correspondence_solver::divide_and_conquer);
    ::benchmark::DoNotOptimize(c.cost);
  }
}
BENCHMARK(all_starts_real)->Name("divide_and_conquer/real/2000x1500")->Unit(::benchmark::kMillisecond);

void all_starts_random(::benchmark::State& state) {
  const auto& costs = random_costs();
  for (auto _ : state) {
    double best = 1e300;
    internal::all_starts_divide_and_conquer_rows(2000, 1500, costs, [&](std::size_t, double c, auto&) {
      best = std::min(best, c);
    });
    ::benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(all_starts_random)->Name("divide_and_conquer/random/2000x1500")->Unit(::benchmark::kMillisecond);

// How the cost grows: random weights, n = 3m/4 (doc/benchmarks.md).
void all_starts_growth(::benchmark::State& state) {
  const std::size_t m = static_cast<std::size_t>(state.range(0)), n = m * 3 / 4;
  const Random_costs costs(m, n, 3);
  for (auto _ : state) {
    double best = 1e300;
    internal::all_starts_divide_and_conquer_rows(m, n, costs, [&](std::size_t, double c, auto&) {
      best = std::min(best, c);
    });
    ::benchmark::DoNotOptimize(best);
  }
  state.counters["ns_per_mn_log2n"] = ::benchmark::Counter(
      static_cast<double>(m) * static_cast<double>(n) * std::log2(static_cast<double>(n)) / 1e9,
      ::benchmark::Counter::kIsIterationInvariantRate | ::benchmark::Counter::kInvert);
}
BENCHMARK(all_starts_growth)->Name("divide_and_conquer/random/m")->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)
    ->Unit(::benchmark::kMillisecond);

void one_band_per_start(::benchmark::State& state) {
  const auto& costs = random_costs();
  for (auto _ : state) {
    double best = 1e300;
    for (std::size_t s = 0; s < 1500; ++s)
      best = std::min(best, internal::shortest_cyclic_path_dp(2000, 1500, s, costs, false).cost);
    ::benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(one_band_per_start)->Name("one_band_per_start/random/2000x1500")->Unit(::benchmark::kMillisecond)->Iterations(1);

void dijkstra_one_start(::benchmark::State& state) {
  const auto& problem = real_problem();
  const Similarity_matrix& matrix = problem.similarity_matrix();
  const auto cost = [&](std::size_t i, std::size_t j) { return matrix.cost(i, j); };
  internal::Dijkstra_solver dijkstra(matrix.rows(), matrix.columns(), cost);
  std::size_t start = 0;
  for (auto _ : state) {
    const internal::Cyclic_path path = dijkstra.shortest_path(start);
    start = (start + 577) % matrix.columns();
    ::benchmark::DoNotOptimize(path.cost);
  }
}
BENCHMARK(dijkstra_one_start)->Name("dijkstra_one_start/real/2000x1500")->Unit(::benchmark::kMillisecond)->Iterations(3);

void dijkstra_one_start_random(::benchmark::State& state) {
  const auto& costs = random_costs();
  internal::Dijkstra_solver dijkstra(2000, 1500, costs);
  std::size_t start = 0;
  for (auto _ : state) {
    const internal::Cyclic_path path = dijkstra.shortest_path(start);
    start = (start + 577) % 1500;
    ::benchmark::DoNotOptimize(path.cost);
  }
}
BENCHMARK(dijkstra_one_start_random)->Name("dijkstra_one_start/random/2000x1500")->Unit(::benchmark::kMillisecond)
    ->Iterations(3);

// 100 frames of a 20,000-vertex morph (the correspondence given: an outline
// and an affine image of it).
Polygon_morpher_2<Kernel> morpher_20k(const Morph_options& options) {
  static const auto source = resampled("country_canada_10m", 20000);
  static const auto target = [] {
    CGAL::Polygon_2<Kernel> t;
    for (const auto& p : source) t.push_back(Kernel::Point_2(1.3 * p.x() + 0.2 * p.y() + 5, -0.1 * p.x() + 0.9 * p.y()));
    return t;
  }();
  std::vector<Vertex_pair> pairs;
  for (std::size_t k = 0; k < 20000; ++k) pairs.push_back({k, k});
  return Polygon_morpher_2<Kernel>(source, target, pairs, std::nullopt, options);
}

void frames_20k(::benchmark::State& state) {
  // The paper's in-betweens, unchecked: the cost of frame generation itself.
  static const Polygon_morpher_2<Kernel> morpher = morpher_20k(Morph_options::paper());
  for (auto _ : state) {
    std::size_t points = 0;
    for (int k = 0; k < 100; ++k) points += morpher.vertices_at(k / 99.0).size();
    ::benchmark::DoNotOptimize(points);
  }
}
BENCHMARK(frames_20k)->Name("frames/100_of_20000_vertices")->Unit(::benchmark::kMillisecond);

void frames_20k_default(::benchmark::State& state) {
  // The default: fitted T, and every frame checked exactly for the fallback.
  static const Polygon_morpher_2<Kernel> morpher = morpher_20k(Morph_options{});
  for (auto _ : state) {
    std::size_t points = 0;
    for (int k = 0; k < 100; ++k) points += morpher.vertices_at(k / 99.0).size();
    ::benchmark::DoNotOptimize(points);
  }
}
BENCHMARK(frames_20k_default)->Name("frames/100_of_20000_vertices/default_checked")->Unit(::benchmark::kMillisecond)
    ->Iterations(1);

// 9 intrinsic frames (t = 0.1 .. 0.9) between two 20,000-vertex outlines,
// k to k, closed as published and by lengths and angles (the default's first
// fallback).
std::vector<std::array<double, 2>> counter_clockwise_points(const CGAL::Polygon_2<Kernel>& polygon) {
  std::vector<std::array<double, 2>> points;
  for (const auto& p : polygon) points.push_back({p.x(), p.y()});
  if (polygon.is_clockwise_oriented()) std::reverse(points.begin(), points.end());
  return points;
}

void intrinsic_frames_20k(::benchmark::State& state, Intrinsic_closure closure) {
  static const auto source = counter_clockwise_points(resampled("country_canada_10m", 20000));
  static const auto target = counter_clockwise_points(resampled("country_italy_10m", 20000));
  for (auto _ : state) {
    std::size_t points = 0;
    for (int k = 1; k < 10; ++k) points += intrinsic_in_between(source, target, k / 10.0, closure).size();
    ::benchmark::DoNotOptimize(points);
  }
}
BENCHMARK_CAPTURE(intrinsic_frames_20k, lengths, Intrinsic_closure::lengths)
    ->Name("frames/9_intrinsic_of_20000_vertices/lengths")
    ->Unit(::benchmark::kMillisecond);
BENCHMARK_CAPTURE(intrinsic_frames_20k, lengths_and_angles, Intrinsic_closure::lengths_and_angles)
    ->Name("frames/9_intrinsic_of_20000_vertices/lengths_and_angles")
    ->Unit(::benchmark::kMillisecond);

class Recording_reporter : public ::benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    // Every benchmark here is timed in ms. With --benchmark_repetitions the
    // median stands for the benchmark (the runs of one machine shared with
    // others' builds spread widely); the mean and the spread keep their names.
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Aggregate && !median) continue;
      const std::string name = median ? run.run_name.str() : run.benchmark_name();
      seconds[name] = run.GetAdjustedRealTime() / 1e3;  // ms -> s
      cpu_seconds[name] = run.GetAdjustedCPUTime() / 1e3;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> seconds, cpu_seconds;
};

}  // namespace

int main(int argc, char** argv) {
  ::benchmark::Initialize(&argc, argv);
  if (::benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Recording_reporter reporter;
  ::benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& s = reporter.seconds;
  const auto ratio = [&](const char* label, const std::string& slow, double factor, const std::string& fast, double target) {
    if (!s.count(slow) || !s.count(fast)) return;
    const double r = s.at(slow) * factor / s.at(fast);
    std::printf("%-60s %10.0f  (target >= %.0f: %s)\n", label, r, target, r >= target ? "met" : "NOT met");
  };
  std::printf("\nRatios measured in this run:\n");
  ratio("Dijkstra per start x 1500 starts / divide and conquer (real)", "dijkstra_one_start/real/2000x1500/iterations:3",
        1500, "divide_and_conquer/real/2000x1500", 30000);
  ratio("Dijkstra per start x 1500 starts / divide and conquer (random)",
        "dijkstra_one_start/random/2000x1500/iterations:3", 1500, "divide_and_conquer/random/2000x1500", 30000);
  ratio("one band per start / divide and conquer (random)", "one_band_per_start/random/2000x1500/iterations:1", 1,
        "divide_and_conquer/random/2000x1500", 1);
  if (s.count("frames/9_intrinsic_of_20000_vertices/lengths") &&
      s.count("frames/9_intrinsic_of_20000_vertices/lengths_and_angles"))
    std::printf("%-60s %10.2f\n", "intrinsic frame closed by lengths and angles / as published",
                s.at("frames/9_intrinsic_of_20000_vertices/lengths_and_angles") /
                    s.at("frames/9_intrinsic_of_20000_vertices/lengths"));
  for (const char* kernel : {"Simple_cartesian<double>", "Epeck", "Simple_cartesian<Exact_rational>"}) {
    const std::string name = std::string("kernel/morph_400x300/") + kernel;
    if (s.count(name) && s.count("kernel/morph_400x300/Epick"))
      std::printf("%-60s %10.2f\n", ("time of " + std::string(kernel) + " / Epick").c_str(),
                  s.at(name) / s.at("kernel/morph_400x300/Epick"));
  }
  // The rigid method against the default, each case measured in this run
  // (rigid_benchmark.cpp); targets at 2,000 vertices: setup under 1 s, 100
  // frames under 50 ms. In CPU time: the benchmarks are single-threaded, and
  // on this shared machine the wall time of a run also counts the other
  // builds' turns on the cores (up to 6 times the CPU time under a load of 9).
  const auto& cpu = reporter.cpu_seconds;
  for (const char* name : {"italy_10m_to_110m", "italy_to_honshu", "cow_to_deer"}) {
    const auto against = [&](const std::string& what, const std::string& rigid, const std::string& baseline,
                             double target_seconds) {
      if (!cpu.count(rigid) || !cpu.count(baseline)) return;
      std::printf("%-60s %10.1f  (CPU %.1f ms against %.2f ms; target %.0f ms: %s)\n",
                  ("rigid / default, " + what + ", " + name).c_str(), cpu.at(rigid) / cpu.at(baseline),
                  cpu.at(rigid) * 1e3, cpu.at(baseline) * 1e3, target_seconds * 1e3,
                  cpu.at(rigid) < target_seconds ? "met" : "NOT met");
    };
    const std::string n(name);
    against("setup", "rigid/setup/" + n, "default/setup/" + n, 1.0);
    against("100 frames checked", "rigid/100_frames/checked/" + n, "default/100_frames/checked/" + n, 0.05);
    against("100 frames unchecked", "rigid/100_frames/unchecked/" + n, "default/100_frames/unchecked/" + n, 0.05);
    // The simplicity test of check_outline against CGAL's sweep on the same
    // 100 frames (rigid_benchmark.cpp).
    for (const char* method : {"rigid", "default"}) {
      const std::string sweep = "simplicity/" + std::string(method) + "/cgal_is_simple_2/" + n;
      const std::string grid = "simplicity/" + std::string(method) + "/is_simple_ring/" + n;
      if (cpu.count(sweep) && cpu.count(grid))
        std::printf("%-60s %10.2f  (CPU %.2f ms against %.2f ms)\n",
                    ("CGAL::is_simple_2 / is_simple_ring, " + std::string(method) + " frames, " + n).c_str(),
                    cpu.at(sweep) / cpu.at(grid), cpu.at(sweep) * 1e3, cpu.at(grid) * 1e3);
    }
  }
  ::benchmark::Shutdown();
}
