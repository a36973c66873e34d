// `mend eval`: the suites through the harness, as tables, JSON and the HTML report, a dev and a held-back split
// side by side with every setting and 95 % intervals over seeds; a bad suite refused at its place; with an LLM
// configured, its code and tree formats scored next to the case-based generator.
#include "chat_server.hpp"
#include "cli_support.hpp"

using namespace mend::test;

namespace {

std::string suite() { return (source_dir() / "examples/suites/atv.yaml").string(); }
std::string heldout() { return (source_dir() / "examples/suites/atv-heldout.yaml").string(); }

}  // namespace

TEST(EvalCli, OneCategoryAsJsonAndReport) {
  TempDir dir;
  const auto report = dir.path / "eval.html";
  auto r = run_mend({"eval", suite(), "--only", "motion", "--samples", "50", "--json", "--report", report.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "eval: no LLM configured")) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  ASSERT_EQ(j.at("splits").size(), 1u);
  const auto& dev = j["splits"][0];
  EXPECT_EQ(dev.at("split"), "dev");
  EXPECT_EQ(dev.at("nominal_makespan"), 977);
  EXPECT_EQ(dev.at("nominal_spread").at("samples"), 50);
  ASSERT_EQ(dev.at("scenarios").size(), 10u);
  ASSERT_EQ(dev.at("categories").size(), 1u);
  const auto& motion = dev["categories"].at("motion");
  EXPECT_EQ(motion.at("scenarios"), 8) << "the two seeded scenarios are counted apart";
  EXPECT_EQ(dev.at("seeded").at("scenarios"), 2);
  std::size_t accepted = 0;
  for (const auto& s : dev["scenarios"]) {
    if (!s.at("seeded").get<bool>()) accepted += s.at("success").get<bool>() ? 1 : 0;
    if (s.at("route") != "failed") EXPECT_EQ(s.at("spread").at("samples"), 50) << s.at("name");
    EXPECT_TRUE(s.at("scored").contains("case-based"));
    if (s.at("success").get<bool>()) EXPECT_GT(s.at("makespan_human").get<double>(), s.at("makespan").get<double>()) << s.at("name");
  }
  EXPECT_DOUBLE_EQ(motion.at("accepted_share").at("mean").get<double>(), static_cast<double>(accepted) / 8);
  EXPECT_GE(accepted, 6u);
  const std::string page = read_text(report);
  for (const char* part : {"The splits side by side", "Settings", "median 120 s", "dev: success per category (paper Fig. 9)",
                           "paper Table I", "paper Fig. 10", "Robustness", "<th>mend t_gen</th>",
                           "<th>mend measured (s)</th>", "def recovery_", "<svg"})
    EXPECT_TRUE(contains(page, part)) << part;
}

TEST(EvalCli, TheTablesNameThePapersFigures) {
  auto r = run_mend({"eval", suite(), "--only", "part", "--samples", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"Success per category (paper Fig. 9):", "the paper's LLM", "+0.03t ± 0.03t",
                           "t', the new makespan (paper Fig. 10):", "Case study (paper Section VII-E):",
                           "mend on this suite's cell: engine leak at its detection time (its own seed withheld)",
                           "915", "+14 %", "922", "lognormal, median 120 s", "one seed, so no interval"})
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
  const auto& scored = j["splits"][0]["categories"]["motion"].at("scored_share");
  ASSERT_TRUE(scored.contains("llm-code") && scored.contains("llm-tree")) << scored.dump();
  for (const auto& s : j["splits"][0]["scenarios"])
    if (s.at("name") == "caliper misaligned") EXPECT_TRUE(s["scored"]["llm-code"].at("success").get<bool>()) << s.dump(2);
  EXPECT_LT(scored.at("llm-code").at("mean").get<double>(), 1) << "one answer for every contingency fits few of them";
  EXPECT_GT(server.requests().size(), 10u);
}

TEST(EvalCli, TwoSplitsSideBySideWithEverySettingAndIntervalsOverSeeds) {
  TempDir dir;
  const auto report = dir.path / "eval.html";
  auto r = run_mend({"eval", suite(), heldout(), "--only", "agent", "--samples", "0", "--seeds", "2", "--json",
                     "--report", report.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  ASSERT_EQ(j.at("splits").size(), 2u);
  EXPECT_EQ(j["splits"][0].at("split"), "dev");
  EXPECT_EQ(j["splits"][1].at("split"), "held-back");
  EXPECT_EQ(j["splits"][1].at("seeded").at("scenarios"), 0) << "no held-back scenario has a seed of its own";
  EXPECT_EQ(j["splits"][1].at("scenarios").size(), 14u) << "7 agent scenarios, 2 seeds";
  const auto& settings = j.at("settings");
  EXPECT_EQ(settings.at("seeds"), (nlohmann::json{1, 2}));
  EXPECT_EQ(settings.at("samples"), 0);
  EXPECT_EQ(settings.at("k"), 3);
  EXPECT_EQ(settings.at("time_limit_s"), 10);
  EXPECT_EQ(settings.at("review").at("median_s"), 30);
  EXPECT_EQ(settings.at("instruction_writing").at("median_s"), 60);
  EXPECT_EQ(settings.at("availability").at("median_s"), 120);
  EXPECT_EQ(settings.at("human_programming_share_of_t").at("source"), "the paper's Table I, human column");
  const auto& agent = j["splits"][1]["categories"].at("agent");
  EXPECT_EQ(agent.at("t_gen_share_of_t").at("seeds"), 2);
  EXPECT_FALSE(agent.at("t_gen_share_of_t").at("ci95_half_width").is_null());
  EXPECT_FALSE(agent.at("t_gen_measured_s").is_null());
  EXPECT_FALSE(agent.at("t_gen_simulated_s").is_null());
  ASSERT_FALSE(j.at("side_by_side").empty());
  EXPECT_TRUE(j["side_by_side"][0].contains("dev (atv line contingencies)")) << j["side_by_side"][0].dump();
  EXPECT_TRUE(j["side_by_side"][0].contains("held-back (atv line held-back contingencies)"));
  const std::string page = read_text(report);
  for (const char* part : {"The splits side by side", "held-back: success per category", "sigma 0.75", "k = 3",
                           "CI ±"})
    EXPECT_TRUE(contains(page, part)) << part;

  auto text = run_mend({"eval", suite(), heldout(), "--only", "agent", "--samples", "0", "--seeds", "2"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* part : {"The splits side by side:", "dev (atv line contingencies)",
                           "held-back (atv line held-back contingencies)", "mend t_gen measured (s)",
                           "mend t_gen simulated (s)", "seeds 1 to 2 per split", "median 30 s", "median 60 s",
                           "median 120 s", "the expert who writes an instruction and the human programmer",
                           "the paper's Table I, human column", "Student's t over the seeds", "CI ±",
                           "== held-back: 7 scenarios"})
    EXPECT_TRUE(contains(text.out, part)) << part << "\n" << text.out;
}

TEST(EvalCli, TwoSuitesOfOneSplitAreRefused) {
  auto r = run_mend({"eval", suite(), suite(), "--only", "agent", "--samples", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "are both the split 'dev': give each suite its own split: key")) << r.err;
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
  const auto& rows = j.at("splits").at(0).at("llm_answers");
  ASSERT_EQ(rows.size(), 2u) << rows.dump(2);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("scenarios asked"), "10") << row.dump();
    EXPECT_EQ(row.at("first answer valid"), "0/10 (0 %)") << row.dump();
    EXPECT_EQ(row.at("valid after repair rounds"), "10/10 (100 %)") << row.dump();
  }
  for (const auto& s : j["splits"][0]["scenarios"]) {
    EXPECT_FALSE(s["scored"]["llm-code"].at("first_answer_valid").get<bool>()) << s.dump(2);
    EXPECT_TRUE(s["scored"]["llm-code"].at("valid_after_repair").get<bool>()) << s.dump(2);
  }
}
