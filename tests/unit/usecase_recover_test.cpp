// The recovering use case without the command line: the procedures from a file or from the repository's
// approved entries (never one a simulated reviewer approved), the re-plan, and its independent check.
#include "repository_fixtures.hpp"

#include <mend/repository/examples.hpp>
#include <mend/repository/files.hpp>
#include <mend/usecase/recover.hpp>

#include <gtest/gtest.h>

using namespace mend;

namespace {

const auto examples = test::source_dir() / "examples";

const model::Cell& atv() {
  static const model::Cell cell = test::repo::example_cell("cells/atv.yaml");
  return cell;
}

usecase::RecoverRequest engine_leak() {
  usecase::RecoverRequest r;
  r.inputs = {.cell = {.path = (examples / "cells/atv.yaml").string()},
              .detection = {.at = 871.0},
              .contingency_file = (examples / "scenarios/atv_engine_leak/contingency.yaml").string(),
              .procedure_file = (examples / "scenarios/atv_engine_leak/procedure.py").string(),
              .plan = {.time_limit_s = 1}};
  return r;
}

// The engine leak's procedure stored for the ATV cell, approved by `reviewer` (simulated or a person).
repository::EntryId stored(repository::Repository& repo, bool approve, bool simulated = false) {
  auto read = repository::read_procedure_file((examples / "repository/atv_part_engine_leak.py").string());
  if (!read) throw std::runtime_error(read.error().str());
  const auto& p = read->front().procedure;
  auto id = repo.propose({p, "atv_line", repository::Source::seed, repository::signals(p.contingency, atv()), {}});
  if (!id) throw std::runtime_error(id.error().str());
  if (approve)
    if (auto ok = repo.approve(*id, {{simulated ? "policy" : "lead", "seed", {}, simulated}, &atv(), {}}); !ok)
      throw std::runtime_error(ok.error().str());
  return *id;
}

}  // namespace

TEST(UsecaseRecover, FromAFileTheRecoveryIsReplannedAndChecked) {
  auto r = usecase::recover(engine_leak(), nullptr);
  ASSERT_TRUE(r) << r.error().error.str();
  EXPECT_EQ(r->contingencies, 1u);
  EXPECT_TRUE(r->complete()) << r->checked.str();
  EXPECT_GT(r->recovery.plan.schedule.makespan, r->recovery.nominal_makespan);
  EXPECT_EQ(r->title.rfind("atv_line after ", 0), 0u) << r->title;
}

TEST(UsecaseRecover, FromTheRepositoryTheApprovedEntryIsAppliedAndNamed) {
  test::TempDir dir;
  auto repo = test::repo::open_repo(dir.path / "mend.db");
  const auto id = stored(repo, true);
  auto request = engine_leak();
  request.inputs.procedure_file.clear();
  request.from_repository = true;
  auto r = usecase::recover(request, &repo);
  ASSERT_TRUE(r) << r.error().error.str();
  ASSERT_FALSE(r->recovery.notes.empty());
  EXPECT_EQ(r->recovery.notes.front().rfind("procedure from entry " + std::to_string(id) + " ", 0), 0u)
      << r->recovery.notes.front();
  request.entries = {id};
  EXPECT_TRUE(usecase::recover(request, &repo));
}

TEST(UsecaseRecover, WhatIsNotApprovedByAPersonIsRefusedNamingTheRepository) {
  test::TempDir dir;
  auto repo = test::repo::open_repo(dir.path / "mend.db");
  auto request = engine_leak();
  request.inputs.procedure_file.clear();
  request.from_repository = true;
  auto refused = usecase::recover(request, &repo);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, usecase::Failure::Kind::repository);
  EXPECT_NE(refused.error().error.message.find("no approved procedure for contingency"), std::string::npos);

  const auto simulated = stored(repo, true, true);
  refused = usecase::recover(request, &repo);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().error.message.find("was approved by a simulated reviewer"), std::string::npos)
      << refused.error().error.message;
  request.entries = {simulated};
  EXPECT_FALSE(usecase::recover(request, &repo));

  request.entries = {stored(repo, false)};
  refused = usecase::recover(request, &repo);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().error.message.find("is proposed: only approved procedures are applied"), std::string::npos);
  EXPECT_EQ(refused.error().error.message.rfind((dir.path / "mend.db").string() + ": ", 0), 0u);

  request.entries = {1, 2};
  refused = usecase::recover(request, &repo);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().error.message.find("2 --entry for 1 contingencies"), std::string::npos);
}
