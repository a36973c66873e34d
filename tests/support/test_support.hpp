#pragma once
// Shared helpers for mend's test suites: where the data is, and running the `mend` binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mend::test {

// ../shared/lockheed beside the checkout; empty when absent.
std::filesystem::path lockheed_dir();
// The project's source tree (for examples/).
std::filesystem::path source_dir();

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs the built `mend` binary with the arguments (no shell involved) and captures its output.
RunResult run_mend(const std::vector<std::string>& args, const std::string& stdin_text = {});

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
