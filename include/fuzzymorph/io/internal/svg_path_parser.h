// The SVG path data parser shared by read_svg_path_polygon and
// read_svg_path_curve: the full path grammar of SVG 1.1 / SVG 2 (M L H V C S
// Q T A Z, absolute and relative), parsed strictly from the first character
// to the last, into subpaths of Curve_segments; and the scanner that finds
// the `d` attribute of the first `path` element of an SVG document.
//
// Positions: every error is a `Parse_error` at the 1-based line and column
// (UTF-8 characters) of the offending character in the whole text, so a path
// inside a document is reported where it is in the document.
#ifndef FUZZYMORPH_IO_INTERNAL_SVG_PATH_PARSER_H
#define FUZZYMORPH_IO_INTERNAL_SVG_PATH_PARSER_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <algorithm>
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
  const std::size_t first = text.find_first_not_of(" \t\n\r\f", text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0);
  return first != std::string_view::npos && text[first] == '<';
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
      if (curves == Svg_curves::rejected_in_first_subpath && is_curve(command) && path.size() == 1 && !after_close)
        fail("a polygonal command (M, L, H, V or Z); curves (C, S, Q, T, A) are read by read_svg_path_curve" +
             found());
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
      fail_at(begin, "a number within the range of a double (" + std::string(s_.substr(begin, p - begin)) +
                         " is not)");
    if (ec != std::errc() || stop != last) fail_at(begin, what + found_at(begin));
    pos_ = p;
    return value;
  }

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
  const std::size_t start = path_data.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  return Svg_path_parser(path_data, start, path_data.size()).parse(curves);
}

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
      while (pos_ < s.size() && !is_space(s[pos_]) && s[pos_] != '=' && s[pos_] != '>' && s[pos_] != '/') ++pos_;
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

  bool starts_with(std::string_view prefix) const { return text_.text().substr(pos_, prefix.size()) == prefix; }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    const std::string_view s = text_.text();
    while (pos_ < s.size() && is_space(s[pos_])) ++pos_;
  }

  Svg_text text_;
  std::size_t pos_ = 0;
};

/// Parses the path data of the first `path` element of an SVG document
/// (positions in the document).
inline Svg_path parse_svg_document_path(std::string_view document, Svg_curves curves = Svg_curves::accepted) {
  const auto [begin, end] = Svg_document_scanner(document).find_path_data();
  return Svg_path_parser(document, begin, end).parse(curves);
}

/// Parses a file's text: an SVG document when it starts with '<', bare path data otherwise.
inline Svg_path parse_svg_text(std::string_view text, Svg_curves curves = Svg_curves::accepted) {
  return svg_text_is_document(text) ? parse_svg_document_path(text, curves) : parse_svg_path_data(text, curves);
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_INTERNAL_SVG_PATH_PARSER_H
