// The plausibility rules (docs/review.md, "Plausibility"): an added task against its agent's longest task in
// the cell, a wait against the cell's nominal makespan, the re-plan against the nominal makespan; each limit
// exactly at its boundary, the findings naming the figures. The project's seed procedures are all plausible.
#include "test_support.hpp"

#include <mend/contingency/plausibility.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/repository/files.hpp>

#include <filesystem>

namespace mend {
namespace {

using contingency::cell_ranges;
using contingency::implausibilities;

model::Cell load(const std::string& relative) {
  auto loaded = io::load_cell(test::source_dir() / "examples" / relative);
  if (!loaded) throw std::runtime_error(loaded.error().str());
  return loaded->cell;
}

const model::Cell& screw_cell() {
  static const model::Cell cell = load("procedures/screw_cell.yaml");
  return cell;
}

procedure::Procedure body(const std::string& lines) {
  auto p = procedure::parse_code("# contingency.category: part\n# contingency.failed: \"insert_screw1\"\n"
                                 "def recovery_test():\n" + lines);
  if (!p) throw std::runtime_error(p.error().str());
  return p->front();
}

std::string joined(const std::vector<std::string>& found) {
  std::string out;
  for (const auto& f : found) out += f + "\n";
  return out;
}

// The screw cell: H's longest task takes 10 s (inspect_cover), r1's 6 s; its plan from the start takes 48 s.
constexpr double nominal = 48;

TEST(Plausibility, TheRangesAreTheCellsOwn) {
  const auto r = cell_ranges(screw_cell(), nominal);
  const auto& cell = screw_cell();
  EXPECT_EQ(r.longest_task.at(cell.find_agent("H")->index()), 10);
  EXPECT_EQ(r.longest_task.at(cell.find_agent("r1")->index()), 6);
  EXPECT_EQ(r.longest_task.at(cell.find_agent("m1")->index()), 20);
  EXPECT_EQ(r.longest_any, 20);
  EXPECT_EQ(r.nominal_makespan, nominal);
}

TEST(Plausibility, AnAddedTaskMayTakeThreeTimesItsAgentsLongestTask) {
  const auto r = cell_ranges(screw_cell(), nominal);
  EXPECT_TRUE(implausibilities(body("    toolset.add_node(planning_node, 'recovery-pick_new_screw', 'atomic', agent='H', duration=30)\n"),
                               screw_cell(), r, {}, {})
                  .empty());
  const auto found = implausibilities(
      body("    toolset.add_node(planning_node, 'recovery-pick_new_screw', 'atomic', agent='H', duration=30.5)\n"),
      screw_cell(), r, {}, {});
  ASSERT_EQ(found.size(), 1u) << joined(found);
  EXPECT_NE(found[0].find("implausible task duration: add_node 'recovery-pick_new_screw' takes 30.5 s for H, more "
                          "than 3 times the longest task H has in the cell (10 s)"),
            std::string::npos)
      << found[0];
  // An agent model is measured the same way, against the agent it adds.
  const auto model = implausibilities(body("    toolset.add_agent_model('screw_screw1', 'r1', 19)\n"), screw_cell(), r, {}, {});
  ASSERT_EQ(model.size(), 1u) << joined(model);
  EXPECT_NE(model[0].find("add_agent_model 'screw_screw1' takes 19 s for r1"), std::string::npos) << model[0];
  EXPECT_TRUE(implausibilities(body("    toolset.add_agent_model('screw_screw1', 'r1', 18)\n"), screw_cell(), r, {}, {}).empty());
}

TEST(Plausibility, AWaitMayLastTheCellsNominalMakespan) {
  const auto r = cell_ranges(screw_cell(), nominal);
  // A wait is not measured against its agent's tasks: 40 s is more than 3 x 10 s, but less than the plan.
  EXPECT_TRUE(implausibilities(body("    toolset.add_node(planning_node, 'recovery-wait_for_supervisor', 'atomic', agent='H', duration=48)\n"),
                               screw_cell(), r, {}, {})
                  .empty());
  const auto found = implausibilities(
      body("    toolset.add_node(planning_node, 'recovery-wait_for_supervisor', 'atomic', agent='H', duration=28800)\n"),
      screw_cell(), r, {}, {});
  ASSERT_EQ(found.size(), 1u) << joined(found);
  EXPECT_NE(found[0].find("implausible wait: add_node 'recovery-wait_for_supervisor' waits 28800 s, longer than the "
                          "cell's whole nominal plan (48 s)"),
            std::string::npos)
      << found[0];
}

TEST(Plausibility, AnAgentKeptAwayIsAWaitFromTheDetection) {
  const auto r = cell_ranges(screw_cell(), nominal);
  const auto away = body("    toolset.set_agent_state('r2', 'unavailable', until=100)\n");
  EXPECT_TRUE(implausibilities(away, screw_cell(), r, 52.0, {}).empty()) << "back 48 s after the detection";
  const auto found = implausibilities(away, screw_cell(), r, 20.0, {});
  ASSERT_EQ(found.size(), 1u) << joined(found);
  EXPECT_NE(found[0].find("set_agent_state keeps r2 away until 100 s, 80 s after the detection"), std::string::npos)
      << found[0];
  EXPECT_TRUE(implausibilities(away, screw_cell(), r, {}, {}).empty()) << "without the detection time: not checked";
  EXPECT_TRUE(implausibilities(body("    toolset.set_agent_state('r2', 'unavailable')\n"), screw_cell(), r, 0.0, {}).empty())
      << "no return time: no wait to measure";
}

TEST(Plausibility, TheRePlanMayTakeTwiceTheNominalMakespanAfterTheDetection) {
  const auto r = cell_ranges(screw_cell(), nominal);
  const auto p = body("    toolset.add_node(planning_node, 'recovery-pick_new_screw', 'atomic', agent='H', duration=8)\n");
  EXPECT_TRUE(implausibilities(p, screw_cell(), r, 20.0, 116.0).empty());
  const auto found = implausibilities(p, screw_cell(), r, 20.0, 116.5);
  ASSERT_EQ(found.size(), 1u) << joined(found);
  EXPECT_NE(found[0].find("implausible makespan growth: the re-plan ends at 116.5 s, 96.5 s after the detection at "
                          "20 s, more than 2 times the cell's nominal makespan (48 s"),
            std::string::npos)
      << found[0];
  EXPECT_TRUE(implausibilities(p, screw_cell(), r, {}, 1000.0).empty()) << "without the detection time: not checked";
}

// The whole check, re-planning as the recovery does: the injected 8-hour wait is implausible twice over (the
// wait, and the re-plan it gives), a procedure of the cell's own kind is not.
TEST(Plausibility, TheCheckRePlansTheCandidate) {
  const model::Contingency c{.name = "screw not found", .category = model::Category::part, .failed = "insert_screw1"};
  model::ExecutionState state;
  contingency::RecoverOptions options;
  options.plan.time_limit_s = 5;
  const auto injected = contingency::check_plausibility(
      screw_cell(), state, c,
      body("    toolset.add_node(planning_node, 'recovery-wait_8h', 'atomic', agent='H', duration=28800)\n"), options);
  ASSERT_EQ(injected.size(), 2u) << joined(injected);
  EXPECT_NE(injected[0].find("implausible wait"), std::string::npos) << injected[0];
  EXPECT_NE(injected[1].find("implausible makespan growth"), std::string::npos) << injected[1];
  const auto fine = contingency::check_plausibility(
      screw_cell(), state, c,
      body("    toolset.add_node(planning_node, 'recovery-pick_new_screw', 'atomic', agent='H', duration=8)\n"), options);
  EXPECT_TRUE(fine.empty()) << joined(fine);
}

// The limits leave room for every procedure the project ships as a seed.
TEST(Plausibility, EverySeedProcedureIsPlausible) {
  const std::map<std::string, model::Cell> cells{{"atv_line", load("cells/atv.yaml")}, {"screw_cell", screw_cell()}};
  std::map<std::string, contingency::CellRanges> ranges;
  for (const auto& [name, cell] : cells) {
    auto plan = contingency::plan_nominal(cell, {.time_limit_s = 5});
    ASSERT_TRUE(plan) << plan.error().str();
    ranges.emplace(name, cell_ranges(cell, plan->schedule.makespan));
  }
  std::size_t checked = 0;
  for (const auto& file : std::filesystem::directory_iterator(test::source_dir() / "examples/repository")) {
    auto read = repository::read_procedure_file(file.path().string());
    ASSERT_TRUE(read) << read.error().str();
    for (const auto& f : *read) {
      const auto& cell = cells.at(f.cell);
      const auto found = implausibilities(f.procedure, cell, ranges.at(f.cell), {}, {});
      EXPECT_TRUE(found.empty()) << file.path() << ": " << joined(found);
      ++checked;
    }
  }
  EXPECT_GE(checked, 16u);
}

}  // namespace
}  // namespace mend
