#include <mend/model/cell.hpp>
#include <mend/model/validate.hpp>

#include <gtest/gtest.h>

using namespace mend::model;

namespace {
Cell two_task_cell() {
  Cell cell;
  cell.name = "two";
  AgentId r1 = cell.add_agent({.name = "r1", .kind = AgentKind::robot});
  NodeId root = cell.add_node("root", NodeKind::sequential, NodeId{});
  NodeId a = cell.add_node("a", NodeKind::atomic, root);
  NodeId b = cell.add_node("b", NodeKind::atomic, root);
  cell.node(a).capabilities.push_back({r1, Duration::fixed(3), {}});
  cell.node(b).capabilities.push_back({r1, Duration::fixed(4), {}});
  return cell;
}
}  // namespace

TEST(Cell, BuildsPathsAndLookups) {
  Cell cell = two_task_cell();
  ASSERT_TRUE(cell.find_node("b"));
  EXPECT_EQ(cell.path(*cell.find_node("b")), "root/b");
  EXPECT_EQ(cell.atomic_tasks().size(), 2u);
  EXPECT_TRUE(validate(cell).items.empty()) << validate(cell).str();
}

TEST(Cell, AddNodeHonoursPosition) {
  Cell cell = two_task_cell();
  NodeId c = cell.add_node("c", NodeKind::atomic, cell.root, 0);
  EXPECT_EQ(cell.node(cell.root).children.front(), c);
}

TEST(Validate, ReportsDuplicatesMissingDurationsAndEmptyComposites) {
  Cell cell = two_task_cell();
  NodeId dup = cell.add_node("a", NodeKind::atomic, cell.root);
  cell.node(dup).capabilities.push_back({AgentId(0), std::nullopt, {}});
  cell.add_node("empty", NodeKind::parallel, cell.root);
  NodeId zero = cell.add_node("zero", NodeKind::atomic, cell.root);
  cell.node(zero).capabilities.push_back({AgentId(0), Duration::fixed(0), {}});
  std::string text = validate(cell).str();
  EXPECT_NE(text.find("node id 'a' is used twice"), std::string::npos) << text;
  EXPECT_NE(text.find("has no duration"), std::string::npos) << text;
  EXPECT_NE(text.find("parallel node 'empty' has no children"), std::string::npos) << text;
  EXPECT_NE(text.find("root/zero"), std::string::npos) << text;
  EXPECT_EQ(validate(cell, {.allow_zero_durations = true}).error_count(), 3u);
}
