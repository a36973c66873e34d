// `mend convert` through the built binary: round trips native <-> authors' format, outputs, errors.
#include "cli_support.hpp"

#include <fstream>
#include <sstream>

namespace {
using namespace mend::test;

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
    MEND_ASSERT_JSON(before, summary_of(original));
    // native: everything survives, and YAML -> JSON -> YAML is stable text
    const auto json = (tmp.path / (std::string(name) + ".json")).string();
    const auto yaml = (tmp.path / (std::string(name) + ".yaml")).string();
    const auto yaml2 = (tmp.path / (std::string(name) + ".2.yaml")).string();
    ASSERT_EQ(run_mend({"convert", original, "--format", "native-json", "-o", json}).exit_code, 0);
    ASSERT_EQ(run_mend({"convert", json, "--format", "native-yaml", "-o", yaml}).exit_code, 0);
    ASSERT_EQ(run_mend({"convert", yaml, "--format", "native-yaml", "-o", yaml2}).exit_code, 0);
    EXPECT_EQ(read_text(yaml), read_text(yaml2));
    for (const auto& f : {json, yaml}) {
      EXPECT_EQ(run_mend({"validate", f}).exit_code, 0) << f;
      EXPECT_EQ(summary_of(f), before) << f;  // an optional that holds the same object
    }
    // authors' format: the HTN and the work survive; what it cannot hold is reported
    const auto dir = tmp.path / (std::string(name) + "-authors");
    RunResult a = run_mend({"convert", original, "--format", "authors", "-o", dir.string(), "--stem", "cell"});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_TRUE(contains(a.err, "lost-in-authors-format")) << a.err;  // parts, stations, distributions
    const auto problem = (dir / "cell_problem_description.yaml").string();
    ASSERT_TRUE(std::filesystem::exists(dir / "cell_htn.yaml"));
    ASSERT_TRUE(std::filesystem::exists(dir / "cell_task_model.yaml"));
    EXPECT_EQ(run_mend({"validate", problem}).exit_code, 0);
    MEND_ASSERT_JSON(after, summary_of(problem));
    expect_same_work(after, before);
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
    MEND_ASSERT_JSON(before, summary_of(shared(c.problem), global));
    const std::string native = (tmp.path / ("cell" + std::to_string(++k) + ".yaml")).string();
    ASSERT_EQ(with({"convert", shared(c.problem), "--format", "native-yaml", "-o", native}).exit_code, 0);
    EXPECT_EQ(with({"validate", native}).exit_code, 0);
    EXPECT_EQ(summary_of(native, global), before);  // an optional that holds the same object
    // native -> authors -> native is lossless for what the authors' format holds
    const auto dir = tmp.path / ("authors" + std::to_string(k));
    ASSERT_EQ(with({"convert", native, "--format", "authors", "-o", dir.string(), "--stem", "rt"}).exit_code, 0);
    const std::string back = (tmp.path / ("back" + std::to_string(k) + ".yaml")).string();
    ASSERT_EQ(with({"convert", (dir / "rt_problem_description.yaml").string(), "--format", "native-yaml", "-o", back})
                  .exit_code,
              0);
    MEND_ASSERT_JSON(after, summary_of(back, global));
    expect_same_work(after, before);
    if (c.strict_ok) {  // clean files: the authors' three files give the same cell as the problem description
      RunResult three = run_mend({"show", "--json", "-s", "--htn", (dir / "rt_htn.yaml").string(), "--task-model",
                                  (dir / "rt_task_model.yaml").string(), "--problem",
                                  (dir / "rt_problem_description.yaml").string()});
      ASSERT_EQ(three.exit_code, 0) << three.err;
      MEND_ASSERT_JSON(shown, parse_json(three));
      expect_same_work(shown.at("summary"), before);
    }
  }
}

TEST(CliConvert, WritesToStdoutOrReportsAsJson) {
  RunResult out = run_mend({"convert", example("toy.yaml"), "--format", "native-yaml"});
  ASSERT_EQ(out.exit_code, 0) << out.err;
  EXPECT_TRUE(out.out.starts_with("mend: 1\n")) << out.out;
  EXPECT_TRUE(contains(out.out, "pick_bracket")) << out.out;
  RunResult js = run_mend({"convert", example("toy.yaml"), "--format", "native-json"});
  ASSERT_EQ(js.exit_code, 0);
  MEND_ASSERT_JSON(cell, parse_json(js));
  EXPECT_EQ(cell.at("htn").at("id"), "bracket_assembly");

  TempDir tmp;
  RunResult report = run_mend({"convert", "--json", example("toy.yaml"), "--format", "authors", "-o",
                               (tmp.path / "new" / "dir").string()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  MEND_ASSERT_JSON(j, parse_json(report));
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_EQ(j["to"], "authors");
  ASSERT_EQ(j["written"].size(), 3u);
  for (const auto& f : j["written"]) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>())) << f;
  ASSERT_FALSE(j.at("diagnostics").empty());  // parts and distributions do not fit the authors' format
  for (const auto& d : j["diagnostics"]) EXPECT_EQ(d.at("code"), "lost-in-authors-format") << d;
}

TEST(CliConvert, UsageAndOutputErrorsExitTwo) {
  TempDir tmp;
  RunResult no_dir = run_mend({"convert", example("toy.yaml"), "--format", "authors"});
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_TRUE(contains(no_dir.err, "-o DIR")) << no_dir.err;
  RunResult unnamed = run_mend({"convert", example("toy.yaml"), "-o", (tmp.path / "cell.txt").string()});
  EXPECT_EQ(unnamed.exit_code, 2);  // .txt says no format, and none is named
  EXPECT_TRUE(contains(unnamed.err, "--format")) << unnamed.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "cell.txt"));
  EXPECT_EQ(run_mend({"convert", example("toy.yaml"), "--format", "xml", "-o", "x"}).exit_code, 2);
  RunResult plain = run_mend({"convert", example("toy.yaml")});  // no --format, no -o: native YAML on stdout
  EXPECT_EQ(plain.exit_code, 0);
  EXPECT_TRUE(plain.out.starts_with("mend: 1\n")) << plain.out.substr(0, 200);
  RunResult unwritable =
      run_mend({"convert", example("toy.yaml"), "--format", "native-yaml", "-o", (tmp.path / "no" / "x.yaml").string()});
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_TRUE(contains(unwritable.err, "cannot write")) << unwritable.err;
  auto file = tmp.file("plain", "x");
  RunResult over_file = run_mend({"convert", example("toy.yaml"), "--format", "authors", "-o", file.string()});
  EXPECT_EQ(over_file.exit_code, 2);
  EXPECT_TRUE(contains(over_file.err, "output directory")) << over_file.err;
}

TEST(CliConvert, TheFormatIsNamedOrTakenFromTheSuffix) {
  TempDir tmp;
  const auto json = (tmp.path / "cell.json").string(), yaml = (tmp.path / "cell.yml").string(),
             forced = (tmp.path / "forced.yaml").string();
  ASSERT_EQ(run_mend({"convert", example("toy.yaml"), "-o", json}).exit_code, 0);
  ASSERT_EQ(run_mend({"convert", example("toy.yaml"), "-o", yaml}).exit_code, 0);
  ASSERT_EQ(run_mend({"convert", example("toy.yaml"), "--format", "native-json", "-o", forced}).exit_code, 0);
  EXPECT_TRUE(nlohmann::json::accept(read_text(json))) << "a .json output is JSON";
  EXPECT_TRUE(read_text(yaml).starts_with("mend: 1\n")) << "a .yml output is YAML";
  EXPECT_TRUE(nlohmann::json::accept(read_text(forced))) << "--format wins over the suffix";
  // --to is the older name of --format.
  RunResult old_name = run_mend({"convert", example("toy.yaml"), "--to", "native-json"});
  ASSERT_EQ(old_name.exit_code, 0);
  EXPECT_TRUE(nlohmann::json::accept(old_name.out));
}

TEST(CliConvert, RefusesAnInvalidCell) {
  MEND_REQUIRE_LOCKHEED();
  TempDir tmp;
  RunResult r = run_mend({"convert", shared("atv_paper/problem_description_ATV.yaml"), "--format", "native-yaml", "-o",
                          (tmp.path / "x.yaml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "x.yaml"));
}

}  // namespace
