#include "contingency_fixtures.hpp"

#include <mend/contingency/prepare.hpp>
#include <mend/model/validate.hpp>

#include <gtest/gtest.h>

#include <algorithm>

using namespace mend::model;
using mend::contingency::added_work;
using mend::contingency::prepare;
using mend::contingency::Prepared;

using namespace mend::test;

TEST(Prepare, EngineDefectUnderTheCoverUndoesAndRedoesTheCoverWork) {
  Line l = make_line();
  ExecutionState s = at_leak(l);

  auto r = prepare(l.cell, s, {.failed = l.f3, .access = {l.engine}});
  ASSERT_TRUE(r) << r.error().str();
  const Cell& c = r->cell;
  // Before a procedure is attached the recovery is the only empty node.
  EXPECT_EQ(validate(c).str().find("handling-fasten_cover3' has no children") != std::string::npos, true);
  EXPECT_EQ(validate(c).error_count(), 1u) << validate(c).str();
  // Undo: the trip, then the fastenings newest first, then the cover's removal; the pick needs no task.
  EXPECT_EQ(names(c, r->undo), (std::vector<std::string>{"undo-transfer_to_repair_cell", "undo-unfasten_cover2",
                                                          "undo-unfasten_cover1", "undo-remove_cover"}));
  EXPECT_EQ(names(c, r->undone_originals),
            (std::vector<std::string>{"fasten_cover2", "fasten_cover1", "insert_cover", "pick_cover"}));
  // Redo: the trip back, then the cover work again in its own structure, including the failed fastening.
  EXPECT_EQ(names(c, r->redo),
            (std::vector<std::string>{"redo-transfer_from_repair_cell", "redo-pick_cover", "redo-insert_cover",
                                      "redo-fasten_cover1", "redo-fasten_cover2", "redo-fasten_cover3"}));
  // Disassembly is done by the rules' agent; the trips by the mobile platform with the rules' duration.
  EXPECT_EQ(c.node(r->undo[1]).capabilities.front().agent, l.human);
  EXPECT_EQ(c.node(r->undo[0]).capabilities.front().agent, l.mobile);
  EXPECT_EQ(c.node(r->undo[0]).capabilities.front().duration->mean(), 20);
  // The failed attempt is history; the contingency operation took its place, before the wheel.
  auto f3 = c.find_node("fasten_cover3");
  ASSERT_TRUE(f3);
  EXPECT_EQ(r->state.status(*f3), TaskStatus::done);
  EXPECT_EQ(c.path(*f3), "line/cover_step/fasten_cover/contingency-fasten_cover3/fasten_cover3");
  EXPECT_TRUE(c.precedes(r->redo.back(), *c.find_node("mount_wheel")));
  EXPECT_TRUE(c.precedes(*c.find_node("insert_cover"), r->undo.front()));
  EXPECT_EQ(c.path(r->planning_node), "line/cover_step/fasten_cover/contingency-fasten_cover3/handling-fasten_cover3");
}

TEST(Prepare, FailedFirstChildOfSequentialKeepsLaterSiblingsAfter) {
  Line l = make_line();
  ExecutionState s;
  s.now = 5;
  mark_done(s, l.insert_engine, l.robot, 0);
  s.tasks[l.pick_cover] = {TaskStatus::failed, l.robot, 5.0, std::nullopt};
  auto r = prepare(l.cell, s, {.failed = l.pick_cover});
  ASSERT_TRUE(r) << r.error().str();
  const Cell& c = r->cell;
  EXPECT_TRUE(r->undo.empty());
  EXPECT_EQ(names(c, r->redo), (std::vector<std::string>{"redo-pick_cover"}));
  // The regular siblings keep their place: insert and fasten still follow the whole contingency operation.
  EXPECT_TRUE(c.precedes(r->redo.front(), *c.find_node("insert_cover")));
  EXPECT_TRUE(c.precedes(r->redo.front(), *c.find_node("fasten_cover1")));
  EXPECT_TRUE(c.precedes(*c.find_node("insert_engine"), r->redo.front()));
  EXPECT_EQ(c.node(c.node(r->contingency_op).parent).name, "cover_step");
}

TEST(Prepare, CompositeFailureMovesItsPendingWorkIntoTheRedo) {
  Line l = make_line();
  ExecutionState s;
  s.now = 25;
  for (NodeId t : {l.insert_engine, l.pick_cover, l.insert_cover}) mark_done(s, t, l.robot, 0);
  mark_done(s, l.f1, l.robot, 15);
  auto r = prepare(l.cell, s, {.failed = l.fasten});
  ASSERT_TRUE(r) << r.error().str();
  mend::contingency::finish(*r);  // no procedure attached: the empty recovery goes
  const Cell& c = r->cell;
  EXPECT_TRUE(validate(c).items.empty()) << validate(c).str();
  // fasten_cover1 is done history inside the failed node; 2 and 3 were pending and now exist only as redo.
  EXPECT_FALSE(c.find_node("fasten_cover2"));
  EXPECT_EQ(names(c, r->redo), (std::vector<std::string>{"redo-fasten_cover2", "redo-fasten_cover3"}));
  EXPECT_EQ(c.node(c.node(r->redo.front()).parent).kind, NodeKind::independent);
}

TEST(Prepare, SecondContingencyInTheSameRunGetsFreshIds) {
  Line l = make_line();
  ExecutionState s;
  s.tasks[l.pick_cover] = {TaskStatus::failed, l.robot, 0.0, 5.0};
  auto first = prepare(l.cell, s, {.failed = l.pick_cover});
  ASSERT_TRUE(first);
  mend::contingency::finish(*first);
  NodeId redo = first->redo.front();
  first->state.tasks[redo] = {TaskStatus::failed, l.robot, 10.0, 12.0};
  auto second = prepare(first->cell, first->state, {.failed = redo});
  ASSERT_TRUE(second) << second.error().str();
  EXPECT_TRUE(second->cell.find_node("redo-redo-pick_cover"));
  EXPECT_TRUE(second->cell.find_node("contingency-redo-pick_cover"));
  mend::contingency::finish(*second);
  EXPECT_TRUE(validate(second->cell).items.empty()) << validate(second->cell).str();
}

TEST(Prepare, RootCannotBeSplit) {
  Line l = make_line();
  auto r = prepare(l.cell, {}, {.failed = l.root});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("is the HTN root"), std::string::npos);
}

TEST(Prepare, TwoContingenciesTogetherUndoAndRedoEachTaskOnceDeepestFirst) {
  Line l = make_line();
  ExecutionState s = at_leak(l);
  const mend::contingency::Request cracked_cover{.failed = l.f3, .access = {l.cover}, .name = "cracked_cover"};
  const mend::contingency::Request engine_leak{.failed = l.f3, .access = {l.engine}, .name = "engine_leak"};

  auto cover_alone = prepare(l.cell, s, cracked_cover);
  auto engine_alone = prepare(l.cell, s, engine_leak);
  auto both = prepare(l.cell, s, std::vector{cracked_cover, engine_leak});
  ASSERT_TRUE(cover_alone && engine_alone && both);
  const Cell& c = both->cell;
  // The engine sits under the cover: its repair is deeper and goes first, whatever the request order.
  ASSERT_EQ(both->planning_nodes.size(), 2u);
  EXPECT_EQ(c.node(both->planning_nodes[1]).name, "handling-engine_leak");
  const auto& kids = c.node(both->contingency_op).children;
  auto at = [&](NodeId n) { return std::find(kids.begin(), kids.end(), n) - kids.begin(); };
  EXPECT_LT(at(both->planning_nodes[1]), at(both->planning_nodes[0]));
  // Each original is undone at most once and redone at most once.
  auto unique = [](std::vector<NodeId> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) == v.end();
  };
  EXPECT_TRUE(unique(both->undone_originals));
  EXPECT_TRUE(unique(both->redone_originals));
  EXPECT_EQ(both->undone_originals.size(), engine_alone->undone_originals.size());
  // Combined derived work is not more than the two handled one by one (here: strictly less).
  EXPECT_LT(added_work(*both), added_work(*cover_alone) + added_work(*engine_alone));
  EXPECT_EQ(added_work(*both), added_work(*engine_alone));
}

TEST(Prepare, DoneWorkInsideAFailedCompositeIsUndoneWhenTheRepairNeedsAccess) {
  Line l = make_line();
  ExecutionState s = at_leak(l);
  s.tasks.erase(l.f3);  // the leak is seen before the third fastening starts
  s.now = 25;
  auto r = prepare(l.cell, s, {.failed = l.fasten, .access = {l.engine}});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_EQ(names(r->cell, r->undo), (std::vector<std::string>{"undo-transfer_to_repair_cell", "undo-unfasten_cover2",
                                                                "undo-unfasten_cover1", "undo-remove_cover"}));
  // Every cover task is redone once: the undone ones and the pending third fastening.
  EXPECT_EQ(r->redo.size(), 6u);
  EXPECT_FALSE(r->cell.find_node("fasten_cover3"));
}
