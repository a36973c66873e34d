#pragma once
// The executor and cell monitor (docs/run.md): a discrete-event simulation that runs a cell's schedule, each
// agent taking its planned tasks in their planned order as soon as the work before them is done, with task
// durations sampled from the task model (seeded). A scenario's events arrive on the cell clock; on a
// contingency the cell stops starting work, the procedure comes from outside (the pipeline: repository,
// generator, review), the delay that takes passes, and the contingency manager splits, disassembles, applies
// and re-plans from that moment; then the run goes on with the new plan. Observers see every event.
#include <mend/contingency/recover.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/scenario.hpp>
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

#include <cstdint>
#include <expected>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mend::execute {

// What a trace event says happened (docs/run.md lists them); the trace writes each by its name.
enum class TraceKind { start, done, failed, contingency, procedure, replan, agent_back, ignored, end };
// "start", "done", "failed", "contingency", "procedure", "replan", "agent_back", "ignored", "end".
[[nodiscard]] std::string_view to_string(TraceKind kind);
[[nodiscard]] std::optional<TraceKind> parse_trace_kind(std::string_view name);

// One line of the trace.
struct TraceEvent {
  double time = 0;
  TraceKind kind = TraceKind::start;
  std::string task;
  std::string agent;
  std::string detail;
  std::optional<double> makespan;  // replan, end: the plan's (or the run's) makespan
  std::size_t done = 0;            // tasks done so far
  std::size_t total = 0;           // tasks in the current plan, done included
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on(const TraceEvent& event) = 0;
  // An observer that must see every event (the run log) says here why it could not; the run then stops.
  [[nodiscard]] virtual std::optional<std::string> failure() const { return std::nullopt; }
};

// How an approved procedure came about: the repository's approved entry for this very contingency, taken as
// it is; a generator's candidate approved by a reviewer, or changed by the reviewer and approved so; or a
// candidate the instruction reader made of an expert's instruction, approved.
enum class ApprovalRoute { repository, generated, edited, instruction };
// "repository", "generated", "edited", "instruction".
[[nodiscard]] std::string_view to_string(ApprovalRoute route);
[[nodiscard]] std::optional<ApprovalRoute> parse_approval_route(std::string_view name);

// An approved procedure for one contingency, as the pipeline gives it.
struct Approval {
  procedure::Procedure procedure;
  double delay_s = 0;    // generation and review, on the cell clock: the cell waits this long
  std::string origin;    // for people: "approved entry 7 (seed set)", "case-based as entry 17, approved by ..."
  ApprovalRoute route = ApprovalRoute::generated;
};

// Where procedures come from: called with the cell, the state at detection and the contingency (and the
// expert's instruction, when the scenario gives one). An error stops the run: no procedure, nothing applied.
using Procure = std::function<std::expected<Approval, model::Error>(
    const model::Cell& cell, const model::ExecutionState& state, const model::Contingency& contingency,
    const std::string& instruction)>;

// A plan in force: the cell it is for, the state it was planned from, its schedule.
struct PlanSnapshot {
  model::Cell cell;
  model::ExecutionState state;
  schedule::Schedule schedule;
};

struct HandledContingency;

struct RunOptions {
  std::uint64_t seed = 1;               // durations; the same seed gives the same run
  bool sample_durations = true;         // false: every task takes its mean
  contingency::RecoverOptions recover;  // planner options for every plan, validation options
  // A resumed run's plans in the order it made them, taken instead of planning again (journal.hpp).
  std::vector<schedule::Schedule> logged_plans;
  // Called with each plan the run makes beyond those, before the run goes on with it; an error stops the run.
  std::function<std::expected<void, model::Error>(const schedule::Schedule&)> on_plan;
  // Live runs (the console): called before the clock moves from `now` towards `next` (infinite when only an
  // event from outside can move the run on). It may wait, to pace the run in real time or while it is paused,
  // and returns the time reached, at most `next` (earlier when an event came in), or nothing to stop the run
  // as interrupted. Events from outside are asked for at each step and take effect at the current time.
  std::function<std::optional<double>(double now, double next)> advance;
  std::function<std::vector<model::ScenarioEvent>(double now)> incoming;
  // Called with each plan the run takes up (the nominal plan, each re-plan), for views of the plan in force.
  std::function<void(const PlanSnapshot&)> on_adopt;
  // Called with each contingency handled, once its re-plan is in force (for views of the recovered cell).
  std::function<void(const HandledContingency&)> on_handled;
};

// What a node of a run's cell is to the run: one of the cell it started with, the task a contingency failed,
// or added by a recovery: its derived disassembly (undo), the redo of what that undid, or the procedure's
// tasks with the groups that hold them (recovery).
enum class NodeRole { original, failed, undo, redo, recovery };
[[nodiscard]] std::string_view to_string(NodeRole role);
using NodeRoles = std::map<std::string, NodeRole>;  // by node path; a node not listed is original
// The roles in a recovered cell: the nodes the recovery added (undo, redo, the procedures' nodes; their
// composite parents count as recovery) and the failed tasks: those failed at detection (which the recovery
// keeps as history beside their redo copies) and each atomic task a contingency names as failed.
[[nodiscard]] NodeRoles node_roles(const contingency::Recovery& recovery, const model::Cell& detected_cell,
                                   const model::ExecutionState& detected_state,
                                   const std::vector<model::Contingency>& contingencies);

struct HandledContingency {
  std::vector<model::Contingency> contingencies;  // detected together
  double detected = 0;
  double resumed = 0;  // detected + the procedures' delays
  std::vector<std::string> origins;
  std::size_t parents = 0, undo = 0, redo = 0, recovery = 0;  // nodes added, by role
  std::vector<std::string> undone, redone;  // original task ids the recovery undid and redoes
  NodeRoles roles;  // in `after.cell`: the nodes the recovery added and the failed tasks
  std::vector<procedure::Procedure> procedures;  // as approved, one per contingency
  std::vector<procedure::Diff> diffs;            // what each changed, in the order applied
  PlanSnapshot before, after;                    // the plan in force before, and the re-plan
};

struct RunResult {
  model::Cell cell;               // the final cell, recoveries included
  model::ExecutionState state;    // every task's record
  PlanSnapshot nominal;           // the first plan (its makespan uses mean durations)
  double makespan = 0;            // when the last task ended
  std::vector<HandledContingency> handled;
  bool complete = false;          // every task done
  std::string stopped;            // why the run ended early, when it did
  bool interrupted = false;       // stopped by RunOptions::recover.plan.cancel (Ctrl-C): resumable
  std::size_t tasks_done = 0;
};

// Runs the cell from the start through the scenario. Errors are for input that cannot run at all (the first
// plan fails); a run that stops (no procedure, nothing left that can start) is a RunResult with `stopped`.
[[nodiscard]] std::expected<RunResult, model::Error> run(const model::Cell& cell, const model::Scenario& scenario,
                                                         const Procure& procure, const RunOptions& options,
                                                         const std::vector<Observer*>& observers = {});

// One duration drawn from its distribution, as the executor draws it (never below 1 % of the mean).
[[nodiscard]] double sample_duration(const model::Duration& duration, std::mt19937_64& rng);

// How a plan's makespan spreads when its tasks take sampled durations: the plan dispatched as the executor
// does (same allocation and order), `samples` times with seeds seed, seed + 1, ...
struct Distribution {
  std::size_t samples = 0;
  double mean = 0, min = 0, p90 = 0, max = 0;
};
[[nodiscard]] Distribution makespan_distribution(const PlanSnapshot& plan, std::size_t samples, std::uint64_t seed);

// The plan carried out as the executor would with every task at its mean duration: the same agents and the
// same order on each, each task started as soon as it may. For a plan made on other durations, these are
// its times on the cell's own. Empty when some task never starts (an order in which a task waits for one
// queued behind it).
[[nodiscard]] std::optional<schedule::Schedule> dispatched(const PlanSnapshot& plan);

}  // namespace mend::execute
