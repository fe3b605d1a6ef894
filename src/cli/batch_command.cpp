// fuzzymorph batch PAIRS.tsv --out DIR [--jobs N]: many morphs in parallel.
// A failing pair is reported and never stops the others.
#include "arguments.h"
#include "commands.h"
#include "exit_codes.h"
#include "frames_output.h"
#include "multipolygon_morph.h"
#include "morph_settings.h"
#include "pairs_file.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/check_frames.h>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fuzzymorph::cli {
namespace {

struct Batch_options : Morph_method_arguments {
  std::string pairs_path;
  std::string out_dir;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::size_t frames = 11;
  std::string format = "wkt";
  std::size_t max_vertices = 25000;
  std::size_t max_input_bytes = default_max_input_bytes;
  bool strict = false;
};

struct Batch_pair : Pairs_file_entry {
  std::string output;  ///< the file it writes
};

struct Batch_result {
  enum Status { ok, failed, skipped } status = failed;
  std::string message;
  std::size_t source_vertices = 0, target_vertices = 0;
  std::size_t invalid_frames = 0;
  bool failed_by_strict = false;
  double similarity = 0, seconds = 0;
};

std::string extension_of(const std::string& format) {
  if (format == "geojson") return ".geojson";
  if (format == "svg" || format == "svg-anim") return ".svg";
  return ".wkt";
}

/// A row's feature columns for one side: source_feature (a GeoJSON feature
/// index) or source_where (KEY=VALUE), at most one of them.
Feature_choice feature_of(const Batch_pair& pair, const std::string& index_column, const std::string& where_column,
                          const char* side) {
  const std::string line = "line " + std::to_string(pair.line) + ": ";
  Feature_choice choice;
  if (!index_column.empty() && !where_column.empty())
    throw Command_error(line + "give " + side + "_feature or " + side + "_where, not both", exit_input_error);
  if (!index_column.empty()) {
    std::size_t index = 0;
    const auto [end, error] = std::from_chars(index_column.data(), index_column.data() + index_column.size(), index);
    if (error != std::errc() || end != index_column.data() + index_column.size())
      throw Command_error(line + "a feature column holds a feature index (a whole number from 0), got '" +
                              internal::abbreviate_input(index_column) + "'",
                          exit_input_error);
    choice.selection = Feature_selection::by_index(index);
    choice.option = std::string(side) + "_feature " + index_column;
  } else if (!where_column.empty()) {
    try {
      choice.selection = parse_property_selection(where_column, std::string(side) + "_where");
    } catch (const Command_error& e) {
      throw Command_error(line + e.what(), exit_input_error);
    }
    choice.option = std::string(side) + "_where " + internal::abbreviate_input(where_column);
  }
  return choice;
}

/// A pair with holes or several parts: the multipolygon morph, checked and
/// written as run_pair does; the similarity column is left empty.
Batch_result run_multipolygon_pair(const Batch_pair& pair, const Batch_options& options, const Outline_input& source,
                                   const Outline_input& target, std::chrono::steady_clock::time_point started) {
  Batch_result result;
  result.similarity = std::numeric_limits<double>::quiet_NaN();
  Multipolygon_morph_request request;
  request.source = source.multipolygon ? *source.multipolygon : as_multipolygon(source.polygon);
  request.target = target.multipolygon ? *target.multipolygon : as_multipolygon(target.polygon);
  result.source_vertices = vertex_count(request.source);
  result.target_vertices = vertex_count(request.target);
  const auto finish = [&] {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  };
  if (result.source_vertices > options.max_vertices || result.target_vertices > options.max_vertices) {
    result.status = Batch_result::skipped;
    result.message = "more than --max-vertices " + std::to_string(options.max_vertices) + " vertices";
    return finish();
  }
  if (!pair.hint.empty()) {
    result.message = "the hint names a vertex pair of two polygons, and this pair has holes or several parts";
    return finish();
  }
  request.source_path = pair.source;
  request.target_path = pair.target;
  request.ring = options.settings(false, Correspondence_options{});
  request.ts = frame_times(options.frames);
  request.format = options.format;
  const Multipolygon_frames_text frames = render_multipolygon_morph(request);
  result.invalid_frames = frames.invalid;
  if (frames.invalid > 0) {
    std::ostringstream note;
    note << frames.invalid << " of " << request.ts.size() << " frames are not valid multipolygons; "
         << frames.first_invalid;
    result.message = note.str();
    if (options.strict) {
      result.message += " (--strict: not written)";
      result.failed_by_strict = true;
      return finish();
    }
  }
  write_output(frames.text, pair.output);
  result.status = Batch_result::ok;
  return finish();
}

Batch_result run_pair(const Batch_pair& pair, const Batch_options& options) {
  Batch_result result;
  const auto started = std::chrono::steady_clock::now();
  try {
    const auto input_of = [&](const std::string& path, const Feature_choice& feature) {
      Outline_input input = read_outline_or_multipolygon_input(path, "", feature, std::nullopt, options.max_input_bytes);
      if (input.is_curved())
        throw Command_error(path + ": the outline has curves; batch takes polygons ('fuzzymorph morph' takes curves)",
                            exit_input_error);
      return input;
    };
    const Outline_input source_input =
        input_of(pair.source, feature_of(pair, pair.source_feature, pair.source_where, "source"));
    const Outline_input target_input =
        input_of(pair.target, feature_of(pair, pair.target_feature, pair.target_where, "target"));
    if (source_input.multipolygon || target_input.multipolygon)
      return run_multipolygon_pair(pair, options, source_input, target_input, started);
    const auto& source = source_input.polygon;
    const auto& target = target_input.polygon;
    result.source_vertices = source.size();
    result.target_vertices = target.size();
    if (source.size() > options.max_vertices || target.size() > options.max_vertices) {
      result.status = Batch_result::skipped;
      result.message = "more than --max-vertices " + std::to_string(options.max_vertices) + " vertices";
      return result;
    }
    Correspondence_options correspondence;
    if (!pair.hint.empty()) correspondence.hint = parse_vertex_pair(pair.hint, "hint");
    const Morph_options settings = options.settings(false, correspondence);
    std::optional<Polygon_morpher_2<Kernel>> morpher;
    run_reporting_files([&] { morpher.emplace(source, target, settings); }, pair.source, pair.target);
    result.similarity = morpher->correspondence().similarity;
    check_frame_budget(options.frames, morpher->correspondence().pairs.size());
    const std::vector<double> ts = frame_times(options.frames);
    // As morph does: every frame checked exactly, said per row, and with
    // --strict a pair with an invalid frame writes nothing.
    const Frame_cache frames(*morpher);
    const Frames_check checked = check_frames(frames, ts);
    result.invalid_frames = checked.invalid_count();
    if (const Frame_check* first = checked.first_invalid()) {
      std::ostringstream note;
      note << result.invalid_frames << " of " << ts.size() << " frames are not valid outlines; the first at t = "
           << first->t << ": " << first->check.reason;
      result.message = note.str();
      if (options.strict) {
        result.message += " (--strict: not written)";
        result.failed_by_strict = true;
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return result;
      }
    }
    write_output(render_frames(view_of(frames), options.format, ts), pair.output);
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
  std::vector<Pairs_file_entry> entries = read_pairs_file(options.pairs_path);
  const std::vector<std::string> outputs =
      batch_output_paths(entries, options.pairs_path, options.out_dir, extension_of(options.format));
  std::vector<Batch_pair> pairs;
  for (std::size_t k = 0; k < entries.size(); ++k) pairs.push_back({std::move(entries[k]), outputs[k]});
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

  std::size_t ok = 0, failed = 0, skipped = 0, with_invalid_frames = 0, failed_by_strict = 0;
  std::string table =
      "| pair | status | vertices | sim_p | invalid frames | seconds | note |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Batch_result& r = results[k];
    const char* status = r.status == Batch_result::ok ? "ok" : r.status == Batch_result::skipped ? "skipped" : "failed";
    (r.status == Batch_result::ok ? ok : r.status == Batch_result::skipped ? skipped : failed) += 1;
    with_invalid_frames += r.invalid_frames > 0 ? 1 : 0;
    failed_by_strict += r.failed_by_strict ? 1 : 0;
    // A pair that failed before its outlines were read has no vertex counts
    // or similarity to show: a dash, not "0 to 0".
    const bool read = r.source_vertices > 0 && r.target_vertices > 0;
    const bool morphed = r.status == Batch_result::ok || r.failed_by_strict;
    char vertices[64] = "-", similarity[32] = "-", invalid[32] = "-", row[256];
    if (read) std::snprintf(vertices, sizeof vertices, "%zu to %zu", r.source_vertices, r.target_vertices);
    if (morphed && !std::isnan(r.similarity)) std::snprintf(similarity, sizeof similarity, "%.4f", r.similarity);
    if (morphed) std::snprintf(invalid, sizeof invalid, "%zu", r.invalid_frames);
    std::snprintf(row, sizeof row, "| %s | %s | %s | %s | %s | %.2f | ", pairs[k].id.c_str(), status, vertices,
                  similarity, invalid, r.seconds);
    table += row + r.message + " |\n";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  char totals[200];
  std::snprintf(totals, sizeof totals, "%zu ok, %zu failed, %zu skipped, %zu with invalid frames in %.2f s (%u jobs)\n",
                ok, failed, skipped, with_invalid_frames, seconds, options.jobs);
  std::cout << table << totals << std::flush;
  if (failed > failed_by_strict)
    throw Command_error(std::to_string(failed) + " of " + std::to_string(pairs.size()) + " pairs failed (see the table)",
                        exit_input_error);
  if (failed_by_strict > 0)
    throw Command_error(std::to_string(failed_by_strict) + " of " + std::to_string(pairs.size()) +
                            " pairs have frames that are not valid outlines and were not written (--strict)",
                        exit_invalid_frames);
  if (with_invalid_frames > 0)
    std::cerr << "fuzzymorph: warning: " << with_invalid_frames << " of " << pairs.size()
              << " pairs have frames that are not valid outlines (see the table; --strict makes this an error)\n";
}

}  // namespace

Command_action add_batch_command(CLI::App& app) {
  auto options = std::make_shared<Batch_options>();
  CLI::App* command = app.add_subcommand(
      "batch", "Morph every pair of a TSV file (columns pair_id, source_file, target_file, optional hint I:J,\n"
               "source_feature/target_feature (an index) or source_where/target_where (KEY=VALUE) for GeoJSON\n"
               "FeatureCollections; paths relative to the file),\n"
               "with the morph options given (--method, --correspondence, ... as morph takes them), into DIR/<pair_id>.<ext>, in parallel, and print a summary table.\n"
               "A pair that fails is reported and does not stop the others; the exit code is then 3. Each\n"
               "pair_id must be a plain file name, used once, and no output may be an input: otherwise\n"
               "nothing is written. Files are replaced atomically (an interruption leaves what was there).");
  command->add_option("PAIRS", options->pairs_path, "the pairs file (TSV with a header line)")->required();
  command->add_option("--out", options->out_dir, "the folder to write")->required();
  command->add_option("--jobs", options->jobs, "parallel jobs (default: the number of cores)")
      ->check(whole_number_in(1, 1024));
  command->add_option("--frames", options->frames, "frames per morph")
      ->check(whole_number_in(2, max_frames))
      ->capture_default_str();
  command->add_option("--format", options->format, "output format")
      ->check(CLI::IsMember(frame_formats))
      ->capture_default_str();
  command->add_option("--max-vertices", options->max_vertices,
                      "skip pairs with more vertices on either side")
      ->check(whole_number_in(3, 100000000))
      ->capture_default_str();
  add_max_input_size_option(*command, options->max_input_bytes);
  command->add_flag("--strict", options->strict,
                    "a pair with a frame that is not a valid outline fails and writes nothing (exit 5 when no\n"
                    "pair failed otherwise); without it such a pair is written and counted in the summary");
  options->Morph_method_arguments::add_to(*command);
  command->footer(exit_codes_help);
  return [options] { run_batch(*options); };
}

}  // namespace fuzzymorph::cli
