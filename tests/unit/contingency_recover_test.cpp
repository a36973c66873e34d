#include "contingency_fixtures.hpp"

#include <mend/check/check.hpp>
#include <mend/contingency/recover.hpp>
#include <mend/model/validate.hpp>
#include <mend/procedure/syntax.hpp>

#include <gtest/gtest.h>

using namespace mend::test;
using mend::contingency::Handling;
using mend::contingency::recover;

namespace {

mend::procedure::Procedure code(const std::string& text) {
  auto parsed = mend::procedure::parse_code(text);
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().str());
  return parsed->front();
}

// The line at t = 10: engine in, cover picked, the insert failed at once (the robot stopped).
ExecutionState insert_failed(const Line& l) {
  ExecutionState s;
  s.now = 10;
  mark_done(s, l.insert_engine, l.robot, 0);
  mark_done(s, l.pick_cover, l.robot, 5);
  s.tasks[l.insert_cover] = {TaskStatus::failed, l.robot, 10.0, 10.0};
  return s;
}

const char* engine_repair = R"(def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-inspect_engine", "atomic", agent='fix_H', duration=10)
    toolset.add_node("recovery-engine_leak", "recovery-replace_gasket", "atomic", agent='fix_H', duration=15)
)";

}  // namespace

TEST(Recover, EngineLeakUnderTheCoverReplansEverythingLeftAndPassesTheChecker) {
  Line l = make_line();
  ExecutionState s = at_leak(l);
  Handling h{.contingency = {.name = "engine_leak", .category = mend::model::Category::part,
                             .failed = "fasten_cover3", .agent = "r1", .part = "engine"},
             .procedure = code(engine_repair)};
  mend::contingency::RecoverOptions options;
  options.plan.time_limit_s = 5;
  auto r = recover(l.cell, s, {h}, options);
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(validate(r->cell).items.empty()) << validate(r->cell).str();
  auto problems = mend::check::check_schedule(r->cell, r->state, r->plan.schedule);
  EXPECT_FALSE(problems.has_errors()) << problems.str();

  EXPECT_EQ(r->undo.size(), 4u);      // trip + 2 unfasten + remove
  EXPECT_EQ(r->redo.size(), 6u);      // trip back + pick, insert, 3 fastenings
  EXPECT_EQ(r->recovery.size(), 2u);  // the procedure's two tasks
  // Nominal: 7 tasks of 5 s on one robot = 35 s. After: now 30, then 20 + 5+5+5 (undo by the human),
  // 25 (repair), 20 + 5*5 (redo on the robot), 5 (the wheel) = 30 + 35 + 25 + 45 + 5 = 140 s.
  EXPECT_EQ(r->nominal_makespan, 35);
  EXPECT_EQ(r->plan.schedule.makespan, 140);
  EXPECT_EQ(r->plan.schedule.status, mend::schedule::Status::optimal);
  EXPECT_EQ(r->delta(), 105);
}

TEST(Recover, AgentUnavailableWithoutReturnBlocksOnlyItsWorkAndWhatFollows) {
  Line l = make_line();
  // A second robot that can do the wheel, so only the first robot's sequence must wait.
  AgentId r2 = l.cell.add_agent({.name = "r2", .kind = AgentKind::robot});
  l.cell.node(l.wheel).capabilities.push_back({r2, Duration::fixed(7), {}});
  ExecutionState s = insert_failed(l);
  Handling h{.contingency = {.name = "robot_down", .category = mend::model::Category::agent,
                             .failed = "insert_cover", .agent = "r1"},
             .procedure = code(R"(def recovery_robot_down():
    toolset.set_agent_state("r1", "unavailable")
    toolset.add_node(planning_node, "recovery-call_maintenance", "atomic", agent='fix_H', duration=4)
)")};
  auto r = recover(l.cell, s, {h});
  ASSERT_TRUE(r) << r.error().str();
  const auto& blocked = r->plan.schedule.blocked;
  // Everything left of the cover needs r1, and the wheel follows it: all blocked, the maintenance call is not.
  EXPECT_FALSE(blocked.empty());
  bool call_blocked = false;
  for (const auto& b : blocked) call_blocked |= r->cell.node(b.task).name == "recovery-call_maintenance";
  EXPECT_FALSE(call_blocked);
  auto problems = mend::check::check_schedule(r->cell, r->state, r->plan.schedule);
  EXPECT_FALSE(problems.has_errors()) << problems.str();
}

TEST(Recover, UnknownFailedNodeIsRejectedWithTheFix) {
  Line l = make_line();
  Handling h{.contingency = {.name = "x", .failed = "no_such_task"}, .procedure = code(engine_repair)};
  auto r = recover(l.cell, {}, {h});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("'no_such_task' is not in the cell"), std::string::npos);
}

TEST(Recover, AgentAwayUntilAKnownTimeGetsItsWorkAfterThatTime) {
  Line l = make_line();
  ExecutionState s = insert_failed(l);
  Handling h{.contingency = {.name = "robot_service", .category = mend::model::Category::agent,
                             .failed = "insert_cover", .agent = "r1"},
             .procedure = code(R"(def recovery_robot_service():
    toolset.set_agent_state("r1", "unavailable", until=100)
    toolset.add_node(planning_node, "recovery-call_maintenance", "atomic", agent='fix_H', duration=4)
)")};
  auto r = recover(l.cell, s, {h});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(r->plan.schedule.blocked.empty());
  auto problems = mend::check::check_schedule(r->cell, r->state, r->plan.schedule);
  EXPECT_FALSE(problems.has_errors()) << problems.str();
  for (const auto& a : r->plan.schedule.assignments)
    if (a.agent == l.robot && a.origin == TaskStatus::pending) {
      EXPECT_GE(a.start, 100) << r->cell.path(a.task);
    }
  // r1 is back at 100: the redo of the insert, three fastenings and the wheel, 5 s each.
  EXPECT_EQ(r->plan.schedule.makespan, 125);
}

TEST(Recover, AgentAvailableAgainUnblocksItsWork) {
  Line l = make_line();
  ExecutionState s = insert_failed(l);
  s.unavailable.push_back({l.robot, 10.0, std::nullopt});  // r1 went away with no return time
  Handling h{.contingency = {.name = "robot_back", .category = mend::model::Category::agent,
                             .failed = "insert_cover", .agent = "r1"},
             .procedure = code(R"(def recovery_robot_back():
    toolset.add_node(planning_node, "recovery-recalibrate_r1", "atomic", agent='fix_H', duration=6)
    toolset.set_agent_state("r1", "available")
)")};
  auto r = recover(l.cell, s, {h});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(r->plan.schedule.blocked.empty());
  ASSERT_EQ(r->diffs.size(), 1u);
  ASSERT_EQ(r->diffs.front().agent_states.size(), 1u);
  EXPECT_EQ(r->diffs.front().agent_states.front().to, "available");
  auto problems = mend::check::check_schedule(r->cell, r->state, r->plan.schedule);
  EXPECT_FALSE(problems.has_errors()) << problems.str();
}
