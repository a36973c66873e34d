// Bounds for flexible cells, where most tasks can go to several agents at agent-specific durations
// (unrelated machines): a weighted load relaxation over time windows, and a preemptive one-machine
// bound per agent for the tasks only it can do. docs/scheduler.md gives the arguments.
#include "problem.hpp"

#include <array>
#include <algorithm>
#include <bit>
#include <cmath>
#include <queue>

namespace mend::schedule::detail {
namespace {

// Up to `count` values spread over the sorted distinct values of v, the smallest always included.
std::vector<Time> spread(std::vector<Time> v, std::size_t count) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (v.size() <= count) return v;
  // One value is the smallest alone (the spread below divides by count - 1).
  if (count <= 1) return {v.front()};
  std::vector<Time> picked;
  for (std::size_t i = 0; i < count; ++i) picked.push_back(v[i * (v.size() - 1) / (count - 1)]);
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

// The window test. For a makespan T, a task j with head h_j and tail q_j after it can run on agent a
// only inside [max(h_j, free_a), T - q_j]; within a window [t1, t2] it then occupies at least its
// mandatory part W_ja (the overlap when it is shifted as far left or right as it can go). For any
// agent weights w_a >= 0, sum_a w_a * (time agent a works in the window) is at most
// sum_a w_a * cap_a (cap_a: the window after the agent is free), and at least sum_j min_a w_a * W_ja.
// So weights with sum_j min_a w_a W_ja > sum_a w_a cap_a prove that no schedule ends by T. The
// weights are searched by multiplicative updates (each update moves weight to the agents the cheapest
// assignment overloads); any weights give a valid certificate, the search only makes it likely.
class WindowTest {
 public:
  WindowTest(const Problem& p, const std::vector<Time>& head, const std::vector<Time>& tail,
             const std::vector<Time>& agent_free)
      : p_(p), agent_free_(agent_free) {
    for (auto j : p.topo) {
      const Job& job = p.jobs[j];
      if (job.kind != JobKind::task || job.blocked || job.options.empty()) continue;
      tasks_.push_back({j, head[j], tail[j] - job.min_duration()});
      options_ += job.options.size();
    }
  }

  [[nodiscard]] bool empty() const { return tasks_.empty(); }
  [[nodiscard]] std::size_t options() const { return options_; }
  [[nodiscard]] std::vector<Time> heads() const {
    std::vector<Time> v;
    for (const auto& t : tasks_) v.push_back(t.head);
    return v;
  }
  [[nodiscard]] std::vector<Time> tails() const {
    std::vector<Time> v;
    for (const auto& t : tasks_) v.push_back(t.tail_after);
    return v;
  }

  // True when the weights prove that no schedule ends by T, using the window [from, T - tail_cut].
  bool infeasible(Time T, Time from, Time tail_cut, int rounds) {
    const Time until = T - tail_cut;
    if (until <= from) return false;
    // Per task: the agents it can use and its mandatory part on each.
    entries_.clear();
    starts_.clear();
    for (const auto& t : tasks_) {
      const Job& job = p_.jobs[t.job];
      const std::size_t first = entries_.size();
      bool usable = false;
      bool free_somewhere = false;
      for (const auto& o : job.options) {
        const Time earliest = std::max(t.head, agent_free_[o.agent]);
        const Time latest = T - t.tail_after - o.duration;
        if (latest < earliest) continue;
        usable = true;
        const Time part = std::max<Time>(
            0, std::min({until - from, o.duration, earliest + o.duration - from, until - latest}));
        if (part == 0) {
          free_somewhere = true;
          break;
        }
        entries_.push_back({o.agent, static_cast<double>(part)});
      }
      if (!usable) return true;  // the task fits on no agent by T
      if (free_somewhere) {
        entries_.resize(first);
        continue;
      }
      if (entries_.size() > first) starts_.push_back(first);
    }
    if (starts_.empty()) return false;
    starts_.push_back(entries_.size());
    capacity_.assign(p_.agent_count, 0);
    double scale = 0;
    for (std::size_t a = 0; a < p_.agent_count; ++a) {
      capacity_[a] = static_cast<double>(std::max<Time>(0, until - std::max(from, agent_free_[a])));
      scale += capacity_[a];
    }
    for (const auto& e : entries_) scale = std::max(scale, e.energy);
    weight_.assign(p_.agent_count, 1.0 / static_cast<double>(p_.agent_count));
    load_.assign(p_.agent_count, 0);
    for (int round = 0; round < rounds; ++round) {
      std::fill(load_.begin(), load_.end(), 0.0);
      double demand = 0;
      for (std::size_t s = 0; s + 1 < starts_.size(); ++s) {
        const Entry* cheapest = nullptr;
        double cost = 0;
        for (std::size_t e = starts_[s]; e < starts_[s + 1]; ++e) {
          const double c = weight_[entries_[e].agent] * entries_[e].energy;
          if (!cheapest || c < cost) {
            cheapest = &entries_[e];
            cost = c;
          }
        }
        demand += cost;
        load_[cheapest->agent] += cheapest->energy;
      }
      double supply = 0;
      for (std::size_t a = 0; a < p_.agent_count; ++a) supply += weight_[a] * capacity_[a];
      // A relative margin keeps rounding from proving what exact arithmetic would not.
      if (demand > supply * (1 + 1e-9) + 1e-6) return true;
      const double step = 2.0 / std::sqrt(1.0 + round);
      double total = 0;
      for (std::size_t a = 0; a < p_.agent_count; ++a) {
        weight_[a] *= std::exp(std::clamp(step * (load_[a] - capacity_[a]) / scale, -20.0, 20.0));
        weight_[a] = std::max(weight_[a], 1e-12);
        total += weight_[a];
      }
      for (auto& w : weight_) w /= total;
    }
    return false;
  }

 private:
  struct Task {
    std::uint32_t job;
    Time head;
    Time tail_after;
  };
  struct Entry {
    std::uint32_t agent;
    double energy;
  };
  const Problem& p_;
  const std::vector<Time>& agent_free_;
  std::vector<Task> tasks_;
  std::size_t options_ = 0;
  std::vector<Entry> entries_;
  std::vector<std::size_t> starts_;
  std::vector<double> capacity_, weight_, load_;
};

// The largest T the predicate proves infeasible, searched from `known` (a valid bound: no schedule
// ends before it) by doubling steps and then halving; the bound is that T + 1. Certificates hold for
// every makespan up to their T, so the result is valid whatever the predicate misses.
template <typename Proves>
Time raise(Time known, Time limit, Proves proves) {
  if (known >= limit || !proves(known)) return known;
  Time infeasible = known;
  Time step = 1;
  Time open = limit;  // smallest T tried that was not proven
  while (infeasible + step < limit) {
    if (!proves(infeasible + step)) {
      open = infeasible + step;
      break;
    }
    infeasible += step;
    step *= 2;
  }
  while (open - infeasible > 1) {
    const Time mid = infeasible + (open - infeasible) / 2;
    if (proves(mid)) infeasible = mid; else open = mid;
  }
  return infeasible + 1;
}

// Preemptive one-machine relaxation (Jackson's rule: at every moment run the released task with the
// longest tail): a lower bound on max(end + tail) over the tasks only this agent can do.
Time one_machine(std::vector<std::array<Time, 3>> tasks /* release, duration, tail */) {
  std::sort(tasks.begin(), tasks.end());
  std::priority_queue<std::pair<Time, Time>> ready;  // (tail, remaining)
  Time now = 0;
  Time bound = 0;
  std::size_t next = 0;
  while (next < tasks.size() || !ready.empty()) {
    if (ready.empty()) now = std::max(now, tasks[next][0]);
    while (next < tasks.size() && tasks[next][0] <= now) {
      ready.push({tasks[next][2], tasks[next][1]});
      ++next;
    }
    auto [tail, remaining] = ready.top();
    ready.pop();
    // Run it until it ends or the next release, whichever comes first.
    const Time until = next < tasks.size() ? std::min(now + remaining, tasks[next][0]) : now + remaining;
    remaining -= until - now;
    now = until;
    if (remaining > 0) ready.push({tail, remaining});
    else bound = std::max(bound, now + tail);
  }
  return bound;
}

// The integer assignment test. For a makespan T, every task j runs on one agent a on which it can end
// by T: max(h_j, free_a) + p_ja + q_j <= T (h_j its head, q_j the tail after it). The tasks an agent gets
// run one at a time, so the agent's work starts no earlier than the least head among them (and than when
// it is free), lasts the sum of their durations, and the least tail among them follows; the same holds for
// those of them with head >= r and tail >= q, for thresholds r, q on a small grid. A depth-first search
// over the assignments (tasks with fewer agents and longer durations first), checking these per-agent
// conditions as tasks are placed and the remaining work against the agents' remaining room, proves that no
// assignment fits T. It gives up after `node_limit` placements, and then proves nothing: the bound stays
// valid, only less tight. Agents' known unavailability and independent nodes are left out (a relaxation).
class AssignmentTest {
 public:
  AssignmentTest(const Problem& p, const std::vector<Time>& head, const std::vector<Time>& tail,
                 const std::vector<Time>& agent_free)
      : agent_free_(agent_free), agents_(p.agent_count) {
    std::vector<Time> heads, tails;
    for (auto j : p.topo) {
      const Job& job = p.jobs[j];
      if (job.kind != JobKind::task || job.blocked || job.options.empty()) continue;
      tasks_.push_back({head[j], tail[j] - job.min_duration(), job.options, 0});
      heads.push_back(head[j]);
      tails.push_back(tail[j] - job.min_duration());
    }
    releases_ = spread(heads, grid);
    tails_ = spread(tails, grid);
    for (auto& t : tasks_)
      for (std::size_t k = 0; k < releases_.size(); ++k)
        for (std::size_t l = 0; l < tails_.size(); ++l)
          if (t.head >= releases_[k] && t.tail_after >= tails_[l]) t.classes |= 1u << (k * grid + l);
    std::sort(tasks_.begin(), tasks_.end(), [](const Task& a, const Task& b) {
      if (a.options.size() != b.options.size()) return a.options.size() < b.options.size();
      return a.options.front().duration > b.options.front().duration;
    });
  }

  [[nodiscard]] std::size_t size() const { return tasks_.size(); }
  [[nodiscard]] std::size_t nodes() const { return nodes_; }  // placements tried by the last test

  bool infeasible(Time T, std::size_t node_limit) {
    // Each task's agents that can end it by T; the least duration over them.
    allowed_.assign(tasks_.size(), {});
    candidates_.resize(tasks_.size());
    least_.assign(tasks_.size() + 1, 0);
    std::vector<Time> least_head(agents_, time_infinity), least_tail(agents_, time_infinity);
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      const Task& t = tasks_[i];
      Time least = time_infinity;
      for (const auto& o : t.options)
        if (std::max(t.head, agent_free_[o.agent]) + o.duration + t.tail_after <= T) {
          allowed_[i].push_back(o);
          least = std::min(least, o.duration);
          least_head[o.agent] = std::min(least_head[o.agent], t.head);
          least_tail[o.agent] = std::min(least_tail[o.agent], t.tail_after);
        }
      if (allowed_[i].empty()) return true;  // the task ends by T on no agent
      least_[i] = least;
    }
    for (std::size_t i = tasks_.size(); i-- > 0;) least_[i] += least_[i + 1];
    // The most work all agents together can still take: each from its earliest possible start to T less
    // its least possible tail.
    room_ = 0;
    for (std::size_t a = 0; a < agents_; ++a)
      if (least_head[a] < time_infinity) room_ += T - std::max(agent_free_[a], least_head[a]) - least_tail[a];
    state_.assign(agents_, {});
    T_ = T;
    nodes_ = 0;
    limit_ = node_limit;
    gave_up_ = false;
    const bool fits = place(0);
    return !fits && !gave_up_;
  }

 private:
  static constexpr std::size_t grid = 4;  // thresholds per side: 16 classes, one bit each
  struct Task {
    Time head;
    Time tail_after;
    std::vector<Option> options;
    std::uint32_t classes;  // bit k * grid + l: head >= releases_[k] and tail_after >= tails_[l]
  };
  struct AgentState {
    Time load = 0;
    Time least_head = time_infinity;
    Time least_tail = time_infinity;
    std::array<Time, grid * grid> class_load{};
  };

  // The earliest end of agent a's work plus its least tail, were task t added for d.
  [[nodiscard]] bool fits(const AgentState& s, std::size_t a, const Task& t, Time d) const {
    if (std::max(agent_free_[a], std::min(s.least_head, t.head)) + s.load + d + std::min(s.least_tail, t.tail_after) > T_)
      return false;
    for (std::uint32_t bits = t.classes; bits != 0; bits &= bits - 1) {
      const int c = std::countr_zero(bits);
      const Time r = releases_[static_cast<std::size_t>(c) / grid];
      const Time q = tails_[static_cast<std::size_t>(c) % grid];
      if (std::max(agent_free_[a], r) + s.class_load[static_cast<std::size_t>(c)] + d + q > T_) return false;
    }
    return true;
  }

  // Whether tasks i.. can be placed; false with gave_up_ set when the node limit is reached.
  bool place(std::size_t i) {
    if (i == tasks_.size()) return true;
    if (least_[i] > room_) return false;  // the remaining work exceeds what the agents can still take
    const Task& t = tasks_[i];
    // Agents in order of the earliest end of their work with the task, so that a fitting assignment comes first.
    auto& order = candidates_[i];
    order.clear();
    for (std::size_t k = 0; k < allowed_[i].size(); ++k) {
      const auto& o = allowed_[i][k];
      const AgentState& s = state_[o.agent];
      if (!fits(s, o.agent, t, o.duration)) continue;
      order.push_back({std::max(agent_free_[o.agent], std::min(s.least_head, t.head)) + s.load + o.duration, k});
    }
    std::sort(order.begin(), order.end());
    for (const auto& [end, k] : order) {
      if (++nodes_ > limit_) {
        gave_up_ = true;
        return false;
      }
      const auto& o = allowed_[i][k];
      AgentState& s = state_[o.agent];
      const AgentState saved = s;
      s.load += o.duration;
      s.least_head = std::min(s.least_head, t.head);
      s.least_tail = std::min(s.least_tail, t.tail_after);
      for (std::uint32_t bits = t.classes; bits != 0; bits &= bits - 1)
        s.class_load[static_cast<std::size_t>(std::countr_zero(bits))] += o.duration;
      room_ -= o.duration;
      const bool placed = place(i + 1);
      room_ += o.duration;
      s = saved;
      if (placed) return true;
      if (gave_up_) return false;
    }
    return false;
  }

  const std::vector<Time>& agent_free_;
  std::size_t agents_;
  std::vector<Task> tasks_;
  std::vector<Time> releases_, tails_;
  std::vector<std::vector<Option>> allowed_;
  std::vector<std::vector<std::pair<Time, std::size_t>>> candidates_;  // per depth, reused
  std::vector<Time> least_;  // suffix sums of the least allowed durations
  std::vector<AgentState> state_;
  Time room_ = 0;
  Time T_ = 0;
  std::size_t nodes_ = 0;
  std::size_t limit_ = 0;
  bool gave_up_ = false;
};

}  // namespace

FlexibleBounds flexible_bounds(const Problem& p, const std::vector<Time>& head, const std::vector<Time>& tail,
                               const std::vector<Time>& agent_free, Time critical_path, Time known) {
  FlexibleBounds b;
  std::vector<std::vector<std::array<Time, 3>>> alone(p.agent_count);
  Time horizon = known;
  for (auto j : p.topo) {
    const Job& job = p.jobs[j];
    if (job.kind != JobKind::task || job.blocked || job.options.empty()) continue;
    Time slowest = 0;
    for (const auto& o : job.options) slowest = std::max(slowest, o.duration);
    horizon += slowest;
    if (job.options.size() == 1) {
      const auto a = job.options.front().agent;
      alone[a].push_back({std::max(head[j], agent_free[a]), job.min_duration(), tail[j] - job.min_duration()});
    }
  }
  for (const auto& tasks : alone) b.one_machine = std::max(b.one_machine, one_machine(tasks));

  WindowTest test(p, head, tail, agent_free);
  if (test.empty()) return b;
  // The work grows with options x rounds x windows x probes; the window grid shrinks on large cells
  // so the bounds stay a small part of a plan's first second.
  const int rounds = test.options() > 20000 ? 12 : 40;
  const std::size_t budget = 40'000'000;
  const std::size_t per_window = std::max<std::size_t>(1, test.options() * static_cast<std::size_t>(rounds) * 20);
  const std::size_t side = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::sqrt(static_cast<double>(budget / per_window))), 1, 8);
  const auto froms = spread(test.heads(), side);
  const auto cuts = spread(test.tails(), side);
  const Time start = froms.front();
  const Time cut = cuts.front();
  b.weighted_load = raise(critical_path, horizon, [&](Time T) { return test.infeasible(T, start, cut, rounds); });
  if (side > 1)
    b.energetic = raise(std::max(known, b.weighted_load), horizon, [&](Time T) {
      for (auto from : froms)
        for (auto tail_cut : cuts)
          if ((from != start || tail_cut != cut) && test.infeasible(T, from, tail_cut, rounds)) return true;
      return test.infeasible(T, start, cut, rounds);
    });
  // The assignment search, from the best bound so far, within a fixed number of placements in all (each
  // test a share of it), so that it costs at most a few tens of milliseconds whatever the cell; cells of
  // more tasks than its depth-first search should recurse through are left out.
  AssignmentTest assignment(p, head, tail, agent_free);
  if (assignment.size() <= 2000) {
    std::size_t budget = 400'000;
    b.assignment_load =
        raise(std::max({known, b.weighted_load, b.energetic, b.one_machine}), horizon, [&](Time T) {
          if (budget == 0) return false;
          const std::size_t limit = std::min<std::size_t>(budget, 40'000);
          const std::size_t before = budget;
          const bool proven = assignment.infeasible(T, limit);
          budget = before - std::min(before, assignment.nodes());
          return proven;
        });
  }
  return b;
}

}  // namespace mend::schedule::detail
