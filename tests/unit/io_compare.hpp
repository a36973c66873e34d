#pragma once
// Structural comparison of two cells for the io round-trip tests: by names, not by ids or marks.
#include <mend/model/cell.hpp>

#include <sstream>
#include <string>

namespace mend::test {

inline std::string duration_text(const std::optional<model::Duration>& d) {
  if (!d) return "none";
  std::ostringstream os;
  os << model::to_string(d->kind) << "(" << d->a << "," << d->b << ")";
  return os.str();
}

// "" when equal, else the first difference found.
inline std::string cell_difference(const model::Cell& x, const model::Cell& y, bool compare_names = true) {
  if (compare_names && x.name != y.name) return "name: '" + x.name + "' vs '" + y.name + "'";
  if (x.agents.size() != y.agents.size()) return "agent count";
  for (std::size_t i = 0; i < x.agents.size(); ++i) {
    const auto &a = x.agents[i], &b = y.agents[i];
    if (a.name != b.name || a.kind != b.kind || a.station != b.station || a.state != b.state)
      return "agent " + a.name + " vs " + b.name;
  }
  if (x.parts.size() != y.parts.size()) return "part count";
  for (std::size_t i = 0; i < x.parts.size(); ++i)
    if (x.parts[i].name != y.parts[i].name || x.parts[i].state != y.parts[i].state ||
        x.parts[i].description != y.parts[i].description)
      return "part " + x.parts[i].name;
  if (x.stations.size() != y.stations.size()) return "station count";
  for (std::size_t i = 0; i < x.stations.size(); ++i)
    if (x.stations[i].name != y.stations[i].name || x.stations[i].contingency != y.stations[i].contingency)
      return "station " + x.stations[i].name;
  const auto px = x.preorder(), py = y.preorder();
  if (px.size() != py.size()) return "node count " + std::to_string(px.size()) + " vs " + std::to_string(py.size());
  for (std::size_t i = 0; i < px.size(); ++i) {
    const auto &a = x.node(px[i]), &b = y.node(py[i]);
    const std::string where = "node " + x.path(px[i]);
    if (a.name != b.name || a.kind != b.kind || a.children.size() != b.children.size()) return where;
    if (a.capabilities.size() != b.capabilities.size()) return where + ": capability count";
    for (std::size_t k = 0; k < a.capabilities.size(); ++k) {
      const auto &ca = a.capabilities[k], &cb = b.capabilities[k];
      if (x.agent(ca.agent).name != y.agent(cb.agent).name || ca.duration != cb.duration)
        return where + ": capability " + x.agent(ca.agent).name + " " + duration_text(ca.duration) + " vs " +
               y.agent(cb.agent).name + " " + duration_text(cb.duration);
    }
    if (a.parts.size() != b.parts.size()) return where + ": parts";
    for (std::size_t k = 0; k < a.parts.size(); ++k)
      if (x.part(a.parts[k]).name != y.part(b.parts[k]).name) return where + ": parts";
  }
  if (x.precedences.size() != y.precedences.size()) return "precedence count";
  for (std::size_t i = 0; i < x.precedences.size(); ++i)
    if (x.node(x.precedences[i].before).name != y.node(y.precedences[i].before).name ||
        x.node(x.precedences[i].after).name != y.node(y.precedences[i].after).name)
      return "precedence " + std::to_string(i);
  if (x.disassembly.has_value() != y.disassembly.has_value()) return "disassembly presence";
  if (x.disassembly) {
    const auto &a = *x.disassembly, &b = *y.disassembly;
    if (a.inverse_verbs != b.inverse_verbs || a.duration_factor != b.duration_factor || a.scope != b.scope ||
        a.transfer_duration != b.transfer_duration || a.agent.has_value() != b.agent.has_value() ||
        (a.agent && x.agent(*a.agent).name != y.agent(*b.agent).name) || a.access.size() != b.access.size())
      return "disassembly";
    for (std::size_t i = 0; i < a.access.size(); ++i) {
      if (x.part(a.access[i].part).name != y.part(b.access[i].part).name ||
          a.access[i].covered_by.size() != b.access[i].covered_by.size())
        return "disassembly access";
      for (std::size_t k = 0; k < a.access[i].covered_by.size(); ++k)
        if (x.part(a.access[i].covered_by[k]).name != y.part(b.access[i].covered_by[k]).name)
          return "disassembly access";
    }
  }
  return {};
}

}  // namespace mend::test
