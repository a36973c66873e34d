// Approvals of simulated reviewers (docs/repository.md, "Simulated approvals"): stored marked, served to
// simulations only, and recognised in files of older schemas, where a person's approval stays as it was.
#include "repository_fixtures.hpp"

#include <mend/repository/examples.hpp>

namespace mend {
namespace {

using namespace test::repo;
using repository::Status;
using repository::Use;

const model::Contingency screw_lost{.name = "screw missing", .category = model::Category::part, .failed = "insert_screw1"};

std::vector<repository::EntryId> found_ids(const repository::Repository& repo, Use use) {
  auto found = repo.search({screw_lost, "screw_cell", repository::signals(screw_lost, example_screw_cell()), 5, use});
  EXPECT_TRUE(found) << found.error().str();
  std::vector<repository::EntryId> out;
  for (const auto& m : found.value_or(std::vector<repository::Match>{})) out.push_back(m.entry.id);
  return out;
}

TEST(SimulatedApprovals, AreStoredMarkedAndServedToSimulationsOnly) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  const auto simulated = *repo.propose(proposal(screw_missing, repository::Source::case_based));
  auto by_model = approval("simulated reviewer", "simulated review: 30 s");
  by_model.review.simulated = true;
  ASSERT_TRUE(repo.approve(simulated, by_model));
  EXPECT_TRUE(repo.get(simulated)->review->simulated);
  EXPECT_EQ(sql_value(dir.path / "mend.db", "SELECT simulated FROM procedures WHERE id = " + std::to_string(simulated)), "1");

  EXPECT_TRUE(found_ids(repo, Use::real).empty()) << "real use never retrieves a simulated approval";
  EXPECT_EQ(found_ids(repo, Use::simulation), std::vector{simulated});
  const model::ExecutionState start;
  auto real = repository::best_approved(repo, screw_lost, example_screw_cell(), start, {}, Use::real);
  ASSERT_TRUE(real) << real.error().str();
  EXPECT_FALSE(*real);
  auto sim = repository::best_approved(repo, screw_lost, example_screw_cell(), start, {}, Use::simulation);
  ASSERT_TRUE(sim && *sim);
  EXPECT_EQ((*sim)->id, simulated);

  // A person's approval of the same procedure is served to both.
  const auto person = *repo.propose(proposal(screw_missing));
  ASSERT_TRUE(repo.approve(person, approval()));
  EXPECT_FALSE(repo.get(person)->review->simulated);
  EXPECT_EQ(found_ids(repo, Use::real), std::vector{person});
  EXPECT_EQ(found_ids(repo, Use::simulation).size(), 2u);

  // The mark belongs to the review: it is never changed afterwards.
  EXPECT_NE(sql_exec(dir.path / "mend.db", "UPDATE procedures SET simulated = 0 WHERE id = " + std::to_string(simulated)), "");
  EXPECT_TRUE(repo.get(simulated)->review->simulated);
}

TEST(SimulatedApprovals, ASimulatedRejectionIsMarkedToo) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  const auto id = *repo.propose(proposal(collision, repository::Source::llm_code));
  ASSERT_TRUE(repo.reject(id, {"simulated reviewer", "rejected as implausible: a wait of 8 h", {}, true}));
  const auto e = repo.get(id);
  EXPECT_EQ(e->status, Status::rejected);
  EXPECT_TRUE(e->review->simulated);
}

// A file of an older schema holding what the simulated reviewer and the auto-approve policy approved before
// approvals were marked, and a person's approval: the migration marks the first two and leaves the person's
// row exactly as it was.
TEST(SimulatedApprovals, TheMigrationMarksOldSimulatedApprovalsAndKeepsAPersonsAsItWas) {
  test::TempDir dir;
  const auto file = dir.path / "old.db";
  const std::string code = sql_text(procedure::print_code({parsed(screw_missing)}));
  auto row = [&](int id, const std::string& reviewer, const std::string& reason) {
    return "(" + std::to_string(id) + ", 'screw_cell', 'recovery_screw_missing', " + code +
           ", 'screw missing', 'part', 'insert_screw1', '', 'screw1', '', 'case-based', 'approved', " +
           sql_text(reviewer) + ", " + sql_text(reason) + ", '2025-06-01T10:00:00.000Z', NULL, NULL, '2025-06-01T09:00:00.000Z')";
  };
  write_version_one(file, {row(1, "carol", "checked on the line"),
                           row(2, "simulated reviewer", "simulated review: 31.2 s (lognormal, median 30 s, sigma 0.5, capped at 600 s)"),
                           row(3, "auto-approve policy", "auto-approve policy (simulation): best of 2 candidate(s), re-planned makespan 60 s"),
                           // A person who happens to be called "simulated reviewer" but wrote their own reason.
                           row(4, "simulated reviewer", "looked at it on the cell")});
  const std::string before = sql_value(file, "SELECT group_concat(id || reviewer || reason || reviewed_at || code, '|') "
                                             "FROM procedures WHERE id IN (1, 4)");
  auto repo = open_repo(file);
  EXPECT_EQ(sql_value(file, "PRAGMA user_version"), std::to_string(repository::Repository::schema_version));
  for (auto [id, simulated] : {std::pair{1, false}, {2, true}, {3, true}, {4, false}}) {
    auto e = repo.get(id);
    ASSERT_TRUE(e) << e.error().str();
    EXPECT_EQ(e->status, Status::approved) << id << ": nothing approved is lost";
    EXPECT_EQ(e->review->simulated, simulated) << id;
  }
  EXPECT_EQ(sql_value(file, "SELECT group_concat(id || reviewer || reason || reviewed_at || code, '|') "
                            "FROM procedures WHERE id IN (1, 4)"),
            before);
  std::vector<repository::EntryId> persons{1, 4};
  auto real = found_ids(repo, Use::real);
  std::sort(real.begin(), real.end());
  EXPECT_EQ(real, persons);
  EXPECT_EQ(found_ids(repo, Use::simulation).size(), 4u);
}

}  // namespace
}  // namespace mend
