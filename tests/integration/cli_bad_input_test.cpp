// Broken and hostile inputs through every cell-reading command: a clear message naming the file, exit code 2,
// never a crash.
#include "cli_support.hpp"

#include <fstream>

namespace {
using namespace mend::test;

struct BadInput {
  std::string name;
  std::string content;
  std::string message;  // a part of the expected explanation
};

std::string deep_flow_yaml(int levels) {
  std::string s = "mend: 1\nhtn: ";
  for (int i = 0; i < levels; ++i) s += "{id: n" + std::to_string(i) + ", type: sequential, children: [";
  s += "{id: leaf, type: atomic, agents: {r1: 1}}";
  for (int i = 0; i < levels; ++i) s += "]}";
  return s + "\n";
}

std::string deep_json(int levels) {
  std::string s = R"({"mend": 1, "htn": )";
  for (int i = 0; i < levels; ++i) s += R"({"id": "n)" + std::to_string(i) + R"(", "type": "sequential", "children": [)";
  s += R"({"id": "leaf", "type": "atomic", "agents": {"r1": 1}})";
  for (int i = 0; i < levels; ++i) s += "]}";
  return s + "}";
}

std::string deep_block_yaml(int levels) {
  std::string s = "mend: 1\nhtn:\n";
  for (int i = 0; i < levels; ++i) {
    const std::string pad(static_cast<std::size_t>(2 * i + 2), ' ');
    s += pad + "id: n" + std::to_string(i) + "\n" + pad + "type: sequential\n" + pad + "children:\n" + pad + "-\n";
  }
  return s;
}


// A 10 MB cell file cut off inside its HTN (after 10 MB of commented-out agents).
std::string ten_megabytes_cut_short() {
  std::string s = "mend: 1\nagents:\n";
  s.reserve((10u << 20) + 100);
  while (s.size() < (10u << 20)) s += "#  - {id: robot_" + std::to_string(s.size()) + ", kind: robot}\n";
  return s + "htn: {id: root, type: sequential, children: [{id: a, type: atomic, agents: {robot_1: ";
}

// Every byte value once, as in a binary file.
std::string every_byte() {
  std::string s;
  for (int b = 0; b < 256; ++b) s += static_cast<char>(b);
  return s;
}

std::vector<BadInput> bad_inputs() {
  std::string toy;
  {
    std::ifstream in(example("toy.yaml"), std::ios::binary);
    toy.assign(std::istreambuf_iterator<char>(in), {});
  }
  return {
      {"truncated.yaml", toy.substr(0, toy.find("agents: {arm2") + 14), "YAML"},  // inside a flow map
      {"unclosed.json", R"({"mend": 1, "htn": {"id": "r", "type": )", "JSON"},
      {"wrong_types.yaml", "mend: 1\nagents: 5\nhtn: {id: r, type: atomic, agents: [1, 2]}\n", "must be"},
      {"htn_is_a_list.yaml", "mend: 1\nhtn: [1, 2, 3]\n", "htn"},
      {"empty.yaml", "", "empty"},
      {"only_comments.yaml", "# nothing here\n", "cell"},
      {"not_utf8.yaml", "mend: 1\nname: \"caf\xe9\"\n", "UTF-8"},
      {"binary.yaml", every_byte(), "UTF-8"},
      {"deep_flow.yaml", deep_flow_yaml(10000), "nest"},
      {"deep_block.yaml", deep_block_yaml(1200), "nest"},  // block indentation grows: 1200 levels are ~6 MB
      {"deep.json", deep_json(10000), "nest"},
      {"brackets.yaml", std::string(10000, '[') + std::string(10000, ']'), "nest"},
      {"ten_megabytes.yaml", ten_megabytes_cut_short(), "YAML"},
      {"scalar.yaml", "just a sentence\n", "not a cell"},
  };
}

std::vector<std::vector<std::string>> commands(const std::string& path, const std::filesystem::path& out) {
  return {{"validate", path},
          {"validate", "--json", path},
          {"show", path},
          {"show", "--json", path},
          {"convert", path, "--format", "native-json", "-o", (out / "x.json").string()},
          {"convert", path, "--format", "authors", "-o", (out / "authors").string()}};
}

void expect_clean_refusal(const std::vector<std::string>& args, const std::string& file, const std::string& message) {
  std::string joined;
  for (const auto& a : args) joined += " " + a.substr(0, 80);
  SCOPED_TRACE("mend" + joined);
  RunResult r = run_mend(args);  // a hang is caught by the suite's timeout, not by a clock here
  EXPECT_EQ(r.exit_code, 2) << r.out.substr(0, 2000) << r.err.substr(0, 2000);
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err.substr(0, 2000);
  const bool json = std::find(args.begin(), args.end(), "--json") != args.end();
  const std::string& text = json ? r.out : r.err;
  if (json) {
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("ok"), false);
    EXPECT_EQ(j.at("exit_code"), 2);
    // validate reports per cell; the other commands name the input the refusal concerns
    const auto& named = j.contains("cells") ? j["cells"].at(0).at("cell") : j.at("error").at("where");
    EXPECT_TRUE(contains(named.get<std::string>(), file)) << j.dump();
    ASSERT_TRUE(j.at("diagnostics").is_array());
    EXPECT_FALSE(j["diagnostics"].empty()) << "a refusal says where: " << j.dump();
  }
  EXPECT_TRUE(contains(text, file)) << "the message names the file:\n" << text.substr(0, 2000);
  EXPECT_TRUE(contains(text, message)) << "expected '" << message << "' in:\n" << text.substr(0, 2000);
  EXPECT_LT(text.size(), 20000u) << "a refusal stays short";
}

TEST(CliBadInput, EachGivesAClearMessageAndExitTwo) {
  TempDir tmp;
  for (const auto& bad : bad_inputs()) {
    auto path = tmp.file(bad.name, bad.content);
    for (const auto& args : commands(path.string(), tmp.path)) expect_clean_refusal(args, bad.name, bad.message);
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "x.json"));
}

TEST(CliBadInput, DirectoryMissingFileAndUnreadableFile) {
  TempDir tmp;
  const auto dir = tmp.path / "cells";
  std::filesystem::create_directories(dir);
  for (const auto& args : commands(dir.string(), tmp.path)) expect_clean_refusal(args, "cells", "directory");
  const auto missing = (tmp.path / "missing.yaml").string();
  for (const auto& args : commands(missing, tmp.path)) expect_clean_refusal(args, "missing.yaml", "no such file");
}

TEST(CliBadInput, BadAuthorsFilesGivenAsThree) {
  TempDir tmp;
  auto htn = tmp.file("htn.yaml", "id: root\ntype: sequential\nchildren:\n  - {id: a, type: atomic, agent: [r1]\n");
  auto model = tmp.file("model.yaml", "a: {agent_model: [r1], duration_model: {r1: {id: det, mean: 3}}}\n");
  auto problem = tmp.file("problem.yaml", "agents: [r1]\nhtn_model_id: htn.yaml\ntask_model_id: model.yaml\n");
  expect_clean_refusal({"validate", "--htn", htn.string(), "--task-model", model.string(), "--problem",
                        problem.string()},
                       "htn.yaml", "YAML");
  expect_clean_refusal({"show", "--htn", (tmp.path / "none.yaml").string(), "--task-model", model.string(),
                        "--problem", problem.string()},
                       "none.yaml", "no such file");
}

}  // namespace
