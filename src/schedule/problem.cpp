#include "problem.hpp"

#include <mend/model/number.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <set>
#include <string>

namespace mend::schedule::detail {
namespace {

// Whole ticks up to the rounding error of the division (a few units in the last place); a relative
// tolerance any coarser would take 600000.5 s for a whole number of seconds.
bool representable(double value, double resolution) {
  const double ticks = value / resolution;
  return std::abs(ticks - std::round(ticks)) <= 1e-9 + 1e-15 * std::abs(ticks);
}

double pick_resolution(const model::Cell& cell, const model::ExecutionState& state) {
  std::vector<double> values{state.now};
  for (const auto& node : cell.nodes)
    for (const auto& cap : node.capabilities)
      if (cap.duration) values.push_back(cap.duration->mean());
  for (const auto& [task, progress] : state.tasks) {
    if (progress.start) values.push_back(*progress.start);
    if (progress.end) values.push_back(*progress.end);
  }
  for (const auto& window : state.unavailable) {
    values.push_back(window.from);
    if (window.until) values.push_back(*window.until);
  }
  // Down to a microsecond: a clock of milliseconds made sub-millisecond durations 0 and failed the checker.
  // Rounded to a microsecond, a time is off by at most 0.5 µs, inside the checker's tolerance of 1 µs.
  for (double resolution : {1.0, 0.1, 0.01, 0.001, 1e-4, 1e-5, 1e-6})
    if (std::all_of(values.begin(), values.end(), [&](double v) { return representable(v, resolution); }))
      return resolution;
  return 1e-6;
}

model::Error error_at(const model::Cell& cell, model::NodeId node, std::string code, std::string message,
                      std::string hint) {
  model::Error error;
  error.message = cell.path(node) + ": " + message;
  error.details.error(std::move(code), std::move(message), cell.node(node).mark, cell.path(node), std::move(hint));
  return error;
}

// Every time and duration the plan uses within the model's range, and the horizon within max_horizon
// ticks (see problem.hpp): cells and states from mend's readers always pass, other callers' may not.
std::optional<model::Error> out_of_range(const model::Cell& cell, const model::ExecutionState& state,
                                         double resolution) {
  model::Diagnostics found;
  double latest = 0;  // the latest time of the state
  auto time = [&](double seconds, const std::string& what) {
    if (auto problem = model::time_range_problem(seconds))
      found.error("time-out-of-range", what + " is " + model::format_number(seconds) + " s: " + *problem, {}, {},
                  model::time_range_hint());
    else
      latest = std::max(latest, std::abs(seconds));
  };
  time(state.now, "the execution state's now");
  for (const auto& [task, progress] : state.tasks) {
    const std::string name = task.index() < cell.nodes.size() ? cell.node(task).name : "?";
    if (progress.start) time(*progress.start, "the start of task '" + name + "' in the execution state");
    if (progress.end) time(*progress.end, "the end of task '" + name + "' in the execution state");
  }
  for (const auto& window : state.unavailable) {
    time(window.from, "the start of an unavailability window");
    if (window.until) time(*window.until, "the end of an unavailability window");
  }
  double work = 0;  // every task at its slowest agent
  for (model::NodeId id : cell.atomic_tasks()) {
    const model::Node& node = cell.node(id);
    double slowest = 0;
    for (const auto& cap : node.capabilities) {
      if (!cap.duration) continue;
      const double mean = cap.duration->mean();
      if (auto problem = model::time_range_problem(mean))
        found.error("time-out-of-range", "a duration of task '" + node.name + "' is " + model::format_number(mean) +
                                             " s: " + *problem,
                    cap.mark.known() ? cap.mark : node.mark, cell.path(id), model::time_range_hint());
      else
        slowest = std::max(slowest, mean);
    }
    work += slowest;
  }
  const double horizon = (latest + work) / resolution;  // in double: cannot overflow, exact enough to compare
  if (!found.has_errors() && !(horizon <= static_cast<double>(max_horizon)))
    found.error("horizon-too-long",
                "the work to plan (" + model::format_number(latest + work) + " s at a resolution of " +
                    model::format_number(resolution) + " s) does not fit the planner's clock of " +
                    model::format_number(static_cast<double>(max_horizon)) + " ticks",
                {}, {}, "plan fewer or shorter tasks, or a coarser resolution");
  if (!found.has_errors()) return std::nullopt;
  model::Error error;
  error.message = found.items.front().message;
  error.details = std::move(found);
  return error;
}

}  // namespace

std::expected<Problem, model::Error> compile(const model::Cell& cell, const model::ExecutionState& state,
                                             double resolution) {
  Problem p;
  p.resolution = resolution > 0 ? resolution : pick_resolution(cell, state);
  if (!cell.root.valid()) {
    model::Error error;
    error.message = "the cell has no HTN root: add a root node";
    error.details.error("no-root", "the cell has no HTN root", {}, {}, "add a root node");
    return std::unexpected(error);
  }
  if (auto error = out_of_range(cell, state, p.resolution)) return std::unexpected(std::move(*error));
  const double res = p.resolution;
  auto ticks = [res](double seconds) { return static_cast<Time>(std::llround(seconds / res)); };
  auto ticks_up = [res](double seconds) { return static_cast<Time>(std::ceil(seconds / res - 1e-6)); };
  p.now = ticks_up(state.now);
  p.agent_count = cell.agents.size();
  p.job_of_node.assign(cell.nodes.size(), no_job);

  // Agents away for good get no new work; known windows are holes in their time.
  const std::vector<bool> gone = model::away_for_good(cell, state);
  for (const auto& window : state.unavailable) {
    if (!window.agent.valid() || window.agent.index() >= cell.agents.size()) continue;
    if (window.until && *window.until > window.from)
      p.windows.push_back({window.agent.value, static_cast<Time>(std::floor(window.from / res + 1e-6)),
                           ticks_up(*window.until)});
  }

  const auto tasks = cell.atomic_tasks();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const model::NodeId id = tasks[i];
    const model::Node& node = cell.node(id);
    Job job;
    job.node = id;
    const auto it = state.tasks.find(id);
    const model::TaskStatus status = it == state.tasks.end() ? model::TaskStatus::pending : it->second.status;
    job.origin = status;
    if (status == model::TaskStatus::done) {
      job.kind = JobKind::fixed;
      const auto& progress = it->second;
      if (progress.start && progress.end && progress.agent.valid()) {
        job.fixed_start = ticks(*progress.start);
        job.fixed_end = ticks(*progress.end);
        job.fixed_agent = progress.agent.value;
        job.emit = true;
      } else {
        job.fixed_start = job.fixed_end = std::min<Time>(p.now, progress.end ? ticks(*progress.end) : p.now);
      }
    } else if (status == model::TaskStatus::running) {
      const auto& progress = it->second;
      if (!progress.agent.valid() || progress.agent.index() >= cell.agents.size() || !progress.start)
        return std::unexpected(error_at(cell, id, "running-incomplete", "a running task needs its agent and start time",
                                        "give the agent and start of the running task in the execution state"));
      const auto* cap = cell.capability(id, progress.agent);
      const double duration = cap && cap->duration ? cap->duration->mean() : 0.0;
      job.kind = JobKind::fixed;
      job.fixed_agent = progress.agent.value;
      job.fixed_start = ticks(*progress.start);
      job.fixed_end = std::max(job.fixed_start + ticks(duration), p.now);
      job.occupies = true;
      job.emit = true;
    } else {
      if (node.capabilities.empty())
        return std::unexpected(error_at(cell, id, "no-capable-agent", "the task has no capable agent",
                                        "add an agent model (agent and duration) to the task"));
      bool any_duration = false;
      for (const auto& cap : node.capabilities) {
        if (!cap.duration || !cap.agent.valid() || cap.agent.index() >= cell.agents.size()) continue;
        any_duration = true;
        if (cap.duration->mean() < 0)
          return std::unexpected(error_at(cell, id, "negative-duration", "a duration is negative",
                                          "give every agent of the task a duration >= 0"));
        if (gone[cap.agent.index()]) continue;
        job.options.push_back({cap.agent.value, ticks(cap.duration->mean())});
      }
      if (!any_duration)
        return std::unexpected(error_at(cell, id, "no-duration", "no capable agent of the task has a duration",
                                        "add a duration for at least one agent of the task"));
      std::stable_sort(job.options.begin(), job.options.end(),
                       [](const Option& a, const Option& b) { return a.duration < b.duration; });
      job.release = p.now;
      ++p.task_count;
    }
    p.job_of_node[id.index()] = static_cast<std::uint32_t>(p.jobs.size());
    p.jobs.push_back(std::move(job));
  }

  // Jobs under each node, computed bottom-up over the pre-order (children after parents).
  const auto order = cell.preorder();
  std::vector<std::vector<std::uint32_t>> under(cell.nodes.size());
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const model::Node& node = cell.node(*it);
    auto& list = under[it->index()];
    if (node.kind == model::NodeKind::atomic) {
      if (p.job_of_node[it->index()] != no_job) list.push_back(p.job_of_node[it->index()]);
      continue;
    }
    for (auto child : node.children) list.insert(list.end(), under[child.index()].begin(), under[child.index()].end());
  }

  auto add_edge = [&p](std::uint32_t from, std::uint32_t to) {
    if (p.jobs[to].kind == JobKind::fixed) return;  // the past is not re-ordered
    p.jobs[from].succ.push_back(to);
    p.jobs[to].pred.push_back(from);
  };
  for (auto id : order) {
    const model::Node& node = cell.node(id);
    if (node.kind == model::NodeKind::independent) {
      const auto group = static_cast<std::uint32_t>(p.group_count++);
      for (std::size_t c = 0; c < node.children.size(); ++c)
        for (auto job : under[node.children[c].index()])
          p.jobs[job].groups.push_back({group, static_cast<std::uint32_t>(c)});
    } else if (node.kind == model::NodeKind::sequential) {
      for (std::size_t c = 0; c + 1 < node.children.size(); ++c) {
        const auto& before = under[node.children[c].index()];
        const auto& after = under[node.children[c + 1].index()];
        if (before.empty() || after.empty()) continue;
        Job milestone;
        milestone.kind = JobKind::milestone;
        const auto m = static_cast<std::uint32_t>(p.jobs.size());
        p.jobs.push_back(std::move(milestone));
        for (auto job : before) add_edge(job, m);
        for (auto job : after) add_edge(m, job);
      }
    }
  }
  for (const auto& precedence : cell.precedences) {
    if (!precedence.before.valid() || !precedence.after.valid() || precedence.before.index() >= cell.nodes.size() ||
        precedence.after.index() >= cell.nodes.size())
      continue;
    const auto from = p.job_of_node[precedence.before.index()];
    const auto to = p.job_of_node[precedence.after.index()];
    if (from != no_job && to != no_job) add_edge(from, to);
  }

  // Kahn's topological order; what remains is on a cycle.
  std::vector<std::uint32_t> indegree(p.jobs.size());
  for (std::size_t j = 0; j < p.jobs.size(); ++j) indegree[j] = static_cast<std::uint32_t>(p.jobs[j].pred.size());
  for (std::uint32_t j = 0; j < p.jobs.size(); ++j)
    if (indegree[j] == 0) p.topo.push_back(j);
  for (std::size_t head = 0; head < p.topo.size(); ++head)
    for (auto s : p.jobs[p.topo[head]].succ)
      if (--indegree[s] == 0) p.topo.push_back(s);
  if (p.topo.size() != p.jobs.size()) {
    model::Error error;
    std::string names;
    int listed = 0;
    for (std::size_t j = 0; j < p.jobs.size() && listed < 5; ++j)
      if (indegree[j] > 0 && p.jobs[j].node.valid()) {
        names += (listed++ ? ", " : "") + cell.path(p.jobs[j].node);
      }
    error.message = "the task order has a cycle (sequential order plus extra precedences) through " + names;
    error.details.error("precedence-cycle", error.message, {}, names,
                        "remove one of the extra precedences between these tasks");
    return std::unexpected(error);
  }

  // The model's blocking rule decides the tasks; a milestone is blocked when a task before it is, so that
  // everything after a blocked job is blocked too.
  p.blocked = model::blocked_tasks(cell, state);
  for (const auto& b : p.blocked) {
    p.jobs[p.job_of_node[b.task.index()]].blocked = true;
    --p.task_count;
  }
  for (auto j : p.topo) {
    Job& job = p.jobs[j];
    if (job.kind != JobKind::milestone) continue;
    job.blocked = std::any_of(job.pred.begin(), job.pred.end(), [&p](std::uint32_t q) { return p.jobs[q].blocked; });
  }
  return p;
}

}  // namespace mend::schedule::detail
