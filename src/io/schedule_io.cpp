#include <mend/io/schedule_io.hpp>

#include <mend/model/number.hpp>
#include <mend/model/text_input.hpp>
#include <mend/schedule/status.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

namespace mend::io {
namespace {

using model::AgentId;
using model::NodeId;
using schedule::Schedule;

using Json = nlohmann::ordered_json;

// A spreadsheet opening the CSV takes a text field starting with one of these as a formula (OWASP, "CSV
// Injection"); the escape quote itself is among them, so that the escape reads back without ambiguity.
constexpr std::string_view formula_starts = "=+-@\t\r'";

// A text field (an id, a path, a reason) as a CSV field: one starting like a formula gets a leading ' and is
// quoted, so a spreadsheet shows it as text; fields holding a comma, quote or line break are quoted (RFC 4180).
std::string csv_text_field(const std::string& s) {
  const bool formula = !s.empty() && formula_starts.find(s.front()) != std::string_view::npos;
  if (!formula && s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = formula ? "\"'" : "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The text csv_text_field wrote: the escape quote before a formula start is dropped.
std::string csv_text(std::string field) {
  if (field.size() >= 2 && field.front() == '\'' && formula_starts.find(field[1]) != std::string_view::npos)
    field.erase(0, 1);
  return field;
}

// A file that is not a schedule at all (the wrong shape, no CSV header) is unreadable, like any input that
// cannot be read as what it should be; wrong tasks or times in a schedule are content problems.
model::Error invalid(const std::string& file, model::Diagnostics details) {
  model::Error e;
  for (const auto& d : details.items)
    if (d.code == "bad-schedule" || d.code == "bad-assignments" || d.code == "bad-entry" || d.code == "missing-column")
      e.kind = model::ErrorKind::unreadable;
  e.message = "the schedule " + file + " has " + std::to_string(details.error_count()) + " problem(s)";
  e.details = std::move(details);
  return e;
}

// Finds a task named in a schedule file: as written, else without the authors' `pN_` product prefix.
std::optional<NodeId> find_task(const model::Cell& cell, const std::string& name, bool& stripped) {
  stripped = false;
  if (auto id = cell.find_node(name)) return id;
  if (name.size() > 2 && name[0] == 'p' && std::isdigit(static_cast<unsigned char>(name[1]))) {
    auto underscore = name.find('_');
    bool digits = underscore != std::string::npos &&
                  std::all_of(name.begin() + 1, name.begin() + static_cast<std::ptrdiff_t>(underscore),
                              [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (digits)
      if (auto id = cell.find_node(name.substr(underscore + 1))) {
        stripped = true;
        return id;
      }
  }
  return std::nullopt;
}

// Collects assignments from any format, resolving names with marks for messages.
struct Builder {
  const model::Cell& cell;
  model::Diagnostics out;
  std::size_t stripped = 0;
  std::string first_stripped;

  std::optional<model::NodeId> task(const std::string& name, const model::SourceMark& mark) {
    bool was_stripped = false;
    auto id = find_task(cell, name, was_stripped);
    if (!id) {
      out.error("unknown-task", "the schedule names task '" + name + "', which the cell does not have", mark, {},
                "schedule the cell this file was made for (ids are the HTN's node ids)");
      return std::nullopt;
    }
    if (was_stripped && stripped++ == 0) first_stripped = name;
    return id;
  }
  std::optional<model::AgentId> agent(const std::string& name, const model::SourceMark& mark) {
    auto id = cell.find_agent(name);
    if (!id) {
      std::string list;
      for (const auto& a : cell.agents) list += (list.empty() ? "" : ", ") + a.name;
      out.error("unknown-agent", "the schedule names agent '" + name + "', which the cell does not have", mark, {},
                "the cell's agents are: " + list);
    }
    return id;
  }
  std::optional<double> time(const Value& v, const std::string& what) {
    auto n = v.number();
    if (!n) {
      out.error("bad-time", what + " must be a number of seconds, not '" + v.text + "'", mark_of(v), {},
                "write a plain number");
      return std::nullopt;
    }
    if (auto problem = model::time_range_problem(*n)) {
      out.error("time-out-of-range", what + " is " + v.text + " s: " + *problem, mark_of(v), {},
                model::time_range_hint());
      return std::nullopt;
    }
    return n;
  }
  const Value* need(const Value& map, const char* key, const std::string& what) {
    const Value* v = map.find(key);
    if (!v || v->is_null())
      out.error("missing-" + std::string(key), what + " has no '" + key + "'", mark_of(map), {},
                std::string("add ") + key);
    return v && !v->is_null() ? v : nullptr;
  }
  // One {task, agent, start, end} entry; the task key differs between formats.
  void entry(const Value& v, const char* task_key, Schedule& s) {
    if (!v.is_map()) {
      out.error("bad-entry", "an assignment must be a map, not " + std::string(v.kind_name()), mark_of(v), {},
                "write {" + std::string(task_key) + ", agent, start, end}");
      return;
    }
    const Value* t = need(v, task_key, "an assignment");
    const Value* a = need(v, "agent", "an assignment");
    const Value* st = need(v, "start", "an assignment");
    const Value* en = need(v, "end", "an assignment");
    if (!t || !a || !st || !en) return;
    auto id = task(t->text, mark_of(*t));
    auto ag = agent(a->text, mark_of(*a));
    auto start = time(*st, "start");
    auto end = time(*en, "end");
    if (!id || !ag || !start || !end) return;
    schedule::Assignment as{*id, *ag, *start, *end};
    if (const Value* o = v.find("origin"))
      if (auto status = model::parse_task_status(o->text)) as.origin = *status;
    s.assignments.push_back(as);
  }
  void finish() {
    if (stripped > 0)
      out.warning("prefix-stripped", std::to_string(stripped) + " task id(s) matched only without their product "
                                     "prefix (first: '" + first_stripped + "')", {}, {},
                  "expected for the authors' single-product files");
  }
};

std::expected<LoadedSchedule, model::Error> from_document(const Value& doc, const std::string& file,
                                                          const model::Cell& cell) {
  Builder b{cell, {}};
  LoadedSchedule loaded;
  Schedule& s = loaded.schedule;
  if (doc.is_map() && doc.has("assignments")) {
    loaded.format = "mend-json";
    const Value& list = *doc.find("assignments");
    if (!list.is_sequence())
      b.out.error("bad-assignments", "assignments must be a list", mark_of(list), {}, "see docs/schedule-format.md");
    else
      for (const auto& item : list.items) b.entry(item, "task", s);
    if (const Value* blocked = doc.find("blocked"); blocked && blocked->is_sequence())
      for (const auto& item : blocked->items)
        if (const Value* t = b.need(item, "task", "a blocked entry"))
          if (auto id = b.task(t->text, mark_of(*t))) {
            const Value* reason = item.find("reason");
            s.blocked.push_back({*id, reason ? reason->text : std::string()});
          }
    const Value* makespan = doc.find("makespan");
    const Value* bound = doc.find("lower_bound");
    const Value* status = doc.find("status");
    if (makespan && bound && status) {
      loaded.has_claims = true;
      s.makespan = b.time(*makespan, "makespan").value_or(0);
      s.lower_bound = b.time(*bound, "lower_bound").value_or(0);
      if (const auto known = schedule::parse_status(status->text)) s.status = *known;
      else
        b.out.error("bad-status", "unknown status '" + status->text + "'", mark_of(*status), {},
                    "one of " + schedule::status_names());
    }
  } else if (doc.is_sequence()) {
    loaded.format = "authors-yaml";
    for (const auto& item : doc.items) b.entry(item, "task_id", s);
  } else {
    b.out.error("bad-schedule", "a schedule file is mend's JSON (a map with 'assignments') or the authors' "
                                "allocation list, not " + std::string(doc.kind_name()),
                mark_of(doc), {}, "see docs/schedule-format.md");
  }
  b.finish();
  if (b.out.has_errors()) return std::unexpected(invalid(file, std::move(b.out)));
  if (!loaded.has_claims) {
    for (const auto& a : s.assignments) s.makespan = std::max(s.makespan, a.end);
    s.status = schedule::Status::feasible;
  }
  loaded.diagnostics = std::move(b.out);
  return loaded;
}

// One CSV record (RFC 4180: quoted fields may hold commas, doubled quotes and line breaks) and the line it
// starts on.
struct CsvRecord {
  std::vector<std::string> fields;
  int line = 0;
};

// Splits the text into records; a quote left open is an error at the line where its field starts.
std::expected<std::vector<CsvRecord>, model::Error> csv_records(std::string_view text, const std::string& file) {
  std::vector<CsvRecord> records;
  CsvRecord record{{std::string()}, 1};
  bool quoted = false;
  bool any = false;  // the record has a character (blank lines are skipped)
  int line = 1;
  int quote_line = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') record.fields.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else record.fields.back() += c;
      if (c == '\n') ++line;
      continue;
    }
    if (c == '"') {
      quoted = any = true;
      quote_line = line;
    } else if (c == ',') {
      record.fields.emplace_back();
      any = true;
    } else if (c == '\n') {
      if (any) records.push_back(std::move(record));
      record = {{std::string()}, ++line};
      any = false;
    } else if (c != '\r') {
      record.fields.back() += c;
      any = true;
    }
  }
  if (quoted) {
    model::Error e;
    e.kind = model::ErrorKind::unreadable;
    e.message = "the CSV schedule " + file + " has a quoted field that is never closed";
    e.details.error("unclosed-quote", e.message, {file, quote_line, 0}, {}, "close the field with '\"'");
    return std::unexpected(std::move(e));
  }
  if (any) records.push_back(std::move(record));
  return records;
}

std::expected<LoadedSchedule, model::Error> from_csv(std::string_view text, const std::string& file,
                                                     const model::Cell& cell) {
  auto records = csv_records(text, file);
  if (!records) return std::unexpected(std::move(records.error()));
  Builder b{cell, {}};
  LoadedSchedule loaded;
  loaded.format = "csv";
  std::map<std::string, std::size_t> column;
  for (const auto& record : *records) {
    const auto& fields = record.fields;  // not a structured binding: clang 14 cannot capture one in a lambda
    model::SourceMark mark{file, record.line, 1};
    if (column.empty()) {
      for (std::size_t i = 0; i < fields.size(); ++i) column[fields[i]] = i;
      for (const char* need : {"task", "agent", "start", "end"})
        if (!column.contains(need))
          b.out.error("missing-column", std::string("the CSV header has no '") + need + "' column", mark, {},
                      "the header is task,path,agent,start,end,duration,origin,reason");
      if (b.out.has_errors()) break;
      continue;
    }
    auto field = [&](const char* name) {
      auto it = column.find(name);
      return it != column.end() && it->second < fields.size() ? fields[it->second] : std::string();
    };
    auto id = b.task(csv_text(field("task")), mark);
    if (!id) continue;
    if (field("origin") == "blocked") {
      loaded.schedule.blocked.push_back({*id, csv_text(field("reason"))});
      continue;
    }
    auto ag = b.agent(csv_text(field("agent")), mark);
    Value st, en;
    st.kind = en.kind = Value::Kind::scalar;
    st.text = field("start");
    en.text = field("end");
    st.mark = en.mark = mark;
    auto start = b.time(st, "start");
    auto end = b.time(en, "end");
    if (!ag || !start || !end) continue;
    schedule::Assignment a{*id, *ag, *start, *end};
    if (auto status = model::parse_task_status(field("origin"))) a.origin = *status;
    loaded.schedule.assignments.push_back(a);
  }
  b.finish();
  if (b.out.has_errors()) return std::unexpected(invalid(file, std::move(b.out)));
  for (const auto& a : loaded.schedule.assignments) loaded.schedule.makespan = std::max(loaded.schedule.makespan, a.end);
  loaded.schedule.status = schedule::Status::feasible;
  loaded.diagnostics = std::move(b.out);
  return loaded;
}

// Assignment indices in start order (ties keep the schedule's order), so files read like a timeline.
std::vector<std::size_t> by_start(const Schedule& s) {
  std::vector<std::size_t> order(s.assignments.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.assignments[a].start < s.assignments[b].start; });
  return order;
}

}  // namespace

nlohmann::ordered_json schedule_document(const model::Cell& cell, const Schedule& s, const ScheduleFacts& facts) {
  Json j;
  j["format"] = "mend-schedule";
  j["version"] = 1;
  j["cell"] = cell.name;
  j["status"] = std::string(schedule::to_string(s.status));
  j["makespan"] = s.makespan;
  j["lower_bound"] = s.lower_bound;
  j["gap"] = s.gap();
  j["assignments"] = Json::array();
  for (std::size_t i : by_start(s)) {
    const auto& a = s.assignments[i];
    j["assignments"].push_back({{"task", cell.node(a.task).name},
                                {"path", cell.path(a.task)},
                                {"agent", cell.agent(a.agent).name},
                                {"start", a.start},
                                {"end", a.end},
                                {"origin", std::string(model::to_string(a.origin))}});
  }
  j["agents"] = Json::object();
  auto lists = s.by_agent(cell.agents.size());
  for (std::size_t a = 0; a < cell.agents.size(); ++a) {
    Json tasks = Json::array();
    for (std::size_t i : lists[a]) tasks.push_back(cell.node(s.assignments[i].task).name);
    j["agents"][cell.agents[a].name] = tasks;
  }
  j["blocked"] = Json::array();
  for (const auto& b : s.blocked)
    j["blocked"].push_back({{"task", cell.node(b.task).name}, {"path", cell.path(b.task)}, {"reason", b.reason}});
  if (!facts.empty()) {
    j["facts"] = Json::object();
    for (const auto& [name, value] : facts) j["facts"][name] = value;
  }
  return j;
}

std::string write_schedule_json(const model::Cell& cell, const Schedule& s, const ScheduleFacts& facts) {
  return schedule_document(cell, s, facts).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string write_schedule_csv(const model::Cell& cell, const Schedule& s) {
  std::string out = "task,path,agent,start,end,duration,origin,reason\n";
  for (std::size_t i : by_start(s)) {
    const auto& a = s.assignments[i];
    out += csv_text_field(cell.node(a.task).name) + "," + csv_text_field(cell.path(a.task)) + "," +
           csv_text_field(cell.agent(a.agent).name) + "," + model::exact_number(a.start) + "," +
           model::exact_number(a.end) + "," + model::format_number(a.end - a.start) + "," +
           std::string(model::to_string(a.origin)) + ",\n";
  }
  for (const auto& b : s.blocked)
    out += csv_text_field(cell.node(b.task).name) + "," + csv_text_field(cell.path(b.task)) + ",,,,,blocked," +
           csv_text_field(b.reason) + "\n";
  return out;
}

std::string write_authors_allocation(const model::Cell& cell, const Schedule& s) {
  // The authors record, per task, the sequential predecessor it waited for: here the latest-ending task
  // under an earlier sibling of one of its sequential ancestors.
  std::vector<int> slot(cell.nodes.size(), -1);
  for (std::size_t i = 0; i < s.assignments.size(); ++i) slot[s.assignments[i].task.index()] = static_cast<int>(i);
  std::vector<int> waited_for(s.assignments.size(), -1);
  for (NodeId id : cell.preorder()) {
    const auto& node = cell.node(id);
    if (node.kind != model::NodeKind::sequential) continue;
    int latest = -1;
    for (NodeId child : node.children) {
      auto tasks = cell.atomic_tasks(child);
      for (NodeId t : tasks) {
        int i = slot[t.index()];
        if (i < 0 || latest < 0) continue;
        int& w = waited_for[static_cast<std::size_t>(i)];
        if (w < 0 || s.assignments[static_cast<std::size_t>(latest)].end > s.assignments[static_cast<std::size_t>(w)].end)
          w = latest;
      }
      for (NodeId t : tasks) {
        int i = slot[t.index()];
        if (i >= 0 && (latest < 0 || s.assignments[static_cast<std::size_t>(i)].end >
                                         s.assignments[static_cast<std::size_t>(latest)].end))
          latest = i;
      }
    }
  }
  std::string out;
  auto lists = s.by_agent(cell.agents.size());
  for (std::size_t a = 0; a < lists.size(); ++a) {
    int order = 0;
    for (std::size_t i : lists[a]) {
      const auto& as = s.assignments[i];
      const int w = waited_for[i];
      out += "- task_id: " + nlohmann::json(cell.node(as.task).name).dump() + "\n";
      out += "  agent: " + nlohmann::json(cell.agents[a].name).dump() + "\n";
      out += "  agent_specific_order: " + std::to_string(++order) + "\n";
      out += "  sequential_dependencies: " +
             (w < 0 ? std::string("''")
                    : nlohmann::json(cell.node(s.assignments[static_cast<std::size_t>(w)].task).name).dump()) +
             "\n";
      out += "  start: " + model::exact_number(as.start) + "\n";
      out += "  end: " + model::exact_number(as.end) + "\n";
    }
  }
  if (out.empty()) out = "[]\n";
  return out;
}

std::expected<LoadedSchedule, model::Error> parse_schedule(std::string_view text, const std::string& file,
                                                           const model::Cell& cell) {
  std::string_view head = text.substr(0, text.find('\n'));
  if (file.ends_with(".csv") || head.starts_with("task,")) {
    if (auto bad = model::plain_text_error(text, file)) return std::unexpected(std::move(*bad));
    return from_csv(text, file, cell);
  }
  auto first = text.find_first_not_of(" \t\r\n");
  Syntax syntax = first != std::string_view::npos && text[first] == '{' ? Syntax::json : Syntax::yaml;
  if (file.ends_with(".json")) syntax = Syntax::json;
  auto doc = parse_document(text, syntax, file);
  if (!doc) return std::unexpected(doc.error());
  return from_document(*doc, file, cell);
}

std::expected<LoadedSchedule, model::Error> read_schedule(const std::filesystem::path& path, const model::Cell& cell) {
  auto text = model::read_input_text(path.string(), DocumentLimits{}.max_bytes);
  if (!text) return std::unexpected(std::move(text.error()));
  return parse_schedule(*text, path.string(), cell);
}

}  // namespace mend::io
