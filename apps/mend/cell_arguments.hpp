#pragma once
// The command-line forms of a cell, the same on every command that reads one: a CELL file (native, the
// authors' problem description or flexible job-shop text, told by its content) or --htn/--task-model/--problem, the authors' three files.
#include <mend/frontend/cell_input.hpp>

#include <CLI/CLI.hpp>

namespace mend::cli {

// How the cell file is given: as the positional CELL, or as --cell FILE where the positional argument is
// something else (a procedure file).
enum class CellArgument { positional, option };

// Adds the cell's arguments to a sub-command.
void add_cell_arguments(CLI::App& app, frontend::CellInput& input, frontend::CellCount count,
                        CellArgument form = CellArgument::positional);

}  // namespace mend::cli
