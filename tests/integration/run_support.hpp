#pragma once
// Helpers of the `mend run` tests: the example scenario, the example repository, and mend started without
// waiting for it (for processes that run side by side, or that the test signals while they work).
#include "cli_support.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <string_view>
#include <vector>

namespace mend::test {

inline std::string run_scenario() { return (source_dir() / "examples/scenarios/atv_run/scenario.yaml").string(); }

// The project's seed set, approved, as the repository `repo`.
inline void seed_repository(const std::filesystem::path& repo) {
  auto r = run_mend({"repo", "import", (source_dir() / "examples/repository").string(), "--cell", example("atv.yaml"),
                     "--cell", (source_dir() / "examples/procedures/screw_cell.yaml").string(), "--approve",
                     "--reviewer", "lead", "--repo", repo.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// A `mend` process started with `environment` added (and, as run_mend does, without the LLM variables of the
// developer's environment); standard input from /dev/null, the output to `out` and `err` (/dev/null when
// empty). -1 when it could not be started.
inline pid_t spawn_mend(const std::vector<std::string>& args, const std::filesystem::path& out = {},
                        const std::filesystem::path& err = {}, const std::vector<std::string>& environment = {}) {
  std::vector<std::string> argv_strings{MEND_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings = environment;
  for (char** e = environ; *e; ++e)
    if (!std::string_view(*e).starts_with("OPENAI_") && !std::string_view(*e).starts_with("MEND_LLM_"))
      env_strings.emplace_back(*e);
  std::vector<char*> env;
  for (auto& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, out.empty() ? "/dev/null" : out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&files, 2, err.empty() ? "/dev/null" : err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&files);
  return spawned == 0 ? pid : -1;
}

// Waits for a spawned process: its exit code, or 128 + the signal that ended it.
inline int wait_for_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace mend::test
