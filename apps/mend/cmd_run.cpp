// mend run CELL --scenario S: the executor runs the cell through the scenario's contingencies, taking each
// procedure from the repository or the offline generators, approved by the simulated reviewer (docs/run.md).
#include "cell_arguments.hpp"
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/execute/pipeline.hpp>
#include <mend/execute/trace.hpp>
#include <mend/frontend/cell_input.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/output.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/model/number.hpp>
#include <mend/report/repository.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/report/text.hpp>
#include <mend/viz/gantt.hpp>
#include <mend/viz/report.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace mend::cli {
namespace {

struct RunArgs {
  frontend::CellInput input;
  std::string scenario;
  std::string events;
  std::string repo;
  std::optional<std::uint64_t> seed;
  bool mean_durations = false;
  std::string trace;
  std::string gantt;
  std::string report;
  execute::ReviewDelay review;
  std::string review_mode = "simulated";
  std::string reviewer;
  double time_limit = 10;
  std::size_t samples = 0;
  bool json = false;
  LlmArgs llm;
};

// The run as it happened, as a schedule: every task with its agent and actual times.
schedule::Schedule executed(const execute::RunResult& r) {
  schedule::Schedule s;
  for (const auto& [task, p] : r.state.tasks)
    if (p.start && p.end) s.assignments.push_back({task, p.agent, *p.start, *p.end, p.status});
  s.makespan = r.makespan;
  s.status = r.complete ? schedule::Status::feasible : schedule::Status::none;
  return s;
}

std::string names_of(const execute::HandledContingency& h) {
  std::string names;
  for (const auto& c : h.contingencies) names += (names.empty() ? "" : " + ") + c.name;
  return names;
}

// The report page: the makespan story, then per contingency its procedure, diff and the plans around it.
std::string spread_text(const std::string& plan, const execute::Distribution& d) {
  using model::format_number;
  return plan + " under sampled durations (" + std::to_string(d.samples) + " runs): mean " + format_number(d.mean, 1) +
         " s, P90 " + format_number(d.p90, 1) + " s, max " + format_number(d.max, 1) + " s";
}

std::string run_report(const model::Cell& cell, const model::Scenario& scenario, std::uint64_t seed,
                       const execute::RunResult& r, const schedule::Schedule& as_run,
                       const std::vector<std::pair<std::string, execute::Distribution>>& spread) {
  using model::format_number;
  viz::RunReport page;
  page.title = cell.name + " run through '" + scenario.name + "' (seed " + std::to_string(seed) + ")";
  page.summary.push_back("nominal plan: " + format_number(r.nominal.schedule.makespan, 1) + " s");
  auto blocked = [](const execute::HandledContingency& h) {
    const std::size_t n = h.after.schedule.blocked.size();
    return n == 0 ? std::string() : " (" + std::to_string(n) + " tasks blocked until an agent returns)";
  };
  for (const auto& h : r.handled)
    page.summary.push_back(names_of(h) + " at " + format_number(h.detected, 1) + " s: the plan went from " +
                           format_number(h.before.schedule.makespan, 1) + " s to " + format_number(h.after.schedule.makespan, 1) + " s" +
                           blocked(h));
  page.summary.push_back(std::string(r.complete ? "every task done at " : "stopped at ") +
                         format_number(r.makespan, 1) + " s, " + std::to_string(r.tasks_done) + " tasks" +
                         (r.complete ? std::string() : ": " + r.stopped));
  for (const auto& [plan, d] : spread) page.summary.push_back(spread_text(plan, d));
  for (const auto& h : r.handled) {
    viz::ReportSection s;
    s.heading = names_of(h) + " at " + format_number(h.detected, 1) + " s";
    for (const auto& c : h.contingencies)
      s.facts.push_back(c.name + ": " + (c.category ? std::string(model::to_string(*c.category)) : "no category") +
                        ", failed " + c.failed + (c.agent.empty() ? "" : ", agent " + c.agent) +
                        (c.part.empty() ? "" : ", part " + c.part) +
                        (c.description.empty() ? "" : " (" + c.description + ")"));
    for (const auto& o : h.origins) s.facts.push_back("procedure: " + o);
    s.facts.push_back("the cell waited " + format_number(h.resumed - h.detected, 1) + " s for it; " +
                      std::to_string(h.undo) + " undo, " + std::to_string(h.redo) + " redo and " +
                      std::to_string(h.recovery) + " recovery tasks");
    s.facts.push_back("plan makespan " + format_number(h.before.schedule.makespan, 1) + " s before, " +
                      format_number(h.after.schedule.makespan, 1) + " s after" + blocked(h));
    s.code = procedure::print_code(h.procedures);
    for (const auto& d : h.diffs)
      for (const auto& line : report::diff_lines(d)) s.diff.push_back(line);
    s.charts.push_back({"the plan before (from " + format_number(h.before.state.now, 1) + " s)", &h.before.cell,
                        &h.before.schedule, &h.before.state});
    s.charts.push_back({"the plan after (from " + format_number(h.resumed, 1) + " s)", &h.after.cell,
                        &h.after.schedule, &h.after.state});
    page.sections.push_back(std::move(s));
  }
  viz::ReportSection end;
  end.heading = "The run as it happened";
  end.charts.push_back({"actual times", &r.cell, &as_run, nullptr});
  page.sections.push_back(std::move(end));
  return viz::report_html(page);
}

report::Json handled_json(const execute::HandledContingency& h) {
  report::Json names = report::Json::array();
  for (const auto& c : h.contingencies) names.push_back(report::contingency(c));
  return {{"contingencies", names}, {"detected", h.detected}, {"resumed", h.resumed},
          {"procedures", h.origins}, {"plan_before", h.before.schedule.makespan}, {"plan_after", h.after.schedule.makespan},
          {"undo", h.undo}, {"redo", h.redo}, {"recovery", h.recovery}};
}

int run(const RunArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto cells = frontend::cells(a.input, frontend::CellCount::one);
  if (!cells) return report_usage("run", cells.error().message, a.json);
  auto loaded = frontend::load(cells->front(), global.compat);
  if (!loaded) return report_error(cells->front().label(), loaded.error(), a.json);
  const model::Cell& cell = loaded->cell;
  if (a.scenario.empty() == a.events.empty())
    return report_usage("run", "give the events with --scenario FILE or --events FILE|- (JSON lines), one of them", a.json);
  auto scenario = a.events.empty() ? io::read_scenario(a.scenario, cell) : io::read_event_lines(a.events, cell);
  if (!scenario) return report_error(a.events.empty() ? a.scenario : a.events, scenario.error(), a.json);
  auto repo = open_repository(a.repo, repository::Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);

  execute::RunOptions options;
  options.seed = a.seed.value_or(scenario->seed.value_or(1));
  options.sample_durations = !a.mean_durations;
  options.recover.plan.time_limit_s = a.time_limit;
  options.recover.plan.cancel = interrupt.flag();
  options.recover.validate = frontend::validate_options(global.compat);
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured) return report_usage("run", configured.error().str(), a.json);
  const generate::Generator& generator = choice.generator(generate::LlmFormat::code, case_based);
  const generate::Generator& instruction_reader = choice.generator(generate::LlmFormat::language, reader);
  choice.announce("run");
  if (a.review_mode == "terminal" && a.events == "-")
    return report_usage("run", "--review terminal reads the answers from standard input, which --events - takes", a.json);
  const std::string reviewer = reviewer_name(a.reviewer);
  if (a.review_mode == "terminal" && reviewer.empty())
    return report_usage("run", "--review terminal needs the reviewer's name: --reviewer NAME (or $USER)", a.json);
  execute::RepositoryPipeline pipeline(
      *repo, generator, instruction_reader,
      {.reviewer = a.review_mode == "terminal" ? execute::terminal_reviewer(std::cin, std::cerr, reviewer)
                                               : execute::simulated_reviewer(a.review, "simulated reviewer", options.seed),
       .validate = options.recover.validate});

  std::vector<execute::Observer*> observers;
  execute::ProgressLine progress(std::cerr, isatty(STDERR_FILENO) != 0);
  observers.push_back(&progress);
  std::ofstream trace_file;
  std::optional<execute::JsonLinesTrace> trace;
  if (!a.trace.empty()) {
    trace_file.open(a.trace);
    if (!trace_file) return report_usage("run", "cannot write the trace to " + a.trace, a.json);
    trace.emplace(trace_file);
    observers.push_back(&*trace);
  }
  auto result = execute::run(cell, *scenario, pipeline.procure(), options, observers);
  if (!result) return report_error(cells->front().label(), result.error(), a.json);
  const int code = result->complete ? Exit::ok : Exit::problems;
  // How each plan's makespan spreads under sampled durations: the nominal plan, then each re-plan.
  std::vector<std::pair<std::string, execute::Distribution>> spread;
  if (a.samples > 0) {
    spread.emplace_back("nominal plan", execute::makespan_distribution(result->nominal, a.samples, options.seed));
    for (const auto& h : result->handled) {
      const std::size_t blocked = h.after.schedule.blocked.size();
      spread.emplace_back("plan after " + names_of(h) +
                              (blocked ? " (without its " + std::to_string(blocked) + " blocked tasks)" : std::string()),
                          execute::makespan_distribution(h.after, a.samples, options.seed));
    }
  }
  std::vector<io::OutputFile> files;
  const schedule::Schedule as_run = executed(*result);
  if (!a.gantt.empty())
    files.push_back({a.gantt, viz::gantt_html(result->cell, as_run,
                                              {.title = cell.name + " as run through '" + scenario->name + "' (seed " +
                                                        std::to_string(options.seed) + ")"})});
  if (!a.report.empty())
    files.push_back({a.report, run_report(cell, *scenario, options.seed, *result, as_run, spread)});
  if (!files.empty()) {
    std::vector<std::filesystem::path> inputs(a.input.paths.begin(), a.input.paths.end());
    inputs.insert(inputs.end(), {a.scenario, a.events, repository_file(a.repo)});
    if (auto written = io::write_outputs(files, inputs); !written)
      return report_error(files.front().path.string(), written.error(), a.json);
  }
  if (a.json) {
    report::Json handled = report::Json::array();
    for (const auto& h : result->handled) handled.push_back(handled_json(h));
    report::Json robustness = report::Json::array();
    for (const auto& [plan, d] : spread)
      robustness.push_back({{"plan", plan}, {"samples", d.samples}, {"mean", d.mean}, {"min", d.min}, {"p90", d.p90},
                            {"max", d.max}});
    return print_json({{"ok", result->complete},
                       {"robustness", robustness},
                       {"scenario", scenario->name},
                       {"seed", options.seed},
                       {"nominal_makespan", result->nominal.schedule.makespan},
                       {"makespan", result->makespan},
                       {"tasks_done", result->tasks_done},
                       {"handled", handled},
                       {"stopped", result->stopped},
                       {"diagnostics", report::Json::array()}},
                      code);
  }
  std::cout << "run of " << cell.name << " through scenario '" << scenario->name << "' (seed " << options.seed
            << (a.mean_durations ? ", mean durations" : ", sampled durations") << ")\n"
            << "  nominal plan " << model::format_number(result->nominal.schedule.makespan) << " s; the run ended at "
            << model::format_number(result->makespan, 1) << " s after " << result->tasks_done << " tasks\n";
  for (const auto& h : result->handled) {
    std::cout << "  " << names_of(h) << " at " << model::format_number(h.detected, 1) << " s, resumed at "
              << model::format_number(h.resumed, 1) << " s: plan " << model::format_number(h.before.schedule.makespan, 1)
              << " s -> " << model::format_number(h.after.schedule.makespan, 1) << " s (" << h.undo << " undo, " << h.redo
              << " redo, " << h.recovery << " recovery tasks)\n";
    for (const auto& o : h.origins) std::cout << "    procedure: " << o << "\n";
  }
  for (const auto& [plan, d] : spread) std::cout << "  " << spread_text(plan, d) << "\n";
  if (!result->complete) std::cout << "  stopped: " << result->stopped << "\n";
  return code;
}

const Registration registration{Command{
    "run",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Run a cell through a scenario's contingencies: execute, detect, recover, re-plan, go on");
      app.footer(
          "Each contingency takes the repository's approved procedure for it, or the best candidate of the LLM\n"
          "generator when an LLM is configured (code-to-code, language-to-code for an event with an instruction;\n"
          "see mend propose), else of the case-based generator or the instruction reader, stored as proposed and\n"
          "reviewed (--review: the simulated reviewer after a lognormal delay, or you at the terminal); the cell\n"
          "waits meanwhile.\n"
          "Progress goes to standard error. Exit codes: 0 every task done, 1 the run stopped (the reason is\n"
          "printed), 2 bad usage or unreadable input.");
      auto a = std::make_shared<RunArgs>();
      add_cell_arguments(app, a->input, frontend::CellCount::one);
      app.add_option("--scenario", a->scenario, "Scenario file (docs/run.md)");
      app.add_option("--events", a->events,
                     "Instead of --scenario: events as JSON lines, one event object per line (- for standard input, "
                     "read to its end)");
      add_repository_option(app, a->repo);
      app.add_option("--seed", a->seed, "Seed of the sampled durations and review delays (default: the scenario's, else 1)");
      app.add_flag("--mean-durations", a->mean_durations, "Every task takes its mean duration (no sampling)");
      app.add_option("--trace", a->trace, "Write every event as one JSON object per line to this file");
      app.add_option("--gantt", a->gantt, "Write the run as it happened (actual times) as a Gantt chart (HTML)");
      app.add_option("--report", a->report,
                     "Write the report (HTML): the makespan story, each procedure with its diff and approver, the "
                     "plans before and after each recovery");
      app.add_option("--review", a->review_mode,
                     "Who approves generated procedures: simulated (a stated delay model) or terminal (you, on "
                     "standard input; the cell waits as long as you take)")
          ->check(CLI::IsMember({"simulated", "terminal"}))
          ->capture_default_str();
      add_reviewer_option(app, a->reviewer);
      app.add_option("--review-median", a->review.median_s, "Simulated reviewer: median delay, seconds")
          ->check(seconds_option(0.001, 1e6))
          ->capture_default_str();
      app.add_option("--review-sigma", a->review.sigma, "Simulated reviewer: log-standard-deviation of the delay")
          ->check(CLI::Range(0.0, 5.0))
          ->capture_default_str();
      app.add_option("--review-cap", a->review.cap_s, "Simulated reviewer: longest delay, seconds")
          ->check(seconds_option(0, 1e6))
          ->capture_default_str();
      app.add_option("--time-limit", a->time_limit, "Planner time limit per plan, seconds")
          ->check(seconds_option(0, 1e6))
          ->capture_default_str();
      app.add_option("--samples", a->samples,
                     "Also dispatch the nominal plan and each re-plan this many times with sampled durations and "
                     "report the makespan's mean, P90 and max (0: not)")
          ->check(CLI::Range(0, 100000))
          ->capture_default_str();
      app.add_flag("--json", a->json, "Print the result as one JSON object");
      add_llm_options(app, a->llm);
      return [a, &global] { return run(*a, global); };
    },
    74}};

}  // namespace
}  // namespace mend::cli
