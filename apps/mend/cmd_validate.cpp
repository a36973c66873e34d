// mend validate CELL...: lists every problem in each cell, with where it is and how to fix it.
#include "cell_arguments.hpp"
#include "output.hpp"

#include <algorithm>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ValidateOptions {
  usecase::CellInput input;
  bool json = false;
  bool quiet = false;
};

int run(const ValidateOptions& o, const GlobalOptions& global) {
  auto cells = usecase::cells(o.input, usecase::CellCount::many);
  if (!cells) return report_usage("validate", cells.error().message, o.json);
  int worst = ok;
  report::Json reports = report::Json::array();
  model::Diagnostics all;  // every cell's, so that the object has the diagnostics array every command has
  for (const usecase::CellFiles& cell : *cells) {
    auto checked = usecase::check(cell, global.compat);
    const model::Diagnostics& found = checked ? checked->diagnostics : checked.error().details;
    const int code = !checked ? exit_code(checked.error()) : found.has_errors() ? problems : ok;
    worst = std::max(worst, code);
    all.append(found);
    if (o.json) {
      report::Json r = report::validation(cell.label(), found);
      r["exit_code"] = code;
      if (!checked) r["error"] = checked.error().message;
      reports.push_back(std::move(r));
      continue;
    }
    if (!checked) {
      report_error(cell.label(), checked.error(), false);
      continue;
    }
    if (!o.quiet) print_diagnostics(std::cout, found);
    std::cout << cell.label() << ": " << (code == ok ? "ok" : std::to_string(found.error_count()) + " errors") << ", "
              << found.warning_count() << " warnings\n";
  }
  if (o.json) return print_json({{"ok", worst == ok}, {"cells", reports}, {"diagnostics", report::diagnostics(all)}}, worst);
  return worst;
}

const Registration registration{Command{
    "validate",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Check cells: list every problem with its place and a fix");
      app.footer(
          "Check cells and list every problem, each with file:line:column and/or the HTN node path and a fix.\n"
          "Exit codes: 0 no errors (warnings allowed), 1 problems found, 2 unreadable input or bad usage.");
      auto o = std::make_shared<ValidateOptions>();
      add_cell_arguments(app, o->input, usecase::CellCount::many);
      add_json_flag(app, o->json, "{ok, cells: [{cell, ok, errors, warnings, diagnostics: [{severity, code, "
                                   "message, file, line, column, node_path, hint}], exit_code}], diagnostics: every "
                                   "cell's, exit_code}");
      app.add_flag("-q,--quiet", o->quiet, "Print only the one-line verdict per cell");
      return [o, &global] { return run(*o, global); };
    },
    10}};

}  // namespace
}  // namespace mend::cli
