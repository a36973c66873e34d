#include <mend/io/state_io.hpp>

#include <mend/model/number.hpp>

#include <nlohmann/json.hpp>

#include <set>

namespace mend::io {
namespace {

using model::AgentId;
using model::NodeId;
using model::TaskStatus;

struct Reader {
  const model::Cell& cell;
  model::Diagnostics out;

  void error(const Value& at, std::string code, std::string message, std::string hint, std::string path = {}) {
    out.error(std::move(code), std::move(message), mark_of(at), std::move(path), std::move(hint));
  }

  // Reports keys outside `allowed` (repeated keys never get here: the parser refuses them).
  void keys(const Value& map, const std::set<std::string>& allowed, const std::string& what) {
    for (std::size_t i = 0; i < map.keys.size(); ++i) {
      const auto& key = map.keys[i].name;
      const model::SourceMark& mark = map.keys[i].mark;
      if (!allowed.contains(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        out.error("unknown-key", "unknown key '" + key + "' in " + what, mark, {}, "the keys here are: " + list);
      }
    }
  }

  std::optional<double> time(const Value& v, const std::string& what) {
    auto n = v.number();
    if (auto problem = n ? model::time_range_problem(*n) : std::nullopt) {
      error(v, "time-out-of-range", what + " is " + v.text + " s: " + *problem, model::time_range_hint());
      return std::nullopt;
    }
    if (!n || *n < 0) {
      error(v, "bad-time", what + " must be a number of seconds >= 0, not '" + v.text + "'",
            "write a plain number such as 12.5");
      return std::nullopt;
    }
    return n;
  }

  std::optional<AgentId> agent(const Value& v, const std::string& what) {
    if (!v.is_scalar()) {
      error(v, "bad-agent", what + " must be an agent id, not " + std::string(v.kind_name()), "write the agent's id");
      return std::nullopt;
    }
    auto id = cell.find_agent(v.text);
    if (!id) {
      std::string list;
      for (const auto& a : cell.agents) list += (list.empty() ? "" : ", ") + a.name;
      error(v, "unknown-agent", "unknown agent '" + v.text + "' in " + what, "the cell's agents are: " + list);
    }
    return id;
  }

  void task(const std::string& name, const model::SourceMark& key_mark, const Value& v,
            model::ExecutionState& state) {
    auto id = cell.find_node(name);
    if (!id) {
      out.error("unknown-task", "unknown task '" + name + "'", key_mark, {},
                "use an atomic task id of the cell (`mend show CELL` lists them)");
      return;
    }
    const std::string path = cell.path(*id);
    if (cell.node(*id).kind != model::NodeKind::atomic) {
      out.error("not-atomic", "'" + name + "' is a " + std::string(model::to_string(cell.node(*id).kind)) +
                                  " node; only atomic tasks have a status",
                key_mark, path, "list its atomic tasks instead");
      return;
    }
    if (!v.is_map()) {
      error(v, "bad-task", "task '" + name + "' must be a map {status, agent, start, end}, not " +
                               std::string(v.kind_name()),
            "write e.g. {status: done, agent: r1, start: 0, end: 6}", path);
      return;
    }
    keys(v, {"status", "agent", "start", "end"}, "task '" + name + "'");
    model::TaskProgress p;
    const Value* status = v.find("status");
    if (!status) {
      error(v, "missing-status", "task '" + name + "' has no status", "add status: done, running, failed or pending",
            path);
      return;
    }
    auto parsed = model::parse_task_status(status->text);
    if (!status->is_scalar() || !parsed) {
      error(*status, "bad-status", "task '" + name + "' has status '" + status->text + "'",
            "the status is one of: done, running, failed, pending", path);
      return;
    }
    p.status = *parsed;
    const std::string what = std::string(model::to_string(p.status)) + " task '" + name + "'";
    bool ok = true;
    if (const Value* a = v.find("agent")) {
      if (auto id_a = agent(*a, "task '" + name + "'")) {
        p.agent = *id_a;
        if (!cell.capability(*id, *id_a)) {
          error(*a, "not-capable", "agent '" + a->text + "' cannot do task '" + name + "'",
                "name an agent from the task's model", path);
          ok = false;
        }
      } else {
        ok = false;
      }
    }
    if (const Value* s = v.find("start")) ok = (p.start = time(*s, "the start of task '" + name + "'")) && ok;
    if (const Value* e = v.find("end")) ok = (p.end = time(*e, "the end of task '" + name + "'")) && ok;
    if (!ok) return;

    auto require = [&](bool present, const std::string& key, const std::string& hint) {
      if (!present) error(v, "missing-" + key, what + " needs '" + key + "'", hint, path);
      return present;
    };
    auto forbid = [&](const char* key, const std::string& hint) {
      if (const Value* f = v.find(key)) error(*f, "unexpected-" + std::string(key), what + " has '" + key + "'", hint, path);
    };
    switch (p.status) {
      case TaskStatus::done:
        ok = require(p.agent.valid(), "agent", "say who did it") & require(p.start.has_value(), "start", "say when it started") &
             require(p.end.has_value(), "end", "say when it ended");
        if (ok && *p.end < *p.start)
          error(*v.find("end"), "end-before-start", what + " ends at " + v.find("end")->text + ", before it starts",
                "swap or correct start and end", path);
        if (ok && *p.end > state.now)
          error(*v.find("end"), "done-after-now",
                what + " ends at " + v.find("end")->text + ", after now = " + model::format_number(state.now),
                "a done task ended in the past: raise now or mark it running", path);
        break;
      case TaskStatus::running:
        ok = require(p.agent.valid(), "agent", "say who runs it") &
             require(p.start.has_value(), "start", "say when it started (a running task keeps its agent and start)");
        forbid("end", "a running task has no end yet: mark it done if it has finished");
        if (ok && *p.start > state.now)
          error(*v.find("start"), "start-after-now", what + " starts at " + v.find("start")->text + ", after now",
                "a running task started in the past: lower its start or raise now", path);
        break;
      case TaskStatus::failed:
        if (p.start && p.end && *p.end < *p.start)
          error(*v.find("end"), "end-before-start", what + " ends before it starts", "correct start and end", path);
        break;
      case TaskStatus::pending:
        forbid("agent", "a pending task has no agent yet; the planner chooses one");
        forbid("start", "a pending task has not started; remove start or mark it running");
        forbid("end", "a pending task has not ended; remove end or mark it done");
        break;
    }
    if (!state.tasks.emplace(*id, p).second)
      out.error("duplicate-task", "task '" + name + "' is listed twice", key_mark, path, "keep one entry");
  }

  void window(const Value& v, model::ExecutionState& state) {
    if (!v.is_map()) {
      error(v, "bad-window", "an unavailability window must be a map {agent, from, until}, not " +
                                 std::string(v.kind_name()),
            "write e.g. {agent: r1, from: 30, until: 90} (omit until when the return time is unknown)");
      return;
    }
    keys(v, {"agent", "from", "until"}, "an unavailability window");
    const Value* a = v.find("agent");
    if (!a) {
      error(v, "missing-agent", "an unavailability window has no agent", "add agent: <id>");
      return;
    }
    auto id = agent(*a, "an unavailability window");
    model::Unavailability w;
    bool ok = id.has_value();
    if (id) w.agent = *id;
    if (const Value* f = v.find("from")) {
      auto t = time(*f, "'from'");
      ok = ok && t;
      if (t) w.from = *t;
    } else {
      w.from = state.now;  // away as of now
    }
    if (const Value* u = v.find("until"); u && !u->is_null()) {
      auto t = time(*u, "'until'");
      ok = ok && t;
      if (t) w.until = *t;
      if (ok && *w.until <= w.from)
        error(*u, "empty-window", "the window of '" + a->text + "' ends at " + u->text + ", not after it begins",
              "until must be later than from; omit until when the return time is unknown");
    }
    if (ok) state.unavailable.push_back(w);
  }
};

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

std::expected<model::ExecutionState, model::Error> state_from_document(const Value& doc, const model::Cell& cell) {
  Reader r{cell, {}};
  model::ExecutionState state;
  if (!doc.is_map()) {
    r.error(doc, "bad-state", "a state file must be a map with now, tasks and unavailable, not " +
                                  std::string(doc.kind_name()),
            "see docs/state-format.md");
  } else {
    r.keys(doc, {"format", "now", "tasks", "unavailable"}, "the state");
    if (const Value* now = doc.find("now"))
      if (auto t = r.time(*now, "now")) state.now = *t;
    if (const Value* tasks = doc.find("tasks"); tasks && !tasks->is_null()) {
      if (!tasks->is_map())
        r.error(*tasks, "bad-tasks", "tasks must be a map from task id to {status, agent, start, end}",
                "write tasks: {a1: {status: done, agent: r1, start: 0, end: 6}}");
      else
        for (std::size_t i = 0; i < tasks->keys.size(); ++i)
          r.task(tasks->keys[i].name, i < tasks->keys.size() ? tasks->keys[i].mark : mark_of(tasks->items[i]),
                 tasks->items[i], state);
    }
    if (const Value* list = doc.find("unavailable"); list && !list->is_null()) {
      if (!list->is_sequence())
        r.error(*list, "bad-unavailable", "unavailable must be a list of {agent, from, until}",
                "write unavailable: [{agent: r1, from: 30}]");
      else
        for (const auto& item : list->items) r.window(item, state);
    }
    // One agent cannot run two tasks at once.
    std::map<AgentId, NodeId> running;
    for (const auto& [task, p] : state.tasks) {
      if (p.status != TaskStatus::running) continue;
      auto [it, fresh] = running.emplace(p.agent, task);
      if (!fresh)
        r.out.error("agent-busy", "agent '" + cell.agent(p.agent).name + "' runs both '" + cell.node(it->second).name +
                                      "' and '" + cell.node(task).name + "'",
                    mark_of(doc), cell.path(task), "an agent runs one task at a time: mark one of them done or failed");
    }
  }
  if (r.out.has_errors()) {
    model::Error e;
    e.message = "the execution state " + mark_of(doc).file.str() + " has " + std::to_string(r.out.error_count()) +
                " problem(s)";
    e.details = std::move(r.out);
    return std::unexpected(std::move(e));
  }
  return state;
}

std::expected<model::ExecutionState, model::Error> parse_state(std::string_view text, Syntax syntax,
                                                               const model::Cell& cell, const std::string& file) {
  auto doc = parse_document(text, syntax, file);
  if (!doc) return std::unexpected(doc.error());
  return state_from_document(*doc, cell);
}

std::expected<model::ExecutionState, model::Error> read_state(const std::filesystem::path& path,
                                                              const model::Cell& cell) {
  auto doc = read_document(path);
  if (!doc) return std::unexpected(doc.error());
  return state_from_document(*doc, cell);
}

std::string write_state(const model::Cell& cell, const model::ExecutionState& state, Syntax syntax) {
  if (syntax == Syntax::json) {
    nlohmann::ordered_json j;
    j["now"] = state.now;
    j["tasks"] = nlohmann::ordered_json::object();
    for (const auto& [task, p] : state.tasks) {
      nlohmann::ordered_json t;
      t["status"] = std::string(model::to_string(p.status));
      if (p.agent.valid()) t["agent"] = cell.agent(p.agent).name;
      if (p.start) t["start"] = *p.start;
      if (p.end) t["end"] = *p.end;
      j["tasks"][cell.node(task).name] = t;
    }
    j["unavailable"] = nlohmann::ordered_json::array();
    for (const auto& w : state.unavailable) {
      nlohmann::ordered_json o;
      o["agent"] = cell.agent(w.agent).name;
      o["from"] = w.from;
      if (w.until) o["until"] = *w.until;
      j["unavailable"].push_back(o);
    }
    return j.dump(2) + "\n";
  }
  std::string out = "now: " + model::exact_number(state.now) + "\ntasks:" + (state.tasks.empty() ? " {}\n" : "\n");
  for (const auto& [task, p] : state.tasks) {
    out += "  " + quoted(cell.node(task).name) + ": {status: " + std::string(model::to_string(p.status));
    if (p.agent.valid()) out += ", agent: " + quoted(cell.agent(p.agent).name);
    if (p.start) out += ", start: " + model::exact_number(*p.start);
    if (p.end) out += ", end: " + model::exact_number(*p.end);
    out += "}\n";
  }
  out += std::string("unavailable:") + (state.unavailable.empty() ? " []\n" : "\n");
  for (const auto& w : state.unavailable) {
    out += "  - {agent: " + quoted(cell.agent(w.agent).name) + ", from: " + model::exact_number(w.from);
    if (w.until) out += ", until: " + model::exact_number(*w.until);
    out += "}\n";
  }
  return out;
}

}  // namespace mend::io
