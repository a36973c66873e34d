// The generate module's plain values: examples to and from procedure files, requests checked against the cell,
// candidates validated and ranked.
#include "procedure_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/generate/example.hpp>
#include <mend/generate/generator.hpp>
#include <mend/procedure/syntax.hpp>

using namespace mend;

TEST(GenerateExample, AnExampleKeepsItsProcedureAndContingency) {
  auto p = procedure::parse_code(test::fig5())->front();
  const auto e = generate::make_example(p, "screw_cell", "seed", "fig5");
  EXPECT_EQ(e.contingency.name, "screw not found");
  EXPECT_EQ(e.contingency.failed, "insert_screw1");
  EXPECT_NE(e.code.find("# contingency.failed: \"insert_screw1\""), std::string::npos) << e.code;
  auto back = generate::parse_example(e);
  ASSERT_TRUE(back) << back.error().str();
  EXPECT_EQ(*back, p);
}

TEST(GenerateExample, CodeThatDoesNotParseNamesTheExample) {
  generate::Example e{"bad-1", "screw_cell", {}, "def recovery_x():\n    import os\n", "human"};
  auto back = generate::parse_example(e);
  ASSERT_FALSE(back);
  EXPECT_NE(back.error().message.find("example bad-1"), std::string::npos) << back.error().str();
  e.code = test::fig5() + test::fig6();
  back = generate::parse_example(e);
  ASSERT_FALSE(back);
  EXPECT_NE(back.error().message.find("holds 2 procedures"), std::string::npos) << back.error().str();
}

TEST(GenerateExample, ProcedureFilesReadAsExamples) {
  auto examples = generate::read_examples((test::source_dir() / "examples/procedures/fig6_part_collision.py").string(),
                                          "screw_cell", "seed");
  ASSERT_TRUE(examples) << examples.error().str();
  ASSERT_EQ(examples->size(), 1u);
  EXPECT_EQ(examples->front().id, "fig6_part_collision/recovery_part_collision");
  EXPECT_EQ(examples->front().contingency.category, model::Category::motion);
  EXPECT_TRUE(generate::parse_example(examples->front()));
  EXPECT_FALSE(generate::read_examples("/nonexistent/x.py", "screw_cell", "seed"));
}

TEST(GenerateRequest, AContingencyNamingWhatTheCellLacksIsRefused) {
  const auto cell = test::screw_cell();
  generate::Request request;
  EXPECT_FALSE(generate::check_request(request));
  request.cell = &cell;
  request.contingency = {.name = "x", .failed = "insert_screw9", .agent = "r7", .part = "bolt"};
  auto checked = generate::check_request(request);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().details.error_count(), 3u) << checked.error().str();
  EXPECT_NE(checked.error().str().find("insert_screw9"), std::string::npos);
  request.contingency = {.name = "x", .failed = "insert_screw1", .agent = "r1"};
  EXPECT_TRUE(generate::check_request(request));
}

TEST(GenerateRank, ValidFirstThenByScoreWithoutRepeats) {
  const auto cell = test::screw_cell();
  const auto state = test::screw_state(cell);
  generate::Request request;
  request.cell = &cell;
  request.state = &state;
  auto fig5 = procedure::parse_code(test::fig5())->front();
  auto fig6 = procedure::parse_code(test::fig6())->front();
  auto broken = fig6;
  broken.name = "recovery_broken";
  std::get<procedure::AddNode>(broken.operations[1].op).agent = "nobody";
  std::vector<generate::Candidate> candidates;
  candidates.push_back(generate::make_candidate(broken, request, 0.99, {}));
  candidates.push_back(generate::make_candidate(fig6, request, 0.5, {}));
  candidates.push_back(generate::make_candidate(fig5, request, 0.7, {}));
  candidates.push_back(generate::make_candidate(fig5, request, 0.6, {}));  // the same operations again
  EXPECT_FALSE(candidates[0].valid());
  generate::rank(candidates, 5);
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_EQ(candidates[0].procedure.name, "recovery_screw_not_found");
  EXPECT_DOUBLE_EQ(candidates[0].score, 0.7);
  EXPECT_EQ(candidates[1].procedure.name, "recovery_part_collision");
  EXPECT_EQ(candidates[2].procedure.name, "recovery_broken");
  generate::rank(candidates, 1);
  EXPECT_EQ(candidates.size(), 1u);
}
