#pragma once
// Plausibility checks on a candidate procedure before review (docs/review.md, "Plausibility"): a procedure
// can validate and still ask for what no cell would do, such as an 8-hour wait in a cell whose whole plan
// takes 16 minutes. Each figure of the candidate is measured against the cell's own range:
// - an added task's duration (add_node, add_agent_model) against the longest task its agent has in the cell;
// - a wait (a task whose verb is `wait`, an agent kept unavailable until a time) against the cell's nominal
//   makespan;
// - the re-plan's makespan: what is left after the detection against the cell's nominal makespan.
// Reviewers see the findings; automatic approval refuses a candidate that has any.
#include <mend/contingency/recover.hpp>
#include <mend/model/cell.hpp>
#include <mend/procedure/procedure.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mend::contingency {

// How far beyond the cell's own figures a candidate may go. A recovery task is work of the kind the cell
// does: three times the agent's longest task leaves room for a repair that is longer than any step of the
// assembly. A wait is at most one nominal makespan: longer, and doing the whole work again would be as quick.
// After the detection the re-plan may undo all the work done and do it again, which is at most twice the
// nominal makespan.
inline constexpr double task_duration_factor = 3;
inline constexpr double wait_factor = 1;
inline constexpr double remaining_makespan_factor = 2;

// The cell's own ranges.
struct CellRanges {
  std::vector<double> longest_task;  // by agent index: the mean duration of the agent's longest task; 0 = none
  double longest_any = 0;            // the cell's longest task (for an agent with none of its own)
  double nominal_makespan = 0;       // the cell planned from its start
};
[[nodiscard]] CellRanges cell_ranges(const model::Cell& cell, double nominal_makespan);

// One sentence per figure out of range, naming the operation, its figure, the cell's figure and the limit;
// empty when the candidate is plausible. `detected` is the detection time and `replanned_makespan` the makespan
// of the re-plan with the candidate applied; without them (a review outside a run) the waits until a time
// and the re-plan are not checked.
[[nodiscard]] std::vector<std::string> implausibilities(const procedure::Procedure& procedure,
                                                        const model::Cell& cell, const CellRanges& ranges,
                                                        std::optional<double> detected,
                                                        std::optional<double> replanned_makespan);

// The whole check of a candidate for `contingency`: it is re-planned as the recovery would be (with
// `options`; its nominal_makespan is the cell's, planned when 0) and measured against the cell. A candidate
// that cannot be re-planned is a finding too.
[[nodiscard]] std::vector<std::string> check_plausibility(const model::Cell& cell, const model::ExecutionState& state,
                                                          const model::Contingency& contingency,
                                                          const procedure::Procedure& procedure,
                                                          const RecoverOptions& options);

}  // namespace mend::contingency
