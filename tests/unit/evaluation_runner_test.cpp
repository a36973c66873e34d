// The evaluation's runner and statistics: leave-one-out (a scenario never sees its own seed), the expert's
// availability delay, t_gen's measured and simulated parts, runs over seeds with 95 % t-intervals, seeded
// scenarios reported apart, "-" for a figure with no value, and every setting named.
#include "test_support.hpp"

#include <mend/evaluate/evaluation.hpp>
#include <mend/evaluate/summary.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/suite_io.hpp>

#include <algorithm>
#include <mutex>

using namespace mend;

namespace {

struct AtvSuite {
  std::optional<io::LoadedCell> cell;
  model::Suite suite;
};

// The project's dev suite, reduced to the named scenarios.
AtvSuite atv_suite(const std::vector<std::string>& names) {
  AtvSuite out;
  auto suite = io::read_suite(test::source_dir() / "examples/suites/atv.yaml",
                              [&](const std::filesystem::path& p) -> std::expected<const model::Cell*, model::Error> {
                                auto c = io::load_cell(p);
                                if (!c) return std::unexpected(c.error());
                                out.cell = std::move(*c);
                                return &out.cell->cell;
                              });
  EXPECT_TRUE(suite) << suite.error().str();
  out.suite = std::move(*suite);
  std::erase_if(out.suite.scenarios, [&](const model::SuiteScenario& s) { return std::ranges::find(names, s.name) == names.end(); });
  EXPECT_EQ(out.suite.scenarios.size(), names.size());
  return out;
}

// The case-based generator, remembering the functions of every example it was handed, by contingency.
class ExampleSpy : public generate::Generator {
 public:
  [[nodiscard]] generate::Source source() const override { return inner_.source(); }
  [[nodiscard]] std::expected<generate::Proposal, model::Error> generate(const generate::Request& r) const override {
    for (const auto& e : r.examples) seen_[r.contingency.name].push_back(e.code.substr(0, e.code.find('(')));
    return inner_.generate(r);
  }
  bool saw(const std::string& contingency, const std::string& function) const {
    const auto& s = seen_[contingency];
    return std::ranges::any_of(s, [&](const std::string& code) { return code.find("def " + function) != std::string::npos; });
  }

 private:
  generate::CaseBasedGenerator inner_;
  mutable std::map<std::string, std::vector<std::string>> seen_;
};

std::expected<evaluate::SplitEvaluation, model::Error> run(const AtvSuite& s, const generate::Generator& main,
                                                           const evaluate::EvalOptions& options) {
  static const generate::InstructionReader reader;
  test::TempDir dir;
  auto repo = repository::Repository::open(dir.path / "eval.db");
  if (!repo) return std::unexpected(repo.error());
  return evaluate::evaluate_split(s.suite, s.cell->cell, *repo, {&main, &reader, {{"case-based", &main}}}, options);
}

evaluate::EvalOptions fast() {
  evaluate::EvalOptions o;
  o.samples = 0;
  return o;
}

}  // namespace

TEST(EvalRunner, AScenariosOwnSeedIsNeitherItsExampleNorItsAnswer) {
  // Both are seeded; with its own seed stored, "air in brake lines" is answered from the repository.
  const auto s = atv_suite({"air in brake lines", "transmission bolt torque not reached"});
  const ExampleSpy spy;
  auto split = run(s, spy, fast());
  ASSERT_TRUE(split) << split.error().str();
  ASSERT_EQ(split->runs.size(), 1u);
  EXPECT_EQ(split->seed_procedures, 2u);
  for (const auto& o : split->runs.front().outcomes) {
    EXPECT_TRUE(o.seeded) << o.name;
    EXPECT_NE(o.route, execute::ApprovalRoute::repository) << o.name << ": " << o.origin;
  }
  EXPECT_FALSE(spy.saw("air in brake lines", "recovery_brake_bleeding"));
  EXPECT_TRUE(spy.saw("air in brake lines", "recovery_transmission_torque")) << "the other scenario's seed is an example";
  EXPECT_FALSE(spy.saw("transmission bolt torque not reached", "recovery_transmission_torque"));
  EXPECT_TRUE(spy.saw("transmission bolt torque not reached", "recovery_brake_bleeding"));
}

TEST(EvalRunner, TheExpertWaitsForAvailabilityLikeTheProgrammer) {
  // Its candidates are rejected, so the expert writes the instruction.
  const auto s = atv_suite({"light curtain tripped"});
  const generate::CaseBasedGenerator case_based;
  auto options = fast();
  options.human.availability = {400, 0.01, 600};
  auto split = run(s, case_based, options);
  ASSERT_TRUE(split) << split.error().str();
  const auto& o = split->runs.front().outcomes.front();
  ASSERT_EQ(o.route, execute::ApprovalRoute::instruction) << o.origin;
  EXPECT_NEAR(o.t_expert_wait, 400, 20);
  EXPECT_NEAR(o.t_wait_human, 400, 20);
  EXPECT_GT(o.t_writing, 0);
  EXPECT_GT(o.t_review, 0);
  EXPECT_GT(o.t_measured, 0);
  EXPECT_DOUBLE_EQ(o.t_gen, o.t_measured + o.t_review + o.t_expert_wait + o.t_writing);
}

TEST(EvalRunner, EachSeedIsARunOfItsOwn) {
  const auto s = atv_suite({"shock collision"});
  const generate::CaseBasedGenerator case_based;
  auto options = fast();
  options.seed = 5;
  options.seeds = 3;
  auto split = run(s, case_based, options);
  ASSERT_TRUE(split) << split.error().str();
  ASSERT_EQ(split->runs.size(), 3u);
  EXPECT_EQ(split->runs[0].seed, 5u);
  EXPECT_EQ(split->runs[2].seed, 7u);
  EXPECT_NE(split->runs[0].outcomes.front().t_review, split->runs[1].outcomes.front().t_review);
  const auto summary = evaluate::summarise({*split}, options);
  const auto& motion = summary.per_split.front().figures.categories.at(model::Category::motion);
  EXPECT_EQ(motion.t_gen.seeds, 3u);
  EXPECT_GT(motion.t_gen.half, 0);
}

TEST(EvalStats, TheIntervalIsStudentsTOverSeeds) {
  EXPECT_DOUBLE_EQ(evaluate::t_quantile_975(1), 12.706);
  EXPECT_DOUBLE_EQ(evaluate::t_quantile_975(9), 2.262);
  EXPECT_NEAR(evaluate::t_quantile_975(60), 2.000, 0.003);
  const auto i = evaluate::interval_of({1, 2, 3});
  EXPECT_DOUBLE_EQ(i.mean, 2);
  EXPECT_NEAR(i.half, 4.303 / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(evaluate::interval_of({4}).half, 0);
  EXPECT_EQ(evaluate::interval_of({}).seeds, 0u);
}

namespace {

evaluate::ScenarioOutcome outcome(std::string name, model::Category c, bool seeded, bool handled) {
  evaluate::ScenarioOutcome o;
  o.name = std::move(name);
  o.category = c;
  o.seeded = seeded;
  if (handled) {
    o.route = execute::ApprovalRoute::generated;
    o.t_measured = 0.01;
    o.t_review = 30;
    o.t_gen = 30.01;
    o.t_gen_human = 100;
    o.makespan = 1100;
    o.makespan_human = 1200;
  } else {
    o.findings.push_back("not handled");
  }
  return o;
}

std::string cell_of(const evaluate::Table& t, const std::string& row, const std::string& column) {
  const auto col = std::ranges::find(t.front(), column) - t.front().begin();
  for (const auto& r : t)
    if (r.front() == row) return r.at(static_cast<std::size_t>(col));
  return "(no row " + row + ")";
}

}  // namespace

TEST(EvalStats, SeededScenariosHaveARowOfTheirOwnAndAnEmptyFigureIsADash) {
  evaluate::SplitEvaluation split{.split = "dev", .cell = "c", .seed_procedures = 1, .runs = {}};
  evaluate::Evaluation e;
  e.suite = "s";
  e.nominal = 1000;
  e.scored = {"case-based"};
  e.outcomes = {outcome("a", model::Category::motion, false, true), outcome("b", model::Category::motion, false, false),
                outcome("c", model::Category::motion, true, true), outcome("d", model::Category::misc, false, false)};
  split.runs.push_back(e);
  const auto s = evaluate::summarise({split}, {});
  const auto& x = s.per_split.front();
  EXPECT_EQ(cell_of(x.success, "motion", "accepted"), "1/2 (50 %)");
  EXPECT_EQ(cell_of(x.success, "all without a seed", "accepted"), "1/3 (33 %)");
  EXPECT_EQ(cell_of(x.success, "seeded (own seed withheld)", "accepted"), "1/1 (100 %)");
  EXPECT_EQ(cell_of(x.t_gen, "misc", "mend t_gen"), "-") << "no scenario of misc was handled";
  EXPECT_EQ(cell_of(x.t_gen, "misc", "mend measured (s)"), "-");
  EXPECT_EQ(cell_of(x.t_gen, "motion", "mend measured (s)"), "0.01");
  EXPECT_EQ(cell_of(x.t_gen, "motion", "mend simulated (s)"), "30");
  EXPECT_EQ(cell_of(x.makespan, "misc", "mend t' (s)"), "-");
  EXPECT_EQ(cell_of(s.splits, "accepted, seeded (own seed withheld)", "dev (s)"), "1/1 (100 %)");
}

TEST(EvalStats, EverySettingIsNamedAndThePapersConstantsAreMarked) {
  evaluate::EvalOptions o;
  o.seeds = 10;
  std::string all;
  for (const auto& line : evaluate::settings_text(o)) all += line + "\n";
  for (const char* part : {"seeds 1 to 10", "mean durations", "1000 sampled runs", "k = 3", "time limit 10 s",
                           "review of each candidate (simulated): lognormal, median 30 s, sigma 0.5, capped at 600 s",
                           "the expert who writes an instruction and the human programmer",
                           "median 120 s, sigma 0.75", "writing of an instruction", "median 60 s",
                           "agent +0.1t ± 0.03t", "(the paper's Table I, human column)",
                           "the paper's Table I, LLM column: agent +0.01t ± 0.01t"})
    EXPECT_NE(all.find(part), std::string::npos) << part << "\n" << all;
}
