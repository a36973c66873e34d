// mend validate CELL...: lists every problem in each cell, with where it is and how to fix it.
#include "cell_options.hpp"

#include <algorithm>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ValidateOptions {
  CellSource source;
  bool json = false;
  bool quiet = false;
};

nlohmann::json cell_report(const std::string& label, const model::Diagnostics& diagnostics, int code) {
  return {{"cell", label},
          {"ok", code == ok},
          {"exit_code", code},
          {"errors", diagnostics.error_count()},
          {"warnings", diagnostics.warning_count()},
          {"diagnostics", to_json(diagnostics)}};
}

int run(const ValidateOptions& o, const GlobalOptions& global) {
  auto refs = cells(o.source, CellArity::many);
  if (!refs) return report_usage("validate", refs.error(), o.json);
  int worst = ok;
  nlohmann::json reports = nlohmann::json::array();
  for (const CellRef& ref : *refs) {
    auto checked = check(ref, o.source, global);
    int code = ok;
    const model::Diagnostics* diagnostics = nullptr;
    if (checked) {
      diagnostics = &checked->diagnostics;
      code = diagnostics->has_errors() ? problems : ok;
    } else {
      diagnostics = &checked.error().details;
      code = exit_code(checked.error());
    }
    worst = std::max(worst, code);
    if (o.json) {
      nlohmann::json r = cell_report(ref.label, *diagnostics, code);
      if (!checked) r["error"] = checked.error().message;
      reports.push_back(std::move(r));
      continue;
    }
    if (!checked) {
      report_error(ref.label, checked.error(), false);
      continue;
    }
    if (!o.quiet) print_diagnostics(std::cout, *diagnostics);
    std::cout << ref.label << ": "
              << (code == ok ? "ok" : std::to_string(diagnostics->error_count()) + " errors") << ", "
              << diagnostics->warning_count() << " warnings\n";
  }
  if (o.json) std::cout << dump({{"ok", worst == ok}, {"exit_code", worst}, {"cells", reports}}) << "\n";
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
      add_cell_options(app, o->source, CellArity::many);
      app.add_flag("--json", o->json, "Print one JSON object: {ok, exit_code, cells: [{cell, ok, errors, warnings, "
                                      "diagnostics: [{severity, code, message, file, line, column, node_path, hint}]}]}");
      app.add_flag("-q,--quiet", o->quiet, "Print only the one-line verdict per cell");
      return [o, &global] { return run(*o, global); };
    },
    10}};

}  // namespace
}  // namespace mend::cli
