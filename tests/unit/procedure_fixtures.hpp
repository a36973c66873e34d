#pragma once
// An inline cell with the agents of the paper's Figs. 5 and 6 (H, r1) plus r2 and a mobile platform m1 on two
// stations, and the two figures' procedures.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace mend::test {

inline model::Cell screw_cell() {
  using model::AgentKind;
  using model::NodeKind;
  model::Cell c;
  c.name = "screw_cell";
  c.stations = {{"A", false, {}}, {"C", true, {}}};
  auto add_agent = [&](std::string name, AgentKind kind) {
    model::Agent a;
    a.name = std::move(name);
    a.kind = kind;
    return c.add_agent(a);
  };
  const auto H = add_agent("H", AgentKind::human);
  const auto r1 = add_agent("r1", AgentKind::robot);
  const auto r2 = add_agent("r2", AgentKind::robot);
  const auto m1 = add_agent("m1", AgentKind::mobile);
  auto task = [&](const std::string& name, model::NodeId parent, std::vector<std::pair<model::AgentId, double>> who) {
    auto id = c.add_node(name, NodeKind::atomic, parent);
    for (auto [a, d] : who) c.node(id).capabilities.push_back({a, model::Duration::fixed(d), {}});
    return id;
  };
  const auto root = c.add_node("assembly", NodeKind::sequential, {});
  task("bring_plate", root, {{m1, 20}});
  const auto cover = c.add_node("fasten_cover", NodeKind::sequential, root);
  task("place_cover", cover, {{r1, 6}, {H, 9}});
  task("insert_screw1", cover, {{r1, 5}});
  task("screw_screw1", cover, {{r2, 7}});
  task("inspect_cover", root, {{H, 10}});
  return c;
}

// t = 31: plate and cover done, inserting the screw failed.
inline model::ExecutionState screw_state(const model::Cell& c) {
  model::ExecutionState s;
  s.now = 31;
  auto set = [&](const char* task, model::TaskStatus status, const char* agent, double start, double end) {
    s.tasks[*c.find_node(task)] = {status, *c.find_agent(agent), start, end};
  };
  set("bring_plate", model::TaskStatus::done, "m1", 0, 20);
  set("place_cover", model::TaskStatus::done, "r1", 20, 26);
  set("insert_screw1", model::TaskStatus::failed, "r1", 26, 31);
  return s;
}

// The paper's figures, re-typed in examples/procedures/ (with contingency comments naming the failed node).
inline std::string example_text(const std::string& name) {
  std::ifstream in(source_dir() / "examples/procedures" / name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
inline std::string fig5() { return example_text("fig5_screw_not_found.py"); }
inline std::string fig6() { return example_text("fig6_part_collision.py"); }

}  // namespace mend::test
