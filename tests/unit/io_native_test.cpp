// The native cell format: reading (YAML and JSON), every problem listed with its place, writing, round trips,
// and the documented example against the published schema.
#include <mend/io/cell_io.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "io_compare.hpp"
#include "test_support.hpp"

using namespace mend;
using mend::test::TempDir;

namespace {

const char* const small_cell = R"(mend: 1
name: small
agents:
  - {id: r1, kind: robot, station: A}
  - {id: H1, kind: human, state: unavailable}
parts:
  - {id: bolt, state: defective, description: "M8 bolt"}
stations:
  - {id: A}
  - {id: Z, contingency: true}
htn:
  id: root
  type: sequential
  children:
    - id: a
      type: atomic
      agents: {r1: 3, H1: {dist: uniform, low: 4, high: 6}}
      parts: [bolt]
    - id: sub
      type: independent
      children:
        - id: b
          type: atomic
          agents: {H1: {dist: normal, mean: 5, stddev: 1.5}}
        - id: c
          type: atomic
          agents: {r1: {dist: lognormal, mean: 7.25, stddev: 2}}
precedences:
  - {before: b, after: c}
disassembly:
  inverse_verbs: {insert: remove, fasten: unfasten}
  agent: H1
  duration_factor: 1.5
  scope: subassembly
  access:
    - {part: bolt, covered_by: []}
  transfer_duration: 12
)";

std::string messages(const model::Diagnostics& d) { return d.str(); }

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

TEST(IoNative, ReadsEveryPartOfTheFormat) {
  TempDir dir;
  auto loaded = io::load_cell(dir.file("small.yaml", small_cell));
  ASSERT_TRUE(loaded) << loaded.error().str();
  const model::Cell& cell = loaded->cell;
  EXPECT_EQ(cell.name, "small");
  ASSERT_EQ(cell.agents.size(), 2u);
  EXPECT_EQ(cell.agents[0].station, "A");
  EXPECT_EQ(cell.agents[1].kind, model::AgentKind::human);
  EXPECT_EQ(cell.agents[1].state, model::AgentState::unavailable);
  ASSERT_EQ(cell.parts.size(), 1u);
  EXPECT_EQ(cell.parts[0].state, model::PartState::defective);
  EXPECT_EQ(cell.parts[0].description, "M8 bolt");
  ASSERT_EQ(cell.stations.size(), 2u);
  EXPECT_TRUE(cell.stations[1].contingency);
  EXPECT_EQ(cell.nodes.size(), 5u);
  auto a = cell.find_node("a");
  ASSERT_TRUE(a);
  ASSERT_EQ(cell.node(*a).capabilities.size(), 2u);
  EXPECT_EQ(*cell.node(*a).capabilities[0].duration, model::Duration::fixed(3));
  EXPECT_EQ(cell.node(*a).capabilities[1].duration->kind, model::Duration::Kind::uniform);
  EXPECT_EQ(cell.node(*a).capabilities[1].duration->mean(), 5);
  EXPECT_EQ(cell.node(*a).capabilities[1].mark.line, 17);  // where the agent is named
  EXPECT_EQ(cell.node(*a).parts.size(), 1u);
  auto c = cell.find_node("c");
  EXPECT_EQ(cell.node(*c).capabilities[0].duration->kind, model::Duration::Kind::lognormal);
  EXPECT_EQ(cell.node(*c).capabilities[0].duration->a, 7.25);
  ASSERT_EQ(cell.precedences.size(), 1u);
  EXPECT_EQ(cell.node(cell.precedences[0].before).name, "b");
  ASSERT_TRUE(cell.disassembly);
  EXPECT_EQ(cell.disassembly->inverse_verbs.size(), 2u);
  EXPECT_EQ(cell.disassembly->inverse_verbs[1].second, "unfasten");
  EXPECT_EQ(cell.disassembly->duration_factor, 1.5);
  EXPECT_EQ(cell.disassembly->transfer_duration, 12);
  EXPECT_EQ(cell.disassembly->access.size(), 1u);
  EXPECT_EQ(cell.node(*a).mark.line, 15);
  EXPECT_EQ(cell.node(*a).mark.column, 7);
  EXPECT_TRUE(loaded->diagnostics.items.empty()) << messages(loaded->diagnostics);
}

TEST(IoNative, YamlJsonYamlRoundTripIsLossless) {
  TempDir dir;
  auto original = io::load_cell(dir.file("small.yaml", small_cell));
  ASSERT_TRUE(original) << original.error().str();
  const std::string json = io::write_native(original->cell, io::Syntax::json).value();
  auto from_json = io::load_cell(dir.file("small.json", json));
  ASSERT_TRUE(from_json) << from_json.error().str() << "\n" << json;
  EXPECT_EQ(test::cell_difference(original->cell, from_json->cell), "");
  const std::string yaml = io::write_native(from_json->cell, io::Syntax::yaml).value();
  auto from_yaml = io::load_cell(dir.file("again.yaml", yaml));
  ASSERT_TRUE(from_yaml) << from_yaml.error().str() << "\n" << yaml;
  EXPECT_EQ(test::cell_difference(original->cell, from_yaml->cell), "");
  // Writing is deterministic: the same cell gives the same text.
  EXPECT_EQ(io::write_native(from_yaml->cell, io::Syntax::yaml).value(), yaml);
}

TEST(IoNative, AwkwardNamesAndNumbersSurviveTheRoundTrip) {
  model::Cell cell;
  cell.name = "true";  // would read back as a boolean if written bare
  auto r = cell.add_agent({.name = "007", .kind = model::AgentKind::robot});
  auto h = cell.add_agent({.name = "null", .kind = model::AgentKind::human});
  auto root = cell.add_node("a: b", model::NodeKind::parallel, {});
  auto t1 = cell.add_node("1e3", model::NodeKind::atomic, root);
  auto t2 = cell.add_node("- dash", model::NodeKind::atomic, root);
  cell.node(t1).capabilities.push_back({r, model::Duration::fixed(0.1 + 0.2), {}});
  cell.node(t2).capabilities.push_back({h, model::Duration{model::Duration::Kind::uniform, 1.0 / 3, 2.5}, {}});
  TempDir dir;
  for (auto syntax : {io::Syntax::yaml, io::Syntax::json}) {
    const std::string text = io::write_native(cell, syntax).value();
    auto back = io::load_cell(dir.file(syntax == io::Syntax::yaml ? "c.yaml" : "c.json", text));
    ASSERT_TRUE(back) << back.error().str() << "\n" << text;
    EXPECT_EQ(test::cell_difference(cell, back->cell), "") << text;
  }
}

TEST(IoNative, ListsEveryProblemWithLineColumnAndNodePath) {
  TempDir dir;
  auto path = dir.file("bad.yaml", R"(mend: 1
agents:
  - {id: r1, kind: robot}
  - {id: r1, kind: robot}
  - {id: q, kind: android}
htn:
  id: root
  type: sequential
  children:
    - id: a
      type: atomic
      agents: {r1: 0}
    - id: b
      type: atomic
      agents: {ghost: 4}
    - type: atomic
      agents: {r1: 2}
    - id: d
      type: sequential
    - id: a
      type: atomic
      agents: {r1: -3}
    - id: e
      type: jumbled
      agents: {r1: 2}
    - id: f
      type: atomic
      agents: {r1: 2}
      colour: blue
precedences:
  - {before: a, after: nowhere}
)");
  auto checked = io::check_cell(path);
  ASSERT_TRUE(checked) << checked.error().str();
  const std::string all = messages(checked->diagnostics);
  EXPECT_NE(all.find("bad.yaml:4:5: error: agent id 'r1' is declared twice"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:5:19: error: agent 'q' kind is 'android'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:12:16: error: task 'a': duration for agent 'r1' is 0"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:15:16: error: task 'b' names agent 'ghost'"), std::string::npos) << all;
  EXPECT_NE(all.find("[at root/b]"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:16:7: error: an HTN node (a child of root) has no 'id'"), std::string::npos) << all;
  EXPECT_NE(all.find("sequential node 'd' has no children [at root/d]"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:20:7: error: node id 'a' is used twice"), std::string::npos) << all;
  EXPECT_NE(all.find("duration for agent 'r1' is -3"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:24:13: error: the type of node 'e' is 'jumbled'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:29:7: warning: node 'f' has an unknown key 'colour'"), std::string::npos) << all;
  EXPECT_NE(all.find("a precedence names task 'nowhere'"), std::string::npos) << all;
  EXPECT_NE(all.find("fix: "), std::string::npos);
  // What the reader explained is not reported a second time by the generic checks.
  EXPECT_EQ(all.find("'e' has no capable agent"), std::string::npos) << all;
  EXPECT_EQ(all.find("'b' has no capable agent"), std::string::npos) << all;
  EXPECT_EQ(all.find("empty id"), std::string::npos) << all;

  auto loaded = io::load_cell(path);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().kind, model::ErrorKind::invalid);
  EXPECT_EQ(loaded.error().details.error_count(), checked->diagnostics.error_count());
  EXPECT_GE(loaded.error().details.error_count(), 10u);
  EXPECT_NE(loaded.error().message.find("bad.yaml"), std::string::npos);
}

TEST(IoNative, WrongTypesAreUnreadableAndNamed) {
  TempDir dir;
  auto loaded = io::load_cell(dir.file("types.yaml", R"(mend: 1
agents: r1
htn:
  id: root
  type: parallel
  children: {id: a}
)"));
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().kind, model::ErrorKind::unreadable);
  const std::string all = loaded.error().str();
  EXPECT_NE(all.find("types.yaml:2:9: error: 'agents' must be a list of agents, not a single value 'r1'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("the children of 'root' must be a list of nodes, not a map"), std::string::npos) << all;
}

TEST(IoNative, JsonProblemsHaveLineAndColumn) {
  TempDir dir;
  auto loaded = io::load_cell(dir.file("c.json", R"({"mend": 1, "agents": [{"id": "r1", "kind": "robot"}],
  "htn": {"id": "root", "type": "sequential", "children": [
    {"id": "a", "type": "atomic", "agents": {"r1": "soon"}}]}})"));
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().kind, model::ErrorKind::unreadable);
  const std::string all = messages(loaded.error().details);
  EXPECT_NE(all.find("c.json:3:52: error: the duration of 'r1' on 'a' must be a number, not a single value 'soon'"),
            std::string::npos)
      << all;
  // Valid JSON keeps the positions too: nodes at their '{', capabilities at the agent's key.
  auto ok = io::load_cell(dir.file("ok.json", "{\"mend\": 1, \"agents\": [{\"id\": \"r1\", \"kind\": \"robot\"}],\n"
                                              " \"htn\": {\"id\": \"a\", \"type\": \"atomic\",\n"
                                              "   \"agents\": {\"r1\": 2.5}}}"));
  ASSERT_TRUE(ok) << ok.error().str();
  const auto& root = ok->cell.node(ok->cell.root);
  EXPECT_EQ(root.mark.line, 2);
  EXPECT_EQ(root.mark.column, 9);
  EXPECT_EQ(root.capabilities[0].mark.line, 3);
  EXPECT_EQ(root.capabilities[0].mark.column, 15);
  EXPECT_EQ(ok->cell.agents[0].mark.line, 1);
  auto syntax = io::load_cell(dir.file("s.json", "{\"mend\": 1,\n  \"agents\": [,]}"));
  ASSERT_FALSE(syntax);
  EXPECT_EQ(syntax.error().kind, model::ErrorKind::unreadable);
  EXPECT_NE(syntax.error().str().find("s.json:2:14: error: JSON syntax error"), std::string::npos)
      << syntax.error().str();
}

TEST(IoNative, UnsupportedVersionAndMissingHtn) {
  TempDir dir;
  auto checked = io::check_cell(dir.file("v.yaml", "mend: 2\nagents: []\n"));
  ASSERT_TRUE(checked);
  const std::string all = messages(checked->diagnostics);
  EXPECT_NE(all.find("v.yaml:1:7: error: format version 'mend: 2' is not supported"), std::string::npos) << all;
  EXPECT_NE(all.find("the cell has no 'htn'"), std::string::npos) << all;
}

TEST(IoNative, DocumentedExampleLoadsAndAgreesWithTheSchema) {
  const std::string doc = read_text(test::source_dir() / "docs" / "cell-format.md");
  const auto heading = doc.find("### Example");
  ASSERT_NE(heading, std::string::npos);
  const auto start = doc.find("```yaml\n", heading);
  ASSERT_NE(start, std::string::npos);
  const auto end = doc.find("```", start + 8);
  const std::string example = doc.substr(start + 8, end - start - 8);
  TempDir dir;
  auto loaded = io::load_cell(dir.file("example.yaml", example));
  ASSERT_TRUE(loaded) << loaded.error().str();
  EXPECT_TRUE(loaded->diagnostics.items.empty()) << loaded->diagnostics.str();

  const auto schema = nlohmann::json::parse(read_text(test::source_dir() / "docs" / "cell.schema.json"));
  EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema");
  // The example, as JSON, has every required key and no key the schema does not know, at each level checked.
  const auto cell = nlohmann::json::parse(io::write_native(loaded->cell, io::Syntax::json).value());
  auto agrees = [](const nlohmann::json& object, const nlohmann::json& def, const std::string& where) {
    ASSERT_TRUE(def.contains("properties")) << where;
    for (const auto& key : def.value("required", nlohmann::json::array()))
      EXPECT_TRUE(object.contains(key)) << where << " lacks " << key;
    for (const auto& [key, value] : object.items()) EXPECT_TRUE(def.at("properties").contains(key)) << where << "." << key;
  };
  agrees(cell, schema, "cell");
  for (const auto& a : cell["agents"]) agrees(a, schema["$defs"]["agent"], "agent");
  for (const auto& p : cell["parts"]) agrees(p, schema["$defs"]["part"], "part");
  for (const auto& s : cell["stations"]) agrees(s, schema["$defs"]["station"], "station");
  agrees(cell["disassembly"], schema["$defs"]["disassembly"], "disassembly");
  std::vector<const nlohmann::json*> nodes{&cell["htn"]};
  while (!nodes.empty()) {
    const auto* n = nodes.back();
    nodes.pop_back();
    agrees(*n, schema["$defs"]["node"], "node");
    const auto& kinds = schema["$defs"]["node"]["properties"]["type"]["enum"];
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), (*n)["type"]), kinds.end()) << (*n)["type"];
    if (n->contains("children"))
      for (const auto& c : (*n)["children"]) nodes.push_back(&c);
  }
  // And the other direction: the schema's required keys are what the reader refuses to do without.
  auto without_agents = io::check_cell(dir.file("noagents.yaml", "mend: 1\nhtn: {id: x, type: atomic, agents: {}}\n"));
  ASSERT_TRUE(without_agents);
  EXPECT_TRUE(without_agents->diagnostics.has_errors());
}
