#pragma once
// Whether a procedure and the recovery it led to have the properties a suite scenario expects (docs/eval.md):
// checked by code on the procedure's operations, on what applying it does to the cell, and on the recovery's
// makespan. Each finding is one sentence that names what is wrong.
//
// An added task is read by meaning: its verb (the first word of its id after `recovery-` and a station
// prefix, or a two-word verb such as `back_off`) is mapped to an action through a lexicon (retract, withdraw,
// back off: retreat; exchange, fit, install: replace; torque, tighten: fasten; ...), and its other words name
// what it acts on: the cell's tasks and parts that share the most words with it (a part by its id and its
// description), else the failed task and its parts. Only what the procedure adds counts: the redo and undo
// mend derives are never a required action.
#include <mend/execute/executor.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/model/suite.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/procedure/validate.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mend::evaluate {

// The action a task id's verb means ("recovery-retract_axle": retreat), or none for a verb the lexicon does
// not know; set_unavailable, reassign and human are never a verb's.
[[nodiscard]] std::optional<model::StepKind> action_of(std::string_view task_id);

// The procedure's findings; empty when it has every property. `state` is the state at detection; the
// procedure is applied to it to see what it blocks.
[[nodiscard]] std::vector<std::string> judge_procedure(const model::SuiteScenario& scenario, const model::Cell& cell,
                                                       const model::ExecutionState& state,
                                                       const procedure::Procedure& procedure,
                                                       const procedure::ValidateOptions& validate = {});

// The recovery's findings: the recovered line cannot end sooner than the plan in force before the
// contingency (`makespan` is when the last task of a complete run ended).
[[nodiscard]] std::vector<std::string> judge_recovery(const execute::HandledContingency& handled, double makespan);

}  // namespace mend::evaluate
