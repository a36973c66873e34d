// The independent checker: a valid schedule passes, and each deliberately broken one is caught
// with the rule's code and a message naming the task.
#include <mend/check/check.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

using namespace mend;
using model::AgentId;
using model::NodeKind;

namespace {

// root (sequential)
//   ind (independent): A (sequential: a1, a2), b1
//   par (parallel): c1, c2, c3          extra precedence c1 -> c2
//   d1
model::Cell test_cell() {
  model::Cell cell;
  cell.name = "checker";
  AgentId r1 = cell.add_agent({.name = "r1"});
  AgentId r2 = cell.add_agent({.name = "r2"});
  AgentId h = cell.add_agent({.name = "H", .kind = model::AgentKind::human});
  auto root = cell.add_node("root", NodeKind::sequential, {});
  auto ind = cell.add_node("ind", NodeKind::independent, root);
  auto seq = cell.add_node("A", NodeKind::sequential, ind);
  auto task = [&](const char* name, model::NodeId parent, std::vector<std::pair<AgentId, double>> caps) {
    auto id = cell.add_node(name, NodeKind::atomic, parent);
    for (auto [agent, d] : caps) cell.node(id).capabilities.push_back({agent, model::Duration::fixed(d), {}});
    return id;
  };
  task("a1", seq, {{r1, 3}, {r2, 4}});
  task("a2", seq, {{r1, 2}});
  task("b1", ind, {{r2, 5}, {h, 6}});
  auto par = cell.add_node("par", NodeKind::parallel, root);
  auto c1 = task("c1", par, {{h, 4}});
  auto c2 = task("c2", par, {{r1, 3}, {r2, 3}});
  task("c3", par, {{r2, 2}});
  task("d1", root, {{r2, 2}});
  cell.precedences.push_back({c1, c2});
  return cell;
}

struct Row {
  std::string task, agent;
  double start, end;
};

schedule::Schedule make(const model::Cell& cell, const std::vector<Row>& rows, double makespan, double bound) {
  schedule::Schedule s;
  for (const auto& r : rows)
    s.assignments.push_back({*cell.find_node(r.task), *cell.find_agent(r.agent), r.start, r.end});
  s.makespan = makespan;
  s.lower_bound = bound;
  s.status = schedule::Status::feasible;
  return s;
}

const std::vector<Row> valid_rows = {{"a1", "r1", 0, 3},   {"a2", "r1", 3, 5},   {"b1", "r2", 5, 10},
                                     {"c1", "H", 10, 14},  {"c2", "r2", 14, 17}, {"c3", "r2", 10, 12},
                                     {"d1", "r2", 17, 19}};

std::vector<Row> with(std::vector<Row> rows, const std::string& task, Row replacement) {
  for (auto& r : rows)
    if (r.task == task) r = replacement;
  return rows;
}

std::string codes(const model::Diagnostics& d) {
  std::string out;
  for (const auto& item : d.items) out += item.code + " ";
  return out;
}

}  // namespace

TEST(CheckSchedule, AcceptsAValidSchedule) {
  auto cell = test_cell();
  auto d = check::check_schedule(cell, {}, make(cell, valid_rows, 19, 19));
  EXPECT_FALSE(d.has_errors()) << d.str();
}

struct Broken {
  std::string name;
  std::function<void(const model::Cell&, model::ExecutionState&, schedule::Schedule&)> change;
  std::string code;
  std::string message;  // substring of the diagnostic's message
  std::string path;     // the diagnostic's node path ("" = not about one node)
};

TEST(CheckSchedule, CatchesEachBrokenSchedule) {
  auto cell = test_cell();
  auto rows = [&](std::vector<Row> r) {
    return [r](const model::Cell& c, model::ExecutionState&, schedule::Schedule& s) {
      auto bound = s.lower_bound;
      auto makespan = s.makespan;
      s = make(c, r, makespan, bound);
    };
  };
  const std::vector<Broken> table = {
      {"sequential", rows(with(with(valid_rows, "a1", {"a1", "r2", 0, 4}), "a2", {"a2", "r1", 3, 5})),
       "sequential-order", "starts at 3 s but 'root/ind/A/a1'", "root/ind/A/a2"},
      {"duration", rows(with(valid_rows, "c1", {"c1", "H", 10, 15})), "wrong-duration",
       "lasts 5 s on H but its duration there is 4 s", "root/par/c1"},
      {"capable", rows(with(valid_rows, "c1", {"c1", "r1", 10, 14})), "not-capable", "assigned to r1, which cannot",
       "root/par/c1"},
      {"agent overlap", rows(with(valid_rows, "c3", {"c3", "r2", 14, 16})), "agent-overlap",
       "agent r2 runs 'root/par/c2' 14 s..17 s and 'root/par/c3' 14 s..16 s", "root/par/c3"},
      {"independent", rows(with(valid_rows, "b1", {"b1", "r2", 2, 7})), "independent-overlap",
       "overlaps 'root/ind/A/a1' 0 s..3 s, which is under another child of independent node 'root/ind'",
       "root/ind/b1"},
      {"precedence", rows(with(valid_rows, "c2", {"c2", "r1", 10, 13})), "precedence",
       "starts at 10 s before 'root/par/c1' ends at 14 s", "root/par/c2"},
      {"missing", [](const model::Cell&, model::ExecutionState&, schedule::Schedule& s) { s.assignments.pop_back(); },
       "missing-task", "task 'root/d1' (pending) is not scheduled", "root/d1"},
      {"twice",
       [](const model::Cell& c, model::ExecutionState&, schedule::Schedule& s) {
         s.assignments.push_back({*c.find_node("d1"), *c.find_agent("r2"), 19, 21});
       },
       "scheduled-twice", "'root/d1' is scheduled twice", "root/d1"},
      {"makespan", [](const model::Cell&, model::ExecutionState&, schedule::Schedule& s) { s.makespan = 18; },
       "makespan", "claims makespan 18 s but its last task ends at 19 s", ""},
      {"bound", [](const model::Cell&, model::ExecutionState&, schedule::Schedule& s) { s.lower_bound = 25; },
       "bound-above-makespan", "lower bound 25 s exceeds the makespan 19 s", ""},
      {"optimal claim",
       [](const model::Cell&, model::ExecutionState&, schedule::Schedule& s) {
         s.lower_bound = 15;
         s.status = schedule::Status::optimal;
       },
       "status-optimal", "claims to be optimal but its makespan 19 s differs from its lower bound 15 s", ""},
      {"composite",
       [](const model::Cell& c, model::ExecutionState&, schedule::Schedule& s) {
         s.assignments.push_back({*c.find_node("par"), *c.find_agent("r1"), 20, 21});
       },
       "not-atomic", "composite node 'root/par' (parallel)", "root/par"},
      {"unknown agent",
       [](const model::Cell&, model::ExecutionState&, schedule::Schedule& s) { s.assignments.back().agent = AgentId(9); },
       "unknown-agent", "'root/d1' is assigned to an agent that is not in the cell", "root/d1"},
      {"before now", [](const model::Cell&, model::ExecutionState& st, schedule::Schedule&) { st.now = 1; },
       "before-now", "task 'root/ind/A/a1' (pending) starts at 0 s, before now = 1 s", "root/ind/A/a1"},
      {"done changed",
       [](const model::Cell& c, model::ExecutionState& st, schedule::Schedule&) {
         st.now = 5;
         st.tasks[*c.find_node("a1")] = {model::TaskStatus::done, *c.find_agent("r2"), 0.0, 4.0};
       },
       "done-changed", "state records r2 0 s..4 s", "root/ind/A/a1"},
      {"running changed",
       [](const model::Cell& c, model::ExecutionState& st, schedule::Schedule& s) {
         st.now = 4;
         st.tasks[*c.find_node("a1")] = {model::TaskStatus::done, *c.find_agent("r1"), 0.0, 3.0};
         st.tasks[*c.find_node("a2")] = {model::TaskStatus::running, *c.find_agent("r1"), 3.5, {}};
         (void)s;
       },
       "running-changed", "it runs on r1 since 3.5 s and ends at 5.5 s", "root/ind/A/a2"},
      {"unavailable",
       [](const model::Cell& c, model::ExecutionState& st, schedule::Schedule&) {
         st.unavailable.push_back({*c.find_agent("H"), 11, 12.0});
       },
       "unavailable-agent", "runs on H 10 s..14 s while the agent is unavailable from 11 s until 12 s", "root/par/c1"},
      {"not blocked",
       [](const model::Cell& c, model::ExecutionState&, schedule::Schedule& s) {
         s.assignments.pop_back();
         s.blocked.push_back({*c.find_node("d1"), "r2 is away"});
       },
       "not-blocked", "'root/d1' is listed as blocked but is not: r2 can still do it", "root/d1"},
      {"blocked but scheduled",
       [](const model::Cell& c, model::ExecutionState& st, schedule::Schedule&) {
         st.unavailable.push_back({*c.find_agent("r2"), 0, std::nullopt});
       },
       "blocked-scheduled", "'root/par/c3' is scheduled but is blocked: every capable agent is unavailable",
       "root/par/c3"},
  };
  for (const auto& b : table) {
    SCOPED_TRACE(b.name);
    model::ExecutionState state;
    auto s = make(cell, valid_rows, 19, 19);
    b.change(cell, state, s);
    auto d = check::check_schedule(cell, state, s);
    if (std::getenv("MEND_TEST_VERBOSE")) std::cerr << b.name << ":\n" << d.str();
    bool found = false;
    for (const auto& item : d.items)
      if (item.code == b.code && item.message.find(b.message) != std::string::npos && item.node_path == b.path &&
          !item.hint.empty())
        found = true;
    EXPECT_TRUE(found) << "expected [" << b.code << "] containing \"" << b.message << "\" at '" << b.path
                       << "'; got:\n"
                       << d.str();
  }
}

TEST(CheckSchedule, AcceptsBlockedTasksWhenListedAndEverythingElseScheduled) {
  auto cell = test_cell();
  model::ExecutionState state;
  state.unavailable.push_back({*cell.find_agent("r2"), 0, std::nullopt});
  auto s = make(cell,
                {{"a1", "r1", 0, 3}, {"a2", "r1", 3, 5}, {"b1", "H", 5, 11}, {"c1", "H", 11, 15}, {"c2", "r1", 15, 18}},
                18, 18);
  s.blocked = {{*cell.find_node("c3"), "r2 is away"}, {*cell.find_node("d1"), "after c3"}};
  auto d = check::check_schedule(cell, state, s);
  EXPECT_FALSE(d.has_errors()) << d.str();
  // d1 is blocked twice over (only r2, and it follows c3): leaving it out of the list is an error.
  s.blocked.pop_back();
  d = check::check_schedule(cell, state, s);
  EXPECT_NE(codes(d).find("blocked-missing"), std::string::npos) << d.str();
}

TEST(CheckSchedule, UsesTheStateForDoneTasksLeftOutAndRunningTasks) {
  auto cell = test_cell();
  model::ExecutionState state;
  state.now = 4;
  state.tasks[*cell.find_node("a1")] = {model::TaskStatus::done, *cell.find_agent("r1"), 0.0, 3.0};
  state.tasks[*cell.find_node("a2")] = {model::TaskStatus::running, *cell.find_agent("r1"), 3.0, {}};
  auto rows = valid_rows;
  rows.erase(rows.begin());  // a1 is history: the schedule may leave it out
  auto d = check::check_schedule(cell, state, make(cell, rows, 19, 19));
  EXPECT_FALSE(d.has_errors()) << d.str();
  // The done task still orders its siblings: a2 moved before a1's recorded end is caught.
  state.tasks[*cell.find_node("a2")] = {model::TaskStatus::running, *cell.find_agent("r1"), 2.0, {}};
  rows.front() = {"a2", "r1", 2, 4};
  d = check::check_schedule(cell, state, make(cell, rows, 19, 19));
  EXPECT_NE(codes(d).find("sequential-order"), std::string::npos) << d.str();
}

TEST(CheckSchedule, SummarisesFloodsOfOneRule) {
  auto cell = test_cell();
  schedule::Schedule s;
  for (int i = 0; i < 30; ++i) s.assignments.push_back({model::NodeId(999 + i), AgentId(0), 0, 1});
  auto d = check::check_schedule(cell, {}, s);
  std::size_t unknown = 0;
  for (const auto& item : d.items) unknown += item.code == "unknown-task";
  EXPECT_EQ(unknown, 21u) << d.str();  // 20 shown + one summary line
}
