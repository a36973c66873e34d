#include <mend/execute/executor.hpp>
#include <mend/model/detection.hpp>
#include <mend/model/number.hpp>
#include <mend/schedule/planner.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <random>

namespace mend::execute {
namespace {

using model::AgentId;
using model::NodeId;
constexpr double never = std::numeric_limits<double>::infinity();

struct Running {
  std::string task;
  double start = 0;
  double end = 0;
};

struct Away {
  std::string agent;
  double from = 0;
  std::optional<double> until;
};

}  // namespace

NodeRoles node_roles(const contingency::Recovery& r, const model::Cell& detected_cell,
                     const model::ExecutionState& detected_state, const std::vector<model::Contingency>& contingencies) {
  NodeRoles roles;
  auto failed = [&](const std::string& name) {
    if (const auto kept = r.cell.find_node(name)) roles[r.cell.path(*kept)] = NodeRole::failed;
  };
  for (const auto& [task, progress] : detected_state.tasks)
    if (progress.status == model::TaskStatus::failed) failed(detected_cell.node(task).name);
  // A task a contingency names fails whether or not it had started (a part found bad before it is fitted).
  for (const auto& c : contingencies)
    if (const auto named = detected_cell.find_node(c.failed); named && detected_cell.node(*named).kind == model::NodeKind::atomic)
      failed(c.failed);
  for (const auto& path : r.parents) roles[path] = NodeRole::recovery;
  for (const auto& path : r.recovery) roles[path] = NodeRole::recovery;
  for (const auto& path : r.undo) roles[path] = NodeRole::undo;
  for (const auto& path : r.redo) roles[path] = NodeRole::redo;
  return roles;
}

std::string_view to_string(NodeRole role) {
  switch (role) {
    case NodeRole::original: return "original";
    case NodeRole::failed: return "failed";
    case NodeRole::undo: return "undo";
    case NodeRole::redo: return "redo";
    case NodeRole::recovery: return "recovery";
  }
  return "original";
}

double sample_duration(const model::Duration& d, std::mt19937_64& rng) {
  const double mean = d.mean();
  double x = mean;
  switch (d.kind) {
    case model::Duration::Kind::deterministic: return mean;
    case model::Duration::Kind::uniform: x = std::uniform_real_distribution<double>(d.a, d.b)(rng); break;
    case model::Duration::Kind::normal: x = std::normal_distribution<double>(d.a, d.b)(rng); break;
    case model::Duration::Kind::lognormal: {
      const double sigma2 = std::log1p((d.b * d.b) / (d.a * d.a));
      x = std::lognormal_distribution<double>(std::log(d.a) - sigma2 / 2, std::sqrt(sigma2))(rng);
      break;
    }
  }
  return std::max(x, 0.01 * mean);  // a normal sample can be negative; no task takes no time
}

namespace {

class Simulation {
 public:
  Simulation(const Procure& procure, const RunOptions& options, const std::vector<Observer*>& observers)
      : procure_(procure), options_(options), observers_(observers), rng_(options.seed) {}

  std::expected<RunResult, model::Error> run(const model::Cell& cell, const model::Scenario& scenario) {
    auto nominal = contingency::plan_nominal(cell, plan_options());
    if (cut_short()) {  // before the first plan: nothing has run, there is no cell to count the tasks of
      emit({.kind = TraceKind::end, .detail = result_.stopped});
      return std::move(result_);
    }
    if (!nominal) return std::unexpected(nominal.error());
    if (auto kept = planned(nominal->schedule); !kept) return std::unexpected(kept.error());
    adopt(cell, {}, nominal->schedule);
    result_.nominal = current_;
    emit({.kind = TraceKind::replan, .detail = "nominal plan, " + std::string(schedule::to_string(nominal->schedule.status)),
          .makespan = plan_makespan_});
    play(scenario);
    return finish();
  }

  // Takes a plan in force, to be run to its end with no events: done and running work as its state says (a
  // running task ends when the plan says).
  void load(const PlanSnapshot& plan) {
    now_ = plan.state.now;
    for (const auto& [task, progress] : plan.state.tasks)
      if (progress.status == model::TaskStatus::done || progress.status == model::TaskStatus::running)
        records_[plan.cell.node(task).name] = progress;
    for (const auto& a : plan.schedule.assignments)
      if (a.origin == model::TaskStatus::running)
        running_[plan.cell.agent(a.agent).name] = {plan.cell.node(a.task).name, a.start, a.end};
    adopt(plan.cell, plan.state, plan.schedule);
  }

  // What the last run did to each task, by name: who, when it started and ended.
  [[nodiscard]] const std::map<std::string, model::TaskProgress>& records() const { return records_; }

  // Runs a loaded plan to its end with durations drawn from `seed`; returns when the last task ended.
  double run_loaded(std::uint64_t seed) {
    rng_.seed(seed);
    play({});
    double end = now_;
    for (const auto& [name, r] : records_)
      if (r.end) end = std::max(end, *r.end);
    return end;
  }

 private:
  void play(const model::Scenario& scenario) {
    std::size_t next_event = 0;
    while (result_.stopped.empty()) {
      if (cancelled()) {
        interrupt("interrupted");
        return;
      }
      start_ready();
      if (options_.incoming)
        for (auto& event : options_.incoming(now_)) {
          event.at = now_;
          handle(event);
          if (!result_.stopped.empty()) return;
          start_ready();
        }
      double next = earliest_end();
      if (next_event < scenario.events.size()) next = std::min(next, scenario.events[next_event].at);
      // Nothing more will happen by itself: the end, unless a live run has work left that an event from
      // outside (an agent back) could free.
      const bool wait_outside = next == never && options_.incoming &&
                                std::any_of(queues_.begin(), queues_.end(), [](const auto& q) { return !q.empty(); });
      if (next == never && !wait_outside) break;
      if (options_.advance) {
        const auto reached = options_.advance(now_, next);
        if (!reached) {
          interrupt("stopped");
          return;
        }
        next = std::min(next, *reached);
      }
      if (next == never) continue;
      finish_until(next);
      now_ = std::max(now_, next);
      while (result_.stopped.empty() && next_event < scenario.events.size() && scenario.events[next_event].at <= now_)
        handle(scenario.events[next_event++]);
    }
  }

 private:
  // Takes a plan in force: its cell, the agents away, and each agent's pending tasks in planned order.
  void adopt(model::Cell cell, const model::ExecutionState& state, const schedule::Schedule& plan) {
    cell_ = std::move(cell);
    // The contingency manager turns a failed attempt into done history: take its word for what is done.
    for (const auto& [id, progress] : state.tasks)
      if (progress.status == model::TaskStatus::done) {
        auto& record = records_[cell_.node(id).name];
        if (record.status != model::TaskStatus::done) record = progress;
      }
    away_.clear();
    for (const auto& u : state.unavailable) away_.push_back({cell_.agent(u.agent).name, u.from, u.until});
    plan_makespan_ = plan.makespan;
    current_ = {cell_, state, plan};
    if (options_.on_adopt) options_.on_adopt(current_);
    blocked_.clear();
    for (const auto& b : plan.blocked) blocked_.push_back(cell_.node(b.task).name + ": " + b.reason);
    queues_.assign(cell_.agents.size(), {});
    std::vector<const schedule::Assignment*> pending;
    for (const auto& a : plan.assignments)
      if (a.origin == model::TaskStatus::pending) {
        auto record = records_.find(cell_.node(a.task).name);
        if (record == records_.end() || record->second.status == model::TaskStatus::failed) pending.push_back(&a);
      }
    std::sort(pending.begin(), pending.end(), [](const auto* x, const auto* y) {
      return std::tie(x->start, x->end, x->task) < std::tie(y->start, y->end, y->task);
    });
    planned_start_.clear();
    for (const auto* a : pending) {
      queues_[a->agent.index()].push_back(a->task);
      planned_start_[a->task] = a->start;
    }
    // What must be done before each pending task: what the HTN and the extra precedences order before it, and
    // for siblings of an independent node, the one planned first (they never overlap).
    before_.clear();
    for (const auto* b : pending) {
      auto& list = before_[b->task];
      for (NodeId a : cell_.atomic_tasks()) {
        if (a == b->task || is_done(a)) continue;
        if (cell_.precedes(a, b->task)) {
          list.push_back(a);
          continue;
        }
        const NodeId pair[] = {a, b->task};
        const NodeId lca = cell_.lowest_common_ancestor(pair);
        if (!lca.valid() || cell_.node(lca).kind != model::NodeKind::independent) continue;
        const auto planned = planned_start_.find(a);
        const auto record = records_.find(cell_.node(a).name);
        const bool running = record != records_.end() && record->second.status == model::TaskStatus::running;
        if (running || (planned != planned_start_.end() && planned->second < b->start)) list.push_back(a);
      }
    }
    for (const auto& p : cell_.precedences)
      if (before_.contains(p.after) && !is_done(p.before)) before_[p.after].push_back(p.before);
  }

  bool is_done(NodeId task) const {
    auto it = records_.find(cell_.node(task).name);
    return it != records_.end() && it->second.status == model::TaskStatus::done;
  }

  bool away(const std::string& agent, double t) const {
    return std::any_of(away_.begin(), away_.end(), [&](const Away& a) {
      return a.agent == agent && a.from <= t && (!a.until || t < *a.until);
    });
  }

  double duration(NodeId task, AgentId agent) {
    const model::Capability* c = cell_.capability(task, agent);
    if (!c || !c->duration) return 0;
    return options_.sample_durations ? sample_duration(*c->duration, rng_) : c->duration->mean();
  }

  // Every agent that is free, present and whose next task has nothing left before it starts that task now.
  void start_ready() {
    if (now_ <= halted_until_) return;
    for (std::size_t i = 0; i < cell_.agents.size(); ++i) {
      const std::string& agent = cell_.agents[i].name;
      if (running_.contains(agent) || queues_[i].empty() || away(agent, now_)) continue;
      const NodeId task = queues_[i].front();
      const auto& before = before_[task];
      if (!std::all_of(before.begin(), before.end(), [&](NodeId b) { return is_done(b); })) continue;
      queues_[i].pop_front();
      const double end = now_ + duration(task, AgentId(static_cast<std::uint32_t>(i)));
      running_[agent] = {cell_.node(task).name, now_, end};
      records_[cell_.node(task).name] = {model::TaskStatus::running, AgentId(static_cast<std::uint32_t>(i)), now_, {}};
      emit({.time = now_, .kind = TraceKind::start, .task = cell_.node(task).name, .agent = agent});
    }
  }

  double earliest_end() const {
    double t = never;
    for (const auto& [agent, r] : running_) t = std::min(t, r.end);
    if (t == never && halted_until_ > now_ && halted_until_ < never) t = halted_until_;
    return t;
  }

  // Completes every running task that ends by `t`, in end order; tasks they release start at their end.
  void finish_until(double t) {
    while (true) {
      auto it = std::min_element(running_.begin(), running_.end(),
                                 [](const auto& a, const auto& b) { return a.second.end < b.second.end; });
      if (it == running_.end() || it->second.end > t) return;
      now_ = std::max(now_, it->second.end);
      auto& record = records_[it->second.task];
      record.status = model::TaskStatus::done;
      record.end = it->second.end;
      ++result_.tasks_done;
      emit({.time = now_, .kind = TraceKind::done, .task = it->second.task, .agent = it->first});
      running_.erase(it);
      start_ready();
    }
  }

  model::ExecutionState snapshot() const {
    model::ExecutionState s;
    s.now = now_;
    for (const auto& [name, record] : records_)
      if (auto id = cell_.find_node(name)) s.tasks[*id] = record;
    for (const auto& a : away_)
      if (auto id = cell_.find_agent(a.agent)) s.unavailable.push_back({*id, a.from, a.until});
    return s;
  }

  // The failed node's running tasks stop as failed attempts (model/detection.hpp): the records take the rule's
  // result and the agents that ran them are free.
  void stop_failed_tasks(const model::Contingency& c) {
    model::ExecutionState state = snapshot();
    for (model::NodeId task : model::stop_failed_work(cell_, state, c)) {
      const std::string& name = cell_.node(task).name;
      records_[name] = state.tasks.at(task);
      const auto it = std::ranges::find_if(running_, [&](const auto& r) { return r.second.task == name; });
      if (it == running_.end()) continue;
      emit({.time = now_, .kind = TraceKind::failed, .task = name, .agent = it->first, .detail = c.name});
      running_.erase(it);
    }
  }

  // The task a contingency concerns: the one it names, else the one its agent is doing, else the agent's next.
  std::optional<std::string> failed_task(const model::Contingency& c) const {
    if (!c.failed.empty()) return c.failed;
    if (auto it = running_.find(c.agent); it != running_.end()) return it->second.task;
    if (auto agent = cell_.find_agent(c.agent); agent && !queues_[agent->index()].empty())
      return cell_.node(queues_[agent->index()].front()).name;
    return std::nullopt;
  }

  void handle(const model::ScenarioEvent& event) {
    if (!event.agent_back.empty()) {
      const auto ongoing = [&](const Away& a) { return a.agent == event.agent_back && (!a.until || *a.until > now_); };
      // Back from nothing: there is no time away to end and nothing to plan again.
      if (std::none_of(away_.begin(), away_.end(), ongoing)) {
        emit({.time = now_, .kind = TraceKind::ignored, .agent = event.agent_back,
              .detail = "agent " + event.agent_back + " is back but was not away"});
        return;
      }
      for (auto& a : away_)
        if (ongoing(a)) a.until = now_;
      emit({.time = now_, .kind = TraceKind::agent_back, .agent = event.agent_back});
      replan("agent " + event.agent_back + " is back");
      return;
    }
    const double detected = now_;
    HandledContingency handled{.detected = detected};
    handled.before = current_;
    std::vector<contingency::Handling> handlings;
    for (model::Contingency c : event.contingencies) {
      const auto failed = failed_task(c);
      if (!failed) {
        emit({.time = now_, .kind = TraceKind::ignored, .agent = c.agent,
              .detail = "contingency '" + c.name + "': agent " + c.agent + " has no work left"});
        continue;
      }
      c.failed = *failed;
      stop_failed_tasks(c);
      emit({.time = now_, .kind = TraceKind::contingency, .task = c.failed, .agent = c.agent,
            .detail = c.name + (c.category ? " (" + std::string(model::to_string(*c.category)) + ")" : "")});
      handlings.push_back({c, {}});
    }
    if (handlings.empty()) return;
    // The cell stops starting work while the procedures are produced and approved.
    const model::ExecutionState at_detection = snapshot();
    double delay = 0;
    for (auto& h : handlings) {
      auto approval = procure_(cell_, at_detection, h.contingency, event.instruction);
      if (!approval && cancelled()) {
        interrupt("interrupted");  // no procedure because of Ctrl-C (a review cut off): the resumed run asks again
        return;
      }
      if (!approval) {
        result_.stopped = "no procedure for contingency '" + h.contingency.name + "': " + approval.error().str();
        return;
      }
      delay += approval->delay_s;
      h.procedure = std::move(approval->procedure);
      handled.origins.push_back(approval->origin);
      emit({.time = now_, .kind = TraceKind::procedure, .task = h.contingency.failed,
            .detail = h.procedure.name + " (" + approval->origin + "), ready after " + model::format_number(delay, 1) + " s"});
    }
    halted_until_ = detected + delay;
    finish_until(halted_until_);
    now_ = std::max(now_, halted_until_);
    halted_until_ = -never;
    contingency::RecoverOptions options = options_.recover;
    options.plan = plan_options();
    options.nominal_makespan = plan_makespan_;
    const model::ExecutionState at_recovery = snapshot();
    auto recovery = contingency::recover(cell_, at_recovery, handlings, options);
    if (cut_short()) return;
    if (!recovery) {
      result_.stopped = "the recovery could not be applied: " + recovery.error().str();
      return;
    }
    if (auto kept = planned(recovery->plan.schedule); !kept) {
      result_.stopped = kept.error().str();
      return;
    }
    for (const auto& h : handlings) {
      handled.contingencies.push_back(h.contingency);
      handled.procedures.push_back(h.procedure);
    }
    handled.diffs = recovery->diffs;
    handled.resumed = now_;
    handled.parents = recovery->parents.size();
    handled.undone = recovery->undone_originals;
    handled.redone = recovery->redone_originals;
    handled.undo = recovery->undo.size();
    handled.redo = recovery->redo.size();
    handled.recovery = recovery->recovery.size();
    handled.roles = node_roles(*recovery, cell_, at_recovery, handled.contingencies);
    adopt(std::move(recovery->cell), recovery->state, recovery->plan.schedule);
    handled.after = current_;
    emit({.time = now_, .kind = TraceKind::replan,
          .detail = std::to_string(handled.undo) + " undo, " + std::to_string(handled.redo) + " redo, " +
                    std::to_string(handled.recovery) + " recovery tasks; " +
                    std::string(schedule::to_string(recovery->plan.schedule.status)),
          .makespan = plan_makespan_});
    if (options_.on_handled) options_.on_handled(handled);
    result_.handled.push_back(std::move(handled));
  }

  void replan(const std::string& why) {
    auto made = schedule::plan(cell_, snapshot(), plan_options());
    if (cut_short()) return;
    if (!made) {
      result_.stopped = "re-planning failed: " + made.error().str();
      return;
    }
    if (auto kept = planned(made->schedule); !kept) {
      result_.stopped = kept.error().str();
      return;
    }
    const auto state = snapshot();
    adopt(cell_, state, made->schedule);
    emit({.time = now_, .kind = TraceKind::replan, .detail = why + "; " + std::string(schedule::to_string(made->schedule.status)),
          .makespan = plan_makespan_});
  }

  [[nodiscard]] bool cancelled() const {
    const auto* cancel = options_.recover.plan.cancel;
    return cancel && cancel->load();
  }

  // Stopped from outside the cell (Ctrl-C, the console): the run has not ended, and can be resumed.
  void interrupt(std::string why) {
    result_.interrupted = true;
    result_.stopped = std::move(why);
  }

  // A new plan made while Ctrl-C came may have been cut short by it (a worse plan, or one not proven
  // optimal): the run stops there as interrupted, neither taking nor logging it, so that a resumed run makes
  // it anew as the uninterrupted run did. A logged plan is taken as it was.
  bool cut_short() {
    if (plans_made_ < options_.logged_plans.size() || !cancelled()) return false;
    interrupt("interrupted");
    return true;
  }

  // The planner options of the next plan: a resumed run takes the plan it logged.
  schedule::PlanOptions plan_options() const {
    schedule::PlanOptions o = options_.recover.plan;
    if (plans_made_ < options_.logged_plans.size()) o.given = &options_.logged_plans[plans_made_];
    return o;
  }

  // Counts a plan the run goes on with, and hands a new one to the run's log.
  std::expected<void, model::Error> planned(const schedule::Schedule& s) {
    const bool logged = plans_made_++ < options_.logged_plans.size();
    if (logged || !options_.on_plan) return {};
    return options_.on_plan(s);
  }

  std::expected<RunResult, model::Error> finish() {
    std::size_t pending = 0;
    for (NodeId t : cell_.atomic_tasks()) {
      auto it = records_.find(cell_.node(t).name);
      if (it == records_.end() || it->second.status != model::TaskStatus::done) ++pending;
    }
    for (const auto& [name, r] : records_)
      if (r.end) result_.makespan = std::max(result_.makespan, *r.end);
    if (result_.stopped.empty() && pending > 0) {
      result_.stopped = std::to_string(pending) + " task(s) could not start";
      for (const auto& b : blocked_) result_.stopped += "; " + b;
    }
    result_.complete = result_.stopped.empty() && running_.empty();
    emit({.time = now_, .kind = TraceKind::end, .detail = result_.complete ? "every task done" : result_.stopped,
          .makespan = result_.makespan});
    result_.state = snapshot();
    result_.cell = std::move(cell_);
    return std::move(result_);
  }

  void emit(TraceEvent e) {
    e.done = result_.tasks_done;
    std::size_t queued = 0;
    for (const auto& q : queues_) queued += q.size();
    e.total = result_.tasks_done + running_.size() + queued;
    for (Observer* o : observers_) {
      o->on(e);
      if (auto failed = o->failure(); failed && result_.stopped.empty()) result_.stopped = *failed;
    }
  }

  const Procure& procure_;
  const RunOptions& options_;
  const std::vector<Observer*>& observers_;
  std::mt19937_64 rng_;
  model::Cell cell_;
  double now_ = 0;
  double halted_until_ = -never;
  double plan_makespan_ = 0;
  std::size_t plans_made_ = 0;
  PlanSnapshot current_;
  std::map<std::string, model::TaskProgress> records_;  // by task name: names survive every restructuring
  std::map<std::string, Running> running_;              // by agent name
  std::vector<Away> away_;
  std::vector<std::deque<NodeId>> queues_;              // by agent index: pending tasks in planned order
  std::map<NodeId, std::vector<NodeId>> before_;
  std::map<NodeId, double> planned_start_;
  std::vector<std::string> blocked_;
  RunResult result_;
};

}  // namespace

Distribution makespan_distribution(const PlanSnapshot& plan, std::size_t samples, std::uint64_t seed) {
  Distribution d;
  d.samples = samples;
  if (samples == 0) return d;
  std::vector<double> ends;
  ends.reserve(samples);
  const Procure none;
  const std::vector<Observer*> no_observers;
  const RunOptions options;
  Simulation loaded(none, options, no_observers);
  loaded.load(plan);  // what every sample shares, made once: the queues and what each task waits for
  for (std::size_t i = 0; i < samples; ++i) {
    Simulation simulation = loaded;
    ends.push_back(simulation.run_loaded(seed + i));
  }
  std::sort(ends.begin(), ends.end());
  double sum = 0;
  for (double e : ends) sum += e;
  d.mean = sum / static_cast<double>(samples);
  d.p90 = ends[std::min(samples - 1, static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(samples))) - 1)];
  d.max = ends.back();
  d.min = ends.front();
  return d;
}

std::optional<schedule::Schedule> dispatched(const PlanSnapshot& plan) {
  const Procure none;
  const std::vector<Observer*> no_observers;
  const RunOptions options{.sample_durations = false};
  Simulation simulation(none, options, no_observers);
  simulation.load(plan);
  simulation.run_loaded(options.seed);
  schedule::Schedule out = plan.schedule;
  out.makespan = plan.state.now;
  for (auto& a : out.assignments) {
    const auto r = simulation.records().find(plan.cell.node(a.task).name);
    if (r == simulation.records().end() || !r->second.end) return std::nullopt;
    a.start = *r->second.start;
    a.end = *r->second.end;
    out.makespan = std::max(out.makespan, a.end);
  }
  if (out.status == schedule::Status::optimal && out.makespan > plan.schedule.makespan)
    out.status = schedule::Status::feasible;
  return out;
}

std::expected<RunResult, model::Error> run(const model::Cell& cell, const model::Scenario& scenario,
                                           const Procure& procure, const RunOptions& options,
                                           const std::vector<Observer*>& observers) {
  Simulation simulation(procure, options, observers);
  return simulation.run(cell, scenario);
}

}  // namespace mend::execute
