// The SVG path data parser shared by read_svg_path_polygon and
// read_svg_path_curve: the full path grammar of SVG 1.1 / SVG 2 (M L H V C S
// Q T A Z, absolute and relative), parsed strictly from the first character
// to the last, into subpaths of Curve_segments; the scanner that finds the
// `d` attribute of the first `path` element of an SVG document and the
// `transform` attributes of that element and of the elements around it; and
// the parser of transform lists (SVG 1.1 section 7.6), applied to the path.
//
// Positions: every error is a `Parse_error` at the 1-based line and column
// (UTF-8 characters) of the offending character in the whole text, so a path
// inside a document is reported where it is in the document.
#ifndef FUZZYMORPH_IO_INTERNAL_SVG_PATH_PARSER_H
#define FUZZYMORPH_IO_INTERNAL_SVG_PATH_PARSER_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <algorithm>
#include <optional>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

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
    const auto [line, column] = utf8_line_and_column(text_, where);
    throw Parse_error("expected " + expected, line, column);
  }

private:
  std::string_view text_;
};

/// True when `text` (after an optional byte order mark and white space)
/// starts with '<': an SVG document rather than bare path data.
inline bool svg_text_is_document(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t\n\r\f", has_utf8_byte_order_mark(text) ? 3 : 0);
  return first != std::string_view::npos && text[first] == '<';
}

/// The SVG number at `pos` (sign, digits with an optional '.', optional
/// exponent), read as the nearest double; `pos` moves past it. Errors name
/// `what` and, at `end`, "the end of the `end_note`". A number beyond the
/// range of a double (std::from_chars' rule: overflow, and a non-zero number
/// that rounds to zero) is an error, as in the WKT and GeoJSON readers.
inline double parse_svg_number(const Svg_text& text, std::size_t& pos, std::size_t end, const std::string& what,
                               const char* end_note) {
  const std::string_view s = text.text();
  const auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  const std::size_t begin = pos;
  std::size_t p = pos;
  if (p < end && (s[p] == '+' || s[p] == '-')) ++p;
  std::size_t mantissa_digits = 0;
  while (p < end && is_digit(s[p])) ++p, ++mantissa_digits;
  if (p < end && s[p] == '.') {
    ++p;
    while (p < end && is_digit(s[p])) ++p, ++mantissa_digits;
  }
  if (mantissa_digits == 0) text.fail_at(begin, what + text.found_at(begin, end, end_note));
  if (p < end && (s[p] == 'e' || s[p] == 'E')) {
    std::size_t q = p + 1;
    if (q < end && (s[q] == '+' || s[q] == '-')) ++q;
    const std::size_t exponent_begin = q;
    while (q < end && is_digit(s[q])) ++q;
    if (q == exponent_begin) text.fail_at(q, "digits of the exponent" + text.found_at(q, end, end_note));
    p = q;
  }
  // from_chars does not take a leading '+'.
  const char* first = s.data() + (s[begin] == '+' ? begin + 1 : begin);
  const char* last = s.data() + p;
  double value = 0;
  const auto [stop, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range)
    text.fail_at(begin, "a number within the range of a double (" + abbreviate_input(s.substr(begin, p - begin)) +
                            " is not)");
  if (ec != std::errc() || stop != last) text.fail_at(begin, what + text.found_at(begin, end, end_note));
  pos = p;
  return value;
}

/// One segment as written.
struct Svg_segment {
  Curve_segment segment;
  /// Byte offset (in the whole text) of the command letter, or of the
  /// argument group for the second and later groups of a command.
  std::size_t offset = 0;
  /// The command that made it, as written ('C', 'c', ...); the implicit
  /// linetos after a moveto report 'L' (after M) or 'l' (after m).
  char command = 'L';
};

/// A subpath: its start point and its segments in order, degenerate ones
/// (zero-length lines, arcs whose end points are equal) included.
struct Svg_subpath {
  Plane_point start{0, 0};
  /// Byte offset of the moveto letter, or of the command that started the
  /// subpath after a closepath.
  std::size_t offset = 0;
  std::vector<Svg_segment> segments;
  bool closed = false;  ///< ended by Z or z

  /// The point the subpath has reached (its start when it has no segments).
  const Plane_point& last_point() const { return segments.empty() ? start : segments.back().segment.end(); }
};

using Svg_path = std::vector<Svg_subpath>;

/// What the parser does with curve commands.
enum class Svg_curves {
  accepted,
  /// A curve command (C S Q T A, either case) in the first subpath is a
  /// `Parse_error` at its letter (for readers that make polygons).
  rejected_in_first_subpath
};

/// The SVG arc from `from` to `to` (F.6.5 and F.6.6 of the SVG 1.1
/// implementation notes): radii taken absolute, a zero radius gives a line,
/// equal end points a degenerate arc (the segment is omitted in SVG), radii
/// too small for the end points scaled up until the ellipse passes through
/// both. `degrees` is the x-axis rotation; `sweep` true means a positive
/// angle sweep. May return non-finite parameters for extreme input (the
/// caller checks).
inline Curve_segment svg_arc_segment(const Plane_point& from, double rx, double ry, double degrees, bool large_arc,
                                     bool sweep, const Plane_point& to) {
  constexpr double pi = 3.14159265358979323846;
  rx = std::fabs(rx);
  ry = std::fabs(ry);
  const double rotation = std::fmod(degrees, 360.0) * (pi / 180.0);
  if (from == to) return Curve_segment::elliptical_arc(from, Elliptical_arc{from, rx, ry, rotation, 0, 0}, to);
  if (rx == 0 || ry == 0) return Curve_segment::line(from, to);
  const double c = std::cos(rotation), s = std::sin(rotation);
  // Half the chord, in the ellipse's frame (halved first: no overflow).
  const double hx = from[0] / 2 - to[0] / 2, hy = from[1] / 2 - to[1] / 2;
  const double x1 = c * hx + s * hy, y1 = -s * hx + c * hy;
  // The same in units of the radii; its length is sqrt(Lambda).
  double a = x1 / rx, b = y1 / ry;
  const double root_lambda = std::hypot(a, b);
  double k = 0;  // the centre is k (rx b, -ry a) from the chord's midpoint, in the ellipse's frame
  if (root_lambda >= 1) {
    // Radii too small (or just right): scaled up, the centre is the midpoint.
    rx *= root_lambda;
    ry *= root_lambda;
    a /= root_lambda;
    b /= root_lambda;
  } else {
    k = std::sqrt(std::max(0.0, 1 - root_lambda * root_lambda)) / root_lambda;
    if (large_arc == sweep) k = -k;
  }
  const double cx = k * rx * b, cy = -k * ry * a;
  Elliptical_arc arc;
  arc.center = {c * cx - s * cy + (from[0] / 2 + to[0] / 2), s * cx + c * cy + (from[1] / 2 + to[1] / 2)};
  arc.rx = rx;
  arc.ry = ry;
  arc.rotation = rotation;
  // The end points on the unit circle of the ellipse's frame.
  const double ux = a - k * b, uy = b + k * a;
  const double vx = -a - k * b, vy = -b + k * a;
  arc.start_angle = std::atan2(uy, ux);
  double sweep_angle = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  if (!sweep && sweep_angle > 0) sweep_angle -= 2 * pi;
  if (sweep && sweep_angle < 0) sweep_angle += 2 * pi;
  arc.sweep_angle = sweep_angle;
  return Curve_segment::elliptical_arc(from, arc, to);
}

class Svg_path_parser {
public:
  /// Parses the bytes [begin, end) of `text` as path data.
  Svg_path_parser(std::string_view text, std::size_t begin, std::size_t end)
      : text_(text), s_(text), pos_(begin), end_(end) {}

  /// The whole path data, checked from start to end. Never empty.
  Svg_path parse(Svg_curves curves = Svg_curves::accepted) {
    skip_space();
    if (at_end()) fail("path data starting with M or m, found empty input");
    if (peek() != 'M' && peek() != 'm') fail("path data starting with a moveto command (M or m)" + found());
    Svg_path path;
    Plane_point current{0, 0};
    bool after_close = false;  // the previous command was Z or z
    // The control point S or T reflects, when the previous segment was a
    // cubic (C, S) or a quadratic (Q, T).
    enum class Previous { other, cubic, quadratic } previous = Previous::other;
    Plane_point previous_control{0, 0};
    for (;;) {
      skip_space();
      if (at_end()) break;
      const std::size_t command_pos = pos_;
      const char command = peek();
      if (!is_command(command)) {
        if (std::isalpha(static_cast<unsigned char>(command)))
          fail("a path command (M, L, H, V, C, S, Q, T, A or Z)" + found());
        if (after_close) fail("a path command after Z (it takes no numbers)" + found());
        fail("a path command or a number" + found());
      }
      const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
      ++pos_;
      const bool relative = command >= 'a';
      if (upper == 'Z') {
        // A Z right after a Z closes an empty subpath at the same start.
        if (after_close) path.push_back(new_subpath(path.back().start, command_pos));
        path.back().closed = true;
        current = path.back().start;
        after_close = true;
        previous = Previous::other;
        continue;
      }
      // Any command but a moveto after Z starts a subpath at the closed one's start.
      if (upper != 'M' && after_close) path.push_back(new_subpath(current, command_pos));
      after_close = false;
      char group_command = command;  // M's further pairs are implicit linetos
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
        const std::size_t offset = first_group ? command_pos : group_pos;
        const char group_upper = static_cast<char>(std::toupper(static_cast<unsigned char>(group_command)));
        const Plane_point from = current;
        auto add = [&](const Curve_segment& segment) {
          // A curve that is a line (an arc of radius 0) or a point (every
          // control point the same, an arc to its start) is one in a polygon.
          if (curves == Svg_curves::rejected_in_first_subpath && path.size() == 1 &&
              segment.kind() != Segment_kind::line && !segment.is_degenerate())
            fail_at(offset, std::string("a polygonal command (M, L, H, V or Z), found the curve command '") +
                                group_command + "' (a polygon cannot hold it; read curved paths as curved outlines)");
          path.back().segments.push_back(Svg_segment{segment, offset, group_command});
        };
        switch (group_upper) {
          case 'M': {
            const Plane_point to = read_point(from, relative, group_pos, "");
            path.push_back(new_subpath(to, command_pos));
            current = to;
            previous = Previous::other;
            group_command = relative ? 'l' : 'L';
            break;
          }
          case 'L': {
            const Plane_point to = read_point(from, relative, group_pos, "");
            add(Curve_segment::line(from, to));
            current = to;
            previous = Previous::other;
            break;
          }
          case 'H':
          case 'V': {
            const bool horizontal = group_upper == 'H';
            const double n = parse_number(horizontal ? "a number (the x coordinate)" : "a number (the y coordinate)");
            Plane_point to = from;
            double& changed = to[horizontal ? 0 : 1];
            changed = relative ? changed + n : n;
            check_finite(to, group_pos);
            add(Curve_segment::line(from, to));
            current = to;
            previous = Previous::other;
            break;
          }
          case 'C':
          case 'S': {
            Plane_point control1 = from;
            if (group_upper == 'C') {
              control1 = read_point(from, relative, group_pos, " of the first control point");
              skip_comma_space();
            } else if (previous == Previous::cubic) {
              control1 = reflection(previous_control, from, group_pos);
            }
            const Plane_point control2 = read_point(from, relative, group_pos, " of the second control point");
            skip_comma_space();
            const Plane_point to = read_point(from, relative, group_pos, " of the end point");
            add(Curve_segment::cubic(from, control1, control2, to));
            current = to;
            previous = Previous::cubic;
            previous_control = control2;
            break;
          }
          case 'Q':
          case 'T': {
            Plane_point control = from;
            if (group_upper == 'Q') {
              control = read_point(from, relative, group_pos, " of the control point");
              skip_comma_space();
            } else if (previous == Previous::quadratic) {
              control = reflection(previous_control, from, group_pos);
            }
            const Plane_point to = read_point(from, relative, group_pos, " of the end point");
            add(Curve_segment::quadratic(from, control, to));
            current = to;
            previous = Previous::quadratic;
            previous_control = control;
            break;
          }
          default: {  // 'A'
            const double rx = parse_number("a number (the x radius)");
            skip_comma_space();
            const double ry = parse_number("a number (the y radius)");
            skip_comma_space();
            const double degrees = parse_number("a number (the x-axis rotation)");
            skip_comma_space();
            const bool large_arc = parse_flag("the large-arc flag (0 or 1)");
            skip_comma_space();
            const bool sweep = parse_flag("the sweep flag (0 or 1)");
            skip_comma_space();
            const Plane_point to = read_point(from, relative, group_pos, " of the end point");
            const Curve_segment segment = svg_arc_segment(from, rx, ry, degrees, large_arc, sweep, to);
            if (segment.kind() == Segment_kind::arc) {
              const Elliptical_arc& arc = segment.arc();
              if (!std::isfinite(arc.center[0]) || !std::isfinite(arc.center[1]) || !std::isfinite(arc.rx) ||
                  !std::isfinite(arc.ry) || !std::isfinite(arc.start_angle) || !std::isfinite(arc.sweep_angle))
                fail_at(group_pos, "an arc whose centre and radii are within the range of a double");
            }
            add(segment);
            current = to;
            previous = Previous::other;
            break;
          }
        }
      }
    }
    return path;
  }

private:
  static Svg_subpath new_subpath(const Plane_point& start, std::size_t offset) {
    Svg_subpath subpath;
    subpath.start = start;
    subpath.offset = offset;
    return subpath;
  }

  /// A coordinate pair, absolute or relative to `from`; `of` names the point
  /// in messages (" of the end point"). `group_pos` is where a relative step
  /// that leaves the double range is reported.
  Plane_point read_point(const Plane_point& from, bool relative, std::size_t group_pos, const char* of) {
    const double x = parse_number(std::string("a number (the x coordinate") + of + ")");
    skip_comma_space();
    const double y = parse_number(std::string("a number (the y coordinate") + of + ")");
    const Plane_point point = relative ? Plane_point{from[0] + x, from[1] + y} : Plane_point{x, y};
    check_finite(point, group_pos);
    return point;
  }

  void check_finite(const Plane_point& point, std::size_t group_pos) const {
    if (!std::isfinite(point[0]) || !std::isfinite(point[1]))
      fail_at(group_pos,
              "coordinates within the range of a double (the relative step starting here leaves it)");
  }

  /// `control` reflected about `about` (S and T).
  Plane_point reflection(const Plane_point& control, const Plane_point& about, std::size_t group_pos) const {
    const Plane_point point{about[0] + (about[0] - control[0]), about[1] + (about[1] - control[1])};
    if (!std::isfinite(point[0]) || !std::isfinite(point[1]))
      fail_at(group_pos, "a reflected control point within the range of a double (the one of this segment is not)");
    return point;
  }

  /// An arc flag: exactly one character, '0' or '1'.
  bool parse_flag(const char* what) {
    const char c = peek();
    if (at_end() || (c != '0' && c != '1')) fail(what + found());
    ++pos_;
    return c == '1';
  }

  double parse_number(const std::string& what) { return parse_svg_number(text_, pos_, end_, what, "path data"); }

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_number_start(char c) { return is_digit(c) || c == '-' || c == '+' || c == '.'; }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
  static bool is_curve(char c) {
    return c == 'C' || c == 'c' || c == 'S' || c == 's' || c == 'Q' || c == 'q' || c == 'T' || c == 't' ||
           c == 'A' || c == 'a';
  }
  static bool is_command(char c) {
    return is_curve(c) || c == 'M' || c == 'm' || c == 'L' || c == 'l' || c == 'H' || c == 'h' || c == 'V' ||
           c == 'v' || c == 'Z' || c == 'z';
  }

  void skip_space() {
    while (pos_ < end_ && is_space(s_[pos_])) ++pos_;
  }
  /// The optional separator between two arguments.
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
  [[noreturn]] void fail_at(std::size_t where, const std::string& expected) const { text_.fail_at(where, expected); }

  Svg_text text_;
  std::string_view s_;
  std::size_t pos_;
  std::size_t end_;
};

/// Parses bare path data (a leading byte order mark skipped).
inline Svg_path parse_svg_path_data(std::string_view path_data, Svg_curves curves = Svg_curves::accepted) {
  check_utf8_encoding(path_data);
  const std::size_t start = has_utf8_byte_order_mark(path_data) ? 3 : 0;
  return Svg_path_parser(path_data, start, path_data.size()).parse(curves);
}

/// Byte range [begin, end) of an attribute's value in the document.
using Svg_attribute_range = std::pair<std::size_t, std::size_t>;

/// Where the first path element's data is, and the `transform` attributes
/// that apply to it: those of its enclosing elements, outermost first, then
/// its own.
struct Svg_path_location {
  Svg_attribute_range d{0, 0};
  std::vector<Svg_attribute_range> transforms;
  /// The `fill-rule` values declared on the path and the elements around it
  /// (by attribute or in `style`, the latter winning on one element),
  /// outermost first: the value text, trimmed.
  std::vector<Svg_attribute_range> fill_rules;
};

/// The value of the declaration `property` in the CSS declarations
/// [begin, end) of `s` (a `style` attribute), trimmed; the last one counts,
/// as in CSS. None when it is not there.
inline std::optional<Svg_attribute_range> find_css_declaration(std::string_view s, std::size_t begin, std::size_t end,
                                                               std::string_view property) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; };
  std::optional<Svg_attribute_range> found;
  std::size_t pos = begin;
  while (pos < end) {
    std::size_t stop = s.find(';', pos);
    if (stop == std::string_view::npos || stop > end) stop = end;
    const std::size_t colon = s.find(':', pos);
    if (colon != std::string_view::npos && colon < stop) {
      std::size_t name_begin = pos, name_end = colon;
      while (name_begin < name_end && is_space(s[name_begin])) ++name_begin;
      while (name_end > name_begin && is_space(s[name_end - 1])) --name_end;
      if (s.substr(name_begin, name_end - name_begin) == property) {
        std::size_t value_begin = colon + 1, value_end = stop;
        while (value_begin < value_end && is_space(s[value_begin])) ++value_begin;
        while (value_end > value_begin && is_space(s[value_end - 1])) --value_end;
        found = Svg_attribute_range{value_begin, value_end};
      }
    }
    pos = stop + 1;
  }
  return found;
}

/// Finds the `d` attribute of the first `path` element of an SVG document.
class Svg_document_scanner {
public:
  explicit Svg_document_scanner(std::string_view text) : text_(text) {}

  Svg_path_location find_path_data() {
    const std::string_view s = text_.text();
    // The elements open around the current position, with their transforms.
    struct Open_element {
      std::string_view name;
      bool has_transform;
      Svg_attribute_range transform;
      std::optional<Svg_attribute_range> fill_rule;
    };
    std::vector<Open_element> open_elements;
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
        std::size_t name_end = open + 2;
        while (name_end < s.size() && !is_space(s[name_end]) && s[name_end] != '>') ++name_end;
        const std::string_view name = s.substr(open + 2, name_end - open - 2);
        skip_past(open + 2, ">", open, "'>' closing the end tag");
        // Closes the innermost element of that name (and any left open inside it).
        for (std::size_t k = open_elements.size(); k-- > 0;) {
          if (open_elements[k].name == name) {
            open_elements.resize(k);
            break;
          }
        }
      } else {
        ++pos_;
        const std::size_t name_begin = pos_;
        while (pos_ < s.size() && !is_space(s[pos_]) && s[pos_] != '>' && s[pos_] != '/') ++pos_;
        const std::string_view name = s.substr(name_begin, pos_ - name_begin);
        if (name.empty()) text_.fail_at(open, "an element name after '<'");
        const std::size_t colon = name.rfind(':');
        const bool is_path = (colon == std::string_view::npos ? name : name.substr(colon + 1)) == "path";
        Svg_attribute_range d{0, 0}, transform{0, 0};
        bool has_d = false, has_transform = false;
        std::optional<Svg_attribute_range> fill_rule_attribute, fill_rule_style;
        const bool closed = scan_attributes([&](std::string_view attribute, std::size_t begin, std::size_t end) {
          if (is_path && !has_d && attribute == "d") {
            d = {begin, end};
            has_d = true;
          }
          if (!fill_rule_attribute && attribute == "fill-rule") {
            std::size_t value_begin = begin, value_end = end;
            while (value_begin < value_end && is_space(s[value_begin])) ++value_begin;
            while (value_end > value_begin && is_space(s[value_end - 1])) --value_end;
            fill_rule_attribute = Svg_attribute_range{value_begin, value_end};
          }
          if (!fill_rule_style && attribute == "style")
            fill_rule_style = find_css_declaration(s, begin, end, "fill-rule");
          if (!has_transform && attribute == "transform") {
            transform = {begin, end};
            has_transform = true;
          }
        });
        if (is_path) {
          if (!has_d) text_.fail_at(open, "a 'd' attribute in the <path> element");
          Svg_path_location location;
          location.d = d;
          for (const Open_element& element : open_elements)
            if (element.has_transform) location.transforms.push_back(element.transform);
          if (has_transform) location.transforms.push_back(transform);
          for (const Open_element& element : open_elements)
            if (element.fill_rule) location.fill_rules.push_back(*element.fill_rule);
          if (fill_rule_style || fill_rule_attribute)
            location.fill_rules.push_back(fill_rule_style ? *fill_rule_style : *fill_rule_attribute);
          return location;
        }
        if (!closed)
          open_elements.push_back(
              {name, has_transform, transform, fill_rule_style ? fill_rule_style : fill_rule_attribute});
      }
    }
    text_.fail_at(s.size(), "a <path> element with a 'd' attribute, found none");
  }

private:
  /// Reads the attributes of a start tag up to and including its '>'; true
  /// when the tag closes itself ('/>').
  template <class On_attribute>
  bool scan_attributes(On_attribute on_attribute) {
    const std::string_view s = text_.text();
    for (;;) {
      const std::size_t before_space = pos_;
      skip_space();
      if (pos_ >= s.size()) text_.fail_at(pos_, "'>' closing the tag, reached the end of the file");
      if (s[pos_] == '>') {
        ++pos_;
        return false;
      }
      if (s[pos_] == '/') {
        if (pos_ + 1 < s.size() && s[pos_ + 1] == '>') {
          pos_ += 2;
          return true;
        }
        text_.fail_at(pos_, "'/>' or '>' closing the tag");
      }
      if (pos_ == before_space) text_.fail_at(pos_, "white space before an attribute");
      const std::size_t name_begin = pos_;
      while (pos_ < s.size() && !is_space(s[pos_]) && s[pos_] != '=' && s[pos_] != '>' && s[pos_] != '/') ++pos_;
      const std::string_view name = s.substr(name_begin, pos_ - name_begin);
      skip_space();
      if (pos_ >= s.size() || s[pos_] != '=')
        text_.fail_at(pos_, "'=' after the attribute name '" + abbreviate_input(name) + "'");
      ++pos_;
      skip_space();
      if (pos_ >= s.size() || (s[pos_] != '"' && s[pos_] != '\''))
        text_.fail_at(pos_, "a quoted value of the attribute '" + abbreviate_input(name) + "'");
      const char quote = s[pos_];
      const std::size_t value_begin = ++pos_;
      const std::size_t value_end = s.find(quote, value_begin);
      if (value_end == std::string_view::npos)
        text_.fail_at(value_begin - 1, "a closing quote of the attribute '" + abbreviate_input(name) + "'");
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

  bool starts_with(std::string_view prefix) const { return text_.text().substr(pos_, prefix.size()) == prefix; }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    const std::string_view s = text_.text();
    while (pos_ < s.size() && is_space(s[pos_])) ++pos_;
  }

  Svg_text text_;
  std::size_t pos_ = 0;
};

/// An affine map of the plane as SVG writes it, matrix(a b c d e f):
/// (x, y) -> (a x + c y + e, b x + d y + f).
struct Svg_affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Plane_point operator()(const Plane_point& p) const { return {a * p[0] + c * p[1] + e, b * p[0] + d * p[1] + f}; }
  /// This map after `then`: p -> (*this)(then(p)), as a transform list composes.
  Svg_affine operator*(const Svg_affine& then) const {
    return {a * then.a + c * then.b, b * then.a + d * then.b, a * then.c + c * then.d,
            b * then.c + d * then.d, a * then.e + c * then.f + e, b * then.e + d * then.f + f};
  }
  bool is_identity() const { return a == 1 && b == 0 && c == 0 && d == 1 && e == 0 && f == 0; }
};

/// cos and sin of an angle in degrees, exact at multiples of 90 degrees (a
/// rotate(90) then moves integer coordinates to integers).
inline std::pair<double, double> svg_cos_sin_degrees(double degrees) {
  const double turn = std::fmod(degrees, 360.0);
  if (turn == 0) return {1, 0};
  if (turn == 90 || turn == -270) return {0, 1};
  if (turn == 180 || turn == -180) return {-1, 0};
  if (turn == 270 || turn == -90) return {0, -1};
  constexpr double pi = 3.14159265358979323846;
  return {std::cos(turn * (pi / 180)), std::sin(turn * (pi / 180))};
}

/// Parses the transform list of the attribute value [begin, end) of `text`
/// (SVG 1.1 section 7.6: matrix, translate, scale, rotate with an optional
/// centre, skewX, skewY, separated by white space or a comma) into one map.
inline Svg_affine parse_svg_transform_list(const Svg_text& text, std::size_t begin, std::size_t end) {
  const std::string_view s = text.text();
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t pos = begin;
  const auto skip_space = [&] {
    while (pos < end && is_space(s[pos])) ++pos;
  };
  const auto found = [&](std::size_t where) { return text.found_at(where, end, "transform attribute"); };
  Svg_affine total;
  bool first = true;
  for (;;) {
    skip_space();
    if (!first && pos < end && s[pos] == ',') {
      ++pos;
      skip_space();
      if (pos >= end) text.fail_at(pos, "a transform after ','" + found(pos));
    }
    if (pos >= end) break;
    first = false;
    const std::size_t name_begin = pos;
    while (pos < end && std::isalpha(static_cast<unsigned char>(s[pos]))) ++pos;
    const std::string_view name = s.substr(name_begin, pos - name_begin);
    std::size_t min_count = 1, max_count = 1;
    if (name == "matrix") min_count = max_count = 6;
    else if (name == "translate" || name == "scale") max_count = 2;
    else if (name == "rotate") max_count = 3;
    else if (name != "skewX" && name != "skewY")
      text.fail_at(name_begin, "a transform (matrix, translate, scale, rotate, skewX or skewY)" + found(name_begin));
    skip_space();
    if (pos >= end || s[pos] != '(') text.fail_at(pos, "'(' after " + std::string(name) + found(pos));
    ++pos;
    std::vector<double> values;
    for (;;) {
      skip_space();
      if (pos < end && s[pos] == ')' && !values.empty()) break;
      if (!values.empty() && pos < end && s[pos] == ',') {
        ++pos;
        skip_space();
      }
      if (values.size() == max_count)
        text.fail_at(pos, "')' closing " + std::string(name) + " (it takes " +
                              (min_count == max_count ? std::to_string(max_count)
                                                      : "at most " + std::to_string(max_count)) +
                              " numbers)" + found(pos));
      values.push_back(parse_svg_number(text, pos, end, "a number (an argument of " + std::string(name) + ")",
                                        "transform attribute"));
    }
    const std::size_t close = pos++;
    if (values.size() < min_count || (name == "rotate" && values.size() == 2))
      text.fail_at(close, std::string(name) + " with " +
                              (name == "matrix" ? "6 numbers" : name == "rotate" ? "1 or 3 numbers" : "1 or 2 numbers") +
                              ", found " + std::to_string(values.size()));
    Svg_affine step;
    if (name == "matrix") {
      step = {values[0], values[1], values[2], values[3], values[4], values[5]};
    } else if (name == "translate") {
      step.e = values[0];
      step.f = values.size() > 1 ? values[1] : 0;
    } else if (name == "scale") {
      step.a = values[0];
      step.d = values.size() > 1 ? values[1] : values[0];
    } else if (name == "rotate") {
      const auto [cosine, sine] = svg_cos_sin_degrees(values[0]);
      const Svg_affine rotation{cosine, sine, -sine, cosine, 0, 0};
      if (values.size() == 3) {
        // About (cx, cy): translate(cx, cy) rotate(angle) translate(-cx, -cy).
        step = Svg_affine{1, 0, 0, 1, values[1], values[2]} * rotation * Svg_affine{1, 0, 0, 1, -values[1], -values[2]};
      } else {
        step = rotation;
      }
    } else {
      const auto [cosine, sine] = svg_cos_sin_degrees(values[0]);
      (name == "skewX" ? step.c : step.b) = sine / cosine;
    }
    total = total * step;
  }
  return total;
}

/// `segment` mapped by `m`. Lines and Beziers map their control points (exact
/// for an affine map). An arc's ellipse maps to an ellipse: with the linear
/// part L of `m`, the arc's points are m(centre) + L R(rotation) diag(rx, ry)
/// (cos t, sin t), and the singular value decomposition R(phi) diag(s1, s2)
/// R(theta) of that 2x2 matrix gives the new rotation phi, radii s1 and |s2|,
/// and angles t + theta (s2 < 0, a reflection: -(t + theta), the sweep
/// reversed).
inline Curve_segment transform_segment(const Curve_segment& segment, const Svg_affine& m) {
  switch (segment.kind()) {
    case Segment_kind::line: return Curve_segment::line(m(segment.start()), m(segment.end()));
    case Segment_kind::quadratic:
      return Curve_segment::quadratic(m(segment.start()), m(segment.control_point(1)), m(segment.end()));
    case Segment_kind::cubic:
      return Curve_segment::cubic(m(segment.start()), m(segment.control_point(1)), m(segment.control_point(2)),
                                  m(segment.end()));
    case Segment_kind::arc: break;
  }
  const Elliptical_arc& arc = segment.arc();
  const double cr = std::cos(arc.rotation), sr = std::sin(arc.rotation);
  // A = L R(rotation) diag(rx, ry), columns (p, r) and (q, t).
  const double p = (m.a * cr + m.c * sr) * arc.rx, q = (-m.a * sr + m.c * cr) * arc.ry;
  const double r = (m.b * cr + m.d * sr) * arc.rx, t = (-m.b * sr + m.d * cr) * arc.ry;
  const double e = (p + t) / 2, f = (p - t) / 2, g = (r + q) / 2, h = (r - q) / 2;
  const double rotation_part = std::hypot(e, h), reflection_part = std::hypot(f, g);
  const double alpha = std::atan2(g, f), beta = std::atan2(h, e);
  const double theta = (beta - alpha) / 2;
  Elliptical_arc mapped;
  mapped.center = m(arc.center);
  mapped.rotation = (beta + alpha) / 2;
  mapped.rx = rotation_part + reflection_part;
  const double s2 = rotation_part - reflection_part;
  mapped.ry = std::fabs(s2);
  mapped.start_angle = s2 < 0 ? -(arc.start_angle + theta) : arc.start_angle + theta;
  mapped.sweep_angle = s2 < 0 ? -arc.sweep_angle : arc.sweep_angle;
  return Curve_segment::elliptical_arc(m(segment.start()), mapped, m(segment.end()));
}

/// The first path of an SVG document, and where its fill rules are.
struct Svg_document_path {
  Svg_path path;
  Svg_path_location location;
};

/// Parses the path data of the first `path` element of an SVG document
/// (positions in the document), mapped by the `transform` attributes of the
/// element and of the elements around it.
inline Svg_path parse_svg_document_path(std::string_view document, Svg_curves curves = Svg_curves::accepted);

/// As `parse_svg_document_path`, with the path's location in the document.
inline Svg_document_path parse_svg_document(std::string_view document, Svg_curves curves = Svg_curves::accepted) {
  check_utf8_encoding(document);
  const Svg_path_location location = Svg_document_scanner(document).find_path_data();
  Svg_path path = Svg_path_parser(document, location.d.first, location.d.second).parse(curves);
  const Svg_text text(document);
  Svg_affine transform;
  for (const auto& [begin, end] : location.transforms) transform = transform * parse_svg_transform_list(text, begin, end);
  if (transform.is_identity()) return {std::move(path), location};
  const auto finite = [](const Plane_point& point) { return std::isfinite(point[0]) && std::isfinite(point[1]); };
  for (Svg_subpath& subpath : path) {
    subpath.start = transform(subpath.start);
    bool ok = finite(subpath.start);
    for (Svg_segment& s : subpath.segments) {
      s.segment = transform_segment(s.segment, transform);
      for (int k = 0; k <= std::max(1, s.segment.degree()); ++k) ok = ok && finite(s.segment.control_point(k));
      if (s.segment.kind() == Segment_kind::arc) {
        const Elliptical_arc& arc = s.segment.arc();
        ok = ok && finite(arc.center) && std::isfinite(arc.rx) && std::isfinite(arc.ry) &&
             std::isfinite(arc.rotation) && std::isfinite(arc.start_angle) && std::isfinite(arc.sweep_angle);
      }
      if (!ok) break;
    }
    if (!ok)
      text.fail_at(location.transforms.front().first,
                   "a transform that keeps the path within the range of a double (this one maps it beyond)");
  }
  return {std::move(path), location};
}

inline Svg_path parse_svg_document_path(std::string_view document, Svg_curves curves) {
  return parse_svg_document(document, curves).path;
}

/// Parses a file's text: an SVG document when it starts with '<', bare path data otherwise.
inline Svg_path parse_svg_text(std::string_view text, Svg_curves curves = Svg_curves::accepted) {
  return svg_text_is_document(text) ? parse_svg_document_path(text, curves) : parse_svg_path_data(text, curves);
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_INTERNAL_SVG_PATH_PARSER_H
