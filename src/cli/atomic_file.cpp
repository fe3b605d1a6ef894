#include "atomic_file.h"

#include "commands.h"
#include "exit_codes.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace fuzzymorph::cli {
namespace {

namespace fs = std::filesystem;

// The temporary files being written. A signal is taken by one watcher
// thread (every other thread has the signals blocked), which removes them
// under the same lock that guards creating and renaming them: so each one is
// either removed or renamed complete, never left behind, whatever the
// other threads are doing when the signal comes.
std::mutex pending_mutex;
std::set<std::string> pending;
bool terminating = false;  // guarded by pending_mutex
std::atomic<unsigned long> temporary_counter{0};
mode_t creation_mask = 022;

void watch_signals(sigset_t signals) {
  int signal_number = 0;
  while (sigwait(&signals, &signal_number) != 0) {
  }
  pending_mutex.lock();  // held until the process ends: no writer goes on
  terminating = true;
  for (const std::string& path : pending) ::unlink(path.c_str());
  // Then the signal takes its usual course (the exit status says which).
  std::signal(signal_number, SIG_DFL);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
  std::raise(signal_number);
  std::_Exit(128 + signal_number);
}

/// A temporary file beside the target, removed unless renamed over it.
class Temporary_file {
public:
  explicit Temporary_file(const fs::path& target) : target_(target.string()) {
    const std::string base = target.filename().string();
    const std::lock_guard<std::mutex> lock(pending_mutex);
    if (terminating) fail_with("the program is being interrupted", target_);
    for (;;) {
      path_ = (target.parent_path() / ("." + base + "." + std::to_string(::getpid()) + "." +
                                       std::to_string(temporary_counter.fetch_add(1)) + ".tmp"))
                  .string();
      descriptor_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
      if (descriptor_ >= 0) break;
      if (errno != EEXIST) fail_with(std::strerror(errno), target_);
    }
    pending.insert(path_);
  }
  Temporary_file(const Temporary_file&) = delete;
  Temporary_file& operator=(const Temporary_file&) = delete;
  ~Temporary_file() {
    if (descriptor_ >= 0) ::close(descriptor_);
    const std::lock_guard<std::mutex> lock(pending_mutex);
    if (pending.erase(path_) > 0) ::unlink(path_.c_str());
  }

  int descriptor() const { return descriptor_; }
  /// Closes the file, reporting what close reports (a deferred write error).
  int close() {
    const int result = ::close(descriptor_);
    descriptor_ = -1;
    return result;
  }
  /// Puts the file in the target's place; false with errno set when it cannot.
  bool rename_over_target() {
    const std::lock_guard<std::mutex> lock(pending_mutex);
    if (::rename(path_.c_str(), target_.c_str()) != 0) return false;
    pending.erase(path_);
    return true;
  }

  [[noreturn]] static void fail_with(const std::string& reason, const std::string& target) {
    throw Command_error("cannot write '" + target + "': " + reason + " (nothing was changed)", exit_output_error);
  }

private:
  std::string target_, path_;
  int descriptor_ = -1;
};

bool write_all(int descriptor, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(descriptor, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

void write_directly(const std::string& path, std::string_view text) {
  const int descriptor = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (descriptor < 0)
    throw Command_error("cannot write '" + path + "': " + std::strerror(errno), exit_output_error);
  const bool written = write_all(descriptor, text);
  const int error = errno;
  const int closed = ::close(descriptor);
  if (!written || closed != 0)
    throw Command_error("cannot write '" + path + "': " + std::strerror(written ? errno : error), exit_output_error);
}

}  // namespace

void install_interrupt_cleanup() {
  creation_mask = ::umask(0);
  ::umask(creation_mask);
  sigset_t signals;
  sigemptyset(&signals);
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    // A signal the caller ignores (nohup, a shell's background job) stays ignored.
    if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    sigaddset(&signals, signal_number);
  }
  // Blocked here, before any other thread starts, so every thread inherits it.
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread(watch_signals, signals).detach();
  // Past a file size limit (ulimit -f) a write then fails with EFBIG and is
  // reported, instead of the process being killed with its file unfinished.
  std::signal(SIGXFSZ, SIG_IGN);
}

void write_file_atomically(const std::string& path, std::string_view text) {
  std::error_code error;
  fs::path target(path);
  // A link stays a link: the file it names is the one replaced.
  if (fs::is_symlink(fs::symlink_status(target, error))) {
    const fs::path resolved = fs::weakly_canonical(target, error);
    if (!error) target = resolved;
  }
  const fs::file_status status = fs::status(target, error);
  if (fs::exists(status) && fs::is_directory(status))
    throw Command_error("cannot write '" + path + "': it is a directory", exit_output_error);
  if (fs::exists(status) && !fs::is_regular_file(status)) return write_directly(path, text);

  mode_t mode = 0666 & ~creation_mask;
  struct stat existing {};
  if (::stat(target.c_str(), &existing) == 0) mode = existing.st_mode & 07777;

  Temporary_file temporary(target);
  if (!write_all(temporary.descriptor(), text)) Temporary_file::fail_with(std::strerror(errno), path);
  if (::fchmod(temporary.descriptor(), mode) != 0 || ::fsync(temporary.descriptor()) != 0 || temporary.close() != 0)
    Temporary_file::fail_with(std::strerror(errno), path);
  if (!temporary.rename_over_target()) Temporary_file::fail_with(std::strerror(errno), path);
}

}  // namespace fuzzymorph::cli
