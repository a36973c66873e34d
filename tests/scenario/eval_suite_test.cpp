// Golden runs of the evaluation suite (examples/suites/atv.yaml) through the harness behind `mend eval`: one
// scenario per category, in a repository of the suite's nine seeds but the scenario's own, with mean durations. Each must be
// accepted on the route stated, end at the makespan stated, and leave a sound trace (every task done once,
// none on an agent that was away, every undone task redone: the harness's findings would say otherwise).
#include "test_support.hpp"

#include <mend/evaluate/evaluation.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/suite_io.hpp>

#include <algorithm>
#include <iostream>

using namespace mend;

namespace {

struct Golden {
  std::string name;
  execute::ApprovalRoute route;
  double makespan;  // t', to 0.1 s
  std::size_t undo, redo;
};

}  // namespace

TEST(EvalSuite, OneScenarioPerCategoryIsAcceptedAtItsGoldenMakespan) {
  const auto root = test::source_dir();
  std::optional<io::LoadedCell> loaded;
  auto suite = io::read_suite(root / "examples/suites/atv.yaml",
                              [&](const std::filesystem::path& p) -> std::expected<const model::Cell*, model::Error> {
                                auto c = io::load_cell(p);
                                if (!c) return std::unexpected(c.error());
                                loaded = std::move(*c);
                                return &loaded->cell;
                              });
  ASSERT_TRUE(suite) << suite.error().str();
  ASSERT_EQ(suite->scenarios.size(), 50u);
  std::map<model::Category, int> per_category, seeds;
  for (const auto& s : suite->scenarios) {
    ++per_category[*s.contingency.category];
    if (!s.seed.empty()) ++seeds[*s.contingency.category];
  }
  for (const auto& [c, n] : per_category) EXPECT_EQ(n, 10) << model::to_string(c);
  EXPECT_EQ(seeds.size(), 5u) << "every category has a seed";

  test::TempDir dir;
  auto repo = repository::Repository::open(dir.path / "eval.db");
  ASSERT_TRUE(repo) << repo.error().str();
  auto seed_set = evaluate::read_seeds(*suite);
  ASSERT_TRUE(seed_set) << seed_set.error().str();
  EXPECT_EQ(seed_set->procedures(), 9u);

  const std::vector<Golden> golden{
      {"arm_J2 gripper fault", execute::ApprovalRoute::generated, 1053.0, 0, 1},
      {"rear axle bolt loose", execute::ApprovalRoute::generated, 1054.9, 0, 1},
      {"shock collision", execute::ApprovalRoute::generated, 1016.8, 0, 1},
      // The judge rejects the case-based candidates (they give work to tech_C, which the scenario does not
      // allow); the expert is called.
      {"transmission leak", execute::ApprovalRoute::instruction, 1427.8, 0, 1},
      // The expert waits for availability (lognormal, median 120 s), then writes the instruction.
      {"light curtain tripped", execute::ApprovalRoute::instruction, 1096.0, 0, 1},
  };
  model::Suite reduced = *suite;
  std::erase_if(reduced.scenarios, [&](const model::SuiteScenario& s) {
    return std::ranges::none_of(golden, [&](const Golden& g) { return g.name == s.name; });
  });
  ASSERT_EQ(reduced.scenarios.size(), golden.size());
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  evaluate::EvalOptions options;
  options.samples = 50;
  auto e = evaluate::evaluate(reduced, loaded->cell, *repo, *seed_set, {&case_based, &reader, {{"case-based", &case_based}}},
                              options);
  ASSERT_TRUE(e) << e.error().str();
  EXPECT_EQ(e->nominal, 977);
  ASSERT_EQ(e->outcomes.size(), golden.size());
  for (std::size_t i = 0; i < golden.size(); ++i) {
    const auto& o = e->outcomes[i];
    const auto& g = golden[i];
    std::cout << "  " << o.name << ": " << evaluate::route_name(o) << ", t' " << o.makespan << " s, " << o.undo << " undo, " << o.redo
              << " redo, t_gen " << o.t_gen << " s, human t' " << o.makespan_human << " s\n";
    EXPECT_EQ(o.name, g.name);
    EXPECT_TRUE(o.success()) << o.name << ": " << (o.findings.empty() ? std::string(evaluate::route_name(o)) : o.findings.front());
    EXPECT_EQ(o.route, g.route) << o.name;
    // t' includes t_gen, and t_gen the generator's real wall time (milliseconds here): hence the tolerance.
    EXPECT_NEAR(o.makespan, g.makespan, 1.0) << o.name;
    EXPECT_EQ(o.undo, g.undo) << o.name;
    EXPECT_EQ(o.redo, g.redo) << o.name;
    // With a generated procedure the human programmer's delay is the longer; when the expert is called in
    // after three reviews, it need not be.
    if (g.route == execute::ApprovalRoute::generated)
      EXPECT_GT(o.makespan_human, o.makespan) << o.name << ": the human's delay is longer";
    EXPECT_EQ(o.spread.samples, 50u);
    EXPECT_LE(o.spread.min, o.spread.p90);
  }
  // The repository is as it was: the seeds and what each scenario stored were rolled back.
  auto entries = repo->list();
  ASSERT_TRUE(entries);
  EXPECT_EQ(entries->size(), 0u);
}
