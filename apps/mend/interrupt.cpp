#include "interrupt.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iterator>
#include <string>
#include <system_error>

namespace mend::cli {
namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

// The TemporaryFolder's path, for the signal handlers (which may not allocate).
char folder_to_remove[4096];
std::atomic<bool> folder_registered{false};

constexpr int ending_signals[] = {SIGTERM, SIGHUP, SIGQUIT};

// Async-signal-safe: the folder's entries (a flat folder) by getdents64, then the folder.
void remove_registered_folder() {
  if (!folder_registered.exchange(false)) return;
  const int dir = ::open(folder_to_remove, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    alignas(8) char buffer[4096];
    for (ssize_t n; (n = ::getdents64(dir, buffer, sizeof buffer)) > 0;)
      for (ssize_t at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
        if (std::strcmp(entry->d_name, ".") != 0 && std::strcmp(entry->d_name, "..") != 0)
          ::unlinkat(dir, entry->d_name, 0);
        at += entry->d_reclen;
      }
    ::close(dir);
  }
  ::rmdir(folder_to_remove);
}

// Ends the process as the signal would have, after removing the temporary folder.
void end_by(int signal) {
  remove_registered_folder();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

extern "C" void on_ending_signal(int signal) { end_by(signal); }

extern "C" void on_interrupt(int signal) {
  if (stop_requested.exchange(true)) end_by(signal);  // the second Ctrl-C ends the process
}

}  // namespace

StopOnInterrupt::StopOnInterrupt() {
  stop_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_);
}

StopOnInterrupt::~StopOnInterrupt() { sigaction(SIGINT, &previous_, nullptr); }

const std::atomic<bool>* StopOnInterrupt::flag() const { return &stop_requested; }

bool StopOnInterrupt::interrupted() const { return stop_requested.load(); }

TemporaryFolder::TemporaryFolder(std::string_view prefix) {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string pattern = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/" + std::string(prefix) + "-XXXXXX";
  if (pattern.size() >= sizeof folder_to_remove || !::mkdtemp(pattern.data())) return;
  path_ = pattern;
  std::memcpy(folder_to_remove, pattern.c_str(), pattern.size() + 1);
  folder_registered.store(true);
  struct sigaction action {};
  action.sa_handler = on_ending_signal;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < std::size(ending_signals); ++i) sigaction(ending_signals[i], &action, &previous_[i]);
}

TemporaryFolder::~TemporaryFolder() {
  if (path_.empty()) return;
  for (std::size_t i = 0; i < std::size(ending_signals); ++i) sigaction(ending_signals[i], &previous_[i], nullptr);
  folder_registered.store(false);
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace mend::cli
