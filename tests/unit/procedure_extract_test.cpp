// Raw LLM answers: the extractor finds the procedures and says what it skipped.
#include "procedure_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/procedure/extract.hpp>
#include <mend/procedure/syntax.hpp>

#include <algorithm>

using namespace mend::procedure;

namespace {
bool skipped(const Extraction& x, const std::string& reason, int line) {
  for (const auto& s : x.skipped)
    if (s.reason.find(reason) != std::string::npos && s.first_line <= line && line <= s.last_line) return true;
  return false;
}
bool noted(const Extraction& x, const std::string& what) {
  return std::any_of(x.notes.begin(), x.notes.end(), [&](const std::string& n) { return n.find(what) != std::string::npos; });
}
std::string all_notes(const Extraction& x) {
  std::string s;
  for (const auto& n : x.notes) s += n + "\n";
  return s;
}
}  // namespace

TEST(ProcedureExtract, ProseFencesGluedFunctionsAndTrailingCalls) {
  const std::string answer =
      "Sure! Here is the procedure you asked for:\n"                                                  // 1
      "```python\n"                                                                                  // 2
      "def recovery_screw_not_found():\n"                                                            // 3
      "    toolset.add_node(planning_node, 'recovery-screw_not_found', 'sequential')\n"              // 4
      "    toolset.add_node('recovery-screw_not_found', 'recovery-pick_new_screw', 'atomic', agent='r1', "
      "duration=8)def recovery_r2_down():\n"                                                         // 5
      "    toolset.set_agent_state('r2', 'unavailable')\n"                                           // 6
      "\n"                                                                                           // 7
      "recovery_screw_not_found()\n"                                                                 // 8
      "toolset.export_new_htn()\n"                                                                   // 9
      "```\n"                                                                                        // 10
      "This first asks for a new screw.\n";                                                          // 11
  auto x = extract(answer, "answer.md");
  ASSERT_EQ(x.procedures.size(), 2u);
  EXPECT_EQ(x.procedures[0].name, "recovery_screw_not_found");
  EXPECT_EQ(x.procedures[0].operations.size(), 2u);
  EXPECT_EQ(x.procedures[1].name, "recovery_r2_down");
  EXPECT_EQ(x.procedures[1].operations.size(), 1u);
  EXPECT_EQ(x.procedures[1].operations[0].mark.line, 6);  // marks point into the answer
  EXPECT_TRUE(skipped(x, "prose", 1));
  EXPECT_TRUE(skipped(x, "trailing call", 8));
  EXPECT_TRUE(skipped(x, "trailing call", 9));
  EXPECT_TRUE(skipped(x, "prose", 11));
  ASSERT_EQ(x.notes.size(), 1u);
  EXPECT_NE(x.notes[0].find("line 5"), std::string::npos) << x.notes[0];
}

TEST(ProcedureExtract, BadFunctionIsSkippedWithTheParserMessageAndOthersKept) {
  const std::string answer = mend::test::fig5() + "\ndef broken():\n    import os\n\n" + mend::test::fig6() +
                             "\ndef recovery_part_collision():\n    toolset.export_new_htn()\n";
  auto line_of = [&](const std::string& what) {
    return 1 + static_cast<int>(std::count(answer.begin(), answer.begin() + answer.find(what), '\n'));
  };
  auto x = extract(answer);
  ASSERT_EQ(x.procedures.size(), 3u);
  EXPECT_EQ(x.procedures[1].name, "recovery_part_collision");
  EXPECT_EQ(x.procedures[1].contingency.name, "part collision");
  EXPECT_EQ(x.procedures[2].name, "recovery_part_collision_2");  // kept, renamed, with a note
  EXPECT_TRUE(skipped(x, "could not parse", line_of("def broken")));
  EXPECT_TRUE(skipped(x, "only toolset.<method>(...) calls", line_of("def broken")));
  ASSERT_EQ(x.notes.size(), 1u);
  EXPECT_NE(x.notes[0].find("renamed `recovery_part_collision_2`"), std::string::npos) << x.notes[0];
}

TEST(ProcedureExtract, IndentedFunctionAndJsonFence) {
  const std::string answer =
      "Here you go:\n  def recovery_a():\n      toolset.add_agent_model('t', 'H', 4)\n\n"
      "```json\n{\"name\": \"recovery_b\", \"operations\": [{\"op\": \"set_agent_state\", \"agent\": \"r1\", "
      "\"state\": \"available\"}]}\n```\n";
  auto x = extract(answer);
  ASSERT_EQ(x.procedures.size(), 2u);
  EXPECT_EQ(x.procedures[0].name, "recovery_a");
  EXPECT_EQ(x.procedures[0].operations[0].mark.column, 7);
  EXPECT_EQ(x.procedures[1].name, "recovery_b");
}

TEST(ProcedureExtract, NothingFound) {
  auto x = extract("I cannot help with that.\nimport os\n");
  EXPECT_TRUE(x.procedures.empty());
  EXPECT_TRUE(skipped(x, "prose", 1));
  EXPECT_TRUE(skipped(x, "import", 2));
}

// Answers as models really write them, beyond the procedure language: each form is read, with a note.

TEST(ProcedureExtractModelForms, ToolsetCallsWithoutADefAreOneProcedureNamedAfterItsFirstNode) {
  const std::string answer =
      "To handle the missing screw, the following calls can be used:\n"                           // 1
      "\n"                                                                                        // 2
      "# add the recovery subtree\n"                                                              // 3
      "toolset.add_node(planning_node, 'recovery-screw_not_found', 'sequential')\n"               // 4
      "toolset.add_node('recovery-screw_not_found', 'recovery-scan_workspace',\n"                 // 5
      "                 'atomic', agent='H', duration=6)\n"                                       // 6
      "# and ask for a new one\n"                                                                 // 7
      "toolset.add_node('recovery-screw_not_found', 'recovery-pick_new_screw', 'atomic', agent='r1', duration=8)\n"
      "toolset.export_new_htn()\n"                                                                // 9
      "\n"
      "This first scans the workspace.\n";                                                        // 11
  auto x = extract(answer, "a.md");
  ASSERT_EQ(x.procedures.size(), 1u) << all_notes(x);
  EXPECT_EQ(x.procedures[0].name, "recovery_screw_not_found");
  ASSERT_EQ(x.procedures[0].operations.size(), 3u);
  EXPECT_EQ(x.procedures[0].operations[1].mark.line, 5);  // marks still point into the answer
  EXPECT_EQ(x.procedures[0].operations[1].mark.column, 1);
  EXPECT_EQ(x.procedures[0].mark.line, 4);
  EXPECT_TRUE(noted(x, "lines 4-9) were read as one procedure, `recovery_screw_not_found`")) << all_notes(x);
  EXPECT_TRUE(skipped(x, "prose", 1));
  EXPECT_TRUE(skipped(x, "prose", 11));
  // Only a trailer: not a procedure, still said.
  auto trailer = extract("def recovery_a():\n    toolset.set_agent_state('r2', 'unavailable')\n\ntoolset.export_new_htn()\n");
  ASSERT_EQ(trailer.procedures.size(), 1u);
  EXPECT_TRUE(skipped(trailer, "trailing call", 4));
}

TEST(ProcedureExtractModelForms, ReturnAtTheEndIsDroppedAndAGluedDefAfterItSplit) {
  const std::string answer =
      "def r3_not_available():\n"                                        // 1
      "    toolset.set_agent_state('r3', 'unavailable')\n"               // 2
      "    return r3_not_availabledef r3_is_back():\n"                   // 3
      "    toolset.set_agent_state('r3', 'available')\n"                 // 4
      "    return\n";                                                    // 5
  auto x = extract(answer);
  ASSERT_EQ(x.procedures.size(), 2u) << all_notes(x);
  EXPECT_EQ(x.procedures[0].name, "r3_not_available");
  EXPECT_EQ(x.procedures[1].name, "r3_is_back");
  EXPECT_EQ(x.procedures[1].operations.size(), 1u);
  EXPECT_TRUE(noted(x, "line 3: `return r3_not_available` at the end of the function was dropped")) << all_notes(x);
  EXPECT_TRUE(noted(x, "line 5: `return` at the end")) << all_notes(x);
  EXPECT_TRUE(noted(x, "line 3: a function glued")) << all_notes(x);
  EXPECT_TRUE(x.skipped.empty());
  // A return in the middle is not the end of a procedure: the parser refuses the function, and says why.
  auto middle = extract("def f():\n    return\n    toolset.set_agent_state('r3', 'unavailable')\n");
  EXPECT_TRUE(middle.procedures.empty());
  EXPECT_TRUE(skipped(middle, "could not parse", 1));
}

TEST(ProcedureExtractModelForms, TwoFunctionsOfOneNameAreBothKept) {
  const std::string answer =
      "def recovery_r2_down():\n    toolset.set_agent_state('r2', 'unavailable')\n"
      "\nOr, if r2 comes back soon:\n\n"
      "def recovery_r2_down():\n    toolset.set_agent_state('r2', 'unavailable', until=120)\n";
  auto x = extract(answer);
  ASSERT_EQ(x.procedures.size(), 2u);
  EXPECT_EQ(x.procedures[0].name, "recovery_r2_down");
  EXPECT_EQ(x.procedures[1].name, "recovery_r2_down_2");
  EXPECT_TRUE(noted(x, "a second procedure named `recovery_r2_down` (lines 6-7) was renamed `recovery_r2_down_2`"))
      << all_notes(x);
}

TEST(ProcedureExtractModelForms, AListOfAgentsMakesEachOneCapableWithTheGivenDuration) {
  const std::string answer =
      "def recovery_pick():\n"
      "    toolset.add_node(planning_node, 'recovery-pick_new_screw', 'atomic', agent=['r1', 'H'], duration=8)\n"
      "    toolset.add_agent_model('insert_screw1', ['r2', 'H'], 12)\n"
      "    toolset.set_agent_state(['r1', 'r2'], 'unavailable')\n";
  auto x = extract(answer);
  ASSERT_EQ(x.procedures.size(), 1u) << (x.skipped.empty() ? "" : x.skipped[0].reason);
  const auto& ops = x.procedures[0].operations;
  ASSERT_EQ(ops.size(), 6u);
  EXPECT_EQ(std::get<AddNode>(ops[0].op).agent, "r1");
  EXPECT_EQ(std::get<AddAgentModel>(ops[1].op), (AddAgentModel{"recovery-pick_new_screw", "H", 8.0}));
  EXPECT_EQ(std::get<AddAgentModel>(ops[2].op), (AddAgentModel{"insert_screw1", "r2", 12.0}));
  EXPECT_EQ(std::get<AddAgentModel>(ops[3].op), (AddAgentModel{"insert_screw1", "H", 12.0}));
  EXPECT_EQ(std::get<SetAgentState>(ops[5].op).agent, "r2");
  // The canonical code says the same with one agent per call, and reads back equal.
  auto again = parse_code(print_code(x.procedures));
  ASSERT_TRUE(again) << again.error().str();
  EXPECT_EQ(again->front(), x.procedures[0]);
  // What a list may not be, by name.
  auto bad = parse_code("def f():\n    toolset.add_node(planning_node, 'a', 'atomic', agent=[], duration=3)\n");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().str().find("the list of agents is empty"), std::string::npos) << bad.error().str();
  bad = parse_code("def f():\n    toolset.add_node(planning_node, ['a'], 'atomic')\n");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().str().find("an argument must be a quoted string"), std::string::npos) << bad.error().str();
}

TEST(ProcedureExtractModelForms, OrderNumberIsRefusedByNameWithTheFix) {
  auto x = extract("def recovery_a():\n    toolset.add_node(planning_node, 'recovery-a', 'atomic', agent='H', "
                   "duration=3, order_number=2)\n");
  EXPECT_TRUE(x.procedures.empty());
  ASSERT_EQ(x.skipped.size(), 1u);
  EXPECT_NE(x.skipped[0].reason.find("`order_number` is not supported"), std::string::npos) << x.skipped[0].reason;
  auto direct = parse_code("def recovery_a():\n    toolset.add_node(planning_node, 'a', 'atomic', order_number=2)\n");
  ASSERT_FALSE(direct);
  EXPECT_NE(direct.error().str().find("write position=N"), std::string::npos) << direct.error().str();
  EXPECT_NE(direct.error().str().find("line 2:52:"), std::string::npos) << direct.error().str();
}

TEST(ProcedureExtractModelForms, AParameterIsBoundFromTheContingency) {
  const std::string answer =
      "def r3_not_available(agent):\n"
      "    toolset.set_agent_state(agent, 'unavailable')\n"
      "    toolset.add_node(planning_node, 'recovery-wait_for_repair', 'atomic', agent='H', duration=30)\n";
  mend::model::Contingency c;
  c.agent = "r3";
  auto x = extract(answer, "a.py", c);
  ASSERT_EQ(x.procedures.size(), 1u) << (x.skipped.empty() ? "" : x.skipped[0].reason);
  EXPECT_EQ(std::get<SetAgentState>(x.procedures[0].operations[0].op).agent, "r3");
  EXPECT_EQ(std::get<AddNode>(x.procedures[0].operations[1].op).agent, "H");  // a quoted 'agent=' stays as written
  EXPECT_TRUE(noted(x, "line 1: the parameters of `r3_not_available` were bound from the contingency")) << all_notes(x);
  // The function's own contingency lines come first.
  auto own = parse_code("# contingency.agent: r5\n" + answer, {}, c);
  ASSERT_TRUE(own) << own.error().str();
  EXPECT_EQ(std::get<SetAgentState>(own->front().operations[0].op).agent, "r5");
  // No contingency names an agent: said precisely.
  auto unbound = extract(answer);
  ASSERT_TRUE(unbound.procedures.empty());
  ASSERT_EQ(unbound.skipped.size(), 1u);
  EXPECT_NE(unbound.skipped[0].reason.find("the parameter `agent` is bound from the contingency, which names no agent"),
            std::string::npos)
      << unbound.skipped[0].reason;
  auto unknown = parse_code("def f(speed):\n    toolset.set_agent_state('r3', 'unavailable')\n");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().str().find("`speed` is not a contingency field"), std::string::npos) << unknown.error().str();
}

TEST(ProcedureExtractModelForms, DictionariesAndOpsJsonOutsideAFenceAreRead) {
  // A bare ops object (what a server holding the model to the JSON schema returns).
  auto x = extract("{\"name\": \"recovery_a\", \"operations\": [\n"
                   "  {\"op\": \"set_agent_state\", \"agent\": \"r2\", \"state\": \"unavailable\"}]}\n");
  ASSERT_EQ(x.procedures.size(), 1u) << all_notes(x);
  EXPECT_EQ(x.procedures[0].name, "recovery_a");
  // A Python dictionary assigned to the procedure's name, as models write the tree baseline.
  x = extract("```python\nrecovery_b = {\n    'policy': {'id': 'recovery-b', 'type': 'sequential', 'children': [\n"
              "        {'id': 'recovery-check_b', 'type': 'atomic', 'agent': 'H', 'duration': 4}]}}\n```\n");
  ASSERT_EQ(x.procedures.size(), 1u) << all_notes(x);
  EXPECT_EQ(x.procedures[0].name, "recovery_b");
  EXPECT_TRUE(noted(x, "the dictionary assigned to `recovery_b` was read as procedure `recovery_b`")) << all_notes(x);
  // One that is never closed is skipped with the likely cause.
  x = extract("Here it is:\n{\"recovery_c\": {\"policy\": {\"id\": \"recovery-c\",\n");
  EXPECT_TRUE(x.procedures.empty());
  EXPECT_TRUE(skipped(x, "never closed (was the answer cut off?)", 2));
  // Prose in brackets is still prose.
  x = extract("[Note] the robot stops.\n");
  EXPECT_TRUE(skipped(x, "prose", 1));
}
