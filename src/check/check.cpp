#include <mend/check/check.hpp>

#include <mend/model/number.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mend::check {
namespace {

using model::AgentId;
using model::Cell;
using model::NodeId;
using model::NodeKind;
using model::TaskStatus;

constexpr double infinity = std::numeric_limits<double>::infinity();
// More than this many errors of one rule are summarised: a garbage schedule should not print 10 000 lines.
constexpr std::size_t max_per_rule = 20;

std::string t(double seconds) { return model::format_number(seconds) + " s"; }

// One interval of work: from the schedule, or a done task's recorded interval from the state.
struct Slot {
  NodeId task;
  AgentId agent;
  double start = 0;
  double end = 0;
};

class Checker {
 public:
  Checker(const Cell& cell, const model::ExecutionState& state, const schedule::Schedule& schedule,
          const CheckOptions& options)
      : cell_(cell), state_(state), schedule_(schedule), options_(options) {}

  model::Diagnostics run() {
    collect_htn();
    collect_windows();
    compute_blocked();
    collect_slots();
    check_blocked_list();
    check_missing();
    check_each_slot();
    check_agent_overlap();
    check_htn_order();
    check_precedences();
    if (options_.check_claims) check_claims();
    for (const auto& [code, count] : suppressed_)
      out_.error(code, std::to_string(count) + " more '" + code + "' errors not shown", {}, {},
                 "fix the errors above first");
    return std::move(out_);
  }

 private:
  bool less(double a, double b) const {  // a < b beyond the tolerance
    return a < b - options_.tolerance * std::max(1.0, std::abs(b));
  }
  bool same(double a, double b) const { return !less(a, b) && !less(b, a); }

  void error(const std::string& code, std::string message, std::string path, std::string hint) {
    if (++counts_[code] > max_per_rule) {
      ++suppressed_[code];
      return;
    }
    out_.error(code, std::move(message), {}, std::move(path), std::move(hint));
  }
  std::string path(NodeId id) const { return cell_.path(id); }
  std::string name(AgentId id) const {
    return id.valid() && id.index() < cell_.agents.size() ? cell_.agent(id).name
                                                          : "#" + std::to_string(id.value);
  }

  void collect_htn() {
    in_htn_.assign(cell_.nodes.size(), false);
    for (NodeId id : cell_.preorder()) in_htn_[id.index()] = true;
    for (NodeId id : cell_.preorder())
      if (cell_.node(id).kind == NodeKind::atomic) atomic_.push_back(id);
  }

  // Per agent: the windows it is away, including agents the cell itself marks unavailable (away for good).
  void collect_windows() {
    windows_.assign(cell_.agents.size(), {});
    for (std::size_t a = 0; a < cell_.agents.size(); ++a)
      if (cell_.agents[a].state == model::AgentState::unavailable) windows_[a].push_back({-infinity, infinity});
    for (const auto& w : state_.unavailable)
      if (w.agent.valid() && w.agent.index() < cell_.agents.size())
        windows_[w.agent.index()].push_back({w.from, w.until.value_or(infinity)});
  }
  // Away from `now` (or earlier) with no known return: no work can be planned on it.
  bool gone(AgentId agent) const {
    for (const auto& [from, until] : windows_[agent.index()])
      if (until == infinity && !less(state_.now, from)) return true;
    return false;
  }

  // Blocked = still to do, every capable agent gone; then everything ordered after a blocked task.
  void compute_blocked() {
    blocked_.assign(cell_.nodes.size(), false);
    blocked_reason_.assign(cell_.nodes.size(), {});
    for (NodeId task : atomic_) {
      auto status = state_.status(task);
      if (status == TaskStatus::done || status == TaskStatus::running) continue;
      const auto& caps = cell_.node(task).capabilities;
      bool all_gone = !caps.empty();
      for (const auto& c : caps)
        if (!c.agent.valid() || c.agent.index() >= cell_.agents.size() || !gone(c.agent)) all_gone = false;
      if (all_gone) {
        blocked_[task.index()] = true;
        blocked_reason_[task.index()] = "every capable agent is unavailable with no return time";
      }
    }
    // Propagate to a fixpoint through sequential siblings and extra precedences.
    for (bool changed = true; changed;) {
      changed = false;
      auto mark = [&](NodeId task, NodeId because) {
        if (blocked_[task.index()]) return;
        auto status = state_.status(task);
        if (status == TaskStatus::done || status == TaskStatus::running) return;
        blocked_[task.index()] = true;
        blocked_reason_[task.index()] = "must follow blocked task '" + path(because) + "'";
        changed = true;
      };
      for (NodeId id : cell_.preorder()) {
        const auto& node = cell_.node(id);
        if (node.kind != NodeKind::sequential) continue;
        NodeId first_blocked;
        for (NodeId child : node.children) {
          auto tasks = cell_.atomic_tasks(child);
          if (first_blocked.valid())
            for (NodeId task : tasks) mark(task, first_blocked);
          else
            for (NodeId task : tasks)
              if (blocked_[task.index()]) {
                first_blocked = task;
                break;
              }
        }
      }
      for (const auto& p : cell_.precedences)
        if (valid_node(p.before) && valid_node(p.after) && blocked_[p.before.index()])
          mark(p.after, p.before);
    }
  }
  bool valid_node(NodeId id) const { return id.valid() && id.index() < cell_.nodes.size(); }

  void collect_slots() {
    slot_of_.assign(cell_.nodes.size(), -1);
    for (const auto& a : schedule_.assignments) {
      if (!valid_node(a.task) || !in_htn_[a.task.index()]) {
        error("unknown-task", "the schedule assigns a task that is not in the cell's HTN (id " +
                                  std::to_string(a.task.value) + ")",
              {}, "remove the assignment or schedule against the cell it was made for");
        continue;
      }
      if (cell_.node(a.task).kind != NodeKind::atomic) {
        error("not-atomic", "composite node '" + path(a.task) + "' (" +
                                std::string(model::to_string(cell_.node(a.task).kind)) + ") is assigned to an agent",
              path(a.task), "assign only atomic tasks; composite nodes are spans of their children");
        continue;
      }
      if (!a.agent.valid() || a.agent.index() >= cell_.agents.size()) {
        error("unknown-agent", "task '" + path(a.task) + "' is assigned to an agent that is not in the cell",
              path(a.task), "use one of the cell's agents");
        continue;
      }
      if (slot_of_[a.task.index()] >= 0) {
        const auto& first = slots_[static_cast<std::size_t>(slot_of_[a.task.index()])];
        error("scheduled-twice", "task '" + path(a.task) + "' is scheduled twice: on " + name(first.agent) + " at " +
                                     t(first.start) + " and on " + name(a.agent) + " at " + t(a.start),
              path(a.task), "keep exactly one assignment per atomic task");
        continue;
      }
      slot_of_[a.task.index()] = static_cast<int>(slots_.size());
      slots_.push_back({a.task, a.agent, a.start, a.end});
    }
    // Done tasks the schedule leaves out still occupy their agent and order their siblings.
    for (const auto& [task, progress] : state_.tasks) {
      if (progress.status != TaskStatus::done || !valid_node(task) || slot_of_[task.index()] >= 0) continue;
      if (!progress.start || !progress.end || !progress.agent.valid()) continue;
      slot_of_[task.index()] = static_cast<int>(slots_.size());
      slots_.push_back({task, progress.agent, *progress.start, *progress.end});
      from_state_.push_back(slots_.size() - 1);
    }
  }

  void check_blocked_list() {
    std::vector<bool>& listed = listed_;
    listed.assign(cell_.nodes.size(), false);
    for (const auto& b : schedule_.blocked) {
      if (!valid_node(b.task) || !in_htn_[b.task.index()]) {
        error("unknown-task", "a blocked entry names a task that is not in the cell's HTN", {},
              "list only the cell's atomic tasks as blocked");
        continue;
      }
      listed[b.task.index()] = true;
      if (!blocked_[b.task.index()]) {
        std::string who;
        for (const auto& c : cell_.node(b.task).capabilities)
          if (c.agent.valid() && c.agent.index() < cell_.agents.size() && !gone(c.agent)) {
            who = name(c.agent);
            break;
          }
        error("not-blocked", "task '" + path(b.task) + "' is listed as blocked but is not: " +
                                 (who.empty() ? std::string("nothing blocks it") : who + " can still do it") +
                                 " and no blocked task must precede it",
              path(b.task), "schedule it");
      }
      if (slot_of_[b.task.index()] >= 0 && state_.status(b.task) != TaskStatus::done)
        error("blocked-scheduled", "task '" + path(b.task) + "' is both listed as blocked and scheduled",
              path(b.task), "either schedule it or list it as blocked, not both");
    }
    for (NodeId task : atomic_) {
      if (!blocked_[task.index()] || listed[task.index()]) continue;
      if (slot_of_[task.index()] >= 0)
        error("blocked-scheduled", "task '" + path(task) + "' is scheduled but is blocked: " +
                                       blocked_reason_[task.index()],
              path(task), "list it as blocked; it cannot run until an agent returns");
      else
        error("blocked-missing", "task '" + path(task) + "' is neither scheduled nor listed as blocked (" +
                                     blocked_reason_[task.index()] + ")",
              path(task), "list it among the blocked tasks with its reason");
    }
  }

  void check_missing() {
    for (NodeId task : atomic_) {
      if (blocked_[task.index()] || listed_[task.index()] || slot_of_[task.index()] >= 0) continue;
      auto status = state_.status(task);
      std::string what = status == TaskStatus::pending ? "pending" : std::string(model::to_string(status));
      error("missing-task", "task '" + path(task) + "' (" + what + ") is not scheduled", path(task),
            status == TaskStatus::done ? "give the done task its agent, start and end in the state"
                                       : "assign it to a capable agent");
    }
  }

  void check_each_slot() {
    std::vector<bool> recorded(slots_.size(), false);
    for (std::size_t i : from_state_) recorded[i] = true;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const Slot& s = slots_[i];
      const std::string p = path(s.task);
      if (recorded[i]) continue;  // the state's own history, checked by the state loader
      if (s.start < 0 || s.end < 0 || !std::isfinite(s.start) || !std::isfinite(s.end))
        error("negative-time", "task '" + p + "' has start " + t(s.start) + " and end " + t(s.end), p,
              "times are seconds from the start of the run, >= 0");
      auto status = state_.status(s.task);
      auto progress = state_.tasks.find(s.task);
      if (status == TaskStatus::done) {
        const auto& rec = progress->second;
        if (rec.agent != s.agent || !rec.start || !rec.end || !same(*rec.start, s.start) || !same(*rec.end, s.end))
          error("done-changed", "done task '" + p + "' is scheduled on " + name(s.agent) + " " + t(s.start) + ".." +
                                    t(s.end) + " but the state records " + name(rec.agent) + " " +
                                    t(rec.start.value_or(NAN)) + ".." + t(rec.end.value_or(NAN)),
                p, "keep done tasks exactly as the state records them");
        continue;
      }
      const auto* cap = cell_.capability(s.task, s.agent);
      if (cap == nullptr) {
        error("not-capable", "task '" + p + "' is assigned to " + name(s.agent) + ", which cannot do it",
              p, "assign it to an agent listed in its task model");
        continue;
      }
      if (!cap->duration) {
        error("no-duration", "task '" + p + "' has no duration on " + name(s.agent), p,
              "give the task model a duration for this agent");
        continue;
      }
      const double mean = cap->duration->mean();
      if (status == TaskStatus::running) {
        const auto& rec = progress->second;
        const double expected_end = std::max(rec.start.value_or(0) + mean, state_.now);
        if (rec.agent != s.agent || !rec.start || !same(*rec.start, s.start) || !same(s.end, expected_end))
          error("running-changed", "running task '" + p + "' is scheduled on " + name(s.agent) + " " + t(s.start) +
                                       ".." + t(s.end) + " but it runs on " + name(rec.agent) + " since " +
                                       t(rec.start.value_or(NAN)) + " and ends at " + t(expected_end),
                p, "keep a running task's agent and start; it ends at start + duration (or now if overdue)");
        continue;
      }
      if (!same(s.end - s.start, mean))
        error("wrong-duration", "task '" + p + "' lasts " + t(s.end - s.start) + " on " + name(s.agent) +
                                    " but its duration there is " + t(mean),
              p, "set end = start + the agent's mean duration");
      if (less(s.start, state_.now))
        error("before-now", "task '" + p + "' (" + std::string(model::to_string(status)) + ") starts at " +
                                t(s.start) + ", before now = " + t(state_.now),
              p, "pending work starts at or after now");
      for (const auto& [from, until] : windows_[s.agent.index()])
        if (less(from, s.end) && less(s.start, until) && less(s.start, s.end))
          error("unavailable-agent", "task '" + p + "' runs on " + name(s.agent) + " " + t(s.start) + ".." +
                                         t(s.end) + " while the agent is unavailable from " + t(from) +
                                         (until == infinity ? std::string(" with no return time")
                                                            : " until " + t(until)),
                p, "move it outside the window or to another capable agent");
    }
  }

  // Positive-length overlap: zero-length tasks never overlap anything.
  bool overlap(const Slot& a, const Slot& b) const {
    return less(std::max(a.start, b.start), std::min(a.end, b.end));
  }

  void check_agent_overlap() {
    std::vector<std::vector<std::size_t>> per_agent(cell_.agents.size());
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (slots_[i].agent.valid() && slots_[i].agent.index() < cell_.agents.size())
        per_agent[slots_[i].agent.index()].push_back(i);
    for (std::size_t a = 0; a < per_agent.size(); ++a) {
      auto& list = per_agent[a];
      std::sort(list.begin(), list.end(), [&](std::size_t x, std::size_t y) {
        return slots_[x].start != slots_[y].start ? slots_[x].start < slots_[y].start : x < y;
      });
      // Compare each task with the latest-ending earlier one: catches every agent that runs two at once.
      std::optional<std::size_t> longest;
      for (std::size_t i : list) {
        if (longest && overlap(slots_[*longest], slots_[i]))
          error("agent-overlap", "agent " + cell_.agents[a].name + " runs '" + path(slots_[*longest].task) + "' " +
                                     t(slots_[*longest].start) + ".." + t(slots_[*longest].end) + " and '" +
                                     path(slots_[i].task) + "' " + t(slots_[i].start) + ".." + t(slots_[i].end) +
                                     " at the same time",
                path(slots_[i].task), "an agent does one task at a time: start it after the other ends");
        if (!longest || slots_[i].end > slots_[*longest].end) longest = i;
      }
    }
  }

  struct Span {
    double min_start = infinity;
    double max_end = -infinity;
    std::size_t first = 0;  // slot with min_start
    std::size_t last = 0;   // slot with max_end
    bool empty() const { return min_start == infinity; }
    void add(std::size_t i, const Slot& s) {
      if (s.start < min_start) min_start = s.start, first = i;
      if (s.end > max_end) max_end = s.end, last = i;
    }
  };

  std::vector<std::size_t> slots_under(NodeId node) const {
    std::vector<std::size_t> out;
    for (NodeId task : cell_.atomic_tasks(node))
      if (slot_of_[task.index()] >= 0) out.push_back(static_cast<std::size_t>(slot_of_[task.index()]));
    return out;
  }

  void check_htn_order() {
    for (NodeId id : cell_.preorder()) {
      const auto& node = cell_.node(id);
      if (node.kind == NodeKind::sequential) check_sequential(id);
      if (node.kind == NodeKind::independent) check_independent(id);
    }
  }

  // Every task under an earlier child ends before any task under a later child starts.
  void check_sequential(NodeId id) {
    const auto& node = cell_.node(id);
    Span before;  // over all earlier children
    std::size_t before_child = 0;
    for (std::size_t c = 0; c < node.children.size(); ++c) {
      Span here;
      for (std::size_t i : slots_under(node.children[c])) here.add(i, slots_[i]);
      if (here.empty()) continue;
      if (!before.empty() && less(here.min_start, before.max_end)) {
        const Slot& early = slots_[here.first];
        const Slot& late = slots_[before.last];
        error("sequential-order", "task '" + path(early.task) + "' starts at " + t(early.start) + " but '" +
                                      path(late.task) + "', under an earlier child of sequential node '" + path(id) +
                                      "', ends at " + t(late.end),
              path(early.task), "start it at or after " + t(late.end) + " (child " + std::to_string(c + 1) +
                                    " of '" + node.name + "' must follow child " + std::to_string(before_child + 1) +
                                    ")");
      }
      if (here.max_end > before.max_end) before_child = c;
      before.add(here.last, slots_[here.last]);
    }
  }

  // No task under one child overlaps a task under another child.
  void check_independent(NodeId id) {
    const auto& node = cell_.node(id);
    std::vector<std::pair<std::size_t, std::size_t>> items;  // slot, child
    for (std::size_t c = 0; c < node.children.size(); ++c)
      for (std::size_t i : slots_under(node.children[c])) items.emplace_back(i, c);
    std::sort(items.begin(), items.end(), [&](const auto& x, const auto& y) {
      return slots_[x.first].start != slots_[y.first].start ? slots_[x.first].start < slots_[y.first].start
                                                            : x.first < y.first;
    });
    // The latest-ending earlier slot, and the latest-ending one from a different child than it.
    struct Best {
      std::size_t slot = 0, child = 0;
      bool set = false;
    } best, second;
    for (const auto& [i, c] : items) {
      const Best& rival = best.set && best.child != c ? best : second;
      if (rival.set && overlap(slots_[rival.slot], slots_[i])) {
        const Slot& a = slots_[rival.slot];
        const Slot& b = slots_[i];
        error("independent-overlap", "task '" + path(b.task) + "' " + t(b.start) + ".." + t(b.end) +
                                         " overlaps '" + path(a.task) + "' " + t(a.start) + ".." + t(a.end) +
                                         ", which is under another child of independent node '" + path(id) + "'",
              path(b.task), "children of an independent node may come in any order but must not overlap in time");
      }
      const double end = slots_[i].end;
      if (!best.set || end > slots_[best.slot].end) {
        if (best.set && best.child != c) second = best;
        best = {i, c, true};
      } else if (c != best.child && (!second.set || end > slots_[second.slot].end)) {
        second = {i, c, true};
      }
    }
  }

  void check_precedences() {
    for (const auto& p : cell_.precedences) {
      if (!valid_node(p.before) || !valid_node(p.after)) continue;
      int b = slot_of_[p.before.index()], a = slot_of_[p.after.index()];
      if (b < 0 || a < 0) continue;
      const Slot& first = slots_[static_cast<std::size_t>(b)];
      const Slot& then = slots_[static_cast<std::size_t>(a)];
      if (less(then.start, first.end))
        error("precedence", "task '" + path(then.task) + "' starts at " + t(then.start) + " before '" +
                                path(first.task) + "' ends at " + t(first.end) + " (an extra precedence of the cell)",
              path(then.task), "start it at or after " + t(first.end));
    }
  }

  void check_claims() {
    double max_end = 0;
    for (const auto& s : slots_) max_end = std::max(max_end, s.end);
    if (!same(schedule_.makespan, max_end))
      error("makespan", "the schedule claims makespan " + t(schedule_.makespan) + " but its last task ends at " +
                            t(max_end),
            {}, "makespan = the latest end of any task");
    if (less(schedule_.makespan, schedule_.lower_bound))
      error("bound-above-makespan", "the lower bound " + t(schedule_.lower_bound) + " exceeds the makespan " +
                                        t(schedule_.makespan),
            {}, "a lower bound can never exceed a feasible makespan: the bound computation is wrong");
    if (schedule_.status == schedule::Status::optimal && !same(schedule_.makespan, schedule_.lower_bound))
      error("status-optimal", "the schedule claims to be optimal but its makespan " + t(schedule_.makespan) +
                                  " differs from its lower bound " + t(schedule_.lower_bound),
            {}, "report 'feasible', or raise the bound to the proven optimum");
  }

  const Cell& cell_;
  const model::ExecutionState& state_;
  const schedule::Schedule& schedule_;
  const CheckOptions& options_;
  model::Diagnostics out_;
  std::map<std::string, std::size_t> counts_, suppressed_;
  std::vector<bool> in_htn_;
  std::vector<NodeId> atomic_;
  std::vector<std::vector<std::pair<double, double>>> windows_;
  std::vector<bool> blocked_;
  std::vector<bool> listed_;  // named in Schedule::blocked
  std::vector<std::string> blocked_reason_;
  std::vector<Slot> slots_;
  std::vector<int> slot_of_;
  std::vector<std::size_t> from_state_;
};

}  // namespace

model::Diagnostics check_schedule(const model::Cell& cell, const model::ExecutionState& state,
                                  const schedule::Schedule& schedule, const CheckOptions& options) {
  return Checker(cell, state, schedule, options).run();
}

}  // namespace mend::check
