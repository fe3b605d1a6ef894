// Writing files so that no failure loses what was there: the text goes to a
// temporary file beside the target, which is renamed over the target only
// once it is complete and on disk. A full disk, a write error or an
// interruption (SIGINT, SIGTERM, SIGHUP) removes the temporary file and
// leaves the target as it was.
#ifndef FUZZYMORPH_CLI_ATOMIC_FILE_H
#define FUZZYMORPH_CLI_ATOMIC_FILE_H

#include <string>
#include <string_view>

namespace fuzzymorph::cli {

/// Starts the watcher that removes unfinished temporary files when the
/// program is interrupted (then the signal takes its usual course): SIGINT,
/// SIGTERM and SIGHUP are blocked in the calling thread and taken by the
/// watcher. Call once, first thing in main, before any other thread starts.
void install_interrupt_cleanup();

/// Replaces the file at `path` by `text`, atomically: the file is either
/// what it was or all of `text`, never a part. A new file gets the mode a
/// plain create would give it; an existing one keeps its mode, and a
/// symbolic link keeps pointing where it did (its target is replaced). A
/// path that is not a regular file (a device, a FIFO) is written directly.
/// A Command_error (exit 4) with the system's reason when it fails.
void write_file_atomically(const std::string& path, std::string_view text);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_ATOMIC_FILE_H
