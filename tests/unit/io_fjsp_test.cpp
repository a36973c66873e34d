// The flexible job-shop (FJSP) text format: small files written here (both machine numberings, every kind of
// malformed file with its place), and Brandimarte's mk01-mk15 from ../shared/fjsp when present.
#include <mend/io/cell_io.hpp>

#include <nlohmann/json.hpp>

#include <fstream>

#include "test_support.hpp"

using namespace mend;
using mend::test::TempDir;

namespace {

// Two jobs on three machines, numbered from 1 (the classic files).
const char* const two_jobs = "2 3 1.5\n"
                             "2 1 1 5 2 2 4 3 6\n"
                             "1 2 3 7 1 2\n";

std::expected<io::LoadedCell, model::Error> load_text(const TempDir& tmp, const std::string& text,
                                                      io::InputFormat format = io::InputFormat::detect) {
  return io::load_cell(tmp.file("shop.txt", text), {.format = format});
}

// The first problem reported for `text`: its place "line:column", and the message with its fix.
struct Problem {
  std::string place;
  std::string text;
};
Problem problem_of(const std::string& text) {
  TempDir tmp;
  auto loaded = load_text(tmp, text);
  if (loaded) return {"loaded", ""};
  EXPECT_EQ(loaded.error().kind, model::ErrorKind::unreadable);
  if (loaded.error().details.items.empty()) return {"no details", loaded.error().str()};
  const model::Diagnostic& d = loaded.error().details.items.front();
  EXPECT_FALSE(d.hint.empty()) << d.str();
  EXPECT_EQ(std::string(d.mark.file), (tmp.path / "shop.txt").string());
  return {std::to_string(d.mark.line) + ":" + std::to_string(d.mark.column), d.message + " | " + d.hint};
}

const model::Capability* capability(const model::Cell& cell, const std::string& task, const std::string& agent) {
  return cell.capability(*cell.find_node(task), *cell.find_agent(agent));
}

}  // namespace

TEST(IoFjsp, JobsAreSequentialNodesAndMachinesAreAgentsWithTheirTimes) {
  TempDir tmp;
  auto loaded = load_text(tmp, two_jobs);
  ASSERT_TRUE(loaded) << loaded.error().str();
  const model::Cell& cell = loaded->cell;
  EXPECT_EQ(cell.name, "shop");
  ASSERT_EQ(cell.agents.size(), 3u);
  EXPECT_EQ(cell.agents[0].name, "m1");
  EXPECT_EQ(cell.agents[2].name, "m3");
  EXPECT_EQ(cell.node(cell.root).kind, model::NodeKind::parallel);
  ASSERT_EQ(cell.node(cell.root).children.size(), 2u);
  const model::Node& j1 = cell.node(cell.node(cell.root).children[0]);
  EXPECT_EQ(j1.name, "j1");
  EXPECT_EQ(j1.kind, model::NodeKind::sequential);
  ASSERT_EQ(j1.children.size(), 2u);
  EXPECT_EQ(cell.node(j1.children[1]).name, "j1_op2");
  EXPECT_EQ(cell.atomic_tasks().size(), 3u);
  EXPECT_EQ(capability(cell, "j1_op1", "m1")->duration, model::Duration::fixed(5));
  EXPECT_EQ(capability(cell, "j1_op2", "m2")->duration, model::Duration::fixed(4));
  EXPECT_EQ(capability(cell, "j1_op2", "m3")->duration, model::Duration::fixed(6));
  EXPECT_EQ(capability(cell, "j1_op2", "m1"), nullptr);
  EXPECT_EQ(capability(cell, "j2_op1", "m3")->duration, model::Duration::fixed(7));
  EXPECT_EQ(capability(cell, "j2_op1", "m1")->duration, model::Duration::fixed(2));
  // Every capability points back to its machine's number in the file.
  EXPECT_EQ(capability(cell, "j2_op1", "m1")->mark.str(), (tmp.path / "shop.txt").string() + ":3:9");
}

TEST(IoFjsp, MachinesNumberedFromZeroKeepTheirNumbers) {
  TempDir tmp;
  auto loaded = load_text(tmp, "1 2\n1 2 0 3 1 4\n");
  ASSERT_TRUE(loaded) << loaded.error().str();
  ASSERT_EQ(loaded->cell.agents.size(), 2u);
  EXPECT_EQ(loaded->cell.agents[0].name, "m0");
  EXPECT_EQ(capability(loaded->cell, "j1_op1", "m0")->duration, model::Duration::fixed(3));
  EXPECT_EQ(capability(loaded->cell, "j1_op1", "m1")->duration, model::Duration::fixed(4));
}

TEST(IoFjsp, WindowsLineEndsTabsAndBlankLinesRead) {
  TempDir tmp;
  auto loaded = load_text(tmp, "\n2\t3\r\n\r\n2 1 1 5 2 2 4 3 6  \r\n1 2 3 7 1 2\r\n\n");
  ASSERT_TRUE(loaded) << loaded.error().str();
  EXPECT_EQ(loaded->cell.atomic_tasks().size(), 3u);
}

TEST(IoFjsp, MalformedFilesAreLocatedWithTheirFix) {
  struct Case {
    const char* what;
    std::string text;
    std::string place;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"a job line missing", "3 3\n1 1 1 5\n1 1 2 5\n", "4:1", "announces 3 jobs but the file ends after job 2"},
      {"no job at all", "2 3\n", "2:1", "ends after the header"},
      {"a line after the last job", "1 3\n1 1 1 5\n1 1 2 5\n", "3:1", "text after the last of the 1 jobs"},
      {"more operations than written", "1 3\n2 1 1 5\n", "2:8", "ends where the number of machines of job 1, operation 2"},
      {"a pair cut short", "1 3\n1 2 1 5 2\n", "2:10", "ends where the time of job 1, operation 1 on machine 2"},
      {"more machines than the shop has", "1 3\n1 4 1 5 2 5 3 5 1 5\n", "2:3", "the number of machines of job 1, operation 1 is 4, out of range"},
      {"machine out of range", "1 3\n1 1 4 5\n", "2:5", "a machine of job 1, operation 1 is 4, out of range"},
      {"both numberings", "1 3\n2 1 0 5 1 3 2\n", "2:11", "machine 3 cannot be: this file also names machine 0"},
      {"a machine twice", "1 3\n1 2 1 5 1 6\n", "2:9", "machine 1 is listed twice for job 1, operation 1 (first at"},
      {"not a number", "1 3\n1 1 1 x\n", "2:7", "is 'x', which is not a whole number"},
      {"a fraction", "1 3\n1 1 1 2.5\n", "2:7", "is '2.5', which is not a whole number"},
      {"a negative", "1 3\n1 1 -1 5\n", "2:5", "is -1, out of range"},
      {"a zero time", "1 3\n1 1 1 0\n", "2:7", "the time of job 1, operation 1 on machine 1 is 0, out of range"},
      {"a job without operations", "1 3\n0\n", "2:1", "the number of operations of job 1 is 0, out of range"},
      {"trailing numbers on a job", "1 3\n1 1 1 5 9\n", "2:9", "the line of job 1 goes on after its 1 operations: '9'"},
      {"trailing text on the header", "1 3 1 extra\n1 1 1 5\n", "1:7", "the header line goes on after its numbers"},
      {"a bad average", "1 3 many\n1 1 1 5\n", "1:5", "machines per operation) is 'many'"},
      {"a header of one number", "1\n1 1 1 5\n", "1:2", "the header line has one number"},
      {"no machines", "1 0\n1 1 1 5\n", "1:3", "the number of machines is 0, out of range"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const Problem p = problem_of(c.text);
    EXPECT_EQ(p.place, c.place) << p.text;
    EXPECT_NE(p.text.find(c.says), std::string::npos) << p.text;
  }
}

TEST(IoFjsp, EveryBrokenLineIsListedInOneReading) {
  TempDir tmp;
  auto loaded = load_text(tmp, "3 3\n1 1 1 x\n1 1 2 5\n1 1 9 5\n");
  ASSERT_FALSE(loaded);
  ASSERT_EQ(loaded.error().details.items.size(), 2u) << loaded.error().str();
  EXPECT_EQ(loaded.error().details.items[0].mark.line, 2);
  EXPECT_EQ(loaded.error().details.items[1].mark.line, 4);
}

TEST(IoFjsp, NamedFormatReadsWhatDetectionWouldNot) {
  TempDir tmp;
  // Detection leaves a file that does not start with a digit to the YAML readers...
  auto detected = load_text(tmp, "jobs machines\n");
  ASSERT_FALSE(detected);
  EXPECT_NE(detected.error().str().find("does not start with a number"), std::string::npos) << detected.error().str();
  // ...while the FJSP reading, asked for, says where the header goes wrong.
  auto named = load_text(tmp, "jobs machines\n", io::InputFormat::fjsp);
  ASSERT_FALSE(named);
  ASSERT_FALSE(named.error().details.items.empty());
  EXPECT_EQ(named.error().details.items[0].mark.line, 1);
  EXPECT_NE(named.error().details.items[0].message.find("the number of jobs is 'jobs'"), std::string::npos);
  auto empty = load_text(tmp, "\n\n", io::InputFormat::fjsp);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().str().find("the file is empty"), std::string::npos) << empty.error().str();
}

TEST(IoFjsp, BrandimarteInstancesReadWithTheirSizes) {
  const auto dir = test::brandimarte_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/fjsp/brandimarte is absent: the mk01-mk15 files are not here";
  std::ifstream in(dir / "instances.json");
  const auto instances = nlohmann::json::parse(in);
  ASSERT_EQ(instances.size(), 15u);
  for (const auto& instance : instances) {
    const std::string name = instance["name"];
    SCOPED_TRACE(name);
    auto loaded = io::load_cell(dir / (name + ".txt"));
    ASSERT_TRUE(loaded) << loaded.error().str();
    EXPECT_TRUE(loaded->diagnostics.items.empty()) << loaded->diagnostics.str();
    const model::Cell& cell = loaded->cell;
    EXPECT_EQ(cell.name, name);
    EXPECT_EQ(cell.node(cell.root).children.size(), instance["jobs"].get<std::size_t>());
    // The machine count is the file's own header: instances.json says 15 for mk06, whose file declares and
    // uses 10.
    std::ifstream file(dir / (name + ".txt"));
    std::size_t jobs = 0, machines = 0;
    file >> jobs >> machines;
    EXPECT_EQ(cell.agents.size(), machines);
    if (name != "mk06") EXPECT_EQ(machines, instance["machines"].get<std::size_t>());
    // These copies number their machines from 0.
    EXPECT_EQ(cell.agents.front().name, "m0");
    for (model::NodeId job : cell.node(cell.root).children) EXPECT_EQ(cell.node(job).kind, model::NodeKind::sequential);
  }
}
