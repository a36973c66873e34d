// The proposing use case and the one way a generator's answer is stored (execute::store_proposal, shared
// with the run's pipeline), without the command line: candidates re-planned and stored as proposed with their
// attempts, every attempt kept once, the auto-approve policy's approval simulated, usage errors named.
#include "repository_fixtures.hpp"

#include <mend/execute/pipeline.hpp>
#include <mend/execute/proposal_store.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/usecase/propose.hpp>

#include <gtest/gtest.h>

using namespace mend;

namespace {

const model::Cell& atv() { return test::repo::example_atv_cell(); }

struct Seeded : test::repo::SeededAtvRepository {
  std::string count(const std::string& where) const {
    return test::repo::sql_value(file, "SELECT COUNT(*) FROM " + where);
  }
};

usecase::ProposalRequest engine_leak() {
  const auto folder = test::source_dir() / "examples";
  usecase::ProposalRequest r;
  r.detection = {.cell = {.path = (folder / "cells/atv.yaml").string()},
                 .detection = {.at = 871.0},
                 .contingency_file = (folder / "scenarios/atv_engine_leak/contingency.yaml").string(),
                 .plan = {.time_limit_s = 1}};
  return r;
}

// Answers with fixed candidates and attempts, as an LLM generator would after repair rounds.
struct FixedGenerator : generate::Generator {
  generate::Proposal answer;
  generate::Source source() const override { return generate::Source::llm_code; }
  std::expected<generate::Proposal, model::Error> generate(const generate::Request&) const override { return answer; }
};

model::Attempt attempt(model::AttemptOutcome outcome, std::string answer) {
  return {.generator = "llm-code", .prompt = "p", .raw_answer = std::move(answer), .outcome = outcome};
}

// An LLM's answer after one repair round: the first request gave no code, the second two valid candidates
// (the case-based generator's two best for the inputs).
generate::Proposal two_candidates_after_a_failed_request(const usecase::ProposalInputs& in,
                                                         const repository::Repository& repo) {
  const generate::CaseBasedGenerator case_based;
  generate::Proposal answer{.source = generate::Source::llm_code, .generator = "llm-code"};
  answer.attempts = {attempt(model::AttemptOutcome::invalid, "not code"),
                     attempt(model::AttemptOutcome::valid, "two procedures")};
  auto asked = usecase::generator_request(in, repo);
  EXPECT_TRUE(asked);
  if (!asked) return answer;
  auto offline = case_based.generate(*asked);
  EXPECT_TRUE(offline && offline->candidates.size() >= 2);
  if (!offline || offline->candidates.size() < 2) return answer;
  answer.candidates = {offline->candidates[0], offline->candidates[1]};
  for (auto& c : answer.candidates) c.attempt = 1;
  return answer;
}

}  // namespace

TEST(UsecasePropose, EveryValidCandidateIsReplannedAndStoredAsProposedNothingApproved) {
  Seeded seeded;
  auto in = usecase::read_proposal_inputs(engine_leak());
  ASSERT_TRUE(in) << in.error().error.str();
  const generate::CaseBasedGenerator generator;
  auto r = usecase::propose(*in, seeded.repo, generator);
  ASSERT_TRUE(r) << r.error().error.str();
  ASSERT_TRUE(r->confident());
  ASSERT_EQ(r->offers.size(), r->proposal.candidates.size());
  EXPECT_FALSE(r->examples.empty());
  EXPECT_GT(r->nominal_makespan, 0);
  for (const auto& o : r->offers) {
    ASSERT_TRUE(o.entry);
    ASSERT_TRUE(o.preview.recovery) << o.preview.problem->str();
    EXPECT_GT(o.preview.recovery->plan.schedule.makespan, 0);
  }
  EXPECT_FALSE(r->auto_approved);
  EXPECT_EQ(seeded.count("procedures WHERE status = 'proposed'"), std::to_string(r->offers.size()));
  EXPECT_EQ(seeded.count("procedures WHERE status = 'approved'"), "11");
  // One attempt per offline candidate, each with its entry.
  EXPECT_EQ(seeded.count("attempts"), std::to_string(r->offers.size()));
  EXPECT_EQ(seeded.count("attempts WHERE procedure IS NULL"), "0");
}

TEST(UsecasePropose, TheAutoApprovePolicyApprovesTheBestCompleteCandidateAsASimulation) {
  Seeded seeded;
  auto request = engine_leak();
  request.auto_approve = true;
  auto in = usecase::read_proposal_inputs(request);
  ASSERT_TRUE(in) << in.error().error.str();
  const generate::CaseBasedGenerator generator;
  auto r = usecase::propose(*in, seeded.repo, generator);
  ASSERT_TRUE(r) << r.error().error.str();
  ASSERT_TRUE(r->auto_approved);
  EXPECT_EQ(*r->auto_approved, *r->offers.front().entry);
  auto e = seeded.repo.get(*r->auto_approved);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->status, repository::Status::approved);
  EXPECT_TRUE(e->review->simulated);
  EXPECT_EQ(e->review->reviewer, "auto-approve policy");
}

TEST(UsecasePropose, UsageAndInputFailuresAreToldApart) {
  auto request = engine_leak();
  request.instruction = "move away\x1b";
  auto refused = usecase::read_proposal_inputs(request);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, usecase::Failure::Kind::usage);
  EXPECT_NE(refused.error().error.message.find("the instruction"), std::string::npos);

  request = engine_leak();
  request.detection.contingency_file = "no-such-contingency.yaml";
  refused = usecase::read_proposal_inputs(request);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, usecase::Failure::Kind::input);
  EXPECT_EQ(refused.error().input, "no-such-contingency.yaml");

  request = engine_leak();
  request.example_cells = {{.path = "no-such-cell.yaml"}};
  refused = usecase::read_proposal_inputs(request);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().input, "no-such-cell.yaml");
}

// Two candidates of one answer and a failed request before it: the failed request is kept on its own, the
// answer once, with its first candidate; the second candidate is stored without an attempt of its own.
TEST(StoreProposal, EveryAttemptIsKeptOnceInTheOrderMade) {
  Seeded seeded;
  auto in = usecase::read_proposal_inputs(engine_leak());
  ASSERT_TRUE(in);
  FixedGenerator llm;
  llm.answer = two_candidates_after_a_failed_request(*in, seeded.repo);
  ASSERT_EQ(llm.answer.candidates.size(), 2u);
  auto r = usecase::propose(*in, seeded.repo, llm);
  ASSERT_TRUE(r) << r.error().error.str();
  ASSERT_TRUE(r->offers[0].entry && r->offers[1].entry);
  EXPECT_EQ(seeded.count("attempts"), "2");
  EXPECT_EQ(seeded.count("attempts WHERE procedure IS NULL AND raw_answer = 'not code'"), "1");
  EXPECT_EQ(seeded.count("attempts WHERE procedure = " + std::to_string(*r->offers[0].entry)), "1");
  EXPECT_EQ(seeded.count("attempts WHERE procedure = " + std::to_string(*r->offers[1].entry)), "0");
  EXPECT_EQ(seeded.count("procedures WHERE status = 'proposed' AND source = 'llm-code'"), "2");
}

TEST(StoreProposal, AnAnswerWithoutCandidatesKeepsItsAttemptsAndTheReason) {
  Seeded seeded;
  generate::Proposal nothing{.source = generate::Source::llm_code, .generator = "llm-code",
                             .candidates = {},
                             .no_confident_reason = "no example fits",
                             .notes = {},
                             .attempts = {attempt(model::AttemptOutcome::invalid, "prose")}};
  model::Contingency c{.name = "engine leak"};
  auto entries = execute::store_proposal(seeded.repo, atv(), c, nothing, "");
  ASSERT_TRUE(entries) << entries.error().str();
  EXPECT_TRUE(entries->empty());
  EXPECT_EQ(seeded.count("attempts"), "2");
  EXPECT_EQ(seeded.count("attempts WHERE outcome = 'no-candidate' AND detail = 'no example fits'"), "1");
}

TEST(RepositoryPipelineOptions, TheCandidatesOfferedAreAnOption) {
  Seeded seeded;
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  execute::RepositoryPipeline pipeline(seeded.repo, case_based, reader, {.candidates = 5});
  auto request = pipeline.request(atv(), {}, {.name = "engine leak"}, "");
  ASSERT_TRUE(request) << request.error().str();
  EXPECT_EQ(request->max_candidates, 5u);
}

// The run's pipeline stores an answer by the same rule: two candidates of one request, the first rejected and
// the second approved, keep that request once (it was kept twice, once with each candidate), and the failed
// request before it on its own.
TEST(StoreProposal, ThePipelineKeepsEachAttemptOnceToo) {
  Seeded seeded;
  auto in = usecase::read_proposal_inputs(engine_leak());
  ASSERT_TRUE(in);
  FixedGenerator llm;
  llm.answer = two_candidates_after_a_failed_request(*in, seeded.repo);
  ASSERT_EQ(llm.answer.candidates.size(), 2u);

  test::TempDir dir;
  auto empty = test::repo::open_repo(dir.path / "mend.db");  // no approved entry answers before the generator
  int reviewed = 0;
  execute::RepositoryPipeline pipeline(
      empty, llm, llm,
      {.reviewer = [&](const generate::Candidate&, const model::Contingency&) {
         return execute::Verdict{.approve = ++reviewed == 2, .reviewer = "alice", .reason = "checked"};
       }});
  auto approved = pipeline(in->detection.cell, in->detection.state, in->contingency, "");
  ASSERT_TRUE(approved) << approved.error().str();
  EXPECT_EQ(reviewed, 2);
  const auto file = dir.path / "mend.db";
  EXPECT_EQ(test::repo::sql_value(file, "SELECT COUNT(*) FROM attempts"), "2");
  EXPECT_EQ(test::repo::sql_value(file, "SELECT COUNT(*) FROM attempts WHERE procedure IS NULL"), "1");
  EXPECT_EQ(test::repo::sql_value(file, "SELECT COUNT(*) FROM procedures"), "2");
}
