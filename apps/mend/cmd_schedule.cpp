// mend schedule CELL: plans every remaining task from an execution state, checks the result with the
// independent checker, prints a summary and writes the requested files (JSON, CSV, authors' YAML, Gantt).
#include "cell_options.hpp"
#include <mend/model/number.hpp>
#include "seconds_option.hpp"
#include "command.hpp"

#include <mend/check/check.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/products.hpp>
#include <mend/viz/gantt.hpp>

#include <atomic>
#include <csignal>
#include <iostream>

namespace mend::cli {
namespace {

struct ScheduleArgs {
  CellSource cell;
  std::string state;
  int products = 0;  // 0 = the cell as it is; N >= 1 = the authors' N-product convention
  double time_limit = 10;
  std::uint64_t seed = 1;
  std::string gantt, csv, allocation, out;
  bool json = false;
  std::size_t show = 12;  // tasks listed per agent in the summary
};

// Ctrl-C stops the search early; the best schedule so far is still reported.
std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }

std::string seconds(double v) { return model::format_number(v) + " s"; }

void print_summary(std::ostream& out, const model::Cell& cell, const model::ExecutionState& state,
                   const schedule::PlanResult& result, const schedule::Bounds& bounds,
                   const model::Diagnostics& checked, std::size_t show) {
  const auto& s = result.schedule;
  const auto& st = result.stats;
  out << "cell " << cell.name << ": " << cell.atomic_tasks().size() << " atomic tasks, " << cell.agents.size()
      << " agents; planned from now = " << seconds(state.now) << "\n";
  out << "status " << schedule::to_string(s.status)
      << (st.exhaustive ? " (proven by the exact search)" : s.status == schedule::Status::optimal ? " (meets the lower bound)" : "")
      << ": makespan " << seconds(s.makespan) << ", lower bound "
      << seconds(s.lower_bound) << ", gap " << model::format_number(100 * s.gap(), 2) << " %\n";
  out << "bounds: critical path " << seconds(bounds.critical_path) << ", agent load " << seconds(bounds.agent_load)
      << ", fractional load " << seconds(bounds.fractional_load) << ", subtree " << seconds(bounds.subtree) << "\n";
  out << "time: first schedule " << model::format_number(st.time_to_first_s, 3) << " s, best "
      << model::format_number(st.time_to_best_s, 3) << " s, total " << model::format_number(st.total_s, 3) << " s; "
      << st.nodes << " search nodes, " << st.improvements << " improvements\n";
  out << "checker: "
      << (checked.has_errors() ? std::to_string(checked.error_count()) + " violation(s) (a planner bug; see above)"
                               : std::string(check::feasible_verdict))
      << "\n";
  auto lists = s.by_agent(cell.agents.size());
  out << "per agent:\n";
  for (std::size_t a = 0; a < lists.size(); ++a) {
    out << "  " << cell.agents[a].name << ":";
    if (lists[a].empty()) out << " (idle)";
    for (std::size_t k = 0; k < lists[a].size() && k < show; ++k) {
      const auto& as = s.assignments[lists[a][k]];
      out << (k ? ", " : " ") << cell.node(as.task).name << " " << model::format_number(as.start) << "-"
          << model::format_number(as.end);
    }
    if (lists[a].size() > show) out << ", ... (" << lists[a].size() - show << " more)";
    out << "\n";
  }
  if (!s.blocked.empty()) {
    out << "blocked (" << s.blocked.size() << "), not scheduled:\n";
    for (const auto& b : s.blocked) out << "  " << cell.path(b.task) << ": " << b.reason << "\n";
  }
}

int run_schedule(const ScheduleArgs& args, const GlobalOptions& global) {
  auto refs = cells(args.cell, CellArity::one);
  if (!refs) return report_usage("schedule", refs.error(), args.json);
  const auto& ref = refs->front();
  auto loaded = load(ref, args.cell, global);
  if (!loaded) return report_error(ref.label, loaded.error(), args.json);
  model::Cell cell = std::move(loaded->cell);
  if (args.products > 0) {
    auto many = schedule::replicate_products(cell, args.products);
    if (!many) return report_usage("schedule", many.error().message, args.json);
    cell = std::move(*many);
  }
  model::ExecutionState state;
  if (!args.state.empty()) {
    auto s = io::read_state(args.state, cell);
    if (!s) return report_error(args.state, s.error(), args.json);
    state = std::move(*s);
  }

  schedule::PlanOptions options;
  options.time_limit_s = args.time_limit;
  options.seed = args.seed;
  options.cancel = &interrupted;
  auto previous = std::signal(SIGINT, on_interrupt);
  auto result = schedule::plan(cell, state, options);
  std::signal(SIGINT, previous);
  if (!result) return report_error(ref.label, result.error(), args.json);
  const auto& s = result->schedule;

  // Every schedule mend prints is judged by the independent checker first.
  const auto checked = check::check_schedule(cell, state, s);
  const auto bounds = schedule::lower_bounds(cell, state);
  const auto& st = result->stats;
  const io::ScheduleFacts facts = {{"time_to_first_s", st.time_to_first_s},
                                   {"time_to_best_s", st.time_to_best_s},
                                   {"total_s", st.total_s},
                                   {"nodes", static_cast<double>(st.nodes)},
                                   {"proven_by_exact_search", st.exhaustive ? 1.0 : 0.0},
                                   {"seed", static_cast<double>(args.seed)},
                                   {"products", static_cast<double>(args.products)},
                                   {"now", state.now},
                                   {"bound_critical_path", bounds.critical_path},
                                   {"bound_agent_load", bounds.agent_load},
                                   {"bound_fractional_load", bounds.fractional_load},
                                   {"bound_subtree", bounds.subtree},
                                   {"checker_errors", static_cast<double>(checked.error_count())}};
  const std::string json = io::write_schedule_json(cell, s, facts);
  std::vector<std::pair<std::string, std::string>> files;
  if (!args.out.empty()) files.emplace_back(args.out, json);
  if (!args.csv.empty()) files.emplace_back(args.csv, io::write_schedule_csv(cell, s));
  if (!args.allocation.empty()) files.emplace_back(args.allocation, io::write_authors_allocation(cell, s));
  if (!args.gantt.empty()) {
    viz::GanttOptions g;
    g.state = &state;
    files.emplace_back(args.gantt, viz::gantt_html(cell, s, g));
  }
  for (const auto& [path, text] : files)
    if (auto written = write_file(path, text); !written) return report_error(path, written.error(), args.json);

  if (checked.has_errors()) print_diagnostics(std::cerr, checked);
  if (args.json)
    std::cout << json;
  else
    print_summary(std::cout, cell, state, *result, bounds, checked, args.show);
  const bool ok = !checked.has_errors() && s.blocked.empty() &&
                  (s.status == schedule::Status::optimal || s.status == schedule::Status::feasible);
  return ok ? Exit::ok : Exit::problems;
}

const Registration registration{Command{
    "schedule",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description(
          "Plan every remaining atomic task of a cell (optimal allocation and schedule, minimum makespan) from an "
          "execution state, check the result with the independent checker and print a summary: status (and how "
          "optimality was proven: the lower bound met, or the exact search on cells of at most 60 tasks), "
          "makespan, lower bound, gap, times, per-agent task lists, blocked tasks.\n"
          "Exit codes: 0 = every task is scheduled (optimal or feasible); 1 = some work is not planned (blocked "
          "tasks, infeasible, no schedule within the limit) or the checker found a violation; the files are still "
          "written; 2 = bad usage or unreadable input.");
      auto args = std::make_shared<ScheduleArgs>();
      add_cell_options(app, args->cell, CellArity::one);
      app.add_option("--state", args->state, "Execution state to plan from (docs/state-format.md); default: start");
      app.add_option("--products", args->products,
                     "Plan N copies of the cell with the authors' convention (ids p1_..pN_, product k before k+1 "
                     "per sub-task); state ids then carry the prefix")
          ->check(CLI::Range(1, 100000));
      app.add_option("--time-limit", args->time_limit, "Seconds of search; the best schedule so far is returned")
          ->check(seconds_option(0, 1e6))
          ->default_val(10);
      app.add_option("--seed", args->seed, "Seed of the search (same seed, same input: same schedule)")->default_val(1);
      app.add_option("-o,--out", args->out, "Write the schedule as mend JSON (docs/schedule-format.md)");
      app.add_option("--csv", args->csv, "Write the schedule as CSV, one row per task");
      app.add_option("--allocation", args->allocation, "Write the authors' allocation YAML");
      app.add_option("--gantt", args->gantt, "Write a self-contained HTML/SVG Gantt chart");
      app.add_option("--show", args->show, "Tasks listed per agent in the summary")->default_val(12);
      app.add_flag("--json", args->json, "Print the schedule as mend JSON instead of the summary");
      return [args, &global] { return run_schedule(*args, global); };
    },
    30}};

}  // namespace
}  // namespace mend::cli
