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
  ASSERT_EQ(x.procedures.size(), 2u);
  EXPECT_EQ(x.procedures[1].name, "recovery_part_collision");
  EXPECT_EQ(x.procedures[1].contingency.name, "part collision");
  EXPECT_TRUE(skipped(x, "could not parse", line_of("def broken")));
  EXPECT_TRUE(skipped(x, "only toolset.<method>(...) calls", line_of("def broken")));
  EXPECT_TRUE(skipped(x, "a second procedure named 'recovery_part_collision'", line_of("toolset.export_new_htn")));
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
