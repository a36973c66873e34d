#pragma once
// Short descriptions that text and JSON reports share, so every front end words them alike.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/schedule/schedule.hpp>

#include <string>
#include <vector>

namespace mend::report {

// "done by arm1, 0-4 s", "running on arm1 since 12 s", "failed on arm1 at 3 s" or "pending".
[[nodiscard]] std::string task_status_text(const model::Cell& cell, const model::ExecutionState& state,
                                           model::NodeId task);
// "3 done, 1 running, 0 failed, 90 pending": the atomic tasks by status.
[[nodiscard]] std::string task_counts_text(const model::Cell& cell, const model::ExecutionState& state);
// Depth of each node (root = 0), indexed by node id, from the cell's pre-order (a parent precedes its children).
[[nodiscard]] std::vector<int> node_depths(const model::Cell& cell, const std::vector<model::NodeId>& preorder);
// One line per change of an applied procedure: "+ path (kind, position N, agent D s)", "+ model task: agent D s",
// "~ agent a: available -> unavailable until T".
[[nodiscard]] std::vector<std::string> diff_lines(const procedure::Diff& diff);
// One line per blocked task: "path: reason".
[[nodiscard]] std::vector<std::string> blocked_text(const model::Cell& cell, const schedule::Schedule& schedule);

}  // namespace mend::report
