#include "pairs_file.h"

#include "commands.h"
#include "exit_codes.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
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

}  // namespace

std::vector<Pairs_file_entry> read_pairs_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Command_error(path + ": cannot open for reading", exit_input_error);
  std::string line;
  if (!std::getline(in, line)) throw Command_error(path + ": empty file, expected a header line", exit_input_error);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split_tabs(line);
  const auto column = [&](const std::string& name) -> long {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<long>(it - header.begin());
  };
  const long id = column("pair_id"), source = column("source_file"), target = column("target_file");
  const long hint = column("hint"), note = column("note");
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
    pairs.push_back({number, field(id), (base / field(source)).string(), (base / field(target)).string(), field(hint),
                     field(note)});
  }
  return pairs;
}

}  // namespace fuzzymorph::cli
