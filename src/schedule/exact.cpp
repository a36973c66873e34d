#include "exact.hpp"

#include <algorithm>

namespace mend::schedule::detail {
namespace {

struct Busy {
  Time from;
  Time to;
  std::uint32_t child;  // for group timelines: the child of the independent node the job belongs to
  std::uint32_t agent;  // for group timelines: who does the job
};

struct Candidate {
  Time start;
  std::uint32_t job;
  std::uint32_t option;
};

class BranchAndBound {
 public:
  BranchAndBound(const Problem& p, const std::vector<Time>& tail, Time bound, Time incumbent,
                 const std::function<void(const Decoded&)>& improved, const std::function<bool()>& stop)
      : p_(p), tail_(tail), bound_(bound), best_(incumbent), improved_(improved), stop_(stop),
        rank_(p.jobs.size(), 0), placed_(p.jobs.size(), false), waiting_(p.jobs.size(), 0), start_(p.jobs.size(), 0),
        end_(p.jobs.size(), 0), agent_(p.jobs.size(), no_job), head_(p.jobs.size(), 0), agent_busy_(p.agent_count),
        windows_of_(p.agent_count, 0), group_busy_(p.group_count), single_work_(p.agent_count, 0),
        useful_(p.agent_count, false) {
    for (std::size_t i = 0; i < p.topo.size(); ++i) rank_[p.topo[i]] = static_cast<std::uint32_t>(i);
    // Windows first on each agent's list (the load bounds skip them: they may reach past the end).
    for (const auto& w : p.windows) {
      agent_busy_[w.agent].push_back({w.from, w.until, 0, w.agent});
      ++windows_of_[w.agent];
    }
    root_makespan_ = p.now;
    for (std::uint32_t j = 0; j < p.jobs.size(); ++j) {
      const Job& job = p.jobs[j];
      if (job.kind != JobKind::fixed) continue;
      end_[j] = job.fixed_end;
      start_[j] = job.fixed_start;
      agent_[j] = job.fixed_agent;
      if (!job.occupies) continue;
      root_makespan_ = std::max(root_makespan_, job.fixed_end);
      agent_busy_[job.fixed_agent].push_back({job.fixed_start, job.fixed_end, 0, job.fixed_agent});
      for (const auto& m : job.groups)
        group_busy_[m.group].push_back({job.fixed_start, job.fixed_end, m.child, job.fixed_agent});
    }
    for (auto j : p.topo) {
      const Job& job = p.jobs[j];
      if (job.kind == JobKind::fixed || job.blocked) continue;
      if (job.kind == JobKind::task) tasks_.push_back(j);
      for (auto q : job.pred)
        if (p.jobs[q].kind != JobKind::fixed) ++waiting_[j];
    }
    chains_within_children();
    // Milestones with nothing left before them pass at once.
    for (auto j : p.topo) {
      const Job& job = p.jobs[j];
      if (job.kind == JobKind::milestone && !job.blocked && waiting_[j] == 0 && !placed_[j]) pass_milestone(j);
    }
  }

  ExactOutcome run() {
    candidates_.resize(tasks_.size() + 1);
    if (!tasks_.empty() && best_ > bound_) dfs(p_.now, -1, root_makespan_, 0);
    return {.complete = !aborted_, .nodes = nodes_};
  }

 private:
  void dfs(Time last_start, std::int64_t last_rank, Time makespan, std::size_t depth) {
    if (++nodes_ % 256 == 0 && stop_()) aborted_ = true;
    if (aborted_ || met_bound_) return;
    if (depth == tasks_.size()) {
      record(makespan);
      return;
    }
    if (lower_bound(last_start, makespan) >= best_) return;
    auto& candidates = candidates_[depth];
    candidates.clear();
    for (auto j : tasks_) {
      if (placed_[j] || waiting_[j] != 0) continue;
      const Job& job = p_.jobs[j];
      const Time ready = earliest_by_predecessors(j);
      const Time after = tail_[j] - job.min_duration();
      bool placeable = false;  // on some branch below
      for (std::uint32_t k = 0; k < job.options.size(); ++k) {
        const Time s = earliest(j, job.options[k], ready);
        // Not canonical: this schedule is reached through the list that places this job earlier. A slot
        // that ends by last_start stays free and first for good (later jobs start after it), so the job
        // could never be placed canonically on this option; one reaching past it may still be taken.
        if (s < last_start || (s == last_start && static_cast<std::int64_t>(rank_[j]) < last_rank)) {
          placeable = placeable || s + job.options[k].duration > last_start;
          continue;
        }
        placeable = true;
        if (s + job.options[k].duration + after >= best_) continue;
        candidates.push_back({s, j, k});
      }
      if (!placeable) return;  // no complete schedule below this node
    }
    // Earliest starts first (they keep the most lists canonical), then the longest tail.
    std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
      if (a.start != b.start) return a.start < b.start;
      if (tail_[a.job] != tail_[b.job]) return tail_[a.job] > tail_[b.job];
      return rank_[a.job] < rank_[b.job];
    });
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const Candidate cand = candidates[c];  // a copy: deeper levels reuse other buffers, not this one
      const Option& o = p_.jobs[cand.job].options[cand.option];
      const std::size_t trail = trail_.size();
      place(cand.job, o, cand.start);
      dfs(cand.start, rank_[cand.job], std::max(makespan, cand.start + o.duration), depth + 1);
      unplace(cand.job, o, trail);
      if (aborted_ || met_bound_) return;
    }
  }

  // Every job left starts at or after `last_start` (canonical order) and after its predecessors.
  Time lower_bound(Time last_start, Time makespan) {
    const Time t = std::max(last_start, p_.now);
    Time lb = makespan;
    for (auto j : p_.topo) {
      const Job& job = p_.jobs[j];
      if (job.kind == JobKind::fixed || job.blocked || placed_[j]) continue;
      Time head = job.kind == JobKind::task ? std::max(job.release, t) : job.release;
      for (auto q : job.pred) {
        const Job& pred = p_.jobs[q];
        const bool known = pred.kind == JobKind::fixed || placed_[q];
        head = std::max(head, known ? end_[q] : head_[q] + (pred.kind == JobKind::task ? pred.min_duration() : 0));
      }
      head_[j] = head;
      if (job.kind == JobKind::task) lb = std::max(lb, head + tail_[j]);
    }
    if (lb >= best_) return lb;
    // Loads from t on: an agent's booked time after t plus the work only it can do; and all booked
    // time plus every task's shortest duration spread over the agents that can take any of them.
    std::fill(single_work_.begin(), single_work_.end(), 0);
    std::fill(useful_.begin(), useful_.end(), false);
    Time min_work = 0;
    for (auto j : tasks_) {
      if (placed_[j]) continue;
      const Job& job = p_.jobs[j];
      min_work += job.min_duration();
      if (job.options.size() == 1) single_work_[job.options.front().agent] += job.options.front().duration;
      for (const auto& o : job.options) useful_[o.agent] = true;
    }
    Time booked_total = 0;
    Time useful_count = 0;
    for (std::size_t a = 0; a < p_.agent_count; ++a) {
      if (!useful_[a]) continue;
      Time booked = 0;
      const auto& busy = agent_busy_[a];
      for (std::size_t k = windows_of_[a]; k < busy.size(); ++k)
        booked += std::max<Time>(0, busy[k].to - std::max(busy[k].from, t));
      if (single_work_[a] > 0) lb = std::max(lb, t + booked + single_work_[a]);
      booked_total += booked;
      ++useful_count;
    }
    if (useful_count > 0) lb = std::max(lb, t + (booked_total + min_work + useful_count - 1) / useful_count);
    if (lb >= best_) return lb;
    // Independent nodes: their children are busy at disjoint times. A child is busy at least as long as
    // its longest chain left; as its longest booking after t; as any agent's booked time in it after t
    // plus the work in it only that agent can do; and as all of that work spread over every agent.
    const std::size_t agents = p_.agent_count;
    std::fill(occupied_.begin(), occupied_.end(), 0);
    std::fill(child_work_.begin(), child_work_.end(), 0);
    std::fill(child_agent_work_.begin(), child_agent_work_.end(), 0);
    for (auto j : tasks_) {
      if (placed_[j]) continue;
      const Job& job = p_.jobs[j];
      for (std::size_t k = 0; k < job.groups.size(); ++k) {
        const std::size_t slot = child_slot_[job.groups[k].group] + job.groups[k].child;
        occupied_[slot] = std::max(occupied_[slot], chain_[j][k]);
        child_work_[slot] += job.min_duration();
        if (job.options.size() == 1) child_agent_work_[slot * agents + job.options.front().agent] += job.min_duration();
      }
    }
    for (std::size_t g = 0; g < p_.group_count; ++g) {
      for (const auto& b : group_busy_[g]) {
        if (b.to <= t) continue;
        const std::size_t slot = child_slot_[g] + b.child;
        const Time booked = b.to - std::max(b.from, t);
        occupied_[slot] = std::max(occupied_[slot], booked);
        child_work_[slot] += booked;
        child_agent_work_[slot * agents + b.agent] += booked;
      }
      Time sum = 0;
      for (std::size_t c = child_slot_[g]; c < child_slot_[g + 1]; ++c) {
        const auto spread = static_cast<Time>(agents);
        Time busy = std::max(occupied_[c], (child_work_[c] + spread - 1) / spread);
        for (std::size_t a = 0; a < agents; ++a) busy = std::max(busy, child_agent_work_[c * agents + a]);
        sum += busy;
      }
      lb = std::max(lb, t + sum);
    }
    return lb;
  }

  // chain_[j][k]: the longest chain of jobs from j (its shortest duration included) that stays inside
  // j's k-th independent child. A milestone counts as inside a child when all its neighbours are.
  void chains_within_children() {
    child_slot_.assign(p_.group_count + 1, 0);
    for (const auto& job : p_.jobs)
      for (const auto& m : job.groups)
        child_slot_[m.group + 1] = std::max(child_slot_[m.group + 1], std::size_t{m.child} + 1);
    for (std::size_t g = 0; g < p_.group_count; ++g) child_slot_[g + 1] += child_slot_[g];
    occupied_.assign(child_slot_.back(), 0);
    child_work_.assign(child_slot_.back(), 0);
    child_agent_work_.assign(child_slot_.back() * p_.agent_count, 0);
    std::vector<std::vector<Membership>> inside(p_.jobs.size());
    for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
      const Job& job = p_.jobs[j];
      if (job.kind != JobKind::milestone) {
        inside[j] = job.groups;
        continue;
      }
      bool first = true;
      for (const auto* side : {&job.pred, &job.succ})
        for (auto q : *side) {
          if (first) inside[j] = p_.jobs[q].groups;
          first = false;
          std::erase_if(inside[j], [&](const Membership& m) {
            return std::none_of(p_.jobs[q].groups.begin(), p_.jobs[q].groups.end(), [&](const Membership& n) {
              return n.group == m.group && n.child == m.child;
            });
          });
        }
    }
    std::vector<std::vector<Time>> chain(p_.jobs.size());
    for (auto it = p_.topo.rbegin(); it != p_.topo.rend(); ++it) {
      const Job& job = p_.jobs[*it];
      const Time own = job.kind == JobKind::task ? job.min_duration() : 0;
      chain[*it].assign(inside[*it].size(), own);
      for (std::size_t k = 0; k < inside[*it].size(); ++k)
        for (auto s : job.succ) {
          if (p_.jobs[s].blocked) continue;
          for (std::size_t l = 0; l < inside[s].size(); ++l)
            if (inside[s][l].group == inside[*it][k].group && inside[s][l].child == inside[*it][k].child)
              chain[*it][k] = std::max(chain[*it][k], own + chain[s][l]);
        }
    }
    // Tasks keep their own membership order, so chain_[j][k] matches p_.jobs[j].groups[k].
    chain_ = std::move(chain);
  }

  Time earliest_by_predecessors(std::uint32_t j) const {
    Time s = p_.jobs[j].release;
    for (auto q : p_.jobs[j].pred) s = std::max(s, end_[q]);
    return s;
  }

  // The earliest start >= ready where the job on this option overlaps nothing of its agent and nothing
  // of another child of each independent node it belongs to (the decoder's rule, over plain lists).
  Time earliest(std::uint32_t j, const Option& o, Time ready) const {
    const Job& job = p_.jobs[j];
    Time s = ready;
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& b : agent_busy_[o.agent])
        if (b.from < s + o.duration && s < b.to) {
          s = b.to;
          moved = true;
        }
      for (const auto& m : job.groups)
        for (const auto& b : group_busy_[m.group])
          if (b.child != m.child && b.from < s + o.duration && s < b.to) {
            s = b.to;
            moved = true;
          }
    }
    return s;
  }

  void place(std::uint32_t j, const Option& o, Time s) {
    placed_[j] = true;
    start_[j] = s;
    end_[j] = s + o.duration;
    agent_[j] = o.agent;
    agent_busy_[o.agent].push_back({s, end_[j], 0, o.agent});
    for (const auto& m : p_.jobs[j].groups) group_busy_[m.group].push_back({s, end_[j], m.child, o.agent});
    count_off(j);
  }

  // Placements are undone last-in first-out, so each timeline's newest entry is this job's.
  void unplace(std::uint32_t j, const Option& o, std::size_t trail) {
    while (trail_.size() > trail) {
      const auto m = trail_.back();
      trail_.pop_back();
      count_back(m);
      placed_[m] = false;
    }
    count_back(j);
    agent_busy_[o.agent].pop_back();
    for (const auto& m : p_.jobs[j].groups) group_busy_[m.group].pop_back();
    placed_[j] = false;
  }

  // j's end is known: its successors wait for one job less; milestones among them pass at once.
  void count_off(std::uint32_t j) {
    for (auto s : p_.jobs[j].succ) {
      if (p_.jobs[s].blocked) continue;
      if (--waiting_[s] == 0 && p_.jobs[s].kind == JobKind::milestone) {
        pass_milestone(s);
        trail_.push_back(s);
      }
    }
  }
  void count_back(std::uint32_t j) {
    for (auto s : p_.jobs[j].succ)
      if (!p_.jobs[s].blocked) ++waiting_[s];
  }
  void pass_milestone(std::uint32_t m) {
    placed_[m] = true;
    start_[m] = end_[m] = earliest_by_predecessors(m);
    count_off(m);
  }

  void record(Time makespan) {
    best_ = makespan;
    Decoded d;
    d.start = start_;
    d.agent = agent_;
    d.makespan = makespan;
    improved_(d);
    met_bound_ = best_ <= bound_;
  }

  const Problem& p_;
  const std::vector<Time>& tail_;
  Time bound_;
  Time best_;
  const std::function<void(const Decoded&)>& improved_;
  const std::function<bool()>& stop_;
  std::vector<std::uint32_t> rank_;
  std::vector<std::uint32_t> tasks_;  // the tasks to place, in topological order
  std::vector<bool> placed_;          // tasks and milestones placed on the current branch
  std::vector<std::uint32_t> waiting_;
  std::vector<Time> start_, end_;
  std::vector<std::uint32_t> agent_;
  std::vector<Time> head_;  // lower_bound's scratch: earliest start of each job left
  std::vector<std::vector<Busy>> agent_busy_;
  std::vector<std::size_t> windows_of_;  // per agent: how many entries at the front are windows
  std::vector<std::vector<Busy>> group_busy_;
  std::vector<std::uint32_t> trail_;  // milestones passed, to undo
  std::vector<std::vector<Candidate>> candidates_;  // one buffer per depth
  std::vector<std::vector<Time>> chain_;  // see chains_within_children
  std::vector<std::size_t> child_slot_;   // group g's children are occupied_[child_slot_[g] ..]
  std::vector<Time> occupied_;            // lower_bound's scratch, per independent child: longest chain
  std::vector<Time> child_work_;          // ... all work left and booked
  std::vector<Time> child_agent_work_;    // ... per agent: booked and only-this-agent work (child x agent)
  std::vector<Time> single_work_;
  std::vector<bool> useful_;
  Time root_makespan_ = 0;
  std::uint64_t nodes_ = 0;
  bool aborted_ = false;
  bool met_bound_ = false;
};

}  // namespace

ExactOutcome exact_search(const Problem& problem, const std::vector<Time>& tail, Time bound, Time incumbent,
                          const std::function<void(const Decoded&)>& improved, const std::function<bool()>& stop) {
  return BranchAndBound(problem, tail, bound, incumbent, improved, stop).run();
}

}  // namespace mend::schedule::detail
