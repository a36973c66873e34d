// The judge against what a scenario requires (verb + object, agents, durations, return times, sides), the
// requirements file's reader, and the judge's own check on the project's negative and positive procedures.
#include "evaluate_fixtures.hpp"

#include <mend/evaluate/judge.hpp>
#include <mend/evaluate/judge_check.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/procedure/syntax.hpp>

#include <algorithm>

using namespace mend;

namespace {

using test::atv;
using test::parsed;

bool has(const std::vector<std::string>& findings, const std::string& text) {
  return std::ranges::any_of(findings, [&](const std::string& f) { return f.find(text) != std::string::npos; });
}

std::expected<model::Suite, model::Error> read_suite(const std::filesystem::path& file) {
  return io::read_suite(file, [](const std::filesystem::path&) -> std::expected<const model::Cell*, model::Error> {
    return &atv();
  });
}

const model::Suite& dev_suite() {
  static const auto suite = read_suite(test::source_dir() / "examples/suites/atv.yaml");
  EXPECT_TRUE(suite) << suite.error().str();
  return *suite;
}

const model::SuiteScenario& scenario(const model::Suite& suite, const std::string& name) {
  return *std::ranges::find(suite.scenarios, name, &model::SuiteScenario::name);
}

std::string recovery(const std::string& tasks) {
  return "def recovery_x():\n"
         "    toolset.add_node(planning_node, \"recovery-x\", \"sequential\")\n" + tasks;
}

std::string task(const std::string& id, const std::string& agent, double duration) {
  return "    toolset.add_node(\"recovery-x\", \"recovery-" + id + "\", \"atomic\", agent=\"" + agent +
         "\", duration=" + std::to_string(duration) + ")\n";
}

}  // namespace

// The engine leak "fixed" by a 1 s check has every property `expect` states (an inspect step): only the
// required actions reject it.
TEST(JudgeRequirements, ACheckThatDoesNothingPassesExpectButNotTheRequirements) {
  model::SuiteScenario s = scenario(dev_suite(), "engine leak");
  const auto p = parsed(recovery(task("check_nothing", "tech_L", 1)));
  const auto with = evaluate::judge_procedure(s, atv(), {}, p);
  EXPECT_TRUE(has(with, "it has no replace of engine by tech_X")) << with.front();
  EXPECT_TRUE(has(with, "it has no inspect of engine by tech_X (recovery-check_nothing is done by tech_L)"));
  EXPECT_TRUE(has(with, "it gives work to tech_L, which must take no part"));
  s.requirements.reset();
  EXPECT_EQ(evaluate::judge_procedure(s, atv(), {}, p), std::vector<std::string>{}) << "expect alone accepts it";

  const auto good = parsed(recovery(task("locate_leak", "tech_X", 10) + task("exchange_crankcase_gasket", "tech_X", 25)));
  EXPECT_EQ(evaluate::judge_procedure(scenario(dev_suite(), "engine leak"), atv(), {}, good), std::vector<std::string>{});
}

TEST(JudgeRequirements, TheObjectIsThePartOrTaskNamedAndTheSideMustBeTheContingencys) {
  const auto& s = scenario(dev_suite(), "wheel fr defective");
  const auto other = parsed(recovery(task("remove_wheel_rr", "arm_J1", 6) + task("fit_new_wheel_rr", "arm_J1", 6)));
  const auto findings = evaluate::judge_procedure(s, atv(), {}, other);
  EXPECT_TRUE(has(findings, "it has no remove of wheel_fr"));
  EXPECT_TRUE(has(findings, "it has no replace of wheel_fr"));
  const auto same = parsed(recovery(task("remove_wheel_fr", "arm_J1", 6) + task("refit_same_wheel_fr", "arm_J1", 6)));
  EXPECT_TRUE(has(evaluate::judge_procedure(s, atv(), {}, same), "it has no replace of wheel_fr"))
      << "the same wheel put back is no exchange";
  const auto good = parsed(recovery(task("remove_wheel", "arm_J1", 6) + task("place_new_wheel", "arm_J1", 6)));
  EXPECT_EQ(evaluate::judge_procedure(s, atv(), {}, good), std::vector<std::string>{});

  const auto& light = scenario(dev_suite(), "rear shock leaking");
  const auto right = parsed(recovery(task("remove_right_shock", "arm_D1", 6) + task("place_new_right_shock", "arm_D1", 6)));
  EXPECT_TRUE(has(evaluate::judge_procedure(light, atv(), {}, right), "works on the right side; the contingency is on the left"));
}

TEST(JudgeRequirements, DurationsAndReturnTimesMustBePlausible) {
  const auto& s = scenario(dev_suite(), "light curtain tripped");
  const auto hold = parsed(recovery(task("hold_for_reset", "arm_J1", 0.1) + task("retry_fasten_wheel_fl", "arm_J1", 10)));
  const auto held = evaluate::judge_procedure(s, atv(), {}, hold);
  EXPECT_TRUE(has(held, "recovery-hold_for_reset takes 0.1 s; a plausible wait of J_fasten_wheel_fl takes 10 to 120 s"))
      << testing::PrintToString(held);

  model::SuiteScenario away;
  away.contingency = {.name = "away", .category = model::Category::agent, .agent = "tech_K"};
  away.requirements = model::Requirements{
      .required = {{.action = model::StepKind::set_unavailable, .object = "tech_K", .until = model::SecondsRange{1000, 1700}}}};
  const auto soon = parsed("def r():\n    toolset.set_agent_state(\"tech_K\", \"unavailable\", until=761)\n");
  const auto back = evaluate::judge_procedure(away, atv(), {}, soon);
  EXPECT_TRUE(has(back, "it has tech_K back at 761 s; expected 1000 to 1700 s")) << testing::PrintToString(back);
  away.requirements->required.front() = {.action = model::StepKind::set_unavailable, .object = "tech_K", .no_return = true};
  EXPECT_TRUE(has(evaluate::judge_procedure(away, atv(), {}, soon), "but no return is expected"));
}

TEST(SuiteReader, RequirementsAreCheckedAtTheirPlace) {
  test::TempDir dir;
  dir.file("req.yaml", "scenarios:\n"
                       "  - name: a\n"
                       "    required:\n"
                       "      - {action: dance, object: wheel_fl}\n"
                       "      - {action: fasten, object: wheel_zz, agent: arm_Z9, duration_s: [9, 3]}\n"
                       "      - {action: fasten, object: wheel_fl, until_s: none}\n"
                       "  - name: nobody\n");
  const auto file = dir.file("suite.yaml", "suite: t\ncell: " + (test::source_dir() / "examples/cells/atv.yaml").string() +
                                               "\nrequirements: req.yaml\nscenarios:\n"
                                               "  - {name: a, category: motion, at: 10, failed: A_place_frame, expect: {}}\n"
                                               "  - {name: b, category: motion, at: 10, failed: A_place_frame, expect: {}}\n");
  auto r = read_suite(file);
  ASSERT_FALSE(r);
  const std::string text = r.error().str();
  for (const char* part : {"req.yaml:4:", "error: 'dance' is not an action", "'wheel_zz' is not a part or task of the cell",
                           "'arm_Z9' is not an agent of the cell", "'duration_s' must be [LO, HI] seconds",
                           "'until_s' is only for set_unavailable", "'nobody' is not a scenario of the suite",
                           "scenario 'b' has no requirements in"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

// Every procedure of the negative set is rejected and every known-good one accepted, each applied in situ as
// `mend eval` applies it, on both suites.
TEST(JudgeCheck, EveryNegativeIsRejectedAndEveryPositiveAccepted) {
  std::size_t negatives = 0;
  for (const char* name : {"atv.yaml", "atv-heldout.yaml"}) {
    auto suite = read_suite(test::source_dir() / "examples/suites" / name);
    ASSERT_TRUE(suite) << suite.error().str();
    auto cases = suite->judge_cases;
    for (auto& c : evaluate::seed_cases(*suite)) cases.push_back(std::move(c));
    evaluate::EvalOptions options;
    options.samples = 0;
    auto check = evaluate::check_judge(*suite, atv(), cases, options);
    ASSERT_TRUE(check) << check.error().str();
    for (const auto& c : check->cases) {
      if (!c.judge_case.correct) EXPECT_EQ(c.inapplicable, "") << c.judge_case.file << ": every negative applies cleanly";
      EXPECT_TRUE(c.right()) << name << ": " << c.judge_case.file.filename().string() << " ("
                             << (c.judge_case.correct ? "correct" : "wrong") << ") "
                             << (c.findings.empty() ? std::string("accepted") : c.findings.front());
    }
    EXPECT_EQ(check->negatives_rejected, check->negatives);
    EXPECT_EQ(check->positives_accepted, check->positives);
    negatives += check->negatives;
  }
  EXPECT_EQ(negatives, 37u) << "the manifest's 37 entries, each for one of the two suites";
}
