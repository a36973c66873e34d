#pragma once
// Sub-commands register themselves (one file per command, apps/mend/cmd_*.cpp) so the
// tool grows without a central list to edit.
#include <mend/io/cell_io.hpp>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace mend::cli {

// Exit codes shared by every sub-command (documented in `mend --help` and docs/cli.md).
enum Exit : int { ok = 0, problems = 1, bad_input = 2 };

// Options every cell-reading command understands.
struct GlobalOptions {
  io::Compat compat = io::Compat::strict;
};

struct Command {
  std::string name;
  // Adds the sub-command to app and returns the function to run when it is chosen.
  std::function<std::function<int()>(CLI::App& app, const GlobalOptions& global)> setup;
  int order = 100;  // position in --help
};

std::vector<Command>& registry();

struct Registration {
  explicit Registration(Command command) { registry().push_back(std::move(command)); }
};

}  // namespace mend::cli
