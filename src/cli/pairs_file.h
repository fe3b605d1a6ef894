// Pairs files (tab-separated, a header line naming the columns pair_id,
// source_file, target_file and optionally hint, note, source_feature,
// target_feature, source_where and target_where; file names relative to the
// pairs file), read by batch and bench-quality.
#ifndef FUZZYMORPH_CLI_PAIRS_FILE_H
#define FUZZYMORPH_CLI_PAIRS_FILE_H

#include <cstddef>
#include <string>
#include <vector>

namespace fuzzymorph::cli {

struct Pairs_file_entry {
  std::size_t line = 0;
  std::string id, source, target, hint, note;
  std::string source_feature, target_feature;  ///< GeoJSON feature indices, empty when not given
  std::string source_where, target_where;      ///< GeoJSON features by property KEY=VALUE, empty when not given
};

/// The entries of `path` (blank lines and lines starting with # skipped, a
/// UTF-8 byte order mark allowed); a Command_error (exit 3) naming the line
/// when a required field is missing or a pair_id is not a plain file name
/// (no '/', '\\', control characters, "." or ".."), and naming the lines
/// when a pair_id is used twice: ids name output files.
std::vector<Pairs_file_entry> read_pairs_file(const std::string& path);

/// The file each pair of `pairs` (read from `pairs_path`) writes:
/// out_dir / (pair_id + extension). A Command_error (exit 2) naming the line
/// when one of them would replace an input (a source, a target or the pairs
/// file; links and hard links followed), so nothing is written.
std::vector<std::string> batch_output_paths(const std::vector<Pairs_file_entry>& pairs, const std::string& pairs_path,
                                            const std::string& out_dir, const std::string& extension);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_PAIRS_FILE_H
