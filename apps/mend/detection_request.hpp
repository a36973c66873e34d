#pragma once
// The recovery request `recover`, `propose` and `instruct` start from: the cell, the detection inputs
// (--state / --at / --nominal), the contingency file, the rules and the planner's limits, from their options.
#include <mend/usecase/recovery_input.hpp>

#include <optional>

namespace mend::cli {

template <class Args>  // RecoverArgs or ProposalArgs: the same option names
usecase::RecoveryRequest detection_request(const Args& a, const usecase::CellFiles& cell, io::Compat compat) {
  return {.cell = cell,
          .compat = compat,
          .rules = a.rules,
          .detection = {.state_file = a.state,
                        .at = a.at >= 0 ? std::optional(a.at) : std::nullopt,
                        .nominal_file = a.nominal},
          .contingency_file = a.contingency,
          .plan = {.time_limit_s = a.time_limit, .seed = a.seed}};
}

}  // namespace mend::cli
