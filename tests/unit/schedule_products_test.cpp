// Multi-product replication by the authors' convention.
#include <mend/schedule/products.hpp>

#include "schedule_fixtures.hpp"

using namespace mend;
using model::AgentId;
using model::NodeKind;
using test::add_task;

namespace {

model::Cell two_step_cell() {
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("job", NodeKind::sequential, {});
  add_task(cell, "pick", root, {{r1, 2}, {r2, 3}});
  const auto fasten = cell.add_node("fasten", NodeKind::parallel, root);
  add_task(cell, "s1", fasten, {{r1, 1}, {r2, 1}});
  add_task(cell, "s2", fasten, {{r2, 2}});
  return cell;
}

TEST(ScheduleProducts, CopiesArePrefixedUnderOneParallelRootWithFifoPrecedences) {
  const auto cell = two_step_cell();
  const auto products = schedule::replicate_products(cell, 3);
  ASSERT_TRUE(products.has_value());
  const auto& out = *products;
  EXPECT_EQ(out.nodes.size(), 3 * cell.nodes.size() + 1);
  EXPECT_EQ(out.node(out.root).kind, NodeKind::parallel);
  EXPECT_EQ(out.node(out.root).children.size(), 3u);
  ASSERT_TRUE(out.find_node("p2_pick").has_value());
  ASSERT_TRUE(out.find_node("p3_s2").has_value());
  EXPECT_EQ(out.path(*out.find_node("p3_s2")), "Multi_Product_Assembly/p3_job/p3_fasten/p3_s2");
  EXPECT_EQ(out.node(*out.find_node("p1_s1")).capabilities.size(), 2u);
  // per parent, each atomic child of product k before each of product k+1: job (1 leaf) and
  // fasten (2 leaves): (1 + 4) pairs x 2 transitions.
  EXPECT_EQ(out.precedences.size(), 10u);
  const model::Precedence fifo{*out.find_node("p1_s2"), *out.find_node("p2_s1")};
  EXPECT_NE(std::find(out.precedences.begin(), out.precedences.end(), fifo), out.precedences.end());
  const auto result = test::plan_checked(out);
  EXPECT_EQ(result.schedule.assignments.size(), 9u);
}

TEST(ScheduleProducts, InvalidCountsAreRefused) {
  const auto cell = two_step_cell();
  const auto none = schedule::replicate_products(cell, 0);
  ASSERT_FALSE(none.has_value());
  EXPECT_NE(none.error().message.find("--products 1 or more"), std::string::npos);
  EXPECT_FALSE(schedule::replicate_products(cell, 100000).has_value());
}

}  // namespace
