#include <mend/model/summary.hpp>

#include <mend/model/number.hpp>

#include <algorithm>

namespace mend::model {

Summary summarize(const Cell& cell) {
  Summary s;
  for (NodeId id : cell.preorder()) {
    const Node& n = cell.node(id);
    ++s.nodes;
    switch (n.kind) {
      case NodeKind::atomic: ++s.atomic; break;
      case NodeKind::sequential: ++s.sequential; break;
      case NodeKind::parallel: ++s.parallel; break;
      case NodeKind::independent: ++s.independent; break;
    }
    if (n.kind != NodeKind::atomic) continue;
    if (n.capabilities.size() > 1) ++s.multi_agent_tasks;
    for (const Capability& c : n.capabilities)
      if (c.duration && c.duration->kind != Duration::Kind::deterministic) ++s.random_durations;
    if (auto fastest = n.fastest_duration())
      s.duration_sum += *fastest;
    else
      ++s.tasks_without_duration;
  }
  s.agents = cell.agents.size();
  for (const Agent& a : cell.agents) {
    switch (a.kind) {
      case AgentKind::human: ++s.humans; break;
      case AgentKind::robot: ++s.robots; break;
      case AgentKind::mobile: ++s.mobiles; break;
    }
    if (a.state == AgentState::unavailable) ++s.unavailable_agents;
  }
  s.parts = cell.parts.size();
  s.stations = cell.stations.size();
  s.contingency_stations = static_cast<std::size_t>(
      std::count_if(cell.stations.begin(), cell.stations.end(), [](const Station& st) { return st.contingency; }));
  return s;
}

std::string summary_line(const Summary& s) {
  std::string out = std::to_string(s.nodes) + " nodes: " + std::to_string(s.atomic) + " atomic, " +
                    std::to_string(s.internal()) + " internal (" + std::to_string(s.sequential) + " sequential, " +
                    std::to_string(s.parallel) + " parallel, " + std::to_string(s.independent) + " independent); " +
                    std::to_string(s.agents) + " agents: " + std::to_string(s.humans) + " human, " +
                    std::to_string(s.robots) + " robot, " + std::to_string(s.mobiles) + " mobile";
  if (s.unavailable_agents > 0) out += " (" + std::to_string(s.unavailable_agents) + " unavailable)";
  out += "; " + std::to_string(s.parts) + " parts; " + std::to_string(s.stations - s.contingency_stations) +
         " stations";
  if (s.contingency_stations > 0)
    out += " + " + std::to_string(s.contingency_stations) +
           (s.contingency_stations == 1 ? " contingency cell" : " contingency cells");
  out += "; duration sum " + format_number(s.duration_sum) + " s";
  if (s.tasks_without_duration > 0)
    out += " (" + std::to_string(s.tasks_without_duration) + " tasks without a duration)";
  if (s.multi_agent_tasks > 0) out += "; " + std::to_string(s.multi_agent_tasks) + " tasks with several agents";
  if (s.random_durations > 0) out += "; " + std::to_string(s.random_durations) + " random durations";
  if (s.critical_path) out += "; critical path " + format_number(*s.critical_path) + " s";
  return out;
}

}  // namespace mend::model
