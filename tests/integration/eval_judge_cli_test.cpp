// `mend eval` on a suite that names a negative set: the judge's precision and recall after the tables and
// under each split's `judge` in the JSON, with the case it got wrong named.
#include "cli_support.hpp"

using namespace mend::test;

TEST(EvalJudgeCli, TheJudgesPrecisionAndRecallArePrinted) {
  const std::string suite = (source_dir() / "examples/suites/atv.yaml").string();
  auto r = run_mend({"eval", suite, "--only", "part", "--samples", "0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  const auto& judge = j.at("splits").at(0).at("judge");
  EXPECT_EQ(judge.at("negatives"), 4) << "the part negatives written for atv.yaml";
  EXPECT_EQ(judge.at("negatives_rejected"), 4);
  EXPECT_EQ(judge.at("positives"), 2) << "the engine leak and vent hose seeds";
  EXPECT_EQ(judge.at("positives_accepted"), 2);
  EXPECT_EQ(judge.at("recall"), 1.0);
  EXPECT_EQ(judge.at("precision"), 1.0);
  for (const auto& c : judge.at("cases"))
    if (c.at("file") == "part_check_nothing_engine_leak.py")
      EXPECT_TRUE(c.at("rejected").get<bool>() && !c.at("findings").empty()) << c.dump();

  auto text = run_mend({"eval", suite, "--only", "part", "--samples", "0"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "The judge on known procedures of " + suite +
                                     ": 4 of 4 wrong ones rejected (recall 1), 2 of 2 correct ones accepted (precision 1)"))
      << text.out;
}
