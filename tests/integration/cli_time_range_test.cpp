// Times and durations outside mend's range, end to end: each reproduction of the overflow report gives a
// located message and one exit code per input class, never a wrapped number.
#include "cli_support.hpp"

namespace {
using namespace mend::test;

std::string toy_cell_with(const std::string& duration) {
  return "mend: 1\nname: range\nagents:\n  - {id: r1, kind: robot}\n  - {id: r2, kind: robot}\n"
         "htn:\n  id: root\n  type: parallel\n  children:\n"
         "    - {id: a, type: atomic, agents: {r1: " + duration + "}}\n"
         "    - {id: b, type: atomic, agents: {r2: 3}}\n";
}

const std::string engine_leak = (source_dir() / "examples" / "scenarios" / "atv_engine_leak").string();

}  // namespace

TEST(CliTimeRange, DurationsBeyondTheRangeAreOneUnreadableClassInEveryCommand) {
  TempDir dir;
  // 1e308 and 1e29 once validated as "end -9.2e18 s", {1e18, 3} planned as "optimal, makespan 2.5 s",
  // export-model wrote "dur = -9223372036854775808"; .inf exited 1 while .nan exited 2.
  for (const std::string duration : {"1e308", "1e29", "1e18", ".inf", ".nan"}) {
    const auto cell = dir.file("c.yaml", toy_cell_with(duration)).string();
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"validate", cell}, {"schedule", cell, "--time-limit", "1"},
          {"export-model", cell}, {"export-model", cell, "--format", "lp"}, {"show", cell}}) {
      auto r = run_mend(command);
      EXPECT_EQ(r.exit_code, 2) << command[0] << " " << duration << "\n" << r.out << r.err;
      const std::string all = r.out + r.err;
      EXPECT_TRUE(contains(all, "c.yaml:10:")) << all;
      EXPECT_FALSE(contains(all, "-9223372036854775808")) << all;
      EXPECT_FALSE(contains(all, "<= inf")) << all;
      EXPECT_FALSE(contains(all, "optimal")) << all;
    }
  }
  auto json = run_mend({"validate", "--json", dir.file("c.yaml", toy_cell_with("1e29")).string()});
  EXPECT_EQ(json.exit_code, 2);
  MEND_ASSERT_JSON(report, parse_json(json));
  ASSERT_TRUE(report.contains("cells")) << json.out;
  bool named = false;
  for (const auto& d : report["cells"][0]["diagnostics"])
    named = named || (d.value("code", "") == "time-out-of-range" && d.value("line", 0) == 10);
  EXPECT_TRUE(named) << json.out;
}

TEST(CliTimeRange, StateTimesBeyondTheRangeAreRefusedWithTheirPlace) {
  TempDir dir;
  const auto cell = dir.file("c.yaml", toy_cell_with("4")).string();
  // now: 1e19 once planned starts of -9.2e15; until: 1e300 ignored the window.
  for (const std::string state :
       {"now: 1e19\n", "now: .inf\n", "now: .nan\n", "now: 0\nunavailable:\n  - {agent: r1, from: 1, until: 1e300}\n"}) {
    const auto file = dir.file("s.yaml", state).string();
    auto r = run_mend({"schedule", cell, "--state", file, "--time-limit", "1"});
    EXPECT_EQ(r.exit_code, 1) << state << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "s.yaml:")) << r.err;
    EXPECT_FALSE(contains(r.out, "makespan")) << r.out;
  }
}

TEST(CliTimeRange, TimeOptionsAreUsageErrors) {
  const std::string cell = example("atv.yaml");
  for (const std::string at : {"nan", "inf", "1e300", "-5", "ten"}) {
    auto r = run_mend({"recover", cell, "--at", at, "--contingency", engine_leak + "/contingency.yaml", "--procedure",
                       engine_leak + "/procedure.py"});
    EXPECT_EQ(r.exit_code, 2) << at << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "--at")) << r.err;
    EXPECT_LT(r.err.size(), 600u) << r.err;  // no 309-digit numbers
  }
}

TEST(CliTimeRange, TimeLimitAndProductsAreUsageErrors) {
  TempDir dir;
  const auto cell = dir.file("c.yaml", toy_cell_with("4")).string();
  for (const std::string limit : {"nan", "-1", "inf", "1e7"}) {
    auto r = run_mend({"schedule", cell, "--time-limit", limit});
    EXPECT_EQ(r.exit_code, 2) << limit << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "--time-limit")) << r.err;
  }
  auto recover = run_mend({"recover", cell, "--at", "1", "--time-limit", "nan", "--contingency", "x", "--procedure", "y"});
  EXPECT_EQ(recover.exit_code, 2) << recover.err;
  EXPECT_TRUE(contains(recover.err, "--time-limit")) << recover.err;
  // 100 000 products of 2 tasks exceed the planner's 100 000 tasks: the option is wrong, not the cell.
  for (const std::string command : {"schedule", "export-model"}) {
    auto r = run_mend({command, cell, "--products", "100000"});
    EXPECT_EQ(r.exit_code, 2) << command << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "products")) << r.err;
  }
}
