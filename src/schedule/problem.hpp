#pragma once
// The planner's compiled view of a cell and an execution state: the remaining atomic tasks as
// jobs of a precedence DAG on an integer clock, with agent options and mutual-exclusion groups.
// Internal to src/schedule (bounds, decoder and search share it).
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

#include <cmath>
#include <cstdint>
#include <expected>
#include <functional>
#include <limits>
#include <vector>

namespace mend::schedule::detail {

using Time = std::int64_t;
constexpr Time time_infinity = std::numeric_limits<Time>::max() / 4;
// compile() refuses a problem whose horizon (the latest time of the state plus every task at its slowest
// agent) exceeds this many ticks. Every time the bounds, the decoder and the exact search compute is a
// sum of at most a few such values, so with this margin none of their sums can overflow.
constexpr Time max_horizon = time_infinity / 8;
constexpr std::uint32_t no_job = std::numeric_limits<std::uint32_t>::max();

struct Option {
  std::uint32_t agent = 0;
  Time duration = 0;
};

// Membership of a job in the group of one independent node: jobs of different children exclude
// each other in time, jobs of the same child do not.
struct Membership {
  std::uint32_t group = 0;
  std::uint32_t child = 0;
};

enum class JobKind { task, fixed, milestone };

// A vertex of the DAG. Milestones (zero-length, no agent) stand between consecutive children of a
// sequential node so the order costs O(tasks x depth) edges instead of a quadratic number.
struct Job {
  JobKind kind = JobKind::task;
  model::NodeId node;  // invalid for milestones
  std::vector<Option> options;  // task: usable capabilities, fastest first
  std::vector<Membership> groups;
  std::vector<std::uint32_t> succ;
  std::vector<std::uint32_t> pred;
  Time release = 0;  // earliest start (now for tasks)
  // fixed (running or done) jobs: their place in time
  std::uint32_t fixed_agent = 0;
  Time fixed_start = 0;
  Time fixed_end = 0;
  bool occupies = false;      // running: holds its agent and groups
  bool emit = false;          // reported in the schedule (done with known times, running)
  bool blocked = false;       // cannot be scheduled now (agents away for good, or follows such a task)
  model::TaskStatus origin = model::TaskStatus::pending;

  [[nodiscard]] Time min_duration() const { return options.empty() ? 0 : options.front().duration; }
};

struct AgentWindow {
  std::uint32_t agent = 0;
  Time from = 0;
  Time until = 0;
};

struct Problem {
  double resolution = 1;  // seconds per tick
  Time now = 0;
  std::size_t agent_count = 0;
  std::size_t group_count = 0;
  std::vector<Job> jobs;
  std::vector<std::uint32_t> topo;          // a topological order of all jobs
  std::vector<std::uint32_t> job_of_node;   // node index -> job, no_job if none (composite, blocked)
  std::vector<AgentWindow> windows;         // known unavailability, agents cannot work inside
  std::vector<model::BlockedTask> blocked;
  std::size_t task_count = 0;               // jobs of kind task

  // Divides by the ticks per second when that is a whole number (the usual 1, 10, 100, 1000), so that
  // 29 ticks of 0.1 s give 2.9 (the double nearest 2.9), not 29 * 0.1 = 2.9000000000000004.
  [[nodiscard]] double seconds(Time t) const {
    const double per_second = std::round(1 / resolution);
    return std::abs(per_second * resolution - 1) < 1e-12 ? static_cast<double>(t) / per_second
                                                         : static_cast<double>(t) * resolution;
  }
};

// Builds the problem; the resolution 0 picks the coarsest of 1, 0.1, ..., 0.000001 s that represents
// every duration and time of the input exactly (else 0.000001 s, rounded). Errors name a time or duration
// outside the model's range (model/number.hpp) and a horizon beyond max_horizon ticks.
[[nodiscard]] std::expected<Problem, model::Error> compile(const model::Cell& cell, const model::ExecutionState& state,
                                                           double resolution);

// Lower bounds in ticks (see bounds.hpp for what each means).
struct TickBounds {
  Time critical_path = 0;
  Time agent_load = 0;
  Time fractional_load = 0;
  Time subtree = 0;
  Time weighted_load = 0;
  Time energetic = 0;
  Time one_machine = 0;
  Time assignment_load = 0;
  Time best = 0;
};
// Without `flexible`, the flexible-cell bounds are left at 0 (the planner adds them only when the first
// schedules do not already meet the others).
[[nodiscard]] TickBounds compute_bounds(const model::Cell& cell, const Problem& problem, bool flexible = true);

// The flexible-cell bounds (flexible_bounds.cpp), from heads, tails (tails()) and when each agent is
// free. The weighted load is searched upward from the critical path, the energetic bound from `known`,
// the best bound found before, and the assignment load from the best of those.
struct FlexibleBounds {
  Time weighted_load = 0;
  Time energetic = 0;
  Time one_machine = 0;
  Time assignment_load = 0;
};
[[nodiscard]] FlexibleBounds flexible_bounds(const Problem& problem, const std::vector<Time>& head,
                                             const std::vector<Time>& tail, const std::vector<Time>& agent_free,
                                             Time critical_path, Time known);

// The destructive bound (propagation_bound.cpp): the smallest makespan in [from, below] that
// propagation with shaving does not refute; `below` when it refutes every shorter one (a schedule of
// makespan `below` is then optimal). `from` is a valid bound; stop() is polled between trials.
[[nodiscard]] Time propagation_bound(const Problem& problem, Time from, Time below, const std::function<bool()>& stop);

// Longest path from each job to the end of the DAG, each task at its fastest agent (own duration included).
[[nodiscard]] std::vector<Time> tails(const Problem& problem);

}  // namespace mend::schedule::detail
