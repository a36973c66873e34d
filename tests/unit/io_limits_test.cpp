// What mend writes it reads back, at the edges: cells nested as deep as the readers take (per format), and
// CSV schedules whose text fields a spreadsheet would take for formulas.
#include <mend/io/cell_io.hpp>
#include <mend/io/schedule_io.hpp>

#include "schedule_fixtures.hpp"

#include <gtest/gtest.h>

using namespace mend;
using model::NodeKind;

namespace {

// An HTN of `levels` levels: sequential nodes nested one in the other, an atomic task at the bottom.
model::Cell chain_of_levels(int levels) {
  model::Cell cell;
  cell.name = "deep";
  const auto r1 = cell.add_agent({.name = "r1"});
  model::NodeId parent = cell.add_node("n0", NodeKind::sequential, {});
  for (int i = 1; i + 1 < levels; ++i) parent = cell.add_node("n" + std::to_string(i), NodeKind::sequential, parent);
  test::add_task(cell, "leaf", parent, {{r1, 1}});
  return cell;
}

// A native file nests two maps and lists per HTN level and one for the agents' durations: the reader's 480
// take 239 levels. What write_native refuses is what the reader would refuse.
TEST(IoLimits, NativeWriterRefusesWhatTheReaderWouldRefuse) {
  test::TempDir dir;
  for (auto syntax : {io::Syntax::yaml, io::Syntax::json}) {
    const std::string name = syntax == io::Syntax::yaml ? "deep.yaml" : "deep.json";
    auto deepest = io::write_native(chain_of_levels(239), syntax);
    ASSERT_TRUE(deepest) << deepest.error().str();
    auto back = io::load_cell(dir.file(name, *deepest));
    EXPECT_TRUE(back) << back.error().str();

    auto refused = io::write_native(chain_of_levels(240), syntax);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().kind, model::ErrorKind::unwritable);
    const std::string all = refused.error().str();
    EXPECT_NE(all.find("the HTN is 240 levels deep (down to 'leaf'): written, the file would nest 481 maps and lists, more than the "
                       "480 mend reads back"),
              std::string::npos)
        << all;
    EXPECT_NE(all.find("[at n0/n1/n2/"), std::string::npos) << "the deepest node's path: " << all;
    EXPECT_NE(all.find("flatten the HTN"), std::string::npos) << all;
  }
}

// The authors' HTN file nests one level less (no duration map): 240 levels are written and read back, 241 not.
TEST(IoLimits, AuthorsWriterRefusesWhatTheReaderWouldRefuse) {
  test::TempDir dir;
  auto written = io::write_authors(chain_of_levels(240), dir.path / "ok", "deep");
  ASSERT_TRUE(written) << written.error().str();
  auto back = io::load_cell(dir.path / "ok" / "deep_problem_description.yaml");
  EXPECT_TRUE(back) << back.error().str();

  auto refused = io::write_authors(chain_of_levels(241), dir.path / "refused", "deep");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().str().find("the HTN is 241 levels deep (down to 'leaf')"), std::string::npos) << refused.error().str();
  EXPECT_FALSE(std::filesystem::exists(dir.path / "refused" / "deep_htn.yaml")) << "nothing is written";
}

// OWASP's CSV injection: text fields starting with = + - @ TAB or CR are written with a leading ' inside
// quotes, so a spreadsheet shows them as text; mend's reader gives back the text written.
TEST(IoLimits, CsvTextFieldsCannotBecomeFormulas) {
  model::Cell cell;
  cell.name = "formulas";
  const auto agent = cell.add_agent({.name = "@arm"});
  const auto root = cell.add_node("=SUM(A1,A2)", NodeKind::sequential, {});
  std::vector<std::string> names{"+1", "-2", "=1+1", "'quoted", "''twice", "'=escaped", "plain"};
  for (const auto& n : names) test::add_task(cell, n, root, {{agent, 1}});
  const auto planned = test::plan_checked(cell);
  const std::string csv = io::write_schedule_csv(cell, planned.schedule);
  for (const std::string line : {"\"'+1\",\"'=SUM(A1,A2)/+1\",\"'@arm\",", "\"'-2\",",
                                 "\"'=1+1\",", "\"''quoted\",", "\"'''twice\",", "\"''=escaped\",", "\nplain,"})
    EXPECT_NE(csv.find(line), std::string::npos) << line << " in\n" << csv;
  for (std::size_t at = 0; (at = csv.find('\n', at)) != std::string::npos && at + 1 < csv.size(); ++at)
    EXPECT_EQ(std::string("=+-@\t\r").find(csv[at + 1]), std::string::npos) << "a row starts like a formula:\n" << csv;

  test::TempDir dir;
  auto back = io::read_schedule(dir.file("s.csv", csv), cell);
  ASSERT_TRUE(back) << back.error().str();
  ASSERT_EQ(back->schedule.assignments.size(), names.size());
  for (const auto& a : back->schedule.assignments) EXPECT_EQ(a.agent, agent);
  std::vector<std::string> read_names;
  for (const auto& a : back->schedule.assignments) read_names.push_back(cell.node(a.task).name);
  std::sort(read_names.begin(), read_names.end());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(read_names, names);
  EXPECT_EQ(io::write_schedule_csv(cell, back->schedule), csv) << "read back unchanged";
}

}  // namespace
