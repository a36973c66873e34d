#include "tabu.hpp"

#include <algorithm>
#include <numeric>

namespace mend::schedule::detail {

TabuWalk::TabuWalk(const Problem& problem)
    : p_(problem), jobs_(problem.jobs.size()), active_(jobs_, false), pred_(jobs_), succ_(jobs_),
      release_(jobs_, 0), agent_free_(problem.agent_count, problem.now), windows_of_(problem.agent_count),
      agent_(jobs_, no_job), length_(jobs_, 0), prev_(jobs_, no_job), next_(jobs_, no_job),
      first_(problem.agent_count, no_job), dag_pred_count_(jobs_, 0), dag_succ_count_(jobs_, 0) {
  for (const auto& w : problem.windows) windows_of_[w.agent].push_back(w);
  floor_ = problem.now;
  for (std::uint32_t j = 0; j < jobs_; ++j) {
    const Job& job = problem.jobs[j];
    active_[j] = job.kind != JobKind::fixed && !job.blocked;
    if (job.kind == JobKind::fixed && job.occupies) {
      floor_ = std::max(floor_, job.fixed_end);
      agent_free_[job.fixed_agent] = std::max(agent_free_[job.fixed_agent], job.fixed_end);
    }
  }
  for (std::uint32_t j = 0; j < jobs_; ++j) {
    if (!active_[j]) continue;
    const Job& job = problem.jobs[j];
    release_[j] = job.release;
    for (auto q : job.pred) {
      if (problem.jobs[q].kind == JobKind::fixed) release_[j] = std::max(release_[j], problem.jobs[q].fixed_end);
      else if (active_[q]) {
        pred_[j].push_back(q);
        succ_[q].push_back(j);
      }
    }
    // A running task holds its independent nodes: tasks of the other children wait for its end.
    for (const auto& m : job.groups)
      for (const auto& other : problem.jobs)
        if (other.kind == JobKind::fixed && other.occupies)
          for (const auto& o : other.groups)
            if (o.group == m.group && o.child != m.child) release_[j] = std::max(release_[j], other.fixed_end);
  }
  // A milestone between few jobs becomes direct arcs (a job shop's chain of operations: one arc instead
  // of a node and two): fewer nodes in every evaluation.
  for (auto m : problem.topo) {
    if (!active_[m] || problem.jobs[m].kind != JobKind::milestone) continue;
    const auto before = pred_[m];
    const auto after = succ_[m];
    if (before.size() * after.size() > before.size() + after.size()) continue;
    for (auto u : before) std::erase(succ_[u], m);
    for (auto w : after) {
      std::erase(pred_[w], m);
      release_[w] = std::max(release_[w], release_[m]);
    }
    for (auto u : before)
      for (auto w : after) {
        succ_[u].push_back(w);
        pred_[w].push_back(u);
      }
    pred_[m].clear();
    succ_[m].clear();
    active_[m] = false;
    contracted_.push_back(m);
  }
  for (std::uint32_t j = 0; j < jobs_; ++j) {
    dag_pred_count_[j] = pred_[j].size();
    dag_succ_count_[j] = succ_[j].size();
  }
}

Time TabuWalk::duration_on(std::uint32_t v, std::uint32_t agent) const {
  for (const auto& o : p_.jobs[v].options)
    if (o.agent == agent) return o.duration;
  return 0;
}

template <typename F>
void TabuWalk::each_pred(std::uint32_t v, F&& f) const {
  for (auto u : pred_[v]) f(u);
  if (v < jobs_ && prev_[v] != no_job) f(prev_[v]);
}

template <typename F>
void TabuWalk::each_succ(std::uint32_t v, F&& f) const {
  for (auto s : succ_[v]) f(s);
  if (v < jobs_ && next_[v] != no_job) f(next_[v]);
}

bool TabuWalk::reset(const Decoded& from) {
  // Drop the previous runs.
  pred_.resize(jobs_);
  succ_.resize(jobs_);
  for (std::uint32_t j = 0; j < jobs_; ++j) {
    pred_[j].resize(dag_pred_count_[j]);
    succ_[j].resize(dag_succ_count_[j]);
  }
  std::vector<std::uint32_t> rank(jobs_, 0);
  for (std::size_t i = 0; i < p_.topo.size(); ++i) rank[p_.topo[i]] = static_cast<std::uint32_t>(i);
  std::vector<std::uint32_t> tasks;
  for (std::uint32_t j = 0; j < jobs_; ++j) {
    prev_[j] = next_[j] = no_job;
    if (!active_[j] || p_.jobs[j].kind != JobKind::task) continue;
    agent_[j] = from.agent[j];
    length_[j] = duration_on(j, agent_[j]);
    tasks.push_back(j);
  }
  auto by_start = [&](std::uint32_t a, std::uint32_t b) {
    const Time ea = from.start[a] + length_[a];
    const Time eb = from.start[b] + length_[b];
    if (from.start[a] != from.start[b]) return from.start[a] < from.start[b];
    return ea != eb ? ea < eb : rank[a] < rank[b];
  };
  std::sort(tasks.begin(), tasks.end(), by_start);
  std::fill(first_.begin(), first_.end(), no_job);
  std::vector<std::uint32_t> last(p_.agent_count, no_job);
  for (auto j : tasks) {
    const auto a = agent_[j];
    if (last[a] == no_job) first_[a] = j;
    else {
      next_[last[a]] = j;
      prev_[j] = last[a];
    }
    last[a] = j;
  }
  // Each independent node's runs, in the order of the schedule: a run node after each run.
  std::vector<std::vector<std::uint32_t>> members(p_.group_count);
  std::vector<std::vector<std::uint32_t>> child(p_.group_count);
  for (auto j : tasks)
    for (const auto& m : p_.jobs[j].groups) {
      members[m.group].push_back(j);
      child[m.group].push_back(m.child);
    }
  for (std::size_t g = 0; g < p_.group_count; ++g) {
    const auto& list = members[g];
    std::size_t run_start = 0;
    std::uint32_t before = no_job;  // the run node after the previous run
    for (std::size_t k = 0; k <= list.size(); ++k) {
      if (k < list.size() && child[g][k] == child[g][run_start]) continue;
      // list[run_start, k) is one run.
      const bool more = k < list.size();
      const auto after = more ? static_cast<std::uint32_t>(pred_.size()) : no_job;
      if (more) {
        pred_.emplace_back();
        succ_.emplace_back();
      }
      for (std::size_t i = run_start; i < k; ++i) {
        const auto j = list[i];
        if (before != no_job) {
          pred_[j].push_back(before);
          succ_[before].push_back(j);
        }
        if (more) {
          succ_[j].push_back(after);
          pred_[after].push_back(j);
        }
      }
      before = after;
      run_start = k;
    }
  }
  const std::size_t nodes = pred_.size();
  head_.assign(nodes, 0);
  tail_.assign(nodes, 0);
  indegree_.assign(nodes, 0);
  tabu_.clear();
  moves_ = 0;
  stale_ = 0;
  if (!order()) return false;
  heads();
  own_best_ = makespan_;
  return true;
}

bool TabuWalk::order() {
  const std::size_t nodes = pred_.size();
  topo_.clear();
  for (std::uint32_t v = 0; v < nodes; ++v) {
    if (v < jobs_ && !active_[v]) continue;
    std::uint32_t count = 0;
    each_pred(v, [&](std::uint32_t) { ++count; });
    indegree_[v] = count;
    if (count == 0) topo_.push_back(v);
  }
  for (std::size_t at = 0; at < topo_.size(); ++at)
    each_succ(topo_[at], [&](std::uint32_t s) {
      if (--indegree_[s] == 0) topo_.push_back(s);
    });
  std::size_t expected = pred_.size() - jobs_;
  for (std::uint32_t j = 0; j < jobs_; ++j) expected += active_[j];
  return topo_.size() == expected;
}

Time TabuWalk::place(std::uint32_t v, Time ready) const {
  const auto& windows = windows_of_[agent_[v]];
  Time s = ready;
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto& w : windows)
      if (w.from < s + length_[v] && s < w.until) {
        s = w.until;
        moved = true;
      }
  }
  return s;
}

void TabuWalk::heads() {
  makespan_ = floor_;
  for (auto v : topo_) {
    Time ready = v < jobs_ ? release_[v] : 0;
    each_pred(v, [&](std::uint32_t u) { ready = std::max(ready, head_[u] + length_[u]); });
    const bool task = v < jobs_ && p_.jobs[v].kind == JobKind::task;
    head_[v] = task ? place(v, std::max(ready, agent_free_[agent_[v]])) : ready;
    if (task) makespan_ = std::max(makespan_, head_[v] + length_[v]);
  }
}

void TabuWalk::tails() {
  for (auto it = topo_.rbegin(); it != topo_.rend(); ++it) {
    Time after = 0;
    each_succ(*it, [&](std::uint32_t s) { after = std::max(after, length_[s] + tail_[s]); });
    tail_[*it] = after;
  }
}

std::vector<std::uint32_t> TabuWalk::critical_tasks(std::mt19937_64& rng) const {
  std::vector<std::uint32_t> ends;
  for (std::uint32_t j = 0; j < jobs_; ++j)
    if (active_[j] && p_.jobs[j].kind == JobKind::task && head_[j] + length_[j] == makespan_) ends.push_back(j);
  std::vector<std::uint32_t> path;
  if (ends.empty()) return path;
  std::uint32_t x = ends[std::uniform_int_distribution<std::size_t>(0, ends.size() - 1)(rng)];
  std::vector<std::uint32_t> tight;
  for (;;) {
    if (x < jobs_ && p_.jobs[x].kind == JobKind::task) path.push_back(x);
    tight.clear();
    each_pred(x, [&](std::uint32_t u) {
      if (head_[u] + length_[u] == head_[x]) tight.push_back(u);
    });
    if (tight.empty()) break;
    // The agent's predecessor first: critical blocks are where the moves are.
    const bool on_agent = x < jobs_ && prev_[x] != no_job && head_[prev_[x]] + length_[prev_[x]] == head_[x];
    x = on_agent && std::uniform_int_distribution<int>(0, 3)(rng) > 0
            ? prev_[x]
            : tight[std::uniform_int_distribution<std::size_t>(0, tight.size() - 1)(rng)];
  }
  return path;
}

void TabuWalk::unlink(std::uint32_t v) {
  const auto a = agent_[v];
  if (prev_[v] != no_job) next_[prev_[v]] = next_[v];
  else first_[a] = next_[v];
  if (next_[v] != no_job) prev_[next_[v]] = prev_[v];
  prev_[v] = next_[v] = no_job;
}

void TabuWalk::link(std::uint32_t v, std::uint32_t agent, std::uint32_t after) {
  agent_[v] = agent;
  length_[v] = duration_on(v, agent);
  prev_[v] = after;
  next_[v] = after == no_job ? first_[agent] : next_[after];
  if (after == no_job) first_[agent] = v;
  else next_[after] = v;
  if (next_[v] != no_job) prev_[next_[v]] = v;
}

Decoded TabuWalk::decoded() const {
  Decoded d;
  d.start.assign(jobs_, 0);
  d.agent.assign(jobs_, no_job);
  for (std::uint32_t j = 0; j < jobs_; ++j) {
    const Job& job = p_.jobs[j];
    if (job.kind == JobKind::fixed) {
      d.start[j] = job.fixed_start;
      d.agent[j] = job.fixed_agent;
    } else if (active_[j]) {
      d.start[j] = head_[j];
      if (job.kind == JobKind::task) d.agent[j] = agent_[j];
    }
  }
  for (auto m : contracted_) {  // in topological order
    for (auto q : p_.jobs[m].pred)
      d.start[m] = std::max(d.start[m], p_.jobs[q].kind == JobKind::fixed ? p_.jobs[q].fixed_end
                                                                          : d.start[q] + (p_.jobs[q].kind == JobKind::task ? duration_on(q, agent_[q]) : 0));
  }
  d.makespan = makespan_;
  return d;
}

std::uint64_t TabuWalk::walk(std::uint64_t moves, std::mt19937_64& rng, Time target,
                             const std::function<void(const Decoded&)>& better) {
  const std::uint64_t agents = std::max<std::size_t>(1, p_.agent_count);
  auto key_of = [&](std::uint32_t v, std::uint32_t agent, std::uint32_t after) {
    return (static_cast<std::uint64_t>(v) * agents + agent) * (jobs_ + 1) + (after == no_job ? jobs_ : after);
  };
  std::size_t tasks = 0;
  for (std::uint32_t j = 0; j < jobs_; ++j) tasks += active_[j] && p_.jobs[j].kind == JobKind::task;
  const std::uint64_t spread = 5 + tasks / agents;
  std::uint64_t made = 0;
  for (; made < moves; ++made) {
    const auto path = critical_tasks(rng);
    tails();
    candidates_.clear();
    for (auto v : path) {
      // The task's place elsewhere, estimated with the heads and tails of the graph as it stands: the
      // longest path through the task at the new place (exact when its new neighbours do not depend on
      // where it was).
      Time job_head = release_[v];
      for (auto u : pred_[v]) job_head = std::max(job_head, head_[u] + length_[u]);
      Time job_tail = 0;
      for (auto w : succ_[v]) job_tail = std::max(job_tail, length_[w] + tail_[w]);
      for (const auto& o : p_.jobs[v].options) {
        std::uint32_t after = no_job;
        std::uint32_t before = first_[o.agent];
        for (;;) {
          if (before == v) before = next_[v];  // its own place is not a neighbour
          const bool home = o.agent == agent_[v] && after == prev_[v];
          if (!home) {
            const Time s = std::max({job_head, agent_free_[o.agent],
                                     after == no_job ? Time{0} : head_[after] + length_[after]});
            const Time t = std::max(job_tail, before == no_job ? Time{0} : length_[before] + tail_[before]);
            candidates_.push_back({s + o.duration + t, 0, v, o.agent, after});
          }
          if (before == no_job) break;
          after = before;
          before = next_[before];
        }
      }
    }
    if (candidates_.empty()) break;
    // The best estimates among the moves not tabu (or estimated better than the walk's best), ties at
    // random; each is evaluated in full and the shortest schedule taken.
    std::size_t admissible = 0;
    for (auto& m : candidates_) {
      const auto it = tabu_.find(key_of(m.job, m.agent, m.after));
      if (it != tabu_.end() && it->second > moves_ && m.key >= own_best_) continue;
      m.tie = static_cast<Time>(rng() >> 1);
      candidates_[admissible++] = m;
    }
    if (admissible == 0) {  // everything tabu: one move at random
      candidates_[0] = candidates_[std::uniform_int_distribution<std::size_t>(0, candidates_.size() - 1)(rng)];
      admissible = 1;
    }
    const std::size_t tried = std::min<std::size_t>(admissible, evaluated);
    std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(tried),
                      candidates_.begin() + static_cast<std::ptrdiff_t>(admissible),
                      [](const Candidate& x, const Candidate& y) { return x.key != y.key ? x.key < y.key : x.tie < y.tie; });
    std::size_t chosen = tried;
    Time chosen_makespan = time_infinity;
    for (std::size_t c = 0; c < tried; ++c) {
      const auto& m = candidates_[c];
      const auto home = agent_[m.job];
      const auto home_after = prev_[m.job];
      unlink(m.job);
      link(m.job, m.agent, m.after);
      if (order()) {
        heads();
        if (makespan_ < chosen_makespan) {
          chosen = c;
          chosen_makespan = makespan_;
        }
      }
      unlink(m.job);
      link(m.job, home, home_after);
    }
    if (chosen == tried) {  // every one makes a cycle
      order();
      heads();
      break;
    }
    const auto& m = candidates_[chosen];
    tabu_[key_of(m.job, agent_[m.job], prev_[m.job])] =
        moves_ + 1 + std::uniform_int_distribution<std::uint64_t>(0, spread)(rng);
    unlink(m.job);
    link(m.job, m.agent, m.after);
    order();
    heads();
    ++moves_;
    if (makespan_ < own_best_) {
      own_best_ = makespan_;
      stale_ = 0;
    } else {
      ++stale_;
    }
    if (makespan_ < target) {
      target = makespan_;
      better(decoded());
    }
  }
  return made;
}

}  // namespace mend::schedule::detail
