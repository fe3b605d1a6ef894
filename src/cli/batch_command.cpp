// fuzzymorph batch PAIRS.tsv --out DIR [--jobs N]: many morphs in parallel.
// A failing pair is reported and never stops the others.
#include "arguments.h"
#include "commands.h"
#include "exit_codes.h"
#include "frames_output.h"
#include "pairs_file.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fuzzymorph::cli {
namespace {

struct Batch_options {
  std::string pairs_path;
  std::string out_dir;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::size_t frames = 11;
  std::string format = "wkt";
  std::size_t max_vertices = 25000;
};

using Batch_pair = Pairs_file_entry;

struct Batch_result {
  enum Status { ok, failed, skipped } status = failed;
  std::string message;
  std::size_t source_vertices = 0, target_vertices = 0;
  double similarity = 0, seconds = 0;
};

std::string extension_of(const std::string& format) {
  if (format == "geojson") return ".geojson";
  if (format == "svg" || format == "svg-anim") return ".svg";
  return ".wkt";
}

Batch_result run_pair(const Batch_pair& pair, const Batch_options& options) {
  Batch_result result;
  const auto started = std::chrono::steady_clock::now();
  try {
    const auto source = read_outline(pair.source);
    const auto target = read_outline(pair.target);
    result.source_vertices = source.size();
    result.target_vertices = target.size();
    if (source.size() > options.max_vertices || target.size() > options.max_vertices) {
      result.status = Batch_result::skipped;
      result.message = "more than --max-vertices " + std::to_string(options.max_vertices) + " vertices";
      return result;
    }
    Morph_options settings;
    if (!pair.hint.empty()) settings.correspondence.hint = parse_vertex_pair(pair.hint, "hint");
    std::optional<Polygon_morpher_2<Kernel>> morpher;
    run_reporting_files([&] { morpher.emplace(source, target, settings); }, pair.source, pair.target);
    const std::string text = render_frames(view_of(*morpher), options.format, frame_times(options.frames));
    write_output(text, (std::filesystem::path(options.out_dir) / (pair.id + extension_of(options.format))).string());
    result.similarity = morpher->correspondence().similarity;
    result.status = Batch_result::ok;
  } catch (const Command_error& e) {
    result.message = e.what();
  } catch (const std::exception& e) {
    result.message = std::string("internal error: ") + e.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

void run_batch(const Batch_options& options) {
  if (options.jobs == 0) throw Command_error("--jobs: expected at least 1", exit_usage_error);
  if (options.frames < 2) throw Command_error("--frames: a morph needs at least 2 frames", exit_usage_error);
  const std::vector<Batch_pair> pairs = read_pairs_file(options.pairs_path);
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) throw Command_error("cannot create '" + options.out_dir + "': " + error.message(), exit_output_error);

  const auto started = std::chrono::steady_clock::now();
  std::vector<Batch_result> results(pairs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  const bool show_progress = isatty(STDERR_FILENO) != 0;
  const auto report_progress = [&] {
    if (!show_progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    const std::size_t finished = done.load(), width = 30;
    const std::size_t filled = pairs.empty() ? width : finished * width / pairs.size();
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << finished << "/"
              << pairs.size() << std::flush;
  };
  const auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < pairs.size();) {
      results[k] = run_pair(pairs[k], options);
      ++done;
      report_progress();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < std::min<std::size_t>(options.jobs, std::max<std::size_t>(pairs.size(), 1)); ++j)
    threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (show_progress) std::cerr << '\n';

  std::size_t ok = 0, failed = 0, skipped = 0;
  std::string table = "| pair | status | vertices | sim_p | seconds | note |\n| --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Batch_result& r = results[k];
    const char* status = r.status == Batch_result::ok ? "ok" : r.status == Batch_result::skipped ? "skipped" : "failed";
    (r.status == Batch_result::ok ? ok : r.status == Batch_result::skipped ? skipped : failed) += 1;
    char row[256];
    std::snprintf(row, sizeof row, "| %s | %s | %zu to %zu | %.4f | %.2f | ", pairs[k].id.c_str(), status,
                  r.source_vertices, r.target_vertices, r.similarity, r.seconds);
    table += row + r.message + " |\n";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  char totals[160];
  std::snprintf(totals, sizeof totals, "%zu ok, %zu failed, %zu skipped in %.2f s (%u jobs)\n", ok, failed, skipped,
                seconds, options.jobs);
  std::cout << table << totals << std::flush;
  if (failed > 0)
    throw Command_error(std::to_string(failed) + " of " + std::to_string(pairs.size()) + " pairs failed (see the table)",
                        exit_input_error);
}

}  // namespace

Command_action add_batch_command(CLI::App& app) {
  auto options = std::make_shared<Batch_options>();
  CLI::App* command = app.add_subcommand(
      "batch", "Morph every pair of a TSV file (columns pair_id, source_file, target_file, optional hint I:J;\n"
               "paths relative to the file) into DIR/<pair_id>.<ext>, in parallel, and print a summary table.\n"
               "A pair that fails is reported and does not stop the others; the exit code is then 3.");
  command->add_option("PAIRS", options->pairs_path, "the pairs file (TSV with a header line)")->required();
  command->add_option("--out", options->out_dir, "the folder to write")->required();
  command->add_option("--jobs", options->jobs, "parallel jobs (default: the number of cores)");
  command->add_option("--frames", options->frames, "frames per morph")->capture_default_str();
  command->add_option("--format", options->format, "output format")
      ->check(CLI::IsMember(frame_formats))
      ->capture_default_str();
  command->add_option("--max-vertices", options->max_vertices,
                      "skip pairs with more vertices on either side")
      ->capture_default_str();
  command->footer(exit_codes_help);
  return [options] { run_batch(*options); };
}

}  // namespace fuzzymorph::cli
