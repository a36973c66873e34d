// Writes that lose no data: an output never replaces one of the command's inputs, a failed write leaves the
// previous file as it was, standard output errors give exit 2, and no cell chooses where files go.
#include "cli_support.hpp"

#include <sys/stat.h>

namespace {
using namespace mend::test;
namespace fs = std::filesystem;

fs::path copy_example(const TempDir& dir, const std::string& from, const std::string& name) {
  fs::copy_file(source_dir() / from, dir.path / name);
  return dir.path / name;
}

// The refusal names the output and the input; nothing was written and the input is as it was.
void expect_refused(const RunResult& r, const fs::path& input, const std::string& before) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "refusing to write")) << r.err;
  EXPECT_TRUE(contains(r.err, "it is the input '" + input.string() + "'")) << r.err;
  EXPECT_EQ(read_file(input), before);
}

TEST(CliOutput, ConvertOntoItsInputIsRefusedAndTheInputKept) {
  TempDir dir;
  const fs::path cell = copy_example(dir, "examples/cells/atv.yaml", "atv.yaml");
  const std::string before = read_file(cell);
  ASSERT_FALSE(before.empty());
  ASSERT_EQ(before, read_file(source_dir() / "examples/cells/atv.yaml")) << "the copy is the example";
  fs::create_symlink(cell, dir.path / "link.yaml");
  for (const fs::path& out : {cell, dir.path / "." / "atv.yaml", dir.path / "link.yaml"}) {
    for (const char* to : {"native-yaml", "native-json"}) {
      RunResult r = run_mend({"convert", cell.string(), "--to", to, "-o", out.string()});
      expect_refused(r, cell, before);
      EXPECT_TRUE(contains(r.err, "refusing to write '" + out.string() + "'")) << r.err;
    }
  }
  EXPECT_EQ(files_below(dir.path), (std::vector<std::string>{"atv.yaml", "link.yaml"}));
}

TEST(CliOutput, EveryCommandRefusesToReplaceAnInput) {
  TempDir dir;
  const fs::path toy = copy_example(dir, "examples/cells/toy.yaml", "toy.yaml");
  const fs::path atv = copy_example(dir, "examples/cells/atv.yaml", "atv.yaml");
  const fs::path contingency =
      copy_example(dir, "examples/scenarios/atv_engine_leak/contingency.yaml", "contingency.yaml");
  const fs::path procedure = copy_example(dir, "examples/scenarios/atv_engine_leak/procedure.py", "procedure.py");
  const fs::path screw_cell = copy_example(dir, "examples/procedures/screw_cell.yaml", "screw_cell.yaml");
  const fs::path screw_proc = copy_example(dir, "examples/procedures/fig5_screw_not_found.py", "fig5.py");
  const fs::path other = dir.path / "other.json";
  const std::string t = toy.string(), a = atv.string();
  ASSERT_EQ(run_mend({"schedule", t, "--time-limit", "1", "-o", (dir.path / "plan.json").string()}).exit_code, 0);
  const fs::path plan = dir.path / "plan.json";

  struct Case {
    std::vector<std::string> args;
    fs::path input;
  };
  const std::vector<Case> cases = {
      {{"schedule", t, "--time-limit", "1", "-o", t}, toy},
      {{"schedule", t, "--time-limit", "1", "-o", other.string(), "--gantt", t}, toy},
      {{"schedule", t, "--time-limit", "1", "--csv", t}, toy},
      {{"check", t, plan.string(), "--gantt", plan.string()}, plan},
      {{"export-model", t, "-o", t}, toy},
      {{"convert", t, "--to", "native-json", "-o", t}, toy},
      {{"procedure", "apply", screw_proc.string(), "--cell", screw_cell.string(), "--out", screw_cell.string()},
       screw_cell},
      {{"procedure", "apply", screw_proc.string(), "--cell", screw_cell.string(), "--out", other.string(),
        "--state-out", screw_proc.string()},
       screw_proc},
      {{"procedure", "convert", screw_proc.string(), "--to", "code", "--out", screw_proc.string()}, screw_proc},
      {{"recover", a, "--at", "871", "--contingency", contingency.string(), "--procedure", procedure.string(),
        "--time-limit", "1", "--schedule-out", procedure.string()},
       procedure},
      {{"recover", a, "--at", "871", "--contingency", contingency.string(), "--procedure", procedure.string(),
        "--time-limit", "1", "--out", other.string(), "--state-out", contingency.string()},
       contingency},
  };
  for (const auto& c : cases) {
    const std::string before = read_file(c.input);
    RunResult r = run_mend(c.args);
    SCOPED_TRACE(c.args[0] + " " + c.args[1]);
    expect_refused(r, c.input, before);
    EXPECT_FALSE(fs::exists(other)) << "another output was written before the refusal";
  }
}

TEST(CliOutput, AnAuthorsProblemDescriptionsFilesAreInputsToo) {
  MEND_REQUIRE_LOCKHEED();
  TempDir dir;
  fs::copy(lockheed_dir() / "toy", dir.path / "toy");
  const fs::path problem = dir.path / "toy" / "problem_description_toy.yaml";
  const fs::path task_model = dir.path / "toy" / "task_model_toy.yaml";
  const std::string before = read_file(task_model);
  RunResult r = run_mend({"convert", problem.string(), "--to", "native-yaml", "-o", task_model.string()});
  expect_refused(r, task_model, before);
}

TEST(CliOutput, AuthorsFilesWrittenOverThemselvesAreRefused) {
  TempDir dir;
  ASSERT_EQ(run_mend({"convert", example("toy.yaml"), "--to", "authors", "-o", dir.path.string(), "--stem", "x"})
                .exit_code,
            0);
  const fs::path problem = dir.path / "x_problem_description.yaml";
  const std::string before = read_file(dir.path / "x_htn.yaml");
  RunResult r = run_mend({"convert", problem.string(), "--to", "authors", "-o", dir.path.string(), "--stem", "x"});
  expect_refused(r, dir.path / "x_htn.yaml", before);
}

TEST(CliOutput, AFailedWriteLeavesThePreviousFileAsItWas) {
  TempDir dir;
  const fs::path out = dir.file("out.yaml", "previous\n");
  const RunSetup capped{.file_size_limit = 4096};
  RunResult r = run_mend({"convert", example("atv.yaml"), "--to", "native-yaml", "-o", out.string()}, {}, capped);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "cannot write '" + out.string() + "' (File too large)")) << r.err;
  EXPECT_EQ(read_file(out), "previous\n");
  // The three authors' files: none is changed when one cannot be written, and no temporary is left.
  const std::vector<std::string> names = {"atv_htn.yaml", "atv_problem_description.yaml", "atv_task_model.yaml"};
  for (const auto& n : names) dir.file(n, "old " + n);
  RunResult authors = run_mend(
      {"convert", example("atv.yaml"), "--to", "authors", "-o", dir.path.string(), "--stem", "atv"}, {}, capped);
  EXPECT_EQ(authors.exit_code, 2) << authors.err;
  EXPECT_TRUE(contains(authors.err, "(File too large); no output file was changed")) << authors.err;
  for (const auto& n : names) EXPECT_EQ(read_file(dir.path / n), "old " + n);
  std::vector<std::string> expected = names;
  expected.push_back("out.yaml");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(files_below(dir.path), expected);
}

TEST(CliOutput, StandardOutputErrorsExitTwo) {
  const RunSetup full{.stdout_file = "/dev/full"};
  const std::vector<std::vector<std::string>> commands = {
      {"convert", example("atv.yaml"), "--to", "native-yaml"},
      {"schedule", example("toy.yaml"), "--time-limit", "1", "--json"},
      {"show", "--json", example("atv.yaml")},
      {"validate", example("toy.yaml")},
      {"--help"},
  };
  for (const auto& args : commands) {
    RunResult r = run_mend(args, {}, full);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "mend: cannot write to standard output")) << args[0] << ": " << r.err;
  }
  // Named as an output file, a device is written in place: /dev/full fails, /dev/null stays a device.
  RunResult r = run_mend({"convert", example("toy.yaml"), "--to", "native-json", "-o", "/dev/full"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_EQ(run_mend({"convert", example("toy.yaml"), "--to", "native-json", "-o", "/dev/null"}).exit_code, 0);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(CliOutput, ACellNameNeverChoosesWhereTheAuthorsFilesGo) {
  TempDir dir;
  const fs::path out = dir.path / "a" / "b" / "out";
  const std::string cell = read_file(example("toy.yaml"));
  ASSERT_TRUE(contains(cell, "\nname: ")) << "the toy cell has a name line to replace";
  const std::string absolute = (dir.path / "abs").string();
  const std::vector<std::string> names = {"../../x", "../../../escaped", absolute, "a/b", "..", ".", "\"\"",
                                          "\"x\\0y\"", "\"line\\nbreak\"", "'..\\..\\win'"};
  for (const auto& name : names) {
    std::string text = cell;
    const auto at = text.find("\nname: ") + 7;
    text.replace(at, text.find('\n', at) - at, name.front() == '"' || name.front() == '\'' ? name : "\"" + name + "\"");
    const fs::path input = dir.file("named.yaml", text);
    RunResult r = run_mend({"convert", input.string(), "--to", "authors", "-o", out.string()});
    SCOPED_TRACE(name);
    // Written, or refused by the reader: in both cases nothing outside out/.
    for (const auto& f : files_below(dir.path))
      EXPECT_TRUE(f == "named.yaml" || f.starts_with("a/b/out/")) << "written outside -o DIR: " << f;
    if (r.exit_code == 0) {
      EXPECT_EQ(files_below(out).size() % 3, 0u);
    }
  }
  EXPECT_FALSE(fs::exists(absolute + "_htn.yaml"));
  // An explicit --stem that is not a plain file name is refused with the reason.
  for (const std::string stem : {"../x", "/tmp/x", "a/b", "..", "."}) {
    RunResult r = run_mend({"convert", example("toy.yaml"), "--to", "authors", "-o", out.string(), "--stem", stem});
    EXPECT_EQ(r.exit_code, 2) << stem << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "cannot name files inside")) << r.err;
  }
}

}  // namespace
