#pragma once
// Running the `mend` binary under an address-space cap (`ulimit -v`), for the tests of what mend does when
// memory runs out. A sanitizer build cannot run under a cap (AddressSanitizer's shadow memory alone is larger):
// callers skip when MEND_SANITIZED is defined.
#include "test_support.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace mend::test {

struct CappedRun {
  int exit_code = -1;
  bool signalled = false;  // killed by a signal (an abort, a crash)
  std::string err;
};

// Runs `mend ARGS` (a shell-quoted argument string) in `dir` under `ulimit -v kib`, with `environment` (e.g.
// "MALLOC_ARENA_MAX=1") set; standard output is dropped, standard error kept (in dir/stderr.txt).
inline CappedRun run_capped(const std::filesystem::path& dir, std::size_t kib, const std::string& args,
                            const std::string& environment = {}) {
  const auto err = dir / "stderr.txt";
  const std::string command = "cd '" + dir.string() + "' && ulimit -v " + std::to_string(kib) + " && " +
                              (environment.empty() ? "" : "export " + environment + " && ") + "exec '" +
                              std::string(MEND_BINARY) + "' " + args + " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(("bash -c \"" + command + "\"").c_str());
  CappedRun r;
  r.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_file(err);
  return r;
}

}  // namespace mend::test
