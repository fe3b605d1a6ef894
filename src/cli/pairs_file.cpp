#include "pairs_file.h"

#include "commands.h"
#include "exit_codes.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/internal/bounded_read.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fuzzymorph::cli {
namespace {

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, '\t')) fields.push_back(field);
  if (!line.empty() && line.back() == '\t') fields.push_back("");
  return fields;
}

/// Why `id` cannot name an output file, or empty when it can: ids become
/// file names inside the output folder, so nothing that could leave it.
std::string pair_id_problem(const std::string& id) {
  if (id == "." || id == "..") return "is not a file name";
  if (id.size() > 200) return "is longer than 200 bytes";
  for (const char c : id) {
    if (c == '/' || c == '\\') return "contains '" + std::string(1, c) + "' (a pair_id must be a plain file name)";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "contains a control character";
  }
  return {};
}


/// Where `path` leads (links resolved as far as the path exists), to compare
/// two paths that may name one file.
std::filesystem::path resolved(const std::string& path) {
  std::error_code error;
  std::filesystem::path result = std::filesystem::weakly_canonical(path, error);
  return error ? std::filesystem::absolute(path).lexically_normal() : result;
}

/// Refuses a pairs file where an output would replace an input (a source,
/// a target or the pairs file itself), before anything is written.
void check_outputs_are_not_inputs(const std::vector<Pairs_file_entry>& pairs, const std::vector<std::string>& outputs,
                                  const std::string& pairs_path) {
  struct Input {
    std::filesystem::path path;
    std::string what;
  };
  std::vector<Input> inputs{{resolved(pairs_path), "the pairs file"}};
  for (const Pairs_file_entry& pair : pairs) {
    inputs.push_back({resolved(pair.source), "the source_file of line " + std::to_string(pair.line)});
    inputs.push_back({resolved(pair.target), "the target_file of line " + std::to_string(pair.line)});
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Pairs_file_entry& pair = pairs[k];
    const std::filesystem::path output = resolved(outputs[k]);
    for (const Input& input : inputs) {
      std::error_code error;
      // Equal paths, or two names of one file (a hard link).
      if (output == input.path || std::filesystem::equivalent(output, input.path, error))
        throw Command_error(pairs_path + ": line " + std::to_string(pair.line) + ": pair '" + pair.id +
                                "' would write " + outputs[k] + ", which is " + input.what +
                                "; choose another --out or pair_id (nothing was written)",
                            exit_usage_error);
    }
  }
}

}  // namespace

std::vector<Pairs_file_entry> read_pairs_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Command_error(path + ": cannot open for reading", exit_input_error);
  // The whole file, bounded, in UTF-8 (the readers' rules: a UTF-16 or
  // UTF-32 file is named as such).
  std::istringstream in = [&] {
    try {
      std::string text = internal::read_stream_bounded(file, default_max_input_bytes, path);
      internal::check_utf8_encoding(text);
      return std::istringstream(std::move(text));
    } catch (const Parse_error& e) {
      throw Command_error(path + ": " + e.reason(), exit_input_error);
    } catch (const Error& e) {
      throw Command_error(path + ": " + e.what(), exit_input_error);
    }
  }();
  std::string line;
  if (!std::getline(in, line)) throw Command_error(path + ": empty file, expected a header line", exit_input_error);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark is no column name
  const std::vector<std::string> header = split_tabs(line);
  const auto column = [&](const std::string& name) -> long {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<long>(it - header.begin());
  };
  const long id = column("pair_id"), source = column("source_file"), target = column("target_file");
  const long hint = column("hint"), note = column("note");
  const long source_feature = column("source_feature"), target_feature = column("target_feature");
  const long source_where = column("source_where"), target_where = column("target_where");
  if (id < 0 || source < 0 || target < 0)
    throw Command_error(path + ": line 1: expected the columns pair_id, source_file and target_file", exit_input_error);
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<Pairs_file_entry> pairs;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split_tabs(line);
    const auto field = [&](long k) { return k >= 0 && static_cast<std::size_t>(k) < fields.size() ? fields[k] : std::string(); };
    if (field(id).empty() || field(source).empty() || field(target).empty())
      throw Command_error(path + ": line " + std::to_string(number) + ": missing pair_id, source_file or target_file",
                          exit_input_error);
    const std::string problem = pair_id_problem(field(id));
    if (!problem.empty())
      throw Command_error(path + ": line " + std::to_string(number) + ": pair_id '" + internal::abbreviate_input(field(id)) + "' " + problem,
                          exit_input_error);
    pairs.push_back({number, field(id), (base / field(source)).string(), (base / field(target)).string(), field(hint),
                     field(note), field(source_feature), field(target_feature), field(source_where),
                     field(target_where)});
  }
  // Two rows with one id would write one file, the second over the first.
  std::map<std::string, std::vector<std::size_t>> lines_of;
  for (const Pairs_file_entry& pair : pairs) lines_of[pair.id].push_back(pair.line);
  std::string duplicates;
  std::size_t duplicated = 0;
  for (const auto& [name, lines] : lines_of) {
    if (lines.size() < 2) continue;
    if (++duplicated > 5) continue;
    duplicates += (duplicates.empty() ? "'" : ", '") + internal::abbreviate_input(name) + "' (lines";
    for (std::size_t k = 0; k < lines.size(); ++k) duplicates += (k ? ", " : " ") + std::to_string(lines[k]);
    duplicates += ")";
  }
  if (duplicated > 0)
    throw Command_error(path + ": " + std::to_string(duplicated) + " pair_id" + (duplicated > 1 ? "s" : "") +
                            " used more than once: " + duplicates + (duplicated > 5 ? " and more" : "") +
                            "; each pair_id names one output file",
                        exit_input_error);
  return pairs;
}

std::vector<std::string> batch_output_paths(const std::vector<Pairs_file_entry>& pairs, const std::string& pairs_path,
                                            const std::string& out_dir, const std::string& extension) {
  std::vector<std::string> outputs;
  for (const Pairs_file_entry& pair : pairs)
    outputs.push_back((std::filesystem::path(out_dir) / (pair.id + extension)).string());
  check_outputs_are_not_inputs(pairs, outputs, pairs_path);
  return outputs;
}

}  // namespace fuzzymorph::cli
