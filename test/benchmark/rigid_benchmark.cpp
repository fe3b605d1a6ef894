// Speed of the rigid interpolation method (`Interpolation_method::rigid`)
// against the default method (`Morph_options{}`: fuzzy, every frame checked
// exactly for the fallback), measured in the same run; the ratios and the
// targets (setup under 1 s, 100 frames under 50 ms, at 2,000 vertices) are
// printed by the main program's reporter (correspondence_benchmark.cpp).
//
// The correspondence is computed once, outside every timing (the default
// automatic one, as `Polygon_morpher_2` would choose it), and given to the
// morpher's constructor with pairs: setup here is what follows the
// correspondence. For the rigid method that is the fuzzy preparation, the
// compatible triangulation and the factorization of the least squares, each
// of the last two also timed alone.
#include "benchmark_support.h"

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/rigid_interpolation.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/internal/distinct_vertices.h>
#include <fuzzymorph/polygon/internal/is_simple_ring.h>
#include <fuzzymorph/triangulation/compatible_triangulation.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace fuzzymorph;
using fuzzymorph::benchmark::Kernel;
using fuzzymorph::benchmark::resampled;
using Point = std::array<double, 2>;

constexpr std::size_t vertices = 2000;
constexpr int frame_count = 100;

/// The in-betweens timed: t = 1/101 .. 100/101, never an end (the ends are
/// the stored outlines and cost nothing).
double frame_time(int k) { return static_cast<double>(k + 1) / (frame_count + 1); }

struct Rigid_case {
  CGAL::Polygon_2<Kernel> source, target;
  std::vector<Vertex_pair> pairs;
};

Morph_options rigid_options() {
  Morph_options options;
  options.method = Interpolation_method::rigid;
  return options;
}

Morph_options unchecked(Morph_options options) {
  options.fallback.clear();
  return options;
}

/// Both outlines resampled by arc length to 2,000 vertices, with the default
/// morph's correspondence (one pair per vertex of the larger outline).
const Rigid_case& rigid_case(const std::string& name) {
  static std::map<std::string, Rigid_case> cases;
  const auto found = cases.find(name);
  if (found != cases.end()) return found->second;
  static const std::map<std::string, std::array<const char*, 2>> files{
      {"italy_10m_to_110m", {"country_italy_10m", "country_italy_110m"}},
      {"italy_to_honshu", {"country_italy_10m", "country_japan_honshu_10m"}},
      {"cow_to_deer", {"icon_cow", "icon_deer"}}};
  const auto& [a, b] = files.at(name);
  Rigid_case c{resampled(a, vertices), resampled(b, vertices), {}};
  c.pairs = Polygon_morpher_2<Kernel>(c.source, c.target).correspondence().pairs;
  return cases.emplace(name, std::move(c)).first->second;
}

/// A morpher built once per case and options (the frame benchmarks share it).
const Polygon_morpher_2<Kernel>& morpher(const std::string& name, const Morph_options& options, const std::string& key) {
  static std::map<std::string, Polygon_morpher_2<Kernel>> built;
  const auto found = built.find(name + "/" + key);
  if (found != built.end()) return found->second;
  const Rigid_case& c = rigid_case(name);
  return built.emplace(name + "/" + key, Polygon_morpher_2<Kernel>(c.source, c.target, c.pairs, std::nullopt, options))
      .first->second;
}

const Polygon_morpher_2<Kernel>& rigid_morpher(const std::string& name) {
  return morpher(name, unchecked(rigid_options()), "rigid");
}

void count_triangulation(::benchmark::State& state, const Compatible_triangulation& t) {
  state.counters["vertices"] = static_cast<double>(t.boundary_points);
  state.counters["triangles"] = static_cast<double>(t.triangles.size());
  state.counters["steiner"] = static_cast<double>(t.steiner_points());
}

/// The timed frames of a method, unchecked (cached: the checks and the
/// counters use them).
const std::vector<CGAL::Polygon_2<Kernel>>& unchecked_frames(const std::string& name, bool rigid) {
  static std::map<std::string, std::vector<CGAL::Polygon_2<Kernel>>> cached;
  const std::string key = name + (rigid ? "/rigid" : "/default");
  const auto found = cached.find(key);
  if (found != cached.end()) return found->second;
  const auto& m = rigid ? rigid_morpher(name) : morpher(name, unchecked(Morph_options{}), "default");
  std::vector<CGAL::Polygon_2<Kernel>> out;
  for (int k = 0; k < frame_count; ++k) {
    CGAL::Polygon_2<Kernel> polygon;
    for (const Point& p : m.vertices_at(frame_time(k))) polygon.push_back(Kernel::Point_2(p[0], p[1]));
    out.push_back(std::move(polygon));
  }
  return cached.emplace(key, std::move(out)).first->second;
}

/// How many of the method's own timed frames are not valid outlines (where
/// the checked morph takes a fallback frame instead).
std::size_t invalid_frames(const std::string& name, bool rigid) {
  std::size_t invalid = 0;
  for (const auto& polygon : unchecked_frames(name, rigid)) invalid += check_outline(polygon).is_valid() ? 0 : 1;
  return invalid;
}

// Setup: everything the constructor does after the correspondence.
void setup(::benchmark::State& state, const std::string& name, bool rigid) {
  const Rigid_case& c = rigid_case(name);
  const Morph_options options = rigid ? rigid_options() : Morph_options{};
  for (auto _ : state) {
    const Polygon_morpher_2<Kernel> m(c.source, c.target, c.pairs, std::nullopt, options);
    ::benchmark::DoNotOptimize(&m);
  }
  count_triangulation(state, *rigid_morpher(name).triangulation());
}

// The two parts of the rigid setup alone, on the morpher's own rings.
void triangulation(::benchmark::State& state, const std::string& name) {
  const Compatible_triangulation& built = *rigid_morpher(name).triangulation();
  const std::vector<Point> source(built.source.begin(), built.source.begin() + static_cast<std::ptrdiff_t>(built.boundary_points));
  const std::vector<Point> target(built.target.begin(), built.target.begin() + static_cast<std::ptrdiff_t>(built.boundary_points));
  for (auto _ : state) {
    const Compatible_triangulation t = compatible_triangulation(source, target, rigid_options().triangulation);
    ::benchmark::DoNotOptimize(t.triangles.data());
  }
  count_triangulation(state, built);
}

void factorization(::benchmark::State& state, const std::string& name) {
  const Compatible_triangulation& t = *rigid_morpher(name).triangulation();
  for (auto _ : state) {
    const Rigid_interpolation r(t.source, t.target, t.triangles);
    ::benchmark::DoNotOptimize(&r);
  }
  count_triangulation(state, t);
}

// 100 frames. `checked`: as the morph gives them by default, each frame
// checked exactly and replaced by a fallback where it is not valid.
void frames(::benchmark::State& state, const std::string& name, bool rigid, bool checked) {
  const Morph_options base = rigid ? rigid_options() : Morph_options{};
  const auto& m = morpher(name, checked ? base : unchecked(base),
                          std::string(rigid ? "rigid" : "default") + (checked ? "/checked" : ""));
  for (auto _ : state) {
    std::size_t points = 0;
    for (int k = 0; k < frame_count; ++k) points += m.vertices_at(frame_time(k)).size();
    ::benchmark::DoNotOptimize(points);
  }
  count_triangulation(state, *rigid_morpher(name).triangulation());
  state.counters["invalid_frames"] = static_cast<double>(invalid_frames(name, rigid));
}

// What the check alone costs: the exact validity check (`check_outline`, as
// the checked morph runs it on each frame) of the 100 unchecked frames.
void checks(::benchmark::State& state, const std::string& name, bool rigid) {
  const auto& polygons = unchecked_frames(name, rigid);
  for (auto _ : state) {
    std::size_t valid = 0;
    for (const auto& polygon : polygons) valid += check_outline(polygon).is_valid() ? 1 : 0;
    ::benchmark::DoNotOptimize(valid);
  }
  state.counters["invalid_frames"] = static_cast<double>(invalid_frames(name, rigid));
}

// The simplicity test alone, on the distinct vertices of the 100 unchecked
// frames (what `check_outline` hands it): CGAL's sweep (`CGAL::is_simple_2`,
// the baseline) against `internal::is_simple_ring`, in the same run.
void simplicity(::benchmark::State& state, const std::string& name, bool rigid, bool grid) {
  std::vector<std::vector<Kernel::Point_2>> rings;
  for (const auto& polygon : unchecked_frames(name, rigid)) {
    std::vector<Kernel::Point_2> q;
    for (const std::size_t k : internal::distinct_vertex_indices(polygon)) q.push_back(polygon[k]);
    rings.push_back(std::move(q));
  }
  std::size_t simple = 0;
  for (auto _ : state) {
    simple = 0;
    for (const auto& q : rings)
      simple += (grid ? internal::is_simple_ring<Kernel>(q) : CGAL::is_simple_2(q.begin(), q.end(), Kernel())) ? 1 : 0;
    ::benchmark::DoNotOptimize(simple);
  }
  state.counters["simple_frames"] = static_cast<double>(simple);
}

// The interpolator alone: Rigid_interpolation::positions_at, Steiner points
// included, no morpher around it.
void interpolator_frames(::benchmark::State& state, const std::string& name) {
  const Compatible_triangulation& t = *rigid_morpher(name).triangulation();
  const Rigid_interpolation r(t.source, t.target, t.triangles);
  for (auto _ : state) {
    std::size_t points = 0;
    for (int k = 0; k < frame_count; ++k) points += r.positions_at(frame_time(k)).size();
    ::benchmark::DoNotOptimize(points);
  }
  count_triangulation(state, t);
}

void register_case(const std::string& name) {
  const auto ms = ::benchmark::kMillisecond;
  ::benchmark::RegisterBenchmark(("rigid/setup/" + name).c_str(), setup, name, true)->Unit(ms);
  ::benchmark::RegisterBenchmark(("rigid/setup/triangulation/" + name).c_str(), triangulation, name)->Unit(ms);
  ::benchmark::RegisterBenchmark(("rigid/setup/factorization/" + name).c_str(), factorization, name)->Unit(ms);
  ::benchmark::RegisterBenchmark(("default/setup/" + name).c_str(), setup, name, false)->Unit(ms);
  ::benchmark::RegisterBenchmark(("rigid/100_frames/checked/" + name).c_str(), frames, name, true, true)->Unit(ms);
  ::benchmark::RegisterBenchmark(("default/100_frames/checked/" + name).c_str(), frames, name, false, true)->Unit(ms);
  ::benchmark::RegisterBenchmark(("rigid/100_frames/unchecked/" + name).c_str(), frames, name, true, false)->Unit(ms);
  ::benchmark::RegisterBenchmark(("default/100_frames/unchecked/" + name).c_str(), frames, name, false, false)
      ->Unit(ms);
  ::benchmark::RegisterBenchmark(("rigid/100_frames/interpolator/" + name).c_str(), interpolator_frames, name)
      ->Unit(ms);
  ::benchmark::RegisterBenchmark(("rigid/100_checks/" + name).c_str(), checks, name, true)->Unit(ms);
  ::benchmark::RegisterBenchmark(("default/100_checks/" + name).c_str(), checks, name, false)->Unit(ms);
  for (const bool rigid : {true, false})
    for (const bool grid : {false, true})
      ::benchmark::RegisterBenchmark(("simplicity/" + std::string(rigid ? "rigid/" : "default/") +
                                      (grid ? "is_simple_ring/" : "cgal_is_simple_2/") + name)
                                         .c_str(),
                                     simplicity, name, rigid, grid)
          ->Unit(ms);
}

// Registered at start-up, like BENCHMARK; the data are read on first use.
const int registered = [] {
  for (const char* name : {"italy_10m_to_110m", "italy_to_honshu", "cow_to_deer"}) register_case(name);
  return 0;
}();

}  // namespace
