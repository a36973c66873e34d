#include "instruction_agents.hpp"

#include "instruction_tasks.hpp"

#include <algorithm>
#include <functional>
#include <map>

namespace mend::generate::detail {

std::string agent_names(const model::Cell& cell, const std::vector<model::AgentId>& agents) {
  std::string out;
  for (auto a : agents) out += (out.empty() ? "" : ", ") + cell.agent(a).name;
  return out;
}

namespace {

enum class Which { any, other, same };

struct RoleNoun {
  std::optional<model::AgentKind> kind;  // none: any kind ("the one", "the agent")
  bool plural = false;
};

std::optional<RoleNoun> role_noun(const Token& t) {
  using K = model::AgentKind;
  static const std::map<std::string, std::optional<K>, std::less<>> nouns{
      {"human", K::human},      {"person", K::human},    {"operator", K::human},  {"worker", K::human},
      {"technician", K::human}, {"tech", K::human},      {"engineer", K::human},  {"mechanic", K::human},
      {"fitter", K::human},     {"colleague", K::human}, {"inspector", K::human}, {"assembler", K::human},
      {"employee", K::human},   {"associate", K::human}, {"expert", K::human},    {"robot", K::robot},
      {"arm", K::robot},        {"cobot", K::robot},     {"manipulator", K::robot}, {"platform", K::mobile},
      {"agv", K::mobile},       {"amr", K::mobile},      {"transporter", K::mobile}, {"cart", K::mobile},
      {"shuttle", K::mobile},   {"vehicle", K::mobile},  {"agent", std::nullopt}, {"one", std::nullopt},
      {"someone", K::human},    {"somebody", K::human}};
  if (auto it = nouns.find(t.lower); it != nouns.end()) return RoleNoun{it->second, false};
  if (t.lower == "people") return RoleNoun{K::human, true};
  if (t.lower.size() > 3 && t.lower.back() == 's')
    if (auto it = nouns.find(std::string_view(t.lower).substr(0, t.lower.size() - 1)); it != nouns.end() && t.lower != "ones")
      return RoleNoun{it->second, true};
  return std::nullopt;
}

bool repair_word(const Token& t) {
  return is(t, {"repair", "roaming", "contingency", "maintenance", "service", "floating", "rework", "spare"});
}

std::optional<model::AgentId> agent_by_id(const model::Cell& cell, const Token& t) {
  if (auto id = cell.find_agent(t.text)) return id;
  for (std::size_t i = 0; i < cell.agents.size(); ++i)
    if (lower(cell.agents[i].name) == t.lower) return model::AgentId{i};
  return std::nullopt;
}

bool at_repair_station(const model::Cell& cell, const model::Agent& agent) {
  if (!agent.station) return agent.kind == model::AgentKind::human;
  return std::ranges::any_of(cell.stations, [&](const model::Station& s) { return s.contingency && s.name == *agent.station; });
}

}  // namespace

AgentReading read_agents(const AgentScene& scene, const Tokens& t, std::size_t i, const std::vector<model::AgentId>& previous) {
  const auto& cell = scene.cell;
  AgentReading r;
  if (i >= t.size()) return r;
  std::size_t k = i;
  if (is(t[k], {"it", "he", "she", "they", "him", "them"})) {
    r.used = 1;
    if (!previous.empty()) r.agents = previous;
    else if (scene.involved) r.agents = {*scene.involved};
    else r.error = "'" + t[k].text + "' refers to no agent named before";
    return r;
  }
  // Ids, alone or as a list: "arm_D1", "arm_D1 and arm_D2".
  auto ids = [&](std::size_t from) {
    auto first = agent_by_id(cell, t[from]);
    if (!first) return false;
    r.agents = {*first};
    std::size_t j = from + 1;
    while (j + 1 < t.size() && (t[j].lower == "and" || t[j].text == ",") && agent_by_id(cell, t[j + 1]))
      r.agents.push_back(*agent_by_id(cell, t[j + 1])), j += 2;
    r.used = j - i;
    return true;
  };
  if (ids(k)) return r;
  bool whoever = false, all = false, repair = false, determiner = false;
  Which which = Which::any;
  std::optional<model::AgentKind> kind, adjective_kind;
  std::optional<std::string> station;
  if (is(t[k], {"whoever", "whichever"})) {
    whoever = true;
    ++k;
    if (k < t.size() && is(t[k], {"agent", "one"})) ++k;
  } else {
    if (is(t[k], {"every", "each", "all", "both"})) {
      all = true;
      ++k;
      if (reads(t, k, {"of", "the"})) k += 2;
      else if (k < t.size() && t[k].lower == "the") ++k;
    } else if (is(t[k], {"the", "a", "an"})) {
      determiner = true;
      ++k;
    }
    if (k < t.size() && is(t[k], {"other", "another", "second"})) which = Which::other, ++k;
    else if (k < t.size() && is(t[k], {"same", "failed", "affected", "faulty", "broken", "stuck", "concerned", "involved"}))
      which = Which::same, ++k;
    if (k < t.size() && ids(k)) return r;  // "the agv", "the robot r1" below
    if (reads(t, k, {"station"}) && k + 2 < t.size() && role_noun(t[k + 2])) station = t[k + 1].text, k += 2;
    // Adjectives before the role noun: "robot arm", "mobile robot", "repair technician", "human operator".
    while (k + 1 < t.size() && (role_noun(t[k + 1]) || repair_word(t[k + 1]) || is(t[k + 1], {"mobile", "robotic"}))) {
      if (is(t[k], {"mobile"})) adjective_kind = model::AgentKind::mobile;
      else if (is(t[k], {"robot", "robotic"})) adjective_kind = adjective_kind.value_or(model::AgentKind::robot);
      else if (is(t[k], {"human"})) adjective_kind = model::AgentKind::human;
      else if (repair_word(t[k])) repair = true;
      else break;
      ++k;
    }
  }
  std::optional<RoleNoun> noun;
  std::optional<std::vector<model::NodeId>> doing;  // "that fastens the seat", "the rear wheel robot"
  std::string doing_words;
  if (!whoever) {
    if (k >= t.size()) {
      if (determiner || all) r.used = k - i, r.error = "no agent";
      return r;
    }
    noun = role_noun(t[k]);
    // Words of a task before the role: "the rear wheel robot" (the robot that does a rear wheel's task).
    if (!noun && (determiner || all))
      for (std::size_t j = k + 1; j < std::min(t.size(), k + 4) && !verb_like(t, j - 1, scene.verbs); ++j) {
        if (!role_noun(t[j])) continue;
        const Tokens words(t.begin() + static_cast<std::ptrdiff_t>(k), t.begin() + static_cast<std::ptrdiff_t>(j));
        if (auto fits = rank_tasks(cell, words); !fits.empty()) {
          doing.emplace();
          for (std::size_t n = 0; n < tied_best(fits); ++n) doing->push_back(fits[n].task);
          doing_words = join(words);
          k = j;
          noun = role_noun(t[k]);
        }
        break;
      }
    if (!noun) {
      if (determiner || all || which != Which::any || repair || adjective_kind) {
        r.used = k + 1 - i;
        r.error = "'" + t[k].text + "' is neither an agent of the cell (" + agent_names(cell, [&] {
          std::vector<model::AgentId> everyone;
          for (std::size_t a = 0; a < cell.agents.size(); ++a) everyone.push_back(model::AgentId{a});
          return everyone;
        }()) + ") nor a role (the human, the robot, the mobile platform, the repair technician)";
      }
      return r;
    }
    kind = adjective_kind ? adjective_kind : noun->kind;
    ++k;
    if (k < t.size() && ids(k) && (!kind || cell.agent(r.agents.front()).kind == *kind)) {  // "robot r1"
      r.used = k + 1 - i;
      r.agents.resize(1);
      return r;
    }
    r.agents.clear();
    if (k < t.size() && is(t[k], {"concerned", "involved", "affected"})) which = Which::same, ++k;
  }
  // Where: "at station E", "at E", "of the repair cell", "from the contingency station".
  for (bool more = !whoever; more;) {
    more = false;
    if (k + 2 < t.size() && is(t[k], {"at", "of", "from", "in", "on"}) && t[k + 1].lower == "station") {
      station = t[k + 2].text, k += 3, more = true;
    } else if (k + 1 < t.size() && is(t[k], {"at", "of", "from", "in", "on"}) &&
               std::ranges::any_of(cell.stations, [&](const model::Station& s) { return s.name == t[k + 1].text; })) {
      station = t[k + 1].text, k += 2, more = true;  // "the robot at E": a station's id as written
    } else if (k + 1 < t.size() && is(t[k], {"at", "of", "from", "in"})) {
      std::size_t j = k + 1;
      if (t[j].lower == "the") ++j;
      if (j + 1 < t.size() && repair_word(t[j]) && is(t[j + 1], {"cell", "station", "area", "bay", "team", "zone"}))
        repair = true, k = j + 2, more = true;
    }
  }
  if (whoever || (k < t.size() && is(t[k], {"that", "which", "who"}))) {
    const std::size_t from = whoever ? k : k + 1;
    double best = 0;
    std::size_t best_end = 0;
    std::vector<TaskFit> ranked;
    for (std::size_t end = from + 1; end <= std::min(t.size(), from + 10); ++end) {
      if (end < t.size() && !verb_like(t, end, scene.verbs) && t[end].text != "," && t[end].text != "(") continue;
      auto fits = rank_tasks(cell, Tokens(t.begin() + static_cast<std::ptrdiff_t>(from), t.begin() + static_cast<std::ptrdiff_t>(end)));
      if (!fits.empty() && fits.front().score >= best - 1e-9) best = fits.front().score, best_end = end, ranked = std::move(fits);
    }
    if (ranked.empty()) {
      r.used = std::min(t.size(), from + 1) - i;
      r.error = "'" + join(t, from - 1, std::min(t.size(), from + 3)) + "' names no task of the cell, so no agent";
      return r;
    }
    doing.emplace();
    for (std::size_t n = 0; n < tied_best(ranked); ++n) doing->push_back(ranked[n].task);
    doing_words = join(t, from, best_end);
    k = best_end;
  }
  r.used = k - i;
  std::vector<model::AgentId> fits;
  for (std::size_t n = 0; n < cell.agents.size(); ++n) {
    const model::AgentId a{n};
    const auto& agent = cell.agent(a);
    if (kind && agent.kind != *kind) continue;
    if (station && lower(agent.station.value_or("")) != lower(*station)) continue;
    if (repair && !at_repair_station(cell, agent)) continue;
    if (which == Which::other && scene.involved && a == *scene.involved) continue;
    if (which == Which::same && (!scene.involved || a != *scene.involved)) continue;
    if (doing && std::ranges::none_of(*doing, [&](model::NodeId task) { return cell.capability(task, a) != nullptr; })) continue;
    fits.push_back(a);
  }
  const std::string phrase = join(t, i, k);
  if (fits.empty()) {
    r.error = "the cell has no agent that is '" + phrase + "'";
    return r;
  }
  if (all || (noun && noun->plural)) {
    r.agents = fits;
    return r;
  }
  if (fits.size() == 1) {
    r.agents = fits;
    if (!whoever && !doing && !station && !repair && which == Which::any) r.notes.push_back("'" + phrase + "' read as " + cell.agent(fits.front()).name);
    return r;
  }
  // Several fit: the agent the contingency concerns, else the one at its station, else one able to do the failed task.
  auto can_do_failed = [&](model::AgentId a) {
    return scene.failed && std::ranges::any_of(cell.atomic_tasks(*scene.failed), [&](model::NodeId task) { return cell.capability(task, a); });
  };
  std::vector<std::function<bool(model::AgentId)>> preferences{
      [&](model::AgentId a) { return which != Which::other && scene.involved && a == *scene.involved; },
      [&](model::AgentId a) { return scene.station && cell.agent(a).station == scene.station; }, can_do_failed};
  for (const auto& prefer : preferences) {
    std::vector<model::AgentId> preferred;
    std::ranges::copy_if(fits, std::back_inserter(preferred), prefer);
    if (preferred.size() == 1) {
      r.agents = preferred;
      r.notes.push_back("'" + phrase + "' read as " + cell.agent(preferred.front()).name);
      return r;
    }
    if (!preferred.empty()) fits = preferred;
  }
  if (which == Which::other) {  // any other one will do: the first in the cell
    r.agents = {fits.front()};
    r.notes.push_back("'" + phrase + "' read as " + cell.agent(fits.front()).name + " (of " + agent_names(cell, fits) + ")");
    return r;
  }
  r.error = "'" + phrase + "' fits " + std::to_string(fits.size()) + " agents (" + agent_names(cell, fits) + "); name one" +
            (doing ? " (they can all do what '" + doing_words + "' names)" : "");
  return r;
}

}  // namespace mend::generate::detail
