// The evaluation's judge (properties checked by code) and the suite file's reader (located errors).
#include "evaluate_fixtures.hpp"

#include <mend/evaluate/judge.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/procedure/syntax.hpp>

#include <algorithm>

using namespace mend;

namespace {

using test::atv;
using test::parsed;

model::SuiteScenario agent_fault() {
  model::SuiteScenario s;
  s.name = "arm_J2 gripper fault";
  s.contingency = {.name = s.name, .category = model::Category::agent, .agent = "arm_J2"};
  s.expect = {.steps = {model::StepKind::set_unavailable, model::StepKind::reassign}, .unavailable = true,
              .idle_agent = true, .nothing_blocked = true};
  return s;
}

bool has(const std::vector<std::string>& findings, const std::string& text) {
  return std::ranges::any_of(findings, [&](const std::string& f) { return f.find(text) != std::string::npos; });
}

std::string suite_text(const std::string& scenarios, const std::string& extra = "") {
  return "suite: t\ncell: " + (test::source_dir() / "examples/cells/atv.yaml").string() + "\n" + extra +
         "scenarios:\n" + scenarios;
}

std::expected<model::Suite, model::Error> read(const test::TempDir& dir, const std::string& text) {
  const auto file = dir.file("suite.yaml", text);
  return io::read_suite(file, [](const std::filesystem::path&) -> std::expected<const model::Cell*, model::Error> {
    return &atv();
  });
}

}  // namespace

TEST(EvaluateJudge, StepsAreKnownByTheMeaningOfTheirVerbs) {
  using model::StepKind;
  EXPECT_EQ(evaluate::action_of("recovery-move_away_engine"), StepKind::retreat);
  EXPECT_EQ(evaluate::action_of("recovery-retract_axle"), StepKind::retreat);
  EXPECT_EQ(evaluate::action_of("recovery-withdraw_arm"), StepKind::retreat);
  EXPECT_EQ(evaluate::action_of("recovery-back_off_from_disc"), StepKind::retreat);
  EXPECT_EQ(evaluate::action_of("recovery-reattempt_engine_insertion"), StepKind::reattempt);
  EXPECT_EQ(evaluate::action_of("wait_for_reset"), StepKind::wait);
  EXPECT_EQ(evaluate::action_of("recovery-locate_leak"), StepKind::inspect);
  EXPECT_EQ(evaluate::action_of("recovery-remove_wheel_fl"), StepKind::remove);
  EXPECT_EQ(evaluate::action_of("recovery-unbolt_bracket"), StepKind::remove);
  EXPECT_EQ(evaluate::action_of("recovery-exchange_seat"), StepKind::replace);
  EXPECT_EQ(evaluate::action_of("recovery-fit_new_hose"), StepKind::replace);
  EXPECT_EQ(evaluate::action_of("recovery-torque_clamp_bolts"), StepKind::fasten);
  EXPECT_EQ(evaluate::action_of("recovery-re_torque_clamp_bolts"), StepKind::fasten);
  EXPECT_EQ(evaluate::action_of("recovery-screw_rear_fender_screw"), StepKind::fasten) << "a screw is fastened, not replaced";
  EXPECT_EQ(evaluate::action_of("recovery-reconnect_ignition"), StepKind::connect);
  EXPECT_EQ(evaluate::action_of("recovery-top_up_fuel"), StepKind::fill);
  EXPECT_EQ(evaluate::action_of("recovery-move_cart_aside"), StepKind::move_aside);
  EXPECT_EQ(evaluate::action_of("recovery-straighten_handlebar"), StepKind::repair);
  EXPECT_EQ(evaluate::action_of("recovery-fetch_spare_wheel"), StepKind::fetch);
  EXPECT_EQ(evaluate::action_of("recovery-dance"), std::nullopt);
}

TEST(EvaluateJudge, AnAgentFaultProcedureMustIdleTheAgentAndLeaveNothingBlocked) {
  const auto s = agent_fault();
  const model::ExecutionState start;
  const auto good = parsed(
      "def recovery_arm_j2():\n"
      "    toolset.set_agent_state(\"arm_J2\", \"unavailable\")\n"
      "    toolset.add_agent_model(\"J_place_wheel_rl\", \"arm_J1\", 6)\n"
      "    toolset.add_agent_model(\"J_fasten_wheel_rl\", \"arm_J1\", 10)\n"
      "    toolset.add_agent_model(\"J_place_wheel_rr\", \"arm_J1\", 6)\n"
      "    toolset.add_agent_model(\"J_fasten_wheel_rr\", \"arm_J1\", 10)\n");
  EXPECT_EQ(evaluate::judge_procedure(s, atv(), start, good), std::vector<std::string>{});

  const auto partial = parsed(
      "def recovery_arm_j2():\n"
      "    toolset.set_agent_state(\"arm_J2\", \"unavailable\")\n"
      "    toolset.add_agent_model(\"J_place_wheel_rl\", \"arm_J1\", 6)\n");
  const auto blocked = evaluate::judge_procedure(s, atv(), start, partial);
  ASSERT_EQ(blocked.size(), 1u);
  EXPECT_TRUE(has(blocked, "with no agent that can do it (and 24 more)")) << blocked.front();

  const auto busy = parsed(
      "def recovery_arm_j2():\n"
      "    toolset.add_agent_model(\"J_place_wheel_rl\", \"arm_J2\", 6)\n");
  const auto findings = evaluate::judge_procedure(s, atv(), start, busy);
  EXPECT_TRUE(has(findings, "it has no set_unavailable step"));
  EXPECT_TRUE(has(findings, "it does not set arm_J2 unavailable"));
  EXPECT_TRUE(has(findings, "it gives work to arm_J2, which is out of service"));
}

TEST(EvaluateJudge, AllowedAgentsAndReattemptsByTheFailedTasksVerb) {
  model::SuiteScenario s;
  s.contingency = {.name = "bolt torque", .category = model::Category::task, .failed = "C_fasten_transmission",
                   .agent = "tech_C"};
  s.expect = {.steps = {model::StepKind::reattempt}, .agents = {"tech_C"}};
  const auto p = parsed(
      "def recovery_torque():\n"
      "    toolset.add_node(planning_node, \"recovery-torque\", \"sequential\")\n"
      "    toolset.add_node(\"recovery-torque\", \"recovery-fasten_new_bolts\", \"atomic\", agent=\"tech_C\", duration=15)\n"
      "    toolset.add_node(\"recovery-torque\", \"recovery-inspect_bolts\", \"atomic\", agent=\"tech_L\", duration=5)\n");
  const auto findings = evaluate::judge_procedure(s, atv(), {}, p);
  ASSERT_EQ(findings.size(), 1u) << "fasten_new_bolts re-does the fastening";
  EXPECT_EQ(findings.front(), "it gives work to tech_L, which should take no part");
}

TEST(SuiteReader, ProblemsAreReportedAtTheirPlaceWithTheFix) {
  test::TempDir dir;
  auto r = read(dir, suite_text("  - name: a\n"
                                "    category: motion\n"
                                "    at: 10\n"
                                "    failed: A_place_frame\n"
                                "    expect: {steps: [dance], agents: [arm_Z9]}\n"
                                "  - name: a\n"
                                "    category: task\n"
                                "    at: -5\n"
                                "    agent: nobody\n"
                                "    seed: missing.py\n"
                                "    colour: red\n"
                                "    expect: {unavailable: maybe, redo: true}\n",
                                "case_study: {scenario: b}\n"));
  ASSERT_FALSE(r);
  const std::string text = r.error().str();
  for (const char* part : {"suite.yaml:9:22: error: 'dance' is not a kind of step", "use one of set_unavailable, reassign",
                           "'arm_Z9' is not an agent of the cell", "two scenarios are named 'a'",
                           "'at' must be a number of at least 0", "agent 'nobody'", "seed procedure", "is not there",
                           "unknown key 'colour' in a scenario", "'unavailable' must be true or false",
                           "unknown key 'redo' in 'expect'",
                           "the case study 'b' is not a scenario of the suite"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

TEST(SuiteReader, TheProjectsSuiteReads) {
  auto suite = io::read_suite(test::source_dir() / "examples/suites/atv.yaml",
                              [](const std::filesystem::path&) -> std::expected<const model::Cell*, model::Error> {
                                return &atv();
                              });
  ASSERT_TRUE(suite) << suite.error().str();
  EXPECT_EQ(suite->scenarios.size(), 50u);
  EXPECT_EQ(suite->case_study, "engine leak");
  EXPECT_EQ(suite->references.size(), 2u);
  EXPECT_EQ(suite->references[0].makespan, 915);
}

TEST(SuiteReader, SeedsOfNoScenarioAreFilesBesideTheSuite) {
  test::TempDir dir;
  auto r = read(dir, "seeds: [absent.py, {a: 1}]\n" + suite_text("  - name: a\n"
                                                                 "    category: motion\n"
                                                                 "    at: 10\n"
                                                                 "    failed: A_place_frame\n"
                                                                 "    expect: {}\n"));
  ASSERT_FALSE(r);
  const std::string text = r.error().str();
  for (const char* part : {"suite.yaml:1:9: error: seed procedure", "absent.py is not there",
                           "suite.yaml:1:20: error: seed procedure must be given as a path"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

TEST(SuiteReader, TheHeldBackSuiteTakesTheSeedSetAsExamples) {
  auto suite = io::read_suite(test::source_dir() / "examples/suites/atv-heldout.yaml",
                              [](const std::filesystem::path&) -> std::expected<const model::Cell*, model::Error> {
                                return &atv();
                              });
  ASSERT_TRUE(suite) << suite.error().str();
  EXPECT_EQ(suite->scenarios.size(), 35u);
  EXPECT_EQ(suite->seeds.size(), 11u);
  for (const auto& s : suite->scenarios) EXPECT_TRUE(s.seed.empty()) << s.name;
}
