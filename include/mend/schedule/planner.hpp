#pragma once
// The scheduling engine: plans every remaining atomic task of a cell from an execution state under the
// rules of docs/semantics.md, minimising the makespan, with a lower bound that proves optimality when met.
//
// Time is integral inside the engine: durations and times are multiples of PlanOptions::resolution_s
// (by default the coarsest of 1, 0.1, ..., 0.000001 s that is exact for the input; the authors' files
// use whole seconds), so schedules are exact in that unit.
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

#include <atomic>
#include <cstdint>
#include <expected>
#include <functional>

namespace mend::schedule {

struct PlanOptions {
  double time_limit_s = 10;                     // wall-clock budget; the best schedule so far is returned
  std::uint64_t seed = 1;                       // same seed + same input => same schedule
  const std::atomic<bool>* cancel = nullptr;    // set to true from another thread to stop early
  // Anytime callback, called on each better schedule (with threads > 1: from the search threads, one call
  // at a time).
  std::function<void(const Schedule&)> on_improvement;
  double resolution_s = 0;                      // seconds per tick of the integer clock; 0 = coarsest exact one
  std::uint64_t node_limit = 0;                 // 0 = unlimited; else stop after this many search nodes
                                                // (per search thread)
  // Search threads (1..64). With more than one, each runs from its own seed (derived from `seed`) and
  // every few hundred rounds all of them continue from the best schedule among them; the result is
  // reproducible under a node limit, as with one thread.
  std::uint32_t threads = 1;
  // Take this schedule instead of searching (a resumed run replays the plans it logged, so that a plan cut
  // short by the time limit is the same plan again). It must assign every task to schedule once, to a
  // capable agent; otherwise plan() fails.
  const Schedule* given = nullptr;
};

struct PlanStats {
  double time_to_first_s = 0;  // wall time until the first complete schedule
  double time_to_best_s = 0;   // wall time until the returned schedule was found
  double total_s = 0;          // wall time of the whole call
  std::uint64_t nodes = 0;     // schedule constructions + branch-and-bound nodes
  std::uint64_t improvements = 0;
  bool proven = false;         // best == bound, or the exact search finished
  bool exhaustive = false;     // proven by the exact search (small instances whose bounds are not tight)
  double propagation_bound = 0;  // the destructive bound the search computed between its bound and its
                                 // best schedule (flexible cells of at most 300 tasks); 0: not computed
};

struct PlanResult {
  Schedule schedule;
  PlanStats stats;
};

// Errors (std::unexpected): a cycle through sequential order and extra precedences (names the
// tasks), a pending task with no capable agent or no duration (names the node path), an execution
// state naming tasks that are not atomic. Blocked tasks are not errors: they are listed in
// Schedule::blocked with the reason, and everything else is scheduled.
std::expected<PlanResult, model::Error> plan(const model::Cell& cell, const model::ExecutionState& state,
                                             const PlanOptions& options = {});

}  // namespace mend::schedule
