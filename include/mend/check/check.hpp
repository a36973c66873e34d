#pragma once
// The independent feasibility checker: judges a schedule against the cell and the execution state by
// the scheduling rules (docs/semantics.md), with its own code (it shares nothing with the planner but the
// data types), so a planner bug cannot hide behind the same mistake in the check.
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

namespace mend::check {

struct CheckOptions {
  // Absolute slack for comparing times (seconds), scaled up for large times.
  double tolerance = 1e-6;
  // Compare makespan, lower bound and status with the schedule's own claims. Off when the schedule
  // comes from a file that does not state them (the authors' allocation YAML).
  bool check_claims = true;
};

// Every violated rule is one error diagnostic whose node_path names the task (or composite node)
// and whose code names the rule:
//   unknown-task, not-atomic, unknown-agent, scheduled-twice, missing-task, not-capable, no-duration,
//   wrong-duration, negative-time, before-now, done-changed, running-changed, agent-overlap,
//   sequential-order, independent-overlap, precedence, unavailable-agent, not-blocked, blocked-scheduled,
//   blocked-missing, makespan, bound-above-makespan, status-optimal.
// Semantics: failed tasks are re-done (scheduled like pending ones); done tasks may be left out of the
// schedule (their recorded interval from the state is used); a running task ends at
// max(start + mean duration, now); tasks listed as blocked must be blocked (every capable agent away with
// no return time, or ordered after such a task) and every blocked task must be listed.
// How a schedule without violations is described to users: the rules in a few words.
inline constexpr const char* feasible_verdict =
    "feasible (HTN order, precedences, one task at a time per agent, durations, availability and the execution "
    "state all hold)";

[[nodiscard]] model::Diagnostics check_schedule(const model::Cell& cell, const model::ExecutionState& state,
                                                const schedule::Schedule& schedule, const CheckOptions& options = {});

}  // namespace mend::check
