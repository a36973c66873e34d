// The planner: the scheduling rules (docs/semantics.md) on small cells, re-planning from execution states (done, running,
// failed, away agents), determinism, cancellation, the anytime callback, and the authors' instances.
// Every schedule is judged by the independent checker (schedule_fixtures.hpp).
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/products.hpp>
#include <mend/schedule/replay.hpp>

#include "schedule_fixtures.hpp"

#include <algorithm>
#include <atomic>

using namespace mend;
using model::AgentId;
using model::NodeKind;
using test::add_task;
using test::plan_checked;

namespace {

// root (sequential): a (r1 3) ; ind (independent): X (sequential: x1 r1 2, x2 r2 2), y1 (r2 3) ;
//                    par (parallel): p1 (r1 1), p2 (r2 1 or r1 5)
// Independent children cannot overlap, so ind needs 4 + 3 s: optimum 3 + 7 + 1 = 11.
model::Cell small_cell() {
  model::Cell cell;
  cell.name = "small";
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::sequential, {});
  add_task(cell, "a", root, {{r1, 3}});
  const auto ind = cell.add_node("ind", NodeKind::independent, root);
  const auto x = cell.add_node("X", NodeKind::sequential, ind);
  add_task(cell, "x1", x, {{r1, 2}});
  add_task(cell, "x2", x, {{r2, 2}});
  add_task(cell, "y1", ind, {{r2, 3}});
  const auto par = cell.add_node("par", NodeKind::parallel, root);
  add_task(cell, "p1", par, {{r1, 1}});
  add_task(cell, "p2", par, {{r2, 1}, {r1, 5}});
  return cell;
}

const schedule::Assignment* find(const schedule::Schedule& s, const model::Cell& cell, const char* task) {
  const auto id = cell.find_node(task);
  for (const auto& a : s.assignments)
    if (id && a.task == *id) return &a;
  return nullptr;
}

TEST(SchedulePlanner, SmallCellIsOptimalAndFeasible) {
  const auto cell = small_cell();
  const auto result = plan_checked(cell);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 11);
  EXPECT_DOUBLE_EQ(result.schedule.lower_bound, 11);
  EXPECT_EQ(result.schedule.assignments.size(), 6u);
  EXPECT_EQ(find(result.schedule, cell, "p2")->agent, *cell.find_agent("r2"));  // the faster agent
}

TEST(SchedulePlanner, ReplanKeepsHistoryAndRunningTasksAndStartsNothingBeforeNow) {
  const auto cell = small_cell();
  model::ExecutionState state;
  state.now = 4;
  const auto r1 = *cell.find_agent("r1");
  const auto r2 = *cell.find_agent("r2");
  state.tasks[*cell.find_node("a")] = {model::TaskStatus::done, r1, 0.0, 3.0};
  state.tasks[*cell.find_node("y1")] = {model::TaskStatus::running, r2, 3.0, std::nullopt};
  state.tasks[*cell.find_node("x1")] = {model::TaskStatus::failed, r1, 3.0, 3.5};  // to be redone
  const auto result = plan_checked(cell, state);
  const auto* y1 = find(result.schedule, cell, "y1");
  ASSERT_NE(y1, nullptr);
  EXPECT_EQ(y1->agent, r2);
  EXPECT_DOUBLE_EQ(y1->start, 3);
  EXPECT_DOUBLE_EQ(y1->end, 6);
  const auto* x1 = find(result.schedule, cell, "x1");
  ASSERT_NE(x1, nullptr);
  EXPECT_GE(x1->start, 6);  // independent: not while y1 runs
  for (const auto& a : result.schedule.assignments)
    if (a.origin == model::TaskStatus::pending) {
      EXPECT_GE(a.start, state.now);
    }
  // y1 until 6, x1 + x2 = 4, then par 1: 11, proven.
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 11);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
}

TEST(SchedulePlanner, TasksOfAnAgentGoneForGoodAreBlockedWithTheirSuccessors) {
  auto cell = small_cell();
  model::ExecutionState state;
  state.unavailable.push_back({*cell.find_agent("r2"), 0.0, std::nullopt});
  const auto result = plan_checked(cell, state);
  // x2 and y1 need r2: blocked; par comes after ind in the sequence: blocked; p2 can go to r1 but
  // follows the blocked tasks too.
  std::vector<std::string> blocked;
  for (const auto& b : result.schedule.blocked) blocked.push_back(cell.node(b.task).name);
  std::sort(blocked.begin(), blocked.end());
  EXPECT_EQ(blocked, (std::vector<std::string>{"p1", "p2", "x2", "y1"}));
  for (const auto& b : result.schedule.blocked) {
    if (cell.node(b.task).name == "y1") {
      EXPECT_NE(b.reason.find("r2"), std::string::npos) << b.reason;
    }
    if (cell.node(b.task).name == "p1") {
      EXPECT_NE(b.reason.find("must follow"), std::string::npos) << b.reason;
    }
  }
  EXPECT_EQ(result.schedule.assignments.size(), 2u);  // a and x1 still run on r1
}

TEST(SchedulePlanner, KnownUnavailabilityWindowIsAvoided) {
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  add_task(cell, "t1", root, {{r1, 4}});
  add_task(cell, "t2", root, {{r1, 4}});
  model::ExecutionState state;
  state.unavailable.push_back({r1, 2.0, 10.0});
  const auto result = plan_checked(cell, state);
  for (const auto& a : result.schedule.assignments) EXPECT_GE(a.start, 10);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 18);
}

TEST(SchedulePlanner, ExtraPrecedencesAreHonouredAndCyclesReported) {
  auto cell = small_cell();
  cell.precedences.push_back({*cell.find_node("p1"), *cell.find_node("p2")});
  const auto result = plan_checked(cell);
  EXPECT_GE(find(result.schedule, cell, "p2")->start, find(result.schedule, cell, "p1")->end);
  cell.precedences.push_back({*cell.find_node("p2"), *cell.find_node("a")});
  const auto cyclic = schedule::plan(cell, {});
  ASSERT_FALSE(cyclic.has_value());
  EXPECT_NE(cyclic.error().message.find("cycle"), std::string::npos) << cyclic.error().message;
  EXPECT_NE(cyclic.error().message.find("root/"), std::string::npos) << cyclic.error().message;
}

TEST(SchedulePlanner, TaskWithoutCapableAgentIsAnErrorNamingItsPath) {
  auto cell = small_cell();
  cell.add_node("orphan", NodeKind::atomic, *cell.find_node("par"));
  const auto result = schedule::plan(cell, {});
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().str().find("root/par/orphan"), std::string::npos) << result.error().str();
}

TEST(SchedulePlanner, RandomCellsGiveFeasibleSchedulesAboveTheirBound) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const auto cell = schedule::generate_cell(
        {.tasks = 2 + seed % 11, .agents = 2 + seed % 3, .max_capable = 2, .max_children = 4, .seed = seed});
    const auto result = plan_checked(cell, {}, {.time_limit_s = 0.02, .seed = seed});
    EXPECT_GE(result.schedule.makespan + 1e-9, result.schedule.lower_bound) << "seed " << seed;
    EXPECT_EQ(result.schedule.status == schedule::Status::optimal,
              result.schedule.makespan <= result.schedule.lower_bound + 1e-9);
  }
}

TEST(SchedulePlanner, SameSeedSameScheduleAndCancellationReturnsTheBestSoFar) {
  const auto cell = schedule::generate_cell({.tasks = 300, .agents = 8, .max_capable = 3, .seed = 7});
  const schedule::PlanOptions options{.time_limit_s = 30, .seed = 3, .node_limit = 40};
  const auto a = plan_checked(cell, {}, options);
  const auto b = plan_checked(cell, {}, options);
  ASSERT_EQ(a.schedule.assignments.size(), b.schedule.assignments.size());
  for (std::size_t i = 0; i < a.schedule.assignments.size(); ++i) {
    EXPECT_EQ(a.schedule.assignments[i].agent, b.schedule.assignments[i].agent);
    EXPECT_EQ(a.schedule.assignments[i].start, b.schedule.assignments[i].start);
  }
  std::atomic<bool> cancel{true};
  const auto cancelled = plan_checked(cell, {}, {.time_limit_s = 30, .cancel = &cancel});
  EXPECT_EQ(cancelled.schedule.assignments.size(), 300u);
  EXPECT_LT(cancelled.stats.nodes, options.node_limit);  // stopped before any search round, not by the clock
}

TEST(SchedulePlanner, TwoThreadsAreReproducibleUnderANodeLimitAndReportEachBetterScheduleOnce) {
  // Three products of the flexible profile: the threads exchange their best schedule between epochs,
  // so with a node limit two runs give the same schedule; the callback sees strictly better ones only.
  const auto product = schedule::generate_flexible_cell({.tasks = 40, .seed = 1});
  const auto cell = *schedule::replicate_products(product, 3);
  std::vector<double> seen;
  const schedule::PlanOptions options{.time_limit_s = 60,
                                      .seed = 5,
                                      .on_improvement = [&](const schedule::Schedule& s) { seen.push_back(s.makespan); },
                                      .node_limit = 6000,
                                      .threads = 2};
  const auto a = plan_checked(cell, {}, options);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LT(seen[i], seen[i - 1]);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), a.schedule.makespan);
  const auto b = plan_checked(cell, {}, options);
  ASSERT_EQ(a.schedule.assignments.size(), b.schedule.assignments.size());
  for (std::size_t i = 0; i < a.schedule.assignments.size(); ++i) {
    EXPECT_EQ(a.schedule.assignments[i].agent, b.schedule.assignments[i].agent);
    EXPECT_EQ(a.schedule.assignments[i].start, b.schedule.assignments[i].start);
  }
  // Both threads counted: more nodes than one thread's limit.
  EXPECT_GT(a.stats.nodes, 6000u);
}

TEST(SchedulePlanner, AnytimeCallbackSeesStrictlyBetterSchedules) {
  const auto cell = schedule::generate_cell({.tasks = 200, .agents = 6, .max_capable = 3, .seed = 11});
  std::vector<double> seen;
  const auto result = plan_checked(cell, {}, {.time_limit_s = 0.3, .on_improvement = [&](const schedule::Schedule& s) {
                                                 seen.push_back(s.makespan);
                                               }});
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LT(seen[i], seen[i - 1]);
  EXPECT_DOUBLE_EQ(seen.back(), result.schedule.makespan);
  EXPECT_EQ(result.stats.improvements, seen.size());
}

TEST(SchedulePlanner, AuthorsAtvInstancesAreProvenOptimal) {
  MEND_REQUIRE_LOCKHEED();
  auto paper = test::load_authors("atv_paper", "problem_description_ATV.yaml");
  auto result = plan_checked(paper);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 800);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);

  // The documented override: stationI_fasten_wheel44 takes 6 s on I_r12 (its model is keyed r3).
  const auto wheel = paper.find_node("stationI_fasten_wheel44");
  ASSERT_TRUE(wheel.has_value());
  paper.node(*wheel).capabilities = {{*paper.find_agent("I_r12"), model::Duration::fixed(6), {}}};
  result = plan_checked(paper);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 806);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);

  const auto study = test::load_authors("atv_case_study", "current_problem_description_ATV.yaml");
  result = plan_checked(study);
  EXPECT_DOUBLE_EQ(result.schedule.makespan, 892);
  EXPECT_EQ(result.schedule.status, schedule::Status::optimal);
}

TEST(SchedulePlanner, AnotherAtvProductsReachTheIntegerLoadBound) {
  MEND_REQUIRE_LOCKHEED();
  const auto cell = test::load_authors("another_atv", "problem_description_toy.yaml");
  const double optimum[] = {248, 495, 741};
  for (int n = 1; n <= 3; ++n) {
    const auto products = schedule::replicate_products(cell, n);
    ASSERT_TRUE(products.has_value());
    const auto result = plan_checked(*products, {}, {.time_limit_s = 2});
    EXPECT_DOUBLE_EQ(result.schedule.makespan, optimum[n - 1]) << n << " products";
    EXPECT_EQ(result.schedule.status, schedule::Status::optimal) << n << " products";
  }
}

TEST(SchedulePlanner, AtvReplanAfterAFailureMidRunIsProvenOptimal) {
  MEND_REQUIRE_LOCKHEED();
  const auto cell = test::load_authors("atv_paper", "problem_description_ATV.yaml");
  const auto first = plan_checked(cell);
  // The first moment with 30 or more tasks done and 2 running (the ATV line is mostly one chain:
  // 40 done at 441 s); one of the running tasks fails and must be redone.
  const auto now = schedule::moment_with(first.schedule, 30, 2);
  ASSERT_TRUE(now.has_value());
  auto state = schedule::state_at(first.schedule, *now);
  EXPECT_GE(state.tasks.size(), 32u);
  auto running = std::find_if(state.tasks.begin(), state.tasks.end(),
                              [](const auto& t) { return t.second.status == model::TaskStatus::running; });
  ASSERT_NE(running, state.tasks.end());
  running->second = {model::TaskStatus::failed, running->second.agent, running->second.start, *now};
  const auto replanned = plan_checked(cell, state);
  EXPECT_EQ(replanned.schedule.status, schedule::Status::optimal);
  EXPECT_GE(replanned.schedule.makespan, 800);
  for (const auto& a : replanned.schedule.assignments)
    if (a.task == running->first) {
      EXPECT_GE(a.start, *now);
    }
}

}  // namespace
