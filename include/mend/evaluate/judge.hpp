#pragma once
// Whether a procedure and the recovery it led to have the properties a suite scenario expects (docs/eval.md):
// checked by code on the procedure's operations, on what applying it does to the cell, and on the recovery's
// derived undo and redo. Each finding is one sentence that names what is wrong.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/model/suite.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/procedure/validate.hpp>

#include <string>
#include <vector>

namespace mend::evaluate {

// Whether a task id is a step of this kind (by its verb, after a "recovery-" prefix): "move_away_engine" is a
// retreat, "reattempt_engine_insertion" a re-attempt. set_unavailable, reassign and human are judged on the
// operations and agents instead.
[[nodiscard]] bool is_step(std::string_view task_id, model::StepKind kind);

// The procedure's findings; empty when it has every property. `state` is the state at detection; the
// procedure is applied to it to see what it blocks.
[[nodiscard]] std::vector<std::string> judge_procedure(const model::SuiteScenario& scenario, const model::Cell& cell,
                                                       const model::ExecutionState& state,
                                                       const procedure::Procedure& procedure,
                                                       const procedure::ValidateOptions& validate = {});

// The recovery's findings: disassembly and redo as expected.
[[nodiscard]] std::vector<std::string> judge_recovery(const model::SuiteScenario& scenario, std::size_t undo,
                                                      std::size_t redo);

}  // namespace mend::evaluate
