#pragma once
// Applies a validated procedure to a cell and its execution state as one transaction: validated completely
// first, then applied to copies; on any error nothing is returned but the error. The result says what
// changed (a structural diff) and which tasks became blocked or unblocked.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/procedure/validate.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::procedure {

struct AddedNode {
  std::string path;  // "root/.../id" in the new cell
  std::string kind;
  std::size_t position = 0;  // index among the parent's children after the whole procedure
  std::optional<std::string> agent;
  std::optional<double> duration;
};

struct AgentModelChange {
  std::string task;
  std::string agent;
  double duration = 0;
};

struct AgentStateChange {
  std::string agent;
  std::string from;
  std::string to;
  std::optional<double> until;
};

struct Diff {
  std::vector<AddedNode> added_nodes;
  std::vector<AgentModelChange> agent_models;  // capabilities given to existing or new tasks
  std::vector<AgentStateChange> agent_states;
  [[nodiscard]] bool empty() const { return added_nodes.empty() && agent_models.empty() && agent_states.empty(); }
};

struct ApplyResult {
  model::Cell cell;
  model::ExecutionState state;
  Diff diff;
  std::vector<std::string> newly_blocked;    // task paths, blocked after but not before (model/blocking.hpp)
  std::vector<std::string> newly_unblocked;  // blocked before, not after
  std::string planning_node;                 // the node planning_node stood for
  model::Diagnostics warnings;
};

// Errors: Error.kind = invalid, details = every validation error (and warnings).
std::expected<ApplyResult, model::Error> apply(const Procedure&, const model::Cell&, const model::ExecutionState&,
                                               const ValidateOptions& = {});

}  // namespace mend::procedure
