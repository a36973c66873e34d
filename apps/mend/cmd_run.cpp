// mend run CELL --scenario S: the executor runs the cell through the scenario's contingencies, taking each
// procedure from the repository or the offline generators, approved by the simulated reviewer (docs/run.md).
// The run itself is the library's run session (usecase/run_session.hpp); this command reads the options
// into its request, drives it from the terminal and prints its outcome.
#include "cell_arguments.hpp"
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/execute/trace.hpp>
#include <mend/model/number.hpp>
#include <mend/report/repository.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/usecase/run_report.hpp>
#include <mend/usecase/run_session.hpp>

#include <charconv>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace mend::cli {
namespace {

struct RunArgs {
  usecase::CellInput input;
  usecase::RunRequest request;
  std::string review_mode = "simulated";  // simulated | terminal
  std::string repo;
  std::optional<long long> resume;
};

int fail(const usecase::RunFailure& failure, bool json) {
  if (failure.usage) return report_usage("run", failure.error.message, json);
  return report_error(failure.input, failure.error, json);
}

// The request the options give: the one cell named, the review mode, the reviewer (the option, else $USER).
std::expected<usecase::RunRequest, std::string> request_of(const RunArgs& a) {
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return std::unexpected(cells.error().message);
  usecase::RunRequest r = a.request;
  r.cell = cells->front();
  if (r.scenario_file.empty() == r.event_lines_file.empty())
    return std::unexpected("give the events with --scenario FILE or --events FILE|- (JSON lines), one of them");
  if (a.review_mode != "terminal") return r;
  r.review = usecase::ReviewMode::person;
  if (r.event_lines_file == "-")
    return std::unexpected("--review terminal reads the answers from standard input, which --events - takes");
  r.reviewer = reviewer_name(a.request.reviewer);
  if (r.reviewer.empty()) return std::unexpected("--review terminal needs the reviewer's name: --reviewer NAME (or $USER)");
  if (auto refused = reviewer_problem(a.request.reviewer)) return std::unexpected(*refused);
  return r;
}

// The session: a new run of the options' request, or the logged run --resume names.
std::expected<usecase::RunSession, int> open_session(const RunArgs& a, std::optional<repository::Repository>& repo,
                                                     const GlobalOptions& global) {
  const bool json = a.request.outputs.json;
  const std::string repo_file = repository_file(a.repo);
  usecase::RunLog log{nullptr, repo_file, [repo_file](repository::RunId id) {
                        return "mend run --resume " + std::to_string(id) + " --repo " + repo_file;
                      }};
  auto open_repo = [&]() -> std::optional<int> {
    auto opened = open_repository(a.repo, repository::Repository::Open::existing);
    if (!opened) return report_error(repo_file, opened.error(), json);
    log.repo = &repo.emplace(std::move(*opened));
    return std::nullopt;
  };
  if (a.resume) {
    if (auto failed = open_repo()) return std::unexpected(*failed);
    auto session = usecase::RunSession::resume(*a.resume, a.request.outputs, std::move(log));
    if (!session) return std::unexpected(fail(session.error(), json));
    return std::move(*session);
  }
  auto request = request_of(a);
  if (!request) return std::unexpected(report_usage("run", request.error(), json));
  request->compat = global.compat;
  auto inputs = usecase::read_run_inputs(std::move(*request));
  if (!inputs) return std::unexpected(fail(inputs.error(), json));
  if (auto failed = open_repo()) return std::unexpected(*failed);
  auto session = usecase::RunSession::start(std::move(*inputs), std::move(log));
  if (!session) return std::unexpected(fail(session.error(), json));
  return std::move(*session);
}

report::Json handled_json(const execute::HandledContingency& h) {
  report::Json names = report::Json::array();
  for (const auto& c : h.contingencies) names.push_back(report::contingency(c));
  return {{"contingencies", names}, {"detected", h.detected}, {"resumed", h.resumed},
          {"procedures", h.origins}, {"plan_before", h.before.schedule.makespan}, {"plan_after", h.after.schedule.makespan},
          {"undo", h.undo}, {"redo", h.redo}, {"recovery", h.recovery}};
}

int print_outcome_json(const usecase::RunSession& session, const usecase::RunOutcome& outcome, int code) {
  const execute::RunResult& r = outcome.result;
  report::Json handled = report::Json::array();
  for (const auto& h : r.handled) handled.push_back(handled_json(h));
  report::Json robustness = report::Json::array();
  for (const auto& [plan, d] : outcome.spread)
    robustness.push_back({{"plan", plan}, {"samples", d.samples}, {"mean", d.mean}, {"min", d.min}, {"p90", d.p90},
                          {"max", d.max}});
  return print_json({{"ok", r.complete},
                     {"robustness", robustness},
                     {"scenario", session.scenario().name},
                     {"seed", session.seed()},
                     {"nominal_makespan", r.nominal.schedule.makespan},
                     {"makespan", r.makespan},
                     {"tasks_done", r.tasks_done},
                     {"handled", handled},
                     {"stopped", r.stopped},
                     {"diagnostics", report::Json::array()}},
                    code);
}

int print_outcome(const usecase::RunSession& session, const usecase::RunOutcome& outcome, int code) {
  using model::format_number;
  const execute::RunResult& r = outcome.result;
  std::cout << "run of " << session.cell().name << " through scenario '" << session.scenario().name << "' (seed "
            << session.seed() << (session.request().mean_durations ? ", mean durations" : ", sampled durations")
            << ")\n"
            << "  nominal plan " << format_number(r.nominal.schedule.makespan) << " s; the run ended at "
            << format_number(r.makespan, 1) << " s after " << r.tasks_done << " tasks\n";
  for (const auto& h : r.handled) {
    std::cout << "  " << usecase::names_of(h) << " at " << format_number(h.detected, 1) << " s, resumed at "
              << format_number(h.resumed, 1) << " s: plan " << format_number(h.before.schedule.makespan, 1)
              << " s -> " << format_number(h.after.schedule.makespan, 1) << " s (" << h.undo << " undo, " << h.redo
              << " redo, " << h.recovery << " recovery tasks)\n";
    for (const auto& o : h.origins) std::cout << "    procedure: " << o << "\n";
  }
  for (const auto& s : outcome.spread) std::cout << "  " << usecase::spread_text(s) << "\n";
  if (!r.complete) std::cout << "  stopped: " << r.stopped << "\n";
  return code;
}

int run(const RunArgs& given, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  if (given.resume && (!given.input.paths.empty() || given.input.three_files() ||
                       !given.request.scenario_file.empty() || !given.request.event_lines_file.empty()))
    return report_usage("run",
                        "--resume takes the cell, the scenario and the options from the run's log: give only --repo "
                        "and, to change where its outputs go, --trace, --gantt, --report or --json",
                        given.request.outputs.json);
  std::optional<repository::Repository> repo;
  auto session = open_session(given, repo, global);
  if (!session) return session.error();
  if (auto notice = session->offline_notice()) std::cerr << "run: " << *notice << "\n";
  const bool json = session->request().outputs.json;
  std::cerr << "run " << session->id() << " is logged in " << repository_file(given.repo);
  if (session->resumed())
    std::cerr << "; it resumes: its " << session->logged_events() << " logged events are replayed first\n";
  else
    std::cerr << "; if it stops, continue it with: " << session->resume_command() << "\n";
  execute::ProgressLine progress(std::cerr, isatty(STDERR_FILENO) != 0);
  usecase::RunHooks hooks{.observers = {&progress}, .cancel = interrupt.flag()};
  if (session->request().review == usecase::ReviewMode::person)
    hooks.reviewer = execute::terminal_reviewer(std::cin, std::cerr, session->request().reviewer);
  auto outcome = session->run(hooks);
  if (!outcome) return fail(outcome.error(), json);
  if (outcome->result.interrupted) {
    std::cerr << "run " << session->id() << " interrupted at " << model::format_number(outcome->result.makespan, 1)
              << " s; continue it with: " << session->resume_command() << "\n";
    return Exit::problems;
  }
  const int code = outcome->result.complete ? Exit::ok : Exit::problems;
  return json ? print_outcome_json(*session, *outcome, code) : print_outcome(*session, *outcome, code);
}

// --resume N: a run's number as `mend run` printed it when the run started.
CLI::Validator run_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long n = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
        if (ec == std::errc() && end == text.data() + text.size() && n >= 1) return {};
        return "'" + option_text::shown(text) + "' is not a run number: runs are numbered from 1 up, as `mend run` says when it starts one";
      },
      "RUN (1, 2, ...)");
}

constexpr const char* footer =
    "Each contingency takes the repository's approved procedure for it, or the best candidate of the LLM\n"
    "generator when an LLM is configured (code-to-code, language-to-code for an event with an instruction;\n"
    "see mend propose), else of the case-based generator or the instruction reader, stored as proposed and\n"
    "reviewed (--review: the simulated reviewer after a lognormal delay, or you at the terminal); the cell\n"
    "waits meanwhile. Each candidate is first checked for plausibility against the cell (added task\n"
    "durations, waits, the re-plan's makespan): the simulated reviewer rejects an implausible one, you see\n"
    "the warnings. The simulated reviewer's approvals are stored as simulated: only simulated runs reuse\n"
    "them; a run reviewed at the terminal and mend recover --from-repo never do.\n"
    "Every event, plan and approval is logged in the repository before it takes effect, so a run that\n"
    "is killed or interrupted (Ctrl-C) continues with --resume N.\n"
    "Progress goes to standard error. Exit codes: 0 every task done, 1 the run stopped (the reason is\n"
    "printed), 2 bad usage or unreadable input.";

void add_output_options(CLI::App& app, usecase::RunOutputs& out) {
  app.add_option("--trace", out.trace, "Write every event as one JSON object per line to this file");
  app.add_option("--gantt", out.gantt, "Write the run as it happened (actual times) as a Gantt chart (HTML)");
  app.add_option("--report", out.report,
                 "Write the report (HTML): the makespan story, each procedure with its diff and approver, the "
                 "plans before and after each recovery");
}

void add_review_options(CLI::App& app, RunArgs& a) {
  app.add_option("--review", a.review_mode,
                 "Who approves generated procedures: simulated (a stated delay model) or terminal (you, on "
                 "standard input; the cell waits as long as you take)")
      ->check(CLI::IsMember({"simulated", "terminal"}))
      ->capture_default_str();
  add_reviewer_option(app, a.request.reviewer);
  add_retrieval_options(app, a.request.k, a.request.candidates);
  execute::ReviewDelay& delay = a.request.review_delay;
  app.add_option("--review-median", delay.median_s, "Simulated reviewer: median delay, seconds")
      ->check(seconds_option(0.001, 1e6))
      ->capture_default_str();
  app.add_option("--review-sigma", delay.sigma, "Simulated reviewer: log-standard-deviation of the delay")
      ->check(number_option(0, 5))
      ->capture_default_str();
  app.add_option("--review-cap", delay.cap_s, "Simulated reviewer: longest delay, seconds")
      ->check(seconds_option(0, 1e6))
      ->capture_default_str();
}

void add_run_options(CLI::App& app, RunArgs& a) {
  usecase::RunRequest& r = a.request;
  app.add_option("--scenario", r.scenario_file, "Scenario file (docs/run.md)");
  app.add_option("--events", r.event_lines_file,
                 "Instead of --scenario: events as JSON lines, one event object per line (- for standard input, "
                 "read to its end)");
  add_repository_option(app, a.repo);
  app.add_option("--seed", r.seed, "Seed of the sampled durations and review delays (default: the scenario's, else 1)");
  app.add_flag("--mean-durations", r.mean_durations, "Every task takes its mean duration (no sampling)");
  add_output_options(app, r.outputs);
  add_review_options(app, a);
  app.add_option("--time-limit", r.time_limit_s, "Planner time limit per plan, seconds")
      ->check(seconds_option(0, 1e6))
      ->capture_default_str();
  app.add_option("--samples", r.samples,
                 "Also dispatch the nominal plan and each re-plan this many times with sampled durations and "
                 "report the makespan's mean, P90 and max (0: not)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_flag("--json", r.outputs.json, "Print the result as one JSON object");
  app.add_option("--resume", a.resume,
                 "Continue run N of the repository's run log after it was killed or interrupted: the same cell "
                 "(its files unchanged), scenario and options; it ends as the uninterrupted run would have")
      ->check(run_number());
  add_llm_options(app, r.llm);
}

const Registration registration{Command{
    "run",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Run a cell through a scenario's contingencies: execute, detect, recover, re-plan, go on");
      app.footer(footer);
      auto a = std::make_shared<RunArgs>();
      add_cell_arguments(app, a->input, usecase::CellCount::one);
      add_run_options(app, *a);
      return [a, &global] { return run(*a, global); };
    },
    74}};

}  // namespace
}  // namespace mend::cli
