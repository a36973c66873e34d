// mend check CELL SCHEDULE: judges a schedule file (mend JSON or CSV, or the authors' allocation YAML)
// with the independent feasibility checker.
#include "cell_arguments.hpp"
#include "output.hpp"

#include <mend/check/check.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/viz/gantt.hpp>

#include <iostream>

namespace mend::cli {
namespace {

struct CheckArgs {
  usecase::CellInput input;
  std::string schedule;
  std::string state;
  std::string gantt;
  bool json = false;
};

int run_check(CheckArgs args, const GlobalOptions& global) {
  // The last positional argument is the schedule (the only one with --htn/--task-model/--problem).
  if (!args.input.paths.empty() && (args.input.paths.size() == 2 || args.input.three_files())) {
    args.schedule = args.input.paths.back();
    args.input.paths.pop_back();
  }
  if (args.schedule.empty()) return report_usage("check", "no SCHEDULE given: mend check CELL SCHEDULE", args.json);
  auto cells = usecase::cells(args.input, usecase::CellCount::one);
  if (!cells) return report_usage("check", cells.error().message, args.json);
  const usecase::CellFiles& files = cells->front();
  auto loaded = usecase::load(files, global.compat);
  if (!loaded) return report_error(files.label(), loaded.error(), args.json);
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
  const int code = found.has_errors() ? Exit::problems : Exit::ok;
  if (!args.gantt.empty()) {
    viz::GanttOptions g;
    g.title = cell.name + " (" + args.schedule + ")";
    g.state = &state;
    if (auto written = write_files({{args.gantt, viz::gantt_html(cell, s, g)}}); !written)
      return report_error(args.gantt, written.error(), args.json);
  }
  if (args.json) return print_json(report::schedule_check(files.label(), args.schedule, *file, found), code);
  print_diagnostics(std::cout, found);
  std::cout << args.schedule << " (" << file->format << "): " << s.assignments.size() << " tasks";
  if (!s.blocked.empty()) std::cout << ", " << s.blocked.size() << " blocked";
  std::cout << ", makespan " << model::format_number(s.makespan) << " s on " << files.label() << ": "
            << (code == Exit::ok ? std::string(check::feasible_verdict)
                                 : std::to_string(found.error_count()) + " violation(s)")
            << "\n";
  return code;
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
      add_cell_arguments(app, args->input, usecase::CellCount::one);
      // CELL and SCHEDULE share the positional slot (CLI11 fills one vector), split in run_check.
      app.get_option("CELL")->expected(0, 2)->description(
          "CELL SCHEDULE: the cell file (native, or the authors' problem description) and the schedule file");
      app.add_option("--state", args->state, "An execution-state file (docs/state-format.md)");
      app.add_option("--gantt", args->gantt, "Also draw the schedule as a self-contained HTML/SVG Gantt chart");
      add_json_flag(app, args->json);
      return [args, &global] { return run_check(*args, global); };
    },
    40}};

}  // namespace
}  // namespace mend::cli
