// `mend recover` as a front end of the library: the cell in any form, the state at detection, the pairing of
// contingencies with procedures, the JSON of the result and the formats of the files it writes.
#include "cli_support.hpp"

#include <fstream>
#include <sstream>

namespace {
using namespace mend::test;

std::filesystem::path scenario(const std::string& name) { return source_dir() / "examples/scenarios" / name; }

std::vector<std::string> recover_args(const std::vector<std::string>& extra) {
  const auto dir = scenario("atv_engine_leak");
  std::vector<std::string> args{"recover", example("atv.yaml"), "--contingency", (dir / "contingency.yaml").string(),
                                "--procedure", (dir / "procedure.py").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(CliRecover, JsonCarriesTheDiffsAndOneDiagnosticsArray) {
  RunResult r = run_mend(recover_args({"--at", "871", "--json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("ok"), true);
  EXPECT_EQ(j.at("exit_code"), 0);
  EXPECT_EQ(j.at("interrupted"), false);
  EXPECT_EQ(j.at("nominal_makespan"), 977);
  EXPECT_EQ(j.at("now"), 871);
  // One diff per procedure: the engine leak's recovery node and its three tasks.
  ASSERT_EQ(j.at("procedures").size(), 1u);
  const auto& added = j["procedures"][0].at("added_nodes");
  ASSERT_EQ(added.size(), 4u);
  EXPECT_EQ(added[0].at("type"), "sequential");
  EXPECT_EQ(added[1].at("agent"), "tech_X");
  EXPECT_EQ(added[1].at("duration"), 10);
  EXPECT_TRUE(j.at("diagnostics").is_array());
  EXPECT_TRUE(j["diagnostics"].empty()) << j["diagnostics"].dump(2);
  EXPECT_FALSE(j.contains("warnings"));  // folded into diagnostics
}

TEST(CliRecover, TheStateAtDetectionIsAFileOrATimeNotBoth) {
  TempDir tmp;
  auto state = tmp.file("state.yaml", "now: 0\n");
  RunResult both = run_mend(recover_args({"--at", "871", "--state", state.string(), "--json"}));
  EXPECT_EQ(both.exit_code, 2);
  {
    MEND_ASSERT_JSON(j, parse_json(both));
    EXPECT_EQ(j.at("exit_code"), 2);
    EXPECT_TRUE(contains(j.at("error").at("message").get<std::string>(), "--state FILE or --at SECONDS")) << j.dump();
  }
  RunResult neither = run_mend(recover_args({}));
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_TRUE(contains(neither.err, "execution state at detection")) << neither.err;
  RunResult nominal_alone = run_mend(recover_args({"--state", state.string(), "--nominal", state.string()}));
  EXPECT_EQ(nominal_alone.exit_code, 2);
  EXPECT_TRUE(contains(nominal_alone.err, "--nominal with --at")) << nominal_alone.err;
}

TEST(CliRecover, AContingencyWithoutItsProcedureNamesBoth) {
  TempDir tmp;
  auto contingency = tmp.file("c.yaml",
                              "name: engine_leak\ncategory: part\nfailed: L_screw_upper_cover\nagent: tech_L\n"
                              "part: engine\nprocedure: recovery_that_is_not_there\n");
  const auto procedure = (scenario("atv_engine_leak") / "procedure.py").string();
  RunResult r = run_mend({"recover", example("atv.yaml"), "--at", "871", "--contingency", contingency.string(),
                          "--procedure", procedure, "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("error").at("where"), procedure);
  EXPECT_EQ(j["error"].at("kind"), "unreadable");
  const std::string message = j["error"].at("message");
  EXPECT_TRUE(contains(message, "no procedure named 'recovery_that_is_not_there'")) << j.dump();
  EXPECT_TRUE(contains(message, "contingency 'engine_leak'")) << j.dump();
}

TEST(CliRecover, EachFileInTheFormatItsSuffixSays) {
  TempDir tmp;
  const auto cell = tmp.path / "cell.json", state = tmp.path / "state.json", gantt = tmp.path / "plan.html",
             yaml = tmp.path / "cell.yaml";
  RunResult r = run_mend(recover_args({"--at", "871", "--out", cell.string(), "--state-out", state.string(),
                                       "--schedule-out", gantt.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(read_text(cell))) << "a .json cell is JSON";
  EXPECT_TRUE(nlohmann::json::accept(read_text(state))) << "a .json state is JSON";
  EXPECT_TRUE(contains(read_text(gantt), "<svg")) << "an .html schedule is a Gantt chart";
  RunResult checked = run_mend({"show", "--json", "-s", cell.string(), "--state", state.string()});
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  RunResult as_yaml = run_mend(recover_args({"--at", "871", "--out", yaml.string()}));
  ASSERT_EQ(as_yaml.exit_code, 0) << as_yaml.err;
  EXPECT_TRUE(read_text(yaml).starts_with("mend: 1\n"));
}

// Every command's --json output has `ok`, the exit code it exits with, and a `diagnostics` array, whether it
// succeeds or fails.
TEST(CliJson, EveryCommandCarriesOkExitCodeAndDiagnostics) {
  TempDir tmp;
  const auto toy = example("toy.yaml");
  const auto missing = (tmp.path / "missing.yaml").string();
  const auto procedures = source_dir() / "examples/procedures";
  const auto schedule = (tmp.path / "s.json").string();
  ASSERT_EQ(run_mend({"schedule", toy, "-o", schedule}).exit_code, 0);
  struct Case {
    std::vector<std::string> args;
    int exit_code;
  };
  const std::vector<Case> cases{
      {{"validate", "--json", toy}, 0},
      {{"validate", "--json", missing}, 2},
      {{"show", "--json", toy}, 0},
      {{"show", "--json", missing}, 2},
      {{"convert", "--json", toy, "-o", (tmp.path / "c.json").string()}, 0},
      {{"convert", "--json", toy}, 2},  // --json needs -o
      {{"schedule", "--json", toy}, 0},
      {{"schedule", "--json", missing}, 2},
      {{"check", "--json", toy, schedule}, 0},
      {{"check", "--json", toy, missing}, 2},
      {{"procedure", "check", "--json", (procedures / "r2_down.json").string(), "--cell",
        (procedures / "screw_cell.yaml").string()},
       0},
      {{"procedure", "apply", "--json", (procedures / "r2_down.json").string(), "--cell",
        (procedures / "screw_cell.yaml").string()},
       0},
      {{"procedure", "apply", "--json", (procedures / "r2_down.json").string(), "--cell", missing}, 2},
      {{"procedure", "extract", "--json", (procedures / "llm_answer.md").string()}, 0},
      {{"recover", "--json", example("atv.yaml"), "--at", "871", "--contingency",
        (scenario("atv_engine_leak") / "contingency.yaml").string(), "--procedure", missing},
       2},
  };
  for (const auto& c : cases) {
    std::string line;
    for (const auto& a : c.args) line += " " + a;
    SCOPED_TRACE("mend" + line);
    RunResult r = run_mend(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), c.exit_code == 0);
    EXPECT_EQ(j.at("exit_code"), c.exit_code);
    ASSERT_TRUE(j.at("diagnostics").is_array());
    for (const auto& d : j["diagnostics"]) {
      EXPECT_TRUE(d.at("severity") == "error" || d.at("severity") == "warning") << d;
      EXPECT_FALSE(d.at("code").get<std::string>().empty()) << d;
      EXPECT_FALSE(d.at("message").get<std::string>().empty()) << d;
    }
  }
}

}  // namespace

TEST(CliRecover, AnAgentModelForATaskTheSplitMovedGoesToItsRedoCopy) {
  // arm_C1 stops while inserting the transmission; the approved procedure hands that task to tech_C by its
  // original id, which after the split names history: the model goes to the redo copy that will be run.
  TempDir dir;
  const auto contingency = dir.file("c.yaml", "name: arm_C1 gripper fault\ncategory: agent\nfailed: C_insert_transmission\n"
                                              "agent: arm_C1\n");
  auto r = run_mend({"recover", example("atv.yaml"), "--at", "100", "--contingency", contingency.string(), "--procedure",
                     (source_dir() / "examples/repository/atv_agent_arm_C1_fault.py").string(), "--json"});
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_TRUE(j.at("diagnostics").empty()) << j.at("diagnostics").dump(2);
  EXPECT_TRUE(contains(j.at("notes").dump(), "the agent model for C_insert_transmission goes to its redo copy "
                                             "redo-C_insert_transmission"))
      << j.at("notes").dump(2);
}
