#pragma once
// One pass over a procedure's operations on a scratch copy of the cell and state: validation checks each
// operation against the cell as the earlier operations left it, and apply keeps the copy. Internal.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/procedure/validate.hpp>

namespace mend::procedure::detail {

struct Outcome {
  model::Cell cell;
  model::ExecutionState state;
  Diff diff;
  std::string planning_node;
  model::Diagnostics diagnostics;  // errors and warnings
};

Outcome run(const Procedure&, const model::Cell&, const model::ExecutionState* state, const ValidateOptions&);

}  // namespace mend::procedure::detail
