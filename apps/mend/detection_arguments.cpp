#include "detection_arguments.hpp"

#include "seconds_option.hpp"

#include <optional>

namespace mend::cli {

void add_detection_options(CLI::App& app, DetectionArgs& a, const std::string& contingency) {
  app.add_option("--contingency", a.contingency, contingency)->required();
  app.add_option("--state", a.state, "Execution state at detection (docs/state-format.md)");
  app.add_option("--at", a.at, "Instead of --state: the detection time; the state is read off the nominal plan")
      ->check(seconds_option(0));
  app.add_option("--nominal", a.nominal,
                 "With --at: the nominal schedule (mend JSON, CSV or the authors' allocation YAML) to read the state "
                 "off; default: mend plans the cell");
  app.add_option("--rules", a.rules,
                 "Rules file adding parts, task parts, stations and disassembly rules to the cell (for cells in the "
                 "authors' format; docs/contingency.md)");
  add_time_limit_option(app, a.time_limit, "Planner time limit in seconds (per re-plan)");
  add_seed_option(app, a.seed);
}

usecase::RecoveryRequest detection_request(const DetectionArgs& a, const usecase::CellFiles& cell, io::Compat compat) {
  return {.cell = cell,
          .compat = compat,
          .rules = a.rules,
          .detection = {.state_file = a.state,
                        .at = a.at >= 0 ? std::optional(a.at) : std::nullopt,
                        .nominal_file = a.nominal},
          .contingency_file = a.contingency,
          .plan = {.time_limit_s = a.time_limit, .seed = a.seed}};
}

}  // namespace mend::cli
