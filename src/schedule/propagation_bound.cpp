// The destructive bound: a trial makespan T is refuted when constraint propagation, with shaving of
// the agent choices, finds that no schedule ends by T; the bound is then T + 1. Propagation keeps for
// every job an earliest start and a latest end and, for tasks, the agents still possible, and applies
// until nothing changes:
//   - precedence (forwards and backwards, over the shortest duration still possible);
//   - an agent is dropped for a task when it cannot run the task inside its [earliest start, latest end];
//   - each agent is a one-machine resource for the tasks left with it alone (with running tasks and
//     unavailability as fixed blocks), and the single-task children of an independent node form one
//     too: overload checking and edge finding on each;
//   - shaving: a task's agent is dropped when choosing it alone leads propagation to a contradiction.
// Each rule removes only what no schedule ending by T can use, so a contradiction proves the trial
// impossible. docs/scheduler.md ("Flexible cells") gives the argument for each rule.
#include "problem.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>

namespace mend::schedule::detail {
namespace {

// One activity on a one-machine resource.
struct Activity {
  Time est;
  Time lct;
  Time duration;
  std::uint32_t job;  // no_job: an immovable block (a running task, an unavailability)
};

// Overload checking and edge finding on one resource (O(n^3), n is small here). Raises the earliest
// starts of movable activities; false when the activities cannot all fit.
bool edge_find(std::vector<Activity>& acts) {
  const std::size_t n = acts.size();
  if (n < 2) return true;
  std::vector<std::size_t> by_est(n);
  std::iota(by_est.begin(), by_est.end(), std::size_t{0});
  std::sort(by_est.begin(), by_est.end(), [&](std::size_t a, std::size_t b) { return acts[a].est > acts[b].est; });
  std::vector<Time> work(n), completion(n);  // per position in by_est, for the window ending at lct_k
  // Raises are collected and applied at the end: the sets below are read off the order of the
  // earliest starts as they were.
  std::vector<Time> raised(n);
  for (std::size_t i = 0; i < n; ++i) raised[i] = acts[i].est;
  for (std::size_t k = 0; k < n; ++k) {
    const Time end = acts[k].lct;
    // Omega(position) = the activities at or before the position (est >= its est) that end by `end`.
    Time sum = 0;
    Time ect = std::numeric_limits<Time>::min();
    for (std::size_t pos = 0; pos < n; ++pos) {
      const auto& a = acts[by_est[pos]];
      if (a.lct <= end) {
        sum += a.duration;
        ect = std::max(ect, a.est + sum);
        if (ect > end) return false;  // overload: they cannot all run in [est, end]
      }
      work[pos] = sum;
      completion[pos] = ect;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = acts[i];
      if (a.lct <= end) continue;
      // If Omega and i do not fit before `end`, i follows all of Omega: it starts after Omega's
      // earliest completion.
      for (std::size_t pos = 0; pos < n; ++pos) {
        if (work[pos] == 0) continue;
        const Time from = std::min(a.est, acts[by_est[pos]].est);
        if (from + work[pos] + a.duration > end) raised[i] = std::max(raised[i], completion[pos]);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    auto& a = acts[i];
    if (raised[i] == a.est) continue;
    if (a.job == no_job) return false;  // a fixed block cannot move
    a.est = raised[i];
  }
  return true;
}

class Propagator {
 public:
  // stop() is polled once per task shaved; once it returns true, shaving stops (nothing is refuted
  // that was not proven).
  Propagator(const Problem& p, const std::function<bool()>& stop) : p_(p), stop_(stop) {
    offset_.assign(p.jobs.size() + 1, 0);
    for (std::size_t j = 0; j < p.jobs.size(); ++j) offset_[j + 1] = offset_[j] + p.jobs[j].options.size();
    // The single-task children of each independent node: count the jobs in each child.
    std::vector<std::vector<std::uint32_t>> members;
    std::vector<std::size_t> first_child(p.group_count + 1, 0);
    for (const auto& job : p.jobs)
      for (const auto& m : job.groups) first_child[m.group + 1] = std::max<std::size_t>(first_child[m.group + 1], m.child + 1);
    for (std::size_t g = 0; g < p.group_count; ++g) first_child[g + 1] += first_child[g];
    members.resize(first_child.back());
    for (std::uint32_t j = 0; j < p.jobs.size(); ++j) {
      const Job& job = p.jobs[j];
      if (job.blocked || job.kind == JobKind::milestone) continue;
      if (job.kind == JobKind::fixed && !job.occupies) continue;
      for (const auto& m : job.groups) members[first_child[m.group] + m.child].push_back(j);
    }
    groups_.resize(p.group_count);
    for (std::size_t g = 0; g < p.group_count; ++g)
      for (std::size_t c = first_child[g]; c < first_child[g + 1]; ++c)
        if (members[c].size() == 1) groups_[g].push_back(members[c].front());
  }

  struct State {
    Time makespan = 0;  // the trial
    std::vector<Time> est, lct;
    std::vector<char> viable;  // per job option (offset_)
  };

  // Domains for makespan T; false when they are already empty.
  bool initial(Time T, State& s) const {
    const std::size_t n = p_.jobs.size();
    s.est.assign(n, 0);
    s.makespan = T;
    s.lct.assign(n, T);
    s.viable.assign(offset_.back(), 1);
    for (std::uint32_t j = 0; j < n; ++j) {
      const Job& job = p_.jobs[j];
      if (job.kind == JobKind::fixed) {
        s.est[j] = job.fixed_start;
        s.lct[j] = std::max(T, job.fixed_end);  // done work may end before now; running work must end by T
        if (job.occupies && job.fixed_end > T) return false;
      } else {
        s.est[j] = std::max(job.release, p_.now);
      }
    }
    return true;
  }

  // Applies the rules until nothing changes; false on a contradiction.
  bool propagate(State& s) const {
    for (int guard = 0; guard < 1000; ++guard) {
      bool changed = false;
      if (!precedence(s, changed) || !options(s, changed) || !resources(s, changed)) return false;
      if (!changed) return true;
    }
    return true;
  }

  // Shaving: drops every agent choice, and every part of a task's time window at its edges, that
  // alone leads to a contradiction; false when the state itself does.
  bool shave(State& s) const {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
        const Job& job = p_.jobs[j];
        if (job.kind != JobKind::task || job.blocked) continue;
        if (stop_()) return true;
        for (std::size_t k = 0; k < job.options.size() && viable_count(s, j) > 1; ++k) {
          if (!s.viable[offset_[j] + k]) continue;
          State trial = s;
          for (std::size_t l = 0; l < job.options.size(); ++l) trial.viable[offset_[j] + l] = l == k;
          if (propagate(trial)) continue;
          s.viable[offset_[j] + k] = 0;
          changed = true;
          if (!propagate(s)) return false;
        }
        const Time longest = longest_duration(s, j);
        // The largest d such that starting before est + d is refuted (then est rises by d), found by
        // bisection; likewise for ending after lct - d.
        for (const bool early : {true, false}) {
          Time refuted = 0, open = s.lct[j] - s.est[j] - duration(s, j) + 1;  // open: not refuted
          while (open - refuted > 1) {
            const Time d = refuted + (open - refuted) / 2;
            State trial = s;
            if (early) trial.lct[j] = std::min(trial.lct[j], s.est[j] + d - 1 + longest);
            else trial.est[j] = std::max(trial.est[j], s.lct[j] - d + 1 - longest);
            (propagate(trial) ? open : refuted) = d;
          }
          if (refuted == 0) continue;
          if (early) s.est[j] += refuted;
          else s.lct[j] -= refuted;
          changed = true;
          if (!propagate(s)) return false;
        }
      }
    }
    return true;
  }

 private:
  std::size_t viable_count(const State& s, std::uint32_t j) const {
    return static_cast<std::size_t>(std::count(s.viable.begin() + offset_[j], s.viable.begin() + offset_[j + 1], 1));
  }

  Time longest_duration(const State& s, std::uint32_t j) const {
    const Job& job = p_.jobs[j];
    Time d = 0;
    for (std::size_t k = 0; k < job.options.size(); ++k)
      if (s.viable[offset_[j] + k]) d = std::max(d, job.options[k].duration);
    return d;
  }

  // The shortest duration the job can still take.
  Time duration(const State& s, std::uint32_t j) const {
    const Job& job = p_.jobs[j];
    if (job.kind == JobKind::fixed) return job.fixed_end - job.fixed_start;
    if (job.kind == JobKind::milestone) return 0;
    Time d = time_infinity;
    for (std::size_t k = 0; k < job.options.size(); ++k)
      if (s.viable[offset_[j] + k]) d = std::min(d, job.options[k].duration);
    return d;
  }

  bool precedence(State& s, bool& changed) const {
    // Running and done tasks keep their given times; their ends bound their successors' starts.
    for (auto j : p_.topo) {
      const Job& job = p_.jobs[j];
      if (job.blocked || job.kind == JobKind::fixed) continue;
      for (auto q : job.pred) {
        if (p_.jobs[q].blocked) continue;
        const Time ready = s.est[q] + duration(s, q);
        if (ready > s.est[j]) {
          s.est[j] = ready;
          changed = true;
        }
      }
    }
    for (auto it = p_.topo.rbegin(); it != p_.topo.rend(); ++it) {
      const auto j = *it;
      const Job& job = p_.jobs[j];
      if (job.blocked || job.kind == JobKind::fixed) continue;
      for (auto q : job.succ) {
        if (p_.jobs[q].blocked) continue;
        const Time latest = s.lct[q] - duration(s, q);
        if (latest < s.lct[j]) {
          s.lct[j] = latest;
          changed = true;
        }
      }
      if (job.kind == JobKind::milestone && s.est[j] > s.lct[j]) return false;  // tasks: options() sees it
    }
    return true;
  }

  bool options(State& s, bool& changed) const {
    for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
      const Job& job = p_.jobs[j];
      if (job.kind != JobKind::task || job.blocked) continue;
      bool any = false;
      for (std::size_t k = 0; k < job.options.size(); ++k) {
        char& v = s.viable[offset_[j] + k];
        if (v && s.est[j] + job.options[k].duration > s.lct[j]) {
          v = 0;
          changed = true;
        }
        any = any || v;
      }
      if (!any) return false;
    }
    return true;
  }

  bool resources(State& s, bool& changed) const {
    std::vector<std::vector<Activity>> agent(p_.agent_count);
    // A window counts up to T only (work after T is not in question; an agent away for good has an
    // unbounded one).
    const Time T = s.makespan;
    for (const auto& w : p_.windows) {
      const Time from = std::max(w.from, p_.now), until = std::min(w.until, T);
      if (until > from) agent[w.agent].push_back({from, until, until - from, no_job});
    }
    for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
      const Job& job = p_.jobs[j];
      if (job.blocked) continue;
      if (job.kind == JobKind::fixed && job.occupies) {
        agent[job.fixed_agent].push_back({job.fixed_start, job.fixed_end, job.fixed_end - job.fixed_start, no_job});
      } else if (job.kind == JobKind::task && viable_count(s, j) == 1) {
        for (std::size_t k = 0; k < job.options.size(); ++k)
          if (s.viable[offset_[j] + k]) agent[job.options[k].agent].push_back({s.est[j], s.lct[j], job.options[k].duration, j});
      }
    }
    for (const auto& members : groups_) {
      std::vector<Activity> acts;
      for (auto j : members) {
        const Job& job = p_.jobs[j];
        if (job.kind == JobKind::fixed) acts.push_back({job.fixed_start, job.fixed_end, job.fixed_end - job.fixed_start, no_job});
        else acts.push_back({s.est[j], s.lct[j], duration(s, j), j});
      }
      agent.push_back(std::move(acts));
    }
    for (auto& acts : agent) {
      if (!run_both_ways(acts, s, changed)) return false;
    }
    return true;
  }

  // Edge finding raises earliest starts; on the mirrored activities it lowers latest ends.
  bool run_both_ways(std::vector<Activity>& acts, State& s, bool& changed) const {
    if (acts.size() < 2) return true;
    if (!edge_find(acts)) return false;
    std::vector<Activity> mirrored;
    for (const auto& a : acts) mirrored.push_back({-a.lct, -a.est, a.duration, a.job});
    if (!edge_find(mirrored)) return false;
    for (std::size_t i = 0; i < acts.size(); ++i) {
      const auto j = acts[i].job;
      if (j == no_job) continue;
      if (acts[i].est > s.est[j]) {
        s.est[j] = acts[i].est;
        changed = true;
      }
      if (-mirrored[i].est < s.lct[j]) {
        s.lct[j] = -mirrored[i].est;
        changed = true;
      }
    }
    return true;
  }

  const Problem& p_;
  const std::function<bool()>& stop_;
  std::vector<std::size_t> offset_;                 // job j's options are viable[offset_[j] ..]
  std::vector<std::vector<std::uint32_t>> groups_;  // per independent node: its single-job children
};

}  // namespace

Time propagation_bound(const Problem& p, Time from, Time below, const std::function<bool()>& stop) {
  if (from >= below) return from;
  const Propagator propagator(p, stop);
  const auto refuted = [&](Time T) {
    Propagator::State s;
    return !propagator.initial(T, s) || !propagator.propagate(s) || !propagator.shave(s);
  };
  // A refuted T proves every shorter makespan impossible as well. Trials near the known bound are
  // refuted fast and ones that are not refuted are slow, so the trials climb from the bound in
  // doubling steps, then bisect the last step.
  Time lo = from - 1;     // refuted (or below the known bound)
  Time hi = below;        // not refuted (a schedule of this makespan exists)
  for (Time step = 1; hi == below && !stop(); step *= 2) {
    const Time trial = std::min(lo + step, below - 1);
    if (refuted(trial)) {
      lo = trial;
      if (trial == below - 1) return below;
    } else {
      hi = trial;
    }
  }
  while (hi - lo > 1 && !stop()) {
    const Time mid = lo + (hi - lo) / 2;
    (refuted(mid) ? lo : hi) = mid;  // a trial cut short by stop() refutes nothing
  }
  return std::max(from, lo + 1);
}

}  // namespace mend::schedule::detail
