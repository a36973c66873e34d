// A file of raw answers checked as a whole (procedure/answers.hpp): a snippet written here in the form models
// write (functions glued to the end of the previous one, prose and a fence, a call and a `return` after a
// function, two functions of one name), each procedure extracted and validated against the screw cell, and
// every error counted by kind.
#include "procedure_fixtures.hpp"

#include <mend/procedure/answers.hpp>

namespace mend {
namespace {

// Four functions: one valid, one with an agent the cell does not have and a zero duration, one whose second
// node hangs under a parent no line added, and a second function of the first one's name.
constexpr std::string_view answers = R"(
planning_node = toolset.contingency_plan['id']

def cover_dropped():
    # pick the cover up again
    toolset.add_node(planning_node, "recovery-cover_dropped", "sequential")
    toolset.add_node("recovery-cover_dropped", "recovery-pick_cover", "atomic", agent='H', duration=9)
    toolset.export_new_htn()def r1_lost_screw():
    toolset.add_node(planning_node, "recovery-lost_screw", "sequential")
    toolset.add_node("recovery-lost_screw", "recovery-call_operator", "atomic", agent='H7', duration=6)
    toolset.add_node("recovery-lost_screw", "recovery-wait_for_operator", "atomic", agent='r1', duration=0)
    toolset.export_new_htn()

r1_lost_screw()Here is a procedure for the blocked feeder:

```python
def feeder_blocked():
    toolset.add_node(planning_node, "recovery-feeder_blocked", "sequential")
    toolset.add_node("recovery-feeder_unblock", "recovery-clear_feeder", "atomic", agent='r2', duration=5)
    toolset.export_new_htn()
    return feeder_blocked
```
I hope it helps.def cover_dropped():
    toolset.add_node(planning_node, "recovery-cover_dropped_again", "atomic", agent='r1', duration=6)
)";

TEST(CheckAnswers, EveryProcedureOfARawFileIsExtractedValidatedAndItsErrorsCountedByKind) {
  const model::Cell cell = test::screw_cell();
  const auto check = procedure::check_answers(answers, "answers.py", cell);
  std::vector<std::string> names;
  for (const auto& p : check.extraction.procedures) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"cover_dropped", "r1_lost_screw", "feeder_blocked", "cover_dropped_2"}));
  ASSERT_EQ(check.found.size(), 4u);
  EXPECT_EQ(check.valid, 2u) << check.found[1].str() << check.found[2].str();
  EXPECT_FALSE(check.found[0].has_errors()) << check.found[0].str();
  EXPECT_FALSE(check.found[3].has_errors()) << check.found[3].str();

  // The errors, by the validator's own codes: every kind once, each in one procedure.
  std::map<std::string, std::size_t> one_each;
  for (const auto& [code, n] : check.errors) one_each[code] = 1;
  EXPECT_EQ(check.errors, one_each) << testing::PrintToString(check.errors);
  EXPECT_EQ(check.procedures_with, one_each);
  EXPECT_EQ(check.errors.size(), 3u) << testing::PrintToString(check.errors);
  bool unknown_agent = false, zero = false, dangling = false;
  for (const auto& d : check.found[1].items) {
    unknown_agent = unknown_agent || d.message.find("'H7'") != std::string::npos;
    zero = zero || d.message.find("recovery-wait_for_operator") != std::string::npos;
  }
  for (const auto& d : check.found[2].items) dangling = dangling || d.message.find("recovery-feeder_unblock") != std::string::npos;
  EXPECT_TRUE(unknown_agent) << check.found[1].str();
  EXPECT_TRUE(zero) << check.found[1].str();
  EXPECT_TRUE(dangling) << check.found[2].str();

  // What the extractor repaired, by kind: the two glued functions, the dropped `return`, the renamed function.
  EXPECT_EQ(check.repairs.at("a function glued to the previous code at column N was split onto its own line"), 2u)
      << testing::PrintToString(check.repairs);
  EXPECT_EQ(check.repairs.at("`_` at the end of the function was dropped (a procedure returns nothing)"), 1u);
  EXPECT_EQ(check.repairs.at("a second procedure named `_` (lines N-N) was renamed `_`"), 1u);
}

TEST(CheckAnswers, ANoteKindLeavesOutWhereAndWhichNames) {
  EXPECT_EQ(procedure::note_kind("line 12: a second procedure named `x` (lines 12-20) was renamed `x_2`"),
            "a second procedure named `_` (lines N-N) was renamed `_`");
  EXPECT_EQ(procedure::note_kind("prose"), "prose");
}

}  // namespace
}  // namespace mend
