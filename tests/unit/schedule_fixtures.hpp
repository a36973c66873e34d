#pragma once
// Shared by the schedule_* unit tests: small cells built in code, the authors' instances, and the
// independent checker applied to every schedule the planner returns.
#include <mend/check/check.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/schedule/planner.hpp>

#include "test_support.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mend::test {

inline model::NodeId add_task(model::Cell& cell, const std::string& name, model::NodeId parent,
                              const std::vector<std::pair<model::AgentId, double>>& capabilities) {
  const auto id = cell.add_node(name, model::NodeKind::atomic, parent);
  for (auto [agent, d] : capabilities) cell.node(id).capabilities.push_back({agent, model::Duration::fixed(d), {}});
  return id;
}

// An authors' instance read with --compat authors; folder and problem description file name.
inline model::Cell load_authors(const std::string& folder, const std::string& description) {
  auto loaded = io::load_cell(lockheed_dir() / folder / description, {.compat = io::Compat::authors});
  EXPECT_TRUE(loaded.has_value()) << (loaded ? "" : loaded.error().str());
  return loaded ? loaded->cell : model::Cell{};
}

// Plans and checks the result with the independent checker; fails the test on any violation.
// The default limit keeps unit tests short where the bound cannot be met.
inline schedule::PlanResult plan_checked(const model::Cell& cell, const model::ExecutionState& state = {},
                                         schedule::PlanOptions options = {.time_limit_s = 0.5}) {
  auto result = schedule::plan(cell, state, options);
  EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().str());
  if (!result) return {};
  const auto problems = check::check_schedule(cell, state, result->schedule);
  EXPECT_FALSE(problems.has_errors()) << problems.str();
  return *result;
}

}  // namespace mend::test
