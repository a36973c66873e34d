// Inputs at the edges of mend's limits through the command line: what mend writes it reads back (times,
// nesting, CSV), options that cannot be used are refused by name, and validation agrees with the planner.
#include "cli_support.hpp"

namespace {
using namespace mend::test;

std::string one_agent_cell(const std::string& tasks) {
  return "mend: 1\nname: edges\nagents:\n  - {id: arm1, kind: robot}\nhtn: {id: root, type: sequential, children: [" +
         tasks + "]}\n";
}

// An empty --stem was taken for no --stem at all; the docs say it is refused.
TEST(CliLimits, AnEmptyStemIsRefusedByName) {
  TempDir tmp;
  const auto out = tmp.path / "out";
  RunResult r = run_mend({"convert", example("toy.yaml"), "--format", "authors", "-o", out.string(), "--stem", ""});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--stem '' cannot name the files: it is empty")) << r.err;
  EXPECT_TRUE(contains(r.err, "leave --stem out")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written";
  r = run_mend({"convert", example("toy.yaml"), "--format", "authors", "-o", out.string(), "--stem", "../x"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--stem '../x' cannot name the files: it holds a path separator")) << r.err;
}

// `schedule` wrote times past 1e9 s that `check` then refused; now it refuses to write them.
TEST(CliLimits, AScheduleEndingPastTheTimeRangeIsNotWritten) {
  TempDir tmp;
  const auto cell = tmp.file("long.yaml", one_agent_cell("{id: a, type: atomic, agents: {arm1: 6e8}}, "
                                                         "{id: b, type: atomic, agents: {arm1: 6e8}}"));
  const auto out = tmp.path / "long.json";
  RunResult r = run_mend({"schedule", cell.string(), "-o", out.string(), "--time-limit", "1"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "ends at 1200000000 s, beyond the largest time mend handles")) << r.err;
  EXPECT_TRUE(contains(r.err, "could not be read back")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // At the limit it is written, and read back.
  const auto edge = tmp.file("edge.yaml", one_agent_cell("{id: a, type: atomic, agents: {arm1: 6e8}}, "
                                                         "{id: b, type: atomic, agents: {arm1: 4e8}}"));
  r = run_mend({"schedule", edge.string(), "-o", out.string(), "--time-limit", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mend({"check", edge.string(), out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

// Durations under a millisecond validated, but were planned on a 1 ms clock and failed the checker.
TEST(CliLimits, SubMillisecondDurationsArePlannedExactly) {
  TempDir tmp;
  const auto cell = tmp.file("fast.yaml", one_agent_cell("{id: a, type: atomic, agents: {arm1: 0.0004}}, "
                                                         "{id: b, type: atomic, agents: {arm1: 0.000015}}, "
                                                         "{id: c, type: atomic, agents: {arm1: 2.0005}}"));
  const auto out = tmp.path / "fast.json";
  RunResult r = run_mend({"schedule", cell.string(), "-o", out.string(), "--time-limit", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "makespan 2.000915 s")) << r.out;
  EXPECT_TRUE(contains(r.out, "checker: ")) << r.out;
  EXPECT_FALSE(contains(r.out, "violation")) << r.out;
  r = run_mend({"check", cell.string(), out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

// .nan exited 2 and .inf 1: neither is a number of seconds, so both are input that cannot be read (exit 2).
TEST(CliLimits, ScenarioTimesThatAreNoFiniteNumberAreUnreadable) {
  TempDir tmp;
  for (const std::string at : {".nan", ".inf", "-.inf"}) {
    const auto scenario = tmp.file("s.yaml", "events:\n  - {at: " + at + ", agent_back: arm1}\n");
    RunResult r = run_mend({"run", example("toy.yaml"), "--scenario", scenario.string()});
    EXPECT_EQ(r.exit_code, 2) << at << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "s.yaml:2:10: error: event time '" + at + "' is not a")) << r.err;
  }
  // A finite time out of range is a content problem, as in a state (exit 1).
  const auto late = tmp.file("late.yaml", "events:\n  - {at: 1e19, agent_back: arm1}\n");
  RunResult r = run_mend({"run", example("toy.yaml"), "--scenario", late.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

// A schedule's CSV is safe to open in a spreadsheet, and `check` reads it back.
TEST(CliLimits, CsvScheduleOfFormulaLikeIdsReadsBack) {
  TempDir tmp;
  const auto cell = tmp.file("formula.yaml", one_agent_cell("{id: \"=1+2\", type: atomic, agents: {arm1: 3}}, "
                                                            "{id: \"@SUM(A1)\", type: atomic, agents: {arm1: 4}}"));
  const auto csv = tmp.path / "s.csv";
  RunResult r = run_mend({"schedule", cell.string(), "--csv", csv.string(), "--time-limit", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_text(csv);
  EXPECT_TRUE(contains(text, "\n\"'=1+2\",root/=1+2,arm1,")) << text;
  EXPECT_TRUE(contains(text, "\n\"'@SUM(A1)\",")) << text;
  r = run_mend({"check", cell.string(), csv.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
