#include <mend/io/contingency_io.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/model/number.hpp>
#include <mend/model/text_input.hpp>

#include <algorithm>
#include <cmath>

namespace mend::io {
namespace {

constexpr std::string_view top_keys[] = {"mend_scenario", "name", "seed", "events"};
constexpr std::string_view event_keys[] = {"at", "contingency", "contingencies", "instruction", "agent_back"};

void unknown_keys(const Value& map, std::span<const std::string_view> known, const std::string& what,
                  model::Diagnostics& problems) {
  std::string list;
  for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
  for (std::size_t i = 0; i < map.keys.size(); ++i)
    if (std::find(known.begin(), known.end(), map.keys[i].name) == known.end())
      problems.error("unknown-key", "unknown key '" + map.keys[i].name + "' in " + what, map.keys[i].mark, {},
                     "use " + list);
}

void read_event(const Value& v, const model::Cell& cell, double previous, model::Scenario& out,
                model::Diagnostics& problems) {
  if (!v.is_map()) {
    problems.error("wrong-type", "an event must be a map, found " + std::string(v.kind_name()), mark_of(v), {},
                   "write at: SECONDS and contingency: {...} or agent_back: AGENT");
    return;
  }
  unknown_keys(v, event_keys, "an event", problems);
  model::ScenarioEvent e;
  e.mark = mark_of(v);
  const Value* at = v.find("at");
  const auto seconds = at ? at->number() : std::nullopt;
  if (!seconds) {
    problems.error(at ? "wrong-type" : "missing-time",
                   at ? "event time '" + model::excerpt(at->text) + "' is not a number of seconds"
                      : std::string("an event needs its time `at` in seconds"),
                   at ? mark_of(*at) : e.mark, {}, "add at: SECONDS (on the cell clock, from 0)");
  } else if (!std::isfinite(*seconds)) {
    // Like .nan, an infinity is no number of seconds at all: the file cannot be read as a scenario (exit 2).
    problems.error("wrong-type", "event time '" + model::excerpt(at->text) + "' is not a finite number of seconds",
                   mark_of(*at), {}, model::time_range_hint());
  } else if (auto bad = model::time_range_problem(*seconds); bad || *seconds < 0) {
    problems.error("time-range", "event time " + model::format_number(*seconds) + " " + (bad ? *bad : "is negative"),
                   mark_of(*at), {}, model::time_range_hint());
  } else if (*seconds < previous) {
    problems.error("out-of-order", "event at " + model::format_number(*seconds) + " s comes after one at " +
                                       model::format_number(previous) + " s",
                   mark_of(*at), {}, "list the events in time order");
  } else {
    e.at = *seconds;
  }
  std::vector<ContingencyEntry> entries;
  if (const Value* one = v.find("contingency")) read_contingency_entry(*one, cell, false, entries, problems);
  if (const Value* list = v.find("contingencies")) {
    if (!list->is_sequence() || list->items.empty())
      problems.error("wrong-type", "'contingencies' must be a non-empty list", mark_of(*list), {},
                     "list one map per contingency detected at this time");
    else
      for (const Value& item : list->items) read_contingency_entry(item, cell, false, entries, problems);
  }
  for (auto& entry : entries) {
    if (entry.contingency.failed.empty() && entry.contingency.agent.empty())
      problems.error("missing-failed", "contingency '" + entry.contingency.name + "' names neither a failed node nor an agent",
                     entry.mark, {}, "add failed: TASK, or agent: AGENT (then the task it is doing fails)");
    e.contingencies.push_back(std::move(entry.contingency));
  }
  auto text = [&](std::string_view key) -> std::string {
    const Value* f = v.find(key);
    if (!f) return {};
    if (!f->is_scalar()) {
      problems.error("wrong-type", "'" + std::string(key) + "' must be text", mark_of(*f), {}, "write it as one value");
      return {};
    }
    return f->text;
  };
  e.instruction = text("instruction");
  e.agent_back = text("agent_back");
  if (!e.agent_back.empty() && !cell.find_agent(e.agent_back))
    problems.error("unknown-agent", "agent '" + e.agent_back + "' is not in the cell", mark_of(*v.find("agent_back")),
                   {}, "use an agent id of the cell");
  if (e.contingencies.empty() == e.agent_back.empty())
    problems.error("event-kind", "an event is either a contingency (contingency: or contingencies:) or agent_back",
                   e.mark, {}, "give exactly one of them");
  if (!e.instruction.empty() && e.contingencies.empty())
    problems.error("event-kind", "an instruction belongs to a contingency event", mark_of(*v.find("instruction")), {},
                   "move it to the event of the contingency it handles");
  out.events.push_back(std::move(e));
}

// A value parsed from one line of a JSON-lines file: every mark on that line.
void move_to_line(Value& v, int line) {
  v.mark.line = line;
  for (auto& k : v.keys) k.mark.line = line;
  for (auto& item : v.items) move_to_line(item, line);
}

}  // namespace

std::expected<model::Scenario, model::Error> read_event_lines(const std::string& path, const model::Cell& cell) {
  auto text = model::read_input_text(path, DocumentLimits{}.max_bytes);
  if (!text) return std::unexpected(std::move(text.error()));
  return event_lines_from_text(*text, path, cell);
}

std::expected<model::Scenario, model::Error> event_lines_from_text(std::string_view text, const std::string& path,
                                                                  const model::Cell& cell) {
  Value document = model::map_value();
  Value events = model::sequence_value();
  std::size_t start = 0;
  for (int line = 1; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view piece(text.data() + start, end - start);
    start = end + 1;
    if (piece.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    auto event = parse_document(piece, Syntax::json, path);
    if (!event) {
      model::Error e = event.error();
      for (auto& d : e.details.items) d.mark.line = line;
      e.message = path + ":" + std::to_string(line) + ": " + e.message;
      return std::unexpected(std::move(e));
    }
    move_to_line(*event, line);
    events.items.push_back(std::move(*event));
  }
  model::put(document, "events", std::move(events));
  auto scenario = scenario_from_document(document, cell, path);
  if (scenario) scenario->name = "events from " + (path == "-" ? std::string("standard input") : path);
  return scenario;
}

std::expected<model::Scenario, model::Error> read_scenario(const std::filesystem::path& path,
                                                           const model::Cell& cell) {
  auto text = model::read_input_text(path.string(), DocumentLimits{}.max_bytes);
  if (!text) return std::unexpected(std::move(text.error()));
  return scenario_from_text(*text, path, cell);
}

std::expected<model::Scenario, model::Error> scenario_from_text(std::string_view text, const std::filesystem::path& path,
                                                               const model::Cell& cell) {
  auto doc = parse_file_text(text, path);
  if (!doc) return std::unexpected(doc.error());
  auto scenario = scenario_from_document(*doc, cell, path.string());
  if (scenario && scenario->name.empty()) scenario->name = path.stem().string();
  return scenario;
}

std::expected<model::Scenario, model::Error> scenario_from_document(const Value& document, const model::Cell& cell,
                                                                    const std::string& file) {
  const Value* doc = &document;
  model::Diagnostics problems;
  model::Scenario out;
  if (!doc->is_map()) {
    problems.error("wrong-type", "a scenario must be a map, found " + std::string(doc->kind_name()), mark_of(*doc), {},
                   "write name:, seed: and events: [...]");
    return std::unexpected(model::Error{"the scenario file has problems", problems, model::ErrorKind::unreadable});
  }
  unknown_keys(*doc, top_keys, "a scenario", problems);
  if (const Value* name = doc->find("name"); name && name->is_scalar()) out.name = name->text;
  if (const Value* seed = doc->find("seed")) {
    const auto n = seed->number();
    if (!n || !seed->is_integer() || *n < 0 || *n > 9.007199254740992e15)
      problems.error("wrong-type", "the seed must be a whole number from 0 to 2^53", mark_of(*seed), {},
                     "write seed: 7, or leave it out");
    else
      out.seed = static_cast<std::uint64_t>(*n);
  }
  const Value* events = doc->find("events");
  if (!events || !events->is_sequence() || events->items.empty()) {
    problems.error(events ? "wrong-type" : "missing-events", "a scenario needs a non-empty list of events",
                   events ? mark_of(*events) : mark_of(*doc), {}, "add events: [{at: 300, contingency: {...}}]");
  } else {
    double previous = 0;
    for (const Value& item : events->items) {
      read_event(item, cell, previous, out, problems);
      if (!out.events.empty()) previous = std::max(previous, out.events.back().at);  // none when it was no map
    }
  }
  if (problems.has_errors()) {
    const bool shape = std::any_of(problems.items.begin(), problems.items.end(),
                                   [](const model::Diagnostic& d) { return d.code == "wrong-type"; });
    return std::unexpected(model::Error{file + ": the scenario has problems", problems,
                                        shape ? model::ErrorKind::unreadable : model::ErrorKind::invalid});
  }
  return out;
}

}  // namespace mend::io
