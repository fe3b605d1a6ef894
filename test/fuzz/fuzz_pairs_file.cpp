// Fuzz target: bytes -> a pairs file -> read_pairs_file -> batch_output_paths
// (the CLI's batch planning, src/cli/pairs_file.cpp). The promises checked:
// a file either is refused with a Command_error or gives pairs whose ids are
// plain, unique file names, whose outputs lie directly in the output folder,
// and none of whose outputs is one of the inputs.
#include "../../src/cli/commands.h"
#include "../../src/cli/pairs_file.h"
#include "fuzz_support.h"
#include "fuzz_targets.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <typeinfo>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// A folder of this process's own, made once: the pairs file, two inputs
/// that pairs may name, and the output folder inside it; made at first use
/// and removed when the fuzzer exits.
struct Work_folder {
  fs::path path;
  Work_folder() {
    std::string pattern = (fs::temp_directory_path() / "fuzz_pairs_file_XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    path = pattern;
    std::ofstream(path / "a.wkt") << "POLYGON ((0 0, 1 0, 0 1, 0 0))\n";
    std::ofstream(path / "b.wkt") << "POLYGON ((0 0, 2 0, 0 2, 0 0))\n";
  }
  ~Work_folder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

const fs::path& work_folder() {
  static const Work_folder folder;
  return folder.path;
}

}  // namespace

int fuzz_pairs_file(const std::uint8_t* data, std::size_t size) {
  using namespace fuzzymorph::cli;
  const fs::path pairs_path = work_folder() / "pairs.tsv";
  std::ofstream(pairs_path, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                                    static_cast<std::streamsize>(size));
  // The output folder is the work folder itself for inputs that start with
  // an even byte: then ids such as "a" would write over a.wkt.
  const fs::path out = size > 0 && data[0] % 2 == 0 ? work_folder() : work_folder() / "out";
  try {
    const std::vector<Pairs_file_entry> pairs = read_pairs_file(pairs_path.string());
    const std::vector<std::string> outputs = batch_output_paths(pairs, pairs_path.string(), out.string(), ".wkt");
    FUZZ_CHECK(outputs.size() == pairs.size());
    // Resolved as the reader does: a name the system refuses (longer than
    // NAME_MAX, say) is compared as written, not thrown over.
    const auto resolved = [](const fs::path& path) {
      std::error_code error;
      const fs::path result = fs::weakly_canonical(path, error);
      return error ? fs::absolute(path).lexically_normal() : result;
    };
    std::set<fs::path> inputs{resolved(pairs_path)};
    for (const Pairs_file_entry& pair : pairs) {
      inputs.insert(resolved(pair.source));
      inputs.insert(resolved(pair.target));
    }
    std::set<std::string> ids;
    std::size_t previous_line = 1;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const std::string& id = pairs[k].id;
      FUZZ_CHECK(!id.empty() && id != "." && id != "..");
      FUZZ_CHECK(id.find('/') == std::string::npos && id.find('\\') == std::string::npos);
      FUZZ_CHECK(ids.insert(id).second);
      FUZZ_CHECK(pairs[k].line > previous_line);
      previous_line = pairs[k].line;
      const fs::path output(outputs[k]);
      FUZZ_CHECK(output.parent_path() == out);
      FUZZ_CHECK(output.filename().string() == id + ".wkt");
      FUZZ_CHECK(inputs.count(resolved(output)) == 0);
    }
  } catch (const Command_error& e) {
    FUZZ_CHECK(e.exit_code() == 2 || e.exit_code() == 3);
  } catch (const fuzzymorph::Error& e) {
    fuzzymorph::fuzz::finding("a library error escaped the pairs file reader", e.what(), __FILE__, __LINE__);
  } catch (const std::exception& e) {
    fuzzymorph::fuzz::finding(typeid(e).name(), e.what(), __FILE__, __LINE__);
  }
  return 0;
}
