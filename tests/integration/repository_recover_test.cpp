// `mend recover --from-repo` and `--entry`: the procedure comes from the repository, approved ones only.
#include "cli_support.hpp"

using namespace mend::test;

namespace {

std::filesystem::path engine_leak() { return source_dir() / "examples/scenarios/atv_engine_leak"; }

std::vector<std::string> recover(const std::filesystem::path& repo, std::vector<std::string> extra) {
  std::vector<std::string> args{"recover", example("atv.yaml"), "--at", "871", "--contingency",
                                (engine_leak() / "contingency.yaml").string(), "--repo", repo.string(), "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

}  // namespace

TEST(RepositoryRecover, TheApprovedProcedureFromTheRepositoryIsTheOneApplied) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  auto r = run_mend({"repo", "import", (source_dir() / "examples/repository").string(), "--cell", example("atv.yaml"),
                     "--cell", (source_dir() / "examples/procedures/screw_cell.yaml").string(), "--approve",
                     "--reviewer", "lead", "--repo", repo.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  r = run_mend(recover(repo, {"--from-repo"}));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(from_repo, parse_json(r));
  bool named = false;
  for (const auto& n : from_repo.at("notes"))
    named = named || contains(n.get<std::string>(), "(recovery_engine_leak), approved by lead at ");
  EXPECT_TRUE(named) << from_repo.at("notes").dump();
  // The same as the scenario's own procedure file, which holds the same recovery.
  r = run_mend({"recover", example("atv.yaml"), "--at", "871", "--contingency",
                (engine_leak() / "contingency.yaml").string(), "--procedure", (engine_leak() / "procedure.py").string(),
                "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(from_file, parse_json(r));
  EXPECT_EQ(from_repo.at("makespan"), from_file.at("makespan"));
  EXPECT_EQ(from_repo.at("added"), from_file.at("added"));
}

TEST(RepositoryRecover, OnlyApprovedEntriesOfTheSameCellAreApplied) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  const auto screw_cell = (source_dir() / "examples/procedures/screw_cell.yaml").string();
  auto r = run_mend({"repo", "import", (source_dir() / "examples/repository/atv_part_engine_leak.py").string(),
                     "--repo", repo.string(), "--json"});  // proposed only
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_mend(recover(repo, {"--entry", "1"}));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "entry 1 is proposed: only approved procedures are applied")) << r.out;
  r = run_mend(recover(repo, {"--from-repo"}));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "no approved procedure for contingency 'engine_leak'")) << r.out;
  // Approved for another cell: refused.
  r = run_mend({"repo", "import", (source_dir() / "examples/repository/screw_cell_agent_r2_down.py").string(),
                "--cell", screw_cell, "--approve", "--reviewer", "lead", "--repo", repo.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_mend(recover(repo, {"--entry", "2"}));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "entry 2 was approved for cell 'screw_cell', not 'atv_line'")) << r.out;
  // A procedure file and the repository at once, or neither: usage.
  r = run_mend(recover(repo, {"--from-repo", "--procedure", (engine_leak() / "procedure.py").string()}));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  r = run_mend(recover(repo, {}));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
}
