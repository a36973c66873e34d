#include "transaction.hpp"

#include <mend/model/id_text.hpp>
#include <mend/model/number.hpp>
#include <mend/model/validate.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <unordered_map>

namespace mend::procedure {
namespace {

// Verbs of assembly-cell recovery tasks; a task whose id starts with none of these gets a warning.
constexpr std::array<std::string_view, 97> verbs{
    "adjust",   "align",      "apply",     "assemble",   "attach",     "bring",     "calibrate",   "call",
    "carry",    "check",      "clean",     "clear",      "close",      "confirm",   "connect",     "deliver",
    "detach",   "disassemble", "discard",  "disconnect", "dispose",    "drill",     "drop",        "fasten",
    "fetch",    "find",       "fix",       "flip",       "get",        "glue",      "grasp",       "grip",
    "hold",     "inspect",    "insert",    "install",    "lift",       "load",      "locate",      "loosen",
    "lower",    "measure",    "monitor",   "mount",      "move",       "notify",    "open",        "pick",
    "place",    "position",   "press",     "pull",       "push",       "put",       "reattach",    "reattempt",
    "recalibrate", "redo",    "refill",    "reinsert",   "release",    "reload",    "remove",      "repair",
    "replace",  "report",     "request",   "rescrew",    "reset",      "restart",   "retighten",   "retry",
    "return",   "rotate",     "scan",      "screw",      "search",     "secure",    "test",        "tighten",
    "transport", "trouble",   "troubleshoot", "undo",    "unfasten",   "uninstall", "unload",      "unmount",
    "unscrew",  "verify",     "wait",      "weld",       "wipe",       "alert",     "reposition",  "swap",
    "revert"};
// Verbs that take a part from one place to another; `move` and `return` only as "move_to_..." /
// "return_to_...", since "move_away" is an arm's motion, not a trip.
constexpr std::array<std::string_view, 5> transport_verbs{"transport", "carry", "bring", "deliver", "fetch"};
constexpr std::array<std::string_view, 2> trip_verbs{"move", "return"};

std::size_t edit_distance(std::string_view a, std::string_view b) {
  if (a.size() > 64 || b.size() > 64) return 99;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" when a candidate is close to what was written.
template <class Range, class Name>
std::string suggestion(std::string_view written, const Range& candidates, Name name) {
  std::string best;
  std::size_t best_distance = 4;
  for (const auto& c : candidates) {
    const std::string& n = name(c);
    const std::size_t d = edit_distance(written, n);
    if (d < best_distance) {
      best_distance = d;
      best = n;
    }
  }
  return best.empty() ? std::string() : "did you mean '" + best + "'? ";
}

std::string agent_list(const model::Cell& cell, std::optional<bool> movers_only = {}) {
  std::string out;
  std::size_t shown = 0;
  for (const auto& a : cell.agents) {
    if (movers_only && *movers_only && a.kind == model::AgentKind::robot) continue;
    if (shown++ == 10) {
      out += ", ...";
      break;
    }
    out += (out.empty() ? "" : ", ") + a.name;
  }
  return out.empty() ? "none" : out;
}

bool kind_rules_apply(const model::Cell& cell) {
  return cell.stations.size() >= 2 ||
         std::any_of(cell.agents.begin(), cell.agents.end(),
                     [](const model::Agent& a) { return a.kind == model::AgentKind::mobile; });
}

class Run {
 public:
  Run(const Procedure& p, const model::Cell& cell, const model::ExecutionState* state, const ValidateOptions& options)
      : p_(p), options_(options), has_state_(state != nullptr) {
    out_.cell = cell;
    if (state) out_.state = *state;
  }

  detail::Outcome go() {
    auto& d = out_.diagnostics;
    if (p_.operations.empty()) {
      d.error("empty-procedure", "procedure '" + p_.name + "' has no operations", p_.mark, {},
              "add at least one toolset.add_node / add_agent_model / set_agent_state call");
      return std::move(out_);
    }
    if (p_.operations.size() > options_.max_operations) {
      d.error("too-many-operations",
              "procedure '" + p_.name + "' has " + std::to_string(p_.operations.size()) +
                  " operations, more than the limit of " + std::to_string(options_.max_operations),
              p_.mark, {}, "a recovery is a short program: group tasks or split the procedure");
      return std::move(out_);
    }
    if (!out_.cell.root.valid() || out_.cell.root.index() >= out_.cell.nodes.size()) {
      d.error("no-root", "the cell has no HTN root to attach the procedure to", p_.mark, {}, "load a valid cell");
      return std::move(out_);
    }
    before_ = model::validate(out_.cell, {options_.allow_missing_durations});
    auto planning = resolve_planning_node(p_, out_.cell, options_);
    if (planning) {
      planning_ = *planning;
      out_.planning_node = out_.cell.path(*planning);
    } else {
      planning_error_ = planning.error().message;
    }
    for (std::size_t i = 0; i < p_.operations.size(); ++i) {
      index_ = i;
      const Operation& op = p_.operations[i];
      if (const auto* a = std::get_if<AddNode>(&op.op)) add_node(*a, op);
      else if (const auto* m = std::get_if<AddAgentModel>(&op.op)) add_agent_model(*m, op);
      else if (const auto* s = std::get_if<SetAgentState>(&op.op)) set_agent_state(*s, op);
    }
    finish();
    return std::move(out_);
  }

 private:
  // "operation 3 (add_node 'x')"
  std::string label(const Operation& op, std::string_view subject) const {
    return "operation " + std::to_string(index_ + 1) + " (" + std::string(op.method()) + " '" +
           std::string(subject.substr(0, 80)) + "')";
  }
  void error(const Operation& op, std::string_view subject, std::string code, const std::string& message,
             std::string hint, std::string path = {}) {
    out_.diagnostics.error(std::move(code), label(op, subject) + ": " + message, op.mark, std::move(path),
                           std::move(hint));
  }
  void warning(const Operation& op, std::string_view subject, std::string code, const std::string& message,
               std::string hint, std::string path = {}) {
    out_.diagnostics.warning(std::move(code), label(op, subject) + ": " + message, op.mark, std::move(path),
                             std::move(hint));
  }

  bool check_id(const AddNode& a, const Operation& op) {
    if (a.id.empty()) {
      error(op, a.id, "empty-id", "the new node has an empty id", "give it an id such as recovery-pick_new_part");
      return false;
    }
    if (auto problem = model::id_problem(a.id)) {  // the cell's rule, which every format carries
      error(op, a.id, "bad-id", "the id " + *problem, "use letters, digits and - _ . only");
      return false;
    }
    if (a.id.size() > options_.max_id_length) {
      error(op, a.id, "id-too-long",
            "the id has " + std::to_string(a.id.size()) + " characters, more than " +
                std::to_string(options_.max_id_length),
            "use a shorter id");
      return false;
    }
    for (char c : a.id) {
      if (static_cast<unsigned char>(c) <= ' ' || c == '/' || c == '"' || c == '\'' || c == '\\' || c == 0x7f) {
        error(op, a.id, "bad-id", "the id contains a blank, quote, slash, backslash or control character",
              "use letters, digits and - _ . only");
        return false;
      }
    }
    if (auto existing = out_.cell.find_node(a.id)) {
      auto it = added_.find(a.id);
      if (it != added_.end())
        error(op, a.id, "duplicate-id", "the id is already added by operation " + std::to_string(it->second + 1),
              "give every new node a unique id, e.g. " + a.id + "_2", out_.cell.path(*existing));
      else
        error(op, a.id, "duplicate-id", "a node with this id already exists in the cell",
              "choose a new id, e.g. " + a.id + "_2", out_.cell.path(*existing));
      return false;
    }
    return true;
  }

  // Where a node is to be inserted; invalid when the parent is unusable (reported).
  std::optional<model::NodeId> parent_of(const AddNode& a, const Operation& op) {
    if (a.parent.planning_node) {
      if (!planning_) {
        error(op, a.id, "no-planning-node", planning_error_, "pass the planning node explicitly (--planning-node)");
        return std::nullopt;
      }
      return planning_;
    }
    auto found = out_.cell.find_node(a.parent.name);
    if (!found) {
      std::vector<std::string> names;
      for (const auto& n : out_.cell.nodes) names.push_back(n.name);
      error(op, a.id, "unknown-parent", "the parent '" + a.parent.name + "' is neither in the cell nor added earlier",
            suggestion(a.parent.name, names, [](const std::string& s) -> const std::string& { return s; }) +
                "use planning_node, an existing node id, or add the parent in an earlier operation");
      return std::nullopt;
    }
    if (out_.cell.node(*found).kind == model::NodeKind::atomic) {
      error(op, a.id, "atomic-parent", "the parent '" + a.parent.name + "' is an atomic task and cannot have children",
            "attach the node under a sequential, parallel or independent node", out_.cell.path(*found));
      return std::nullopt;
    }
    return found;
  }

  // The first done or running task that would come after a node inserted at `position` under `parent`.
  std::optional<model::NodeId> done_after(model::NodeId parent, std::size_t position) const {
    if (!has_state_) return std::nullopt;
    const auto& cell = out_.cell;
    auto started = [&](model::NodeId under) -> std::optional<model::NodeId> {
      for (model::NodeId t : cell.atomic_tasks(under)) {
        auto s = out_.state.status(t);
        if (s == model::TaskStatus::done || s == model::TaskStatus::running) return t;
      }
      return std::nullopt;
    };
    // Later children of the parent, then of every sequential ancestor, come after the new node.
    std::vector<model::NodeId> chain{parent};
    for (model::NodeId up : cell.ancestors(parent)) chain.push_back(up);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const auto& node = cell.node(chain[i]);
      if (node.kind != model::NodeKind::sequential) continue;
      const auto& children = node.children;
      const std::size_t from =
          i == 0 ? position
                 : static_cast<std::size_t>(std::find(children.begin(), children.end(), chain[i - 1]) - children.begin()) + 1;
      for (std::size_t k = from; k < children.size(); ++k)
        if (auto t = started(children[k])) return t;
    }
    return std::nullopt;
  }

  bool check_duration(const Operation& op, std::string_view subject, const std::optional<double>& duration,
                      const std::string& task_id, std::string_view param = "duration") {
    if (!duration) {
      if (options_.allow_missing_durations) {
        warning(op, subject, "missing-duration", "no duration given: 0 s is used (authors' reading)",
                "give the task's expected duration in seconds");
        return true;
      }
      error(op, subject, "missing-duration", "an atomic task needs a duration",
            "add " + std::string(param) + "=SECONDS (a number > 0)");
      return false;
    }
    if (auto problem = model::time_range_problem(*duration)) {
      error(op, subject, "time-out-of-range", "the duration " + model::format_number(*duration) + " s is " + *problem,
            model::time_range_hint());
      return false;
    }
    if (*duration == 0) {  // how answers write "not known" (a wait for a person, say): review sets it
      warning(op, subject, "unknown-duration",
              "a duration of 0 s means it is not known: the task counts 0 s until it is estimated or set in review",
              "give the task's expected duration in seconds");
      unknown_durations_ = true;
      return true;
    }
    if (*duration < 0) {
      error(op, subject, "bad-duration", "the duration " + model::format_number(*duration) + " s is not greater than 0",
            "give the expected time in seconds, a number > 0");
      return false;
    }
    if (*duration > options_.max_duration_s) {
      error(op, subject, "duration-too-long",
            "the duration " + model::format_number(*duration) + " s is more than the cap of " +
                model::format_number(options_.max_duration_s) + " s",
            "durations are in seconds; check the unit");
      return false;
    }
    if (task_verb(task_id) == "wait" && *duration < 1)
      warning(op, subject, "short-wait",
              "a wait task of " + model::format_number(*duration) + " s waits for almost nothing",
              "give the expected waiting time, or remove the task");
    return true;
  }

  std::optional<model::AgentId> find_agent(const Operation& op, std::string_view subject, const std::string& name) {
    auto agent = out_.cell.find_agent(name);
    if (!agent)
      error(op, subject, "unknown-agent", "the agent '" + name + "' is not in the cell",
            suggestion(name, out_.cell.agents, [](const model::Agent& a) -> const std::string& { return a.name; }) +
                "use one of the cell's agents: " + agent_list(out_.cell));
    return agent;
  }

  // Only humans and mobile agents move parts, when the cell has places to move between.
  bool check_kind(const Operation& op, std::string_view subject, const std::string& task_id, model::AgentId agent) {
    if (!options_.agent_kind_rules || !kind_rules_apply(out_.cell)) return true;
    const auto& a = out_.cell.agent(agent);
    if (!is_transport_task(task_id) || a.kind != model::AgentKind::robot) return true;
    error(op, subject, "agent-cannot-move",
          "'" + a.name + "' is a stationary robot; in this cell only humans and mobile agents move parts",
          "give the task to a human or mobile agent: " + agent_list(out_.cell, true));
    return false;
  }

  void add_node(const AddNode& a, const Operation& op) {
    const bool parent_failed = !a.parent.planning_node && failed_.count(a.parent.name);
    bool ok = check_id(a, op);
    auto kind = model::parse_node_kind(a.type);
    if (!kind) {
      std::string near = a.type == "sequence" ? "did you mean 'sequential'? "
                         : a.type == "task" || a.type == "primitive" ? "did you mean 'atomic'? "
                                                                     : "";
      error(op, a.id, "bad-type", "unknown node type '" + a.type + "'",
            near + "use sequential, parallel, independent or atomic");
      ok = false;
    }
    if (parent_failed) {  // its parent was rejected already: do not repeat the cause
      failed_.insert(a.id);
      return;
    }
    auto parent = parent_of(a, op);
    ok = ok && parent.has_value();
    std::optional<model::AgentId> agent;
    if (kind == model::NodeKind::atomic) {
      if (!a.agent) {
        error(op, a.id, "missing-agent", "an atomic task needs an agent",
              "add agent='NAME' with one of the cell's agents: " + agent_list(out_.cell));
        ok = false;
      } else {
        agent = find_agent(op, a.id, *a.agent);
        ok = agent && ok;
        if (agent) ok = check_kind(op, a.id, a.id, *agent) && ok;
      }
      ok = check_duration(op, a.id, a.duration, a.id) && ok;
      const std::string verb = task_verb(a.id);
      if (!is_known_verb(verb))
        warning(op, a.id, "unknown-verb",
                verb.empty() ? "the task id names no verb" : "the task id starts with the unknown verb '" + verb + "'",
                "start task ids with what the agent does, e.g. recovery-pick_new_part");
    } else if (kind && (a.agent || a.duration)) {
      error(op, a.id, "composite-with-agent",
            "a " + a.type + " node takes no agent or duration (only atomic tasks do)",
            "remove agent=/duration=, or make the node atomic");
      ok = false;
    }
    std::size_t position = 0;
    if (parent) {
      const std::size_t count = out_.cell.node(*parent).children.size();
      position = a.position ? static_cast<std::size_t>(*a.position) : count;
      if (a.position && position > count) {
        error(op, a.id, "bad-position",
              "position " + std::to_string(position) + " is past the end: '" + out_.cell.node(*parent).name +
                  "' has " + std::to_string(count) + " children then",
              "use 0.." + std::to_string(count) + " or omit position to append");
        ok = false;
      } else if (auto done = done_after(*parent, position)) {
        error(op, a.id, "touches-history",
              "the node would be ordered before '" + out_.cell.node(*done).name + "', which is already " +
                  std::string(model::to_string(out_.state.status(*done))),
              "no edit may change work that is done or running: append it after that work (a later position or "
              "another parent)",
              out_.cell.path(*parent));
        ok = false;
      }
    }
    if (!ok) {
      failed_.insert(a.id);
      return;
    }
    const model::NodeId id = out_.cell.add_node(a.id, *kind, *parent, position);
    out_.cell.node(id).mark = op.mark;
    if (*kind == model::NodeKind::atomic)
      out_.cell.node(id).capabilities.push_back(
          {*agent, model::Duration::fixed(a.duration.value_or(0)), op.mark});
    added_[a.id] = index_;
    added_ids_.push_back(id);
  }

  void add_agent_model(const AddAgentModel& m, const Operation& op) {
    if (failed_.count(m.task)) return;
    auto task = out_.cell.find_node(m.task);
    bool ok = true;
    if (!task) {
      std::vector<std::string> names;
      for (const auto& n : out_.cell.nodes) names.push_back(n.name);
      error(op, m.task, "unknown-task", "the task '" + m.task + "' is neither in the cell nor added earlier",
            suggestion(m.task, names, [](const std::string& s) -> const std::string& { return s; }) +
                "name an atomic task of the cell or one this procedure adds");
      ok = false;
    } else if (out_.cell.node(*task).kind != model::NodeKind::atomic) {
      error(op, m.task, "not-atomic", "'" + m.task + "' is a " + std::string(model::to_string(out_.cell.node(*task).kind)) +
                                          " node; only atomic tasks have agent models",
            "name an atomic task", out_.cell.path(*task));
      ok = false;
    }
    auto agent = find_agent(op, m.task, m.agent);
    ok = ok && agent.has_value();
    ok = check_duration(op, m.task, m.duration, m.task, "the third argument") && ok;
    if (!ok) return;
    if (out_.cell.capability(*task, *agent)) {
      error(op, m.task, "duplicate-agent-model", "'" + m.agent + "' can already do '" + m.task + "'",
            "add_agent_model adds a new capable agent; leave it out, or change the duration in the cell's task model",
            out_.cell.path(*task));
      return;
    }
    if (has_state_) {
      auto s = out_.state.status(*task);
      if (s == model::TaskStatus::done || s == model::TaskStatus::running) {
        error(op, m.task, "touches-history", "the task is already " + std::string(model::to_string(s)),
              "no edit may change work that is done or running; add the model to a pending task",
              out_.cell.path(*task));
        return;
      }
    }
    if (!check_kind(op, m.task, m.task, *agent)) return;
    out_.cell.node(*task).capabilities.push_back({*agent, model::Duration::fixed(m.duration.value_or(0)), op.mark});
    out_.diff.agent_models.push_back({out_.cell.path(*task), m.agent, m.duration.value_or(0)});
  }

  void set_agent_state(const SetAgentState& s, const Operation& op) {
    auto agent = find_agent(op, s.agent, s.agent);
    auto state = model::parse_agent_state(s.state);
    bool ok = agent.has_value();
    if (!state) {
      error(op, s.agent, "bad-state", "unknown agent state '" + s.state + "'", "use \"available\" or \"unavailable\"");
      ok = false;
    }
    if (s.until) {
      if (state == model::AgentState::available) {
        error(op, s.agent, "until-on-available", "`until` only applies to an agent made unavailable",
              "remove until=, or set the state to \"unavailable\"");
        ok = false;
      } else if (auto problem = model::time_range_problem(*s.until)) {
        error(op, s.agent, "time-out-of-range", "until=" + model::format_number(*s.until) + " s is " + *problem,
              model::time_range_hint());
        ok = false;
      } else if (*s.until < out_.state.now) {
        error(op, s.agent, "until-in-past",
              "until=" + model::format_number(*s.until) + " is before now (" + model::format_number(out_.state.now) +
                  " s)",
              "give the expected return time on the cell clock, later than now, or omit it when unknown");
        ok = false;
      }
    }
    if (!ok) return;
    auto& a = out_.cell.agent(*agent);
    const std::string from(model::to_string(a.state));
    if (*state == model::AgentState::unavailable) {
      for (const auto& [task, progress] : out_.state.tasks)
        if (progress.status == model::TaskStatus::running && progress.agent == *agent)
          warning(op, s.agent, "agent-running",
                  "'" + s.agent + "' is running '" + out_.cell.node(task).name +
                      "'; that task keeps its agent until it ends or is aborted",
                  "abort or finish the running task if the agent stops now");
      out_.state.unavailable.push_back({*agent, out_.state.now, s.until});
    } else {
      if (a.state == model::AgentState::available)
        warning(op, s.agent, "no-change", "'" + s.agent + "' is already available", "remove the operation");
      for (auto& w : out_.state.unavailable)  // close the windows that are open now
        if (w.agent == *agent && w.from <= out_.state.now && (!w.until || *w.until > out_.state.now))
          w.until = out_.state.now;
    }
    // The cell's own state means "away for good"; an absence with a known return lives only in the window.
    if (*state == model::AgentState::available || !s.until) a.state = *state;
    out_.diff.agent_states.push_back({s.agent, from, s.state, s.until});
  }

  void finish() {
    auto& cell = out_.cell;
    for (model::NodeId id : added_ids_) {
      const auto& n = cell.node(id);
      if (n.kind != model::NodeKind::atomic && n.children.empty())
        out_.diagnostics.error("empty-composite",
                               "operation " + std::to_string(added_.at(n.name) + 1) + " (add_node '" + n.name +
                                   "'): the " + std::string(model::to_string(n.kind)) + " node gets no children",
                               n.mark, cell.path(id), "add children under it, or make it an atomic task");
    }
    // A final safety net: the new cell must not have problems the old one did not have.
    if (!out_.diagnostics.has_errors()) {
      std::set<std::string> old;
      for (const auto& d : before_.items) old.insert(d.code + d.message);
      for (const auto& d : model::validate(cell, {options_.allow_missing_durations || unknown_durations_}).items)
        if (d.severity == model::Severity::error && !old.count(d.code + d.message))
          out_.diagnostics.items.push_back(d);
    }
    for (model::NodeId id : added_ids_) {
      const auto& n = cell.node(id);
      const auto& siblings = cell.node(n.parent).children;
      AddedNode a{cell.path(id), std::string(model::to_string(n.kind)),
                  static_cast<std::size_t>(std::find(siblings.begin(), siblings.end(), id) - siblings.begin()),
                  {}, {}};
      if (!n.capabilities.empty()) {
        a.agent = cell.agent(n.capabilities.front().agent).name;
        a.duration = n.capabilities.front().duration->a;
      }
      out_.diff.added_nodes.push_back(std::move(a));
    }
  }

  const Procedure& p_;
  const ValidateOptions& options_;
  bool has_state_;
  detail::Outcome out_;
  model::Diagnostics before_;
  std::optional<model::NodeId> planning_;
  std::string planning_error_;
  std::size_t index_ = 0;
  std::unordered_map<std::string, std::size_t> added_;  // id -> operation index
  std::vector<model::NodeId> added_ids_;
  std::set<std::string> failed_;  // ids of rejected add_node operations
  bool unknown_durations_ = false;  // a task was given 0 s: not known yet (a warning, not an error)
};

}  // namespace

namespace {
// The words of a task id after the "recovery" prefix, lower case.
std::vector<std::string> words(std::string_view id) {
  std::vector<std::string> out;
  for (const auto& word : model::id_words(id)) {
    std::string lower(word.text);
    for (char& c : lower) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    out.push_back(std::move(lower));
  }
  if (!out.empty() && out.front() == "recovery") out.erase(out.begin());
  return out;
}
}  // namespace

bool is_transport_task(std::string_view id) {
  const auto w = words(id);
  if (w.empty()) return false;
  if (std::find(transport_verbs.begin(), transport_verbs.end(), w[0]) != transport_verbs.end()) return true;
  return std::find(trip_verbs.begin(), trip_verbs.end(), w[0]) != trip_verbs.end() && w.size() > 1 && w[1] == "to";
}

std::string task_verb(std::string_view id) {
  auto w = words(id);
  return w.empty() ? std::string() : w.front();
}

bool is_known_verb(std::string_view verb) {
  return std::find(verbs.begin(), verbs.end(), verb) != verbs.end();
}

std::span<const std::string_view> known_verbs() { return verbs; }


std::expected<model::NodeId, model::Error> resolve_planning_node(const Procedure& p, const model::Cell& cell,
                                                                 const ValidateOptions& options) {
  auto fail = [](std::string message) {
    model::Error e;
    e.message = std::move(message);
    return std::unexpected(std::move(e));
  };
  if (!options.planning_node.empty()) {
    if (auto id = cell.find_node(options.planning_node)) return *id;
    return fail("the planning node '" + options.planning_node + "' is not in the cell");
  }
  if (!p.contingency.failed.empty()) {
    if (auto failed = cell.find_node(p.contingency.failed)) {
      const model::NodeId parent = cell.node(*failed).parent;
      return parent.valid() ? parent : *failed;
    }
    return fail("the contingency's failed node '" + p.contingency.failed +
                "' is not in the cell, so planning_node has no meaning");
  }
  if (!cell.root.valid()) return fail("the cell has no root node");
  return cell.root;
}

model::Diagnostics validate(const Procedure& p, const model::Cell& cell, const model::ExecutionState* state,
                            const ValidateOptions& options) {
  return detail::run(p, cell, state, options).diagnostics;
}

namespace detail {
Outcome run(const Procedure& p, const model::Cell& cell, const model::ExecutionState* state,
            const ValidateOptions& options) {
  return Run(p, cell, state, options).go();
}
}  // namespace detail

}  // namespace mend::procedure
