// `mend eval`: the suite through the harness, as tables, JSON and the HTML report; a bad suite refused at its
// place; with an LLM configured, its code and tree formats scored next to the case-based generator.
#include "chat_server.hpp"
#include "cli_support.hpp"

using namespace mend::test;

namespace {

std::string suite() { return (source_dir() / "examples/suites/atv.yaml").string(); }

}  // namespace

TEST(EvalCli, OneCategoryAsJsonAndReport) {
  TempDir dir;
  const auto report = dir.path / "eval.html";
  auto r = run_mend({"eval", suite(), "--only", "motion", "--samples", "50", "--json", "--report", report.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "eval: no LLM configured")) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("nominal_makespan"), 977);
  EXPECT_EQ(j.at("nominal_spread").at("samples"), 50);
  ASSERT_EQ(j.at("scenarios").size(), 10u);
  ASSERT_EQ(j.at("categories").size(), 1u);
  const auto& motion = j["categories"].at("motion");
  EXPECT_EQ(motion.at("scenarios"), 10);
  EXPECT_EQ(motion.at("seeded"), 2);
  std::size_t accepted = 0;
  for (const auto& s : j["scenarios"]) {
    accepted += s.at("success").get<bool>() ? 1 : 0;
    EXPECT_EQ(s.at("spread").at("samples"), 50) << s.at("name");
    EXPECT_TRUE(s.at("scored").contains("case-based"));
    if (s.at("success").get<bool>()) EXPECT_GT(s.at("makespan_human").get<double>(), s.at("makespan").get<double>()) << s.at("name");
  }
  EXPECT_EQ(motion.at("accepted"), accepted);
  EXPECT_GE(accepted, 9u);
  EXPECT_TRUE(contains(j.at("human_model").get<std::string>(), "Table I"));
  const std::string page = read_text(report);
  for (const char* part : {"Success per category (paper Fig. 9)", "paper Table I", "paper Fig. 10", "Robustness",
                           "<th>mend t_gen</th>", "def recovery_", "<svg"})
    EXPECT_TRUE(contains(page, part)) << part;
}

TEST(EvalCli, TheTablesNameThePapersFigures) {
  auto r = run_mend({"eval", suite(), "--only", "part", "--samples", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"Success per category (paper Fig. 9):", "paper: LLM", "+0.03t ± 0.03t",
                           "t', the new makespan (paper Fig. 10):", "Case study (paper Section VII-E):",
                           "mend on this suite's cell: engine leak", "915", "+14 %", "922", "lognormal with median 120 s"})
    EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
}

TEST(EvalCli, ABadSuiteIsRefusedAtItsPlace) {
  TempDir dir;
  const auto file = dir.file("bad.yaml", "suite: bad\ncell: " + example("atv.yaml") +
                                             "\nscenarios:\n  - {name: x, category: motion, at: 5, failed: A_place_frame, "
                                             "expect: {steps: [fly]}}\n");
  auto r = run_mend({"eval", file.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "bad.yaml:4:") && contains(r.err, "'fly' is not a kind of step")) << r.err;
  auto missing = run_mend({"eval", (dir.path / "none.yaml").string()});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
}

TEST(EvalCli, AConfiguredLlmIsScoredInBothFormats) {
  ChatServer server;
  const std::string answer = std::string("def recovery_caliper_misaligned():\n"
                "    toolset.add_node(planning_node, \"recovery-caliper_misaligned\", \"sequential\")\n"
                "    toolset.add_node(\"recovery-caliper_misaligned\", \"recovery-move_away_caliper\", \"atomic\", "
                "agent=\"arm_G1\", duration=5)\n"
                "    toolset.add_node(\"recovery-caliper_misaligned\", \"recovery-retry_caliper_mount\", \"atomic\", "
                "agent=\"arm_G1\", duration=10)\n");
  for (int i = 0; i < 100; ++i) server.answer(answer);  // the same answer to every request
  auto r = run_mend({"eval", suite(), "--only", "motion", "--samples", "0", "--json", "--repair-rounds", "0"}, {},
                    {.environment = {{"OPENAI_BASE_URL", server.base_url()}, {"MEND_LLM_MODEL", "loopback"}}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  const auto& scored = j["categories"]["motion"].at("scored");
  ASSERT_TRUE(scored.contains("llm-code") && scored.contains("llm-tree")) << scored.dump();
  for (const auto& s : j["scenarios"])
    if (s.at("name") == "caliper misaligned") EXPECT_TRUE(s["scored"]["llm-code"].at("success").get<bool>()) << s.dump(2);
  EXPECT_LT(scored.at("llm-code").get<int>(), 10) << "one answer for every contingency fits few of them";
  EXPECT_GT(server.requests().size(), 10u);
}

// Validity on the model's first answer is reported apart from validity after the repair rounds: every first
// answer names an agent the cell does not have, every repaired one is valid (the server answers in turn).
TEST(EvalCli, TheModelsFirstAnswersAreCountedApartFromTheRepairedOnes) {
  ChatServer server;
  const std::string valid = "def recovery_x():\n"
                            "    toolset.add_node(planning_node, \"recovery-move_away_arm\", \"atomic\", agent=\"tech_X\", "
                            "duration=5)\n";
  const std::string invalid = "def recovery_x():\n"
                              "    toolset.add_node(planning_node, \"recovery-move_away_arm\", \"atomic\", "
                              "agent=\"nobody\", duration=5)\n";
  for (int i = 0; i < 100; ++i) {
    server.answer(invalid);
    server.answer(valid);
  }
  auto r = run_mend({"eval", suite(), "--only", "motion", "--samples", "0", "--json", "--repair-rounds", "1"}, {},
                    {.environment = {{"OPENAI_BASE_URL", server.base_url()}, {"MEND_LLM_MODEL", "loopback"}}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  const auto& rows = j.at("llm_answers");
  ASSERT_EQ(rows.size(), 2u) << rows.dump(2);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("scenarios asked"), "10") << row.dump();
    EXPECT_EQ(row.at("first answer valid"), "0 (0 %)") << row.dump();
    EXPECT_EQ(row.at("valid after repair rounds"), "10 (100 %)") << row.dump();
  }
  for (const auto& s : j["scenarios"]) {
    EXPECT_FALSE(s["scored"]["llm-code"].at("first_answer_valid").get<bool>()) << s.dump(2);
    EXPECT_TRUE(s["scored"]["llm-code"].at("valid_after_repair").get<bool>()) << s.dump(2);
  }
}
