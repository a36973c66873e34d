#include <mend/generate/instruction.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/validate.hpp>

#include "cell_roles.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <expected>
#include <functional>
#include <map>
#include <set>

namespace mend::generate {
namespace {

struct Token {
  std::string text;   // as written
  std::string lower;  // for matching
  bool number = false;
};

using Tokens = std::vector<Token>;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '\'';
}

// Words, numbers (a unit glued to a number is its own word: "10s" -> 10, s) and punctuation marks.
Tokens tokenize(std::string_view text) {
  Tokens out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) ||
                                 (text[j] == '.' && j + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[j + 1])))))
        ++j;
      out.push_back({std::string(text.substr(i, j - i)), std::string(text.substr(i, j - i)), true});
      i = j;
    } else if (is_word_char(c)) {
      std::size_t j = i;
      while (j < text.size() && is_word_char(text[j])) ++j;
      std::string word(text.substr(i, j - i));
      while (!word.empty() && (word.back() == '-' || word.back() == '\'')) word.pop_back(), --j;
      if (word.empty()) {
        out.push_back({std::string(1, c), std::string(1, c)});
        i = i + 1;
        continue;
      }
      out.push_back({word, lower(word)});
      i = j;
    } else {
      out.push_back({std::string(1, c), std::string(1, c)});
      ++i;
    }
  }
  return out;
}

std::string join(const Tokens& tokens, std::size_t from = 0, std::size_t to = std::string::npos) {
  std::string out;
  to = std::min(to, tokens.size());
  for (std::size_t i = from; i < to; ++i) {
    const bool tight = tokens[i].text == "," || tokens[i].text == ")" || (i > from && tokens[i - 1].text == "(");
    if (!out.empty() && !tight) out += ' ';
    out += tokens[i].text;
  }
  return out;
}

std::string join_list(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
  return out;
}

bool is(const Token& t, std::initializer_list<std::string_view> words) {
  return std::ranges::find(words, std::string_view(t.lower)) != words.end();
}

// Whether the words starting at i read `phrase` ("at the same time").
bool reads(const Tokens& t, std::size_t i, std::initializer_list<std::string_view> phrase) {
  if (i + phrase.size() > t.size()) return false;
  std::size_t k = i;
  for (auto w : phrase)
    if (t[k++].lower != w) return false;
  return true;
}

// ---- Durations ----

std::optional<double> unit_seconds(const Token& t) {
  if (is(t, {"s", "sec", "secs", "second", "seconds"})) return 1.0;
  if (is(t, {"min", "mins", "minute", "minutes"})) return 60.0;
  if (is(t, {"h", "hr", "hrs", "hour", "hours"})) return 3600.0;
  return std::nullopt;
}

// ---- Clauses and how they follow each other ----

enum class After { previous, together };  // in order after the previous step, or at the same time as it

struct Clause {
  Tokens tokens;
  After relation = After::previous;
};

// One leading order or concurrency phrase, removed; returns its relation when there was one.
std::optional<After> strip_marker(Tokens& t) {
  auto drop = [&](std::size_t n, After relation) {
    t.erase(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
    if (!t.empty() && t.front().text == ",") t.erase(t.begin());
    return relation;
  };
  if (t.empty()) return std::nullopt;
  for (auto phrase : {std::initializer_list<std::string_view>{"after", "that"}, {"after", "this"}, {"and", "then"},
                      {"once", "done"}, {"when", "done"}})
    if (reads(t, 0, phrase)) return drop(phrase.size(), After::previous);
  for (auto phrase : {std::initializer_list<std::string_view>{"at", "the", "same", "time"}, {"in", "parallel"}})
    if (reads(t, 0, phrase)) return drop(phrase.size(), After::together);
  if (is(t[0], {"then", "next", "afterwards", "afterward", "finally", "first", "firstly", "subsequently", "lastly", "and"}))
    return drop(1, After::previous);
  if (is(t[0], {"meanwhile", "simultaneously", "concurrently"})) return drop(1, After::together);
  return std::nullopt;
}

// Instructions are a few sentences: longer input is refused before it is read, so that hostile input stays cheap
// (a sentence is split recursively at its order words).
constexpr std::size_t max_instruction_bytes = 16 * 1024;
constexpr std::size_t max_sentence_words = 120;

class Reader {
 public:
  explicit Reader(const Request& request) : req_(request), cell_(*request.cell) {
    for (const auto& n : cell_.nodes) taken_.insert(n.name);
    involved_ = detail::involved_agent(cell_, req_.state, req_.contingency);
    station_ = detail::contingency_station(cell_, req_.state, req_.contingency);
  }

  Reading read() {
    Reading reading;
    if (req_.instruction.size() > max_instruction_bytes) {
      reading.not_read.push_back("the instruction is " + std::to_string(req_.instruction.size()) +
                                 " bytes; an instruction is a few sentences (at most " +
                                 std::to_string(max_instruction_bytes) + " bytes)");
      return reading;
    }
    const Tokens all = tokenize(req_.instruction);
    // Sentences end at . ! ? ; (a decimal point is part of its number).
    std::vector<Clause> clauses;
    Tokens sentence;
    auto flush = [&] {
      if (sentence.size() > max_sentence_words)
        not_read_.push_back("a sentence of " + std::to_string(sentence.size()) + " words (\"" + model::excerpt(join(sentence), 60) +
                            "\"); write one step, or a few joined by 'then', per sentence (at most " +
                            std::to_string(max_sentence_words) + " words)");
      else if (!sentence.empty())
        split_sentence(sentence, After::previous, clauses);
      sentence.clear();
    };
    for (const auto& t : all) {
      if (t.text == "." || t.text == "!" || t.text == "?" || t.text == ";")
        flush();
      else
        sentence.push_back(t);
    }
    flush();
    if (clauses.empty()) not_read_.push_back("the instruction holds no step; write e.g. \"r1 moves away (10 s). Then the human checks for damage, 6 s.\"");
    for (std::size_t i = 0; i < clauses.size(); ++i) read_step(clauses[i], i + 1);
    reading.notes = notes_;
    reading.not_read = not_read_;
    if (not_read_.empty()) reading.procedure = build();
    return reading;
  }

 private:
  // ---- sentences into clauses ----

  bool starts_agent(const Tokens& t, std::size_t i) const {
    if (i >= t.size()) return false;
    std::size_t j = i;
    if (is(t[j], {"the", "a", "an"})) ++j;
    if (j >= t.size()) return false;
    if (is(t[j], {"other", "another", "second", "same", "failed", "affected", "mobile"})) return true;
    return cell_.find_agent(t[j].text) || find_agent_ci(t[j].lower) || role_of(t[j].lower).has_value();
  }

  void split_sentence(Tokens t, After relation, std::vector<Clause>& out) {
    while (auto marker = strip_marker(t)) relation = *marker == After::together ? After::together : relation;
    if (t.empty()) return;
    auto comma = std::ranges::find_if(t, [](const Token& x) { return x.text == ","; });
    // "While X, Y" / "After X, Y" / "Before X, Y": the clause up to the comma, then the rest.
    if (is(t[0], {"while", "after", "before", "once", "when"}) && comma != t.end()) {
      Tokens first(t.begin() + 1, comma), second(comma + 1, t.end());
      if (t[0].lower == "before") {
        split_sentence(second, relation, out);
        split_sentence(first, After::previous, out);
      } else {
        split_sentence(first, relation, out);
        split_sentence(second, t[0].lower == "while" ? After::together : After::previous, out);
      }
      return;
    }
    // Markers inside: "X, then Y", "X and then Y", "X while Y", "Y after X", "X before Y", "X and <agent> Y".
    for (std::size_t i = 1; i < t.size(); ++i) {
      const bool at_comma = t[i - 1].text == ",";
      Tokens left(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(i - (at_comma ? 1 : 0)));
      Tokens right(t.begin() + static_cast<std::ptrdiff_t>(i), t.end());
      if (is(t[i], {"then", "afterwards", "next", "finally"}) || reads(t, i, {"and", "then"}) ||
          reads(t, i, {"after", "that"})) {
        out.push_back({left, relation});
        split_sentence(right, After::previous, out);
        return;
      }
      if (is(t[i], {"while", "meanwhile"}) || (at_comma && reads(t, i, {"at", "the", "same", "time"}) && i + 4 < t.size())) {
        right.erase(right.begin(), right.begin() + (t[i].lower == "at" ? 4 : 1));
        out.push_back({left, relation});
        split_sentence(right, After::together, out);
        return;
      }
      if (t[i].lower == "after" && starts_agent(t, i + 1)) {
        right.erase(right.begin());
        split_sentence(right, relation, out);
        out.push_back({left, After::previous});
        return;
      }
      if (t[i].lower == "before" && starts_agent(t, i + 1)) {
        right.erase(right.begin());
        out.push_back({left, relation});
        split_sentence(right, After::previous, out);
        return;
      }
      if (t[i].lower == "and" && starts_agent(t, i + 1)) {
        right.erase(right.begin());
        out.push_back({left, relation});
        split_sentence(right, After::previous, out);
        return;
      }
    }
    // A trailing "at the same time" / "simultaneously" / "in parallel" joins the step to the previous one.
    for (auto phrase : {std::initializer_list<std::string_view>{"at", "the", "same", "time"}, {"in", "parallel"},
                        {"simultaneously"}, {"concurrently"}, {"meanwhile"}})
      if (t.size() > phrase.size() && reads(t, t.size() - phrase.size(), phrase)) {
        t.resize(t.size() - phrase.size());
        if (!t.empty() && t.back().text == ",") t.pop_back();
        relation = After::together;
        break;
      }
    out.push_back({t, relation});
  }

  // ---- agents ----

  std::optional<model::AgentId> find_agent_ci(const std::string& word) const {
    for (std::size_t i = 0; i < cell_.agents.size(); ++i)
      if (lower(cell_.agents[i].name) == word) return model::AgentId{i};
    return std::nullopt;
  }

  static std::optional<model::AgentKind> role_of(const std::string& word) {
    static const std::map<std::string, model::AgentKind> roles{
        {"human", model::AgentKind::human},      {"person", model::AgentKind::human},
        {"operator", model::AgentKind::human},   {"worker", model::AgentKind::human},
        {"technician", model::AgentKind::human}, {"engineer", model::AgentKind::human},
        {"robot", model::AgentKind::robot},      {"arm", model::AgentKind::robot},
        {"cobot", model::AgentKind::robot},      {"manipulator", model::AgentKind::robot},
        {"platform", model::AgentKind::mobile},  {"agv", model::AgentKind::mobile},
        {"amr", model::AgentKind::mobile}};
    auto it = roles.find(word);
    return it == roles.end() ? std::nullopt : std::optional(it->second);
  }

  std::string agent_names(const std::vector<model::AgentId>& agents) const {
    std::vector<std::string> names;
    for (auto a : agents) names.push_back(cell_.agent(a).name);
    return join_list(names, ", ");
  }

  // Reads the agent phrase at the start of a step; sets `used` to the tokens it took. On failure the reason.
  std::expected<model::AgentId, std::string> read_agent(const Tokens& t, std::size_t& used) {
    std::size_t i = 0;
    if (i < t.size() && is(t[i], {"it", "he", "she", "they"})) {
      used = 1;
      if (last_agent_) return *last_agent_;
      if (involved_) return *involved_;
      return std::unexpected("'" + t[i].text + "' refers to no agent named before");
    }
    if (i < t.size() && is(t[i], {"the", "a", "an"})) ++i;
    enum class Which { any, other, same } which = Which::any;
    if (i < t.size() && is(t[i], {"other", "another", "second"})) which = Which::other, ++i;
    else if (i < t.size() && is(t[i], {"same", "failed", "affected"})) which = Which::same, ++i;
    if (i >= t.size()) return std::unexpected("no agent");
    // An agent's id, alone or after its role ("robot r1").
    if (auto id = cell_.find_agent(t[i].text) ? cell_.find_agent(t[i].text) : find_agent_ci(t[i].lower)) {
      used = i + 1;
      return *id;
    }
    std::optional<model::AgentKind> kind;
    if (t[i].lower == "mobile" && i + 1 < t.size() && is(t[i + 1], {"platform", "robot", "base"})) {
      kind = model::AgentKind::mobile;
      i += 2;
    } else if ((kind = role_of(t[i].lower))) {
      ++i;
    } else {
      return std::unexpected("'" + t[i].text + "' is neither an agent of the cell (" + agent_names(all_agents()) +
                             ") nor a role (the human, the robot, the mobile platform)");
    }
    if (i < t.size()) {
      if (auto id = cell_.find_agent(t[i].text); id && cell_.agent(*id).kind == *kind) {
        used = i + 1;
        return *id;
      }
    }
    std::optional<std::string> station;
    if (i + 1 < t.size() && is(t[i], {"at", "of", "from", "in"}) && t[i + 1].lower == "station" && i + 2 < t.size()) {
      station = t[i + 2].text;
      i += 3;
    }
    used = i;
    const std::string role = std::string(model::to_string(*kind)) + (station ? " at station " + *station : "");
    std::vector<model::AgentId> fits;
    for (auto a : all_agents()) {
      const auto& agent = cell_.agent(a);
      if (agent.kind != *kind) continue;
      if (station && lower(agent.station.value_or("")) != lower(*station)) continue;
      if (which == Which::other && involved_ && a == *involved_) continue;
      if (which == Which::same && (!involved_ || a != *involved_)) continue;
      fits.push_back(a);
    }
    if (fits.empty())
      return std::unexpected("the cell has no " + std::string(which == Which::other ? "other " : "") + role +
                             (which == Which::same ? " that the contingency concerns" : ""));
    if (fits.size() == 1) return fits.front();
    // Several fit: the agent the contingency concerns, else the one at its station, else one able to do the failed task.
    std::vector<std::function<bool(model::AgentId)>> preferences{
        [&](model::AgentId a) { return which != Which::other && involved_ && a == *involved_; },
        [&](model::AgentId a) { return station_ && cell_.agent(a).station == station_; },
        [&](model::AgentId a) { return can_do_failed(a); }};
    for (const auto& prefer : preferences) {
      std::vector<model::AgentId> preferred;
      std::ranges::copy_if(fits, std::back_inserter(preferred), prefer);
      if (preferred.size() == 1) {
        notes_.push_back("'" + join(t, 0, used) + "' read as " + cell_.agent(preferred.front()).name);
        return preferred.front();
      }
      if (!preferred.empty()) fits = preferred;
    }
    if (which == Which::other && !fits.empty()) {  // any other one will do: the first in the cell
      notes_.push_back("'" + join(t, 0, used) + "' read as " + cell_.agent(fits.front()).name + " (of " +
                       agent_names(fits) + ")");
      return fits.front();
    }
    return std::unexpected("'" + join(t, 0, used) + "' fits " + std::to_string(fits.size()) + " agents (" +
                           agent_names(fits) + "); name one");
  }

  std::vector<model::AgentId> all_agents() const {
    std::vector<model::AgentId> out;
    for (std::size_t i = 0; i < cell_.agents.size(); ++i) out.push_back(model::AgentId{i});
    return out;
  }

  bool can_do_failed(model::AgentId a) const {
    auto failed = cell_.find_node(req_.contingency.failed);
    return failed && std::ranges::any_of(cell_.atomic_tasks(*failed), [&](model::NodeId t) { return cell_.capability(t, a); });
  }

  // ---- steps ----

  struct Step {
    std::size_t number = 0;
    std::string text;
    After relation = After::previous;
    std::optional<procedure::AddNode> task;  // parent and position filled in when the structure is built
    std::vector<procedure::OperationKind> other;  // agent models and agent states
  };

  void fail(std::size_t number, const std::string& text, const std::string& what) {
    not_read_.push_back("step " + std::to_string(number) + " (\"" + model::excerpt(text, 80) + "\"): " + what);
  }

  // Removes the one duration of a step ("(10 s)", ", 6 s", "for 2 min", "takes about 5 seconds"); a number that
  // is not a duration, or a second duration, is reported.
  std::optional<std::optional<double>> take_duration(Tokens& t, std::size_t number, const std::string& text) {
    std::optional<double> seconds;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!t[i].number) continue;
      const auto unit = i + 1 < t.size() ? unit_seconds(t[i + 1]) : std::nullopt;
      if (!unit) {
        fail(number, text, "'" + join(t, i, i + 2) + "' is a number but not a duration; write durations like '10 s' or '2 min'");
        return std::nullopt;
      }
      if (seconds) {
        fail(number, text, "two durations; give one per step");
        return std::nullopt;
      }
      seconds = std::stod(t[i].text) * *unit;
      std::size_t from = i, to = i + 2;
      while (from > 0 && (t[from - 1].text == "(" || t[from - 1].text == "," ||
                          is(t[from - 1], {"for", "in", "about", "approximately", "roughly", "around", "takes", "taking",
                                           "within", "lasting", "of", "~"})))
        --from;
      if (to < t.size() && t[to].text == ")") ++to;
      t.erase(t.begin() + static_cast<std::ptrdiff_t>(from), t.begin() + static_cast<std::ptrdiff_t>(to));
      i = from;
      if (i > 0) --i;
    }
    while (!t.empty() && (t.back().text == "," || t.back().text == ")")) t.pop_back();
    return seconds;
  }

  static std::string verb_lemma(std::string word) {
    std::erase(word, '-');
    static const std::map<std::string, std::string> irregular{{"does", "do"}, {"goes", "go"}, {"has", "have"}};
    if (auto it = irregular.find(word); it != irregular.end()) return it->second;
    if (procedure::is_known_verb(word)) return word;
    auto ends = [&](std::string_view s) { return word.size() > s.size() && word.ends_with(s); };
    if (ends("ies")) return word.substr(0, word.size() - 3) + "y";
    for (std::string_view s : {"sses", "shes", "ches", "xes", "zes"})
      if (ends(s)) return word.substr(0, word.size() - 2);
    if (ends("s") && !ends("ss")) return word.substr(0, word.size() - 1);
    return word;
  }

  void read_step(Clause& clause, std::size_t number) {
    Tokens t = clause.tokens;
    while (!t.empty() && (t.front().text == "," || t.front().text == "(")) t.erase(t.begin());
    const std::string text = join(t);
    if (t.empty()) return;
    auto seconds = take_duration(t, number, text);
    if (!seconds) return;
    std::size_t used = 0;
    auto agent = read_agent(t, used);
    if (!agent) {
      fail(number, text, "could not tell who: " + agent.error());
      return;
    }
    last_agent_ = *agent;
    Step step{number, text, clause.relation, {}, {}};
    Tokens rest(t.begin() + static_cast<std::ptrdiff_t>(used), t.end());
    if (read_agent_state(rest, *agent, *seconds, step) || read_takeover(rest, *agent, *seconds, step)) {
      if (!step.other.empty()) steps_.push_back(std::move(step));
      return;
    }
    read_task(rest, *agent, *seconds, step);
  }

  // "r2 is down", "r2 is unavailable for 5 min", "r2 is available again".
  bool read_agent_state(const Tokens& t, model::AgentId agent, std::optional<double> seconds, Step& step) {
    if (t.empty() || !is(t[0], {"is", "goes", "becomes", "gets", "stays", "remains", "was"})) return false;
    std::size_t i = 1;
    if (i < t.size() && is(t[i], {"now", "temporarily", "currently"})) ++i;
    if (i >= t.size()) return false;
    std::optional<std::string> state;
    if (is(t[i], {"unavailable", "down", "offline", "broken", "away", "faulty", "blocked"}) || reads(t, i, {"out", "of", "service"}))
      state = "unavailable";
    else if (is(t[i], {"available", "back", "online", "repaired"}))
      state = "available";
    if (!state) return false;
    procedure::SetAgentState s{cell_.agent(agent).name, *state, std::nullopt};
    if (seconds && *state == "unavailable") {
      const double now = req_.state ? req_.state->now : 0;
      s.until = now + *seconds;
      notes_.push_back("step " + std::to_string(step.number) + ": " + s.agent + " away until " +
                       model::format_number(*s.until) + " (now + " + model::format_number(*seconds) + " s)");
    }
    step.other.push_back(s);
    return true;
  }

  // "the human takes over screw_screw1 (12 s)", "H takes over r2's tasks", "H does the failed task instead".
  bool read_takeover(const Tokens& t, model::AgentId agent, std::optional<double> seconds, Step& step) {
    std::size_t i = 0;
    if (reads(t, 0, {"takes", "over"}) || reads(t, 0, {"take", "over"}) || reads(t, 0, {"takes", "on"}))
      i = 2;
    else if (!t.empty() && is(t[0], {"does", "performs", "handles"}))
      i = 1;
    else
      return false;
    Tokens object(t.begin() + static_cast<std::ptrdiff_t>(std::min(i, t.size())), t.end());
    if (!object.empty() && is(object.back(), {"instead", "too", "also"})) object.pop_back();
    std::vector<model::NodeId> tasks;
    std::optional<model::AgentId> from;  // whose work it was, for the estimate
    if (object.size() == 1 && cell_.find_node(object[0].text)) {
      tasks.push_back(*cell_.find_node(object[0].text));
    } else if (reads(object, 0, {"the", "failed", "task"}) && cell_.find_node(req_.contingency.failed)) {
      tasks.push_back(*cell_.find_node(req_.contingency.failed));
    } else {
      // "the tasks of r2", "r2's tasks", "its tasks", "the work of the robot"
      std::size_t used = 0;
      Tokens who;
      if (reads(object, 0, {"the", "tasks", "of"}) || reads(object, 0, {"the", "work", "of"}))
        who.assign(object.begin() + 3, object.end());
      else if (object.size() >= 2 && is(object.back(), {"tasks", "work"})) {
        who.assign(object.begin(), object.end() - 1);
        if (!who.empty() && who.back().lower.ends_with("'s")) {
          who.back().text.resize(who.back().text.size() - 2);
          who.back().lower.resize(who.back().lower.size() - 2);
        }
      }
      if (who.empty()) {
        if (i == 1) return false;  // "does" / "performs" with an object that is no task: an ordinary step
        fail(step.number, step.text, "'" + join(object) + "' names no task of the cell; name a task id, \"the failed task\" or \"the tasks of AGENT\"");
        return true;
      }
      auto owner = read_agent(who, used);
      if (!owner || used != who.size()) {
        fail(step.number, step.text, "could not tell whose tasks: " + (owner ? "'" + join(who) + "'" : owner.error()));
        return true;
      }
      from = *owner;
      for (auto task : cell_.atomic_tasks()) {
        const auto status = req_.state ? req_.state->status(task) : model::TaskStatus::pending;
        if (status == model::TaskStatus::done || status == model::TaskStatus::running) continue;
        if (cell_.capability(task, *owner) && !cell_.capability(task, agent)) tasks.push_back(task);
      }
      if (tasks.empty()) {
        fail(step.number, step.text, cell_.agent(*owner).name + " has no task left that " + cell_.agent(agent).name + " cannot do already");
        return true;
      }
    }
    for (auto task : tasks) {
      const auto& node = cell_.node(task);
      if (node.kind != model::NodeKind::atomic) {
        fail(step.number, step.text, "'" + node.name + "' is not an atomic task; an agent takes over atomic tasks");
        return true;
      }
      std::optional<double> d = seconds;
      if (!d) {
        // As long as the agent whose work it was (else the fastest) takes.
        if (from) d = detail::duration_of(cell_, task, *from);
        if (!d) d = node.fastest_duration();
        if (!d) {
          fail(step.number, step.text, "no duration for " + node.name + " and none in the task model; add one, e.g. '(10 s)'");
          return true;
        }
        estimated_++;
        notes_.push_back("step " + std::to_string(step.number) + ": " + node.name + " takes " + cell_.agent(agent).name + " " +
                         model::format_number(*d) + " s, estimated as the task model's time for it");
      }
      step.other.push_back(procedure::AddAgentModel{node.name, cell_.agent(agent).name, d});
    }
    return true;
  }

  void read_task(const Tokens& t, model::AgentId agent, std::optional<double> seconds, Step& step) {
    std::size_t i = 0;
    while (i < t.size() && t[i].lower.size() > 2 && t[i].lower.ends_with("ly") && !procedure::is_known_verb(t[i].lower)) ++i;  // "slowly"
    if (i < t.size() && is(t[i], {"will", "should", "must", "can", "shall"})) ++i;
    if (i >= t.size()) {
      fail(step.number, step.text, "no action after the agent; say what it does, e.g. 'checks for damage'");
      return;
    }
    const std::string verb = verb_lemma(t[i].lower);
    if (!procedure::is_known_verb(verb)) {
      fail(step.number, step.text, "'" + t[i].text + "' is not a verb mend knows; start with what the agent does, e.g. 'checks', 'moves', 'replaces', 'waits'");
      return;
    }
    ++i;
    static const std::set<std::string> particles{"away", "back", "up", "down", "out", "off", "aside", "over", "clear"};
    static const std::set<std::string> prepositions{"from", "to", "with", "for", "at", "on", "in", "into", "onto", "of", "by",
                                                    "under", "near", "using", "towards", "toward", "through", "around", "until", "so"};
    static const std::set<std::string> determiners{"the", "a", "an", "its", "their", "his", "her", "this", "that", "any", "all", "some"};
    std::vector<std::string> parts{verb};
    auto noun_phrase = [&] {
      std::vector<std::string> np;
      while (i < t.size() && determiners.contains(t[i].lower)) ++i;
      while (i < t.size() && !prepositions.contains(t[i].lower) && t[i].text != "," && t[i].text != "(" && np.size() < 3) {
        if (t[i].lower != "and") np.push_back(detail::slug(t[i].lower));
        ++i;
      }
      std::erase(np, std::string());
      return np;
    };
    bool particle = false;
    if (i < t.size() && particles.contains(t[i].lower)) parts.push_back(t[i++].lower), particle = true;
    auto np = noun_phrase();
    if (np.empty() && !particle && i < t.size() && prepositions.contains(t[i].lower)) {
      ++i;
      np = noun_phrase();
    }
    parts.insert(parts.end(), np.begin(), np.end());
    std::string id = "recovery-" + join_list(parts, "_");
    if (!taken_.insert(id).second) {
      std::string base = id;
      for (int n = 2; !taken_.insert(id = base + "_" + std::to_string(n)).second; ++n) {
      }
    }
    const std::string& agent_name = cell_.agent(agent).name;
    if (!seconds) {
      seconds = estimate(id, agent, step);
      if (!seconds) return;
    }
    step.task = procedure::AddNode{{}, id, "atomic", agent_name, seconds, std::nullopt};
    steps_.push_back(std::move(step));
  }

  // A duration for a step that gave none: the failed task's for a re-attempt, a like task's in the task model,
  // else a like task's in the examples.
  std::optional<double> estimate(const std::string& id, model::AgentId agent, const Step& step) {
    static const std::set<std::string> redo{"reattempt", "retry", "redo", "repeat", "reinsert", "restart"};
    const std::string verb = detail::words(id).front();
    const std::string& who = cell_.agent(agent).name;
    auto noted = [&](double seconds, const std::string& from) {
      ++estimated_;
      notes_.push_back("step " + std::to_string(step.number) + ": no duration given; " + model::format_number(seconds) +
                       " s estimated from " + from);
      return seconds;
    };
    if (auto failed = cell_.find_node(req_.contingency.failed); redo.contains(verb) && failed)
      if (auto seconds = detail::duration_of(cell_, *failed, agent))
        return noted(*seconds, who + "'s time for the failed task " + req_.contingency.failed);
    if (auto like = detail::similar_task_duration(cell_, agent, id))
      return noted(like->seconds, "the task model (" + like->task + " by " + like->agent + ")");
    for (const auto& example : req_.examples) {
      auto p = parse_example(example);
      if (!p) continue;
      for (const auto& op : p->operations)
        if (const auto* a = std::get_if<procedure::AddNode>(&op.op); a && a->duration && !detail::words(a->id).empty() &&
                                                                     detail::words(a->id).front() == verb)
          return noted(*a->duration, "the example " + example.id + " (" + a->id + ")");
    }
    fail(step.number, step.text, "no duration given and no like task to estimate it from; add one, e.g. '(10 s)'");
    return std::nullopt;
  }

  // ---- the procedure ----

  procedure::Procedure build() {
    procedure::Procedure p;
    p.contingency = req_.contingency;
    const std::string base = detail::contingency_slug(req_.contingency);
    const std::string slug = base.empty() ? "instruction" : base;
    p.name = "recovery_" + slug;
    std::vector<std::vector<const Step*>> groups;
    for (const auto& s : steps_) {
      if (!s.task) continue;
      if (s.relation == After::together && !groups.empty())
        groups.back().push_back(&s);
      else
        groups.push_back({&s});
    }
    std::vector<procedure::OperationKind> ops;
    if (!groups.empty()) {
      std::string root = "recovery-" + slug;
      while (!taken_.insert(root).second) root += "_2";
      ops.push_back(procedure::AddNode{{"", true}, root, "sequential", {}, {}, {}});
      int together = 0;
      for (const auto& group : groups) {
        std::string parent = root;
        if (group.size() > 1) {
          parent = root + "-together" + std::to_string(++together);
          taken_.insert(parent);
          ops.push_back(procedure::AddNode{{root, false}, parent, "parallel", {}, {}, {}});
        }
        for (const Step* s : group) {
          procedure::AddNode n = *s->task;
          n.parent = {parent, false};
          ops.push_back(n);
        }
      }
    }
    for (const auto& s : steps_)
      for (const auto& o : s.other) ops.push_back(o);
    for (auto& o : ops) p.operations.push_back({std::move(o), {}});
    return p;
  }

  const Request& req_;
  const model::Cell& cell_;
  std::optional<model::AgentId> involved_;
  std::optional<std::string> station_;
  std::optional<model::AgentId> last_agent_;
  std::set<std::string> taken_;
  std::vector<Step> steps_;
  std::vector<std::string> notes_;
  std::vector<std::string> not_read_;
  int estimated_ = 0;

 public:
  [[nodiscard]] int estimated() const { return estimated_; }
};

}  // namespace

Reading read_instruction(const Request& request) {
  if (!request.cell) return {std::nullopt, {}, {"no cell given"}};
  return Reader(request).read();
}

std::expected<Proposal, model::Error> InstructionReader::generate(const Request& request) const {
  if (auto checked = check_request(request); !checked) return std::unexpected(checked.error());
  Proposal proposal;
  proposal.source = source();
  proposal.generator = std::string(name());
  Reader reader(request);
  Reading reading = reader.read();
  proposal.notes = reading.notes;
  if (!reading.procedure) {
    proposal.no_confident_reason = "could not read: " + join_list(reading.not_read, "; ");
    return proposal;
  }
  const double score = std::max(0.5, 1.0 - 0.1 * reader.estimated());
  auto candidate = make_candidate(std::move(*reading.procedure), request, score, reading.notes);
  if (!candidate.valid()) {
    std::vector<std::string> errors;
    for (const auto& d : candidate.diagnostics.items)
      if (d.severity == model::Severity::error) errors.push_back(d.message);
    proposal.no_confident_reason = "the instruction reads as a procedure that does not validate: " + join_list(errors, "; ");
    return proposal;
  }
  proposal.candidates.push_back(std::move(candidate));
  return proposal;
}

std::expected<Proposal, model::Error> instruct(const Request& request) { return InstructionReader{}.generate(request); }

}  // namespace mend::generate
