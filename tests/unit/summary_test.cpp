#include <mend/model/summary.hpp>

#include <gtest/gtest.h>

namespace {
using namespace mend::model;

Cell small_cell() {
  Cell cell;
  AgentId h = cell.add_agent({.name = "h1", .kind = AgentKind::human});
  AgentId r = cell.add_agent({.name = "r1", .kind = AgentKind::robot});
  cell.add_agent({.name = "m1", .kind = AgentKind::mobile, .state = AgentState::unavailable});
  cell.add_part({.name = "frame"});
  cell.stations.push_back({.name = "A"});
  cell.stations.push_back({.name = "X", .contingency = true});
  NodeId root = cell.add_node("root", NodeKind::sequential, {});
  NodeId par = cell.add_node("par", NodeKind::parallel, root);
  NodeId ind = cell.add_node("ind", NodeKind::independent, root);
  NodeId a = cell.add_node("a", NodeKind::atomic, par);
  cell.node(a).capabilities = {{h, Duration::fixed(10), {}}, {r, Duration::fixed(4), {}}};
  NodeId b = cell.add_node("b", NodeKind::atomic, par);
  cell.node(b).capabilities = {{r, Duration{Duration::Kind::uniform, 2, 6}, {}}};
  NodeId c = cell.add_node("c", NodeKind::atomic, ind);
  cell.node(c).capabilities = {{h, std::nullopt, {}}};
  return cell;
}

TEST(Summary, CountsNodesAgentsAndWork) {
  Summary s = summarize(small_cell());
  EXPECT_EQ(s.nodes, 6u);
  EXPECT_EQ(s.atomic, 3u);
  EXPECT_EQ(s.sequential, 1u);
  EXPECT_EQ(s.parallel, 1u);
  EXPECT_EQ(s.independent, 1u);
  EXPECT_EQ(s.internal(), 3u);
  EXPECT_EQ(s.agents, 3u);
  EXPECT_EQ(s.humans, 1u);
  EXPECT_EQ(s.robots, 1u);
  EXPECT_EQ(s.mobiles, 1u);
  EXPECT_EQ(s.unavailable_agents, 1u);
  EXPECT_EQ(s.parts, 1u);
  EXPECT_EQ(s.stations, 2u);
  EXPECT_EQ(s.contingency_stations, 1u);
  EXPECT_EQ(s.multi_agent_tasks, 1u);
  EXPECT_EQ(s.random_durations, 1u);
  EXPECT_EQ(s.tasks_without_duration, 1u);
  // fastest agent of a (4) + mean of b's uniform [2, 6] (4); c has no duration
  EXPECT_DOUBLE_EQ(s.duration_sum, 8.0);
  EXPECT_FALSE(s.critical_path.has_value());
}

TEST(Summary, IgnoresNodesNotReachableFromTheRoot) {
  Cell cell = small_cell();
  cell.add_node("orphan", NodeKind::atomic, {});  // a second parentless node is not the root
  EXPECT_EQ(summarize(cell).nodes, 6u);
}

TEST(Summary, LineNamesEveryCount) {
  Summary s = summarize(small_cell());
  s.critical_path = 12.5;
  std::string line = summary_line(s);
  EXPECT_NE(line.find("6 nodes: 3 atomic, 3 internal (1 sequential, 1 parallel, 1 independent)"), std::string::npos)
      << line;
  EXPECT_NE(line.find("3 agents: 1 human, 1 robot, 1 mobile (1 unavailable)"), std::string::npos) << line;
  EXPECT_NE(line.find("1 parts; 1 stations + 1 contingency cell"), std::string::npos) << line;
  EXPECT_NE(line.find("duration sum 8 s (1 tasks without a duration)"), std::string::npos) << line;
  EXPECT_NE(line.find("critical path 12.5 s"), std::string::npos) << line;
}


}  // namespace
