// mend schedule CELL: plans every remaining task from an execution state, checks the result with the
// independent checker, prints a summary and writes the requested files (JSON, CSV, authors' YAML, Gantt).
#include "activity.hpp"
#include "cell_arguments.hpp"
#include "formats.hpp"
#include "interrupt.hpp"
#include "output.hpp"
#include "seconds_option.hpp"

#include <mend/check/check.hpp>
#include <mend/execute/robust.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/report/text.hpp>
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/products.hpp>

#include <iostream>

namespace mend::cli {
namespace {

struct ScheduleArgs {
  usecase::CellInput input;
  std::string state;
  int products = 0;  // 0 = the cell as it is; N >= 1 = the authors' N-product convention
  double time_limit = 10;
  std::uint64_t seed = 1;
  std::uint32_t threads = 1;
  std::string out, format, gantt, csv, allocation;
  bool json = false;
  std::size_t show = 12;  // tasks listed per agent in the summary
  std::size_t robust = 0;  // sampled runs per candidate; 0 = the plan on mean durations
};

std::string seconds(double v) { return model::format_number(v) + " s"; }

std::string spread_text(const execute::Distribution& d) {
  return "mean " + model::format_number(d.mean, 1) + " s, P90 " + model::format_number(d.p90, 1) + " s, max " +
         model::format_number(d.max, 1) + " s";
}

void print_robust(std::ostream& out, const execute::RobustChoice& c, std::size_t samples, std::uint64_t seed) {
  out << "robust: " << c.candidates << " distinct plans from the planner and " << c.moves_tried
      << " local changes tried (" << c.moves_kept << " kept); the choice run " << samples
      << " times on sampled durations (seeds " << seed << ".." << seed + samples - 1 << ")\n";
  out << "  plan on mean durations: makespan " << seconds(c.nominal.schedule.makespan) << "; "
      << spread_text(c.nominal.spread) << "\n";
  out << "  chosen (planned on " << c.chosen.origin << "): makespan " << seconds(c.chosen.schedule.makespan)
      << "; " << spread_text(c.chosen.spread) << "\n";
}


void print_summary(std::ostream& out, const model::Cell& cell, const report::PlanReport& plan, std::size_t show) {
  const auto& s = plan.result.schedule;
  const auto& st = plan.result.stats;
  const auto& bounds = plan.bounds;
  out << "cell " << cell.name << ": " << cell.atomic_tasks().size() << " atomic tasks, " << cell.agents.size()
      << " agents; planned from now = " << seconds(plan.state.now) << "\n";
  if (plan.interrupted) out << "interrupted (Ctrl-C): the search stopped early; the best schedule so far follows\n";
  out << "status " << schedule::to_string(s.status)
      << (st.exhaustive                                   ? " (proven by the exact search)"
          : s.status != schedule::Status::optimal        ? ""
          // The search runs the propagation bound only when the other bounds do not prove its best schedule.
          : bounds.propagation >= s.makespan ? " (proven by propagation: it refutes every shorter makespan)"
              : " (meets the lower bound)")
      << ": makespan " << seconds(s.makespan) << ", lower bound "
      << seconds(s.lower_bound) << ", gap " << model::format_number(100 * s.gap(), 2) << " %\n";
  out << "bounds: critical path " << seconds(bounds.critical_path) << ", agent load " << seconds(bounds.agent_load)
      << ", fractional load " << seconds(bounds.fractional_load) << ", subtree " << seconds(bounds.subtree)
      << ", weighted load " << seconds(bounds.weighted_load) << ", energetic " << seconds(bounds.energetic)
      << ", one machine " << seconds(bounds.one_machine) << ", assignment load " << seconds(bounds.assignment_load);
  if (bounds.propagation > 0) out << ", propagation " << seconds(bounds.propagation);
  out << "\n";
  out << "time: first schedule " << model::format_number(st.time_to_first_s, 3) << " s, best "
      << model::format_number(st.time_to_best_s, 3) << " s, total " << model::format_number(st.total_s, 3) << " s; "
      << st.nodes << " search nodes, " << st.improvements << " improvements\n";
  out << "checker: "
      << (plan.checked.has_errors() ? std::to_string(plan.checked.error_count()) + " violation(s) (a planner bug; see above)"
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
    for (const auto& line : report::blocked_text(cell, s)) out << "  " << line << "\n";
  }
}

// What an out-of-memory report names: the replication for --products is part of planning.
std::string planning_activity(const ScheduleArgs& args, const usecase::CellFiles& files) {
  return "planning '" + files.label() + "'" +
         (args.products > 0 ? " for " + std::to_string(args.products) + " products" : std::string());
}

// The cell (replicated for --products) and the state to plan from; a failure already reported, as its code.
struct Problem {
  model::Cell cell;
  model::ExecutionState state;
};
std::expected<Problem, int> read_problem(const ScheduleArgs& args, const usecase::CellFiles& files,
                                         const GlobalOptions& global) {
  auto loaded = [&] {
    const Activity reading("reading '" + files.label() + "'");
    return usecase::load(files, global.compat);
  }();
  if (!loaded) return std::unexpected(report_error(files.label(), loaded.error(), args.json));
  Problem p{std::move(loaded->cell), {}};
  if (args.products > 0) {
    const Activity planning(planning_activity(args, files));
    auto many = schedule::replicate_products(p.cell, args.products);
    if (!many) return std::unexpected(report_usage("schedule", many.error().message, args.json));
    p.cell = std::move(*many);
  }
  if (!args.state.empty()) {
    auto s = io::read_state(args.state, p.cell);
    if (!s) return std::unexpected(report_error(args.state, s.error(), args.json));
    p.state = std::move(*s);
  }
  return p;
}

// -o, --csv, --allocation and --gantt, all or none.
std::expected<void, model::Error> write_schedule_files(const ScheduleArgs& args, ScheduleFormat out_format,
                                                       const Problem& p, const report::PlanReport& plan,
                                                       const std::string& label) {
  const io::ScheduleFacts facts = report::plan_facts(plan);
  const viz::GanttOptions gantt{.title = {}, .state = &p.state};
  std::vector<std::pair<std::string, ScheduleFormat>> files_out;
  if (!args.out.empty()) files_out.emplace_back(args.out, out_format);
  if (!args.csv.empty()) files_out.emplace_back(args.csv, ScheduleFormat::csv);
  if (!args.allocation.empty()) files_out.emplace_back(args.allocation, ScheduleFormat::allocation);
  if (!args.gantt.empty()) files_out.emplace_back(args.gantt, ScheduleFormat::gantt);
  std::vector<io::OutputFile> outputs;
  for (const auto& [path, format] : files_out) {
    const Activity writing("writing '" + path + "', the schedule of '" + label + "'");
    outputs.push_back({path, schedule_text(format, p.cell, plan.result.schedule, facts, gantt)});
  }
  return write_files(outputs);
}

int print_schedule_json(const ScheduleArgs& args, const model::Cell& cell, const report::PlanReport& plan,
                        const std::optional<execute::RobustChoice>& robust, int code) {
  auto j = report::plan(cell, plan);
  if (robust) {
    auto spread = [](const execute::RobustCandidate& c) {
      return report::Json{{"planned_on", c.origin}, {"makespan", c.schedule.makespan}, {"mean", c.spread.mean},
                          {"p90", c.spread.p90}, {"max", c.spread.max}};
    };
    j["robust"] = {{"samples", args.robust}, {"candidates", robust->candidates},
                   {"nominal", spread(robust->nominal)}, {"chosen", spread(robust->chosen)}};
  }
  return print_json(j, code);
}

int run_schedule(const ScheduleArgs& args, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto cells = usecase::cells(args.input, usecase::CellCount::one);
  if (!cells) return report_usage("schedule", cells.error().message, args.json);
  auto out_format = choose_format(args.format, args.out, schedule_formats(), ScheduleFormat::json);
  if (!out_format) return report_usage("schedule", out_format.error(), args.json);
  const usecase::CellFiles& files = cells->front();
  auto problem = read_problem(args, files, global);
  if (!problem) return problem.error();
  const Activity planning(planning_activity(args, files));
  const model::Cell& cell = problem->cell;
  const model::ExecutionState& state = problem->state;
  const schedule::PlanOptions options{
      .time_limit_s = args.time_limit, .seed = args.seed, .cancel = interrupt.flag(), .threads = args.threads};
  auto result = schedule::plan(cell, state, options);
  if (!result) return report_error(files.label(), result.error(), args.json);
  std::optional<execute::RobustChoice> robust;
  if (args.robust > 0) {
    auto chosen = execute::choose_robust(cell, state, result->schedule, options,
                                         {.samples = args.robust, .seed = args.seed, .time_limit_s = args.time_limit});
    if (!chosen) return report_error(files.label(), chosen.error(), args.json);
    robust = std::move(*chosen);
    result->schedule = robust->chosen.schedule;
  }
  const auto& s = result->schedule;
  // Every schedule mend prints is judged by the independent checker first.
  const auto checked = check::check_schedule(cell, state, s);
  auto bounds = schedule::lower_bounds(cell, state);
  // The planner's own propagation bound (searched below its best schedule), not computed again.
  bounds.propagation = result->stats.propagation_bound;
  bounds.best = std::max(bounds.best, bounds.propagation);
  const report::PlanReport plan{.result = *result, .bounds = bounds, .state = state, .checked = checked,
                                .seed = args.seed, .products = args.products, .interrupted = interrupt.interrupted()};
  if (auto written = write_schedule_files(args, *out_format, *problem, plan, files.label()); !written)
    return report_error(files.label(), written.error(), args.json);
  const Activity printing("printing the schedule of '" + files.label() + "'");
  const int code = report::complete(s, checked) ? Exit::ok : Exit::problems;
  if (args.json) return print_schedule_json(args, cell, plan, robust, code);
  if (checked.has_errors()) print_diagnostics(std::cerr, checked);
  print_summary(std::cout, cell, plan, args.show);
  if (robust) print_robust(std::cout, *robust, args.robust, args.seed);
  return code;
}

const Registration registration{Command{
    "schedule",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description(
          "Plan every remaining atomic task of a cell (optimal allocation and schedule, minimum makespan) from an "
          "execution state, check the result with the independent checker and print a summary: status (and how "
          "optimality was proven: the lower bound met, the exact search on cells of at most 60 tasks, or propagation on cells of at most 300), "
          "makespan, lower bound, gap, times, per-agent task lists, blocked tasks. Ctrl-C stops the search; the "
          "best schedule so far is reported and written, marked as interrupted.\n"
          "Exit codes: 0 = every task is scheduled (optimal or feasible); 1 = some work is not planned (blocked "
          "tasks, infeasible, no schedule within the limit) or the checker found a violation; the files are still "
          "written, except for a plan that would end past 1000000000 s (no reader takes it back): refused, "
          "nothing written; 2 = bad usage or unreadable input.");
      auto args = std::make_shared<ScheduleArgs>();
      add_cell_arguments(app, args->input, usecase::CellCount::one);
      app.add_option("--state", args->state, "Execution state to plan from (docs/state-format.md); default: start");
      app.add_option("--products", args->products,
                     "Plan N copies of the cell with the authors' convention (ids p1_..pN_, product k before k+1 "
                     "per sub-task); state ids then carry the prefix")
          ->check(CLI::Range(1, 100000));
      add_time_limit_option(app, args->time_limit, "Seconds of search; the best schedule so far is returned");
      add_seed_option(app, args->seed);
      app.add_option("--threads", args->threads,
                     "Search threads, each from its own seed, all going on from the best schedule among them every "
                     "few hundred rounds; 2 uses both cores of a two-core machine")
          ->check(CLI::Range(1, 64))
          ->default_val(1);
      app.add_option("-o,--out", args->out,
                     "Write the schedule; its format is --format, else the suffix (.json mend JSON, .csv, .yaml/.yml "
                     "the authors' allocation, .html a Gantt chart), else mend JSON (docs/schedule-format.md)");
      add_format_option(app, args->format, schedule_formats(), "Format of -o: json, csv, allocation or gantt");
      app.add_option("--csv", args->csv, "Also write the schedule as CSV, one row per task");
      app.add_option("--allocation", args->allocation, "Also write the authors' allocation YAML");
      app.add_option("--gantt", args->gantt, "Also write a self-contained HTML/SVG Gantt chart");
      app.add_option("--show", args->show, "Tasks listed per agent in the summary")->default_val(12);
      app.add_option("--robust", args->robust,
                     "Choose, among the plan on mean durations and plans made on pessimistic and on sampled "
                     "durations, the one with the lowest P90 makespan over N runs on sampled durations (the same "
                     "N for every plan); prints mean, P90 and max of the chosen plan and of the plan on means")
          ->check(CLI::Range(1, 100000));
      add_json_flag(app, args->json, "the schedule as mend JSON instead of the summary (diagnostics: the checker's)");
      return [args, &global] { return run_schedule(*args, global); };
    },
    30}};

}  // namespace
}  // namespace mend::cli
