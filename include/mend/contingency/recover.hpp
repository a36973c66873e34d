#pragma once
// The whole recovery (docs/contingency.md): split + derived disassembly/redo (prepare.hpp), the procedures
// applied at their planning nodes as one transaction each, and a re-plan from now of everything that is left.
#include <mend/contingency/prepare.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/schedule/planner.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::contingency {

// One contingency and the procedure approved for it.
struct Handling {
  model::Contingency contingency;  // failed must name a cell node; part, when set, a cell part
  procedure::Procedure procedure;
};

struct RecoverOptions {
  schedule::PlanOptions plan;
  procedure::ValidateOptions validate;  // planning_node is set per contingency by recover()
  double nominal_makespan = 0;          // the plan before the contingency; 0 = plan the original cell now
};

struct Recovery {
  model::Cell cell;
  model::ExecutionState state;
  // Added nodes by role, as node paths in `cell`.
  std::vector<std::string> parents;   // composite nodes: the split's and the procedures'
  std::vector<std::string> undo;      // derived disassembly tasks
  std::vector<std::string> redo;      // derived redo tasks
  std::vector<std::string> recovery;  // the procedures' atomic tasks
  std::vector<std::string> undone_originals;  // original task ids, in undo order
  std::vector<std::string> redone_originals;
  std::vector<std::string> notes;
  std::vector<procedure::Diff> diffs;  // one per procedure, in the order applied
  model::Diagnostics warnings;
  schedule::PlanResult plan;
  double nominal_makespan = 0;
  double derived_work_s = 0;  // seconds of undo + redo work (at fastest agents)
  // With several contingencies: the same figure when each is prepared on its own, summed; the combined
  // operation never needs more (docs/contingency.md).
  double separate_derived_work_s = 0;
  [[nodiscard]] double delta() const { return plan.schedule.makespan - nominal_makespan; }
  [[nodiscard]] double delta_percent() const { return nominal_makespan > 0 ? 100.0 * delta() / nominal_makespan : 0.0; }
};

// The nominal plan a recovery is measured against: the cell planned from its start.
[[nodiscard]] std::expected<schedule::PlanResult, model::Error> plan_nominal(const model::Cell& cell,
                                                                             const schedule::PlanOptions& options);

std::expected<Recovery, model::Error> recover(const model::Cell& cell, const model::ExecutionState& state,
                                              const std::vector<Handling>& handlings,
                                              const RecoverOptions& options = {});

}  // namespace mend::contingency
