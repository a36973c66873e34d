#include <mend/schedule/planner.hpp>

#include "decoder.hpp"
#include "exact.hpp"
#include "problem.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <numeric>
#include <random>

namespace mend::schedule {
namespace {

using detail::Decoded;
using detail::JobKind;
using detail::Time;
using Clock = std::chrono::steady_clock;

Schedule to_schedule(const detail::Problem& p, const Decoded& d, Time bound) {
  Schedule s;
  for (std::uint32_t j = 0; j < p.jobs.size(); ++j) {
    const auto& job = p.jobs[j];
    if (job.kind == JobKind::milestone || job.blocked) continue;
    if (job.kind == JobKind::fixed && !job.emit) continue;
    Assignment a;
    a.task = job.node;
    a.origin = job.origin == model::TaskStatus::failed ? model::TaskStatus::pending : job.origin;
    if (job.kind == JobKind::fixed) {
      a.agent = model::AgentId(job.fixed_agent);
      a.start = p.seconds(job.fixed_start);
      a.end = p.seconds(job.fixed_end);
    } else {
      a.agent = model::AgentId(d.agent[j]);
      a.start = p.seconds(d.start[j]);
      Time duration = 0;
      for (const auto& o : job.options)
        if (o.agent == d.agent[j]) duration = o.duration;
      a.end = p.seconds(d.start[j] + duration);
    }
    s.makespan = std::max(s.makespan, a.end);
    s.assignments.push_back(a);
  }
  s.blocked = p.blocked;
  s.lower_bound = p.task_count == 0 ? s.makespan : p.seconds(bound);
  s.status = d.makespan <= bound || p.task_count == 0 ? Status::optimal : Status::feasible;
  return s;
}

class Search {
 public:
  // start: when plan() was called, so reported times include compiling the problem and the bounds.
  Search(const model::Cell& cell, const detail::Problem& p, const PlanOptions& options, Clock::time_point start)
      : p_(p), options_(options), decoder_(p), rng_(options.seed), tail_(detail::tails(p)),
        bound_(detail::compute_bounds(cell, p).best), start_(start), rank_(p.jobs.size(), 0) {
    for (std::size_t i = 0; i < p.topo.size(); ++i) rank_[p.topo[i]] = static_cast<std::uint32_t>(i);
    // Justification needs the mirrored problem; with fixed jobs or windows the mirror is not exact.
    mirrorable_ = p.windows.empty();
    for (const auto& job : p.jobs) mirrorable_ = mirrorable_ && job.kind != JobKind::fixed;
  }

  PlanResult run() {
    PlanResult result;
    // Deterministic rules first: longest tail, then longest tail with most successors.
    std::vector<double> priority(p_.jobs.size());
    for (std::size_t j = 0; j < p_.jobs.size(); ++j) priority[j] = static_cast<double>(tail_[j]);
    try_list(decoder_.list_by_priority(priority), detail::AgentRule::earliest_finish);
    for (std::size_t j = 0; j < p_.jobs.size(); ++j)
      priority[j] = static_cast<double>(tail_[j]) + 1e-3 * static_cast<double>(p_.jobs[j].succ.size());
    try_list(decoder_.list_by_priority(priority), detail::AgentRule::earliest_finish);

    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Time mean_duration = 1;
    {
      Time sum = 0;
      for (const auto& job : p_.jobs) sum += job.kind == JobKind::task ? job.min_duration() : 0;
      if (p_.task_count > 0) mean_duration = std::max<Time>(1, sum / static_cast<Time>(p_.task_count));
    }
    // Non-delay dispatching suits load balancing (many agents per task); it costs O(ready tasks) per
    // event, so it is used on instances of moderate size.
    const bool use_dispatch = p_.task_count <= 3000;
    if (use_dispatch) {
      for (std::size_t j = 0; j < p_.jobs.size(); ++j) priority[j] = static_cast<double>(tail_[j]);
      try_dispatch(priority, bound_, false);
      try_dispatch(priority, bound_, true);
    }
    for (std::uint64_t iteration = 0; !finished(); ++iteration) {
      if (iteration == exact_after_iterations && exact_applies()) {
        run_exact();
        continue;
      }
      const bool from_best = iteration % 3 != 0;
      // Justify each new best; where dispatch runs (load balancing), only now and then: it is the
      // dispatch that closes those instances, and a justification costs two serial schedules.
      if (mirrorable_ && best_.makespan != justified_ && (!use_dispatch || iteration % 16 == 15)) {
        justify();
      } else if (use_dispatch && iteration % 2 == 0) {
        const double noise = 0.05 + 0.5 * unit(rng_);
        for (std::size_t j = 0; j < p_.jobs.size(); ++j)
          priority[j] = static_cast<double>(tail_[j]) * (1.0 + noise * unit(rng_)) + 3 * unit(rng_);
        const Time target = unit(rng_) < 0.7 ? bound_ : best_.makespan - 1;
        try_dispatch(priority, target, unit(rng_) < 0.5);
      } else if (!from_best) {
        // Biased random sampling around the tail rule.
        const double noise = 0.05 + 0.5 * unit(rng_);
        for (std::size_t j = 0; j < p_.jobs.size(); ++j)
          priority[j] = static_cast<double>(tail_[j]) * (1.0 + noise * unit(rng_)) + unit(rng_);
        try_list(decoder_.list_by_priority(priority),
                 unit(rng_) < 0.5 ? detail::AgentRule::earliest_finish : detail::AgentRule::random_near);
      } else {
        // Perturb the best schedule: its start times, shaken, give the next list.
        const double width = static_cast<double>(mean_duration) * (0.5 + 3.0 * unit(rng_));
        for (std::size_t j = 0; j < p_.jobs.size(); ++j)
          priority[j] = -(static_cast<double>(best_.start[j]) + width * unit(rng_)) +
                        1e-3 * static_cast<double>(tail_[j]);
        Decoded trial;
        trial.agent = best_.agent;
        // Re-assign a few tasks at random; keep the others' agents.
        const double change = 0.02 + 0.2 * unit(rng_);
        for (std::size_t j = 0; j < p_.jobs.size(); ++j)
          if (p_.jobs[j].kind == JobKind::task && unit(rng_) < change) trial.agent[j] = detail::no_job;
        const auto rule = unit(rng_) < 0.6 ? detail::AgentRule::keep : detail::AgentRule::earliest_finish;
        const auto list = decoder_.list_by_priority(priority);
        ++nodes_;
        decoder_.run(list, rule, rng_, trial);
        consider(trial);
      }
    }
    result.schedule = to_schedule(p_, best_, bound_);
    result.stats.nodes = nodes_;
    result.stats.improvements = improvements_;
    result.stats.time_to_first_s = first_s_;
    result.stats.time_to_best_s = best_s_;
    result.stats.total_s = elapsed();
    result.stats.proven = best_.makespan <= bound_;
    result.stats.exhaustive = exhaustive_;
    return result;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  bool finished() const {
    if (p_.task_count == 0 || best_.makespan <= bound_) return true;
    return interrupted(nodes_) || elapsed() >= options_.time_limit_s;
  }
  bool interrupted(std::uint64_t nodes) const {
    if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) return true;
    return options_.node_limit > 0 && nodes >= options_.node_limit;
  }

  // The exact search pays off where the bounds are weak and the instance is small; zero-length tasks
  // are left out because its canonical-order argument needs every task to take time.
  bool exact_applies() const {
    if (p_.task_count > exact_task_limit) return false;
    for (const auto& job : p_.jobs)
      for (const auto& o : job.options)
        if (job.kind == JobKind::task && !job.blocked && o.duration == 0) return false;
    return true;
  }

  // Gets half the time left, so the heuristics keep the rest if the tree is too large to finish.
  void run_exact() {
    const double until = elapsed() + (options_.time_limit_s - elapsed()) / 2;
    std::uint64_t polled = 0;  // the search's nodes as its polls (one per 256 nodes) see them
    const std::function<bool()> stop = [&] {
      polled += 256;
      return interrupted(nodes_ + polled) || elapsed() >= until;
    };
    const std::function<void(const Decoded&)> improved = [&](const Decoded& d) { consider(d); };
    const auto outcome = detail::exact_search(p_, tail_, bound_, best_.makespan, improved, stop);
    nodes_ += outcome.nodes;
    // Complete with a schedule at the bound: the bound proves it. Complete above it: the search does.
    if (outcome.complete && best_.makespan > bound_) {
      exhaustive_ = true;
      bound_ = best_.makespan;  // nothing shorter exists
    }
  }

  void try_list(const std::vector<std::uint32_t>& list, detail::AgentRule rule) {
    Decoded trial;
    ++nodes_;
    decoder_.run(list, rule, rng_, trial);
    consider(trial);
  }

  Time duration_on(std::uint32_t j, std::uint32_t agent) const {
    for (const auto& o : p_.jobs[j].options)
      if (o.agent == agent) return o.duration;
    return 0;
  }

  // Forward-backward justification of the best schedule: re-schedule it backwards in time (latest
  // end first, same agents), then forwards in the order of the mirrored starts; it closes idle gaps.
  void justify() {
    justified_ = best_.makespan;
    if (!reverse_decoder_) {  // built on first use: the first schedule should not wait for it
      reversed_ = std::make_unique<detail::Problem>(p_);
      for (auto& job : reversed_->jobs) std::swap(job.pred, job.succ);
      std::reverse(reversed_->topo.begin(), reversed_->topo.end());
      reverse_decoder_ = std::make_unique<detail::Decoder>(*reversed_);
    }
    std::vector<std::uint32_t> jobs;
    for (std::uint32_t j = 0; j < p_.jobs.size(); ++j)
      if (p_.jobs[j].kind != JobKind::fixed && !p_.jobs[j].blocked) jobs.push_back(j);
    std::vector<Time> end(p_.jobs.size(), 0);
    for (auto j : jobs) end[j] = best_.start[j] + duration_on(j, best_.agent[j]);
    std::sort(jobs.begin(), jobs.end(), [&](std::uint32_t a, std::uint32_t b) {
      return end[a] != end[b] ? end[a] > end[b] : rank_[a] > rank_[b];
    });
    Decoded backward;
    backward.agent = best_.agent;
    ++nodes_;
    reverse_decoder_->run(jobs, detail::AgentRule::keep, rng_, backward);
    std::vector<Time> mirrored(p_.jobs.size(), 0);
    for (auto j : jobs) mirrored[j] = backward.makespan - (backward.start[j] + duration_on(j, backward.agent[j]));
    std::sort(jobs.begin(), jobs.end(), [&](std::uint32_t a, std::uint32_t b) {
      return mirrored[a] != mirrored[b] ? mirrored[a] < mirrored[b] : rank_[a] < rank_[b];
    });
    Decoded forward;
    forward.agent = backward.agent;
    ++nodes_;
    decoder_.run(jobs, detail::AgentRule::keep, rng_, forward);
    consider(forward);
  }

  void try_dispatch(const std::vector<double>& priority, Time target, bool wait_for_faster) {
    Decoded trial;
    ++nodes_;
    decoder_.dispatch(priority, target, wait_for_faster, trial);
    consider(trial);
  }

  void consider(const Decoded& trial) {
    if (have_ && trial.makespan >= best_.makespan) return;
    const bool first = !have_;
    best_ = trial;
    have_ = true;
    ++improvements_;
    best_s_ = elapsed();
    if (first) first_s_ = best_s_;
    if (options_.on_improvement) options_.on_improvement(to_schedule(p_, best_, bound_));
  }

  const detail::Problem& p_;
  const PlanOptions& options_;
  detail::Decoder decoder_;
  std::mt19937_64 rng_;
  std::vector<Time> tail_;
  Time bound_;
  Clock::time_point start_;
  Decoded best_;
  bool have_ = false;
  std::uint64_t nodes_ = 0;
  std::uint64_t improvements_ = 0;
  double first_s_ = 0;
  double best_s_ = 0;
  std::vector<std::uint32_t> rank_;  // position in the topological order (ties in sorted lists)
  bool mirrorable_ = false;
  std::unique_ptr<detail::Problem> reversed_;
  std::unique_ptr<detail::Decoder> reverse_decoder_;
  Time justified_ = -1;  // makespan of the schedule last justified
  bool exhaustive_ = false;  // the exact search finished: the best schedule is optimal
  // Heuristic rounds before the exact search starts: they give it a good incumbent to prune with.
  static constexpr std::uint64_t exact_after_iterations = 2000;
  static constexpr std::size_t exact_task_limit = 60;
};

// A given schedule is taken when it is one for this problem: each task to schedule assigned once, to an
// agent that can do it, and nothing else pending.
std::expected<PlanResult, model::Error> take_given(const model::Cell& cell, const detail::Problem& p,
                                                   const Schedule& given) {
  auto refuse = [](std::string why) {
    model::Error e;
    e.message = "the given plan does not fit the cell: " + std::move(why);
    return std::unexpected(std::move(e));
  };
  std::vector<bool> wanted(cell.nodes.size(), false);
  std::size_t open = 0;
  for (const auto& job : p.jobs)
    if (job.kind == JobKind::task && !job.blocked) {
      wanted[job.node.index()] = true;
      ++open;
    }
  for (const auto& a : given.assignments) {
    if (a.task.index() >= cell.nodes.size() || a.agent.index() >= cell.agents.size())
      return refuse("it names a node or agent the cell does not have");
    if (a.origin != model::TaskStatus::pending) continue;
    if (!wanted[a.task.index()]) return refuse(cell.path(a.task) + " is assigned twice or is not to be scheduled");
    if (!cell.capability(a.task, a.agent))
      return refuse(cell.path(a.task) + " is given to " + cell.agent(a.agent).name + ", which cannot do it");
    wanted[a.task.index()] = false;
    --open;
  }
  if (open > 0) return refuse(std::to_string(open) + " task(s) to schedule are not in it");
  return PlanResult{given, {}};
}

}  // namespace

std::expected<PlanResult, model::Error> plan(const model::Cell& cell, const model::ExecutionState& state,
                                             const PlanOptions& options) {
  const auto start = Clock::now();
  auto problem = detail::compile(cell, state, options.resolution_s);
  if (!problem) return std::unexpected(problem.error());
  if (options.given) return take_given(cell, *problem, *options.given);
  Search search(cell, *problem, options, start);
  return search.run();
}

}  // namespace mend::schedule
