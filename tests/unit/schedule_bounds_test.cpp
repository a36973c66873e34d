// Lower bounds: each one on a cell where it is the one that binds, and the authors' facts
// (critical path 705 s and optimum 800 s on atv_paper; the integer load bound on another_atv).
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>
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

TEST(ScheduleBounds, WeightedLoadKeepsEachTaskOnAgentsThatCanEndItInTime) {
  // Three tasks side by side, each 2, 3 or 4 s on r1 and 10, 12 or 14 s on r2. Spread by fastest
  // durations the work is 9 s over two agents (5 s); but below 10 s r2 can take none of them, so r1
  // does all 9 s, and moving the 2 s task to r2 ends at 10 s: the optimum is 9 s.
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  add_task(cell, "a", root, {{r1, 2}, {r2, 10}});
  add_task(cell, "b", root, {{r1, 3}, {r2, 12}});
  add_task(cell, "c", root, {{r1, 4}, {r2, 14}});
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.fractional_load, 5);
  EXPECT_DOUBLE_EQ(bounds.weighted_load, 9);
  EXPECT_DOUBLE_EQ(bounds.best, 9);
  EXPECT_DOUBLE_EQ(test::plan_checked(cell).schedule.makespan, 9);
}

TEST(ScheduleBounds, WeightedLoadMixesAgentsByTheirSpeeds) {
  // Four tasks of 6 s on r1 or 9 s on r2 and two of 5 s on r1 or 10 s on r2. The class bound of the
  // four gives 18 s. With weights 0.6 and 0.4 a task costs at least 3.6 or 3.0, 20.4 in all, against a
  // capacity of 0.6 T + 0.4 T: no schedule ends before 21 s. The exact search proves 22 s
  // (r1: 6 + 6 + 5 + 5, r2: 9 + 9).
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  for (int i = 0; i < 4; ++i) add_task(cell, "t" + std::to_string(i), root, {{r1, 6}, {r2, 9}});
  for (int i = 0; i < 2; ++i) add_task(cell, "u" + std::to_string(i), root, {{r1, 5}, {r2, 10}});
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.fractional_load, 18);
  EXPECT_DOUBLE_EQ(bounds.weighted_load, 21);
  const auto planned = test::plan_checked(cell, {}, {.time_limit_s = 2});
  EXPECT_DOUBLE_EQ(planned.schedule.makespan, 22);
  EXPECT_TRUE(planned.stats.exhaustive);
}

TEST(ScheduleBounds, OneMachineBoundOrdersTheHumansTasksByTheirHeadsAndTails) {
  // The human's three 5 s tasks each wait for a 10 s robot step; two of them have a 10 s step after
  // them. From 10 s the human does them one by one, the last tail-free: 10 + 5 + 5 + 10 = 30 s. The
  // agent-load bound sees 10 + 15 + 0 = 25 s, the critical path 25 s.
  model::Cell cell;
  const AgentId human = cell.add_agent({.name = "H", .kind = model::AgentKind::human});
  std::vector<AgentId> robots;
  for (int i = 0; i < 5; ++i) robots.push_back(cell.add_agent({.name = "r" + std::to_string(i)}));
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  const auto c1 = cell.add_node("c1", NodeKind::sequential, root);
  add_task(cell, "x", c1, {{robots[0], 10}});
  add_task(cell, "h1", c1, {{human, 5}});
  for (int k = 0; k < 2; ++k) {
    const auto chain = cell.add_node("c" + std::to_string(k + 2), NodeKind::sequential, root);
    add_task(cell, "before" + std::to_string(k), chain, {{robots[1 + 2 * k], 10}});
    add_task(cell, "h" + std::to_string(k + 2), chain, {{human, 5}});
    add_task(cell, "after" + std::to_string(k), chain, {{robots[2 + 2 * k], 10}});
  }
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.critical_path, 25);
  EXPECT_DOUBLE_EQ(bounds.agent_load, 25);
  EXPECT_DOUBLE_EQ(bounds.one_machine, 30);
  EXPECT_DOUBLE_EQ(bounds.best, 30);
  const auto result = test::plan_checked(cell);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 30);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
}

TEST(ScheduleBounds, AssignmentLoadSeesThatTasksAreNotDivisible) {
  // Three tasks of 6, 6 and 7 s, each on either of two agents: spread as a fluid they take 9.5 s, but
  // whole tasks cannot end before 12 s (6 + 6 on one agent, 7 on the other).
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  add_task(cell, "a", root, {{r1, 6}, {r2, 6}});
  add_task(cell, "b", root, {{r1, 6}, {r2, 6}});
  add_task(cell, "c", root, {{r1, 7}, {r2, 7}});
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.weighted_load, 10);
  EXPECT_DOUBLE_EQ(bounds.assignment_load, 12);
  EXPECT_DOUBLE_EQ(bounds.best, 12);
  EXPECT_DOUBLE_EQ(test::plan_checked(cell).schedule.makespan, 12);
}

TEST(ScheduleBounds, AssignmentLoadCountsEachAgentsOwnReleaseAndTail) {
  // Three jobs, each a 10 s task on r1 or r2 between a 10 s head and a 10 s tail on robots of their own.
  // One of r1, r2 gets two of the middle tasks: 20 s of work that cannot start before 10 s and is
  // followed by 10 s, so 40 s. Spread over both agents in the window [10, T - 10], the three tasks
  // give only 35 s.
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  for (int k = 0; k < 3; ++k) {
    const std::string n = std::to_string(k);
    const AgentId before = cell.add_agent({.name = "b" + n});
    const AgentId after = cell.add_agent({.name = "e" + n});
    const auto job = cell.add_node("job" + n, NodeKind::sequential, root);
    add_task(cell, "head" + n, job, {{before, 10}});
    add_task(cell, "middle" + n, job, {{r1, 10}, {r2, 10}});
    add_task(cell, "tail" + n, job, {{after, 10}});
  }
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_LT(std::max({bounds.critical_path, bounds.subtree, bounds.fractional_load, bounds.weighted_load,
                      bounds.energetic, bounds.one_machine}),
            40);
  EXPECT_DOUBLE_EQ(bounds.assignment_load, 40);
  EXPECT_DOUBLE_EQ(test::plan_checked(cell).schedule.makespan, 40);
}

TEST(ScheduleBounds, NoBoundExceedsAProvenOptimum) {
  // Small cells of both generators, several products, from the start, from a state with a running
  // task, with an agent away for a while and with one away for good: where the exact search or the other bounds prove the
  // optimum, every bound is at most that optimum; the propagation bound is searched up to 5 s above it,
  // so a wrongly refuted feasible makespan would show.
  int proven = 0;
  int raised = 0;  // cells where the propagation bound is above every other bound
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::vector<model::Cell> cells;
    cells.push_back(schedule::generate_cell(
        {.tasks = 3 + seed % 9, .agents = 2 + seed % 3, .max_capable = 3, .max_children = 4, .seed = seed}));
    const auto product = schedule::generate_flexible_cell({.tasks = 4 + seed % 5, .seed = seed});
    cells.push_back(*schedule::replicate_products(product, 1 + static_cast<int>(seed % 2)));
    for (const auto& cell : cells) {
      std::vector<model::ExecutionState> states(1);
      const auto first = cell.atomic_tasks().front();
      model::ExecutionState running;
      running.now = 2;
      running.tasks[first] = {model::TaskStatus::running, cell.node(first).capabilities.front().agent, 0.0,
                              std::nullopt};
      states.push_back(running);
      model::ExecutionState away;
      away.unavailable.push_back({cell.node(first).capabilities.front().agent, 3.0, 3.0 + static_cast<double>(seed % 7)});
      states.push_back(away);
      model::ExecutionState gone;  // for good: the tasks only that agent can do are blocked
      gone.unavailable.push_back({model::AgentId(cell.agents.size() - 1), 4.0, std::nullopt});
      states.push_back(gone);
      for (const auto& state : states) {
        const auto result = schedule::plan(cell, state, {.time_limit_s = 3600, .seed = seed, .node_limit = 2'000'000});
        ASSERT_TRUE(result.has_value()) << result.error().str();
        if (result->schedule.status != schedule::Status::optimal) continue;
        const auto b = schedule::lower_bounds(cell, state);
        const double optimum = result->schedule.makespan;
        if (!result->stats.exhaustive && optimum > b.best) continue;  // proven by propagation itself
        ++proven;
        const auto with = schedule::lower_bounds(cell, state, optimum + 5);
        raised += with.propagation > b.best;
        for (double bound : {b.critical_path, b.agent_load, b.fractional_load, b.subtree, b.weighted_load,
                             b.energetic, b.one_machine, b.assignment_load, with.propagation})
          EXPECT_LE(bound, optimum) << "seed " << seed << ", " << cell.atomic_tasks().size() << " tasks";
      }
    }
  }
  EXPECT_GT(proven, 150);
  EXPECT_GT(raised, 10);
}

TEST(ScheduleBounds, PropagationProvesTheTwoProductFlexibleCellOptimal) {
  // 80 tasks, beyond the exact search; the one-machine bound stops at 541 s. Shaving the agent
  // choices and the time windows refutes every makespan below 551 s.
  const auto cell = *schedule::replicate_products(schedule::generate_flexible_cell({.tasks = 40, .seed = 1}), 2);
  EXPECT_DOUBLE_EQ(schedule::lower_bounds(cell, {}).best, 541);
  EXPECT_DOUBLE_EQ(schedule::lower_bounds(cell, {}, 600).propagation, 551);
  const auto result = test::plan_checked(cell, {}, {.time_limit_s = 10, .seed = 1});
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 551);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
  EXPECT_FALSE(result.stats.exhaustive);
  EXPECT_DOUBLE_EQ(result.stats.propagation_bound, 551);
}

}  // namespace
