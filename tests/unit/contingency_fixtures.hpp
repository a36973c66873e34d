#pragma once
// A small assembly line shared by the contingency tests: the engine goes in first, the cover goes over
// it (pick, insert, three fastenings), a wheel last; a repair cell, a mobile platform and access rules.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

#include <string>
#include <vector>

namespace mend::test {
using namespace mend::model;
struct Line {
  Cell cell;
  AgentId robot, human, mobile;
  PartId engine, cover;
  NodeId root, insert_engine, pick_cover, insert_cover, fasten, f1, f2, f3, wheel;
};

inline Line make_line() {
  Line l;
  Cell& c = l.cell;
  l.robot = c.add_agent({.name = "r1", .kind = AgentKind::robot});
  l.human = c.add_agent({.name = "fix_H", .kind = AgentKind::human});
  l.mobile = c.add_agent({.name = "m1", .kind = AgentKind::mobile});
  l.engine = c.add_part({.name = "engine"});
  l.cover = c.add_part({.name = "cover"});
  c.stations.push_back({.name = "repair_cell", .contingency = true});
  c.disassembly = DisassemblyRules{.inverse_verbs = {{"insert", "remove"}, {"fasten", "unfasten"}, {"pick", ""}},
                                   .agent = l.human,
                                   .duration_factor = 1.0,
                                   .access = {{l.engine, {l.cover}}},
                                   .transfer_duration = 20};
  l.root = c.add_node("line", NodeKind::sequential, NodeId{});
  NodeId engine_step = c.add_node("engine_step", NodeKind::sequential, l.root);
  l.insert_engine = c.add_node("insert_engine", NodeKind::atomic, engine_step);
  NodeId cover_step = c.add_node("cover_step", NodeKind::sequential, l.root);
  l.pick_cover = c.add_node("pick_cover", NodeKind::atomic, cover_step);
  l.insert_cover = c.add_node("insert_cover", NodeKind::atomic, cover_step);
  l.fasten = c.add_node("fasten_cover", NodeKind::independent, cover_step);
  l.f1 = c.add_node("fasten_cover1", NodeKind::atomic, l.fasten);
  l.f2 = c.add_node("fasten_cover2", NodeKind::atomic, l.fasten);
  l.f3 = c.add_node("fasten_cover3", NodeKind::atomic, l.fasten);
  l.wheel = c.add_node("mount_wheel", NodeKind::atomic, l.root);
  for (NodeId t : c.atomic_tasks()) c.node(t).capabilities.push_back({l.robot, Duration::fixed(5), {}});
  c.node(l.insert_engine).parts = {l.engine};
  for (NodeId t : {l.pick_cover, l.insert_cover, l.f1, l.f2, l.f3}) c.node(t).parts = {l.cover};
  return l;
}

inline void mark_done(ExecutionState& s, NodeId t, AgentId a, double start) {
  s.tasks[t] = {TaskStatus::done, a, start, start + 5};
}

inline std::vector<std::string> names(const Cell& c, const std::vector<NodeId>& ids) {
  std::vector<std::string> out;
  for (NodeId id : ids) out.push_back(c.node(id).name);
  return out;
}


// The line at t = 30: engine and cover in, two fastenings done, the third failed when a leak was seen.
inline ExecutionState at_leak(const Line& l) {
  ExecutionState s;
  s.now = 30;
  mark_done(s, l.insert_engine, l.robot, 0);
  mark_done(s, l.pick_cover, l.robot, 5);
  mark_done(s, l.insert_cover, l.robot, 10);
  mark_done(s, l.f1, l.robot, 15);
  mark_done(s, l.f2, l.robot, 20);
  s.tasks[l.f3] = {TaskStatus::failed, l.robot, 25.0, 30.0};
  return s;
}

}  // namespace mend::test
