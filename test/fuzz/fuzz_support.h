// What the fuzz targets share: the kernel, and the line between an expected
// outcome and a finding.
//
// Expected: the library's typed exceptions (fuzzymorph::Error and its
// subclasses), which are how it reports bad input. A finding: any other
// exception, a broken invariant (FUZZ_CHECK), a crash or a sanitizer report.
// Other exceptions and broken invariants abort, so libFuzzer records the
// input as a crash; the message goes to stderr first so the report says what
// went wrong (the harness may print, the library never does).
#ifndef FUZZYMORPH_TEST_FUZZ_FUZZ_SUPPORT_H
#define FUZZYMORPH_TEST_FUZZ_FUZZ_SUPPORT_H

#include <fuzzymorph/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/assertions_behaviour.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string_view>
#include <typeinfo>

namespace fuzzymorph::fuzz {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

/// A CGAL precondition or assertion that fails inside the library is a
/// finding: abort where it fails, so the report has the stack, instead of
/// throwing CGAL's exception out of the frames that explain it.
inline const CGAL::Failure_behaviour previous_cgal_behaviour = CGAL::set_error_behaviour(CGAL::ABORT);

[[noreturn]] inline void finding(const char* what, const char* detail, const char* file, int line) {
  std::fprintf(stderr, "fuzz finding at %s:%d: %s%s%s\n", file, line, what, detail[0] ? ": " : "", detail);
  std::abort();
}

/// An invariant of the library's results; aborts (a finding) when broken.
#define FUZZ_CHECK(condition) \
  ((condition) ? void(0) : ::fuzzymorph::fuzz::finding("check failed", #condition, __FILE__, __LINE__))

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A Parse_error's position must lie in the text: line 1 up to one past the
/// last newline, column 1 up to one past the last character of a line.
inline void check_position(const Parse_error& e, std::string_view text) {
  std::size_t lines = 1;
  for (const char c : text) lines += c == '\n';
  FUZZ_CHECK(e.line() >= 1 && e.line() <= lines);
  FUZZ_CHECK(e.column() >= 1 && e.column() <= text.size() + 1);
  FUZZ_CHECK(!e.reason().empty());
}

/// Runs `step`; the library's own errors are expected (a Parse_error's
/// position is checked against `text`), anything else is a finding.
template <class Step>
void expecting_errors(std::string_view text, Step&& step) {
  try {
    step();
  } catch (const Parse_error& e) {
    check_position(e, text);
  } catch (const Error&) {
    // Invalid_outline_error, Invalid_argument_error: the library's answer.
  } catch (const std::exception& e) {
    finding(typeid(e).name(), e.what(), __FILE__, __LINE__);
  } catch (...) {
    finding("an exception not derived from std::exception", "", __FILE__, __LINE__);
  }
}

/// Reads the binary layouts of the morph targets: bytes and little-endian
/// int16 coordinates, each read failing at the end of the input.
class Byte_reader {
public:
  Byte_reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool byte(std::uint8_t& out) {
    if (pos_ >= size_) return false;
    out = data_[pos_++];
    return true;
  }

  bool int16(double& out) {
    std::uint8_t low = 0, high = 0;
    if (!byte(low) || !byte(high)) return false;
    out = static_cast<std::int16_t>(static_cast<std::uint16_t>(low | (high << 8)));
    return true;
  }

  /// A count byte (3 + b % `counts` vertices), then the vertices as int16
  /// x y pairs.
  std::optional<CGAL::Polygon_2<Epick>> ring(int counts) {
    std::uint8_t count = 0;
    if (!byte(count)) return std::nullopt;
    CGAL::Polygon_2<Epick> polygon;
    for (int k = 0; k < 3 + count % counts; ++k) {
      double x = 0, y = 0;
      if (!int16(x) || !int16(y)) return std::nullopt;
      polygon.push_back(Epick::Point_2(x, y));
    }
    return polygon;
  }

private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace fuzzymorph::fuzz

#endif  // FUZZYMORPH_TEST_FUZZ_FUZZ_SUPPORT_H
