// The blocking rule (model/blocking.hpp): which remaining tasks cannot be scheduled, and why.
#include <mend/model/blocking.hpp>
#include <mend/schedule/planner.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace mend::model;

namespace {

std::vector<std::string> paths(const Cell& c, const std::vector<BlockedTask>& blocked) {
  std::vector<std::string> out;
  for (const auto& b : blocked) out.push_back(c.path(b.task));
  return out;
}

// root (parallel): line (sequential: a by r1, b by r2), side (parallel: x by r2, y by r2); extra: b before y.
struct Split {
  Cell cell;
  AgentId r1, r2;
  NodeId line, side, a, b, x, y;
};
Split make_split() {
  Split s;
  Cell& c = s.cell;
  s.r1 = c.add_agent({.name = "r1"});
  s.r2 = c.add_agent({.name = "r2"});
  NodeId root = c.add_node("root", NodeKind::parallel, NodeId{});
  s.line = c.add_node("line", NodeKind::sequential, root);
  s.a = c.add_node("a", NodeKind::atomic, s.line);
  s.b = c.add_node("b", NodeKind::atomic, s.line);
  s.side = c.add_node("side", NodeKind::parallel, root);
  s.x = c.add_node("x", NodeKind::atomic, s.side);
  s.y = c.add_node("y", NodeKind::atomic, s.side);
  c.node(s.a).capabilities.push_back({s.r1, Duration::fixed(5), {}});
  for (NodeId t : {s.b, s.x, s.y}) c.node(t).capabilities.push_back({s.r2, Duration::fixed(5), {}});
  c.precedences.push_back({s.b, s.y});
  return s;
}

ExecutionState r1_gone(const Split& s) {
  ExecutionState state;
  state.unavailable.push_back({s.r1, 0, std::nullopt});
  return state;
}

}  // namespace

TEST(Blocking, SpreadsThroughSequentialOrderAndExtraPrecedencesToTheRootCause) {
  Split s = make_split();
  const auto blocked = blocked_tasks(s.cell, r1_gone(s));
  EXPECT_EQ(paths(s.cell, blocked), (std::vector<std::string>{"root/line/a", "root/line/b", "root/side/y"}));
  ASSERT_EQ(blocked.size(), 3u);
  EXPECT_EQ(blocked[0].reason, "every capable agent (r1) is unavailable with no return time");
  EXPECT_EQ(blocked[1].reason, "must follow blocked task root/line/a");
  EXPECT_EQ(blocked[2].reason, "must follow blocked task root/line/a");
}

TEST(Blocking, ATaskAfterSeveralBlockedOnesNamesTheFirstAsItsCause) {
  Cell c;
  const AgentId r1 = c.add_agent({.name = "r1"});
  const AgentId r2 = c.add_agent({.name = "r2"});
  const NodeId root = c.add_node("root", NodeKind::sequential, NodeId{});
  for (const char* name : {"pick", "place", "clamp"}) {
    const NodeId t = c.add_node(name, NodeKind::atomic, root);
    c.node(t).capabilities.push_back({std::string(name) == "clamp" ? r2 : r1, Duration::fixed(1), {}});
  }
  ExecutionState state;
  state.unavailable.push_back({r1, 0, std::nullopt});
  const auto blocked = blocked_tasks(c, state);
  ASSERT_EQ(blocked.size(), 3u);
  EXPECT_EQ(blocked[1].reason, "every capable agent (r1) is unavailable with no return time");
  EXPECT_EQ(blocked[2].reason, "must follow blocked task root/pick");
}

TEST(Blocking, NothingIsBlockedWhileAnAgentCanStillDoTheWork) {
  Split s = make_split();
  ExecutionState back_later;
  back_later.unavailable.push_back({s.r1, 0, 300.0});
  EXPECT_TRUE(blocked_tasks(s.cell, back_later).empty());

  s.cell.node(s.a).capabilities.push_back({s.r2, Duration::fixed(9), {}});
  EXPECT_TRUE(blocked_tasks(s.cell, r1_gone(s)).empty());
}

TEST(Blocking, DoneAndRunningTasksAreNeverBlocked) {
  Split s = make_split();
  ExecutionState state = r1_gone(s);
  state.tasks[s.a] = {TaskStatus::done, s.r1, 0.0, 5.0};
  EXPECT_TRUE(blocked_tasks(s.cell, state).empty());

  // y waits on b alone, and b is under way: only a is blocked.
  state = r1_gone(s);
  state.tasks[s.b] = {TaskStatus::running, s.r2, 0.0, std::nullopt};
  EXPECT_EQ(paths(s.cell, blocked_tasks(s.cell, state)), (std::vector<std::string>{"root/line/a"}));
}

TEST(Blocking, ATaskWithoutCapableAgentsIsInvalidNotBlocked) {
  Split s = make_split();
  s.cell.node(s.a).capabilities.clear();
  EXPECT_TRUE(blocked_tasks(s.cell, r1_gone(s)).empty());
}

TEST(Blocking, TheFirstOfALongSequenceBlocksAllTheRest) {
  Cell c;
  const AgentId r1 = c.add_agent({.name = "r1"});
  const AgentId r2 = c.add_agent({.name = "r2"});
  const NodeId root = c.add_node("root", NodeKind::sequential, NodeId{});
  constexpr int count = 50000;
  for (int i = 0; i < count; ++i) {
    const NodeId t = c.add_node("t" + std::to_string(i), NodeKind::atomic, root);
    c.node(t).capabilities.push_back({i == 0 ? r1 : r2, Duration::fixed(1), {}});
  }
  ExecutionState state;
  state.unavailable.push_back({r1, 0, std::nullopt});
  const auto blocked = blocked_tasks(c, state);
  ASSERT_EQ(blocked.size(), static_cast<std::size_t>(count));
  EXPECT_EQ(blocked.back().reason, "must follow blocked task root/t0");
}

TEST(Blocking, ThePlannerListsExactlyTheBlockedTasks) {
  Split s = make_split();
  const ExecutionState state = r1_gone(s);
  auto planned = mend::schedule::plan(s.cell, state);
  ASSERT_TRUE(planned.has_value()) << planned.error().message;
  EXPECT_EQ(paths(s.cell, planned->schedule.blocked), paths(s.cell, blocked_tasks(s.cell, state)));
  ASSERT_EQ(planned->schedule.assignments.size(), 1u);
  EXPECT_EQ(planned->schedule.assignments[0].task, s.x);
}
