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
// point k of the file. Rejected with `Parse_error`: anything else, a ring that
// is not closed (the message gives its first and last point), Z/M
// coordinates, text after the geometry, numbers beyond the range of a double
// (std::from_chars' rule: overflow, and non-zero numbers that round to zero;
// subnormal numbers are read), UTF-16 and UTF-32 text (named). Rejected with
// `Invalid_outline_error` (defect `has_holes`): interior rings.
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

class Wkt_polygon_parser {
public:
  explicit Wkt_polygon_parser(std::string_view text) : text_(text) {}

  /// Outer ring first, then the holes.
  std::vector<Wkt_ring> parse() {
    check_utf8_encoding(text_);
    if (has_utf8_byte_order_mark(text_)) pos_ = 3;
    skip_space();
    const std::size_t keyword_pos = pos_;
    const std::string keyword = read_keyword();
    std::vector<Wkt_ring> rings;
    if (keyword == "POLYGON") {
      rings = parse_polygon_body();
    } else if (keyword == "MULTIPOLYGON") {
      expect('(', "'(' after MULTIPOLYGON");
      rings = parse_polygon_body();
      skip_space();
      if (peek() == ',')
        fail("a MULTIPOLYGON with one part (this one has more; pass the part to morph)");
      expect(')', "')' closing the MULTIPOLYGON");
    } else if (keyword.empty()) {
      fail(at_end() ? "a WKT POLYGON, found empty input" : "the keyword POLYGON");
    } else {
      fail_at(keyword_pos, "POLYGON or MULTIPOLYGON, found '" + abbreviate_input(keyword) + "'");
    }
    skip_space();
    if (!at_end()) fail("end of input after the polygon");
    return rings;
  }

private:
  std::vector<Wkt_ring> parse_polygon_body() {
    skip_space();
    const std::size_t keyword_pos = pos_;
    const std::string modifier = read_keyword();
    if (modifier == "EMPTY") fail_at(keyword_pos, "a polygon with vertices, found EMPTY");
    if (modifier == "Z" || modifier == "M" || modifier == "ZM")
      fail_at(keyword_pos, "2D coordinates (Z and M coordinates are not supported)");
    if (!modifier.empty()) fail_at(keyword_pos, "'(' after POLYGON, found '" + abbreviate_input(modifier) + "'");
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
      const double x = parse_number();
      const double y = parse_number();
      ring.push_back({x, y});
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
      if (is_number_start(peek()))
        fail("',' or ')' after a point (only 2D coordinates are supported)");
      fail("',' or ')' after a point");
    }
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
  std::size_t pos_ = 0;
};

}  // namespace internal

/// Reads the WKT text `wkt` (see the file comment for the grammar).
/// Throws `Parse_error` on malformed text and `Invalid_outline_error` on holes.
/// The result is not validated: pass it to `check_outline()` or let
/// `compute_vertex_correspondence()` do so.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_wkt_polygon(std::string_view wkt) {
  return internal::polygon_from_rings<Kernel>(internal::Wkt_polygon_parser(wkt).parse());
}

/// Reads a WKT polygon from the file at `path`. Throws `Error` when the file
/// cannot be read, and as `read_wkt_polygon` otherwise.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_wkt_polygon_file(const std::string& path) {
  return read_wkt_polygon<Kernel>(internal::read_text_file(path));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_WKT_POLYGON_H
