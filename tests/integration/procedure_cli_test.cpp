// `mend procedure ...` end to end on the example cell and the paper's procedures.
#include "cli_support.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <sys/wait.h>

using namespace mend::test;

namespace {
std::string procedure_example(const std::string& name) {
  return (source_dir() / "examples/procedures" / name).string();
}
}  // namespace

TEST(ProcedureCli, CheckOkAndJson) {
  auto r = run_mend({"procedure", "check", procedure_example("fig5_screw_not_found.py"), "--cell",
                     procedure_example("screw_cell.yaml"), "--state", procedure_example("screw_state.yaml")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "'recovery_screw_not_found' (5 operations): ok")) << r.out;
  r = run_mend({"procedure", "check", procedure_example("fig6_part_collision.py"), "--cell",
                procedure_example("screw_cell.yaml"), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("ok"), true);
  EXPECT_EQ(j.at("exit_code"), 0);
  EXPECT_EQ(j.at("cell"), procedure_example("screw_cell.yaml"));
  ASSERT_EQ(j.at("procedures").size(), 1u);
  EXPECT_EQ(j["procedures"][0].at("name"), "recovery_part_collision");
  EXPECT_EQ(j["procedures"][0].at("errors"), 0);
  EXPECT_TRUE(j.at("diagnostics").is_array());
}

TEST(ProcedureCli, CheckFindsProblemsAndBadInput) {
  TempDir dir;
  auto bad = dir.file("bad.py", "def r():\n    toolset.add_node(planning_node, 'x', 'atomic', agent='r9', duration=3)\n");
  auto r = run_mend({"procedure", "check", bad.string(), "--cell", procedure_example("screw_cell.yaml"), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  {
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), false);
    EXPECT_EQ(j.at("exit_code"), 1);
    const auto& found = j.at("procedures").at(0).at("diagnostics");
    ASSERT_FALSE(found.empty());
    bool unknown_agent = false;
    for (const auto& d : found)
      if (d.at("code") == "unknown-agent") {
        unknown_agent = true;
        EXPECT_EQ(d.at("line"), 2) << d;
        EXPECT_TRUE(d.contains("hint")) << d;
      }
    EXPECT_TRUE(unknown_agent) << found.dump(2);
  }
  auto broken = dir.file("broken.py", "def r():\n    __import__('os').system('echo pwned')\n");
  r = run_mend({"procedure", "check", broken.string(), "--cell", procedure_example("screw_cell.yaml")});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "broken.py:2:5")) << r.err;
  EXPECT_FALSE(contains(r.out + r.err, "pwned\n"));
  // The same refusal in JSON: a diagnostics array with the place, not a flattened message.
  r = run_mend({"procedure", "check", broken.string(), "--cell", procedure_example("screw_cell.yaml"), "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  {
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), false);
    EXPECT_EQ(j.at("exit_code"), 2);
    EXPECT_EQ(j.at("error").at("where"), broken.string());
    ASSERT_FALSE(j.at("diagnostics").empty()) << j.dump(2);
    const auto& d = j["diagnostics"][0];
    EXPECT_EQ(d.at("file"), broken.string());
    EXPECT_EQ(d.at("line"), 2);
    EXPECT_EQ(d.at("column"), 5);
    EXPECT_FALSE(contains(j.at("error").at("message").get<std::string>(), "\n")) << "the summary stays one line";
  }
  r = run_mend({"procedure", "check", (dir.path / "missing.py").string(), "--cell", procedure_example("screw_cell.yaml")});
  EXPECT_EQ(r.exit_code, 2);
  r = run_mend({"procedure", "check", bad.string()});  // no cell
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "no cell given")) << r.err;
}

TEST(ProcedureCli, TakesTheCellInEveryFormValidateTakes) {
  MEND_REQUIRE_LOCKHEED();
  TempDir dir;
  // A task for r1 under the toy's first sub-task: valid on the authors' toy cell however it is named.
  auto p = dir.file("p.py", "def recovery_retry():\n"
                            "    toolset.add_node(planning_node, 'recovery-retry_a1', 'atomic', agent='r1', duration=3)\n");
  const std::string toy = (lockheed_dir() / "toy").string();
  const std::vector<std::vector<std::string>> forms{
      {"--cell", toy + "/problem_description_toy.yaml"},
      {"--htn", toy + "/toy_prob.yaml", "--task-model", toy + "/task_model_toy.yaml", "--problem",
       toy + "/problem_description_toy.yaml"}};
  for (const auto& form : forms) {
    std::vector<std::string> args{"procedure", "check", p.string(), "--json"};
    args.insert(args.end(), form.begin(), form.end());
    RunResult r = run_mend(args);
    SCOPED_TRACE(form.front());
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), true);
    EXPECT_EQ(j.at("procedures").at(0).at("operations"), 1);
    args[1] = "apply";
    RunResult applied = run_mend(args);
    EXPECT_EQ(applied.exit_code, 0) << applied.out << applied.err;
    MEND_ASSERT_JSON(a, parse_json(applied));
    EXPECT_EQ(a.at("added_nodes").size(), 1u);
    EXPECT_EQ(a["added_nodes"][0].at("agent"), "r1");
  }
  // An incomplete set of three is a usage error that names what is missing.
  RunResult incomplete = run_mend({"procedure", "check", p.string(), "--htn", toy + "/toy_prob.yaml"});
  EXPECT_EQ(incomplete.exit_code, 2);
  EXPECT_TRUE(contains(incomplete.err, "need all three")) << incomplete.err;
  // Both forms at once: refused.
  RunResult both = run_mend({"procedure", "check", p.string(), "--cell", toy + "/problem_description_toy.yaml",
                             "--htn", toy + "/toy_prob.yaml", "--task-model", toy + "/task_model_toy.yaml",
                             "--problem", toy + "/problem_description_toy.yaml"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(contains(both.err, "not both")) << both.err;
}

TEST(ProcedureCli, ApplyWritesANewCellThatLoadsAgain) {
  TempDir dir;
  const auto out = (dir.path / "new.yaml").string();
  auto r = run_mend({"procedure", "apply", procedure_example("fig5_screw_not_found.py"), "--cell",
                     procedure_example("screw_cell.yaml"), "--state", procedure_example("screw_state.yaml"), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "5 node(s) added")) << r.out;
  EXPECT_TRUE(contains(r.out, "+ assembly/fasten_cover/recovery-screw_not_found (sequential, position 3)")) << r.out;
  // The written cell takes the procedure's ids: applying again is refused (duplicate ids), with every problem.
  r = run_mend({"procedure", "apply", procedure_example("fig5_screw_not_found.py"), "--cell", out, "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  {
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), false);
    EXPECT_EQ(j.at("exit_code"), 1);
    bool duplicate = false;
    for (const auto& d : j.at("diagnostics"))
      duplicate = duplicate || contains(d.at("message").get<std::string>(), "already exists in the cell");
    EXPECT_TRUE(duplicate) << j.dump(2);
  }
  // .json names a JSON cell and state.
  const auto json_cell = (dir.path / "new.json").string(), json_state = (dir.path / "state.json").string();
  r = run_mend({"procedure", "apply", procedure_example("r2_down.json"), "--cell", procedure_example("screw_cell.yaml"),
                "--json", "--out", json_cell, "--state-out", json_state});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  ASSERT_EQ(j.at("agent_states").size(), 1u);
  EXPECT_EQ(j["agent_states"][0].at("to"), "unavailable");
  EXPECT_TRUE(j.at("diagnostics").is_array());
  EXPECT_EQ(run_mend({"validate", json_cell}).exit_code, 0);
  EXPECT_TRUE(nlohmann::json::accept(read_text(json_cell))) << "the cell was written as JSON";
  EXPECT_TRUE(nlohmann::json::accept(read_text(json_state))) << "the state was written as JSON";
}

TEST(ProcedureCli, ConvertExtractAndGrammar) {
  auto r = run_mend({"procedure", "convert", procedure_example("fig6_part_collision.py"), "--format", "ops"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  TempDir dir;
  auto ops = dir.file("p.json", r.out);
  // The syntax follows the output's suffix: .py is code.
  const auto code = (dir.path / "p.py").string();
  r = run_mend({"procedure", "convert", ops.string(), "--out", code});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_text(code);
  EXPECT_TRUE(contains(text, "def recovery_part_collision():")) << text;
  EXPECT_TRUE(contains(text, "# contingency.category: motion")) << text;
  // Without --format and without a telling suffix the syntax must be named.
  r = run_mend({"procedure", "convert", ops.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--format")) << r.err;
  r = run_mend({"procedure", "convert", ops.string(), "--to", "code"});  // --to: the older name
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "def recovery_part_collision():")) << r.out;

  r = run_mend({"procedure", "extract", procedure_example("llm_answer.md")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "def recovery_r2_down():")) << r.out;
  EXPECT_TRUE(contains(r.err, "trailing call")) << r.err;
  r = run_mend({"procedure", "extract", procedure_example("llm_answer.md"), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  {
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), true);
    EXPECT_EQ(j.at("procedures"), nlohmann::json::array({"recovery_screw_not_found", "recovery_r2_down"}));
    EXPECT_TRUE(j.at("diagnostics").empty());
  }
  // --contingency binds a function's parameters; it also makes the grammar the cell's own.
  auto contingency = dir.file("c.yaml", "name: screw not found\ncategory: part\nfailed: insert_screw1\nagent: r1\n");
  const auto with_parameter = (source_dir() / "tests/data/llm/parameter.py").string();
  r = run_mend({"procedure", "extract", with_parameter});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(contains(r.err, "the parameter `agent` is bound from the contingency, which names no agent")) << r.err;
  r = run_mend({"procedure", "extract", with_parameter, "--cell", procedure_example("screw_cell.yaml"),
                "--contingency", contingency.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "agent=\"r1\"")) << r.out;
  r = run_mend({"procedure", "grammar", "--format", "gbnf", "--cell", procedure_example("screw_cell.yaml"),
                "--contingency", contingency.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "root ::= \"def recovery_screw_not_found():\\n\"")) << r.out.substr(0, 300);
  r = run_mend({"procedure", "grammar", "--format", "json-schema", "--contingency", contingency.string()});
  EXPECT_EQ(r.exit_code, 2) << "a contingency needs its cell";
  auto prose = dir.file("prose.md", "I cannot help with that.\n");
  r = run_mend({"procedure", "extract", prose.string(), "--json"});
  EXPECT_EQ(r.exit_code, 1);
  {
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), false);
    ASSERT_EQ(j.at("diagnostics").size(), 1u);
    EXPECT_EQ(j["diagnostics"][0].at("code"), "no-procedure");
  }
  r = run_mend({"procedure", "check", procedure_example("llm_answer.md"), "--from", "raw", "--cell",
                procedure_example("screw_cell.yaml")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_mend({"procedure", "grammar", "--format", "gbnf"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.out, "root ")) << r.out.substr(0, 400);
  r = run_mend({"procedure", "grammar", "--format", "json-schema"});
  EXPECT_EQ(r.exit_code, 0);
  MEND_ASSERT_JSON(schema, parse_json(r));
  EXPECT_TRUE(contains(schema.dump(), "\"oneOf\""));
  r = run_mend({"procedure", "grammar", "--format", "ebnf"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(ProcedureCli, AuthorsPoliciesCheckInCompatMode) {
  MEND_REQUIRE_LOCKHEED();
  const auto policies = (lockheed_dir() / "contingency_policies.yaml").string();
  auto r = run_mend({"procedure", "convert", policies, "--format", "code"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "def agent_I_r11_motor_malfunction():"));
  const auto cell = (lockheed_dir() / "atv_case_study/current_problem_description_ATV.yaml").string();
  r = run_mend({"--compat", "authors", "procedure", "check", policies, "--cell", cell, "--name", "ATV_trunk_missing",
                "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  {
    MEND_ASSERT_JSON(j, parse_json(r));
    bool missing_duration = false;
    for (const auto& d : j.at("procedures").at(0).at("diagnostics"))
      missing_duration = missing_duration || d.at("code") == "missing-duration";
    EXPECT_TRUE(missing_duration) << j.dump(2);
    EXPECT_FALSE(j.at("diagnostics").empty()) << "the authors' reading reports its deviations";
  }
  r = run_mend({"procedure", "check", policies, "--cell", cell, "--name", "ATV_trunk_missing"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
}

// Standard input without end (a device, here under a 1 GiB address-space cap) is read only up to the
// procedure limit and refused naming it, for `procedure check -`, as every other input. A sanitizer build runs
// without the cap: AddressSanitizer's shadow memory alone is larger than it.
TEST(ProcedureCli, EndlessStandardInputStopsAtTheLimit) {
#ifdef MEND_SANITIZED
  const std::string cap;
#else
  const std::string cap = "ulimit -v 1048576; ";
#endif
  const std::string command = cap + "'" + std::string(MEND_BINARY) + "' procedure check - --cell '" +
                              procedure_example("screw_cell.yaml") + "' < /dev/zero > /dev/null 2> endless_stdin.txt";
  const int status = std::system(("bash -c \"" + command + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in("endless_stdin.txt");
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("'standard input' holds more than the limit of 1048576 bytes"), std::string::npos) << err;
}
