// `mend validate` through the built binary: verdicts, messages with places and fixes, exit codes, JSON.
#include "cli_support.hpp"

namespace {
using namespace mend::test;

TEST(CliValidate, ExamplesAreClean) {
  RunResult r = run_mend({"validate", example("toy.yaml"), example("atv.yaml")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "toy.yaml: ok, 0 warnings")) << r.out;
  EXPECT_TRUE(contains(r.out, "atv.yaml: ok, 0 warnings")) << r.out;
}

TEST(CliValidate, AtvPaperDefectsByNodePathAndLine) {
  MEND_REQUIRE_LOCKHEED();
  RunResult r = run_mend({"validate", shared("atv_paper/problem_description_ATV.yaml")});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  // the duplicate internal id, at its second occurrence, with the first one named
  EXPECT_TRUE(contains(r.out, "ATV_Assembly_Problem.yaml:85:13: error: node id 'stationC_suspension_assembly' is "
                              "used twice"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "[at ATV_assembly/chassis_assembly/stationC_suspension_assembly/"
                              "stationC_suspension_assembly]"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "ATV_Assembly_Problem.yaml:73:9")) << r.out;
  // the capable agent without a duration and the duration keyed by an agent that is not capable
  EXPECT_TRUE(contains(r.out, "task_model_ATV.yaml:549:5: error: task 'stationI_fasten_wheel44': agent 'I_r12' is "
                              "capable but has no duration"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "stationI_wheel_assembly4/stationI_fasten_wheel44]")) << r.out;
  EXPECT_TRUE(contains(r.out, "agent 'r3'")) << r.out;
  // warnings: HTN agent lists that disagree, declared counts that disagree
  EXPECT_TRUE(contains(r.out, "stationC_insert_suspension_3")) << r.out;
  EXPECT_TRUE(contains(r.out, "'num_agents: 24' but there are 26 agents")) << r.out;
  EXPECT_TRUE(contains(r.out, "problem_description_ATV.yaml: 3 errors, 4 warnings")) << r.out;
}

TEST(CliValidate, CompatAuthorsBeforeOrAfterTheCommand) {
  MEND_REQUIRE_LOCKHEED();
  const std::string cell = shared("atv_paper/problem_description_ATV.yaml");
  for (const auto& args : {std::vector<std::string>{"--compat", "authors", "validate", cell},
                           std::vector<std::string>{"validate", cell, "--compat", "authors"},
                           std::vector<std::string>{"validate", "--compat=authors", cell}}) {
    RunResult r = run_mend(args);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "read as 'stationC_suspension_assembly#2'")) << r.out;
    EXPECT_TRUE(contains(r.out, "agent 'I_r12' has no duration in the task model; read as 0 s")) << r.out;
    EXPECT_TRUE(contains(r.out, "ok, 7 warnings")) << r.out;
  }
  RunResult bad = run_mend({"--compat", "solver", "validate", cell});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "--compat")) << bad.err;
  // The default reading has a name too: naming it gives the strict verdict.
  RunResult strict = run_mend({"--compat", "strict", "validate", "--json", cell});
  EXPECT_EQ(strict.exit_code, 1) << strict.err;
  MEND_ASSERT_JSON(j, parse_json(strict));
  EXPECT_EQ(j.at("cells").at(0).at("errors"), 3);
}

TEST(CliValidate, TheAuthorsThreeFiles) {
  MEND_REQUIRE_LOCKHEED();
  const std::vector<std::string> files{"--htn", shared("atv_paper/ATV_Assembly_Problem.yaml"), "--task-model",
                                       shared("atv_paper/task_model_ATV.yaml"), "--problem",
                                       shared("atv_paper/problem_description_ATV.yaml")};
  std::vector<std::string> args{"validate"};
  args.insert(args.end(), files.begin(), files.end());
  RunResult strict = run_mend(args);
  EXPECT_EQ(strict.exit_code, 1) << strict.out << strict.err;
  EXPECT_TRUE(contains(strict.err, "'stationC_suspension_assembly' is used twice")) << strict.err;
  args.insert(args.begin(), {"--compat", "authors"});
  RunResult compat = run_mend(args);
  EXPECT_EQ(compat.exit_code, 0) << compat.out << compat.err;

  RunResult incomplete = run_mend({"validate", "--htn", shared("atv_paper/ATV_Assembly_Problem.yaml")});
  EXPECT_EQ(incomplete.exit_code, 2);
  EXPECT_TRUE(contains(incomplete.err, "the authors' files need all three")) << incomplete.err;
  EXPECT_TRUE(contains(incomplete.err, "(--htn, --task-model, --problem)")) << incomplete.err;
}

TEST(CliValidate, EverySharedFileIsAcceptedOrRejectedWithAMessage) {
  MEND_REQUIRE_LOCKHEED();
  // The problem descriptions are cells (0, or 1 for the defective ones read strictly); every other file (an
  // HTN, a task model, an allocation, the policies) is not a cell on its own: 2, with the fix.
  auto expected_code = [](const std::filesystem::path& path, bool compat) {
    for (const auto& c : shared_cells())
      if (std::filesystem::path(shared(c.problem)) == path) return compat || c.strict_ok ? 0 : 1;
    return 2;
  };
  std::size_t files = 0;
  for (const auto& path : shared_yaml_files()) {
    ++files;
    for (const bool compat : {false, true}) {
      std::vector<std::string> args{"validate", path.string()};
      if (compat) args.insert(args.begin(), {"--compat", "authors"});
      RunResult r = run_mend(args);
      SCOPED_TRACE(path.string() + (compat ? " (compat)" : ""));
      EXPECT_EQ(r.exit_code, expected_code(path, compat)) << r.out << r.err;
      EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
      const std::string all = r.out + r.err;
      EXPECT_TRUE(contains(all, path.filename().string())) << all;
      if (r.exit_code == 2) {
        EXPECT_TRUE(contains(r.err, "(fix: ")) << r.err;  // every refusal says what to do
      }
    }
  }
  EXPECT_GE(files, 14u);
  for (const auto& c : shared_cells()) {
    SCOPED_TRACE(c.problem);
    EXPECT_EQ(run_mend({"validate", shared(c.problem)}).exit_code, c.strict_ok ? 0 : 1);
    EXPECT_EQ(run_mend({"--compat", "authors", "validate", shared(c.problem)}).exit_code, 0);
  }
  // files that are not cells say what they are
  RunResult model = run_mend({"validate", shared("toy/task_model_toy.yaml")});
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_TRUE(contains(model.err, "task model")) << model.err;
  RunResult htn = run_mend({"validate", shared("atv_paper/ATV_Assembly_Problem.yaml")});
  EXPECT_EQ(htn.exit_code, 2);
  EXPECT_TRUE(contains(htn.err, "problem_description_ATV.yaml")) << htn.err;  // the file to load instead
}

TEST(CliValidate, ContentProblemsExitOneWithPlaces) {
  TempDir tmp;
  auto cell = tmp.file("bad.yaml",
                       "mend: 1\n"
                       "agents:\n"
                       "  - {id: r1, kind: robot}\n"
                       "htn:\n"
                       "  id: root\n"
                       "  type: sequential\n"
                       "  children:\n"
                       "    - {id: a, type: atomic, agents: {r1: 0}}\n"
                       "    - {id: b, type: atomic, agents: {ghost: 3}}\n"
                       "    - {id: a, type: atomic, agents: {r1: 2}}\n"
                       "    - {id: empty, type: parallel, children: []}\n");
  RunResult r = run_mend({"validate", cell.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "bad.yaml:8:")) << r.out;
  EXPECT_TRUE(contains(r.out, "[at root/a]")) << r.out;
  EXPECT_TRUE(contains(r.out, "non-positive-duration")) << r.out;
  EXPECT_TRUE(contains(r.out, "bad.yaml:9:")) << r.out;
  EXPECT_TRUE(contains(r.out, "'ghost'")) << r.out;
  EXPECT_TRUE(contains(r.out, "duplicate-id")) << r.out;
  EXPECT_TRUE(contains(r.out, "empty-composite")) << r.out;
  EXPECT_TRUE(contains(r.out, "bad.yaml: ")) << r.out;
}

TEST(CliValidate, JsonReport) {
  MEND_REQUIRE_LOCKHEED();
  RunResult r = run_mend({"validate", "--json", example("toy.yaml"), shared("atv_paper/problem_description_ATV.yaml"),
                          "/nonexistent/cell.yaml"});
  EXPECT_EQ(r.exit_code, 2);  // the worst of the cells
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["exit_code"], 2);
  ASSERT_EQ(j["cells"].size(), 3u);
  EXPECT_EQ(j["cells"][0]["exit_code"], 0);
  const auto& atv = j["cells"][1];
  EXPECT_EQ(atv["exit_code"], 1);
  EXPECT_EQ(atv["errors"], 3);
  EXPECT_EQ(atv["warnings"], 4);
  bool duplicate = false;
  for (const auto& d : atv["diagnostics"])
    if (d["code"] == "duplicate-id") {
      duplicate = true;
      EXPECT_EQ(d["line"], 85);
      EXPECT_EQ(d["node_path"], "ATV_assembly/chassis_assembly/stationC_suspension_assembly/stationC_suspension_assembly");
      EXPECT_TRUE(d.contains("hint"));
    }
  EXPECT_TRUE(duplicate) << atv.dump(2);
  EXPECT_EQ(j["cells"][2]["exit_code"], 2);
  EXPECT_EQ(j["cells"][2]["diagnostics"][0]["code"], "missing-file");
  // The object's own diagnostics array holds every cell's, as every command's JSON has one.
  EXPECT_EQ(j.at("diagnostics").size(), atv["diagnostics"].size() + j["cells"][2]["diagnostics"].size());
}

TEST(CliValidate, UsageErrorsExitTwo) {
  EXPECT_EQ(run_mend({"validate"}).exit_code, 2);
  EXPECT_EQ(run_mend({"validate", "--no-such-option", example("toy.yaml")}).exit_code, 2);
  EXPECT_EQ(run_mend({}).exit_code, 2);
  RunResult help = run_mend({"validate", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(contains(help.out, "Exit codes: 0")) << help.out;
  EXPECT_TRUE(contains(help.out, "--json")) << help.out;
}

}  // namespace
