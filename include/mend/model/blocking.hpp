#pragma once
// The blocking rule: which remaining tasks cannot be scheduled from an execution state, and why. The planner
// leaves these out of a schedule and lists them; a procedure's result reports which ones it blocks or frees.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

#include <string>
#include <vector>

namespace mend::model {

struct BlockedTask {
  NodeId task;
  std::string reason;
};

// Per agent of the cell: away with no known return time (an unavailability without `until`), so it gets no
// new work.
[[nodiscard]] std::vector<bool> away_for_good(const Cell& cell, const ExecutionState& state);

// A task that is not done or running is blocked when every agent able to do it (with a duration) is away
// with no return time, or when it must follow a blocked task: the HTN orders that task before it (see
// Cell::precedes) or an extra precedence does (the reason names one, the first in HTN order). A task with no
// capable agent is invalid, not blocked (model::validate says so). In HTN order; linear in the cell's size.
[[nodiscard]] std::vector<BlockedTask> blocked_tasks(const Cell& cell, const ExecutionState& state);

}  // namespace mend::model
