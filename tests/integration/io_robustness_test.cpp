// Broken, hostile and huge inputs through load_cell: each gives a clear Error (never a crash or an
// exception), of kind `unreadable`, naming the file and, where there is one, the position.
#include <mend/io/cell_io.hpp>

#include <mend/io/document.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include <sys/stat.h>

#include "test_support.hpp"

using namespace mend;
using mend::test::TempDir;

namespace {

const std::string good_cell = R"(mend: 1
name: tiny
agents:
  - {id: r1, kind: robot}
htn:
  id: root
  type: sequential
  children:
    - {id: a, type: atomic, agents: {r1: 2}}
    - {id: b, type: atomic, agents: {r1: 3}}
)";

// Loads and expects a failure whose text contains every piece.
void expect_unreadable(const std::filesystem::path& path, std::initializer_list<std::string> pieces) {
  std::expected<io::LoadedCell, model::Error> loaded;
  ASSERT_NO_THROW(loaded = io::load_cell(path));
  ASSERT_FALSE(loaded) << path;
  EXPECT_EQ(loaded.error().kind, model::ErrorKind::unreadable);
  const std::string text = loaded.error().str();
  for (const auto& p : pieces) EXPECT_NE(text.find(p), std::string::npos) << "'" << p << "' not in:\n" << text;
  EXPECT_FALSE(loaded.error().details.items.empty());
}

// An HTN nested `levels` deep: sequential nodes down to one atomic task, in block style (the size grows
// with the square of the depth, so only for moderate depths) or flow style.
std::string deep_flow_yaml(int levels) {
  std::string s = "mend: 1\nagents: [{id: r1, kind: robot}]\nhtn: ";
  for (int i = 0; i < levels; ++i) s += "{id: n" + std::to_string(i) + ", type: sequential, children: [";
  s += "{id: leaf, type: atomic, agents: {r1: 1}}";
  for (int i = 0; i < levels; ++i) s += "]}";
  return s + "\n";
}

std::string deep_yaml(int levels) {
  std::string s = "mend: 1\nagents: [{id: r1, kind: robot}]\nhtn:\n";
  std::string indent = "  ";
  for (int i = 0; i < levels; ++i) {
    s += indent + "id: n" + std::to_string(i) + "\n" + indent + "type: sequential\n" + indent + "children:\n";
    indent += "  ";
    s += indent + "-\n";
    indent += "  ";
  }
  s += indent + "id: leaf\n" + indent + "type: atomic\n" + indent + "agents: {r1: 1}\n";
  return s;
}

std::string deep_json(int levels) {
  std::string s = R"({"mend": 1, "agents": [{"id": "r1", "kind": "robot"}], "htn": )";
  for (int i = 0; i < levels; ++i)
    s += R"({"id": "n)" + std::to_string(i) + R"(", "type": "sequential", "children": [)";
  s += R"({"id": "leaf", "type": "atomic", "agents": {"r1": 1}})";
  for (int i = 0; i < levels; ++i) s += "]}";
  return s + "}";
}

}  // namespace

TEST(IoRobustness, TruncatedYamlAtEveryTenthByte) {
  TempDir dir;
  for (std::size_t cut = 10; cut < good_cell.size(); cut += 10) {
    auto path = dir.file("cut.yaml", good_cell.substr(0, cut));
    std::expected<io::LoadedCell, model::Error> loaded;
    ASSERT_NO_THROW(loaded = io::load_cell(path)) << cut;
    EXPECT_FALSE(loaded) << "a cell cut at byte " << cut << " loaded";
    if (!loaded) {
      EXPECT_NE(loaded.error().str().find("cut.yaml"), std::string::npos);
      EXPECT_FALSE(loaded.error().details.items.empty());
    }
  }
  expect_unreadable(dir.file("flow.yaml", "mend: 1\nagents: [{id: r1, kind: robot}\nhtn: {id: a"),
                    {"flow.yaml:", "error: YAML", "syntax"});
  expect_unreadable(dir.file("cut.json", R"({"mend": 1, "agents": [{"id": "r1")"), {"cut.json:1:", "JSON syntax error"});
}

TEST(IoRobustness, WrongTypes) {
  TempDir dir;
  expect_unreadable(dir.file("scalar.yaml", "just a sentence\n"), {"not a cell file"});
  expect_unreadable(dir.file("list.json", "[1, 2, 3]"), {"not a cell file"});
  expect_unreadable(dir.file("agents.yaml", "mend: 1\nagents: {r1: robot}\nhtn: {id: a, type: atomic, agents: {r1: 1}}\n"),
                    {"agents.yaml:2:9:", "'agents' must be a list of agents, not a map"});
  expect_unreadable(dir.file("htn.yaml", "mend: 1\nagents: []\nhtn: [a, b]\n"),
                    {"htn.yaml:3:6:", "an HTN node (the HTN root) must be a map with id and type, not a list"});
  expect_unreadable(dir.file("dur.json", R"({"mend": 1, "agents": [{"id": "r1", "kind": "robot"}],
     "htn": {"id": "a", "type": "atomic", "agents": {"r1": [1, 2]}}})"),
                    {"dur.json:2:60:", "must be a number of seconds or a distribution map, not a list"});
  expect_unreadable(dir.file("id.yaml", "mend: 1\nagents: []\nhtn: {id: [x], type: parallel, children: []}\n"),
                    {"a node's id must be a single value (text), not a list"});
}

TEST(IoRobustness, TenMegabyteFiles) {
  TempDir dir;
  {  // A small cell with 10 MB of comments: read in full, loads.
    std::ofstream out(dir.path / "padded.yaml");
    out << good_cell;
    const std::string line = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 10'000; ++i) out << line;
  }
  EXPECT_GT(std::filesystem::file_size(dir.path / "padded.yaml"), 10'000'000u);
  auto padded = io::load_cell(dir.path / "padded.yaml");
  ASSERT_TRUE(padded) << padded.error().str();
  EXPECT_EQ(padded->cell.atomic_tasks().size(), 2u);
  {  // 10 MB of real content: 115 000 tasks in JSON.
    std::ofstream out(dir.path / "wide.json");
    out << R"({"mend": 1, "agents": [{"id": "r1", "kind": "robot"}], "htn": {"id": "root", "type": "parallel", "children": [)";
    for (int i = 0; i < 115'000; ++i)
      out << (i ? "," : "") << R"({"id": "task_)" << i << R"(_with_a_long_descriptive_name", "type": "atomic", "agents": {"r1": )" << (1 + i % 7) << "}}";
    out << "]}}";
  }
  EXPECT_GT(std::filesystem::file_size(dir.path / "wide.json"), 10'000'000u);
  auto wide = io::load_cell(dir.path / "wide.json");
  ASSERT_TRUE(wide) << wide.error().str();
  EXPECT_EQ(wide->cell.atomic_tasks().size(), 115'000u);
  // Over the size limit: refused before reading (a sparse file, so the test stays cheap).
  {
    std::ofstream out(dir.path / "huge.yaml");
    out << good_cell;
  }
  std::filesystem::resize_file(dir.path / "huge.yaml", 65u << 20);
  expect_unreadable(dir.path / "huge.yaml", {"huge.yaml", "more than the limit of", "split it"});
}

TEST(IoRobustness, DeepNesting) {
  TempDir dir;
  // Past 480 nested maps/lists, YAML (any style) and JSON are refused alike, while parsing.
  expect_unreadable(dir.file("deep.yaml", deep_flow_yaml(10'000)), {"deep.yaml:3:", "nested more than 480 levels"});
  expect_unreadable(dir.file("deep.json", deep_json(10'000)), {"deep.json:1:", "nested more than 480 levels"});
  expect_unreadable(dir.file("brackets.yaml", "mend: 1\nhtn: " + std::string(10'000, '[') + std::string(10'000, ']') + "\n"),
                    {"brackets.yaml:2:", "nested more than 480 levels"});
  expect_unreadable(dir.file("block.yaml", deep_yaml(400)), {"block.yaml:", "nested more than 480 levels"});
  expect_unreadable(dir.file("mid.json", deep_json(400)), {"mid.json:1:", "nested more than 480 levels"});
  // Deep but reasonable HTNs load, and the cell's own walks cope with them.
  auto check = [&](const char* name, const std::string& text, std::size_t levels) {
    auto loaded = io::load_cell(dir.file(name, text));
    ASSERT_TRUE(loaded) << name << ": " << loaded.error().str();
    EXPECT_EQ(loaded->cell.nodes.size(), levels + 1);
    EXPECT_EQ(loaded->cell.atomic_tasks().size(), 1u);
    const std::string path = loaded->cell.path(*loaded->cell.find_node("leaf"));
    EXPECT_TRUE(path.starts_with("n0/n1/n2/")) << path.substr(0, 40);
    EXPECT_TRUE(path.ends_with("n" + std::to_string(levels - 1) + "/leaf")) << name;
  };
  check("ok.yaml", deep_yaml(100), 100);
  check("ok_flow.yaml", deep_flow_yaml(150), 150);
  check("ok.json", deep_json(230), 230);
}

// The readers' depth limit is the writers' too: the deepest JSON cell mend reads, written as native YAML (block
// style) and as JSON, reads back (yaml-cpp cannot read past 500 levels, so JSON may not go further either).
TEST(IoRobustness, DeepestReadableCellRoundTrips) {
  TempDir dir;
  int deepest = 0;
  for (int levels = 200; levels < 300; ++levels)
    if (io::load_cell(dir.file("probe.json", deep_json(levels)))) deepest = levels;
  ASSERT_GT(deepest, 200);
  auto original = io::load_cell(dir.file("deepest.json", deep_json(deepest)));
  ASSERT_TRUE(original) << original.error().str();
  for (auto syntax : {io::Syntax::yaml, io::Syntax::json}) {
    auto back = io::load_cell(dir.file(syntax == io::Syntax::yaml ? "back.yaml" : "back.json",
                                       io::write_native(original->cell, syntax).value()));
    ASSERT_TRUE(back) << deepest << " levels: " << back.error().str();
    EXPECT_EQ(back->cell.nodes.size(), original->cell.nodes.size());
  }
  expect_unreadable(dir.file("deeper.json", deep_json(deepest + 1)), {"nested more than 480 levels"});
}

TEST(IoRobustness, AliasBombIsBounded) {
  TempDir dir;
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i)
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" +
            [&] {
              std::string s;
              for (int k = 0; k < 10; ++k) s += (k ? ", *a" : "*a") + std::to_string(i - 1);
              return s;
            }() +
            "]\n";
  bomb += "mend: 1\n";
  expect_unreadable(dir.file("bomb.yaml", bomb), {"bomb.yaml:", "more than 4000000 values", "expanding aliases"});
}

TEST(IoRobustness, NonUtf8EmptyDirectoryMissing) {
  TempDir dir;
  expect_unreadable(dir.file("latin1.yaml", "mend: 1\nname: caf\xe9\n"), {"latin1.yaml:2:10:", "not UTF-8", "0xe9"});
  expect_unreadable(dir.file("utf16.json", std::string("\xff\xfe{\0\"\0", 6)), {"utf16.json:1:1:", "not UTF-8"});
  // yaml-cpp ends the text at a NUL and then blames another place: one message, at the NUL itself.
  expect_unreadable(dir.file("nul.yaml", std::string("mend: 1\nname: x\0y\n", 18)), {"nul.yaml:2:8:", "NUL byte"});
  expect_unreadable(dir.file("nul.json", std::string("{\"mend\": 1,\0}", 13)), {"nul.json:1:12:", "NUL byte"});
  expect_unreadable(dir.file("empty.yaml", ""), {"empty.yaml", "the input is empty"});
  expect_unreadable(dir.file("blank.yaml", "  \n\n\t\n"), {"blank.yaml", "the input is empty"});
  expect_unreadable(dir.file("null.yaml", "~\n"), {"null.yaml", "not a cell file"});
  std::filesystem::create_directory(dir.path / "cell.yaml");
  expect_unreadable(dir.path / "cell.yaml", {"is a directory, not a file"});
  expect_unreadable(dir.path / "absent.yaml", {"absent.yaml", "no such file"});
  // A problem description whose HTN is missing names the missing file.
  auto pd = dir.file("pd.yaml", "agents: [r1]\nhtn_model_id: gone.yaml\ntask_model_id: also_gone.yaml\n");
  expect_unreadable(pd, {"HTN: cannot read", "gone.yaml", "task model: cannot read", "also_gone.yaml"});
  // A UTF-8 byte-order mark is not a problem.
  auto bom = io::load_cell(dir.file("bom.yaml", "\xEF\xBB\xBF" + good_cell));
  EXPECT_TRUE(bom) << bom.error().str();
}

TEST(IoRobustness, RandomBytesNeverCrash) {
  TempDir dir;
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 200; ++round) {
    std::string text = good_cell;
    // Flip a few bytes of a valid cell, or write pure noise.
    if (round % 4 == 0) {
      text.assign(static_cast<std::size_t>(1 + round), '\0');
      for (auto& c : text) c = static_cast<char>(byte(rng));
    } else {
      for (int k = 0; k < 1 + round % 5; ++k)
        text[static_cast<std::size_t>(rng() % text.size())] = static_cast<char>(32 + byte(rng) % 95);
    }
    for (const char* name : {"r.yaml", "r.json"}) {
      auto path = dir.file(name, text);
      std::expected<io::LoadedCell, model::Error> loaded;
      ASSERT_NO_THROW(loaded = io::load_cell(path)) << round;
      if (!loaded) {
        EXPECT_FALSE(loaded.error().details.items.empty()) << round << ": " << loaded.error().message;
      }
      ASSERT_NO_THROW((void)io::check_cell(path)) << round;
    }
  }
}

// Every reader stops at its limit while reading, whatever the file is, and names it.
TEST(IoRobustness, DevicesPipesAndFifosAreReadUpToTheLimitOnly) {
  TempDir dir;
  expect_unreadable("/dev/zero", {"'/dev/zero' holds more than the limit of 67108864 bytes", "too-large"});
  expect_unreadable("/dev/urandom", {"'/dev/urandom' holds more than the limit of"});
  // A FIFO fed more than the limit by a writer that would go on for ever.
  const auto fifo = dir.path / "cell.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::FILE* out = std::fopen(fifo.c_str(), "w");
    if (!out) return;
    const std::string block(1 << 16, '#');
    while (std::fwrite(block.data(), 1, block.size(), out) == block.size()) {
    }
    std::fclose(out);
  });
  std::signal(SIGPIPE, SIG_IGN);  // the writer's end closes when the reader gives up
  expect_unreadable(fifo, {fifo.string(), "holds more than the limit of"});
  writer.join();
  // The other readers: state, schedule, contingency, overlay and the authors' task model.
  auto cell = io::load_cell(dir.file("good.yaml", good_cell));
  ASSERT_TRUE(cell);
  auto state = io::read_state("/dev/zero", cell->cell);
  ASSERT_FALSE(state);
  EXPECT_NE(state.error().str().find("'/dev/zero' holds more than the limit"), std::string::npos) << state.error().str();
  auto schedule = io::read_schedule("/dev/zero", cell->cell);
  ASSERT_FALSE(schedule);
  EXPECT_NE(schedule.error().str().find("'/dev/zero' holds more than the limit"), std::string::npos);
  auto pd = dir.file("pd.yaml", "agents: [r1]\nhtn_model_id: htn.yaml\ntask_model_id: /dev/zero\n");
  dir.file("htn.yaml", "id: a\n");
  expect_unreadable(pd, {"'/dev/zero' holds more than the limit"});
}

TEST(IoRobustness, DuplicateKeysAtEveryLevelInEveryStyle) {
  TempDir dir;
  const std::string tail = "htn: {id: a, type: atomic, agents: {r1: 2}}\n";
  expect_unreadable(dir.file("flow.yaml", "mend: 1\nagents: [{id: r1, kind: robot}]\n"
                                          "htn: {id: a, type: atomic, agents: {r1: 4, r1: 9}}\n"),
                    {"flow.yaml:3:44: error: the key 'r1' appears twice in one map (first at ", "flow.yaml:3:37)",
                     "duplicate-key"});
  expect_unreadable(dir.file("block.yaml", "mend: 1\nagents:\n  - id: r1\n    kind: robot\n    id: r2\n" + tail),
                    {"block.yaml:5:5:", "the key 'id' appears twice", "block.yaml:3:5)"});
  expect_unreadable(dir.file("top.yaml", "mend: 1\nagents: []\nmend: 1\n" + tail),
                    {"top.yaml:3:1:", "the key 'mend' appears twice"});
  expect_unreadable(dir.file("cell.json", R"({"mend": 1, "agents": [{"id": "r1", "kind": "robot"}],
 "htn": {"id": "a", "type": "atomic", "agents": {"r1": 4, "r1": 9}}})"),
                    {"cell.json:2:59:", "the key 'r1' appears twice in one map (first at ", "cell.json:2:50)"});
  // A large map is checked as well as a small one.
  std::string wide = "mend: 1\nagents: [{id: r1, kind: robot}]\nextra:\n";
  for (int i = 0; i < 500; ++i) wide += "  k" + std::to_string(i) + ": 1\n";
  wide += "  k17: 2\n" + tail;
  expect_unreadable(dir.file("wide.yaml", wide), {"wide.yaml:504:3:", "'k17' appears twice", "wide.yaml:21:3)"});
}

TEST(IoRobustness, ValueLimitCountsWhileParsingAndNamesAliasesOnlyWhenThereAreSome) {
  TempDir dir;
  std::string list = "mend: 1\nagents:\n";
  for (int i = 0; i < 1'000; ++i) list += "- 1\n";
  // With a small limit the message says what was counted, without blaming aliases that are not there.
  auto doc = io::parse_document(list, io::Syntax::yaml, "list.yaml", {.max_values = 500});
  ASSERT_FALSE(doc);
  const std::string text = doc.error().str();
  EXPECT_NE(text.find("list.yaml:"), std::string::npos) << text;
  EXPECT_NE(text.find("more than 500 values"), std::string::npos) << text;
  EXPECT_EQ(text.find("alias"), std::string::npos) << text;
}

TEST(IoRobustness, IdsFollowOneRule) {
  TempDir dir;
  auto problems = [&](const std::string& name, const std::string& text) {
    auto checked = io::check_cell(dir.file(name, text));
    EXPECT_TRUE(checked) << name;
    return checked ? checked->diagnostics.str() : std::string();
  };
  const std::string head = "mend: 1\nagents: [{id: r1, kind: robot}]\n";
  EXPECT_NE(problems("nl.yaml", head + "htn: {id: \"a\\nb\", type: atomic, agents: {r1: 2}}\n")
                .find("nl.yaml:3:6: error: node id 'a\\x0ab' holds the control character U+000A at byte 1"),
            std::string::npos);
  EXPECT_NE(problems("nul.json", R"({"mend": 1, "agents": [{"id": "r\u0000", "kind": "robot"}],
 "htn": {"id": "a", "type": "atomic", "agents": {"r\u0000": 2}}})")
                .find("agent id 'r\\x00' holds the control character U+0000"),
            std::string::npos);
  EXPECT_NE(problems("empty.yaml", head + "htn: {id: root, type: parallel, children: [{id: '', type: atomic, "
                                          "agents: {r1: 2}}]}\n")
                .find("empty.yaml:3:44: error: node id '' is empty"),
            std::string::npos);
  const std::string long_id(300, 'x');
  EXPECT_NE(problems("long.yaml", head + "htn: {id: " + long_id + ", type: atomic, agents: {r1: 2}}\n")
                .find("is 300 bytes long, more than the limit of 256"),
            std::string::npos);
  EXPECT_EQ(problems("fine.yaml", head + "htn: {id: 'a,b \"c\" ü', type: atomic, agents: {r1: 2}}\n"), "");
}

TEST(IoRobustness, KeysThatAreNotTextAndAliasCycles) {
  TempDir dir;
  expect_unreadable(dir.file("complex.yaml", "mend: 1\n? [a, b]\n: 1\n"),
                    {"complex.yaml:2:3:", "a map key must be a single value, not a list", "complex-key"});
  expect_unreadable(dir.file("cycle.yaml", "mend: 1\nloop: &x [1, *x]\n"),
                    {"cycle.yaml:2:14:", "this alias refers to a value that contains it", "alias-cycle"});
  // A truncated flow map reads as a syntax error, not as a strange key.
  expect_unreadable(dir.file("cut.yaml", "mend: 1\nhtn: {id: a, agents: {r1: "), {"cut.yaml:", "YAML"});
}
