// mend: keeps human-robot assembly cells running when things go wrong.
#include "activity.hpp"
#include "command.hpp"

#include <mend/usecase/cell_input.hpp>
#include <mend/io/output.hpp>
#include <mend/model/text_input.hpp>
#include <mend/model/diagnostic.hpp>

#include <algorithm>
#include <csignal>
#include <iostream>
#include <map>
#include <new>
#include <optional>

namespace mend::cli {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace mend::cli

namespace {
using namespace mend::cli;

// The command word of the arguments (the first that is not an option or --compat's value), if any.
std::optional<std::string> command_word(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--compat") ++i;
    else if (arg == "--") return i + 1 < argc ? std::optional<std::string>(argv[i + 1]) : std::nullopt;
    else if (!arg.starts_with("-")) return std::string(arg);
  }
  return std::nullopt;
}

bool asks_for_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (std::string_view flag : {"-h", "--help", "--version"})
      if (argv[i] == flag) return true;
  return false;
}

// Says what is missing or unknown and lists the commands, instead of CLI11's bare "A subcommand is required".
int report_command_word(const std::optional<std::string>& word, const std::vector<Command>& commands) {
  std::string known;
  for (const auto& c : commands) known += (known.empty() ? "" : ", ") + c.name;
  std::cerr << "mend: "
            << (word ? "unknown command '" + mend::model::excerpt(*word) + "'" : std::string("no command given"))
            << "; the commands are: " << known << " (see `mend --help`)\n";
  return bad_input;
}

int dispatch(int argc, char** argv) {
  CLI::App app{"mend: plans human-robot assembly cells and recovers them from contingencies"};
  app.set_version_flag("--version", std::string("mend ") + MEND_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 problems found (validation errors, infeasible plan), 2 bad usage or unreadable input.\n"
      "Run `mend COMMAND --help` for a command's options.");
  GlobalOptions global;
  std::string readings;  // "strict|authors"
  for (const auto& [name, compat] : mend::usecase::compat_names()) readings += (readings.empty() ? "" : "|") + name;
  app.add_option("--compat", global.compat,
                 "Reading of cell files: 'strict' (the default) refuses the paper authors' known defects; "
                 "'authors' reads their files the way their solver did (duplicate ids renamed, missing "
                 "durations = 0 s, task model wins), reporting each deviation as a warning")
      ->transform(CLI::Validator(
          [readings](std::string& value) -> std::string {
            for (const auto& [name, compat] : mend::usecase::compat_names())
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
  if (const auto word = command_word(argc, argv); !asks_for_help(argc, argv)) {
    const bool known = word && std::any_of(commands.begin(), commands.end(),
                                           [&](const Command& c) { return c.name == *word; });
    if (!known) return report_command_word(word, commands);
  }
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
      } catch (const std::bad_alloc&) {
        return report_out_of_memory();
      } catch (const std::exception& e) {
        std::cerr << "mend: internal error: " << e.what() << "\n";
        return bad_input;
      }
    }
  }
  return bad_input;
}

}  // namespace

int main(int argc, char** argv) {
  mend::cli::handle_out_of_memory();
  // A write past the file-size limit then fails, and is reported, instead of killing mend half-way.
  std::signal(SIGXFSZ, SIG_IGN);
  // Every file a command reads is kept, so that none of its outputs replaces one (io::write_outputs).
  mend::model::keep_inputs_read();
  const int code = dispatch(argc, argv);
  if (auto flushed = mend::io::flush_stdout(); !flushed) {
    std::cerr << "mend: " << flushed.error().message << "\n";
    return mend::cli::bad_input;
  }
  return code;
}
