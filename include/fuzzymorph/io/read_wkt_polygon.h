// read_wkt_polygon: a WKT POLYGON (or a MULTIPOLYGON of one part) into a
// CGAL::Polygon_2.
//
// Why not CGAL::IO::read_polygon_WKT: it swallows the parse error (it only sets
// failbit), so a user cannot be told where the text is wrong, and it parses
// through the kernel's number type. This reader is strict, reports line and
// column, and reads every coordinate as the nearest double (locale
// independent), which every kernel then holds exactly.
//
// Accepted: `POLYGON ((x y, x y, ...))`, keyword case-insensitive, any white
// space, a leading UTF-8 byte order mark, and `MULTIPOLYGON (((...)))` with
// exactly one part. Every ring ends with its first point, as OGC Simple
// Features requires (06-103r4, 6.1.7.1: a LinearRing is closed; GEOS refuses
// open rings too); that closing point is dropped, so vertex k of the result is
// point k of the file.
//
// GIS forms, read into 2D and reported through `Outline_metadata`:
// - `POLYGON Z ((x y z, ...))`, `POLYGON M ((x y m, ...))`, `POLYGON ZM ((x y z
//   m, ...))` (ISO 13249-3; also glued, `POLYGONZ` as some writers spell it, and
//   after MULTIPOLYGON), and untagged points of 3 or 4 numbers, which PostGIS
//   and GEOS read as Z and ZM: Z and M are dropped (`had_z`, `had_m`). Every
//   point of the polygon has as many numbers as its first, or as the tag says;
//   a ring that mixes 2D and 3D points is a `Parse_error` at the point. A ring
//   is closed when its first and last points agree in x and y (GEOS'
//   isClosed compares in 2D too).
// - EWKT `SRID=4326;POLYGON (...)`: the SRID, a whole number, is kept
//   (`srid`); a malformed one is a `Parse_error` at it.
//
// Rejected with `Parse_error`: anything else, a ring that is not closed (the
// message gives its first and last point), text after the geometry, numbers
// beyond the range of a double (std::from_chars' rule: overflow, and non-zero
// numbers that round to zero; subnormal numbers are read), UTF-16 and UTF-32
// text (named). Rejected with `Invalid_outline_error` (defect `has_holes`):
// interior rings.
//
// Kernel requirements: `K::Point_2` constructible from two doubles.
#ifndef FUZZYMORPH_IO_READ_WKT_POLYGON_H
#define FUZZYMORPH_IO_READ_WKT_POLYGON_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <CGAL/Polygon_2.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzymorph {
namespace internal {

using Wkt_ring = Plain_ring;

/// How many polygons a MULTIPOLYGON may hold: exactly one (read_wkt_polygon)
/// or any number (read_wkt_multipolygon).
using Wkt_parts = Polygon_count;

class Wkt_polygon_parser {
public:
  explicit Wkt_polygon_parser(std::string_view text, Wkt_parts parts = Wkt_parts::one)
      : text_(text), parts_(parts) {}

  /// Outer ring first, then the holes (the first part, with `Wkt_parts::one` the only one).
  std::vector<Wkt_ring> parse() { return parse_parts().front(); }

  /// The polygons, each outer ring first, then its holes; never empty.
  std::vector<std::vector<Wkt_ring>> parse_parts() {
    check_utf8_encoding(text_);
    if (has_utf8_byte_order_mark(text_)) pos_ = 3;
    skip_space();
    std::size_t keyword_pos = pos_;
    std::string keyword = read_keyword();
    if (keyword == "SRID") {
      parse_srid();
      skip_space();
      keyword_pos = pos_;
      keyword = read_keyword();
    }
    // A tag glued to the keyword (POLYGONZ, MULTIPOLYGONZM) as PostGIS writes M.
    std::string glued_tag;
    for (const char* base : {"MULTIPOLYGON", "POLYGON"}) {
      const std::string name = base;
      if (keyword.size() > name.size() && keyword.compare(0, name.size(), name) == 0) {
        const std::string tag = keyword.substr(name.size());
        if (tag == "Z" || tag == "M" || tag == "ZM") {
          glued_tag = tag;
          keyword = name;
        }
        break;
      }
    }
    std::vector<std::vector<Wkt_ring>> parts;
    if (keyword == "POLYGON" || keyword == "MULTIPOLYGON") {
      parse_tag(keyword, glued_tag);
      if (keyword == "POLYGON") {
        parts.push_back(parse_polygon_body());
      } else {
        expect('(', "'(' after MULTIPOLYGON");
        parts.push_back(parse_polygon_body());
        skip_space();
        while (peek() == ',') {
          if (parts_ == Wkt_parts::one)
            fail("a MULTIPOLYGON with one part (this one has more; pass the part to morph)");
          ++pos_;
          parts.push_back(parse_polygon_body());
          skip_space();
        }
        expect(')', parts_ == Wkt_parts::one ? "')' closing the MULTIPOLYGON"
                                             : "',' or ')' after a polygon of the MULTIPOLYGON");
      }
    } else if (keyword.empty()) {
      fail(!at_end() ? "the keyword POLYGON"
                     : metadata_.srid ? "a WKT POLYGON after the SRID" : "a WKT POLYGON, found empty input");
    } else {
      fail_at(keyword_pos, "POLYGON or MULTIPOLYGON, found '" + abbreviate_input(keyword) + "'");
    }
    skip_space();
    if (!at_end()) fail("end of input after the polygon");
    metadata_.had_z = dimension_.z;
    metadata_.had_m = dimension_.m;
    return parts;
  }

  /// What `parse()` found beside the rings: Z or M dropped, the SRID.
  const Outline_metadata& metadata() const { return metadata_; }

private:
  /// The numbers of a point: x y, then z and m as the tag or the first point says.
  struct Dimension {
    bool known = false;  ///< set by a tag, or by the first point
    bool tagged = false;
    bool z = false, m = false;
    std::string tag;  ///< as messages name it, "POLYGON Z"
    std::size_t count() const { return 2 + (z ? 1 : 0) + (m ? 1 : 0); }
    std::string names() const { return std::string("x y") + (z ? " z" : "") + (m ? " m" : ""); }
  };

  /// `SRID=N;` after the keyword SRID (EWKT, as PostGIS writes it).
  void parse_srid() {
    expect('=', "'=' after SRID");
    skip_space();
    const std::size_t begin = pos_;
    std::size_t p = pos_;
    while (p < text_.size() && std::isdigit(static_cast<unsigned char>(text_[p]))) ++p;
    std::size_t q = p;
    while (q < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[q])) || text_[q] == '.' ||
                                text_[q] == '-' || text_[q] == '+'))
      ++q;
    if (p == begin || q != p)
      fail_at(begin, "the SRID, a whole number, after 'SRID='" +
                         (q > begin ? " (found '" + abbreviate_input(text_.substr(begin, q - begin)) + "')"
                                    : std::string()));
    long srid = 0;
    const auto [end, ec] = std::from_chars(text_.data() + begin, text_.data() + p, srid);
    if (ec != std::errc() || end != text_.data() + p)
      fail_at(begin, "an SRID within the range of a long integer (" + abbreviate_input(text_.substr(begin, p - begin)) +
                         " is not)");
    metadata_.srid = srid;
    pos_ = p;
    expect(';', "';' after the SRID");
  }

  /// The tag after POLYGON or MULTIPOLYGON: Z, M, ZM, or none (EMPTY refused).
  void parse_tag(const std::string& keyword, const std::string& glued) {
    skip_space();
    const std::size_t tag_pos = pos_;
    const std::string tag = glued.empty() ? read_keyword() : glued;
    if (tag == "EMPTY") fail_at(tag_pos, "a polygon with vertices, found EMPTY");
    if (tag == "Z" || tag == "M" || tag == "ZM") {
      dimension_ = Dimension{true, true, tag != "M", tag != "Z", keyword + " " + tag};
      skip_space();
      const std::size_t empty_pos = pos_;
      if (read_keyword() == "EMPTY") fail_at(empty_pos, "a polygon with vertices, found EMPTY");
      pos_ = empty_pos;
      return;
    }
    if (!tag.empty()) fail_at(tag_pos, "'(' after " + keyword + ", found '" + abbreviate_input(tag) + "'");
  }

  std::vector<Wkt_ring> parse_polygon_body() {
    expect('(', "'(' opening the polygon");
    std::vector<Wkt_ring> rings;
    rings.push_back(parse_ring());
    skip_space();
    while (peek() == ',') {
      ++pos_;
      rings.push_back(parse_ring());
      skip_space();
    }
    expect(')', "',' or ')' after a ring");
    return rings;
  }

  Wkt_ring parse_ring() {
    expect('(', "'(' opening a ring");
    Wkt_ring ring;
    for (;;) {
      ring.push_back(parse_point());
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ')') {
        if (ring.front() != ring.back()) {
          const auto& first = ring.front();
          const auto& last = ring.back();
          throw_at(pos_, "the ring is not closed: its first point is " + format_point(first[0], first[1]) +
                             " and its last " + format_point(last[0], last[1]) +
                             "; a WKT ring ends with its first point (OGC Simple Features 06-103r4, 6.1.7.1: "
                             "a LinearRing is closed); add " + format_point(first[0], first[1]) + " at its end");
        }
        ++pos_;
        return ring;
      }
      fail("',' or ')' after a point");
    }
  }

  /// x y and the Z and M the dimension has (dropped). The first point of an
  /// untagged polygon sets the dimension: 3 numbers are x y z, 4 x y z m.
  std::array<double, 2> parse_point() {
    const double x = parse_number();
    const double y = parse_number();
    if (!dimension_.known) {
      std::size_t extra = 0;
      for (skip_space(); extra < 2 && is_number_start(peek()); skip_space()) parse_number(), ++extra;
      if (is_number_start(peek()))
        fail("',' or ')' after a point (a point has at most 4 coordinates, x y z m)");
      dimension_ = Dimension{true, false, extra >= 1, extra == 2, ""};
      return {x, y};
    }
    for (std::size_t k = 2; k < dimension_.count(); ++k) {
      skip_space();
      if (!is_number_start(peek())) fail("a number: " + described_dimension() + "; this one has " + std::to_string(k));
      parse_number();
    }
    skip_space();
    if (is_number_start(peek())) fail("',' or ')' after a point: " + described_dimension());
    return {x, y};
  }

  /// Why every point has the same numbers, e.g. "POLYGON Z points have 3
  /// coordinates (x y z)".
  std::string described_dimension() const {
    const std::string count = std::to_string(dimension_.count()) + " coordinates (" + dimension_.names() + ")";
    if (dimension_.tagged) return dimension_.tag + " points have " + count;
    return "the polygon's first point has " + count + ", and so has every point (only 2D or only 3D points in " +
           "a polygon, not both)";
  }

  double parse_number() {
    skip_space();
    const std::size_t begin = pos_;
    std::size_t p = pos_;
    if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
    std::size_t mantissa_digits = 0;
    while (p < text_.size() && std::isdigit(static_cast<unsigned char>(text_[p]))) ++p, ++mantissa_digits;
    if (p < text_.size() && text_[p] == '.') {
      ++p;
      while (p < text_.size() && std::isdigit(static_cast<unsigned char>(text_[p]))) ++p, ++mantissa_digits;
    }
    if (mantissa_digits == 0) fail_at(begin, "a number");
    if (p < text_.size() && (text_[p] == 'e' || text_[p] == 'E')) {
      std::size_t q = p + 1;
      if (q < text_.size() && (text_[q] == '+' || text_[q] == '-')) ++q;
      const std::size_t exponent_begin = q;
      while (q < text_.size() && std::isdigit(static_cast<unsigned char>(text_[q]))) ++q;
      if (q == exponent_begin) fail_at(q, "digits of the exponent");
      p = q;
    }
    if (p < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[p])) || text_[p] == '.'))
      fail_at(begin, "a number (found '" + abbreviate_input(text_.substr(begin, p + 1 - begin)) + "')");
    // from_chars does not take a leading '+'.
    const char* first = text_.data() + (text_[begin] == '+' ? begin + 1 : begin);
    double value = 0;
    const auto [end, ec] = std::from_chars(first, text_.data() + p, value);
    if (ec == std::errc::result_out_of_range)
      fail_at(begin, "a coordinate within the range of a double (" + abbreviate_input(text_.substr(begin, p - begin)) +
                         " is not)");
    if (ec != std::errc() || end != text_.data() + p) fail_at(begin, "a number");
    pos_ = p;
    return value;
  }

  static bool is_number_start(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }

  std::string read_keyword() {
    std::string word;
    while (pos_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[pos_])))
      word += static_cast<char>(std::toupper(static_cast<unsigned char>(text_[pos_++])));
    return word;
  }

  void expect(char c, const std::string& what) {
    skip_space();
    if (peek() != c) fail(what);
    ++pos_;
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }

  [[noreturn]] void fail(const std::string& expected) const { fail_at(pos_, expected); }

  [[noreturn]] void fail_at(std::size_t where, const std::string& expected) const {
    std::string found;
    if (where >= text_.size()) found = " (reached the end of the input)";
    throw_at(where, "expected " + expected + found);
  }

  [[noreturn]] void throw_at(std::size_t where, const std::string& reason) const {
    const auto [line, column] = utf8_line_and_column(text_, where);
    throw Parse_error(reason, line, column);
  }

  std::string_view text_;
  Wkt_parts parts_;
  std::size_t pos_ = 0;
  Dimension dimension_;
  Outline_metadata metadata_;
};

}  // namespace internal

/// Reads the WKT or EWKT text `wkt` (see the file comment for the grammar).
/// Throws `Parse_error` on malformed text and `Invalid_outline_error` on holes.
/// With `metadata`, stores there whether Z or M values were dropped and the
/// SRID. The result is not validated: pass it to `check_outline()` or let
/// `compute_vertex_correspondence()` do so.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_wkt_polygon(std::string_view wkt, Outline_metadata* metadata = nullptr) {
  internal::Wkt_polygon_parser parser(wkt);
  CGAL::Polygon_2<Kernel> polygon = internal::polygon_from_rings<Kernel>(parser.parse());
  if (metadata) *metadata = parser.metadata();
  return polygon;
}

/// Reads a WKT polygon from the file at `path`. Throws `Error` when the file
/// cannot be read, and as `read_wkt_polygon` otherwise.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_wkt_polygon_file(const std::string& path, Outline_metadata* metadata = nullptr) {
  return read_wkt_polygon<Kernel>(internal::read_text_file(path), metadata);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_WKT_POLYGON_H
