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
  EXPECT_TRUE(contains(r.err, "--stem '' cannot name files inside '" + out.string() + "': it is empty")) << r.err;
  EXPECT_TRUE(contains(r.err, "leave --stem out")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written";
  r = run_mend({"convert", example("toy.yaml"), "--format", "authors", "-o", out.string(), "--stem", "../x"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--stem '../x' cannot name files inside '" + out.string() + "': it holds a path separator")) << r.err;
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

// `recover --out` wrote a 238-level HTN made deeper by the recovery, past what the readers take back (480
// nested maps and lists); the writer now refuses it, naming the deepest node, and writes nothing.
TEST(CliLimits, RecoverRefusesToWriteACellTooDeepToReadBack) {
  TempDir tmp;
  std::string htn;
  const int levels = 238;
  for (int i = 0; i + 1 < levels; ++i) htn += "{id: n" + std::to_string(i) + ", type: sequential, children: [";
  htn += "{id: first, type: atomic, agents: {arm1: 5}}, {id: leaf, type: atomic, agents: {arm1: 5}}";
  for (int i = 0; i + 1 < levels; ++i) htn += "]}";
  const auto cell = tmp.file("deep.yaml", "mend: 1\nname: deep\nagents:\n  - {id: arm1, kind: robot}\n"
                                          "  - {id: tech, kind: human}\nhtn: " + htn + "\n");
  ASSERT_EQ(run_mend({"validate", cell.string()}).exit_code, 0) << "the cell itself reads";
  const auto contingency =
      tmp.file("c.yaml", "name: jam\ncategory: part\nfailed: leaf\nagent: arm1\nprocedure: recovery_jam\n");
  const auto procedure = tmp.file("p.py", "def recovery_jam():\n"
                                          "    toolset.add_node(planning_node, \"recovery-jam\", \"sequential\")\n"
                                          "    toolset.add_node(\"recovery-jam\", \"recovery-clear\", \"atomic\", "
                                          "agent=\"tech\", duration=10)\n");
  for (const std::string name : {"out.yaml", "out.json"}) {
    const auto out = tmp.path / name;
    RunResult r = run_mend({"recover", cell.string(), "--contingency", contingency.string(), "--procedure",
                            procedure.string(), "--at", "6", "--time-limit", "1", "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "the HTN is 241 levels deep (down to 'recovery-clear'): written, the file would nest 483 maps and lists, more "
                                "than the 480 mend reads back"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "[at n0/n1/n2/")) << "the deepest node's path: " << r.err;
    EXPECT_TRUE(contains(r.err, "flatten the HTN")) << r.err;
    EXPECT_TRUE(contains(r.err, name + ": output not written (exit 2)")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
