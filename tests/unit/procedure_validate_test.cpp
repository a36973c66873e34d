// Validation against a cell and state, and the transactional apply.
#include "procedure_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/procedure/apply.hpp>
#include <mend/procedure/syntax.hpp>

using namespace mend::procedure;
using mend::model::TaskStatus;

namespace {

Procedure code(const std::string& body_lines) {
  auto parsed = parse_code("def recovery_x():\n" + body_lines, {"p.py"});
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().str());
  return parsed ? parsed->front() : Procedure{};
}

std::string line(const std::string& call) { return "    toolset." + call + "\n"; }

struct Case {
  const char* what;
  std::string body;
  std::string expected;  // substring of the first error (or warning when `warning`)
  int op_line = 0;       // line of that diagnostic
  bool warning = false;
  bool with_state = true;
};

}  // namespace

TEST(ProcedureValidate, Fig5AndFig6AreValidOnACellWithTheirAgents) {
  const auto cell = mend::test::screw_cell();
  const auto state = mend::test::screw_state(cell);
  for (const std::string& text : {mend::test::fig5(), mend::test::fig6()}) {
    auto p = parse_code(text)->front();
    auto found = validate(p, cell, &state);
    EXPECT_FALSE(found.has_errors()) << found.str();
  }
}

TEST(ProcedureValidate, EveryProblemNamesTheOperationAndTheFix) {
  const auto cell = mend::test::screw_cell();
  const auto state = mend::test::screw_state(cell);
  const std::string seq = line("add_node(planning_node, 'rec', 'sequential')");
  const std::vector<Case> cases = {
      {"unknown parent", line("add_node('fasten_covr', 'a', 'atomic', agent='H', duration=3)"),
       "parent 'fasten_covr' is neither in the cell", 2},
      {"unknown parent suggests", line("add_node('fasten_covr', 'a', 'atomic', agent='H', duration=3)"),
       "did you mean 'fasten_cover'?", 2},
      {"atomic parent", line("add_node('inspect_cover', 'a', 'atomic', agent='H', duration=3)"),
       "is an atomic task and cannot have children", 2},
      {"duplicate id in the cell", line("add_node(planning_node, 'screw_screw1', 'atomic', agent='H', duration=3)"),
       "already exists in the cell", 2},
      {"duplicate id in the procedure", seq + line("add_node('rec', 'a', 'atomic', agent='H', duration=3)") +
                                            line("add_node('rec', 'a', 'atomic', agent='H', duration=3)"),
       "already added by operation 2", 4},
      {"wrong type name", line("add_node(planning_node, 'rec', 'sequence')"), "did you mean 'sequential'?", 2},
      {"missing agent", seq + line("add_node('rec', 'pick_x', 'atomic', duration=3)"), "needs an agent", 3},
      {"unknown agent", seq + line("add_node('rec', 'pick_x', 'atomic', agent='r9', duration=3)"),
       "agent 'r9' is not in the cell", 3},
      {"missing duration", seq + line("add_node('rec', 'pick_x', 'atomic', agent='H')"), "needs a duration", 3},
      {"negative duration", seq + line("add_node('rec', 'pick_x', 'atomic', agent='H', duration=-4)"),
       "is not greater than 0", 3},
      {"absurd duration", seq + line("add_node('rec', 'pick_x', 'atomic', agent='H', duration=99999)"),
       "more than the cap", 3},
      {"composite with agent", line("add_node(planning_node, 'rec', 'parallel', agent='H')"),
       "takes no agent or duration", 2},
      {"empty composite", seq, "gets no children", 2},
      {"position past the end", seq + line("add_node('rec', 'pick_x', 'atomic', agent='H', duration=3, position=2)"),
       "position 2 is past the end", 3},
      {"robot transports parts", seq + line("add_node('rec', 'move_to_contingency_cell', 'atomic', agent='r1', duration=9)"),
       "only humans and mobile agents move parts", 3},
      {"insert before done work", line("add_node('fasten_cover', 'pick_x', 'atomic', agent='H', duration=3, position=0)"),
       "before 'place_cover', which is already done", 2},
      {"agent model on done task", line("add_agent_model('place_cover', 'r2', 5)"), "already done", 2},
      {"agent model on composite", line("add_agent_model('fasten_cover', 'r2', 5)"), "only atomic tasks", 2},
      {"agent model twice", line("add_agent_model('screw_screw1', 'r2', 5)"), "can already do", 2},
      {"agent model unknown task", line("add_agent_model('screw_screw2', 'H', 5)"), "did you mean 'screw_screw1'?", 2},
      {"agent model without duration", line("add_agent_model('screw_screw1', 'H')"), "needs a duration", 2},
      {"bad agent state", line("set_agent_state('r2', 'broken')"), "use \"available\" or \"unavailable\"", 2},
      {"until in the past", line("set_agent_state('r2', 'unavailable', until=10)"), "is before now", 2},
      {"until on available", line("set_agent_state('r2', 'available', until=50)"), "only applies to an agent made unavailable", 2},
      {"until beyond the range of times", line("set_agent_state('r2', 'unavailable', until=1e300)"),
       "1e+300 s is beyond the largest time mend handles", 2},
      {"duration beyond the range of times", seq + line("add_node('rec', 'pick_x', 'atomic', agent='H', duration=1e300)"),
       "1e+300 s is beyond the largest time mend handles", 3},
      {"unknown state agent", line("set_agent_state('r7', 'unavailable')"), "did you mean 'r1'?", 2},
      {"empty", line("export_new_htn()"), "has no operations", 1},
      {"unknown verb warns", seq + line("add_node('rec', 'recovery-frobnicate_part', 'atomic', agent='H', duration=3)"),
       "unknown verb 'frobnicate'", 3, true},
      {"short wait warns", seq + line("add_node('rec', 'wait_for_part', 'atomic', agent='H', duration=0.5)"),
       "waits for almost nothing", 3, true},
      {"already available warns", line("set_agent_state('r2', 'available')"), "already available", 2, true},
      {"zero duration is an unknown one", seq + line("add_node('rec', 'wait_for_human', 'atomic', agent='H', duration=0)"),
       "0 s means it is not known", 3, true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const auto p = code(c.body);
    auto found = validate(p, cell, c.with_state ? &state : nullptr);
    const auto severity = c.warning ? mend::model::Severity::warning : mend::model::Severity::error;
    const mend::model::Diagnostic* first = nullptr;
    for (const auto& d : found.items)
      if (d.severity == severity && !first) first = &d;
    ASSERT_NE(first, nullptr) << found.str();
    EXPECT_NE(first->str().find(c.expected), std::string::npos) << found.str();
    EXPECT_FALSE(first->hint.empty()) << found.str();
    EXPECT_EQ(first->mark.line, c.op_line) << found.str();
    if (c.warning) {
      EXPECT_FALSE(found.has_errors()) << found.str();
    }
    if (c.op_line > 1) {
      EXPECT_NE(first->message.find("operation "), std::string::npos) << found.str();
    }
  }
}

TEST(ProcedureValidate, LimitsOnSizeAndIdLength) {
  const auto cell = mend::test::screw_cell();
  std::string body = line("add_node(planning_node, 'rec', 'parallel')");
  for (int i = 0; i < 210; ++i)
    body += line("add_node('rec', 'pick_" + std::to_string(i) + "', 'atomic', agent='H', duration=1)");
  auto found = validate(code(body), cell, nullptr);
  EXPECT_NE(found.str().find("more than the limit of 200"), std::string::npos) << found.str();
  found = validate(code(line("add_node(planning_node, '" + std::string(200, 'a') + "', 'parallel')")), cell, nullptr);
  EXPECT_NE(found.str().find("more than 128"), std::string::npos) << found.str();
}

TEST(ProcedureValidate, AuthorsReadingAcceptsMissingDurationsWithAWarning) {
  auto cell = mend::test::screw_cell();
  const auto p = code(line("add_node(planning_node, 'rec', 'sequential')") +
                      line("add_node('rec', 'recovery-notify_monitor', 'atomic', agent='H')"));
  EXPECT_TRUE(validate(p, cell, nullptr).has_errors());
  ValidateOptions compat;
  compat.allow_missing_durations = true;
  auto found = validate(p, cell, nullptr, compat);
  EXPECT_FALSE(found.has_errors()) << found.str();
  EXPECT_EQ(found.warning_count(), 1u) << found.str();
}

TEST(ProcedureApply, Fig5AttachesUnderTheFailedTasksParent) {
  const auto cell = mend::test::screw_cell();
  const auto state = mend::test::screw_state(cell);
  auto p = parse_code(mend::test::fig5())->front();
  ASSERT_EQ(p.contingency.failed, "insert_screw1");
  auto r = apply(p, cell, state);
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_EQ(r->planning_node, "assembly/fasten_cover");
  ASSERT_EQ(r->diff.added_nodes.size(), 5u);
  EXPECT_EQ(r->diff.added_nodes[0].path, "assembly/fasten_cover/recovery-screw_not_found");
  EXPECT_EQ(r->diff.added_nodes[0].position, 3u);
  EXPECT_EQ(r->diff.added_nodes[4].path, "assembly/fasten_cover/recovery-screw_not_found/recovery-pick_new_screw");
  EXPECT_EQ(r->diff.added_nodes[4].agent, "r1");
  EXPECT_EQ(r->diff.added_nodes[4].duration, 8.0);
  EXPECT_EQ(r->cell.nodes.size(), cell.nodes.size() + 5);
  EXPECT_EQ(r->cell.atomic_tasks().size(), cell.atomic_tasks().size() + 3);
  EXPECT_EQ(cell.nodes.size(), 7u);  // the input is untouched
}

TEST(ProcedureApply, AZeroDurationAppliesWithAWarningToSettleInReview) {
  const auto cell = mend::test::screw_cell();
  const auto state = mend::test::screw_state(cell);
  auto p = parse_code(mend::test::fig5())->front();
  for (auto& op : p.operations)
    if (auto* a = std::get_if<AddNode>(&op.op); a && a->id == "recovery-notify_monitor") a->duration = 0;
  auto r = apply(p, cell, state);
  ASSERT_TRUE(r) << r.error().str();
  ASSERT_EQ(r->warnings.warning_count(), 1u) << r->warnings.str();
  EXPECT_EQ(r->warnings.items[0].code, "unknown-duration");
}

TEST(ProcedureApply, Fig6AppliesAtTheRootByDefaultAndPositionIsHonoured) {
  const auto cell = mend::test::screw_cell();
  auto p = parse_code(mend::test::fig6())->front();
  p.contingency.failed.clear();  // no failed node: planning_node is the root
  std::get<AddNode>(p.operations[0].op).position = 1;  // between bring_plate and fasten_cover
  std::get<AddNode>(p.operations[3].op).position = 0;  // reattempt first among the recovery's children
  auto r = apply(p, cell, {});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_EQ(r->planning_node, "assembly");
  const auto& root = r->cell.node(r->cell.root);
  ASSERT_EQ(root.children.size(), 4u);
  EXPECT_EQ(r->cell.node(root.children[1]).name, "recovery-part_collision");
  const auto& rec = r->cell.node(root.children[1]);
  EXPECT_EQ(r->cell.node(rec.children[0]).name, "recovery-reattempt_motion");
  EXPECT_EQ(r->cell.node(rec.children[1]).name, "recovery-move_away");
}

TEST(ProcedureApply, AllOrNothing) {
  const auto cell = mend::test::screw_cell();
  const auto p = code(line("add_node(planning_node, 'rec', 'sequential')") +
                      line("add_node('rec', 'recovery-pick_screw', 'atomic', agent='H', duration=3)") +
                      line("set_agent_state('r2', 'unavailable')") +
                      line("add_node('rec', 'recovery-place_screw', 'atomic', agent='nobody', duration=3)"));
  auto r = apply(p, cell, {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("nothing was changed"), std::string::npos);
  EXPECT_EQ(r.error().details.error_count(), 1u) << r.error().str();
  EXPECT_NE(r.error().str().find("p.py:5:5"), std::string::npos) << r.error().str();
}

TEST(ProcedureApply, AgentStatesBlockAndUnblockTasks) {
  const auto cell = mend::test::screw_cell();
  const auto state = mend::test::screw_state(cell);
  auto down = apply(code(line("set_agent_state('r2', 'unavailable')")), cell, state);
  ASSERT_TRUE(down) << down.error().str();
  ASSERT_EQ(down->diff.agent_states.size(), 1u);
  EXPECT_EQ(down->diff.agent_states[0].from, "available");
  EXPECT_EQ(down->diff.agent_states[0].to, "unavailable");
  // screw_screw1 only r2 can do; inspect_cover follows it in the sequence.
  EXPECT_EQ(down->newly_blocked,
            (std::vector<std::string>{"assembly/fasten_cover/screw_screw1", "assembly/inspect_cover"}));
  ASSERT_EQ(down->state.unavailable.size(), 1u);
  EXPECT_FALSE(down->state.unavailable[0].until.has_value());

  auto handed_over = apply(code(line("add_agent_model('screw_screw1', 'H', 12)")), down->cell, down->state);
  ASSERT_TRUE(handed_over) << handed_over.error().str();
  EXPECT_EQ(handed_over->newly_unblocked,
            (std::vector<std::string>{"assembly/fasten_cover/screw_screw1", "assembly/inspect_cover"}));
  ASSERT_EQ(handed_over->diff.agent_models.size(), 1u);
  EXPECT_EQ(handed_over->diff.agent_models[0].agent, "H");

  auto back = apply(code(line("set_agent_state('r2', 'available')")), down->cell, down->state);
  ASSERT_TRUE(back) << back.error().str();
  EXPECT_EQ(back->newly_unblocked.size(), 2u);
  EXPECT_EQ(back->state.unavailable[0].until, 31.0);  // the window closes now
}

TEST(ProcedureApply, AuthorsPolicyAppliesToACellWithTheirAgentsInCompatMode) {
  // ATV_shorted_battery: m1 moves, contingency_H undoes, m1 returns (no durations in the authors' file).
  auto cell = mend::test::screw_cell();
  mend::model::Agent h;
  h.name = "contingency_H";
  h.kind = mend::model::AgentKind::human;
  cell.add_agent(h);
  auto p = parse_tree(
               "ATV_shorted_battery:\n  policy:\n    id: recovery-shorted_battery\n    type: sequential\n    children:\n"
               "      - id: move_to_contingency_cell_for_undo\n        type: atomic\n        agent: ['m1']\n"
               "      - id: recovery-shorted_battery_undo\n        type: atomic\n        agent: ['contingency_H']\n"
               "      - id: recovery-return_to_battery_cell\n        type: atomic\n        agent: ['m1']\n")
               ->front();
  ValidateOptions compat;
  compat.allow_missing_durations = true;
  auto r = apply(p, cell, {}, compat);
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_EQ(r->diff.added_nodes.size(), 4u);
  EXPECT_EQ(r->warnings.warning_count(), 3u + 1u) << r->warnings.str();  // 3 missing durations, verb 'shorted'
}
