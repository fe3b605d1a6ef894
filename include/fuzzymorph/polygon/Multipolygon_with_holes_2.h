// Multipolygon_with_holes_2: several polygons with holes, the outline of a
// country with islands and enclaves or of a glyph with a separate dot.
//
// It mirrors the part of CGAL 6.0's `CGAL::Multipolygon_with_holes_2`
// (Polygon/Multipolygon_with_holes_2.h) that fuzzymorph uses: the same
// template parameters, typedefs and member names, so that code written
// against this class compiles against CGAL's once Debian ships CGAL 6 (its
// 5.5 has none). The members CGAL 6.0 does not document are marked (the
// one-polygon constructor, `begin()`/`end()`, `is_empty()`); code meant to
// switch should iterate with `polygons_with_holes()`.
//
// The class stores; it does not validate. `check_multipolygon()` says
// whether the polygons form a valid OGC MultiPolygon, and the readers
// (read_wkt_multipolygon, ...) return only valid ones, shells
// counter-clockwise and holes clockwise.
#ifndef FUZZYMORPH_POLYGON_MULTIPOLYGON_WITH_HOLES_2_H
#define FUZZYMORPH_POLYGON_MULTIPOLYGON_WITH_HOLES_2_H

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace fuzzymorph {

template <class Kernel, class Container = std::vector<typename Kernel::Point_2>>
class Multipolygon_with_holes_2 {
public:
  using Traits = Kernel;
  using Polygon_2 = CGAL::Polygon_2<Kernel, Container>;
  using Polygon_with_holes_2 = CGAL::Polygon_with_holes_2<Kernel, Container>;
  using Polygon_with_holes_container = std::vector<Polygon_with_holes_2>;
  using Polygon_with_holes_iterator = typename Polygon_with_holes_container::iterator;
  using Polygon_with_holes_const_iterator = typename Polygon_with_holes_container::const_iterator;
  using Size = std::size_t;

  Multipolygon_with_holes_2() = default;

  /// The polygons with holes of [begin, end).
  template <class InputIterator>
  Multipolygon_with_holes_2(InputIterator begin, InputIterator end) : polygons_(begin, end) {}

  /// One polygon with holes (not in CGAL 6, which has only the range form).
  explicit Multipolygon_with_holes_2(Polygon_with_holes_2 polygon) { polygons_.push_back(std::move(polygon)); }

  Polygon_with_holes_container& polygons_with_holes() { return polygons_; }
  const Polygon_with_holes_container& polygons_with_holes() const { return polygons_; }

  Polygon_with_holes_iterator polygons_with_holes_begin() { return polygons_.begin(); }
  Polygon_with_holes_iterator polygons_with_holes_end() { return polygons_.end(); }
  Polygon_with_holes_const_iterator polygons_with_holes_begin() const { return polygons_.begin(); }
  Polygon_with_holes_const_iterator polygons_with_holes_end() const { return polygons_.end(); }

  /// The same range, for range-for (not in CGAL 6).
  Polygon_with_holes_iterator begin() { return polygons_.begin(); }
  Polygon_with_holes_iterator end() { return polygons_.end(); }
  Polygon_with_holes_const_iterator begin() const { return polygons_.begin(); }
  Polygon_with_holes_const_iterator end() const { return polygons_.end(); }

  /// A polygon without holes as a new part.
  void add_polygon(const Polygon_2& polygon) { polygons_.emplace_back(polygon); }
  void add_polygon_with_holes(const Polygon_with_holes_2& polygon) { polygons_.push_back(polygon); }
  void add_polygon_with_holes(Polygon_with_holes_2&& polygon) { polygons_.push_back(std::move(polygon)); }

  void erase_polygon_with_holes(Polygon_with_holes_const_iterator position) { polygons_.erase(position); }
  void clear() { polygons_.clear(); }

  /// CGAL 6.0 spells it `number_of_polygons_wih_holes` (fixed in 6.2); both
  /// are here.
  Size number_of_polygons_with_holes() const { return polygons_.size(); }
  Size number_of_polygons_wih_holes() const { return polygons_.size(); }

  /// No polygon (not in CGAL 6.0's documentation).
  bool is_empty() const { return polygons_.empty(); }

private:
  Polygon_with_holes_container polygons_;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_MULTIPOLYGON_WITH_HOLES_2_H
