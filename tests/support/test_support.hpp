#pragma once
// Shared helpers for mend's test suites: where the data is, and running the `mend` binary.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <utility>
#include <filesystem>
#include <string>
#include <vector>

namespace mend::test {

// ../shared/lockheed beside the checkout; empty when absent.
std::filesystem::path lockheed_dir();
// ../shared/fjsp/brandimarte beside the checkout (the mk01-mk15 flexible job-shop files); empty when absent.
std::filesystem::path brandimarte_dir();
// The project's source tree (for examples/).
std::filesystem::path source_dir();

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  long peak_rss_kib = 0;  // the child's peak resident memory (getrusage's ru_maxrss)
};
// How the child runs beyond the defaults: a file-size limit (RLIMIT_FSIZE, so writes past it fail), and
// standard output sent to a file such as /dev/full instead of captured in RunResult::out.
struct RunSetup {
  std::uintmax_t file_size_limit = 0;  // bytes; 0 = none
  std::string stdout_file;
  // Variables set in the child. The LLM variables (OPENAI_BASE_URL, OPENAI_API_KEY, MEND_LLM_*) are cleared
  // first, so a key in the developer's environment never makes a test talk to a real server.
  std::vector<std::pair<std::string, std::string>> environment;
  // Sends kill_signal (SIGKILL, kill -9, unless set) this many seconds after the start, unless the child has
  // ended by then; 0 = never. The exit code of a child the signal ended is 128 + the signal.
  double kill_after_s = 0;
  // An address-space cap (RLIMIT_AS) in bytes, so a runaway allocation fails in the child; 0 = none. A
  // sanitizer build (MEND_SANITIZED) ignores it: AddressSanitizer's shadow memory alone is larger.
  std::uintmax_t address_space_limit = 0;
  int kill_signal = SIGKILL;
  // The child's working directory; empty = the test's.
  std::filesystem::path working_directory;
};
// Runs the built `mend` binary with the arguments (no shell involved) and captures its output.
RunResult run_mend(const std::vector<std::string>& args, const std::string& stdin_text = {},
                   const RunSetup& setup = {});

// The bytes of a file ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);
// Every file below dir (links included, folders not), relative to it, sorted.
std::vector<std::string> files_below(const std::filesystem::path& dir);

// A fresh temporary directory removed at destruction.
struct TempDir {
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path path;
  std::filesystem::path file(const std::string& name, const std::string& content) const;
};

}  // namespace mend::test

// Skips the current test, with the reason, when the authors' data is not beside the checkout.
#define MEND_REQUIRE_LOCKHEED()                                                                    \
  do {                                                                                             \
    if (::mend::test::lockheed_dir().empty())                                                      \
      GTEST_SKIP() << "../shared/lockheed is absent: the authors' reference files are not here"; \
  } while (0)
