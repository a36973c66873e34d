// `mend convert` through the built binary: round trips native <-> authors' format, outputs, errors.
#include "cli_support.hpp"

#include <fstream>
#include <sstream>

namespace {
using namespace mend::test;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// What must survive any conversion: the HTN's shape, the task count and the work.
void expect_same_work(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"nodes", "atomic", "sequential", "parallel", "independent", "agents", "multi_agent_tasks"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_DOUBLE_EQ(a["duration_sum"].get<double>(), b["duration_sum"].get<double>());
  EXPECT_DOUBLE_EQ(a["critical_path"].get<double>(), b["critical_path"].get<double>());
}

TEST(CliConvert, ExamplesRoundTripThroughEveryFormat) {
  TempDir tmp;
  for (const char* name : {"toy.yaml", "atv.yaml"}) {
    SCOPED_TRACE(name);
    const std::string original = example(name);
    const nlohmann::json before = summary_of(original);
    // native: everything survives, and YAML -> JSON -> YAML is stable text
    const auto json = (tmp.path / (std::string(name) + ".json")).string();
    const auto yaml = (tmp.path / (std::string(name) + ".yaml")).string();
    const auto yaml2 = (tmp.path / (std::string(name) + ".2.yaml")).string();
    ASSERT_EQ(run_mend({"convert", original, "--to", "native-json", "-o", json}).exit_code, 0);
    ASSERT_EQ(run_mend({"convert", json, "--to", "native-yaml", "-o", yaml}).exit_code, 0);
    ASSERT_EQ(run_mend({"convert", yaml, "--to", "native-yaml", "-o", yaml2}).exit_code, 0);
    EXPECT_EQ(read_text(yaml), read_text(yaml2));
    for (const auto& f : {json, yaml}) {
      EXPECT_EQ(run_mend({"validate", f}).exit_code, 0) << f;
      EXPECT_EQ(summary_of(f), before) << f;
    }
    // authors' format: the HTN and the work survive; what it cannot hold is reported
    const auto dir = tmp.path / (std::string(name) + "-authors");
    RunResult a = run_mend({"convert", original, "--to", "authors", "-o", dir.string(), "--stem", "cell"});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_TRUE(contains(a.err, "lost-in-authors-format")) << a.err;  // parts, stations, distributions
    const auto problem = (dir / "cell_problem_description.yaml").string();
    ASSERT_TRUE(std::filesystem::exists(dir / "cell_htn.yaml"));
    ASSERT_TRUE(std::filesystem::exists(dir / "cell_task_model.yaml"));
    EXPECT_EQ(run_mend({"validate", problem}).exit_code, 0);
    expect_same_work(summary_of(problem), before);
  }
}

TEST(CliConvert, SharedCellsRoundTrip) {
  MEND_REQUIRE_LOCKHEED();
  TempDir tmp;
  int k = 0;
  for (const auto& c : shared_cells()) {
    SCOPED_TRACE(c.problem);
    // the defective files round-trip under the reading that accepts them
    std::vector<std::string> global;
    if (!c.strict_ok) global = {"--compat", "authors"};
    auto with = [&](std::vector<std::string> args) {
      args.insert(args.begin(), global.begin(), global.end());
      return run_mend(args);
    };
    const nlohmann::json before = summary_of(shared(c.problem), global);
    const std::string native = (tmp.path / ("cell" + std::to_string(++k) + ".yaml")).string();
    ASSERT_EQ(with({"convert", shared(c.problem), "--to", "native-yaml", "-o", native}).exit_code, 0);
    EXPECT_EQ(with({"validate", native}).exit_code, 0);
    EXPECT_EQ(summary_of(native, global), before);
    // native -> authors -> native is lossless for what the authors' format holds
    const auto dir = tmp.path / ("authors" + std::to_string(k));
    ASSERT_EQ(with({"convert", native, "--to", "authors", "-o", dir.string(), "--stem", "rt"}).exit_code, 0);
    const std::string back = (tmp.path / ("back" + std::to_string(k) + ".yaml")).string();
    ASSERT_EQ(with({"convert", (dir / "rt_problem_description.yaml").string(), "--to", "native-yaml", "-o", back})
                  .exit_code,
              0);
    expect_same_work(summary_of(back, global), before);
    if (c.strict_ok) {  // clean files: the authors' three files give the same cell as the problem description
      RunResult three = run_mend({"show", "--json", "-s", "--htn", (dir / "rt_htn.yaml").string(), "--task-model",
                                  (dir / "rt_task_model.yaml").string(), "--problem",
                                  (dir / "rt_problem_description.yaml").string()});
      ASSERT_EQ(three.exit_code, 0) << three.err;
      expect_same_work(parse_json(three)["summary"], before);
    }
  }
}

TEST(CliConvert, WritesToStdoutOrReportsAsJson) {
  RunResult out = run_mend({"convert", example("toy.yaml"), "--to", "native-yaml"});
  ASSERT_EQ(out.exit_code, 0) << out.err;
  EXPECT_TRUE(out.out.starts_with("mend: 1\n")) << out.out;
  EXPECT_TRUE(contains(out.out, "pick_bracket")) << out.out;
  RunResult js = run_mend({"convert", example("toy.yaml"), "--to", "native-json"});
  ASSERT_EQ(js.exit_code, 0);
  EXPECT_EQ(parse_json(js)["htn"]["id"], "bracket_assembly");

  TempDir tmp;
  RunResult report = run_mend({"convert", "--json", example("toy.yaml"), "--to", "authors", "-o",
                               (tmp.path / "new" / "dir").string()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  nlohmann::json j = parse_json(report);
  EXPECT_EQ(j["ok"], true);
  ASSERT_EQ(j["written"].size(), 3u);
  for (const auto& f : j["written"]) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>())) << f;
  EXPECT_FALSE(j["warnings"].empty());  // parts and distributions do not fit the authors' format
}

TEST(CliConvert, UsageAndOutputErrorsExitTwo) {
  TempDir tmp;
  RunResult no_dir = run_mend({"convert", example("toy.yaml"), "--to", "authors"});
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_TRUE(contains(no_dir.err, "-o DIR")) << no_dir.err;
  EXPECT_EQ(run_mend({"convert", example("toy.yaml"), "--to", "xml", "-o", "x"}).exit_code, 2);
  EXPECT_EQ(run_mend({"convert", example("toy.yaml")}).exit_code, 2);  // --to is required
  RunResult unwritable =
      run_mend({"convert", example("toy.yaml"), "--to", "native-yaml", "-o", (tmp.path / "no" / "x.yaml").string()});
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_TRUE(contains(unwritable.err, "cannot write")) << unwritable.err;
  auto file = tmp.file("plain", "x");
  RunResult over_file = run_mend({"convert", example("toy.yaml"), "--to", "authors", "-o", file.string()});
  EXPECT_EQ(over_file.exit_code, 2);
  EXPECT_TRUE(contains(over_file.err, "output directory")) << over_file.err;
}

TEST(CliConvert, RefusesAnInvalidCell) {
  MEND_REQUIRE_LOCKHEED();
  TempDir tmp;
  RunResult r = run_mend({"convert", shared("atv_paper/problem_description_ATV.yaml"), "--to", "native-yaml", "-o",
                          (tmp.path / "x.yaml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "x.yaml"));
}

}  // namespace
