#pragma once
// How every command reports: a result as text, or as one JSON object on stdout (built by the library's
// report module; the command adds its exit code); a failure with the exit code it maps to; output files
// written whole.
#include "command.hpp"

#include <CLI/CLI.hpp>

#include <mend/io/output.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/report/json.hpp>

#include <expected>
#include <iosfwd>
#include <string>
#include <vector>

namespace mend::cli {

// --json on every command: the result as one JSON object on stdout, with ok, diagnostics and exit_code;
// `shape` says what else it holds (may be empty).
void add_json_flag(CLI::App& app, bool& json, const std::string& shape = {});

// invalid -> 1 (problems); unreadable and unwritable -> 2 (bad_input).
[[nodiscard]] int exit_code(const model::Error& error);

// One line per finding, repeats counted (Diagnostics::str()).
void print_diagnostics(std::ostream& out, const model::Diagnostics& diagnostics);

// Prints a result object on stdout with its `exit_code`; returns the code.
int print_json(report::Json result, int code);

// Reports a failure and returns its exit code: as text on stderr, or with json as report::failure on stdout.
// `input` names the file the failure concerns (may be empty).
int report_error(const std::string& input, const model::Error& error, bool json);

// Reports a usage error (exit 2): text on stderr, or JSON on stdout.
int report_usage(const std::string& command, const std::string& message, bool json);

// Writes a command's output files, all or none (io::write_outputs); an output that would replace a file the
// command read (a cell's, an authors' HTN read beside its problem description, the repository, any other) is
// refused. The error names the file. Ctrl-C waits until the files are whole.
[[nodiscard]] std::expected<void, model::Error> write_files(const std::vector<io::OutputFile>& files);

}  // namespace mend::cli
