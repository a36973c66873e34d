#pragma once
// Plans that hold under random durations (`mend schedule --robust N`, docs/scheduler.md). A plan that is
// optimal on mean durations can be fragile: one late task on a busy agent delays everything behind it. Each
// plan considered is carried out on the cell's own durations, sampled N times from one shared seed (so every
// plan meets the same durations) and dispatched as the executor does; the one with the lowest P90 makespan is
// chosen (ties: the lower makespan on means). The plans considered:
//   - the optimal plan on mean durations, and plans made on pessimistic durations (each task's mean plus k
//     standard deviations) and on sampled ones;
//   - then, from the best of those, a local search: one task moved to another capable agent, or two
//     neighbours on one agent swapped; a change is kept when its P90 over the screening runs is lower.
#include <mend/execute/executor.hpp>
#include <mend/schedule/planner.hpp>

#include <cstddef>
#include <cstdint>
#include <expected>
#include <string>
#include <vector>

namespace mend::execute {

struct RobustOptions {
  std::size_t samples = 200;  // sampled runs per candidate
  std::uint64_t seed = 1;     // the runs' seeds are seed, seed + 1, ...: every candidate meets the same durations
  std::vector<double> pessimism = {0.5, 1, 1.5, 2};  // k: a candidate planned on mean + k standard deviations
  std::size_t sampled_plans = 4;  // candidates planned on one sampled duration per task
  std::size_t moves = 300;        // local-search changes tried (fewer when the time limit comes first)
  std::size_t screening = 100;    // runs per change tried (at most `samples`); the choice is then run `samples` times
  double time_limit_s = 10;       // wall time of the local search
};

struct RobustCandidate {
  std::string origin;          // "mean durations", "mean + 1 sd", "sampled durations 2"
  schedule::Schedule schedule;  // timed on the cell's mean durations
  Distribution spread;
};

struct RobustChoice {
  RobustCandidate nominal;  // the plan on mean durations
  RobustCandidate chosen;   // the lowest P90
  std::size_t candidates = 0;  // distinct plans from the planner (same agents and order counted once)
  std::size_t moves_tried = 0, moves_kept = 0;
};

// `nominal` is the plan made on the cell's mean durations; `plan` is how the other candidates are planned
// (each gets the same time limit). Errors: a candidate cannot be planned.
[[nodiscard]] std::expected<RobustChoice, model::Error> choose_robust(const model::Cell& cell,
                                                                      const model::ExecutionState& state,
                                                                      const schedule::Schedule& nominal,
                                                                      const schedule::PlanOptions& plan,
                                                                      const RobustOptions& options = {});

}  // namespace mend::execute
