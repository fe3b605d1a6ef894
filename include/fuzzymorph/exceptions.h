// Typed exceptions thrown by fuzzymorph. The library never prints: every
// failure reaches the caller as one of these, with a reason a user can act on.
#ifndef FUZZYMORPH_EXCEPTIONS_H
#define FUZZYMORPH_EXCEPTIONS_H

#include <cstddef>
#include <stdexcept>
#include <string>

namespace fuzzymorph {

/// Base of every exception fuzzymorph throws on purpose.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Malformed text input (WKT, later GeoJSON and SVG). `line()` and `column()`
/// are 1-based positions of the offending character; 0 when unknown.
class Parse_error : public Error {
public:
  Parse_error(const std::string& what_expected, std::size_t line, std::size_t column)
      : Error("line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
              what_expected),
        line_(line), column_(column), reason_(what_expected) {}

  std::size_t line() const noexcept { return line_; }
  std::size_t column() const noexcept { return column_; }
  /// The message without the position prefix.
  const std::string& reason() const noexcept { return reason_; }

private:
  std::size_t line_;
  std::size_t column_;
  std::string reason_;
};

/// Why an outline cannot be morphed. See `check_outline()`.
enum class Outline_defect {
  none,
  non_finite_coordinate,  ///< NaN or infinity among the coordinates
  too_few_vertices,       ///< fewer than 3 distinct vertices
  zero_area,              ///< all vertices on one line
  not_simple,             ///< two edges intersect (or overlap, or touch)
  has_holes,              ///< the input had interior rings (the single-polygon readers)
  out_of_range,           ///< a coordinate beyond 1e100 in magnitude, or the whole outline within 1e-100
  // Defects between the rings of a multipolygon (see check_multipolygon):
  rings_cross,            ///< two rings cross (at a point interior to both, or at a vertex)
  rings_overlap,          ///< two rings touch along a segment (OGC allows touching at points only)
  hole_outside_shell,     ///< a hole not inside the outer ring of its polygon
  nested_holes,           ///< a hole inside another hole of the same polygon
  parts_overlap,          ///< the interiors of two polygons of a multipolygon overlap
  disconnected_interior   ///< the rings of a polygon touch in a cycle, cutting its interior in pieces
};

/// The name of `defect` as written above ("rings_cross"), for messages and
/// bindings.
inline const char* outline_defect_name(Outline_defect defect) {
  switch (defect) {
    case Outline_defect::none: return "none";
    case Outline_defect::non_finite_coordinate: return "non_finite_coordinate";
    case Outline_defect::too_few_vertices: return "too_few_vertices";
    case Outline_defect::zero_area: return "zero_area";
    case Outline_defect::not_simple: return "not_simple";
    case Outline_defect::has_holes: return "has_holes";
    case Outline_defect::out_of_range: return "out_of_range";
    case Outline_defect::rings_cross: return "rings_cross";
    case Outline_defect::rings_overlap: return "rings_overlap";
    case Outline_defect::hole_outside_shell: return "hole_outside_shell";
    case Outline_defect::nested_holes: return "nested_holes";
    case Outline_defect::parts_overlap: return "parts_overlap";
    case Outline_defect::disconnected_interior: return "disconnected_interior";
  }
  return "";
}

/// The input is well formed but is not an outline fuzzymorph accepts.
class Invalid_outline_error : public Error {
public:
  Invalid_outline_error(Outline_defect defect, const std::string& reason)
      : Error(reason), defect_(defect) {}
  Outline_defect defect() const noexcept { return defect_; }

private:
  Outline_defect defect_;
};

/// An input larger than the cap its reader was given (see
/// `read_stream_bounded`): refused before it fills the memory.
class Input_too_large_error : public Error {
public:
  using Error::Error;
};

/// An option or argument outside its domain (a hint index out of range,
/// similarity weights that do not sum to 1, ...).
class Invalid_argument_error : public Error {
public:
  using Error::Error;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_EXCEPTIONS_H
