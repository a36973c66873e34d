// mend run CELL --scenario S: the executor runs the cell through the scenario's contingencies, taking each
// procedure from the repository or the offline generators, approved by the simulated reviewer (docs/run.md).
#include "cell_arguments.hpp"
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/execute/journal.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/execute/trace.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/output.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/model/number.hpp>
#include <mend/model/text_input.hpp>
#include <mend/report/repository.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/report/text.hpp>
#include <mend/viz/gantt.hpp>
#include <mend/viz/report.hpp>

#include <iostream>
#include <memory>
#include <unistd.h>

namespace mend::cli {
namespace {

struct RunArgs {
  usecase::CellInput input;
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
  usecase::LlmSettings llm;
  std::optional<long long> resume;
};

// A path as the log keeps it: absolute, so that --resume finds the same files from any folder ("-" and
// empty stay as they are).
std::string absolute(const std::string& path) {
  if (path.empty() || path == "-") return path;
  std::error_code ec;
  const auto full = std::filesystem::absolute(path, ec);
  return ec ? path : full.lexically_normal().string();
}

// What a run was started with, as its log's header keeps it: --resume starts the run again the same way.
report::Json args_json(RunArgs a) {
  for (auto& p : a.input.paths) p = absolute(p);
  for (auto* p : {&a.input.htn, &a.input.task_model, &a.input.problem, &a.scenario, &a.events, &a.trace, &a.gantt,
                  &a.report})
    *p = absolute(*p);
  return {{"paths", a.input.paths}, {"htn", a.input.htn}, {"task_model", a.input.task_model},
          {"problem", a.input.problem}, {"scenario", a.scenario}, {"events", a.events}, {"repo", a.repo},
          {"seed", a.seed ? report::Json(*a.seed) : report::Json()}, {"mean_durations", a.mean_durations},
          {"trace", a.trace}, {"gantt", a.gantt}, {"report", a.report}, {"review_median", a.review.median_s},
          {"review_sigma", a.review.sigma}, {"review_cap", a.review.cap_s}, {"review_mode", a.review_mode},
          {"reviewer", a.reviewer}, {"time_limit", a.time_limit}, {"samples", a.samples}, {"json", a.json},
          {"llm_url", a.llm.url}, {"llm_model", a.llm.model}, {"offline", a.llm.offline},
          {"repair_rounds", a.llm.repair_rounds}, {"temperature", a.llm.temperature},
          {"llm_seed", a.llm.seed ? report::Json(*a.llm.seed) : report::Json()}};
}

RunArgs args_from_json(const report::Json& j) {
  RunArgs a;
  a.input.paths = j.at("paths").get<std::vector<std::string>>();
  a.input.htn = j.at("htn").get<std::string>();
  a.input.task_model = j.at("task_model").get<std::string>();
  a.input.problem = j.at("problem").get<std::string>();
  a.scenario = j.at("scenario").get<std::string>();
  a.events = j.at("events").get<std::string>();
  a.repo = j.at("repo").get<std::string>();
  if (!j.at("seed").is_null()) a.seed = j.at("seed").get<std::uint64_t>();
  a.mean_durations = j.at("mean_durations").get<bool>();
  a.trace = j.at("trace").get<std::string>();
  a.gantt = j.at("gantt").get<std::string>();
  a.report = j.at("report").get<std::string>();
  a.review = {j.at("review_median").get<double>(), j.at("review_sigma").get<double>(), j.at("review_cap").get<double>()};
  a.review_mode = j.at("review_mode").get<std::string>();
  a.reviewer = j.at("reviewer").get<std::string>();
  a.time_limit = j.at("time_limit").get<double>();
  a.samples = j.at("samples").get<std::size_t>();
  a.json = j.at("json").get<bool>();
  a.llm.url = j.at("llm_url").get<std::string>();
  a.llm.model = j.at("llm_model").get<std::string>();
  a.llm.offline = j.at("offline").get<bool>();
  a.llm.repair_rounds = j.at("repair_rounds").get<int>();
  a.llm.temperature = j.at("temperature").get<double>();
  if (!j.at("llm_seed").is_null()) a.llm.seed = j.at("llm_seed").get<long long>();
  return a;
}

// A run to resume: its logged arguments, with the output options the resuming command gives instead.
struct Resumed {
  RunArgs args;
  io::Compat compat = io::Compat::strict;
  std::string cell;         // the cell as it was run (native JSON), to check the files still give it
  std::string events_text;  // the scenario or events as read
};

std::expected<Resumed, std::string> resumed_args(const execute::Journal& journal, const RunArgs& given) {
  try {
    const auto header = report::Json::parse(journal.header());
    Resumed r{args_from_json(header.at("args")), io::Compat::strict, header.at("cell").get<std::string>(),
              header.at("events_text").get<std::string>()};
    const auto compat = header.at("compat").get<std::string>();
    for (const auto& [name, value] : usecase::compat_names())
      if (name == compat) r.compat = value;
    if (!given.trace.empty()) r.args.trace = given.trace;
    if (!given.gantt.empty()) r.args.gantt = given.gantt;
    if (!given.report.empty()) r.args.report = given.report;
    if (given.json) r.args.json = true;
    r.args.repo = given.repo;
    return r;
  } catch (const report::Json::exception& e) {
    return std::unexpected("the header of run " + std::to_string(journal.id()) +
                           " cannot be read (written by another version of mend?): " + e.what());
  }
}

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

int run(const RunArgs& given, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  const bool resuming = given.resume.has_value();
  if (resuming && (!given.input.paths.empty() || given.input.three_files() || !given.scenario.empty() || !given.events.empty()))
    return report_usage("run",
                        "--resume takes the cell, the scenario and the options from the run's log: give only --repo "
                        "and, to change where its outputs go, --trace, --gantt, --report or --json",
                        given.json);
  const std::string repo_file = repository_file(given.repo);
  std::optional<repository::Repository> repo;
  auto open_repo = [&]() -> std::optional<int> {
    auto opened = open_repository(given.repo, repository::Repository::Open::existing);
    if (!opened) return report_error(repo_file, opened.error(), given.json);
    repo.emplace(std::move(*opened));
    return std::nullopt;
  };

  // A resumed run is the logged one, started again on the same cell and events.
  std::optional<execute::Journal> journal;
  RunArgs a = given;
  io::Compat compat = global.compat;
  std::string logged_cell;
  std::string events_text;
  if (resuming) {
    if (auto failed = open_repo()) return *failed;
    auto resumed = execute::Journal::resume(*repo, *given.resume);
    if (!resumed) return report_error(repo_file, resumed.error(), given.json);
    journal.emplace(std::move(*resumed));
    auto logged = resumed_args(*journal, given);
    if (!logged) return report_error(repo_file, model::Error{logged.error(), {}, model::ErrorKind::unreadable}, given.json);
    a = std::move(logged->args);
    compat = logged->compat;
    logged_cell = std::move(logged->cell);
    events_text = std::move(logged->events_text);
  }
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return report_usage("run", cells.error().message, a.json);
  auto loaded = usecase::load(cells->front(), compat);
  if (!loaded) return report_error(cells->front().label(), loaded.error(), a.json);
  const model::Cell& cell = loaded->cell;
  if (resuming && io::write_native(cell, io::Syntax::json) != logged_cell)
    return report_error(cells->front().label(),
                        {"the cell is no longer the one run " + std::to_string(*given.resume) +
                             " started with (its files changed since): restore them to resume, or start a new run",
                         {}, model::ErrorKind::invalid},
                        a.json);
  if (!resuming) {
    if (a.scenario.empty() == a.events.empty())
      return report_usage("run", "give the events with --scenario FILE or --events FILE|- (JSON lines), one of them", a.json);
    auto text = model::read_input_text(a.events.empty() ? a.scenario : a.events, io::DocumentLimits{}.max_bytes);
    if (!text) return report_error(a.events.empty() ? a.scenario : a.events, text.error(), a.json);
    events_text = std::move(*text);
  }
  auto scenario = a.events.empty() ? io::scenario_from_text(events_text, a.scenario, cell)
                                   : io::event_lines_from_text(events_text, a.events, cell);
  if (!scenario) return report_error(a.events.empty() ? a.scenario : a.events, scenario.error(), a.json);
  if (!resuming)
    if (auto failed = open_repo()) return *failed;

  execute::RunOptions options;
  options.seed = a.seed.value_or(scenario->seed.value_or(1));
  options.sample_durations = !a.mean_durations;
  options.recover.plan.time_limit_s = a.time_limit;
  options.recover.plan.cancel = interrupt.flag();
  options.recover.validate = usecase::validate_options(global.compat);
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  usecase::GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured) return report_usage("run", configured.error().str(), a.json);
  const generate::Generator& generator = choice.generator(generate::LlmFormat::code, case_based);
  const generate::Generator& instruction_reader = choice.generator(generate::LlmFormat::language, reader);
  announce(choice, "run");
  if (a.review_mode == "terminal" && a.events == "-")
    return report_usage("run", "--review terminal reads the answers from standard input, which --events - takes", a.json);
  const std::string reviewer = reviewer_name(a.reviewer);
  if (a.review_mode == "terminal" && reviewer.empty())
    return report_usage("run", "--review terminal needs the reviewer's name: --reviewer NAME (or $USER)", a.json);
  if (a.review_mode == "terminal")
    if (auto refused = reviewer_problem(a.reviewer)) return report_usage("run", *refused, a.json);
  // With the simulated reviewer the run is a simulation: its approvals serve simulations only, and only it
  // may take those of earlier simulations. A run a person reviews takes only approvals of persons.
  const bool simulated = a.review_mode != "terminal";
  execute::RepositoryPipeline pipeline(
      *repo, generator, instruction_reader,
      {.reviewer = simulated ? execute::simulated_reviewer(a.review, "simulated reviewer", options.seed)
                             : execute::terminal_reviewer(std::cin, std::cerr, reviewer),
       .validate = options.recover.validate,
       .plan = options.recover.plan,
       .use = simulated ? repository::Use::simulation : repository::Use::real,
       .on_approval = [&journal](const execute::Approval& approval) { return journal->record_approval(approval); },
       .cancel = options.recover.plan.cancel});

  // The outputs, refused before the run if one of them would replace an input (the repository, the cell);
  // the trace is opened first, so that a run is logged only when its trace can be written.
  std::vector<std::filesystem::path> inputs(a.input.paths.begin(), a.input.paths.end());
  inputs.insert(inputs.end(), {a.input.htn, a.input.task_model, a.input.problem, a.scenario, a.events, repo_file});
  std::vector<std::filesystem::path> outputs;
  for (const auto* out : {&a.trace, &a.gantt, &a.report})
    if (!out->empty() && *out != "-") outputs.emplace_back(*out);
  if (auto checked = io::check_outputs(outputs, inputs); !checked) return report_error("", checked.error(), a.json);
  std::optional<execute::JsonLinesTrace> trace;
  if (!a.trace.empty()) {
    trace.emplace(a.trace);
    if (auto failed = trace->failure()) return report_error("", {*failed, {}, model::ErrorKind::unwritable}, a.json);
  }

  if (!resuming) {
    const report::Json header{{"args", args_json(a)}, {"compat", usecase::compat_name(compat)},
                              {"cell", io::write_native(cell, io::Syntax::json).value()}, {"events_text", events_text}};
    auto started = execute::Journal::start(*repo, header.dump());
    if (!started) return report_error(repo_file, started.error(), a.json);
    journal.emplace(std::move(*started));
  }
  const std::string resume_command = "mend run --resume " + std::to_string(journal->id()) + " --repo " + repo_file;
  std::cerr << "run " << journal->id() << " is logged in " << repo_file;
  if (resuming)
    std::cerr << "; it resumes: its " << journal->logged_events() << " logged events are replayed first\n";
  else
    std::cerr << "; if it stops, continue it with: " << resume_command << "\n";
  journal->prepare(options);

  // The log sees each event first: it is stored before anything else happens.
  std::vector<execute::Observer*> observers{&*journal};
  execute::ProgressLine progress(std::cerr, isatty(STDERR_FILENO) != 0);
  observers.push_back(&progress);
  if (trace) observers.push_back(&*trace);
  auto result = execute::run(cell, *scenario, journal->procure(pipeline.procure()), options, observers);
  if (!result) return report_error(cells->front().label(), result.error(), a.json);
  if (auto failed = journal->failure()) return report_error(repo_file, {*failed, {}, model::ErrorKind::unreadable}, a.json);
  // A trace cut short is lost data: the run is not finished, so that it can be resumed with another trace.
  if (trace)
    if (auto failed = trace->close())
      return report_error("",
                          {*failed + "; the run stopped at " + model::format_number(result->makespan, 1) +
                               " s and is kept in its log: continue it with " + resume_command + " --trace FILE",
                           {}, model::ErrorKind::unwritable},
                          a.json);
  if (result->interrupted) {
    std::cerr << "run " << journal->id() << " interrupted at " << model::format_number(result->makespan, 1)
              << " s; continue it with: " << resume_command << "\n";
    return Exit::problems;
  }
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
  // Written before the run is marked finished: a run whose chart or report could not be written is resumed
  // to write them elsewhere.
  if (!files.empty())
    if (auto written = io::write_outputs(files, inputs); !written)
      return report_error("",
                          {written.error().message + "; the run is kept in its log: continue it with " +
                               resume_command + " and other output paths",
                           {}, model::ErrorKind::unwritable},
                          a.json);
  if (auto finished = journal->finish(*result); !finished) return report_error(repo_file, finished.error(), a.json);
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
          "waits meanwhile. Each candidate is first checked for plausibility against the cell (added task\n"
          "durations, waits, the re-plan's makespan): the simulated reviewer rejects an implausible one, you see\n"
          "the warnings. The simulated reviewer's approvals are stored as simulated: only simulated runs reuse\n"
          "them; a run reviewed at the terminal and mend recover --from-repo never do.\n"
          "Every event, plan and approval is logged in the repository before it takes effect, so a run that\n"
          "is killed or interrupted (Ctrl-C) continues with --resume N.\n"
          "Progress goes to standard error. Exit codes: 0 every task done, 1 the run stopped (the reason is\n"
          "printed), 2 bad usage or unreadable input.");
      auto a = std::make_shared<RunArgs>();
      add_cell_arguments(app, a->input, usecase::CellCount::one);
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
          ->check(number_option(0, 5))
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
      app.add_option("--resume", a->resume,
                     "Continue run N of the repository's run log after it was killed or interrupted: the same cell "
                     "(its files unchanged), scenario and options; it ends as the uninterrupted run would have")
          ->check(run_number());
      add_llm_options(app, a->llm);
      return [a, &global] { return run(*a, global); };
    },
    74}};

}  // namespace
}  // namespace mend::cli
