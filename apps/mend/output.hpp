#pragma once
// How every command reports: a result as text, or as one JSON object on stdout (built by the library's
// report module; the command adds its exit code); a failure with the exit code it maps to; output files
// written whole.
#include "command.hpp"

#include <mend/model/diagnostic.hpp>
#include <mend/report/json.hpp>

#include <expected>
#include <iosfwd>
#include <string>

namespace mend::cli {

// unreadable -> 2 (bad_input), invalid -> 1 (problems).
[[nodiscard]] int exit_code(const model::Error& error);

// One diagnostic per line, as Diagnostic::str() writes it.
void print_diagnostics(std::ostream& out, const model::Diagnostics& diagnostics);

// Prints a result object on stdout with its `exit_code`; returns the code.
int print_json(report::Json result, int code);

// Reports a failure and returns its exit code: as text on stderr, or with json as report::failure on stdout.
// `input` names the file the failure concerns (may be empty).
int report_error(const std::string& input, const model::Error& error, bool json);

// Reports a usage error (exit 2): text on stderr, or JSON on stdout.
int report_usage(const std::string& command, const std::string& message, bool json);

// Writes text to a file; the error names the file and what to check. Ctrl-C waits until the file is whole.
[[nodiscard]] std::expected<void, model::Error> write_file(const std::string& path, const std::string& text);

}  // namespace mend::cli
