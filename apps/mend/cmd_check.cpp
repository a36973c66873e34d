// mend check CELL SCHEDULE: judges a schedule file (mend JSON or CSV, or the authors' allocation YAML)
// with the independent feasibility checker.
#include "cell_options.hpp"
#include "command.hpp"

#include <mend/check/check.hpp>
#include <mend/model/number.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/viz/gantt.hpp>

#include <iostream>

namespace mend::cli {
namespace {

struct CheckArgs {
  CellSource cell;
  std::string schedule;
  std::string state;
  std::string gantt;
  bool json = false;
};

int run_check(CheckArgs args, const GlobalOptions& global) {
  // The last positional argument is the schedule (the only one with --htn/--task-model/--problem).
  if (!args.cell.paths.empty() && (args.cell.paths.size() == 2 || args.cell.three_files())) {
    args.schedule = args.cell.paths.back();
    args.cell.paths.pop_back();
  }
  if (args.schedule.empty()) return report_usage("check", "no SCHEDULE given: mend check CELL SCHEDULE", args.json);
  auto refs = cells(args.cell, CellArity::one);
  if (!refs) return report_usage("check", refs.error(), args.json);
  const auto& ref = refs->front();
  auto loaded = load(ref, args.cell, global);
  if (!loaded) return report_error(ref.label, loaded.error(), args.json);
  const model::Cell& cell = loaded->cell;

  model::ExecutionState state;
  if (!args.state.empty()) {
    auto s = io::read_state(args.state, cell);
    if (!s) return report_error(args.state, s.error(), args.json);
    state = std::move(*s);
  }
  auto file = io::read_schedule(args.schedule, cell);
  if (!file) return report_error(args.schedule, file.error(), args.json);

  check::CheckOptions options;
  options.check_claims = file->has_claims;
  model::Diagnostics found = file->diagnostics;
  found.append(check::check_schedule(cell, state, file->schedule, options));
  const auto& s = file->schedule;
  const bool ok = !found.has_errors();
  if (!args.gantt.empty()) {
    viz::GanttOptions g;
    g.title = cell.name + " (" + args.schedule + ")";
    g.state = &state;
    if (auto written = write_file(args.gantt, viz::gantt_html(cell, s, g)); !written)
      return report_error(args.gantt, written.error(), args.json);
  }
  if (args.json) {
    nlohmann::json j = {{"cell", ref.label},
                        {"schedule", args.schedule},
                        {"format", file->format},
                        {"tasks", s.assignments.size()},
                        {"blocked", s.blocked.size()},
                        {"makespan", s.makespan},
                        {"ok", ok},
                        {"errors", found.error_count()},
                        {"exit_code", ok ? static_cast<int>(Exit::ok) : static_cast<int>(Exit::problems)},
                        {"diagnostics", to_json(found)}};
    std::cout << dump(j) << "\n";
  } else {
    print_diagnostics(std::cout, found);
    std::cout << args.schedule << " (" << file->format << "): " << s.assignments.size() << " tasks";
    if (!s.blocked.empty()) std::cout << ", " << s.blocked.size() << " blocked";
    std::cout << ", makespan " << model::format_number(s.makespan) << " s on " << ref.label << ": "
              << (ok ? std::string(check::feasible_verdict) : std::to_string(found.error_count()) + " violation(s)")
              << "\n";
  }
  return ok ? Exit::ok : Exit::problems;
}

const Registration registration{Command{
    "check",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description(
          "Check a schedule against a cell with the independent feasibility checker: every task once on a capable "
          "agent with its duration, sequential/independent order, no agent overlap, extra precedences, and (with "
          "--state) now, done and running tasks, unavailability and blocked tasks. SCHEDULE is mend's JSON or CSV "
          "or the authors' allocation YAML. Exit 0 feasible, 1 violations found, 2 unreadable input.");
      auto args = std::make_shared<CheckArgs>();
      add_cell_options(app, args->cell, CellArity::one);
      // CELL and SCHEDULE share the positional slot (CLI11 fills one vector), split in run_check.
      app.get_option("CELL")->expected(0, 2)->description(
          "CELL SCHEDULE: the cell file (native, or the authors' problem description) and the schedule file");
      app.add_option("--state", args->state, "An execution-state file (docs/state-format.md)");
      app.add_option("--gantt", args->gantt, "Also draw the schedule as a self-contained HTML/SVG Gantt chart");
      app.add_flag("--json", args->json, "Print the result as one JSON object");
      return [args, &global] { return run_check(*args, global); };
    },
    40}};

}  // namespace
}  // namespace mend::cli
