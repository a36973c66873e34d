// The planner's exact search: small instances whose lower bounds are not tight are still proven
// optimal, from the start and from an execution state. Every schedule passes the independent checker.
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>

#include "schedule_fixtures.hpp"

#include <atomic>
#include <chrono>
#include <thread>

using namespace mend;
using model::AgentId;
using model::NodeKind;
using test::add_task;
using test::plan_checked;

namespace {

// root (parallel): A (sequential: a1 r1 2, a2 r2 2), B (sequential: b1 r2 2, b2 r1 2), c (r1 3 or r2 3).
// 11 s of work on two agents gives the bounds 6 s; but c adds 3 s to one agent that already has 4 s,
// so the optimum is 7 s, which only a search can show.
model::Cell two_chains_and_a_free_task() {
  model::Cell cell;
  cell.name = "two_chains";
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  const auto a = cell.add_node("A", NodeKind::sequential, root);
  add_task(cell, "a1", a, {{r1, 2}});
  add_task(cell, "a2", a, {{r2, 2}});
  const auto b = cell.add_node("B", NodeKind::sequential, root);
  add_task(cell, "b1", b, {{r2, 2}});
  add_task(cell, "b2", b, {{r1, 2}});
  add_task(cell, "c", root, {{r1, 3}, {r2, 3}});
  return cell;
}

// The other bounds give 6 here; the assignment load (no agent can take the free task within 6) gives 7, and
// the exact search proves 7 by exhausting the schedules.
TEST(ExactSearch, ProvesTheOptimumOfTwoCrossedChainsAndAFreeTask) {
  const auto cell = two_chains_and_a_free_task();
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.assignment_load, 7);
  EXPECT_DOUBLE_EQ(bounds.best, 7);
  const auto result = plan_checked(cell, {}, {.time_limit_s = 2});
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
  EXPECT_TRUE(result.stats.exhaustive);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 7);
  EXPECT_DOUBLE_EQ(result.schedule.lower_bound, 7);
}

TEST(ExactSearch, ReplansFromARunningTaskAndAnUnavailabilityWindow) {
  const auto cell = two_chains_and_a_free_task();
  const AgentId r1 = *cell.find_agent("r1");
  const AgentId r2 = *cell.find_agent("r2");
  // At 1 s: a1 runs on r1 since 0; r2 is away from 1 s to 4 s. r2 still owes a2 and b1 (4 s) from 4 s
  // on, so 8 s; c goes to r1 (2-5) and b2 follows b1 on r1.
  model::ExecutionState state;
  state.now = 1;
  state.tasks[*cell.find_node("a1")] = {model::TaskStatus::running, r1, 0.0, {}};
  state.unavailable.push_back({r2, 1.0, 4.0});
  const auto result = plan_checked(cell, state, {.time_limit_s = 2});
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 8);
  for (const auto& a : result.schedule.assignments) {
    if (a.origin != model::TaskStatus::pending) continue;
    EXPECT_GE(a.start, 1);
    if (a.agent == r2) {
      EXPECT_GE(a.start, 4);
    }
  }
}

TEST(ExactSearch, SmallRandomCellsAreAllProvenOptimal) {
  int by_search = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const auto cell = schedule::generate_cell(
        {.tasks = 2 + seed % 11, .agents = 2 + seed % 3, .max_capable = 2, .max_children = 4, .seed = seed});
    // The hardest of these takes 1.3 M nodes. The search is bounded by nodes, not by the clock (60 s
    // were too few for seed 32 under the sanitizers on a busy machine), so the result is the same
    // everywhere; the hour is only a safety net.
    const auto result = plan_checked(cell, {}, {.time_limit_s = 3600, .seed = seed, .node_limit = 20'000'000});
    EXPECT_EQ(result.schedule.status, schedule::Status::optimal) << "seed " << seed;
    EXPECT_DOUBLE_EQ(result.schedule.lower_bound, result.schedule.makespan) << "seed " << seed;
    by_search += result.stats.exhaustive;
  }
  EXPECT_GT(by_search, 0);  // some of these need the search, not only the bounds
}

TEST(ExactSearch, TheNodeLimitStopsItWithTheBestScheduleFound) {
  // 40 tasks on 6 agents: the first of these cells that the bounds do not prove; the search would
  // run until the time limit, the node limit stops it.
  bool seen = false;
  for (std::uint64_t seed = 1; seed <= 30 && !seen; ++seed) {
    const auto cell = schedule::generate_cell({.tasks = 40, .agents = 6, .max_capable = 3, .seed = seed});
    const auto limited = plan_checked(cell, {}, {.time_limit_s = 60, .node_limit = 300'000});
    if (limited.stats.proven) continue;
    seen = true;
    EXPECT_LT(limited.stats.nodes, 300'000u + 512u) << "seed " << seed;  // polled every 256 nodes
    EXPECT_FALSE(limited.stats.exhaustive);
    EXPECT_EQ(limited.schedule.assignments.size(), 40u);
    EXPECT_EQ(limited.schedule.status, schedule::Status::feasible);
  }
  EXPECT_TRUE(seen);
}

TEST(ExactSearch, CancellingStopsItWithTheBestScheduleFound) {
  // 20 tasks on 4 agents whose tree the search does not finish in minutes (seed 5: bound 103 s, 110 s found).
  const auto cell = schedule::generate_cell({.tasks = 20, .agents = 4, .max_capable = 2, .max_children = 4, .seed = 5});
  std::atomic<bool> cancel{false};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  const auto result = plan_checked(cell, {}, {.time_limit_s = 120, .cancel = &cancel});
  canceller.join();
  EXPECT_LT(result.stats.total_s, 120);  // the cancel ended it, not its own time limit
  EXPECT_FALSE(result.stats.exhaustive);
  EXPECT_EQ(result.schedule.assignments.size(), 20u);
  EXPECT_GE(result.schedule.makespan, result.schedule.lower_bound);
}

}  // namespace
