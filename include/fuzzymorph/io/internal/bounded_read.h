// Reading whole inputs with a size cap, so that an endless input (/dev/zero,
// a stream that never ends) or a huge file is refused instead of filling the
// memory. Every reader's *_file function reads through read_text_file.
#ifndef FUZZYMORPH_IO_INTERNAL_BOUNDED_READ_H
#define FUZZYMORPH_IO_INTERNAL_BOUNDED_READ_H

#include <fuzzymorph/exceptions.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>
#include <string>

namespace fuzzymorph {

/// The default cap on one input: 256 MiB, six times a million-vertex
/// outline in WKT.
inline constexpr std::size_t default_max_input_bytes = std::size_t{256} << 20;

namespace internal {

/// "256 MiB", "1.5 GiB", "300 bytes".
inline std::string byte_count_text(std::size_t bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 4) value /= 1024.0, ++unit;
  char text[48];
  if (unit == 0) std::snprintf(text, sizeof text, "%zu bytes", bytes);
  else std::snprintf(text, sizeof text, "%.4g %s", value, units[unit]);
  return text;
}

/// All of `in`, at most `max_bytes`; throws `Input_too_large_error` naming
/// `name` and the cap when there is more, `Error` when the stream fails.
inline std::string read_stream_bounded(std::istream& in, std::size_t max_bytes, const std::string& name) {
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    if (got > max_bytes - text.size())
      throw Input_too_large_error("'" + name + "' has more than " + byte_count_text(max_bytes) +
                                  ", the input size limit");
    text.append(buffer, got);
  }
  if (in.bad()) throw Error("cannot read '" + name + "'");
  return text;
}

/// The whole file at `path`, at most `max_bytes`: a regular file larger than
/// that is refused by its size before a byte is read, anything else (a
/// device, a pipe) once the cap is reached (`Input_too_large_error`). Throws
/// `Error` when the file cannot be read.
inline std::string read_text_file(const std::string& path, std::size_t max_bytes = default_max_input_bytes) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw Error("'" + path + "' is a directory");
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > max_bytes)
      throw Input_too_large_error("'" + path + "' has " + byte_count_text(static_cast<std::size_t>(size)) +
                                  ", more than " + byte_count_text(max_bytes) + ", the input size limit");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "' for reading");
  return read_stream_bounded(in, max_bytes, path);
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_INTERNAL_BOUNDED_READ_H
