#include "cell_roles.hpp"


#include <algorithm>
#include <cctype>

namespace mend::generate::detail {

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (word.size() > 1) out.push_back(word);
    word.clear();
  };
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c))
      word += static_cast<char>(std::tolower(c));
    else
      flush();
  }
  flush();
  if (!out.empty() && out.front() == "recovery") out.erase(out.begin());
  return out;
}

std::string slug(std::string_view text) {
  std::string out;
  bool gap = false;
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (!std::isalnum(c)) {
      gap = true;
      continue;
    }
    if (gap && !out.empty()) out += '_';
    out += static_cast<char>(std::tolower(c));
    gap = false;
  }
  return out;
}

std::string contingency_slug(const model::Contingency& contingency) {
  return slug(!contingency.name.empty() ? contingency.name : contingency.failed);
}

double overlap(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.empty() && b.empty()) return 1;
  std::vector<std::string> x = a, y = b;
  std::ranges::sort(x);
  std::ranges::sort(y);
  x.erase(std::unique(x.begin(), x.end()), x.end());
  y.erase(std::unique(y.begin(), y.end()), y.end());
  std::vector<std::string> common;
  std::ranges::set_intersection(x, y, std::back_inserter(common));
  return static_cast<double>(common.size()) / static_cast<double>(x.size() + y.size() - common.size());
}

std::optional<double> duration_of(const model::Cell& cell, model::NodeId task, model::AgentId agent) {
  const auto* capability = cell.capability(task, agent);
  if (!capability || !capability->duration) return std::nullopt;
  return capability->duration->mean();
}

std::optional<model::AgentId> involved_agent(const model::Cell& cell, const model::ExecutionState* state,
                                             const model::Contingency& contingency) {
  if (!contingency.agent.empty()) return cell.find_agent(contingency.agent);
  const auto failed = cell.find_node(contingency.failed);
  if (!failed) return std::nullopt;
  if (state)
    for (auto task : cell.atomic_tasks(*failed))
      if (auto it = state->tasks.find(task); it != state->tasks.end() && it->second.agent.valid() &&
                                             it->second.status != model::TaskStatus::pending &&
                                             it->second.status != model::TaskStatus::done)
        return it->second.agent;
  const auto& node = cell.node(*failed);
  if (node.kind != model::NodeKind::atomic) return std::nullopt;
  std::optional<model::AgentId> best;
  double best_seconds = 0;
  for (const auto& c : node.capabilities) {
    const double seconds = c.duration ? c.duration->mean() : 0;
    if (!best || seconds < best_seconds) best = c.agent, best_seconds = seconds;
  }
  return best;
}

std::optional<std::string> contingency_station(const model::Cell& cell, const model::ExecutionState* state,
                                               const model::Contingency& contingency) {
  if (auto agent = involved_agent(cell, state, contingency); agent && cell.agent(*agent).station)
    return cell.agent(*agent).station;
  const auto failed = cell.find_node(contingency.failed);
  if (!failed) return std::nullopt;
  const auto station_of_tasks = [&](model::NodeId under) -> std::optional<std::string> {
    for (auto task : cell.atomic_tasks(under))
      for (const auto& c : cell.node(task).capabilities)
        if (cell.agent(c.agent).station) return cell.agent(c.agent).station;
    return std::nullopt;
  };
  if (auto station = station_of_tasks(*failed)) return station;
  const auto parent = cell.node(*failed).parent;
  return parent.valid() ? station_of_tasks(parent) : std::nullopt;
}

Place place_of(const model::Cell& cell, model::AgentId agent, const std::optional<std::string>& station) {
  const auto& at = cell.agent(agent).station;
  if (!at) return Place::roaming;
  if (station && *at == *station) return Place::local;
  const bool repair = std::ranges::any_of(cell.stations, [&](const model::Station& s) { return s.contingency && s.name == *at; });
  return repair ? Place::repair : Place::elsewhere;
}

bool is_away(const model::Cell& cell, const model::ExecutionState* state, model::AgentId agent) {
  if (cell.agent(agent).state == model::AgentState::unavailable) return true;
  if (!state) return false;
  return std::ranges::any_of(state->unavailable, [&](const model::Unavailability& u) {
    return u.agent == agent && u.from <= state->now && (!u.until || *u.until > state->now);
  });
}

std::optional<Estimate> similar_task_duration(const model::Cell& cell, model::AgentId agent, std::string_view id) {
  const auto wanted = words(id);
  if (wanted.empty()) return std::nullopt;
  const std::string& verb = wanted.front();
  const model::AgentKind kind = cell.agent(agent).kind;
  std::optional<Estimate> best;
  double best_score = 0;
  for (auto task : cell.atomic_tasks()) {
    const auto& node = cell.node(task);
    auto task_words = words(node.name);
    // The verb must agree; other shared words make the task more alike.
    if (std::ranges::find(task_words, verb) == task_words.end()) continue;
    for (const auto& c : node.capabilities) {
      if (!c.duration) continue;
      const bool same_agent = c.agent == agent;
      if (!same_agent && cell.agent(c.agent).kind != kind) continue;
      const double score = overlap(wanted, task_words) + (same_agent ? 1.0 : 0.0);
      if (!best || score > best_score) {
        best = Estimate{c.duration->mean(), node.name, cell.agent(c.agent).name};
        best_score = score;
      }
    }
  }
  return best;
}

}  // namespace mend::generate::detail
