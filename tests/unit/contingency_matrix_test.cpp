// The split on every parent kind and failed position, and several contingencies at once: each result keeps
// the HTN's orderings, validates, and its re-plan passes the independent checker.
#include "contingency_fixtures.hpp"

#include <mend/check/check.hpp>
#include <mend/contingency/recover.hpp>
#include <mend/model/validate.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/schedule/snapshot.hpp>

#include <gtest/gtest.h>

using namespace mend::test;
using mend::contingency::Handling;

namespace {

mend::procedure::Procedure repair(const std::string& id, const std::string& agent) {
  auto parsed = mend::procedure::parse_code("def recovery_" + id + "():\n    toolset.add_node(planning_node, \"recovery-" +
                                            id + "\", \"atomic\", agent='" + agent + "', duration=4)\n");
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().str());
  return parsed->front();
}

void expect_checked(const mend::contingency::Recovery& r) {
  EXPECT_TRUE(validate(r.cell).items.empty()) << validate(r.cell).str();
  auto problems = mend::check::check_schedule(r.cell, r.state, r.plan.schedule);
  EXPECT_FALSE(problems.has_errors()) << problems.str();
}

struct Case {
  NodeKind kind;
  int failed;  // 0, 1, 2: first, middle, last child
};

class SplitMatrix : public ::testing::TestWithParam<Case> {};

// root: sequential[before, P(kind)[c0, c1, c2], after], two robots; c0 done, the failed child failed.
TEST_P(SplitMatrix, KeepsEveryOrderingAndPassesTheChecker) {
  const Case k = GetParam();
  Cell cell;
  AgentId r1 = cell.add_agent({.name = "r1", .kind = AgentKind::robot});
  AgentId r2 = cell.add_agent({.name = "r2", .kind = AgentKind::robot});
  NodeId root = cell.add_node("root", NodeKind::sequential, NodeId{});
  NodeId before = cell.add_node("before", NodeKind::atomic, root);
  NodeId parent = cell.add_node("P", k.kind, root);
  std::vector<NodeId> c;
  for (int i = 0; i < 3; ++i) c.push_back(cell.add_node("c" + std::to_string(i), NodeKind::atomic, parent));
  cell.add_node("after", NodeKind::atomic, root);
  for (NodeId t : cell.atomic_tasks()) {
    cell.node(t).capabilities.push_back({r1, Duration::fixed(3), {}});
    cell.node(t).capabilities.push_back({r2, Duration::fixed(5), {}});
  }
  // History: `before` 0-3 on r1, then the children before the failed one, 3 s each on r1; the failed
  // child's attempt on r2 started after them and stopped at now.
  ExecutionState s;
  s.tasks[before] = {TaskStatus::done, r1, 0.0, 3.0};
  for (int j = 0; j < k.failed; ++j) s.tasks[c[j]] = {TaskStatus::done, r1, 3.0 + 3 * j, 6.0 + 3 * j};
  const double start = 3.0 + 3 * k.failed;
  s.now = start + 2;
  s.tasks[c[k.failed]] = {TaskStatus::failed, r2, start, s.now};

  Handling h{.contingency = {.name = "fault", .failed = "c" + std::to_string(k.failed)},
             .procedure = repair("fault", "r1")};
  mend::contingency::RecoverOptions options;
  options.plan.time_limit_s = 0.5;  // ample: the exact search proves these in milliseconds
  auto r = mend::contingency::recover(cell, s, {h}, options);
  ASSERT_TRUE(r) << r.error().str();
  expect_checked(*r);
  EXPECT_EQ(r->plan.schedule.status, mend::schedule::Status::optimal);
  const Cell& out = r->cell;
  NodeId redo = *out.find_node("redo-c" + std::to_string(k.failed));
  NodeId fix = *out.find_node("recovery-fault");
  EXPECT_TRUE(out.precedes(fix, redo));
  EXPECT_TRUE(out.precedes(*out.find_node("before"), fix));
  EXPECT_TRUE(out.precedes(redo, *out.find_node("after")));
  EXPECT_EQ(out.node(out.node(*out.find_node("contingency-c" + std::to_string(k.failed))).parent).kind, k.kind);
  for (int i = 0; i < 3; ++i) {
    if (i == k.failed) continue;
    NodeId sibling = *out.find_node("c" + std::to_string(i));
    if (k.kind == NodeKind::sequential) {  // siblings keep their side of the failed node
      EXPECT_EQ(out.precedes(sibling, fix), i < k.failed) << "c" << i;
      EXPECT_EQ(out.precedes(redo, sibling), i > k.failed) << "c" << i;
    } else {
      EXPECT_FALSE(out.precedes(sibling, fix));
      EXPECT_FALSE(out.precedes(redo, sibling));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKindsAndPositions, SplitMatrix,
                         ::testing::Values(Case{NodeKind::sequential, 0}, Case{NodeKind::sequential, 1},
                                           Case{NodeKind::sequential, 2}, Case{NodeKind::parallel, 0},
                                           Case{NodeKind::parallel, 1}, Case{NodeKind::parallel, 2},
                                           Case{NodeKind::independent, 0}, Case{NodeKind::independent, 1},
                                           Case{NodeKind::independent, 2}),
                         [](const auto& info) {
                           return std::string(to_string(info.param.kind)) + "_child" +
                                  std::to_string(info.param.failed);
                         });

}  // namespace

TEST(Recover, ThreeContingenciesAtOnceUndoEachTaskOnce) {
  Line l = make_line();
  ExecutionState s = at_leak(l);
  auto hand = [&](const std::string& name, const std::string& part) {
    return Handling{.contingency = {.name = name, .failed = "fasten_cover3", .part = part},
                    .procedure = repair(name, "fix_H")};
  };
  auto r = mend::contingency::recover(l.cell, s,
                                      {hand("cracked_cover", "cover"), hand("engine_leak", "engine"),
                                       hand("loose_screw", "")});
  ASSERT_TRUE(r) << r.error().str();
  expect_checked(*r);
  std::vector<std::string> undone = r->undone_originals;
  std::sort(undone.begin(), undone.end());
  EXPECT_EQ(std::adjacent_find(undone.begin(), undone.end()), undone.end());
  EXPECT_EQ(r->undone_originals.size(), 4u);
  EXPECT_EQ(r->recovery.size(), 3u);
  EXPECT_LE(r->derived_work_s, r->separate_derived_work_s);
}

TEST(Recover, TheSameContingencyTwiceInARun) {
  Line l = make_line();
  Handling h{.contingency = {.name = "jam", .failed = "pick_cover"}, .procedure = repair("jam", "fix_H")};
  ExecutionState s;
  s.now = 5;
  mark_done(s, l.insert_engine, l.robot, 0);
  s.tasks[l.pick_cover] = {TaskStatus::failed, l.robot, 5.0, 5.0};
  auto first = mend::contingency::recover(l.cell, s, {h});
  ASSERT_TRUE(first) << first.error().str();
  expect_checked(*first);
  // The redo jams too, when the re-plan starts it: the same contingency again, on the redo task.
  NodeId redo = *first->cell.find_node("redo-pick_cover");
  double redo_start = 0;
  for (const auto& a : first->plan.schedule.assignments)
    if (a.task == redo) redo_start = a.start;
  ExecutionState again = mend::schedule::state_at(first->plan.schedule, redo_start + 1);
  for (const auto& [task, progress] : first->state.tasks)
    if (progress.status == TaskStatus::done) again.tasks[task] = progress;
  again.tasks[redo] = {TaskStatus::failed, l.robot, redo_start, redo_start + 1};
  Handling h2{.contingency = {.name = "jam", .failed = "redo-pick_cover"}, .procedure = repair("jam_again", "fix_H")};
  auto second = mend::contingency::recover(first->cell, again, {h2});
  ASSERT_TRUE(second) << second.error().str();
  expect_checked(*second);
  EXPECT_TRUE(second->cell.find_node("handling-jam#2"));
  EXPECT_TRUE(second->cell.find_node("redo-redo-pick_cover"));
}
