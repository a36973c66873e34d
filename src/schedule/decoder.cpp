#include "decoder.hpp"

#include <algorithm>
#include <queue>
#include <set>

namespace mend::schedule::detail {
namespace {
constexpr std::uint32_t agent_label = 0;
constexpr std::uint32_t query_label = no_job;
}  // namespace

Time Timeline::earliest(Time at, Time length, std::uint32_t label) const {
  Time s = at;
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](Time value, const Segment& seg) { return value < seg.to; });
  for (; it != segments_.end(); ++it) {
    if (it->from >= s + length && (length > 0 || it->from > s)) break;
    if (it->label != label && it->from < s + length && s < it->to) s = it->to;
  }
  return s;
}

void Timeline::insert(Time from, Time to, std::uint32_t label) {
  auto it = std::upper_bound(segments_.begin(), segments_.end(), from,
                             [](Time value, const Segment& seg) { return value < seg.to; });
  // Merge same-label segments this one overlaps (strictly), keeping the segments disjoint.
  auto first = segments_.end();
  auto last = segments_.end();
  for (auto at = it; at != segments_.end() && at->from < to; ++at) {
    if (at->label != label || !(at->from < to && from < at->to)) continue;
    if (first == segments_.end()) first = at;
    last = at + 1;
    from = std::min(from, at->from);
    to = std::max(to, at->to);
  }
  if (first != segments_.end()) {
    auto keep = std::remove_if(first, last, [&](const Segment& seg) {
      return seg.label == label && seg.from >= from && seg.to <= to && !(seg.from == seg.to && seg.from == to);
    });
    segments_.erase(keep, last);
  }
  Segment seg{from, to, label};
  auto pos = std::upper_bound(segments_.begin(), segments_.end(), seg, [](const Segment& a, const Segment& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });
  // Join touching neighbours of the same label (contiguous work): fewer segments to scan. Only
  // vector neighbours, so a zero-length segment of another label in between keeps them apart.
  if (from < to) {
    if (pos != segments_.end() && pos->label == label && pos->from == to && pos->from < pos->to) {
      pos->from = from;
      if (pos != segments_.begin()) {
        auto left = pos - 1;
        if (left->label == label && left->to == from && left->from < left->to) {
          left->to = pos->to;
          segments_.erase(pos);
        }
      }
      return;
    }
    if (pos != segments_.begin()) {
      auto left = pos - 1;
      if (left->label == label && left->to == from && left->from < left->to) {
        left->to = to;
        return;
      }
    }
  }
  segments_.insert(pos, seg);
}

Decoder::Decoder(const Problem& problem)
    : p_(problem), agents_(problem.agent_count), groups_(problem.group_count), end_(problem.jobs.size(), 0),
      windows_of_(problem.agent_count) {
  for (const auto& w : problem.windows) windows_of_[w.agent].push_back(w);
}

Time Decoder::dispatch(const std::vector<double>& priority, Time target, bool wait_for_faster, Decoded& out) {
  const std::size_t n = p_.jobs.size();
  out.start.assign(n, 0);
  out.agent.assign(n, no_job);
  std::vector<std::uint32_t> waiting(n, 0);
  std::vector<Time> est(n, 0);
  std::vector<Time> agent_free(p_.agent_count, p_.now);
  std::vector<std::uint32_t> group_child(p_.group_count, 0);
  std::vector<Time> group_until(p_.group_count, p_.now);
  std::priority_queue<Time, std::vector<Time>, std::greater<>> events;
  // Ready tasks by priority (highest first; ties: lower index).
  std::set<std::pair<double, std::uint32_t>> ready;
  Time makespan = p_.now;
  std::size_t left = 0;

  std::vector<std::uint32_t> released;  // jobs whose predecessors are all placed
  auto finish = [&](std::uint32_t j, Time end) {
    end_[j] = end;
    for (auto s : p_.jobs[j].succ) {
      if (p_.jobs[s].blocked) continue;
      est[s] = std::max(est[s], end);
      if (--waiting[s] == 0) released.push_back(s);
    }
  };
  auto drain = [&]() {  // milestones pass through at once; tasks join the ready set
    while (!released.empty()) {
      const auto j = released.back();
      released.pop_back();
      if (p_.jobs[j].kind == JobKind::milestone) {
        out.start[j] = est[j];
        finish(j, est[j]);
      } else {
        ready.emplace(-priority[j], j);
        events.push(est[j]);
      }
    }
  };
  for (std::uint32_t j = 0; j < n; ++j) {
    const Job& job = p_.jobs[j];
    est[j] = job.release;
    if (job.kind == JobKind::fixed) {
      out.start[j] = job.fixed_start;
      out.agent[j] = job.fixed_agent;
      end_[j] = job.fixed_end;
      if (job.occupies) {
        makespan = std::max(makespan, job.fixed_end);
        events.push(job.fixed_end);
        agent_free[job.fixed_agent] = std::max(agent_free[job.fixed_agent], job.fixed_end);
        for (const auto& m : job.groups) {
          group_child[m.group] = m.child;
          group_until[m.group] = std::max(group_until[m.group], job.fixed_end);
        }
      }
    }
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    const Job& job = p_.jobs[j];
    if (job.kind == JobKind::fixed || job.blocked) continue;
    if (job.kind == JobKind::task) ++left;
    for (auto q : job.pred) {
      if (p_.jobs[q].kind == JobKind::fixed) est[j] = std::max(est[j], p_.jobs[q].fixed_end);
      else ++waiting[j];
    }
    if (waiting[j] == 0) released.push_back(j);
  }
  drain();
  auto window_clear = [&](std::uint32_t agent, Time from, Time length, Time& resume) {
    for (const auto& w : windows_of_[agent])
      if (w.from < from + length && from < w.until) {
        resume = std::max(resume, w.until);
        return false;
      }
    return true;
  };
  Time t = p_.now;
  while (left > 0) {
    while (!events.empty() && events.top() <= t) events.pop();
    bool started = false;
    // Once every agent is busy at t, nothing more starts at t: the rest of the ready set waits for the
    // next event (an agent's end is one).
    std::size_t free_agents = 0;
    for (auto f : agent_free) free_agents += f <= t;
    for (auto it = ready.begin(); it != ready.end() && free_agents > 0;) {
      const std::uint32_t j = it->second;
      const Job& job = p_.jobs[j];
      if (est[j] > t) { ++it; continue; }
      bool group_ok = true;
      for (const auto& m : job.groups)
        if (group_until[m.group] > t && group_child[m.group] != m.child) group_ok = false;
      if (!group_ok) { ++it; continue; }
      // Best option startable now, and the best end any agent could give (for wait_for_faster).
      std::size_t chosen = job.options.size();
      Time chosen_end = time_infinity;
      Time any_end = time_infinity;
      bool chosen_meets = false;
      for (std::size_t k = 0; k < job.options.size(); ++k) {
        const Option& o = job.options[k];
        Time resume = 0;
        const Time s = std::max(t, agent_free[o.agent]);
        const bool clear = window_clear(o.agent, s, o.duration, resume);
        if (clear) any_end = std::min(any_end, s + o.duration);
        if (agent_free[o.agent] > t || !clear) {
          if (!clear) events.push(resume);
          continue;
        }
        const Time e = t + o.duration;
        const bool meets = e <= target;
        if (chosen == job.options.size() || (meets && !chosen_meets) || (meets == chosen_meets && e < chosen_end)) {
          chosen = k;
          chosen_end = e;
          chosen_meets = meets;
        }
      }
      const bool defer = chosen == job.options.size() || (wait_for_faster && any_end < chosen_end) ||
                         (!chosen_meets && any_end <= target);
      if (defer) { ++it; continue; }
      const Option& o = job.options[chosen];
      out.start[j] = t;
      out.agent[j] = o.agent;
      agent_free[o.agent] = chosen_end;
      --free_agents;
      for (const auto& m : job.groups) {
        if (group_until[m.group] <= t) group_child[m.group] = m.child;
        group_until[m.group] = std::max(group_until[m.group], chosen_end);
      }
      makespan = std::max(makespan, chosen_end);
      events.push(chosen_end);
      --left;
      it = ready.erase(it);
      finish(j, chosen_end);
      started = true;
    }
    if (started) {
      drain();
      continue;  // newly released tasks may start at t too
    }
    if (events.empty()) {
      // Nothing can start and nothing is pending in time: only deferrals remain; stop deferring.
      if (target == time_infinity && !wait_for_faster) break;  // unreachable for a compiled problem
      target = time_infinity;
      wait_for_faster = false;
      continue;
    }
    t = events.top();
  }
  out.makespan = makespan;
  return makespan;
}

Time Decoder::run(const std::vector<std::uint32_t>& list, AgentRule rule, std::mt19937_64& rng, Decoded& out) {
  for (auto& t : agents_) t.clear();
  for (auto& t : groups_) t.clear();
  out.start.resize(p_.jobs.size(), 0);
  if (out.agent.size() != p_.jobs.size()) out.agent.assign(p_.jobs.size(), no_job);
  Time makespan = p_.now;
  for (const auto& w : p_.windows) agents_[w.agent].insert(w.from, w.until, agent_label);
  for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
    const Job& job = p_.jobs[j];
    if (job.kind != JobKind::fixed) continue;
    out.start[j] = job.fixed_start;
    out.agent[j] = job.fixed_agent;
    end_[j] = job.fixed_end;
    if (!job.occupies) continue;
    makespan = std::max(makespan, job.fixed_end);
    agents_[job.fixed_agent].insert(job.fixed_start, job.fixed_end, agent_label);
    for (const auto& m : job.groups) groups_[m.group].insert(job.fixed_start, job.fixed_end, m.child);
  }
  for (auto j : list) {
    const Job& job = p_.jobs[j];
    Time est = job.release;
    for (auto q : job.pred) est = std::max(est, end_[q]);
    if (job.kind == JobKind::milestone) {
      out.start[j] = end_[j] = est;
      continue;
    }
    auto place = [&](const Option& o) {
      Time s = est;
      for (;;) {
        Time moved = agents_[o.agent].earliest(s, o.duration, query_label);
        for (const auto& m : job.groups) moved = groups_[m.group].earliest(moved, o.duration, m.child);
        if (moved == s) return s;
        s = moved;
      }
    };
    std::size_t chosen = 0;
    Time chosen_start = 0;
    Time best_end = time_infinity;
    std::vector<std::pair<Time, std::size_t>> ends;  // only for random_near
    for (std::size_t k = 0; k < job.options.size(); ++k) {
      const Option& o = job.options[k];
      if (rule == AgentRule::keep && out.agent[j] != no_job && o.agent != out.agent[j]) continue;
      const Time s = place(o);
      const Time e = s + o.duration;
      if (rule == AgentRule::random_near) ends.emplace_back(e, k);
      if (e < best_end) {
        best_end = e;
        chosen = k;
        chosen_start = s;
      }
    }
    if (best_end == time_infinity) {  // the kept agent is not an option: fall back to the fastest end
      for (std::size_t k = 0; k < job.options.size(); ++k) {
        const Time s = place(job.options[k]);
        if (s + job.options[k].duration < best_end) {
          best_end = s + job.options[k].duration;
          chosen = k;
          chosen_start = s;
        }
      }
    }
    if (rule == AgentRule::random_near && ends.size() > 1) {
      const Time slack = std::max<Time>(1, job.options.front().duration / 2);
      std::vector<std::size_t> near;
      for (const auto& [e, k] : ends)
        if (e <= best_end + slack) near.push_back(k);
      const std::size_t pick = near[std::uniform_int_distribution<std::size_t>(0, near.size() - 1)(rng)];
      if (pick != chosen) {
        chosen = pick;
        chosen_start = place(job.options[pick]);
      }
    }
    const Option& o = job.options[chosen];
    out.start[j] = chosen_start;
    out.agent[j] = o.agent;
    end_[j] = chosen_start + o.duration;
    makespan = std::max(makespan, end_[j]);
    agents_[o.agent].insert(chosen_start, end_[j], agent_label);
    for (const auto& m : job.groups) groups_[m.group].insert(chosen_start, end_[j], m.child);
  }
  out.makespan = makespan;
  return makespan;
}

std::vector<std::uint32_t> Decoder::list_by_priority(const std::vector<double>& priority) const {
  std::vector<std::uint32_t> waiting(p_.jobs.size(), 0);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry> ready;
  std::vector<std::uint32_t> list;
  list.reserve(p_.jobs.size());
  auto push = [&](std::uint32_t j) {
    ready.emplace(p_.jobs[j].kind == JobKind::milestone ? 1e300 : priority[j], ~j);
  };
  for (std::uint32_t j = 0; j < p_.jobs.size(); ++j) {
    const Job& job = p_.jobs[j];
    if (job.kind == JobKind::fixed || job.blocked) continue;
    for (auto q : job.pred)
      if (p_.jobs[q].kind != JobKind::fixed) ++waiting[j];
    if (waiting[j] == 0) push(j);
  }
  while (!ready.empty()) {
    const std::uint32_t j = ~ready.top().second;
    ready.pop();
    list.push_back(j);
    for (auto s : p_.jobs[j].succ)
      if (!p_.jobs[s].blocked && --waiting[s] == 0) push(s);
  }
  return list;
}

}  // namespace mend::schedule::detail
