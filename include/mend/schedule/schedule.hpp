#pragma once
// A schedule: who does each atomic task and when, with the lower bound that judges it.
// Shared by the planner (src/schedule), the independent checker (src/check) and the writers (src/io).
#include <mend/model/blocking.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mend::schedule {

enum class Status {
  optimal,     // makespan equals the proven lower bound
  feasible,    // a schedule, not proven optimal (time limit or cancelled)
  infeasible,  // no schedule exists (e.g. a cycle through extra precedences)
  none,        // no schedule was found before the limit
};
[[nodiscard]] std::string_view to_string(Status);

struct Assignment {
  model::NodeId task;
  model::AgentId agent;
  double start = 0;
  double end = 0;
  model::TaskStatus origin = model::TaskStatus::pending;  // done/running: taken from the execution state
};

struct Schedule {
  std::vector<Assignment> assignments;  // done and running history first is not required; any order
  std::vector<model::BlockedTask> blocked;  // tasks that cannot be scheduled now (model/blocking.hpp)
  double makespan = 0;
  double lower_bound = 0;
  Status status = Status::none;

  // Relative gap (best - bound) / bound; 0 when the bound is 0.
  [[nodiscard]] double gap() const { return lower_bound > 0 ? (makespan - lower_bound) / lower_bound : 0.0; }
  // Indices into assignments, per agent (indexed by AgentId), ordered by start time.
  [[nodiscard]] std::vector<std::vector<std::size_t>> by_agent(std::size_t agent_count) const;
};

}  // namespace mend::schedule
