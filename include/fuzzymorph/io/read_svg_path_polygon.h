// read_svg_path_polygon: SVG path data (the `d` attribute of a `<path>`) into a
// CGAL::Polygon_2.
//
// Accepted: the SVG path grammar restricted to the polygonal commands M m L l
// H h V v Z z, absolute (upper case) and relative (lower case). As in SVG:
// - the path data starts with M or m (an initial m is relative to (0, 0));
// - a command's arguments may repeat without repeating the letter; extra
//   coordinate pairs after M are implicit L, after m implicit l;
// - numbers are separated by white space, by one comma (with optional white
//   space around it), or by nothing where that is unambiguous: "1-2" is 1 and
//   -2, ".5.5" is 0.5 and 0.5, and "1.2.3" is 1.2 and 0.3 (a number ends where
//   a second '.' starts the next); numbers may have a sign and an exponent
//   ("-1.5e-3"), and "1." is a number;
// - Z may be omitted: the outline is closed implicitly.
// Only the first subpath is read: it ends at the first Z or z, or at a second
// M or m, and everything after that end is ignored (not even checked). A
// closing point equal to the first is dropped, so vertex k of the result is
// the k-th point the path visits. Relative coordinates are added up in double
// (exact for integers). Coordinates are taken as written: no transform, no
// viewBox, no y flip.
//
// Rejected with `Parse_error`, at the 1-based line and column of the offending
// character (columns count UTF-8 characters): curve commands (C c S s Q q T t
// A a), other letters, missing or malformed numbers, numbers beyond the range
// of a double (also when relative steps add up beyond it), empty path data.
//
// `read_svg_polygon` reads an SVG document: the `d` attribute of its first
// `path` element (any namespace prefix; comments, CDATA sections, processing
// instructions and the DOCTYPE are skipped) is the path data, and errors carry
// positions in the document. A first `path` without `d` is an error. XML
// character references inside `d` are not decoded. `read_svg_path_polygon_file`
// reads either kind of file: a file whose first non-space character is '<' as
// an SVG document, any other (a `.svgpath` file) as bare path data.
//
// Kernel requirements: `K::Point_2` constructible from two doubles.
#ifndef FUZZYMORPH_IO_READ_SVG_PATH_POLYGON_H
#define FUZZYMORPH_IO_READ_SVG_PATH_POLYGON_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <CGAL/Polygon_2.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// The points a subpath visits, in order, closing point included if written.
using Svg_ring = Plain_ring;

/// Positions and error reporting over a whole text (a file or bare path data).
class Svg_text {
public:
  explicit Svg_text(std::string_view text) : text_(text) {}

  std::string_view text() const { return text_; }

  /// The character at byte `where` (all its UTF-8 bytes), quoted, or a note
  /// that `where` is at `end`.
  std::string found_at(std::size_t where, std::size_t end, const char* end_note) const {
    if (where >= end) return std::string(", reached the end of the ") + end_note;
    std::size_t length = 1;
    while (where + length < text_.size() &&
           (static_cast<unsigned char>(text_[where + length]) & 0xC0) == 0x80)
      ++length;
    return ", found '" + std::string(text_.substr(where, length)) + "'";
  }

  [[noreturn]] void fail_at(std::size_t where, const std::string& expected) const {
    std::size_t line = 1, column = 1;
    // A leading byte order mark is not a column.
    std::size_t k = text_.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    for (; k < where && k < text_.size(); ++k) {
      const unsigned char c = static_cast<unsigned char>(text_[k]);
      if (c == '\n') line++, column = 1;
      else if ((c & 0xC0) != 0x80) ++column;
    }
    throw Parse_error("expected " + expected, line, column);
  }

private:
  std::string_view text_;
};

class Svg_path_parser {
public:
  /// Parses the bytes [begin, end) of `text` as path data.
  Svg_path_parser(std::string_view text, std::size_t begin, std::size_t end)
      : text_(text), s_(text), pos_(begin), end_(end) {}

  Svg_ring parse_first_subpath() {
    skip_space();
    if (at_end()) fail("path data starting with M or m, found empty input");
    if (peek() != 'M' && peek() != 'm')
      fail("path data starting with a moveto command (M or m)" + found());
    Svg_ring ring;
    double x = 0, y = 0;
    for (bool first_command = true;; first_command = false) {
      skip_space();
      if (at_end()) break;
      const char command = peek();
      if (is_curve(command))
        fail("a polygonal command (M, L, H, V, Z); curves are not supported yet" + found());
      if (!is_polygonal(command)) {
        if (std::isalpha(static_cast<unsigned char>(command)))
          fail("a path command (M, L, H, V or Z)" + found());
        fail("a path command or a number" + found());
      }
      ++pos_;
      const bool relative = command >= 'a';
      char group = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
      if (group == 'Z') break;
      if (group == 'M' && !first_command) break;  // a second subpath
      // The argument groups of this command, one vertex each.
      for (bool first_group = true;; first_group = false) {
        skip_space();
        if (first_group) {
          if (!is_number_start(peek())) fail(std::string("a number after ") + command + found());
        } else if (peek() == ',') {
          ++pos_;
          skip_space();
          if (!is_number_start(peek())) fail("a number after ','" + found());
        } else if (!is_number_start(peek())) {
          break;
        }
        const std::size_t group_pos = pos_;
        if (group == 'M' || group == 'L') {
          const double nx = parse_number("a number (the x coordinate)");
          skip_comma_space();
          const double ny = parse_number("a number (the y coordinate)");
          x = relative ? x + nx : nx;
          y = relative ? y + ny : ny;
        } else if (group == 'H') {
          const double nx = parse_number("a number (the x coordinate)");
          x = relative ? x + nx : nx;
        } else {
          const double ny = parse_number("a number (the y coordinate)");
          y = relative ? y + ny : ny;
        }
        if (!std::isfinite(x) || !std::isfinite(y))
          fail_at(group_pos, "coordinates within the range of a double (the relative step "
                             "starting here leaves it)");
        ring.push_back({x, y});
        if (group == 'M') group = 'L';  // further pairs are implicit linetos
      }
    }
    return ring;
  }

private:
  double parse_number(const std::string& what) {
    const std::size_t begin = pos_;
    std::size_t p = pos_;
    if (p < end_ && (s_[p] == '+' || s_[p] == '-')) ++p;
    std::size_t mantissa_digits = 0;
    while (p < end_ && is_digit(s_[p])) ++p, ++mantissa_digits;
    if (p < end_ && s_[p] == '.') {
      ++p;
      while (p < end_ && is_digit(s_[p])) ++p, ++mantissa_digits;
    }
    if (mantissa_digits == 0) fail_at(begin, what + found_at(begin));
    if (p < end_ && (s_[p] == 'e' || s_[p] == 'E')) {
      std::size_t q = p + 1;
      if (q < end_ && (s_[q] == '+' || s_[q] == '-')) ++q;
      const std::size_t exponent_begin = q;
      while (q < end_ && is_digit(s_[q])) ++q;
      if (q == exponent_begin) fail_at(q, "digits of the exponent" + found_at(q));
      p = q;
    }
    // from_chars does not take a leading '+'.
    const char* first = s_.data() + (s_[begin] == '+' ? begin + 1 : begin);
    const char* last = s_.data() + p;
    double value = 0;
    const auto [stop, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range)
      fail_at(begin, "a coordinate within the range of a double (" +
                         std::string(s_.substr(begin, p - begin)) + " is not)");
    if (ec != std::errc() || stop != last) fail_at(begin, what + found_at(begin));
    pos_ = p;
    return value;
  }

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_number_start(char c) { return is_digit(c) || c == '-' || c == '+' || c == '.'; }
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
  }
  static bool is_polygonal(char c) {
    return c == 'M' || c == 'm' || c == 'L' || c == 'l' || c == 'H' || c == 'h' || c == 'V' ||
           c == 'v' || c == 'Z' || c == 'z';
  }
  static bool is_curve(char c) {
    return c == 'C' || c == 'c' || c == 'S' || c == 's' || c == 'Q' || c == 'q' || c == 'T' ||
           c == 't' || c == 'A' || c == 'a';
  }

  void skip_space() {
    while (pos_ < end_ && is_space(s_[pos_])) ++pos_;
  }
  /// The optional separator between the two numbers of a pair.
  void skip_comma_space() {
    skip_space();
    if (peek() == ',') {
      ++pos_;
      skip_space();
    }
  }
  bool at_end() const { return pos_ >= end_; }
  char peek() const { return at_end() ? '\0' : s_[pos_]; }

  std::string found() const { return found_at(pos_); }
  std::string found_at(std::size_t where) const { return text_.found_at(where, end_, "path data"); }
  [[noreturn]] void fail(const std::string& expected) const { fail_at(pos_, expected); }
  [[noreturn]] void fail_at(std::size_t where, const std::string& expected) const {
    text_.fail_at(where, expected);
  }

  Svg_text text_;
  std::string_view s_;
  std::size_t pos_;
  std::size_t end_;
};

/// Finds the `d` attribute of the first `path` element of an SVG document.
/// Returns the byte range of its value.
class Svg_document_scanner {
public:
  explicit Svg_document_scanner(std::string_view text) : text_(text) {}

  std::pair<std::size_t, std::size_t> find_path_data() {
    const std::string_view s = text_.text();
    for (;;) {
      pos_ = s.find('<', pos_);
      if (pos_ == std::string_view::npos) break;
      const std::size_t open = pos_;
      if (starts_with("<!--")) {
        skip_past(open + 4, "-->", open, "'-->' closing the comment");
      } else if (starts_with("<![CDATA[")) {
        skip_past(open + 9, "]]>", open, "']]>' closing the CDATA section");
      } else if (starts_with("<?")) {
        skip_past(open + 2, "?>", open, "'?>' closing the processing instruction");
      } else if (starts_with("<!")) {
        skip_declaration(open);
      } else if (starts_with("</")) {
        skip_past(open + 2, ">", open, "'>' closing the end tag");
      } else {
        ++pos_;
        const std::size_t name_begin = pos_;
        while (pos_ < s.size() && !is_space(s[pos_]) && s[pos_] != '>' && s[pos_] != '/') ++pos_;
        const std::string_view name = s.substr(name_begin, pos_ - name_begin);
        if (name.empty()) text_.fail_at(open, "an element name after '<'");
        const std::size_t colon = name.rfind(':');
        const bool is_path = (colon == std::string_view::npos ? name : name.substr(colon + 1)) == "path";
        std::pair<std::size_t, std::size_t> d{0, 0};
        bool has_d = false;
        scan_attributes([&](std::string_view attribute, std::size_t begin, std::size_t end) {
          if (is_path && !has_d && attribute == "d") {
            d = {begin, end};
            has_d = true;
          }
        });
        if (is_path) {
          if (!has_d) text_.fail_at(open, "a 'd' attribute in the <path> element");
          return d;
        }
      }
    }
    text_.fail_at(s.size(), "a <path> element with a 'd' attribute, found none");
  }

private:
  /// Reads the attributes of a start tag up to and including its '>'.
  template <class On_attribute>
  void scan_attributes(On_attribute on_attribute) {
    const std::string_view s = text_.text();
    for (;;) {
      const std::size_t before_space = pos_;
      skip_space();
      if (pos_ >= s.size()) text_.fail_at(pos_, "'>' closing the tag, reached the end of the file");
      if (s[pos_] == '>') {
        ++pos_;
        return;
      }
      if (s[pos_] == '/') {
        if (pos_ + 1 < s.size() && s[pos_ + 1] == '>') {
          pos_ += 2;
          return;
        }
        text_.fail_at(pos_, "'/>' or '>' closing the tag");
      }
      if (pos_ == before_space) text_.fail_at(pos_, "white space before an attribute");
      const std::size_t name_begin = pos_;
      while (pos_ < s.size() && !is_space(s[pos_]) && s[pos_] != '=' && s[pos_] != '>' &&
             s[pos_] != '/')
        ++pos_;
      const std::string_view name = s.substr(name_begin, pos_ - name_begin);
      skip_space();
      if (pos_ >= s.size() || s[pos_] != '=')
        text_.fail_at(pos_, "'=' after the attribute name '" + std::string(name) + "'");
      ++pos_;
      skip_space();
      if (pos_ >= s.size() || (s[pos_] != '"' && s[pos_] != '\''))
        text_.fail_at(pos_, "a quoted value of the attribute '" + std::string(name) + "'");
      const char quote = s[pos_];
      const std::size_t value_begin = ++pos_;
      const std::size_t value_end = s.find(quote, value_begin);
      if (value_end == std::string_view::npos)
        text_.fail_at(value_begin - 1, "a closing quote of the attribute '" + std::string(name) + "'");
      on_attribute(name, value_begin, value_end);
      pos_ = value_end + 1;
    }
  }

  /// `<!DOCTYPE ...>`, possibly with an internal subset in brackets.
  void skip_declaration(std::size_t open) {
    const std::string_view s = text_.text();
    const std::size_t close = s.find('>', open);
    const std::size_t bracket = s.find('[', open);
    if (bracket != std::string_view::npos && bracket < close) {
      skip_past(bracket + 1, "]", open, "']' closing the DOCTYPE's internal subset");
      skip_past(pos_, ">", open, "'>' closing the DOCTYPE");
    } else {
      skip_past(open + 2, ">", open, "'>' closing the declaration");
    }
  }

  void skip_past(std::size_t from, std::string_view closer, std::size_t open, const char* what) {
    const std::size_t at = text_.text().find(closer, from);
    if (at == std::string_view::npos) text_.fail_at(open, std::string(what) + " opened here");
    pos_ = at + closer.size();
  }

  bool starts_with(std::string_view prefix) const {
    return text_.text().substr(pos_, prefix.size()) == prefix;
  }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    const std::string_view s = text_.text();
    while (pos_ < s.size() && is_space(s[pos_])) ++pos_;
  }

  Svg_text text_;
  std::size_t pos_ = 0;
};

template <class Kernel>
CGAL::Polygon_2<Kernel> svg_ring_to_polygon(const Svg_ring& ring) {
  return polygon_from_rings<Kernel>({ring});
}

}  // namespace internal

/// Reads the outline from SVG path data (see the file comment for the
/// grammar); a leading byte order mark is skipped. Throws `Parse_error` on
/// malformed or non-polygonal data. The result is not validated: pass it to
/// `check_outline()`.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_svg_path_polygon(std::string_view path_data) {
  const std::size_t start = path_data.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  return internal::svg_ring_to_polygon<Kernel>(
      internal::Svg_path_parser(path_data, start, path_data.size()).parse_first_subpath());
}

/// Reads the outline from an SVG document: the path data of its first `path`
/// element. Throws `Parse_error` with positions in `document`.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_svg_polygon(std::string_view document) {
  const auto [begin, end] = internal::Svg_document_scanner(document).find_path_data();
  return internal::svg_ring_to_polygon<Kernel>(
      internal::Svg_path_parser(document, begin, end).parse_first_subpath());
}

/// Reads the outline from the file at `path`: an SVG document when its first
/// non-space character is '<' (`read_svg_polygon`), bare path data otherwise
/// (`read_svg_path_polygon`). Throws `Error` when the file cannot be read, and
/// `Parse_error` (positions in the file) otherwise.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_svg_path_polygon_file(const std::string& path) {
  const std::string text = internal::read_text_file(path);
  const std::size_t first = text.find_first_not_of(
      " \t\n\r\f", text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0);
  if (first != std::string::npos && text[first] == '<') return read_svg_polygon<Kernel>(text);
  return read_svg_path_polygon<Kernel>(text);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_SVG_PATH_POLYGON_H
