#include "transaction.hpp"

#include <mend/model/blocking.hpp>
#include <mend/procedure/apply.hpp>

#include <algorithm>
#include <set>

namespace mend::procedure {

namespace {

// The paths of the blocked tasks, sorted so that two cells' lists can be compared.
std::vector<std::string> blocked_paths(const model::Cell& cell, const model::ExecutionState& state) {
  std::vector<std::string> out;
  for (const auto& b : model::blocked_tasks(cell, state)) out.push_back(cell.path(b.task));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::expected<ApplyResult, model::Error> apply(const Procedure& p, const model::Cell& cell,
                                               const model::ExecutionState& state, const ValidateOptions& options) {
  detail::Outcome outcome = detail::run(p, cell, &state, options);
  if (outcome.diagnostics.has_errors()) {
    model::Error error;
    error.kind = model::ErrorKind::invalid;
    error.message = "procedure '" + p.name + "' was not applied: " + std::to_string(outcome.diagnostics.error_count()) +
                    " problem(s); nothing was changed";
    error.details = std::move(outcome.diagnostics);
    return std::unexpected(std::move(error));
  }
  ApplyResult result;
  result.cell = std::move(outcome.cell);
  result.state = std::move(outcome.state);
  result.diff = std::move(outcome.diff);
  result.planning_node = std::move(outcome.planning_node);
  result.warnings = std::move(outcome.diagnostics);
  const auto before = blocked_paths(cell, state);
  const auto after = blocked_paths(result.cell, result.state);
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(result.newly_blocked));
  std::set_difference(before.begin(), before.end(), after.begin(), after.end(),
                      std::back_inserter(result.newly_unblocked));
  return result;
}

}  // namespace mend::procedure
