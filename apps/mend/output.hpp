#pragma once
// How every command reports: a result as text, or as one JSON object on stdout (built by the library's
// report module; the command adds its exit code); a failure with the exit code it maps to; output files
// written whole.
#include "command.hpp"

#include <mend/io/output.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/report/json.hpp>

#include <expected>
#include <filesystem>
#include <initializer_list>
#include <iosfwd>
#include <string>
#include <vector>

namespace mend::cli {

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

// Writes a command's output files, all or none (io::write_outputs); an output that would replace one of the
// command's inputs (the cell's files or another file it read) is refused. The error names the file. Ctrl-C
// waits until the files are whole.
[[nodiscard]] std::expected<void, model::Error> write_files(const std::vector<io::OutputFile>& files,
                                                            const std::vector<std::filesystem::path>& cell_files,
                                                            std::initializer_list<std::string> other_inputs);

}  // namespace mend::cli
