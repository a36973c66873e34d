#pragma once
// Checks a procedure against the cell (and the execution state) before anything changes. Every message
// names the operation (its line:column, and its 1-based index) and says how to fix it; suspicious but legal
// content (an unknown verb, a wait of almost nothing) gives warnings.
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/procedure.hpp>

#include <expected>
#include <span>
#include <string>

namespace mend::procedure {

struct ValidateOptions {
  std::size_t max_operations = 200;     // a recovery is a short program; more is a runaway generator
  std::size_t max_id_length = 128;
  double max_duration_s = 8 * 3600.0;   // one shift: a longer recovery task is a unit mistake
  // The authors' reading: a node without a duration gets 0 s, reported as a warning (their policies give none).
  bool allow_missing_durations = false;
  // Tasks that take parts between places (is_transport_task) need a human or a mobile agent when the cell
  // says parts travel: it has a mobile agent or at least two stations.
  bool agent_kind_rules = true;
  // The node `planning_node` stands for; empty = the parent of the contingency's failed node if the cell
  // has it, else the HTN root.
  std::string planning_node;
};

// Which cell node planning_node stands for (see ValidateOptions::planning_node).
std::expected<model::NodeId, model::Error> resolve_planning_node(const Procedure&, const model::Cell&,
                                                                 const ValidateOptions& = {});

// Every problem at once. `state` may be null (then done history is not checked).
model::Diagnostics validate(const Procedure&, const model::Cell&, const model::ExecutionState* state,
                            const ValidateOptions& = {});

// The verb of a task id ("recovery-pick_new_screw" -> "pick"), lower case; empty when there is none.
std::string task_verb(std::string_view id);
[[nodiscard]] bool is_known_verb(std::string_view verb);
// Every verb is_known_verb accepts.
[[nodiscard]] std::span<const std::string_view> known_verbs();
// A task that takes a part from one place to another: its verb is transport, carry, bring, deliver or fetch,
// or it reads "move_to..." / "return_to..." ("move_away" is an arm's motion, not a trip).
[[nodiscard]] bool is_transport_task(std::string_view id);

}  // namespace mend::procedure
