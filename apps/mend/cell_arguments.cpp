#include "cell_arguments.hpp"

namespace mend::cli {

void add_cell_arguments(CLI::App& app, frontend::CellInput& input, frontend::CellCount count, CellArgument form) {
  const std::string what = "native (.yaml/.yml/.json), the authors' problem description (its HTN and task model "
                           "are read from beside it) or a flexible job-shop (FJSP) text file";
  if (form == CellArgument::option) {
    app.add_option("--cell", input.paths, "The cell file: " + what)->expected(1);
  } else {
    auto* positional =
        app.add_option("CELL", input.paths, (count == frontend::CellCount::many ? "Cell files: " : "Cell file: ") + what);
    if (count == frontend::CellCount::one) positional->expected(0, 1);
  }
  const std::string instead = form == CellArgument::option ? "--cell" : "CELL";
  app.add_option("--htn", input.htn, "The authors' HTN file (with --task-model and --problem, instead of " + instead + ")");
  app.add_option("--task-model", input.task_model, "The authors' task model file");
  app.add_option("--problem", input.problem, "The authors' problem description file");
}

}  // namespace mend::cli
