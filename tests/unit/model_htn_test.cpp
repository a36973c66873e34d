// The cell's HTN queries: ancestors, is-under, lowest common ancestor, precedes.
#include "contingency_fixtures.hpp"

#include <gtest/gtest.h>

using namespace mend::model;
using namespace mend::test;

TEST(HtnQueries, AncestorsRunFromTheParentToTheRoot) {
  Line l = make_line();
  EXPECT_EQ(names(l.cell, l.cell.ancestors(l.f1)), (std::vector<std::string>{"fasten_cover", "cover_step", "line"}));
  EXPECT_TRUE(l.cell.ancestors(l.root).empty());
}

TEST(HtnQueries, IsUnderHoldsForTheNodeItselfAndItsSubtreeOnly) {
  Line l = make_line();
  EXPECT_TRUE(l.cell.is_under(l.f1, l.fasten));
  EXPECT_TRUE(l.cell.is_under(l.f1, l.root));
  EXPECT_TRUE(l.cell.is_under(l.fasten, l.fasten));
  EXPECT_FALSE(l.cell.is_under(l.fasten, l.f1));
  EXPECT_FALSE(l.cell.is_under(l.insert_engine, l.fasten));
}

TEST(HtnQueries, LowestCommonAncestorIsTheDeepestSharedNode) {
  Line l = make_line();
  const std::vector<NodeId> fastenings{l.f1, l.f3};
  EXPECT_EQ(l.cell.lowest_common_ancestor(fastenings), l.fasten);
  const std::vector<NodeId> spread{l.f2, l.pick_cover, l.insert_engine};
  EXPECT_EQ(l.cell.lowest_common_ancestor(spread), l.root);
  const std::vector<NodeId> nested{l.fasten, l.f2};
  EXPECT_EQ(l.cell.lowest_common_ancestor(nested), l.fasten);
  EXPECT_FALSE(l.cell.lowest_common_ancestor(std::vector<NodeId>{}).valid());
}

TEST(HtnQueries, PrecedesFollowsSequentialAncestorsOnly) {
  Line l = make_line();
  EXPECT_TRUE(l.cell.precedes(l.insert_engine, l.f1));
  EXPECT_TRUE(l.cell.precedes(l.insert_cover, l.f3));
  EXPECT_FALSE(l.cell.precedes(l.f1, l.f2));  // independent siblings
  EXPECT_FALSE(l.cell.precedes(l.f1, l.insert_cover));
  EXPECT_FALSE(l.cell.precedes(l.fasten, l.f1));  // nested: an ancestor does not precede its own task
  EXPECT_FALSE(l.cell.precedes(l.f1, l.f1));
}
