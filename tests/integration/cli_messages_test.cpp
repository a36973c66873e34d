// Exit codes that mean the same in every command, and messages that stay short and readable whatever the
// input holds: excerpts of quoted input, repeated findings counted, unknown commands named.
#include "cli_support.hpp"

namespace {
using namespace mend::test;
namespace fs = std::filesystem;

// The longest line of a command's output (stdout and stderr).
std::size_t longest_line(const RunResult& r) {
  std::size_t longest = 0;
  for (const std::string* text : {&r.out, &r.err}) {
    std::size_t start = 0;
    while (start < text->size()) {
      std::size_t end = text->find('\n', start);
      if (end == std::string::npos) end = text->size();
      longest = std::max(longest, end - start);
      start = end + 1;
    }
  }
  return longest;
}

std::size_t lines_of(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(CliMessages, RecoverExitsAsScheduleDoesOnBlockedWork) {
  TempDir dir;
  const std::string scenario = (source_dir() / "examples/scenarios/atv_engine_leak").string();
  // The AGV, the only mobile agent, is away for good: every transfer and all that follows is blocked.
  const fs::path away = dir.file("away.yaml", "now: 0\nunavailable: [{agent: agv, from: 0}]\n");
  const fs::path cell = dir.path / "new.yaml", state = dir.path / "new_state.yaml";
  RunResult recovered = run_mend({"recover", example("atv.yaml"), "--state", away.string(), "--contingency",
                                  scenario + "/contingency.yaml", "--procedure", scenario + "/procedure.py",
                                  "--time-limit", "1", "--json", "--out", cell.string(), "--state-out",
                                  state.string()});
  EXPECT_EQ(recovered.exit_code, 1) << recovered.err;
  MEND_ASSERT_JSON(j, parse_json(recovered));
  ASSERT_TRUE(j.contains("blocked")) << recovered.out;
  EXPECT_GT(j["blocked"].size(), 40u);
  EXPECT_EQ(j.value("exit_code", -1), 1);
  EXPECT_EQ(j.value("ok", true), false);
  // The files are still written, and `mend schedule` on them gives the same exit code.
  RunResult scheduled = run_mend({"schedule", cell.string(), "--state", state.string(), "--time-limit", "1"});
  EXPECT_EQ(scheduled.exit_code, 1) << scheduled.err;
  EXPECT_TRUE(contains(scheduled.out, "blocked (")) << scheduled.out;

  // Nothing blocked: both exit 0.
  RunResult fine = run_mend({"recover", example("atv.yaml"), "--at", "871", "--contingency",
                             scenario + "/contingency.yaml", "--procedure", scenario + "/procedure.py",
                             "--time-limit", "1", "--out", cell.string(), "--state-out", state.string()});
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_EQ(run_mend({"schedule", cell.string(), "--state", state.string(), "--time-limit", "1"}).exit_code, 0);
}

TEST(CliMessages, TooManyProductsIsAUsageError) {
  for (const char* command : {"schedule", "export-model"}) {
    RunResult r = run_mend({command, example("toy.yaml"), "--products", "100000"});
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "100000 products of 7 tasks exceed 100000 tasks")) << r.err;
  }
}

TEST(CliMessages, ASecondFileThatIsNotAScheduleIsUnreadable) {
  TempDir dir;
  const std::vector<fs::path> not_schedules = {
      example("toy.yaml"),                                  // a cell
      dir.file("map.json", R"({"a": 1})"),                  // a map without assignments
      dir.file("entries.json", R"({"assignments": [1, 2]})"),  // assignments that are not maps
      dir.file("x.csv", "just,some,columns\n1,2,3\n"),      // a CSV without mend's header
  };
  for (const auto& file : not_schedules) {
    RunResult r = run_mend({"check", example("toy.yaml"), file.string()});
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_TRUE(contains(r.err, file.string() + ": cannot be read (exit 2)")) << r.err;
  }
  // A schedule with a wrong task is read; its content is the problem (exit 1).
  RunResult wrong = run_mend({"check", example("toy.yaml"),
                              dir.file("wrong.json", R"({"assignments": [{"task": "zz", "agent": "arm1", "start": 0,
                                                         "end": 1}]})")
                                  .string()});
  EXPECT_EQ(wrong.exit_code, 1) << wrong.err;
}

TEST(CliMessages, AHugeValueIsQuotedAsAnExcerpt) {
  TempDir dir;
  const std::string huge(10u << 20, 'v');
  const fs::path cell = dir.file(
      "huge.yaml", "mend: 1\nname: x\nagents: [{id: r1, kind: " + huge + "}]\nhtn: {id: a, type: atomic, agents: {r1: 1}}\n");
  RunResult r = run_mend({"validate", cell.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err.substr(0, 2000);
  EXPECT_TRUE(contains(r.out + r.err, "... (10485760 bytes)")) << r.out.substr(0, 2000);
  EXPECT_LT(r.out.size() + r.err.size(), 2000u);
}

TEST(CliMessages, AFileNamedByAProblemDescriptionIsNotEchoed) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 200; ++i) text += "line" + std::to_string(i) + ":x:" + std::to_string(i) + ":/home:/bin/sh\n";
  dir.file("accounts", text);
  const fs::path problem =
      dir.file("problem.yaml", "htn_model_id: accounts\ntask_model_id: accounts\nagents: {r1: available}\n");
  RunResult r = run_mend({"validate", problem.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(contains(r.out + r.err, "line199")) << r.out << r.err;
  EXPECT_LT(longest_line(r), 400u) << r.out << r.err;
}

TEST(CliMessages, AnAliasedSubtreeIsReportedOnceWithItsCount) {
  TempDir dir;
  // 4 copies of a 4-task subtree inside 4 copies...: one node id repeated 4^5 = 1024 times.
  std::string yaml = "mend: 1\nname: alias\nagents: [{id: r1, kind: robot}]\nx:\n  - &l0 {id: t, type: atomic, agents: {r1: 1}}\n";
  for (int level = 1; level <= 5; ++level)
    yaml += "  - &l" + std::to_string(level) + " {id: p" + std::to_string(level) + ", type: parallel, children: [*l" +
            std::to_string(level - 1) + ", *l" + std::to_string(level - 1) + ", *l" + std::to_string(level - 1) +
            ", *l" + std::to_string(level - 1) + "]}\n";
  yaml += "htn: {id: root, type: sequential, children: [*l5]}\n";
  RunResult r = run_mend({"validate", dir.file("alias.yaml", yaml).string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.out, "node id 't' is used twice")) << r.out;
  EXPECT_TRUE(contains(r.out, "(1023 times)")) << r.out;
  EXPECT_LE(lines_of(r.out), 8u) << r.out;
  // JSON carries the same summary: one entry with its count; the error total is every finding.
  RunResult j = run_mend({"validate", "--json", dir.file("alias.yaml", yaml).string()});
  MEND_ASSERT_JSON(validated, parse_json(j));
  const auto cells = validated.value("cells", nlohmann::json::array());
  ASSERT_EQ(cells.size(), 1u) << j.out;
  EXPECT_LE(cells[0]["diagnostics"].size(), 6u);
  int counted = 0;
  for (const auto& d : cells[0]["diagnostics"])
    if (contains(d.value("message", ""), "node id 't'")) counted = d.value("count", 0);
  EXPECT_EQ(counted, 1023) << j.out;
  EXPECT_EQ(cells[0].value("errors", 0), 1023 + 255 + 63 + 15 + 3) << j.out;
}

TEST(CliMessages, AnUnknownCommandIsNamedWithTheKnownOnes) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"frobnicate"}, {"--compat", "authors", "frobnicate", "x.yaml"}}) {
    RunResult r = run_mend(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "mend: unknown command 'frobnicate'; the commands are: validate, show, convert")) << r.err;
    EXPECT_TRUE(contains(r.err, "recover")) << r.err;
  }
  RunResult none = run_mend({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(contains(none.err, "mend: no command given; the commands are: validate")) << none.err;
  EXPECT_EQ(run_mend({"--help"}).exit_code, 0);
  EXPECT_EQ(run_mend({"--compat", "authors", "validate", example("toy.yaml")}).exit_code, 0);
}

TEST(CliMessages, AByteOrderMarkDoesNotChangeAProceduresSyntax) {
  TempDir dir;
  const std::string code = read_file(source_dir() / "examples/procedures/fig5_screw_not_found.py");
  const fs::path marked = dir.file("fig5.py", "\xEF\xBB\xBF" + code);
  const std::string cell = (source_dir() / "examples/procedures/screw_cell.yaml").string();
  for (const char* from : {"auto", "code"}) {
    RunResult r = run_mend({"procedure", "check", marked.string(), "--cell", cell, "--from", from});
    EXPECT_EQ(r.exit_code, 0) << from << ": " << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "procedure 'recovery_screw_not_found' (5 operations): ok")) << r.out;
  }
}

}  // namespace
