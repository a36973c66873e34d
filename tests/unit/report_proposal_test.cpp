// The one JSON shape of a proposal (a candidate with its re-plan) and of a duration spread.
#include "contingency_fixtures.hpp"

#include <mend/procedure/syntax.hpp>
#include <mend/report/proposal.hpp>
#include <mend/report/run.hpp>

#include <gtest/gtest.h>

using namespace mend::test;
using mend::report::Json;

namespace {

mend::generate::Candidate candidate() {
  const std::string text = R"(def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-inspect_engine", "atomic", agent='fix_H', duration=10)
)";
  auto parsed = mend::procedure::parse_code(text);
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().str());
  mend::generate::Candidate c{.procedure = parsed->front(), .code = text, .score = 0.75};
  c.notes = {"adapted from entry 3"};
  c.example_id = "3";
  c.implausible = {"recovery-inspect_engine: 10 s is below the cell's fastest 12 s"};
  return c;
}

const mend::model::Contingency leak{.name = "engine_leak", .category = mend::model::Category::part,
                                    .failed = "fasten_cover3", .agent = "r1", .part = "engine"};

}  // namespace

TEST(ReportProposal, HoldsTheCandidateAndItsRecoveryInTheRecoveryShape) {
  const Line l = make_line();
  const auto c = candidate();
  mend::contingency::RecoverOptions options;
  options.plan.time_limit_s = 5;
  const auto r = mend::contingency::recover(l.cell, at_leak(l), {{leak, c.procedure}}, options);
  ASSERT_TRUE(r) << r.error().str();
  const Json j = mend::report::proposal({.candidate = c, .recovery = &*r, .entry = 12});
  EXPECT_EQ(j["name"], "recovery_engine_leak");
  EXPECT_EQ(j["score"], 0.75);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["example"], "3");
  EXPECT_EQ(j["implausible"].size(), 1u);
  EXPECT_EQ(j["entry"], 12);
  EXPECT_EQ(j["recovery"], mend::report::recovery(*r, {})) << "the same shape as `mend recover --json`";
  EXPECT_FALSE(j.contains("recovery_error"));
}

TEST(ReportProposal, WithoutARePlanSaysWhyInTheErrorShape) {
  const auto c = candidate();
  const mend::model::Error why{"the candidate does not validate", {}, mend::model::ErrorKind::invalid};
  const Json j = mend::report::proposal({.candidate = c, .not_replanned = &why});
  EXPECT_EQ(j["entry"], nullptr);
  EXPECT_EQ(j["recovery"], nullptr);
  EXPECT_EQ(j["recovery_error"], mend::report::failure({}, why)["error"]);
  EXPECT_EQ(j["recovery_error"]["message"], "the candidate does not validate");
}

TEST(ReportSpread, IsSamplesMeanMinP90Max) {
  const mend::execute::Distribution d{.samples = 200, .mean = 41.5, .min = 38, .p90 = 44.25, .max = 51};
  EXPECT_EQ(mend::report::spread(d).dump(), R"({"samples":200,"mean":41.5,"min":38.0,"p90":44.25,"max":51.0})");
  mend::execute::RobustChoice choice;
  choice.nominal = {"mean durations", {}, d};
  choice.chosen = {"mean + 1 sd", {}, d};
  choice.candidates = 5;
  const Json robust = mend::report::robust(choice, 200);
  EXPECT_EQ(robust["candidates"], 5);
  EXPECT_EQ(robust["chosen"]["planned_on"], "mean + 1 sd");
  EXPECT_EQ(robust["chosen"]["spread"], mend::report::spread(d));
}
