#include <mend/usecase/run_session.hpp>

#include <mend/execute/journal.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/execute/trace.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/document.hpp>
#include <mend/io/output.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/model/number.hpp>
#include <mend/model/text_input.hpp>
#include <mend/report/json.hpp>
#include <mend/report/repository.hpp>
#include <mend/usecase/run_report.hpp>
#include <mend/viz/gantt.hpp>

#include <filesystem>
#include <limits>

namespace mend::usecase {
namespace {

RunFailure usage(std::string message) {
  return {true, {}, {std::move(message), {}, model::ErrorKind::unreadable}};
}

RunFailure failure(std::string input, std::string message, model::ErrorKind kind) {
  return {false, std::move(input), {std::move(message), {}, kind}};
}

std::expected<model::Scenario, model::Error> events_of(const RunRequest& r, const std::string& text,
                                                       const model::Cell& cell) {
  return r.event_lines_file.empty() ? io::scenario_from_text(text, r.scenario_file, cell)
                                    : io::event_lines_from_text(text, r.event_lines_file, cell);
}

std::expected<io::LoadedCell, RunFailure> load_cell(const RunRequest& r) {
  auto loaded = load(r.cell, r.compat);
  if (!loaded) return std::unexpected(RunFailure{false, r.cell.label(), loaded.error()});
  return std::move(*loaded);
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

// How each plan's makespan spreads under sampled durations: the nominal plan, then each re-plan.
std::vector<PlanSpread> spread_of(const execute::RunResult& r, std::size_t samples, std::uint64_t seed) {
  std::vector<PlanSpread> spread;
  if (samples == 0) return spread;
  spread.push_back({"nominal plan", execute::makespan_distribution(r.nominal, samples, seed)});
  for (const auto& h : r.handled) {
    const std::size_t blocked = h.after.schedule.blocked.size();
    spread.push_back({"plan after " + names_of(h) +
                          (blocked ? " (without its " + std::to_string(blocked) + " blocked tasks)" : std::string()),
                      execute::makespan_distribution(h.after, samples, seed)});
  }
  return spread;
}

// Events from outside the run (RunHooks::incoming): each is logged before it takes effect, with its time
// and which of the executor's calls at that time took it; a resumed run stops its clock at each logged time
// and gets the logged events back at the same calls, without pacing, so it replays as it ran. The events are
// read back against the plan in force then, as they were checked when they came.
class OutsideEvents {
 public:
  OutsideEvents(execute::Journal& journal, const RunHooks& hooks) : journal_(journal), hooks_(hooks) {
    for (const auto& body : journal.logged_injections()) {
      const auto j = report::Json::parse(body, nullptr, false);
      if (j.is_discarded() || !j.is_object() || !j.contains("at") || !j["at"].is_number() || !j.contains("call") ||
          !j["call"].is_number_unsigned() || !j.contains("event"))
        failure_ = "a logged event from outside the run cannot be read (written by another version of mend?)";
      else
        logged_.push_back({j["at"].get<double>(), j["call"].get<std::size_t>(), j["event"].dump()});
    }
  }
  [[nodiscard]] bool needed() const { return hooks_.incoming || !logged_.empty(); }
  [[nodiscard]] const std::optional<std::string>& failure() const { return failure_; }
  void adopt(const execute::PlanSnapshot& plan) { cell_ = &plan.cell; }

  std::vector<model::ScenarioEvent> incoming(double now) {
    if (now != now_) now_ = now, calls_ = 0;
    const std::size_t call = calls_++;
    std::vector<model::ScenarioEvent> out;
    for (; next_ < logged_.size() && due(logged_[next_], now, call) && !failure_; ++next_) {
      auto read = io::event_lines_from_text(logged_[next_].event, "the run log", *cell_);
      if (!read || read->events.size() != 1)
        failure_ = "a logged event from outside the run no longer reads against the cell: " +
                   (read ? std::string("not one event") : read.error().str());
      else
        out.push_back(std::move(read->events.front()));
    }
    if (failure_ || next_ < logged_.size() || journal_.replaying() || !hooks_.incoming) return out;
    for (auto& event : hooks_.incoming(now)) {
      event.at = now;
      const report::Json record{{"at", now}, {"call", call}, {"event", report::Json::parse(event_line(event))}};
      if (auto logged = journal_.record_injection(record.dump()); !logged) {
        failure_ = "the run log could not be written, so the run stopped: " + logged.error().str();
        return {};
      }
      out.push_back(std::move(event));
    }
    return out;
  }

  // Replayed steps go on at once, up to the next logged event from outside; live ones as the front end paces.
  std::optional<double> advance(double now, double next) {
    if (failure_) return std::nullopt;
    if (next_ < logged_.size()) return std::min(next, logged_[next_].at);
    if (journal_.replaying()) return next;
    if (hooks_.advance) return hooks_.advance(now, next);
    // Nothing paces the run: one that would wait for an event from outside stops here (resumable).
    if (next == std::numeric_limits<double>::infinity()) return std::nullopt;
    return next;
  }

 private:
  struct Logged {
    double at;
    std::size_t call;  // of the calls at `at`, from 0
    std::string event;
  };
  static bool due(const Logged& l, double now, std::size_t call) { return now > l.at || (now == l.at && call >= l.call); }

  static std::string event_line(const model::ScenarioEvent& e) {
    report::Json j{{"at", e.at}};
    if (!e.contingencies.empty()) {
      report::Json all = report::Json::array();
      for (const auto& c : e.contingencies) all.push_back(report::contingency(c));
      j["contingencies"] = std::move(all);
    }
    if (!e.instruction.empty()) j["instruction"] = e.instruction;
    if (!e.agent_back.empty()) j["agent_back"] = e.agent_back;
    return j.dump();
  }

  execute::Journal& journal_;
  const RunHooks& hooks_;
  std::vector<Logged> logged_;
  std::size_t next_ = 0, calls_ = 0;
  double now_ = -1;
  const model::Cell* cell_ = nullptr;
  std::optional<std::string> failure_;
};

}  // namespace

std::expected<RunInputs, RunFailure> read_run_inputs(RunRequest request) {
  auto loaded = load_cell(request);
  if (!loaded) return std::unexpected(loaded.error());
  if (request.scenario_file.empty() == request.event_lines_file.empty())
    return std::unexpected(
        usage("give the events as a scenario file or as JSON lines, one of them"));
  const std::string& file = request.events_file();
  auto text = model::read_input_text(file, io::DocumentLimits{}.max_bytes);
  if (!text) return std::unexpected(RunFailure{false, file, text.error()});
  auto scenario = events_of(request, *text, loaded->cell);
  if (!scenario) return std::unexpected(RunFailure{false, file, scenario.error()});
  return RunInputs{std::move(request), std::move(loaded->cell), std::move(*scenario), std::move(*text)};
}

struct RunSession::State {
  State(RunInputs i, RunLog l, std::optional<execute::Journal> j)
      : inputs(std::move(i)), log(std::move(l)), journal(std::move(j)), resumed(journal.has_value()) {}

  RunInputs inputs;
  RunLog log;
  std::optional<execute::Journal> journal;
  bool resumed = false;
  GeneratorChoice choice;
  generate::CaseBasedGenerator case_based;
  generate::InstructionReader reader;
  // The choice's: an LLM generator of each format with the offline one as its fallback, or the offline one.
  const generate::Generator* generator = nullptr;
  const generate::Generator* instruction_reader = nullptr;
  std::optional<execute::JsonLinesTrace> trace;
  bool ran = false;

  [[nodiscard]] std::uint64_t seed() const {
    return inputs.request.seed.value_or(inputs.scenario.seed.value_or(1));
  }
  [[nodiscard]] std::string resume_command() const {
    return log.resume_command ? log.resume_command(journal->id()) : "resuming run " + std::to_string(journal->id());
  }
  // What the run reads: none of its outputs may replace one.
  [[nodiscard]] std::vector<std::filesystem::path> read_files() const {
    const RunRequest& r = inputs.request;
    return {r.cell.path, r.cell.htn, r.cell.task_model, r.cell.problem, r.scenario_file, r.event_lines_file, log.file};
  }

  // Before anything is logged: the generators, the outputs, the trace (a run is logged only when its trace
  // can be written).
  std::expected<void, RunFailure> prepare() {
    if (auto configured = choice.configure(inputs.request.llm); !configured)
      return std::unexpected(usage(configured.error().str()));
    generator = &choice.generator(generate::LlmFormat::code, case_based);
    instruction_reader = &choice.generator(generate::LlmFormat::language, reader);
    const RunOutputs& out = inputs.request.outputs;
    std::vector<std::filesystem::path> outputs;
    for (const auto* file : {&out.trace, &out.gantt, &out.report})
      if (!file->empty() && *file != "-") outputs.emplace_back(*file);
    if (auto checked = io::check_outputs(outputs, read_files()); !checked)
      return std::unexpected(RunFailure{false, {}, checked.error()});
    if (!out.trace.empty()) {
      trace.emplace(out.trace);
      if (auto failed = trace->failure()) return std::unexpected(failure({}, *failed, model::ErrorKind::unwritable));
    }
    return {};
  }

  [[nodiscard]] execute::RunOptions run_options(const RunHooks& hooks, OutsideEvents& outside) const;
  [[nodiscard]] execute::PipelineOptions pipeline_options(const RunHooks& hooks, const execute::RunOptions& options);
  std::expected<RunOutcome, RunFailure> run(const RunHooks& hooks);
  // After the executor: the trace closed, the spread, the chart and report written, the log finished.
  std::expected<RunOutcome, RunFailure> conclude(execute::RunResult result);
  std::expected<void, RunFailure> write_outputs(const RunOutcome& outcome);
};

std::expected<RunSession, RunFailure> RunSession::start(RunInputs inputs, RunLog log) {
  auto state = std::make_unique<State>(std::move(inputs), std::move(log), std::nullopt);
  if (auto prepared = state->prepare(); !prepared) return std::unexpected(prepared.error());
  const RunLogHeader header{with_absolute_paths(state->inputs.request),
                            io::write_native(state->inputs.cell, io::Syntax::json).value(), state->inputs.events_text};
  auto started = execute::Journal::start(*state->log.repo, write_header(header));
  if (!started) return std::unexpected(RunFailure{false, state->log.file, started.error()});
  state->journal.emplace(std::move(*started));
  return RunSession(std::move(state));
}

std::expected<RunSession, RunFailure> RunSession::resume(repository::RunId id, const RunOutputs& outputs,
                                                         RunLog log) {
  auto journal = execute::Journal::resume(*log.repo, id);
  if (!journal) return std::unexpected(RunFailure{false, log.file, journal.error()});
  auto header = read_header(journal->header());
  if (!header)
    return std::unexpected(failure(log.file, "the header of run " + std::to_string(id) + " " + header.error().message,
                                   model::ErrorKind::unreadable));
  RunRequest& request = header->request;
  for (auto [given, logged] : {std::pair{&outputs.trace, &request.outputs.trace},
                               std::pair{&outputs.gantt, &request.outputs.gantt},
                               std::pair{&outputs.report, &request.outputs.report}})
    if (!given->empty()) *logged = *given;
  request.outputs.json = request.outputs.json || outputs.json;
  auto loaded = load_cell(request);
  if (!loaded) return std::unexpected(loaded.error());
  if (io::write_native(loaded->cell, io::Syntax::json) != header->cell)
    return std::unexpected(failure(request.cell.label(),
                                   "the cell is no longer the one run " + std::to_string(id) +
                                       " started with (its files changed since): restore them to resume, or start a "
                                       "new run",
                                   model::ErrorKind::invalid));
  auto scenario = events_of(request, header->events_text, loaded->cell);
  if (!scenario) return std::unexpected(RunFailure{false, request.events_file(), scenario.error()});
  auto state = std::make_unique<State>(
      RunInputs{std::move(request), std::move(loaded->cell), std::move(*scenario), std::move(header->events_text)},
      std::move(log), std::move(*journal));
  if (auto prepared = state->prepare(); !prepared) return std::unexpected(prepared.error());
  return RunSession(std::move(state));
}

execute::RunOptions RunSession::State::run_options(const RunHooks& hooks, OutsideEvents& outside) const {
  const RunRequest& r = inputs.request;
  execute::RunOptions options;
  options.seed = seed();
  options.sample_durations = !r.mean_durations;
  options.recover.plan.time_limit_s = r.time_limit_s;
  options.recover.plan.cancel = hooks.cancel;
  options.recover.validate = validate_options(r.compat);
  if (outside.needed()) {
    options.incoming = [&outside](double now) { return outside.incoming(now); };
    options.advance = [&outside](double now, double next) { return outside.advance(now, next); };
  } else {
    options.advance = hooks.advance;
  }
  options.on_adopt = [&outside, &hooks](const execute::PlanSnapshot& plan) {
    outside.adopt(plan);
    if (hooks.on_adopt) hooks.on_adopt(plan);
  };
  options.on_handled = hooks.on_handled;
  return options;
}

execute::PipelineOptions RunSession::State::pipeline_options(const RunHooks& hooks,
                                                             const execute::RunOptions& options) {
  const RunRequest& r = inputs.request;
  // With the simulated reviewer the run is a simulation: its approvals serve simulations only, and only it
  // may take those of earlier simulations. A run a person reviews takes only approvals of persons.
  const bool simulated = r.review == ReviewMode::simulated;
  return {.k = r.k,
          .candidates = r.candidates,
          .reviewer = hooks.reviewer ? hooks.reviewer
                                     : execute::simulated_reviewer(r.review_delay, "simulated reviewer", options.seed),
          .validate = options.recover.validate,
          .plan = options.recover.plan,
          .use = simulated ? repository::Use::simulation : repository::Use::real,
          .on_approval = [this](const execute::Approval& approval) { return journal->record_approval(approval); },
          .cancel = hooks.cancel};
}

std::expected<RunOutcome, RunFailure> RunSession::State::run(const RunHooks& hooks) {
  if (inputs.request.review == ReviewMode::person && !hooks.reviewer)
    return std::unexpected(usage("a run reviewed by a person needs the front end's reviewer"));
  if (ran) return std::unexpected(usage("a session runs once; resume the run in a new session"));
  ran = true;
  OutsideEvents outside(*journal, hooks);
  execute::RunOptions options = run_options(hooks, outside);
  execute::RepositoryPipeline pipeline(*log.repo, *generator, *instruction_reader, pipeline_options(hooks, options));
  const execute::Procure answer = [&](const model::Cell& cell, const model::ExecutionState& state,
                                      const model::Contingency& contingency, const std::string& instruction) {
    if (hooks.on_detection) hooks.on_detection(cell, state, contingency);
    auto approval = pipeline(cell, state, contingency, instruction);
    while (!approval && hooks.instruction && !(hooks.cancel && hooks.cancel->load())) {
      const auto written = hooks.instruction(contingency, approval.error());
      if (!written) break;
      approval = pipeline(cell, state, contingency, *written);
    }
    return approval;
  };
  journal->prepare(options);
  // The log sees each event first: it is stored before anything else happens.
  std::vector<execute::Observer*> observers{&*journal};
  observers.insert(observers.end(), hooks.observers.begin(), hooks.observers.end());
  if (trace) observers.push_back(&*trace);
  auto result = execute::run(inputs.cell, inputs.scenario, journal->procure(answer), options, observers);
  if (!result) return std::unexpected(RunFailure{false, inputs.request.cell.label(), result.error()});
  if (auto failed = journal->failure()) return std::unexpected(failure(log.file, *failed, model::ErrorKind::unreadable));
  if (auto failed = outside.failure()) return std::unexpected(failure(log.file, *failed, model::ErrorKind::unreadable));
  return conclude(std::move(*result));
}

std::expected<RunOutcome, RunFailure> RunSession::State::conclude(execute::RunResult result) {
  // A trace cut short is lost data: the run is not finished, so that it can be resumed with another trace.
  if (trace)
    if (auto failed = trace->close())
      return std::unexpected(failure({},
                                     *failed + "; the run stopped at " + model::format_number(result.makespan, 1) +
                                         " s and is kept in its log: continue it with " + resume_command() +
                                         " --trace FILE",
                                     model::ErrorKind::unwritable));
  RunOutcome outcome{std::move(result), {}, {}};
  if (outcome.result.interrupted) return outcome;
  outcome.spread = spread_of(outcome.result, inputs.request.samples, seed());
  outcome.as_run = executed(outcome.result);
  if (auto written = write_outputs(outcome); !written) return std::unexpected(written.error());
  if (auto finished = journal->finish(outcome.result); !finished)
    return std::unexpected(RunFailure{false, log.file, finished.error()});
  return outcome;
}

// Written before the run is marked finished: a run whose chart or report could not be written is resumed
// to write them elsewhere.
std::expected<void, RunFailure> RunSession::State::write_outputs(const RunOutcome& outcome) {
  const RunOutputs& out = inputs.request.outputs;
  std::vector<io::OutputFile> files;
  const std::string seed_text = std::to_string(seed());
  if (!out.gantt.empty())
    files.push_back({out.gantt, viz::gantt_html(outcome.result.cell, outcome.as_run,
                                                {.title = inputs.cell.name + " as run through '" +
                                                          inputs.scenario.name + "' (seed " + seed_text + ")"})});
  if (!out.report.empty())
    files.push_back({out.report, run_report_html(inputs.cell, inputs.scenario, seed(), outcome)});
  if (files.empty()) return {};
  if (auto written = io::write_outputs(files, read_files()); !written)
    return std::unexpected(failure({},
                                   written.error().message + "; the run is kept in its log: continue it with " +
                                       resume_command() + " and other output paths",
                                   model::ErrorKind::unwritable));
  return {};
}

RunSession::RunSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
RunSession::RunSession(RunSession&&) noexcept = default;
RunSession& RunSession::operator=(RunSession&&) noexcept = default;
RunSession::~RunSession() = default;

repository::RunId RunSession::id() const { return state_->journal->id(); }
bool RunSession::resumed() const { return state_->resumed; }
std::size_t RunSession::logged_events() const { return state_->journal->logged_events(); }
const RunRequest& RunSession::request() const { return state_->inputs.request; }
const model::Cell& RunSession::cell() const { return state_->inputs.cell; }
const model::Scenario& RunSession::scenario() const { return state_->inputs.scenario; }
std::uint64_t RunSession::seed() const { return state_->seed(); }
std::optional<std::string> RunSession::offline_notice() const { return state_->choice.offline_notice(); }
std::string RunSession::resume_command() const { return state_->resume_command(); }

std::expected<RunOutcome, RunFailure> RunSession::run(const RunHooks& hooks) { return state_->run(hooks); }

}  // namespace mend::usecase
