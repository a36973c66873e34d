#pragma once
// What every command that reads a cell shares: how the cell is named on the command line (a native file,
// an authors' problem description, or the authors' three files), the global --compat reading, how
// diagnostics are printed (text or JSON) and which exit code a failure maps to.
#include "command.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/model/diagnostic.hpp>

#include <nlohmann/json.hpp>

#include <expected>
#include <iosfwd>
#include <string>
#include <vector>

namespace mend::cli {

// The cell (or cells) a command reads.
struct CellSource {
  std::vector<std::string> paths;  // positional CELL arguments
  std::string htn;                 // the authors' three files, as an alternative to CELL
  std::string task_model;
  std::string problem;

  [[nodiscard]] bool three_files() const { return !htn.empty() || !task_model.empty() || !problem.empty(); }
};

enum class CellArity { one, many };

// Adds the positional CELL argument(s) and --htn/--task-model/--problem to a sub-command.
void add_cell_options(CLI::App& app, CellSource& source, CellArity arity);

// The cells named: one entry per CELL path, or one entry for the three files. A usage error says what to
// change (neither or both forms given, an incomplete three-file set, several cells where one is expected).
struct CellRef {
  std::string label;  // for messages and reports: the path, or the HTN file of a three-file set
  std::string path;   // empty for a three-file set
};
[[nodiscard]] std::expected<std::vector<CellRef>, std::string> cells(const CellSource& source, CellArity arity);

[[nodiscard]] io::LoadOptions load_options(const GlobalOptions& global);

// Strict load: fails when the content is invalid (what show, convert and the planners need).
[[nodiscard]] std::expected<io::LoadedCell, model::Error> load(const CellRef& ref, const CellSource& source,
                                                               const GlobalOptions& global);
// Lists every problem; fails only when the input cannot be read. A three-file set is read with the strict
// loader, whose error then carries every content problem (kind invalid).
[[nodiscard]] std::expected<io::LoadedCell, model::Error> check(const CellRef& ref, const CellSource& source,
                                                                const GlobalOptions& global);

// unreadable -> 2 (bad_input), invalid -> 1 (problems).
[[nodiscard]] int exit_code(const model::Error& error);

// One diagnostic per line, as Diagnostic::str() writes it.
void print_diagnostics(std::ostream& out, const model::Diagnostics& diagnostics);

[[nodiscard]] nlohmann::json to_json(const model::Diagnostic& diagnostic);
[[nodiscard]] nlohmann::json to_json(const model::Diagnostics& diagnostics);

// Serialises for output; bytes that are not UTF-8 (names from a malformed file) become U+FFFD instead of
// throwing.
template <class Json = nlohmann::json>  // the default serves braced lists
[[nodiscard]] std::string dump(const Json& value) {
  return value.dump(2, ' ', false, Json::error_handler_t::replace);
}

// Reports a failed load and returns its exit code: as text on stderr, or with json as an object on stdout
// ({"cell", "ok": false, "exit_code", "error", "diagnostics"}).
int report_error(const std::string& label, const model::Error& error, bool json);

// Reports a usage error (exit 2), text on stderr, or JSON on stdout.
int report_usage(const std::string& command, const std::string& message, bool json);

// Writes text to a file; the error names the file and what to check.
[[nodiscard]] std::expected<void, model::Error> write_file(const std::string& path, const std::string& text);

}  // namespace mend::cli
