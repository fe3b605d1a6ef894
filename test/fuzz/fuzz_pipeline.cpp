// Fuzz target: the whole morph on two small polygons decoded from the bytes.
//
// Layout: a count byte (3 + b % 22 vertices, so 3..24), then that many
// vertices as two little-endian int16 coordinates; the same for the second
// polygon; then an optional options byte (bits 0-1 the solver, 2 the paper's
// blend, 3 the origin pivot, 4 the spread collapse, 5 a hint read from the
// next two bytes, 6 a multiresolution base small enough to refine, 7 a scale
// byte next: both polygons are multiplied by 2^(8 b), b a signed byte, from
// 2^-1024 to 2^1016); then an optional method byte (absent or bit 0 clear: the
// paper's method, as before it existed; bit 0 set: the default morph, with
// bits 1-2 the in-betweens, 3-4 the transformation rule, 5 the physical
// correspondence, 6 no fallback, 7 intrinsic frames closed by lengths only, as
// published). Small integers make valid outlines common, and every
// number type holds them exactly, so whatever goes wrong is the algorithm's;
// a power of two keeps them exact at any scale, so the scales show where the
// arithmetic stops (an outline beyond it must be refused, not morphed into
// NaN).
//
// Checked: check_outline on both; when both are valid, the correspondence by
// every exact solver (they must agree on the optimal cost, multiresolution
// never beats it), Polygon_morpher_2 at t = 0, 0.5, 1 (finite points; the end
// frames are made of the outlines' own vertices), and Curve_morpher_2 on the
// same polygons as curved outlines.
#include "fuzz_support.h"
#include "fuzz_targets.h"

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/curve/Curve_morpher_2.h>
#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

using namespace fuzzymorph;
using fuzz::Epick;
using Polygon = CGAL::Polygon_2<Epick>;

namespace {

bool is_finite(const Polygon& polygon) {
  return std::all_of(polygon.begin(), polygon.end(),
                     [](const Epick::Point_2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); });
}

/// Every vertex of `frame` is a vertex of `outline`.
bool uses_vertices_of(const Polygon& frame, const Polygon& outline) {
  return std::all_of(frame.begin(), frame.end(), [&](const Epick::Point_2& p) {
    return std::find(outline.begin(), outline.end(), p) != outline.end();
  });
}

void check_solvers(const Polygon& source, const Polygon& target, const Correspondence_options& options) {
  const Fuzzy_correspondence_2<Epick> problem(source, target, options.weights);
  const auto by = [&](Correspondence_solver solver) {
    return problem.solve(options.hint, solver, options.multiresolution_base, options.multiresolution_radius);
  };
  const Vertex_correspondence dc = by(Correspondence_solver::divide_and_conquer);
  const Vertex_correspondence dp = by(Correspondence_solver::dynamic_programming);
  const Vertex_correspondence dijkstra = by(Correspondence_solver::dijkstra);
  const Vertex_correspondence multires = by(Correspondence_solver::multiresolution);
  const std::size_t larger = std::max(dc.source_vertices, dc.target_vertices);
  for (const Vertex_correspondence* c : {&dc, &dp, &dijkstra, &multires}) {
    FUZZ_CHECK(c->pairs.size() == larger);
    FUZZ_CHECK(std::isfinite(c->cost) && c->similarity >= 0 && c->similarity <= 1);
  }
  FUZZ_CHECK(std::abs(dc.cost - dijkstra.cost) <= 1e-9);
  FUZZ_CHECK(std::abs(dp.cost - dijkstra.cost) <= 1e-9);
  FUZZ_CHECK(multires.cost >= dijkstra.cost - 1e-9);
}

void check_polygon_morph(const Polygon& source, const Polygon& target, const Morph_options& options) {
  const Polygon_morpher_2<Epick> morph(source, target, options);
  const Polygon first = morph.polygon_at(0.0), middle = morph.polygon_at(0.5), last = morph.polygon_at(1.0);
  FUZZ_CHECK(is_finite(middle));
  FUZZ_CHECK(uses_vertices_of(first, source));
  FUZZ_CHECK(uses_vertices_of(last, target));
}

void check_curve_morph(const Polygon& source, const Polygon& target, const Morph_options& options) {
  Curve_morph_options curve_options;
  curve_options.morph = options;
  curve_options.flattening.max_points = 20000;
  const Curve_morpher_2<Epick> morph(curved_outline_from_polygon(source), curved_outline_from_polygon(target),
                                     curve_options);
  for (const double t : {0.0, 0.5, 1.0}) FUZZ_CHECK(is_finite(morph.polygon_at(t)));
}

}  // namespace

int fuzz_pipeline(const std::uint8_t* data, std::size_t size) {
  fuzz::Byte_reader in(data, size);
  std::optional<Polygon> source = in.ring(22);
  std::optional<Polygon> target = in.ring(22);
  if (!source || !target) return 0;
  std::uint8_t flags = 0;
  (void)in.byte(flags);

  Morph_options options = Morph_options::paper();
  options.correspondence.solver = static_cast<Correspondence_solver>(flags & 3);
  if (flags & 4) options.blend = Matrix_blend::paper;
  if (flags & 8) options.pivot = Interpolation_pivot::origin;
  if (flags & 16) options.collapse = Collapse_rule::spread;
  if (flags & 32) {
    // One past the last vertex now and then: an out-of-range hint must be refused.
    std::uint8_t i = 0, j = 0;
    (void)in.byte(i);
    (void)in.byte(j);
    options.correspondence.hint = Vertex_pair{i % (source->size() + 1), j % (target->size() + 1)};
  }
  if (flags & 64) options.correspondence.multiresolution_base = 16;
  std::uint8_t scale = 0;
  if ((flags & 128) && in.byte(scale)) {
    const int exponent = 8 * static_cast<std::int8_t>(scale);
    for (Polygon* polygon : {&*source, &*target})
      for (auto& p : polygon->container())
        p = Epick::Point_2(std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent));
  }

  std::uint8_t method = 0;
  if (in.byte(method) && (method & 1)) {
    const Morph_options paper = options;
    options = Morph_options{};
    options.correspondence = paper.correspondence;
    options.blend = paper.blend;
    options.pivot = paper.pivot;
    options.method = static_cast<Interpolation_method>((method >> 1) & 3);
    options.transformation = static_cast<Transformation_rule>(((method >> 3) & 3) % 3);
    if (method & 32) options.correspondence_method = Correspondence_method::physical;
    if (method & 64) options.fallback.clear();
    if (method & 128) options.intrinsic_closure = Intrinsic_closure::lengths;
  }

  const Outline_check source_check = check_outline(*source), target_check = check_outline(*target);
  FUZZ_CHECK(source_check.is_valid() == source_check.reason.empty());
  FUZZ_CHECK(target_check.is_valid() == target_check.reason.empty());
  if (!source_check.is_valid() || !target_check.is_valid()) return 0;

  const std::string_view no_text;
  fuzz::expecting_errors(no_text, [&] { check_solvers(*source, *target, options.correspondence); });
  fuzz::expecting_errors(no_text, [&] { check_polygon_morph(*source, *target, options); });
  fuzz::expecting_errors(no_text, [&] { check_curve_morph(*source, *target, options); });
  return 0;
}
