// `mend procedure ...` end to end on the example cell and the paper's procedures.
#include "test_support.hpp"

using mend::test::run_mend;

namespace {
std::string example(const std::string& name) { return (mend::test::source_dir() / "examples/procedures" / name).string(); }
}  // namespace

TEST(ProcedureCli, CheckOkAndJson) {
  auto r = run_mend({"procedure", "check", example("fig5_screw_not_found.py"), "--cell", example("screw_cell.yaml"),
                     "--state", example("screw_state.yaml")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("'recovery_screw_not_found' (5 operations): ok"), std::string::npos) << r.out;
  r = run_mend({"procedure", "check", example("fig6_part_collision.py"), "--cell", example("screw_cell.yaml"), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"ok\": true"), std::string::npos) << r.out;
}

TEST(ProcedureCli, CheckFindsProblemsAndBadInput) {
  mend::test::TempDir dir;
  auto bad = dir.file("bad.py", "def r():\n    toolset.add_node(planning_node, 'x', 'atomic', agent='r9', duration=3)\n");
  auto r = run_mend({"procedure", "check", bad.string(), "--cell", example("screw_cell.yaml"), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("unknown-agent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"line\": 2"), std::string::npos) << r.out;
  auto broken = dir.file("broken.py", "def r():\n    __import__('os').system('echo pwned')\n");
  r = run_mend({"procedure", "check", broken.string(), "--cell", example("screw_cell.yaml")});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("broken.py:2:5"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("pwned"), std::string::npos);
  r = run_mend({"procedure", "check", (dir.path / "missing.py").string(), "--cell", example("screw_cell.yaml")});
  EXPECT_EQ(r.exit_code, 2);
  r = run_mend({"procedure", "check", bad.string()});  // no --cell
  EXPECT_EQ(r.exit_code, 2);
}

TEST(ProcedureCli, ApplyWritesANewCellThatLoadsAgain) {
  mend::test::TempDir dir;
  const auto out = (dir.path / "new.yaml").string();
  auto r = run_mend({"procedure", "apply", example("fig5_screw_not_found.py"), "--cell", example("screw_cell.yaml"),
                     "--state", example("screw_state.yaml"), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("5 node(s) added"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("+ assembly/fasten_cover/recovery-screw_not_found (sequential, position 3)"), std::string::npos)
      << r.out;
  // The written cell takes the procedure's ids: applying again is refused (duplicate ids).
  r = run_mend({"procedure", "apply", example("fig5_screw_not_found.py"), "--cell", out});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("already exists in the cell"), std::string::npos) << r.out;
  r = run_mend({"procedure", "apply", example("r2_down.json"), "--cell", example("screw_cell.yaml"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"to\": \"unavailable\""), std::string::npos) << r.out;
}

TEST(ProcedureCli, ConvertExtractAndGrammar) {
  auto r = run_mend({"procedure", "convert", example("fig6_part_collision.py"), "--to", "ops"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  mend::test::TempDir dir;
  auto ops = dir.file("p.json", r.out);
  r = run_mend({"procedure", "convert", ops.string(), "--to", "code"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("def recovery_part_collision():"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# contingency.category: motion"), std::string::npos) << r.out;
  r = run_mend({"procedure", "extract", example("llm_answer.md")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("def recovery_r2_down():"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("trailing call"), std::string::npos) << r.err;
  r = run_mend({"procedure", "check", example("llm_answer.md"), "--from", "raw", "--cell", example("screw_cell.yaml")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_mend({"procedure", "grammar", "--format", "gbnf"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("root "), std::string::npos);
  r = run_mend({"procedure", "grammar", "--format", "json-schema"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\"oneOf\""), std::string::npos);
  r = run_mend({"procedure", "grammar", "--format", "ebnf"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(ProcedureCli, AuthorsPoliciesCheckInCompatMode) {
  MEND_REQUIRE_LOCKHEED();
  const auto policies = (mend::test::lockheed_dir() / "contingency_policies.yaml").string();
  auto r = run_mend({"procedure", "convert", policies, "--to", "code"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("def agent_I_r11_motor_malfunction():"), std::string::npos);
  const auto cell = (mend::test::lockheed_dir() / "atv_case_study/current_problem_description_ATV.yaml").string();
  r = run_mend({"--compat", "authors", "procedure", "check", policies, "--cell", cell, "--name", "ATV_trunk_missing"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("missing-duration"), std::string::npos) << r.out;
  r = run_mend({"procedure", "check", policies, "--cell", cell, "--name", "ATV_trunk_missing"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
}
