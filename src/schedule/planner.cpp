#include <mend/schedule/planner.hpp>

#include "decoder.hpp"
#include "exact.hpp"
#include "neighbourhood.hpp"
#include "problem.hpp"
#include "tabu.hpp"

#include <mend/model/number.hpp>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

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

// One search thread. With --threads N, N of them run side by side from seeds derived from the seed;
// every `epoch` rounds they stop, all take the best schedule among them, and go on (see plan()).
class Search {
 public:
  // start: when plan() was called, so reported times include compiling the problem and the bounds.
  Search(const model::Cell& cell, const detail::Problem& p, const PlanOptions& options, Clock::time_point start,
         const detail::TickBounds& bounds, std::uint32_t thread, std::uint64_t tabu_from)
      : p_(p), options_(options), decoder_(p), rng_(options.seed + 0x9E3779B97F4A7C15ull * thread),
        tail_(detail::tails(p)), bound_(bounds.best), start_(start), neighbourhoods_(cell, p), walk_(p),
        thread_(thread), tabu_from_(tabu_from), rank_(p.jobs.size(), 0) {
    for (std::size_t i = 0; i < p.topo.size(); ++i) rank_[p.topo[i]] = static_cast<std::uint32_t>(i);
    // Justification needs the mirrored problem; with fixed jobs or windows the mirror is not exact.
    mirrorable_ = p.windows.empty();
    for (const auto& job : p.jobs) mirrorable_ = mirrorable_ && job.kind != JobKind::fixed;
    priority_.resize(p.jobs.size());
    Time sum = 0;
    for (const auto& job : p_.jobs) sum += job.kind == JobKind::task ? job.min_duration() : 0;
    if (p_.task_count > 0) mean_duration_ = std::max<Time>(1, sum / static_cast<Time>(p_.task_count));
    // Non-delay dispatching suits load balancing (many agents per task); it costs O(ready tasks) per
    // event, so it is used on instances of moderate size.
    use_dispatch_ = p_.task_count <= max_dispatch_tasks;
    // After the first rounds, dispatch every other round on small cells, where it is cheap and proves
    // load-balancing ones late too; every 8th on larger ones, where the neighbourhoods gain more (1000-task
    // cell at 10 s, seeds 1-14: median 4003 s, at most 4005 s; every other round: median 4005 s, and 2
    // of the 14 above 1 % of the bound).
    dispatch_every_ = p_.task_count <= small_dispatch_tasks ? 2 : 8;
    use_tabu_ = p_.task_count <= max_tabu_tasks;
  }

  // Takes stronger bounds (the flexible-cell ones, computed after the first schedules).
  void tighten(const detail::TickBounds& bounds) { bound_ = std::max(bound_, bounds.best); }

  // The destructive bound between the bound and the best schedule, on instances small enough for its
  // shaving; it gets a twentieth of the time left, at most 1 s (the refuted trials, which raise the
  // bound, come first and fast: on 6 flexible products it reaches its value within 50 ms), and proves
  // the best schedule optimal when it refutes every shorter makespan.
  void propagate_bound() {
    if (p_.task_count > propagation_task_limit || finished()) return;
    const double until = elapsed() + std::min(1.0, (options_.time_limit_s - elapsed()) / 20);
    const std::function<bool()> stop = [&] {
      return (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) || elapsed() >= until;
    };
    propagation_ = detail::propagation_bound(p_, bound_, best_.makespan, stop);
    bound_ = std::max(bound_, propagation_);
  }

  // The deterministic rules: longest tail, then longest tail with most successors, then two dispatches.
  // Thread 0 builds them; the others start from the schedule they adopt after it.
  void begin() {
    auto& priority = priority_;
    for (std::size_t j = 0; j < p_.jobs.size(); ++j) priority[j] = static_cast<double>(tail_[j]);
    try_list(decoder_.list_by_priority(priority), detail::AgentRule::earliest_finish);
    for (std::size_t j = 0; j < p_.jobs.size(); ++j)
      priority[j] = static_cast<double>(tail_[j]) + 1e-3 * static_cast<double>(p_.jobs[j].succ.size());
    try_list(decoder_.list_by_priority(priority), detail::AgentRule::earliest_finish);
    if (use_dispatch_) {
      for (std::size_t j = 0; j < p_.jobs.size(); ++j) priority[j] = static_cast<double>(tail_[j]);
      try_dispatch(priority, bound_, false);
      try_dispatch(priority, bound_, true);
    }
  }

  // Runs up to `count` rounds; stops early when finished().
  void rounds(std::uint64_t count) {
    for (std::uint64_t n = 0; n < count && !finished(); ++n) round(iteration_++);
  }

  bool finished() const {
    if (p_.task_count == 0 || best_.makespan <= bound_) return true;
    return interrupted(nodes_) || elapsed() >= options_.time_limit_s;
  }

  [[nodiscard]] const Decoded& best() const { return best_; }
  [[nodiscard]] Time bound() const { return bound_; }

  // Takes another thread's better schedule (or its proof) as its own.
  void adopt(const Search& other) {
    bound_ = std::max(bound_, other.bound_);
    exhaustive_ = exhaustive_ || other.exhaustive_;
    if (other.have_ && (!have_ || other.best_.makespan < best_.makespan)) {
      best_ = other.best_;
      current_ = other.best_;
      best_s_ = other.best_s_;
      if (!have_) first_s_ = other.first_s_;
      have_ = true;
      walking_ = false;  // the walk goes on from the better schedule
    }
    if (other.have_) first_s_ = std::min(first_s_, other.first_s_);
  }

  PlanResult result(const std::vector<const Search*>& all) const {
    PlanResult result;
    result.schedule = to_schedule(p_, best_, bound_);
    for (const auto* s : all) {
      result.stats.nodes += s->nodes_;
      result.stats.improvements += s->improvements_;
    }
    result.stats.time_to_first_s = first_s_;
    result.stats.time_to_best_s = best_s_;
    result.stats.total_s = elapsed();
    result.stats.proven = best_.makespan <= bound_;
    result.stats.exhaustive = exhaustive_;
    result.stats.propagation_bound = p_.seconds(propagation_);
    return result;
  }

  // Told of each new best of this thread; plan() passes it on to on_improvement.
  std::function<void(const Decoded&)> report;

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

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

  void round(std::uint64_t iteration) {
    auto& priority = priority_;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (iteration == exact_after_iterations && thread_ == 0 && exact_applies()) {
      run_exact();
      return;
    }
    // Justify each new best; where dispatch runs (load balancing), only now and then: it is the
    // dispatch that closes those instances, and a justification costs two serial schedules.
    if (mirrorable_ && best_.makespan != justified_ && (!use_dispatch_ || iteration % 16 == 15)) {
      justify();
    } else if (use_dispatch_ && (iteration % dispatch_every_ == 0 || iteration < dispatch_only_iterations)) {
      const double noise = 0.05 + 0.5 * unit(rng_);
      for (std::size_t j = 0; j < p_.jobs.size(); ++j)
        priority[j] = static_cast<double>(tail_[j]) * (1.0 + noise * unit(rng_)) + 3 * unit(rng_);
      const Time target = unit(rng_) < 0.7 ? bound_ : best_.makespan - 1;
      try_dispatch(priority, target, unit(rng_) < 0.5);
    } else {
      // The walk and the other rounds share the nodes by what each gained lately per node (tabu_share()).
      const bool shared = use_tabu_ && iteration >= tabu_from_;
      const bool walk = shared && unit(rng_) < tabu_share();
      const Time before = best_.makespan;
      const std::uint64_t spent = nodes_;
      if (walk) {
        tabu_round();
      } else if (iteration % 3 == 0) {
        // Biased random sampling around the tail rule.
        const double noise = 0.05 + 0.5 * unit(rng_);
        for (std::size_t j = 0; j < p_.jobs.size(); ++j)
          priority[j] = static_cast<double>(tail_[j]) * (1.0 + noise * unit(rng_)) + unit(rng_);
        try_list(decoder_.list_by_priority(priority),
                 unit(rng_) < 0.5 ? detail::AgentRule::earliest_finish : detail::AgentRule::random_near);
      } else {
        neighbourhood_round();
      }
      if (shared) {
        for (int arm = 0; arm < 2; ++arm) {
          gain_[arm] *= credit_decay;
          cost_[arm] *= credit_decay;
        }
        gain_[walk] += static_cast<double>(before - best_.makespan);
        cost_[walk] += static_cast<double>(nodes_ - spent);
      }
    }
  }

  // The chance that a round is the walk's: its share of the nodes follows its recent gain per node against the
  // other rounds' (between 5 % and 95 %; half each before either gained), and a walk round costs tabu_moves nodes
  // where the others cost about one. On flexible job shops the walk finds nearly every improvement; on HTN cells
  // with many independent nodes (the generated 1000-task cell, several flexible products) the large
  // neighbourhoods keep most of the time.
  double tabu_share() const {
    const double walk = (gain_[1] + 1) / (cost_[1] + tabu_moves);
    const double other = (gain_[0] + 1) / (cost_[0] + tabu_moves);
    const double nodes = std::clamp(walk / (walk + other), 0.05, 0.95);
    const double per_round = nodes / static_cast<double>(tabu_moves);
    return per_round / (per_round + (1 - nodes));
  }

  // Large-neighbourhood search around the current schedule: free a stretch of a critical chain, one
  // product, a time window or a run of one agent's tasks; the freed tasks get new agents (earliest
  // finish) and new places (their starts shaken by up to the neighbourhood's own span), the others keep
  // agent and order. A result
  // no longer than the current schedule, after justification, becomes the current one (plateaus are
  // crossed); after 200 rounds without a new best the search returns to the best.
  void neighbourhood_round() {
    Decoded trial;
    if (!rebuilt(current_, trial)) return;
    if (trial.makespan <= current_.makespan) current_ = trial;
    const Time before = best_.makespan;
    consider(trial);
    stale_ = best_.makespan < before ? 0 : stale_ + 1;
    if (stale_ >= 200) {
      current_ = best_;
      stale_ = 0;
    }
  }

  // Tabu search on the critical path (tabu.hpp), in stretches of tabu_moves moves, one walk per thread. It
  // restarts from the best schedule after tabu_patience moves without bettering its own best, the
  // schedule first repaired by a large neighbourhood (so the walk does not retrace its path), and from the
  // better schedule of another thread after an epoch.
  void tabu_round() {
    if (!walking_ || walk_.stale() >= tabu_patience) {
      Decoded from = best_;
      Decoded repaired;
      if (restarts_++ > 0 && rebuilt(best_, repaired)) from = std::move(repaired);
      walking_ = walk_.reset(from);
      consider(from);
      if (!walking_) {
        neighbourhood_round();
        return;
      }
    }
    const auto made = walk_.walk(tabu_moves, rng_, best_.makespan, [&](const Decoded& d) { consider(d); });
    nodes_ += std::max<std::uint64_t>(1, made);
    if (made < tabu_moves) walking_ = false;  // stuck (no critical task can move): restart next time
  }

  // The current schedule with one large neighbourhood freed and rebuilt, justified; false when the
  // neighbourhood drawn frees nothing.
  bool rebuilt(const Decoded& around, Decoded& trial) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double draw = unit(rng_);
    // Shares measured on the flexible family and the 1000-task cell (docs/scheduler.md).
    const bool products = neighbourhoods_.has_products();
    const auto kind = draw < 0.4                   ? detail::Neighbourhood::critical
                      : products && draw < 0.6     ? detail::Neighbourhood::product
                      : draw < (products ? 0.8 : 0.7) ? detail::Neighbourhood::time_window
                                                   : detail::Neighbourhood::agent;
    if (!neighbourhoods_.choose(kind, around, rng_, freed_)) return false;
    Time low = detail::time_infinity;
    Time high = 0;
    for (std::size_t j = 0; j < p_.jobs.size(); ++j)
      if (freed_[j]) {
        low = std::min(low, around.start[j]);
        high = std::max(high, around.start[j]);
      }
    const double shake = static_cast<double>(std::max<Time>(mean_duration_, high - low)) * unit(rng_);
    trial.agent = around.agent;
    for (std::size_t j = 0; j < p_.jobs.size(); ++j) {
      double at = static_cast<double>(around.start[j]);
      if (freed_[j]) {
        trial.agent[j] = detail::no_job;
        at += shake * (2 * unit(rng_) - 1);
      }
      priority_[j] = -at + 1e-3 * static_cast<double>(tail_[j]);
    }
    const auto list = decoder_.list_by_priority(priority_);
    ++nodes_;
    decoder_.run(list, unit(rng_) < 0.7 ? detail::AgentRule::keep : detail::AgentRule::random_near, rng_, trial);
    // Justified, the rebuilt schedule loses the idle time the rebuild left (it costs two more passes).
    if (mirrorable_) {
      Decoded better = justified(trial);
      if (better.makespan <= trial.makespan) trial = std::move(better);
    }
    return true;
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
    consider(justified(best_));
  }

  // The schedule re-built backwards in time (latest end first, same agents), then forwards in the order
  // of the mirrored starts: never longer, and idle gaps close.
  Decoded justified(const Decoded& schedule) {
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
    for (auto j : jobs) end[j] = schedule.start[j] + duration_on(j, schedule.agent[j]);
    std::sort(jobs.begin(), jobs.end(), [&](std::uint32_t a, std::uint32_t b) {
      return end[a] != end[b] ? end[a] > end[b] : rank_[a] > rank_[b];
    });
    Decoded backward;
    backward.agent = schedule.agent;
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
    return forward;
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
    current_ = trial;
    have_ = true;
    ++improvements_;
    best_s_ = elapsed();
    if (first) first_s_ = best_s_;
    if (report) report(best_);
  }

  const detail::Problem& p_;
  const PlanOptions& options_;
  detail::Decoder decoder_;
  std::mt19937_64 rng_;
  std::vector<Time> tail_;
  Time bound_;
  Clock::time_point start_;
  Decoded best_;
  Decoded current_;  // where the neighbourhood search stands: the best, or a schedule as long that it drifted to
  std::vector<bool> freed_;
  std::vector<double> priority_;
  detail::Neighbourhoods neighbourhoods_;
  detail::TabuWalk walk_;
  bool walking_ = false;  // walk_ stands on a schedule of this search
  double gain_[2] = {0, 0};  // decayed makespan gains (ticks) of the other rounds [0] and the walk's [1]
  double cost_[2] = {0, 0};  // and the nodes they took
  std::uint64_t restarts_ = 0;
  Time mean_duration_ = 1;
  bool use_dispatch_ = false;
  std::uint64_t dispatch_every_ = 2;
  std::uint64_t iteration_ = 0;
  std::uint64_t stale_ = 0;  // neighbourhood rounds since the last new best
  std::uint32_t thread_ = 0;
  std::uint64_t tabu_from_ = 0;  // the rounds of the first epoch, before the flexible-cell bounds, go without it
  bool use_tabu_ = false;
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
  static constexpr std::size_t max_dispatch_tasks = 3000;
  // Shaving costs about tasks^2 propagations; 6 flexible products (240 tasks) take seconds.
  static constexpr std::size_t propagation_task_limit = 300;
  Time propagation_ = 0;  // the destructive bound, 0 when not computed
  // Rounds of dispatch alone first: on load-balancing cells it meets the load bound in a few dozen
  // (another_atv N = 1-20, 31 seeds: the mean time to the proof 6-44 % lower than
  // before the neighbourhood search; docs/performance.md).
  static constexpr std::uint64_t dispatch_only_iterations = 128;
  static constexpr std::size_t small_dispatch_tasks = 300;
  // Above this size a move costs as much as a whole rebuild and the walk lost to the large neighbourhoods (the
  // generated 1000-task cell at 10 s, seeds 1-3: 4026-4030 s against 4013-4025 s without it).
  static constexpr std::size_t max_tabu_tasks = 500;
  static constexpr std::uint64_t tabu_moves = 16;
  static constexpr std::uint64_t tabu_patience = 2000;
  static constexpr double credit_decay = 0.998;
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

// Every time mend reads is within ±model::max_time_s, so a schedule ending later could be written but not read
// back (by `mend check`, a resume, another tool): refused, whether the lower bound says so before the search or
// the schedule found ends there.
std::optional<model::Error> ends_beyond_time_range(double end, const char* what) {
  if (end <= model::max_time_s) return std::nullopt;
  model::Error e;
  e.message = std::string(what) + " ends at " + model::format_number(end) + " s, " +
              *model::time_range_problem(end) + ": a schedule file holding it could not be read back";
  e.details.error("schedule-out-of-range", e.message, {}, {},
                  "plan fewer products or tasks, or shorter durations, so that the work ends within " +
                      model::format_number(model::max_time_s) + " s");
  return e;
}

}  // namespace

std::expected<PlanResult, model::Error> plan(const model::Cell& cell, const model::ExecutionState& state,
                                             const PlanOptions& options) {
  const auto start = Clock::now();
  auto problem = detail::compile(cell, state, options.resolution_s);
  if (!problem) return std::unexpected(problem.error());
  if (options.given) return take_given(cell, *problem, *options.given);
  // The flexible-cell bounds cost about as much as a first schedule; on cells that the first schedules
  // already prove (the authors' ATV cells) they are not needed.
  const auto bounds = detail::compute_bounds(cell, *problem, false);
  if (auto beyond = ends_beyond_time_range(problem->seconds(bounds.best), "every schedule of this cell"))
    return std::unexpected(std::move(*beyond));
  const std::uint32_t threads = std::clamp<std::uint32_t>(options.threads, 1, 64);
  // Epochs of a fixed number of rounds keep a run with a node limit reproducible: each thread's
  // rounds depend only on its seed and the schedule all of them start the epoch from.
  const std::uint64_t epoch = std::max<std::uint64_t>(16, 200'000 / std::max<std::size_t>(1, problem->task_count));
  std::vector<std::unique_ptr<Search>> searches;
  for (std::uint32_t k = 0; k < threads; ++k)
    searches.push_back(std::make_unique<Search>(cell, *problem, options, start, bounds, k, epoch));
  std::mutex reporting;
  Time reported = detail::time_infinity;
  for (auto& search : searches)
    search->report = [&](const detail::Decoded& d) {
      const std::lock_guard lock(reporting);
      if (d.makespan >= reported) return;
      reported = d.makespan;
      if (options.on_improvement) options.on_improvement(to_schedule(*problem, d, search->bound()));
    };
  searches.front()->begin();
  for (std::uint32_t k = 1; k < threads; ++k) searches[k]->adopt(*searches.front());
  // The first epoch runs on the cheap bounds: on load-balancing cells (another_atv) the dispatch meets
  // the load bound within it, and the flexible bounds would only add their cost.
  bool tightened = false;
  while (!searches.front()->finished()) {
    // One thread alone needs no epochs once the bounds are in.
    const std::uint64_t count = threads == 1 && tightened ? std::numeric_limits<std::uint64_t>::max() : epoch;
    std::vector<std::thread> running;
    for (std::uint32_t k = 1; k < threads; ++k) running.emplace_back([&, k] { searches[k]->rounds(count); });
    searches.front()->rounds(count);
    for (auto& t : running) t.join();
    std::uint32_t winner = 0;
    for (std::uint32_t k = 1; k < threads; ++k)
      if (searches[k]->best().makespan < searches[winner]->best().makespan) winner = k;
    for (std::uint32_t k = 0; k < threads; ++k)
      if (k != winner) searches[k]->adopt(*searches[winner]);
    if (std::any_of(searches.begin(), searches.end(), [](const auto& s) { return s->finished(); })) break;
    if (!tightened) {
      const auto stronger = detail::compute_bounds(cell, *problem, true);
      for (auto& search : searches) search->tighten(stronger);
      searches.front()->propagate_bound();
      for (std::uint32_t k = 1; k < threads; ++k) searches[k]->adopt(*searches.front());
      tightened = true;
    }
  }
  std::vector<const Search*> all;
  for (const auto& search : searches) all.push_back(search.get());
  auto result = searches.front()->result(all);
  double end = 0;
  for (const auto& a : result.schedule.assignments) end = std::max(end, a.end);
  if (auto beyond = ends_beyond_time_range(end, "the best schedule found")) return std::unexpected(std::move(*beyond));
  return result;
}

}  // namespace mend::schedule
