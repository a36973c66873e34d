// Flexible job-shop (FJSP) text files through the built binary: converted to native cells, planned and checked
// where any cell is taken, and refused with their place when malformed.
#include "cli_support.hpp"

namespace {
using namespace mend::test;

// Two jobs on two machines, numbered from 1: j1 = (m1 3 | m2 5) then (m2 2); j2 = (m1 4).
const char* const small_shop = "2 2\n2 2 1 3 2 5 1 2 2\n1 1 1 4\n";

TEST(CliFjsp, ConvertWritesANativeCellThatPlansToTheSameOptimum) {
  TempDir tmp;
  const auto shop = tmp.file("shop.txt", small_shop).string();
  const auto native = (tmp.path / "shop.yaml").string();
  RunResult c = run_mend({"convert", "--from", "fjsp", shop, "-o", native});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string yaml = read_text(native);
  EXPECT_TRUE(contains(yaml, "id: j1_op1")) << yaml;
  EXPECT_TRUE(contains(yaml, "type: sequential")) << yaml;
  EXPECT_TRUE(contains(yaml, "{m1: 3, m2: 5}")) << yaml;
  // Read directly (told by its content) or through the native file, the plan is the same: j1_op1 on m1 [0, 3],
  // j1_op2 on m2 [3, 5], j2_op1 on m1 [3, 7] -> 7 s, proven optimal.
  for (const auto& cell : {shop, native}) {
    SCOPED_TRACE(cell);
    RunResult s = run_mend({"schedule", cell, "--json", "--time-limit", "5"});
    ASSERT_EQ(s.exit_code, 0) << s.err;
    MEND_ASSERT_JSON(j, parse_json(s));
    EXPECT_EQ(j.at("makespan"), 7);
    EXPECT_EQ(j.at("status"), "optimal");
    EXPECT_TRUE(j.at("diagnostics").empty());  // the independent checker found nothing
  }
}

TEST(CliFjsp, MalformedFileIsRefusedAtItsPlace) {
  TempDir tmp;
  const auto bad = tmp.file("bad.txt", "2 2\n1 1 3 4\n").string();
  for (const char* command : {"convert", "schedule", "validate"}) {
    SCOPED_TRACE(command);
    RunResult r = run_mend({command, bad});
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, bad + ":2:5")) << r.err;
    EXPECT_TRUE(contains(r.err, "a machine of job 1, operation 1 is 3, out of range")) << r.err;
    EXPECT_TRUE(contains(r.err, bad + ":3:1")) << r.err;  // and the missing second job
  }
}

TEST(CliFjsp, FromFjspNeedsOneFile) {
  RunResult r = run_mend({"convert", "--from", "fjsp", "--htn", "a.yaml", "--task-model", "b.yaml", "--problem", "c.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--from fjsp reads one flexible job-shop file")) << r.err;
}

TEST(CliFjsp, BrandimarteMk01PlansAndPassesTheChecker) {
  const auto dir = brandimarte_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/fjsp/brandimarte is absent: the mk01-mk15 files are not here";
  const auto mk01 = (dir / "mk01.txt").string();
  RunResult s = run_mend({"schedule", mk01, "--json", "--time-limit", "2"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  MEND_ASSERT_JSON(j, parse_json(s));
  EXPECT_TRUE(j.at("diagnostics").empty());
  EXPECT_GE(j.at("makespan").get<double>(), 40);  // the proven optimum of mk01 (instances.json)
  EXPECT_EQ(j.at("assignments").size(), 55u);
}

}  // namespace
