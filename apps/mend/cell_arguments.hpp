#pragma once
// The command-line forms of a cell, the same on every command that reads one (as `mend validate` takes
// them): a cell file (native, the authors' problem description, whose HTN and task model are read from
// beside it, or flexible job-shop text, told by its content) or --htn/--task-model/--problem, the authors' three files. A cell file given as an option is
// always --cell FILE; an option that names a cell by its name is --cell-name NAME.
#include <mend/usecase/cell_input.hpp>

#include <CLI/CLI.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::cli {

// How the cell file is given: as the positional CELL, or as --cell FILE where the positional argument is
// something else (a procedure file, an entry's id).
enum class CellArgument { positional, option };

// Adds the cell's arguments to a sub-command.
void add_cell_arguments(CLI::App& app, usecase::CellInput& input, usecase::CellCount count,
                        CellArgument form = CellArgument::positional);

// --cell-name NAME: entries of the cell of this name (the name inside the cell file, not a file).
void add_cell_name_option(CLI::App& app, std::string& name, const std::string& what);

// The cells examples were written for: --example-cell FILE (repeatable; native or a problem description) and
// one more as the authors' three files, --example-htn, --example-task-model and --example-problem.
void add_example_cell_arguments(CLI::App& app, usecase::CellInput& input);
// The example cells given (none is fine); a usage error when the three files are incomplete.
[[nodiscard]] std::expected<std::vector<usecase::CellFiles>, std::string> example_cells(const usecase::CellInput& input);

}  // namespace mend::cli
