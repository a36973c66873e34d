// `mend propose` and `mend instruct`: candidates from the repository's approved procedures, re-planned, stored
// as proposed with their attempts; nothing approved unless the auto-approve policy is asked for.
#include "cli_support.hpp"

using namespace mend::test;

namespace {

std::filesystem::path engine_leak() { return source_dir() / "examples/scenarios/atv_engine_leak"; }
std::string screw_cell() { return (source_dir() / "examples/procedures/screw_cell.yaml").string(); }

void seeded(const std::filesystem::path& repo) {
  auto r = run_mend({"repo", "import", (source_dir() / "examples/repository").string(), "--cell", example("atv.yaml"),
                     "--cell", screw_cell(), "--approve", "--reviewer", "lead", "--repo", repo.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
}

std::size_t count(const std::filesystem::path& repo, const std::string& status) {
  auto r = run_mend({"review", "list", "--status", status, "--json", "--repo", repo.string()});
  auto j = parse_json(r);
  return j ? j->at("entries").size() : 0;
}

}  // namespace

TEST(RepositoryPropose, CandidatesAreReplannedAndStoredAsProposed) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seeded(repo);
  auto r = run_mend({"propose", example("atv.yaml"), "--at", "871", "--contingency",
                     (engine_leak() / "contingency.yaml").string(), "--repo", repo.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("generator"), "case-based");
  ASSERT_FALSE(j.at("candidates").empty()) << j.dump(2);
  const auto& best = j["candidates"][0];
  ASSERT_TRUE(best.at("entry").is_number()) << best.dump(2);
  EXPECT_TRUE(best.at("recovery").at("makespan").is_number()) << best.dump(2);
  EXPECT_FALSE(best.at("recovery").at("procedures").at(0).at("added_nodes").empty()) << best.dump(2);
  EXPECT_TRUE(j.at("auto_approved").is_null());
  EXPECT_EQ(count(repo, "approved"), 16u);  // nothing approved by proposing
  EXPECT_EQ(count(repo, "proposed"), j["candidates"].size());
  r = run_mend({"repo", "show", std::to_string(best.at("entry").get<long long>()), "--json", "--repo", repo.string()});
  MEND_ASSERT_JSON(shown, parse_json(r));
  EXPECT_EQ(shown.at("entry").at("source"), "case-based");
  ASSERT_EQ(shown.at("attempts").size(), 1u);
  EXPECT_EQ(shown["attempts"][0].at("generator"), "case-based");
  EXPECT_EQ(shown["attempts"][0].at("outcome"), "valid");

  // Text output names the makespan; the explicit policy approves the best candidate.
  r = run_mend({"propose", example("atv.yaml"), "--at", "871", "--contingency",
                (engine_leak() / "contingency.yaml").string(), "--repo", repo.string(), "--auto-approve"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "re-planned makespan ")) << r.out;
  EXPECT_TRUE(contains(r.out, "auto-approved entry ")) << r.out;
  EXPECT_EQ(count(repo, "approved"), 17u);
}

TEST(RepositoryPropose, NoExampleMeansNoConfidentProcedureAndTheAttemptIsKept) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  auto r = run_mend({"repo", "import", (source_dir() / "examples/repository/atv_part_engine_leak.py").string(),
                     "--repo", repo.string()});  // proposed only: nothing to retrieve
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_mend({"propose", example("atv.yaml"), "--at", "871", "--contingency",
                (engine_leak() / "contingency.yaml").string(), "--repo", repo.string(), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("confident"), false);
  EXPECT_FALSE(j.at("reason").get<std::string>().empty());
  EXPECT_TRUE(j.at("candidates").empty());
  EXPECT_EQ(count(repo, "all"), 1u);
}

TEST(RepositoryPropose, AnInstructionBecomesAProposal) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seeded(repo);
  const auto contingency = dir.file("collision.yaml", "name: part collision\ncategory: motion\nfailed: place_cover\n"
                                                      "agent: r1\n");
  auto r = run_mend({"instruct",
                     "r1 slowly moves away from the platform (10 s). Then a human checks for damage, 6 s.",
                     screw_cell(), "--at", "22", "--contingency", contingency.string(), "--repo", repo.string(),
                     "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  ASSERT_EQ(j.at("candidates").size(), 1u) << j.dump(2);
  const long long id = j["candidates"][0].at("entry");
  r = run_mend({"repo", "show", std::to_string(id), "--json", "--texts", "--repo", repo.string()});
  MEND_ASSERT_JSON(shown, parse_json(r));
  EXPECT_EQ(shown.at("entry").at("status"), "proposed");
  EXPECT_EQ(shown.at("entry").at("source"), "instruction") << "the instruction reader's reading, not a person's code";
  EXPECT_TRUE(contains(shown.at("attempts").at(0).at("prompt").get<std::string>(), "moves away"));
  // What the reader does not understand (a count of repetitions): no proposal.
  r = run_mend({"instruct", "r1 frobnicates the widget 3 times", screw_cell(), "--at", "22", "--contingency",
                contingency.string(), "--repo", repo.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "no confident procedure")) << r.out;
}
