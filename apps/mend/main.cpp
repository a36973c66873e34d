// mend: keeps human-robot assembly cells running when things go wrong.
#include "command.hpp"

#include <mend/frontend/cell_input.hpp>

#include <algorithm>
#include <iostream>
#include <map>

namespace mend::cli {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace mend::cli

int main(int argc, char** argv) {
  using namespace mend::cli;
  CLI::App app{"mend: plans human-robot assembly cells and recovers them from contingencies"};
  app.set_version_flag("--version", std::string("mend ") + MEND_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 problems found (validation errors, infeasible plan), 2 bad usage or unreadable input.\n"
      "Run `mend COMMAND --help` for a command's options.");
  GlobalOptions global;
  std::string readings;  // "strict|authors"
  for (const auto& [name, compat] : mend::frontend::compat_names()) readings += (readings.empty() ? "" : "|") + name;
  app.add_option("--compat", global.compat,
                 "Reading of cell files: 'strict' (the default) refuses the paper authors' known defects; "
                 "'authors' reads their files the way their solver did (duplicate ids renamed, missing "
                 "durations = 0 s, task model wins), reporting each deviation as a warning")
      ->transform(CLI::Validator(
          [readings](std::string& value) -> std::string {
            for (const auto& [name, compat] : mend::frontend::compat_names())
              if (value == name) {
                value = std::to_string(static_cast<int>(compat));  // what CLI11 turns into the enum
                return {};
              }
            return "no reading '" + value + "': use one of " + readings;
          },
          readings))
      ->option_text(readings);

  auto commands = registry();
  std::stable_sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::map<CLI::App*, std::function<int()>> runners;
  for (const auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name);
    sub->fallthrough();  // lets global options such as --compat follow the sub-command
    runners[sub] = command.setup(*sub, global);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? ok : bad_input;
  }
  for (auto& [sub, run] : runners) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const std::exception& e) {
        std::cerr << "mend: internal error: " << e.what() << "\n";
        return bad_input;
      }
    }
  }
  return bad_input;
}
