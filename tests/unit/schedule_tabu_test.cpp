// The tabu search on the critical path (src/schedule/tabu.cpp), through plan(): flexible job shops built in code
// (each job a sequential node, each operation an atomic task whose agents are its machines), and the HTN cells it
// must serve as well (independent nodes, several products, states mid-run with running tasks and an agent away for a
// while). Node limits large enough for the walk to run; every schedule passes the independent checker.
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/products.hpp>
#include <mend/schedule/replay.hpp>
#include <mend/schedule/snapshot.hpp>

#include "schedule_fixtures.hpp"

#include <random>

using namespace mend;
using model::AgentId;
using model::NodeKind;
using test::add_task;
using test::plan_checked;

namespace {

// A flexible job shop: `jobs` jobs of `operations` operations on `machines` machines; each operation can go to
// 1 to `machines` / 2 + 1 of them, with durations of 1 to 20 that differ per machine.
model::Cell job_shop(std::size_t jobs, std::size_t operations, std::size_t machines, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi)(rng); };
  model::Cell cell;
  cell.name = "job-shop-" + std::to_string(seed);
  std::vector<AgentId> machine;
  for (std::size_t m = 0; m < machines; ++m) machine.push_back(cell.add_agent({.name = "M" + std::to_string(m)}));
  const auto root = cell.add_node("shop", NodeKind::parallel, {});
  for (std::size_t j = 0; j < jobs; ++j) {
    const auto job = cell.add_node("J" + std::to_string(j), NodeKind::sequential, root);
    for (std::size_t o = 0; o < operations; ++o) {
      std::vector<AgentId> order = machine;
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<std::pair<AgentId, double>> options;
      for (std::size_t k = 0, n = uniform(1, machines / 2 + 1); k < n; ++k)
        options.emplace_back(order[k], static_cast<double>(uniform(1, 20)));
      add_task(cell, "J" + std::to_string(j) + "_O" + std::to_string(o), job, options);
    }
  }
  cell.reindex();
  return cell;
}

bool same_schedule(const schedule::Schedule& a, const schedule::Schedule& b) {
  if (a.assignments.size() != b.assignments.size()) return false;
  for (std::size_t i = 0; i < a.assignments.size(); ++i)
    if (a.assignments[i].agent != b.assignments[i].agent || a.assignments[i].start != b.assignments[i].start)
      return false;
  return true;
}

}  // namespace

TEST(ScheduleTabu, FlexibleJobShopsGetShorterUnderTheSameNodeLimit) {
  // 10 jobs x 8 operations on 6 machines. The rounds of the first epoch (200 000 / 80 tasks) run without the
  // walk (121 s after them); the walk then shares the nodes with the other rounds. Without the walk the same
  // budget of 40 000 nodes ended at 118 s on this shop (the large neighbourhoods, the dispatch and the sampling
  // alone); with it, at 114 s.
  const auto cell = job_shop(10, 8, 6, 26);
  const auto first_epoch = plan_checked(cell, {}, {.time_limit_s = 60, .seed = 1, .node_limit = 2500});
  const auto walked = plan_checked(cell, {}, {.time_limit_s = 60, .seed = 1, .node_limit = 40000});
  EXPECT_LT(walked.schedule.makespan, first_epoch.schedule.makespan);
  EXPECT_LE(walked.schedule.makespan, 115);
  EXPECT_GE(walked.schedule.makespan, walked.schedule.lower_bound);
}

TEST(ScheduleTabu, SameSeedAndNodeLimitGiveTheSameScheduleWithOneOrTwoThreads) {
  const auto cell = job_shop(8, 6, 5, 3);
  for (std::uint32_t threads : {1u, 2u}) {
    const schedule::PlanOptions options{.time_limit_s = 60, .seed = 9, .node_limit = 12000, .threads = threads};
    const auto a = plan_checked(cell, {}, options);
    const auto b = plan_checked(cell, {}, options);
    EXPECT_TRUE(same_schedule(a.schedule, b.schedule)) << threads << " thread(s)";
    if (threads == 2) {
      EXPECT_GT(a.stats.nodes, options.node_limit);  // both threads worked
    }
  }
}

TEST(ScheduleTabu, ReplansAJobShopMidRunWithRunningTasksAndAMachineAway) {
  const auto cell = job_shop(8, 6, 5, 11);
  const auto start = plan_checked(cell, {}, {.time_limit_s = 60, .seed = 2, .node_limit = 5000});
  const auto moment = schedule::moment_with(start.schedule, 10, 2);
  ASSERT_TRUE(moment.has_value());
  auto state = schedule::state_at(start.schedule, *moment);
  state.unavailable.push_back({AgentId(1), *moment + 5, *moment + 40});
  const auto replanned = plan_checked(cell, state, {.time_limit_s = 60, .seed = 2, .node_limit = 30000});
  for (const auto& a : replanned.schedule.assignments)
    if (a.origin == model::TaskStatus::pending) {
      EXPECT_GE(a.start, *moment);
      if (a.agent == AgentId(1)) {
        EXPECT_TRUE(a.end <= *moment + 5 || a.start >= *moment + 40);
      }
    }
}

TEST(ScheduleTabu, HtnCellsWithIndependentNodesAndProductsStayFeasible) {
  // Generated HTNs (sequential, parallel and independent nodes) from the start and mid-run, and three products
  // of the flexible profile: the walk keeps each independent node's run order, and its schedules pass the checker.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto cell = schedule::generate_cell({.tasks = 90, .agents = 4, .max_capable = 3, .seed = seed});
    const auto from_start = plan_checked(cell, {}, {.time_limit_s = 60, .seed = seed, .node_limit = 8000});
    const auto moment = schedule::moment_with(from_start.schedule, 20, 1);
    if (!moment) continue;
    plan_checked(cell, schedule::state_at(from_start.schedule, *moment),
                 {.time_limit_s = 60, .seed = seed, .node_limit = 8000});
  }
  const auto products = *schedule::replicate_products(schedule::generate_flexible_cell({.tasks = 40, .seed = 1}), 3);
  const auto result = plan_checked(products, {}, {.time_limit_s = 60, .seed = 1, .node_limit = 8000});
  EXPECT_GE(result.schedule.makespan, result.schedule.lower_bound);
}
