#include "decoder.hpp"

#include <algorithm>
#include <queue>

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
  segments_.insert(pos, seg);
}

Decoder::Decoder(const Problem& problem)
    : p_(problem), agents_(problem.agent_count), groups_(problem.group_count), end_(problem.jobs.size(), 0) {}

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
