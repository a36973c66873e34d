#include "cell_arguments.hpp"

namespace mend::cli {
namespace {

const std::string file_forms = "native (.yaml/.yml/.json), the authors' problem description (its HTN and "
                               "task model are read from beside it) or a flexible job-shop (FJSP) text file";

}  // namespace

void add_cell_arguments(CLI::App& app, usecase::CellInput& input, usecase::CellCount count, CellArgument form) {
  const bool many = count == usecase::CellCount::many;
  if (form == CellArgument::option) {
    auto* option = app.add_option("--cell", input.paths, (many ? "A cell file (repeatable): " : "The cell file: ") + file_forms);
    if (!many) option->expected(1);
  } else {
    auto* positional = app.add_option("CELL", input.paths, (many ? "Cell files: " : "Cell file: ") + file_forms);
    if (!many) positional->expected(0, 1);
  }
  const std::string instead = form == CellArgument::option ? "--cell" : "CELL";
  app.add_option("--htn", input.htn, "The authors' HTN file (with --task-model and --problem, instead of " + instead + ")");
  app.add_option("--task-model", input.task_model, "The authors' task model file");
  app.add_option("--problem", input.problem, "The authors' problem description file");
}

void add_cell_name_option(CLI::App& app, std::string& name, const std::string& what) {
  app.add_option("--cell-name", name, what + " (the name inside the cell, not a file)");
}

void add_example_cell_arguments(CLI::App& app, usecase::CellInput& input) {
  app.add_option("--example-cell", input.paths,
                 "The cell file of examples written for another cell (repeatable; their agents are mapped by kind "
                 "and station): " + file_forms);
  app.add_option("--example-htn", input.htn,
                 "An example cell as the authors' HTN file (with --example-task-model and --example-problem)");
  app.add_option("--example-task-model", input.task_model, "That example cell's task model file");
  app.add_option("--example-problem", input.problem, "That example cell's problem description file");
}

std::expected<std::vector<usecase::CellFiles>, std::string> example_cells(const usecase::CellInput& input) {
  std::vector<usecase::CellFiles> out;
  for (const auto& path : input.paths) out.push_back({.path = path});
  if (!input.three_files()) return out;
  if (input.htn.empty() || input.task_model.empty() || input.problem.empty())
    return std::unexpected("an example cell in the authors' files needs all three: --example-htn, "
                           "--example-task-model and --example-problem");
  out.push_back({.htn = input.htn, .task_model = input.task_model, .problem = input.problem});
  return out;
}

}  // namespace mend::cli
