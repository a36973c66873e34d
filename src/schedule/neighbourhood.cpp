#include "neighbourhood.hpp"

#include <algorithm>

namespace mend::schedule::detail {
namespace {

// Frees up to `most` consecutive jobs of `jobs`, from a random place; false when there are none.
bool free_stretch(const std::vector<std::uint32_t>& jobs, std::size_t most, std::mt19937_64& rng,
                  std::vector<bool>& freed) {
  if (jobs.empty()) return false;
  const std::size_t length = std::min(jobs.size(), most);
  const std::size_t first = std::uniform_int_distribution<std::size_t>(0, jobs.size() - length)(rng);
  for (std::size_t k = first; k < first + length; ++k) freed[jobs[k]] = true;
  return true;
}

}  // namespace

Neighbourhoods::Neighbourhoods(const model::Cell& cell, const Problem& problem)
    : p_(problem), part_(problem.jobs.size(), 0) {
  if (!cell.root.valid()) return;
  const auto& top = cell.node(cell.root).children;
  parts_ = static_cast<std::uint32_t>(top.size());
  std::vector<std::uint32_t> part_of_node(cell.nodes.size(), 0);
  for (auto id : cell.preorder()) {
    const auto& node = cell.node(id);
    if (node.parent == cell.root)
      part_of_node[id.index()] = static_cast<std::uint32_t>(std::find(top.begin(), top.end(), id) - top.begin());
    else if (node.parent.valid())
      part_of_node[id.index()] = part_of_node[node.parent.index()];
  }
  for (std::size_t j = 0; j < problem.jobs.size(); ++j)
    if (problem.jobs[j].node.valid()) part_[j] = part_of_node[problem.jobs[j].node.index()];
}

bool Neighbourhoods::choose(Neighbourhood kind, const Decoded& around, std::mt19937_64& rng,
                            std::vector<bool>& freed) const {
  freed.assign(p_.jobs.size(), false);
  auto movable = [&](std::size_t j) { return p_.jobs[j].kind == JobKind::task && !p_.jobs[j].blocked; };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  bool any = false;
  switch (kind) {
    case Neighbourhood::time_window: {
      const double span = static_cast<double>(std::max<Time>(1, around.makespan - p_.now));
      const double width = span * (0.05 + 0.15 * unit(rng));
      const double from = static_cast<double>(p_.now) + (span - width) * unit(rng);
      for (std::size_t j = 0; j < p_.jobs.size(); ++j)
        if (movable(j) && around.start[j] >= from && around.start[j] < from + width) any = freed[j] = true;
      break;
    }
    case Neighbourhood::agent: {
      const auto agent = static_cast<std::uint32_t>(std::uniform_int_distribution<std::size_t>(
          0, std::max<std::size_t>(1, p_.agent_count) - 1)(rng));
      std::vector<std::uint32_t> own;
      for (std::uint32_t j = 0; j < p_.jobs.size(); ++j)
        if (movable(j) && around.agent[j] == agent) own.push_back(j);
      if (own.empty()) break;
      std::sort(own.begin(), own.end(), [&](auto a, auto b) { return around.start[a] < around.start[b]; });
      any = free_stretch(own, 40, rng, freed);
      break;
    }
    case Neighbourhood::critical: {
      std::vector<Time> end(p_.jobs.size(), 0);
      std::uint32_t last = no_job;
      for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
        if (!movable(j)) continue;
        end[j] = around.start[j];
        for (const auto& o : p_.jobs[j].options)
          if (o.agent == around.agent[j]) end[j] += o.duration;
        if (last == no_job || end[j] > end[last]) last = j;
      }
      if (last == no_job) break;
      // Per agent, its tasks by end, to find the one that ends when a task starts.
      std::vector<std::vector<std::uint32_t>> by_agent(p_.agent_count);
      for (std::uint32_t j = 0; j < p_.jobs.size(); ++j)
        if (movable(j)) by_agent[around.agent[j]].push_back(j);
      for (auto& own : by_agent) std::sort(own.begin(), own.end(), [&](auto a, auto b) { return end[a] < end[b]; });
      std::vector<std::uint32_t> chain{last};
      std::vector<std::uint32_t> blocking;
      for (std::uint32_t j = last; chain.size() < 400;) {
        blocking.clear();
        // Predecessors through milestones (zero length, at the start of what follows them).
        std::vector<std::uint32_t> stack(p_.jobs[j].pred.begin(), p_.jobs[j].pred.end());
        while (!stack.empty()) {
          const auto q = stack.back();
          stack.pop_back();
          if (p_.jobs[q].kind == JobKind::milestone) stack.insert(stack.end(), p_.jobs[q].pred.begin(), p_.jobs[q].pred.end());
          else if (movable(q) && end[q] == around.start[j]) blocking.push_back(q);
        }
        const auto& own = by_agent[around.agent[j]];
        const auto it = std::lower_bound(own.begin(), own.end(), around.start[j],
                                         [&](std::uint32_t q, Time t) { return end[q] < t; });
        if (it != own.end() && end[*it] == around.start[j] && *it != j) blocking.push_back(*it);
        if (blocking.empty()) break;
        j = blocking[std::uniform_int_distribution<std::size_t>(0, blocking.size() - 1)(rng)];
        chain.push_back(j);
      }
      any = free_stretch(chain, 30, rng, freed);
      break;
    }
    case Neighbourhood::product: {
      if (parts_ < 2) break;
      const auto part = static_cast<std::uint32_t>(std::uniform_int_distribution<std::size_t>(0, parts_ - 1)(rng));
      for (std::size_t j = 0; j < p_.jobs.size(); ++j)
        if (movable(j) && part_[j] == part) any = freed[j] = true;
      break;
    }
  }
  return any;
}

}  // namespace mend::schedule::detail
