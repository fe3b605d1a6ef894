// Numbers and input text in messages: every library message that shows a
// double or echoes input goes through these, so that a small value does not
// read "0.000000" (std::to_string), a large one does not spell out hundreds of
// digits, and a 10,000-character token is not echoed whole.
#ifndef FUZZYMORPH_INTERNAL_FORMAT_NUMBER_H
#define FUZZYMORPH_INTERNAL_FORMAT_NUMBER_H

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>

namespace fuzzymorph {
namespace internal {

/// `value` in the shortest form that reads back as the same double
/// ("0.001", "2e+297", "1e-07"); with `significant_digits` > 0, rounded to
/// that many significant digits as printf's %g would ("0.333333333333").
/// Infinities and NaN read "inf", "-inf", "nan".
inline std::string format_number(double value, int significant_digits = 0) {
  char buffer[64];  // the longest %g form of a double at 17 digits is 24 characters
  const auto result = significant_digits > 0
                          ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general,
                                          significant_digits > 17 ? 17 : significant_digits)
                          : std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// "(x, y)" with `format_number(·, significant_digits)`.
inline std::string format_point(double x, double y, int significant_digits = 0) {
  return "(" + format_number(x, significant_digits) + ", " + format_number(y, significant_digits) + ")";
}

/// Input text to quote in a message: at most `max_characters` UTF-8
/// characters, the rest replaced by "..." (never cutting a character).
inline std::string abbreviate_input(std::string_view text, std::size_t max_characters = 40) {
  std::size_t characters = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if ((static_cast<unsigned char>(text[k]) & 0xC0) == 0x80) continue;  // a continuation byte
    if (characters == max_characters) return std::string(text.substr(0, k)) + "...";
    ++characters;
  }
  return std::string(text);
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERNAL_FORMAT_NUMBER_H
