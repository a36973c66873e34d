// The front-end library: how a cell is named, the state at detection, and contingencies paired with
// procedures (what the command line, the executor and the server share).
#include <mend/usecase/cell_input.hpp>
#include <mend/usecase/recovery_input.hpp>

#include <gtest/gtest.h>

using namespace mend;

namespace {

io::ContingencyEntry entry(const std::string& name, const std::string& procedure = {}) {
  io::ContingencyEntry e;
  e.contingency.name = name;
  e.procedure = procedure;
  return e;
}

procedure::Procedure named(const std::string& name) {
  procedure::Procedure p;
  p.name = name;
  return p;
}

}  // namespace

TEST(UsecaseCells, EveryFormAndItsUsageErrors) {
  auto one = usecase::cells({.paths = {"a.yaml"}}, usecase::CellCount::one);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->front().label(), "a.yaml");
  auto three = usecase::cells({.htn = "h.yaml", .task_model = "t.yaml", .problem = "p.yaml"}, usecase::CellCount::one);
  ASSERT_TRUE(three);
  EXPECT_TRUE(three->front().path.empty());
  EXPECT_EQ(three->front().label(), "h.yaml");
  auto many = usecase::cells({.paths = {"a.yaml", "b.yaml"}}, usecase::CellCount::many);
  ASSERT_TRUE(many);
  EXPECT_EQ(many->size(), 2u);
  for (const usecase::CellInput& bad :
       {usecase::CellInput{}, usecase::CellInput{.htn = "h.yaml"},
        usecase::CellInput{.paths = {"a.yaml"}, .htn = "h.yaml", .task_model = "t.yaml", .problem = "p.yaml"},
        usecase::CellInput{.paths = {"a.yaml", "b.yaml"}}}) {
    auto refused = usecase::cells(bad, usecase::CellCount::one);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().kind, model::ErrorKind::unreadable);
  }
}

TEST(UsecaseCells, OneCompatibilitySwitch) {
  EXPECT_EQ(usecase::compat_name(io::Compat::strict), "strict");
  EXPECT_EQ(usecase::compat_name(io::Compat::authors), "authors");
  EXPECT_EQ(usecase::compat_names().size(), 2u);
  EXPECT_TRUE(usecase::validate_options(io::Compat::authors).allow_missing_durations);
  EXPECT_FALSE(usecase::validate_options(io::Compat::strict).allow_missing_durations);
}

TEST(UsecaseDetection, AStateFileOrATimeNotBoth) {
  EXPECT_TRUE(usecase::check(usecase::Detection{.state_file = "s.yaml"}));
  EXPECT_TRUE(usecase::check(usecase::Detection{.at = 3.0}));
  EXPECT_TRUE(usecase::check(usecase::Detection{.at = 3.0, .nominal_file = "n.json"}));
  EXPECT_FALSE(usecase::check(usecase::Detection{}));
  EXPECT_FALSE(usecase::check(usecase::Detection{.state_file = "s.yaml", .at = 3.0}));
  EXPECT_FALSE(usecase::check(usecase::Detection{.state_file = "s.yaml", .nominal_file = "n.json"}));
}

TEST(UsecaseDetection, TheStateOnMendsOwnNominalPlan) {
  model::Cell cell;
  const auto r1 = cell.add_agent({.name = "r1", .kind = model::AgentKind::robot});
  const auto root = cell.add_node("root", model::NodeKind::sequential, model::NodeId{});
  for (const char* name : {"a", "b", "c"}) {
    const auto t = cell.add_node(name, model::NodeKind::atomic, root);
    cell.node(t).capabilities.push_back({r1, model::Duration::fixed(4), {}});
  }
  auto detected = usecase::state_at_detection(cell, {.at = 6.0}, {.time_limit_s = 1});
  ASSERT_TRUE(detected) << detected.error().str();
  EXPECT_EQ(detected->nominal_makespan, 12);
  EXPECT_EQ(detected->state.now, 6);
  EXPECT_EQ(detected->state.status(*cell.find_node("a")), model::TaskStatus::done);
  EXPECT_EQ(detected->state.status(*cell.find_node("b")), model::TaskStatus::running);
  EXPECT_EQ(detected->state.status(*cell.find_node("c")), model::TaskStatus::pending);
}

TEST(UsecasePairing, ByNameElseByPosition) {
  const std::vector<procedure::Procedure> procedures{named("first"), named("second")};
  auto paired = usecase::pair_procedures({entry("x", "second"), entry("y")}, procedures, "p.py");
  ASSERT_TRUE(paired) << paired.error().str();
  ASSERT_EQ(paired->size(), 2u);
  EXPECT_EQ((*paired)[0].procedure.name, "second");
  EXPECT_EQ((*paired)[1].procedure.name, "second");  // position 1
  auto unknown = usecase::pair_procedures({entry("x", "third")}, procedures, "p.py");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("p.py: no procedure named 'third'"), std::string::npos);
  auto short_of_one = usecase::pair_procedures({entry("x"), entry("y"), entry("z")}, procedures, "p.py");
  ASSERT_FALSE(short_of_one);
  EXPECT_NE(short_of_one.error().message.find("contingency 'z' has no procedure"), std::string::npos);
}
