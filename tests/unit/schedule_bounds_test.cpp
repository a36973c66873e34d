// Lower bounds: each one on a cell where it is the one that binds, and the authors' facts
// (critical path 705 s and optimum 800 s on atv_paper; the integer load bound on another_atv).
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/products.hpp>

#include "schedule_fixtures.hpp"

using namespace mend;
using model::AgentId;
using model::NodeKind;
using test::add_task;

namespace {

TEST(ScheduleBounds, IndependentChildrenAddUpInTheCriticalPath) {
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::independent, {});
  add_task(cell, "a", root, {{r1, 3}, {r2, 5}});
  add_task(cell, "b", root, {{r2, 4}});
  EXPECT_DOUBLE_EQ(schedule::critical_path_length(cell), 7);
  cell.node(root).kind = NodeKind::parallel;
  EXPECT_DOUBLE_EQ(schedule::critical_path_length(cell), 4);
}

TEST(ScheduleBounds, AgentLoadCountsTheChainsBeforeAndAfter) {
  // parallel: (m 10 ; x 5 on r2) and (m 10 ; y 7 on r3): m does 20 s, and the shorter tail (5) follows.
  model::Cell cell;
  const AgentId m = cell.add_agent({.name = "m"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const AgentId r3 = cell.add_agent({.name = "r3"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  const auto s1 = cell.add_node("s1", NodeKind::sequential, root);
  add_task(cell, "m1", s1, {{m, 10}});
  add_task(cell, "x", s1, {{r2, 5}});
  const auto s2 = cell.add_node("s2", NodeKind::sequential, root);
  add_task(cell, "m2", s2, {{m, 10}});
  add_task(cell, "y", s2, {{r3, 7}});
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.critical_path, 17);
  EXPECT_DOUBLE_EQ(bounds.agent_load, 25);
  EXPECT_DOUBLE_EQ(bounds.best, 25);
  const auto result = test::plan_checked(cell);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 25);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
}

TEST(ScheduleBounds, IntegerLoadBoundForIdenticalTasks) {
  // 7 identical tasks on r1 (5 s) or r2 (8 s): smallest T with floor(T/5) + floor(T/8) >= 7 is 24.
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  for (int i = 0; i < 7; ++i) add_task(cell, "t" + std::to_string(i), root, {{r1, 5}, {r2, 8}});
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.fractional_load, 24);
  EXPECT_DOUBLE_EQ(test::plan_checked(cell).schedule.makespan, 24);
}

TEST(ScheduleBounds, BoundsStartFromTheExecutionState) {
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const auto root = cell.add_node("root", NodeKind::sequential, {});
  const auto a = add_task(cell, "a", root, {{r1, 10}});
  add_task(cell, "b", root, {{r1, 4}});
  model::ExecutionState state;
  state.now = 3;
  state.tasks[a] = {model::TaskStatus::running, r1, 1.0, std::nullopt};  // ends at 11
  EXPECT_DOUBLE_EQ(schedule::lower_bounds(cell, state).best, 15);
}

TEST(ScheduleBounds, AuthorsFacts) {
  MEND_REQUIRE_LOCKHEED();
  const auto paper = test::load_authors("atv_paper", "problem_description_ATV.yaml");
  EXPECT_DOUBLE_EQ(schedule::critical_path_length(paper), 705);
  EXPECT_DOUBLE_EQ(schedule::lower_bounds(paper, {}).best, 800);
  const auto another = test::load_authors("another_atv", "problem_description_toy.yaml");
  const double optimum[] = {248, 495, 741, 988, 1235, 1480, 1728};
  for (int n = 1; n <= 7; ++n) {
    const auto products = schedule::replicate_products(another, n);
    ASSERT_TRUE(products.has_value());
    EXPECT_DOUBLE_EQ(schedule::lower_bounds(*products, {}).fractional_load, optimum[n - 1]) << n;
  }
}

}  // namespace
