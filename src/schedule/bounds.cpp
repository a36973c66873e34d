#include <mend/schedule/bounds.hpp>

#include "problem.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace mend::schedule {
namespace detail {
namespace {

// Smallest T >= 0 with sum_a floor(max(0, T - free_a) / p_a) >= n: n identical tasks over agents of
// speeds p_a (each agent fits only whole tasks after it is free). A zero duration means unlimited capacity.
Time integer_load(const std::vector<std::pair<Time, Time>>& free_and_duration, std::int64_t n) {
  if (n <= 0 || free_and_duration.empty()) return 0;
  Time lo = 0;
  Time hi = 0;
  for (const auto& [free, p] : free_and_duration) {
    if (p <= 0) return free;
    hi = std::max(hi, free + p * n);
  }
  auto fits = [&](Time t) {
    std::int64_t count = 0;
    // Stops once n fit: on many fast agents the full sum could pass the range of std::int64_t.
    for (const auto& [free, p] : free_and_duration)
      if (t > free && (count += (t - free) / p) >= n) return true;
    return false;
  };
  while (lo < hi) {
    const Time mid = lo + (hi - lo) / 2;
    if (fits(mid)) hi = mid; else lo = mid + 1;
  }
  return lo;
}

Time ceil_div(Time a, Time b) { return b <= 0 ? 0 : (a + b - 1) / b; }

struct Heads {
  std::vector<Time> head;      // earliest start
  std::vector<Time> agent_free;  // when each agent finishes its running task (>= now)
};

// Earliest start of a job of `length` on an agent at or after `at`, outside the agent's known windows.
Time fit_outside_windows(const std::vector<AgentWindow>& windows, Time at, Time length) {
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto& w : windows)
      if (w.from < at + length && at < w.until) {
        at = w.until;
        moved = true;
      }
  }
  return at;
}

// floor (optional): per job, a start bound found elsewhere (the subtree recursion).
Heads compute_heads(const Problem& p, const std::vector<Time>* floor) {
  Heads h;
  std::vector<std::vector<AgentWindow>> windows(p.agent_count);
  for (const auto& w : p.windows) windows[w.agent].push_back(w);
  h.head.assign(p.jobs.size(), 0);
  h.agent_free.assign(p.agent_count, p.now);
  // Running tasks hold their agent and exclude other children of their independent groups.
  std::vector<std::vector<std::pair<std::uint32_t, Time>>> group_running(p.group_count);
  for (const auto& job : p.jobs) {
    if (job.kind != JobKind::fixed || !job.occupies) continue;
    h.agent_free[job.fixed_agent] = std::max(h.agent_free[job.fixed_agent], job.fixed_end);
    for (const auto& m : job.groups) group_running[m.group].push_back({m.child, job.fixed_end});
  }
  for (auto j : p.topo) {
    const Job& job = p.jobs[j];
    if (job.kind == JobKind::fixed) {
      h.head[j] = job.fixed_start;
      continue;
    }
    Time head = job.release;
    if (floor) head = std::max(head, (*floor)[j]);
    for (auto q : job.pred) {
      const Job& pred = p.jobs[q];
      const Time end = pred.kind == JobKind::fixed ? pred.fixed_end : h.head[q] + pred.min_duration();
      head = std::max(head, end);
    }
    if (job.kind == JobKind::task && !job.options.empty()) {
      Time earliest_agent = time_infinity;
      for (const auto& o : job.options)
        earliest_agent = std::min(
            earliest_agent, fit_outside_windows(windows[o.agent], std::max(head, h.agent_free[o.agent]), o.duration));
      head = std::max(head, earliest_agent);
      for (const auto& m : job.groups)
        for (const auto& [child, end] : group_running[m.group])
          if (child != m.child) head = std::max(head, end);
    }
    h.head[j] = head;
  }
  return h;
}

// Per-subtree bounds over the HTN. busy(node) bounds the measure of the time during which some
// remaining task of the node runs: children of sequential and independent nodes are active at
// disjoint times, so their busy times add up; the tasks only agent a can do run one at a time,
// after the chain of the node's tasks that must precede the first of them and before the chain
// that must follow the last (`before`, `after`). completion() bounds when the node's remaining
// work ends, given that none of it starts before `release`. Without agent loads (with_loads =
// false) this is the structural critical path.
class SubtreeBounds {
 public:
  SubtreeBounds(const model::Cell& cell, const Problem& p, const Heads& heads, bool with_loads)
      : cell_(cell), p_(p), heads_(heads), with_loads_(with_loads), busy_(cell.nodes.size(), 0),
        load_(cell.nodes.size()), reached_(p.jobs.size(), 0) {
    const auto order = cell.preorder();
    for (auto it = order.rbegin(); it != order.rend(); ++it) compute_busy(*it);
  }

  [[nodiscard]] Time busy(model::NodeId id) const { return busy_[id.index()]; }
  // Per job: the start bound completion() found for it (its earlier siblings' completion).
  [[nodiscard]] const std::vector<Time>& reached() const { return reached_; }

  [[nodiscard]] Time completion(model::NodeId id, Time release) const {
    const model::Node& node = cell_.node(id);
    const Time start = std::max(release, p_.now);
    Time done = release;
    switch (node.kind) {
      case model::NodeKind::atomic: {
        const auto j = p_.job_of_node[id.index()];
        if (j == no_job) return release;
        const Job& job = p_.jobs[j];
        if (job.blocked) return release;
        if (job.kind == JobKind::fixed) return job.occupies ? std::max(release, job.fixed_end) : release;
        reached_[j] = std::max(reached_[j], start);
        return std::max(start, heads_.head[j]) + job.min_duration();
      }
      case model::NodeKind::sequential:
        for (auto child : node.children) done = completion(child, done);
        break;
      case model::NodeKind::parallel:
        for (auto child : node.children) done = std::max(done, completion(child, release));
        break;
      case model::NodeKind::independent: {
        Time sum = 0;
        for (auto child : node.children) {
          done = std::max(done, completion(child, release));
          sum += busy_[child.index()];
        }
        if (sum > 0) done = std::max(done, start + sum);
        break;
      }
    }
    if (busy_[id.index()] > 0) done = std::max(done, start + busy_[id.index()]);
    for (const auto& [agent, l] : load_[id.index()])
      done = std::max(done, std::max(start + l.before, heads_.agent_free[agent]) + l.work + l.after);
    return done;
  }

 private:
  struct AgentLoad {
    Time work = 0;
    Time before = 0;  // shortest chain inside the node before the agent's first task
    Time after = 0;   // shortest chain inside the node after its last task
  };

  void compute_busy(model::NodeId id) {
    const model::Node& node = cell_.node(id);
    auto& load = load_[id.index()];
    if (node.kind == model::NodeKind::atomic) {
      const auto j = p_.job_of_node[id.index()];
      if (j == no_job || p_.jobs[j].blocked || p_.jobs[j].kind != JobKind::task) return;
      const Job& job = p_.jobs[j];
      if (with_loads_ && job.options.size() == 1) load.emplace_back(job.options.front().agent, AgentLoad{job.min_duration()});
      busy_[id.index()] = job.min_duration();
      return;
    }
    const bool sequential = node.kind == model::NodeKind::sequential;
    Time structural = 0;
    Time total = 0;
    for (auto child : node.children) total += busy_[child.index()];
    std::map<std::uint32_t, AgentLoad> merged;
    Time prefix = 0;
    for (auto child : node.children) {
      const Time b = busy_[child.index()];
      structural = node.kind == model::NodeKind::parallel ? std::max(structural, b) : structural + b;
      const Time suffix = total - prefix - b;
      for (const auto& [agent, l] : load_[child.index()]) {
        const Time before = l.before + (sequential ? prefix : 0);
        const Time after = l.after + (sequential ? suffix : 0);
        auto [it, fresh] = merged.try_emplace(agent, AgentLoad{l.work, before, after});
        if (!fresh) {
          it->second.work += l.work;
          it->second.before = std::min(it->second.before, before);
          it->second.after = std::min(it->second.after, after);
        }
      }
      prefix += b;
    }
    load.assign(merged.begin(), merged.end());
    Time busy = structural;
    for (const auto& [agent, l] : load) busy = std::max(busy, l.before + l.work + l.after);
    busy_[id.index()] = busy;
  }

  const model::Cell& cell_;
  const Problem& p_;
  const Heads& heads_;
  bool with_loads_;
  std::vector<Time> busy_;
  std::vector<std::vector<std::pair<std::uint32_t, AgentLoad>>> load_;
  mutable std::vector<Time> reached_;
};

}  // namespace

std::vector<Time> tails(const Problem& p) {
  std::vector<Time> tail(p.jobs.size(), 0);
  for (auto it = p.topo.rbegin(); it != p.topo.rend(); ++it) {
    const Job& job = p.jobs[*it];
    Time after = 0;
    for (auto s : job.succ)
      if (!p.jobs[s].blocked) after = std::max(after, tail[s]);
    tail[*it] = (job.kind == JobKind::task ? job.min_duration() : 0) + after;
  }
  return tail;
}

TickBounds compute_bounds(const model::Cell& cell, const Problem& p, bool flexible_too) {
  TickBounds b;
  // The subtree recursion finds start bounds (after earlier siblings' completion) that the DAG
  // alone misses; a second pass feeds them to the heads so extra precedences see them.
  const Heads heads = compute_heads(p, nullptr);
  const auto tail = tails(p);
  Time fixed_end = p.now;
  for (const auto& job : p.jobs)
    if (job.kind == JobKind::fixed && job.occupies) fixed_end = std::max(fixed_end, job.fixed_end);

  b.critical_path = fixed_end;
  for (auto j : p.topo)
    if (p.jobs[j].kind == JobKind::task && !p.jobs[j].blocked)
      b.critical_path = std::max(b.critical_path, heads.head[j] + tail[j]);

  // Agent load: the tasks only one agent can do run one after another once it is free; the last
  // of them still has its successors' chain to run.
  struct Load {
    Time work = 0;
    Time min_head = time_infinity;
    Time min_after = time_infinity;
  };
  std::vector<Load> loads(p.agent_count);
  // Classes of identical tasks (same agents, same durations) for the integer load bound.
  std::map<std::vector<std::pair<std::uint32_t, Time>>, std::int64_t> classes;
  Time min_work = 0;
  std::vector<bool> useful(p.agent_count, false);
  for (auto j : p.topo) {
    const Job& job = p.jobs[j];
    if (job.kind != JobKind::task || job.blocked) continue;
    min_work += job.min_duration();
    std::vector<std::pair<std::uint32_t, Time>> signature;
    for (const auto& o : job.options) {
      signature.emplace_back(o.agent, o.duration);
      useful[o.agent] = true;
    }
    std::sort(signature.begin(), signature.end());
    ++classes[signature];
    if (job.options.size() == 1) {
      auto& l = loads[job.options.front().agent];
      l.work += job.min_duration();
      l.min_head = std::min(l.min_head, heads.head[j]);
      l.min_after = std::min(l.min_after, tail[j] - job.min_duration());
    }
  }
  b.agent_load = fixed_end;
  for (std::size_t a = 0; a < p.agent_count; ++a)
    if (loads[a].work > 0)
      b.agent_load = std::max(b.agent_load, std::max(heads.agent_free[a], loads[a].min_head) + loads[a].work +
                                                std::max<Time>(0, loads[a].min_after));

  // Fractional load: every task uses at least its fastest duration of some useful agent's time.
  b.fractional_load = fixed_end;
  Time free_sum = 0;
  Time useful_count = 0;
  for (std::size_t a = 0; a < p.agent_count; ++a)
    if (useful[a]) {
      free_sum += heads.agent_free[a];
      ++useful_count;
    }
  if (useful_count > 0) b.fractional_load = std::max(b.fractional_load, ceil_div(min_work + free_sum, useful_count));
  for (const auto& [signature, count] : classes) {
    std::vector<std::pair<Time, Time>> agents;
    for (const auto& [agent, duration] : signature) agents.emplace_back(heads.agent_free[agent], duration);
    b.fractional_load = std::max(b.fractional_load, integer_load(agents, count));
  }

  const SubtreeBounds structure(cell, p, heads, false);
  b.critical_path = std::max(b.critical_path, structure.completion(cell.root, p.now));
  const SubtreeBounds first(cell, p, heads, true);
  b.subtree = std::max(fixed_end, first.completion(cell.root, p.now));
  const Heads refined = compute_heads(p, &first.reached());
  for (auto j : p.topo)
    if (p.jobs[j].kind == JobKind::task && !p.jobs[j].blocked)
      b.subtree = std::max(b.subtree, refined.head[j] + tail[j]);
  const SubtreeBounds second(cell, p, refined, true);
  b.subtree = std::max(b.subtree, second.completion(cell.root, p.now));
  const Time known = std::max({b.critical_path, b.agent_load, b.fractional_load, b.subtree});
  b.best = known;
  if (!flexible_too) return b;
  const auto flexible = flexible_bounds(p, refined.head, tail, refined.agent_free, b.critical_path, known);
  b.weighted_load = std::max(fixed_end, flexible.weighted_load);
  b.energetic = std::max(fixed_end, flexible.energetic);
  b.one_machine = std::max(fixed_end, flexible.one_machine);
  b.assignment_load = std::max(fixed_end, flexible.assignment_load);
  b.best = std::max({known, b.weighted_load, b.energetic, b.one_machine, b.assignment_load});
  return b;
}

}  // namespace detail

Bounds lower_bounds(const model::Cell& cell, const model::ExecutionState& state, double below) {
  auto problem = detail::compile(cell, state, 0);
  if (!problem) return {};
  const auto t = detail::compute_bounds(cell, *problem);
  const auto s = [&](detail::Time v) { return problem->seconds(v); };
  Bounds b{.critical_path = s(t.critical_path),
           .agent_load = s(t.agent_load),
           .fractional_load = s(t.fractional_load),
           .subtree = s(t.subtree),
           .weighted_load = s(t.weighted_load),
           .energetic = s(t.energetic),
           .one_machine = s(t.one_machine),
           .assignment_load = s(t.assignment_load),
           .propagation = 0,
           .best = s(t.best)};
  // A schedule of `below` seconds ends by the tick at or above it.
  const auto below_ticks = static_cast<detail::Time>(std::ceil(below / problem->resolution - 1e-9));
  if (below_ticks > t.best) {
    b.propagation = s(detail::propagation_bound(*problem, t.best, below_ticks, [] { return false; }));
    b.best = std::max(b.best, b.propagation);
  }
  return b;
}

double critical_path_length(const model::Cell& cell) {
  auto problem = detail::compile(cell, {}, 0);
  if (!problem) return 0;
  return problem->seconds(detail::compute_bounds(cell, *problem).critical_path);
}

}  // namespace mend::schedule
