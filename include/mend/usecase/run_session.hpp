#pragma once
// A run session (docs/run.md): one run of a cell through its events, logged in the repository's run log
// before anything takes effect, and resumable by its number after a crash. The session reads the cell and
// the events, chooses the generators (an LLM, or the offline ones), opens the trace, logs the header (the
// RunRequest), runs the executor with the repository pipeline, writes the chart and the report, and marks
// the run finished. A front end drives it through RunHooks: who reviews, how the clock is paced, events
// from outside, stopping. The command line (`mend run`) and the console (`mend serve`) both run one.
#include <mend/execute/executor.hpp>
#include <mend/repository/repository.hpp>
#include <mend/usecase/run_request.hpp>

#include <atomic>
#include <expected>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mend::usecase {

// Why a session could not start or go on: a request that cannot be used as given (`usage`: the front end
// says what to change), or an input, output or log that failed (`input` names the file; may be empty).
struct RunFailure {
  bool usage = false;
  std::string input;
  model::Error error;
};

// The cell and the events a new run is started on, read and checked against each other.
struct RunInputs {
  RunRequest request;
  model::Cell cell;
  model::Scenario scenario;
  std::string events_text;  // as read, for the log
};

// Reads the request's cell and events. Usage failures: no events or both forms given; input failures name
// the cell's or the events' file.
[[nodiscard]] std::expected<RunInputs, RunFailure> read_run_inputs(RunRequest request);

// Where the run is logged, and how the front end's user continues a run that stopped (for the messages that
// say so): "mend run --resume 4 --repo run.db".
struct RunLog {
  repository::Repository* repo = nullptr;  // must outlive the session
  std::string file;                        // the repository's file, named in failures
  std::function<std::string(repository::RunId)> resume_command;
};

// What a front end does during the run. Each is optional.
struct RunHooks {
  // The reviewer of generated candidates; required with ReviewMode::person (the terminal, the console's
  // inbox). With ReviewMode::simulated it replaces the simulated reviewer when set.
  execute::Reviewer reviewer;
  // Called on each contingency with the cell and the state at its detection, before the pipeline answers
  // (the console previews candidates against them).
  std::function<void(const model::Cell&, const model::ExecutionState&, const model::Contingency&)> on_detection;
  // When the pipeline has no procedure (every candidate rejected, none confident): an expert's instruction
  // for the instruction reader, asked for until one is approved; nothing gives up (the run stops).
  std::function<std::optional<std::string>(const model::Contingency&, const model::Error&)> instruction;
  // Pacing and events from outside, as execute::RunOptions::advance and ::incoming take them (the console's
  // real-time clock, pause, and reported events; an event takes effect at the time it is taken). Each event
  // from outside is logged before it takes effect, and a resumed run gets the logged ones back at the same
  // steps. Neither is called while the run replays its log (it replays at once).
  std::function<std::optional<double>(double now, double next)> advance;
  std::function<std::vector<model::ScenarioEvent>(double now)> incoming;
  std::function<void(const execute::PlanSnapshot&)> on_adopt;  // each plan taken up
  std::function<void(const execute::HandledContingency&)> on_handled;  // each contingency, once re-planned
  // See every event after the log (the progress line, the console's feed).
  std::vector<execute::Observer*> observers;
  // Set to stop the run (Ctrl-C, an operator's stop): it ends interrupted, and is resumable.
  const std::atomic<bool>* cancel = nullptr;
};

// How a plan's makespan spreads under sampled durations (RunRequest::samples).
struct PlanSpread {
  std::string plan;  // "nominal plan", "plan after <contingencies>"
  execute::Distribution distribution;
};

struct RunOutcome {
  execute::RunResult result;
  schedule::Schedule as_run;  // every task with its agent and actual times
  std::vector<PlanSpread> spread;  // the nominal plan, then each re-plan (empty without samples)
};

class RunSession {
 public:
  // A new run of `inputs`: the generators are configured, the outputs checked (none may replace an input:
  // the cell's files, the events, the repository), the trace opened, and the header logged.
  [[nodiscard]] static std::expected<RunSession, RunFailure> start(RunInputs inputs, RunLog log);
  // Run `id` of the log, which did not finish: its logged request, with each output `outputs` names (not
  // empty) in place of the logged one, on the same cell (its files must still give the logged cell) and
  // the logged events. Refused: a finished run, one that another process holds, a header that cannot be read.
  [[nodiscard]] static std::expected<RunSession, RunFailure> resume(repository::RunId id, const RunOutputs& outputs,
                                                                    RunLog log);
  RunSession(RunSession&&) noexcept;
  RunSession& operator=(RunSession&&) noexcept;
  ~RunSession();

  [[nodiscard]] repository::RunId id() const;
  [[nodiscard]] bool resumed() const;
  [[nodiscard]] std::size_t logged_events() const;  // replayed first when resumed
  [[nodiscard]] const RunRequest& request() const;  // paths absolute when resumed
  [[nodiscard]] const model::Cell& cell() const;
  [[nodiscard]] const model::Scenario& scenario() const;
  [[nodiscard]] std::uint64_t seed() const;  // the request's, else the scenario's, else 1
  // Without an LLM (and unless offline was asked for): the sentence naming the offline generators that answer.
  [[nodiscard]] std::optional<std::string> offline_notice() const;
  [[nodiscard]] std::string resume_command() const;

  // Runs to the end (or until stopped): replays the log, then goes on live; writes the chart and the report,
  // then marks the run finished. An interrupted run (RunOutcome::result.interrupted) writes nothing and stays
  // resumable; so does one whose trace, chart or report could not be written (the failure says how to go on).
  // Call once.
  [[nodiscard]] std::expected<RunOutcome, RunFailure> run(const RunHooks& hooks);

 private:
  struct State;
  explicit RunSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace mend::usecase
