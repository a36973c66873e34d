#pragma once
// Lower bounds on the makespan of the remaining work of a cell from an execution state.
// Each is valid on its own; `best` is their maximum. See docs/scheduler.md for the arguments.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

namespace mend::schedule {

struct Bounds {
  double critical_path = 0;    // longest precedence chain (HTN order + extra precedences), fastest agents,
                               // each task no earlier than now / its fixed predecessors
  double agent_load = 0;       // per agent: when it is free + the work only it can do
  double fractional_load = 0;  // work spread over capable agents (integer version per class of identical
                               // tasks: smallest T with sum_a floor((T - free_a) / p_a) >= n)
  double subtree = 0;          // per-subtree bound: independent children's busy times add up,
                               // sequential children's add up, with per-subtree agent loads
  // Flexible cells (tasks several agents can do at different speeds):
  double weighted_load = 0;    // the load relaxation with agent-specific durations: for agent weights w,
                               // sum over tasks of min_a w_a * duration_a fits in sum_a w_a * (time left
                               // to agent a), each task only on agents that can still end it in time
  double energetic = 0;        // the same on time windows between heads and tails, with each task's
                               // mandatory part inside the window
  double one_machine = 0;      // per agent, preemptive one-machine bound (heads, tails) of the tasks
                               // only it can do
  double assignment_load = 0;  // the integer load relaxation: no assignment of the tasks to capable agents
                               // (agent-specific durations) lets every agent's work, from the least head
                               // to the least tail of its tasks, fit the makespan; proven by a capped
                               // depth-first search, upward from the bounds above
  double propagation = 0;      // destructive: the smallest makespan that propagation with shaving does
                               // not refute, searched below a known schedule's makespan; 0: not computed
  double best = 0;             // max of the above
};

// Bounds for the remaining work (pending and failed tasks; running tasks up to their end).
// Tasks that are blocked (only capable agents away with no return) are left out. With `below` (the
// makespan of a known schedule) greater than the others, the propagation bound is searched up to it
// too; it is the costly one (seconds on a few hundred flexible tasks), so it is off by default.
[[nodiscard]] Bounds lower_bounds(const model::Cell& cell, const model::ExecutionState& state, double below = 0);
// Each task at its fastest agent, precedence-only, from an empty state.
[[nodiscard]] double critical_path_length(const model::Cell& cell);

}  // namespace mend::schedule
