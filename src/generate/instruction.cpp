// The step builder of the instruction reader: sentences into clauses, each clause into steps (who, what, how
// long), steps into a procedure. Words and durations are in instruction_words, agents in instruction_agents,
// tasks named in words in instruction_tasks.
#include <mend/generate/instruction.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/validate.hpp>

#include "cell_roles.hpp"
#include "instruction_agents.hpp"
#include "instruction_tasks.hpp"
#include "instruction_words.hpp"

#include <algorithm>
#include <expected>
#include <set>

namespace mend::generate {
namespace {

using detail::is;
using detail::join;
using detail::reads;
using detail::Token;
using detail::Tokens;

std::string join_list(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
  return out;
}

Tokens slice(const Tokens& t, std::size_t from, std::size_t to = std::string::npos) {
  to = std::min(to, t.size());
  from = std::min(from, to);
  return Tokens(t.begin() + static_cast<std::ptrdiff_t>(from), t.begin() + static_cast<std::ptrdiff_t>(to));
}

// ---- Clauses and how they follow each other ----

enum class After { previous, together };  // in order after the previous step, or at the same time as it

struct Clause {
  Tokens tokens;
  After relation = After::previous;
  bool opens_sentence = false;  // a clause with no subject here is an order (the agent concerned does it)
};

// One leading order or concurrency phrase, removed; returns its relation when there was one.
std::optional<After> strip_marker(Tokens& t) {
  auto drop = [&](std::size_t n, After relation) {
    t.erase(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
    if (!t.empty() && t.front().text == ",") t.erase(t.begin());
    return relation;
  };
  if (t.empty()) return std::nullopt;
  for (auto phrase : {std::initializer_list<std::string_view>{"after", "that"}, {"after", "this"}, {"after", "which"},
                      {"and", "then"}, {"once", "done"}, {"when", "done"}, {"once", "that", "is", "done"}, {"so", "that"}})
    if (reads(t, 0, phrase)) return drop(phrase.size(), After::previous);
  for (auto phrase : {std::initializer_list<std::string_view>{"at", "the", "same", "time"}, {"in", "parallel"},
                      {"in", "the", "meantime"}})
    if (reads(t, 0, phrase)) return drop(phrase.size(), After::together);
  if (is(t[0], {"then", "next", "afterwards", "afterward", "finally", "first", "firstly", "subsequently", "lastly", "and",
                "second", "secondly", "third", "thirdly", "so", "please", "kindly"}) &&
      !(t.size() > 1 && t[0].lower == "second" && !is(t[1], {","})))
    return drop(1, After::previous);
  if (is(t[0], {"meanwhile", "simultaneously", "concurrently"})) return drop(1, After::together);
  return std::nullopt;
}

// Instructions are a few sentences: longer input is refused before it is read, so that hostile input stays cheap
// (a sentence is split recursively at its order words).
constexpr std::size_t max_instruction_bytes = 16 * 1024;
constexpr std::size_t max_sentence_words = 120;

// How a clause names its agent: as a subject ("r2 is down"), as the object of an order ("Take r2 out of
// service"), or not at all in an order ("Shut off the fuel supply": a step, never an agent state).
enum class Mood { stated, order_to_agent, order };

bool causative(const Token& t) { return is(t, {"have", "let", "get", "ask", "tell", "make", "instruct", "order"}); }

class Reader {
 public:
  explicit Reader(const Request& request)
      : req_(request),
        cell_(*request.cell),
        verbs_(cell_verbs(cell_)),
        scene_{cell_, detail::involved_agent(cell_, req_.state, req_.contingency),
               detail::contingency_station(cell_, req_.state, req_.contingency), cell_.find_node(req_.contingency.failed), verbs_} {
    for (const auto& n : cell_.nodes) taken_.insert(n.name);
    if (scene_.failed) {
      const auto w = detail::words(cell_.node(*scene_.failed).name);
      if (!w.empty()) failed_verb_ = w.front();
    }
  }

  Reading read() {
    Reading reading;
    if (req_.instruction.size() > max_instruction_bytes) {
      reading.not_read.push_back("the instruction is " + std::to_string(req_.instruction.size()) +
                                 " bytes; an instruction is a few sentences (at most " +
                                 std::to_string(max_instruction_bytes) + " bytes)");
      return reading;
    }
    const Tokens all = detail::tokenize(req_.instruction);
    // Sentences end at . ! ? ; (a decimal point is part of its number).
    std::vector<Clause> clauses;
    Tokens sentence;
    auto flush = [&] {
      if (sentence.size() > max_sentence_words) {
        not_read_.push_back("a sentence of " + std::to_string(sentence.size()) + " words (\"" + model::excerpt(join(sentence), 60) +
                            "\"); write one step, or a few joined by 'then', per sentence (at most " +
                            std::to_string(max_sentence_words) + " words)");
      } else if (!sentence.empty()) {
        const std::size_t first = clauses.size();
        split_sentence(sentence, After::previous, clauses);
        if (first < clauses.size()) clauses[first].opens_sentence = true;
      }
      sentence.clear();
    };
    for (const auto& t : all) {
      if (t.text == "." || t.text == "!" || t.text == "?" || t.text == ";")
        flush();
      else
        sentence.push_back(t);
    }
    flush();
    give_durations_to_their_steps(clauses);
    if (clauses.empty()) not_read_.push_back("the instruction holds no step; write e.g. \"r1 moves away (10 s). Then the human checks for damage, 6 s.\"");
    for (std::size_t i = 0; i < clauses.size(); ++i) read_step(clauses[i], i + 1);
    reading.notes = notes_;
    reading.not_read = not_read_;
    if (not_read_.empty()) reading.procedure = build();
    return reading;
  }

  [[nodiscard]] int estimated() const { return estimated_; }

 private:
  // The verbs of the cell's task ids (B_insert_engine: insert), for lemmas.
  static std::set<std::string> cell_verbs(const model::Cell& cell) {
    std::set<std::string> out;
    for (auto task : cell.atomic_tasks())
      if (auto w = detail::words(cell.node(task).name); !w.empty()) out.insert(w.front());
    return out;
  }

  // ---- sentences into clauses ----

  // A clause that is only a duration ("it takes about 20 seconds") times the step before it; durations listed
  // at the end of the last of several steps ("picks up the tank and places it, 7 s and 9 s") go one to each of
  // the steps of its sentence that have none.
  void give_durations_to_their_steps(std::vector<Clause>& clauses) const {
    auto durations_of = [](const Tokens& t) {
      std::optional<std::size_t> count_at;
      return detail::find_durations(t, count_at);
    };
    for (std::size_t i = 1; i < clauses.size(); ++i) {
      const Tokens& t = clauses[i].tokens;
      const auto found = durations_of(t);
      if (found.empty()) continue;
      Tokens rest;
      std::size_t next = 0;
      for (const auto& d : found) rest.insert(rest.end(), t.begin() + static_cast<std::ptrdiff_t>(next), t.begin() + static_cast<std::ptrdiff_t>(d.from)), next = d.to;
      rest.insert(rest.end(), t.begin() + static_cast<std::ptrdiff_t>(next), t.end());
      std::erase_if(rest, [](const Token& x) { return x.text == "," || x.text == "(" || x.text == ")" || is(x, {"and", "it", "this", "that", "which"}); });
      auto& before = clauses[i - 1].tokens;
      if (rest.empty() && found.size() == 1 && durations_of(before).empty()) {
        before.push_back({",", ","});
        before.insert(before.end(), t.begin() + static_cast<std::ptrdiff_t>(found.front().from), t.begin() + static_cast<std::ptrdiff_t>(found.front().to));
        clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(i--));
        continue;
      }
      // Several durations for what reads as one verb: the steps before it in the sentence take the first ones.
      const std::size_t n = found.size();
      if (n < 2 || i + 1 < n) continue;
      bool one_verb = true;
      for (std::size_t k = 0; k + 1 < found.front().from; ++k)
        if ((t[k].lower == "and" || t[k].text == ",") && detail::verb_like(t, k + 1, verbs_)) one_verb = false;
      bool takers = true;
      for (std::size_t k = i + 1 - n; k < i; ++k)
        if (!durations_of(clauses[k].tokens).empty() || (k > i + 1 - n && clauses[k].opens_sentence)) takers = false;
      if (!one_verb || !takers || clauses[i].opens_sentence) continue;
      for (std::size_t m = 0; m + 1 < n; ++m) {
        auto& to = clauses[i + 1 - n + m].tokens;
        to.push_back({",", ","});
        to.insert(to.end(), t.begin() + static_cast<std::ptrdiff_t>(found[m].from), t.begin() + static_cast<std::ptrdiff_t>(found[m].to));
      }
      Tokens kept;
      std::size_t from = 0;
      for (std::size_t m = 0; m + 1 < n; ++m)
        kept.insert(kept.end(), t.begin() + static_cast<std::ptrdiff_t>(from), t.begin() + static_cast<std::ptrdiff_t>(found[m].from)), from = found[m].to;
      kept.insert(kept.end(), t.begin() + static_cast<std::ptrdiff_t>(from), t.end());
      clauses[i].tokens = std::move(kept);
    }
  }

  detail::AgentReading agents_at(const Tokens& t, std::size_t i) const { return detail::read_agents(scene_, t, i, last_agents_); }

  // Whether a new clause starts at i: an agent followed by a verb, an order to an agent ("have the human
  // check"), or a verb in the third person or followed by what a verb takes ("lifts it off", "fit a new one").
  bool starts_clause(const Tokens& t, std::size_t i) const {
    if (i >= t.size()) return false;
    if (auto who = agents_at(t, i); who.used > 0) return detail::verb_like(t, i + who.used, verbs_);
    if (causative(t[i]) && agents_at(t, i + 1).used > 0) return true;
    if (!detail::verb_like(t, i, verbs_)) return false;
    if (detail::inflected(t[i], verbs_)) return true;
    return i + 1 < t.size() && (detail::is_determiner(t[i + 1]) || detail::is_pronoun(t[i + 1]) || detail::is_particle(t[i + 1]));
  }

  // "r1 picks and places": the words before "and" are a subject and one verb, so the verbs share an object.
  bool verbs_joined(const Tokens& t, std::size_t and_at) const {
    if (and_at == 0 || !detail::verb_like(t, and_at - 1, verbs_)) return false;
    if (and_at == 1) return true;
    return agents_at(slice(t, 0, and_at - 1), 0).used == and_at - 1;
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
    // Markers inside: "X, then Y", "X and then Y", "X while Y", "Y after X", "X before Y", "X and <agent> Y",
    // "X unbolts it, 6 s, and lifts it off", "X unclips it (5 s), straightens it (10 s)".
    for (std::size_t i = 1; i < t.size(); ++i) {
      const bool at_comma = t[i - 1].text == ",";
      Tokens left = slice(t, 0, i - (at_comma ? 1 : 0));
      Tokens right = slice(t, i);
      if (is(t[i], {"then", "afterwards"}) || (is(t[i], {"next", "finally"}) && (at_comma || starts_clause(t, i + 1))) || reads(t, i, {"and", "then"}) ||
          reads(t, i, {"after", "that"}) || reads(t, i, {"after", "which"}) ||
          (t[i].lower == "so" && (at_comma || agents_at(t, i + 1).used > 0 || (i + 1 < t.size() && t[i + 1].lower == "that")) &&
           (starts_clause(t, i + 1) || (i + 1 < t.size() && t[i + 1].lower == "that" && starts_clause(t, i + 2))))) {
        out.push_back({left, relation});
        split_sentence(right, After::previous, out);
        return;
      }
      if (t[i].lower == "while" || (t[i].lower == "meanwhile" && starts_clause(t, i + 1)) || (at_comma && reads(t, i, {"at", "the", "same", "time"}) && i + 4 < t.size())) {
        right.erase(right.begin(), right.begin() + (t[i].lower == "at" ? 4 : 1));
        out.push_back({left, relation});
        split_sentence(right, After::together, out);
        return;
      }
      // "X after Y does Z", "X before fastening the strap" (a gerund: the same agent's next step).
      if ((t[i].lower == "after" || t[i].lower == "before") &&
          (agents_at(t, i + 1).used > 0 || (i + 1 < t.size() && t[i + 1].lower.size() > 4 && t[i + 1].lower.ends_with("ing") &&
                                            detail::verb_like(t, i + 1, verbs_)))) {
        right.erase(right.begin());
        if (t[i].lower == "after") {
          split_sentence(right, relation, out);
          out.push_back({left, After::previous});
        } else {
          out.push_back({left, relation});
          split_sentence(right, After::previous, out);
        }
        return;
      }
      // "tech_E and tech_X remove the shock": an "and" inside the subject joins agents, not clauses.
      const bool at_and = t[i].lower == "and" && starts_clause(t, i + 1) && !verbs_joined(t, i) && agents_at(t, 0).used <= i;
      if (at_and || (at_comma && starts_clause(t, i))) {
        if (at_and) right.erase(right.begin());
        out.push_back({left, relation});
        split_sentence(right, After::previous, out);
        return;
      }
    }
    // "X meanwhile (60 s)": a concurrency word that starts no clause joins this step to the previous one.
    for (std::size_t i = 1; i < t.size(); ++i)
      if (is(t[i], {"meanwhile", "simultaneously", "concurrently"}) && !starts_clause(t, i + 1)) {
        t.erase(t.begin() + static_cast<std::ptrdiff_t>(i));
        relation = After::together;
        break;
      }
    // A trailing "at the same time" / "simultaneously" / "in parallel" joins the step to the previous one.
    for (auto phrase : {std::initializer_list<std::string_view>{"at", "the", "same", "time"}, {"in", "parallel"},
                        {"in", "the", "meantime"}, {"simultaneously"}, {"concurrently"}, {"meanwhile"}})
      if (t.size() > phrase.size() && reads(t, t.size() - phrase.size(), phrase)) {
        t.resize(t.size() - phrase.size());
        if (!t.empty() && t.back().text == ",") t.pop_back();
        relation = After::together;
        break;
      }
    out.push_back({t, relation});
  }

  // ---- steps ----

  struct Step {
    std::size_t number = 0;
    std::string text;
    After relation = After::previous;
    std::optional<procedure::AddNode> task;       // parent and position filled in when the structure is built
    std::vector<procedure::OperationKind> other;  // agent models and agent states
  };

  void fail(std::size_t number, const std::string& text, const std::string& what) {
    not_read_.push_back("step " + std::to_string(number) + " (\"" + model::excerpt(text, 80) + "\"): " + what);
  }

  static std::string stopped_at(const Tokens& t, std::size_t i) {
    return " (stopped at '" + model::excerpt(join(t, i, i + 6), 50) + "')";
  }

  const std::string& name_of(model::AgentId a) const { return cell_.agent(a).name; }

  void read_step(const Clause& clause, std::size_t number) {
    Tokens t = clause.tokens;
    while (!t.empty() && (t.front().text == "," || t.front().text == "(")) t.erase(t.begin());
    if (t.empty()) return;
    const std::string text = join(t);
    if (is(t[0], {"if", "unless", "whenever"}) || reads(t, 0, {"in", "case"})) {
      fail(number, text, "a condition is not read" + stopped_at(t, 0) + "; write only the steps to take");
      return;
    }
    for (std::size_t i = 0; i < t.size(); ++i)
      if (is(t[i], {"not", "don't", "doesn't", "never", "mustn't", "shouldn't", "cannot", "can't"}) &&
          !(t[i].lower == "not" && i + 1 < t.size() && is(t[i + 1], {"available"}))) {
        fail(number, text, "a negation is not read" + stopped_at(t, i) + "; say what is to be done");
        return;
      }
    // How long: every duration, taken out of the words.
    std::optional<std::size_t> count_at;
    const auto durations = detail::find_durations(t, count_at);
    if (count_at) {
      fail(number, text, "'" + join(t, *count_at, *count_at + (t[*count_at].number ? 2 : 1)) +
                             "' is a number but not a duration; a repetition is not read, write each step (durations like '10 s' or '2 min')");
      return;
    }
    std::vector<double> seconds;
    for (const auto& d : durations) {
      seconds.push_back(d.seconds);
      if (d.range)
        notes_.push_back("step " + std::to_string(number) + ": '" + join(t, d.from, d.to) + "' read as " +
                         model::format_number(d.seconds) + " s, the middle of the range");
    }
    for (auto d = durations.rbegin(); d != durations.rend(); ++d)
      t.erase(t.begin() + static_cast<std::ptrdiff_t>(d->from), t.begin() + static_cast<std::ptrdiff_t>(d->to));
    std::erase_if(t, [](const Token& x) { return x.text == "(" || x.text == ")"; });
    while (!t.empty() && (t.back().text == "," || is(t.back(), {"and", "or", "each", "respectively"}))) t.pop_back();
    if (t.empty()) {
      fail(number, text, "a duration with no step; say who does what, e.g. 'r1 moves away (10 s)'");
      return;
    }
    // Who: a subject, an order to an agent ("have H check", "stop the arm"), or none (the clause before's
    // agent, or for an order the agent concerned).
    const std::vector<model::AgentId> before = last_agents_;
    std::vector<model::AgentId> agents;
    Tokens verb_phrase;
    Mood mood = Mood::stated;
    auto take = [&](const detail::AgentReading& who, std::size_t at) {
      notes_.insert(notes_.end(), who.notes.begin(), who.notes.end());
      if (!who.error.empty()) {
        fail(number, text, "could not tell who: " + who.error + stopped_at(t, at));
        return false;
      }
      agents = who.agents;
      return true;
    };
    if (auto who = agents_at(t, 0); who.used > 0) {
      if (!take(who, 0)) return;
      verb_phrase = slice(t, who.used);
    } else if (causative(t[0]) && agents_at(t, 1).used > 0) {
      who = agents_at(t, 1);
      if (!take(who, 1)) return;
      std::size_t from = 1 + who.used;
      if (from < t.size() && t[from].lower == "to") ++from;
      verb_phrase = slice(t, from);
    } else if (t[0].text.find('_') != std::string::npos || std::ranges::any_of(t[0].text, [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) ||
               (!detail::verb_like(t, 0, verbs_) && detail::inflected(t.size() > 1 ? t[1] : t[0], verbs_) && t.size() > 1)) {
      fail(number, text, "could not tell who: '" + t[0].text + "' is neither an agent of the cell (" +
                             detail::agent_names(cell_, all_agents()) + ") nor a role (the human, the robot, the mobile platform)" +
                             stopped_at(t, 0));
      return;
    } else {
      // An order ("Stop the arm", "Pull r1 back", "Shut down r2", "Take arm_D2 out of service"): the agent
      // named after the verb is the one meant. A verb in the third person has the subject of the clause before.
      const std::string verb = detail::lemma(t[0].lower, verbs_);
      const std::size_t at = t.size() > 2 && detail::is_particle(t[1]) ? 2 : 1;
      detail::AgentReading object;
      static const std::set<std::string> on_agents{"stop", "halt", "pause", "freeze", "pull", "move", "retract", "park",
                                                   "home", "rehome", "reset", "restart", "resume", "jog", "back", "mark",
                                                   "take", "put", "shut", "switch", "turn", "power", "lock", "tag", "disable",
                                                   "deactivate", "isolate", "enable", "reactivate", "set", "declare", "flag"};
      if (!detail::inflected(t[0], verbs_) && on_agents.contains(verb) && at < t.size() && !detail::is_pronoun(t[at]))
        object = agents_at(t, at);
      if (object.used > 0 && object.error.empty()) {
        mood = Mood::order_to_agent;
        take(object, at);
        verb_phrase = slice(t, 0, at);
        const Tokens rest = slice(t, at + object.used);
        verb_phrase.insert(verb_phrase.end(), rest.begin(), rest.end());
      } else {
        if (!detail::inflected(t[0], verbs_)) mood = Mood::order;
        if (!clause.opens_sentence && !before.empty()) agents = before;
        else if (scene_.involved) agents = {*scene_.involved};
        if (agents.empty()) {
          fail(number, text, "could not tell who: no agent named and the contingency concerns none; say who, e.g. 'r1 moves away'");
          return;
        }
        verb_phrase = t;
      }
    }
    // "arm_E1 waits until tech_E has checked the seals": a step bound to another agent's step is not guessed at.
    for (std::size_t k = 0; k + 1 < verb_phrase.size(); ++k)
      if (is(verb_phrase[k], {"until", "till"}) && agents_at(verb_phrase, k + 1).used > 0 && agents_at(verb_phrase, k + 1).error.empty()) {
        fail(number, text, "a step that lasts until another agent's step is not read" + stopped_at(verb_phrase, k) +
                               "; write both with 'while', e.g. 'tech_E checks the seals (20 s) while arm_E1 waits'");
        return;
      }
    last_agents_ = agents;
    Step step{number, text, clause.relation, {}, {}};
    std::size_t i = 0;
    while (i < verb_phrase.size() &&
           (detail::is_adverb(verb_phrase[i]) || is(verb_phrase[i], {"will", "should", "must", "can", "shall", "may", "could", "would"}) ||
            (is(verb_phrase[i], {"needs", "need", "has", "have", "is", "are"}) && i + 1 < verb_phrase.size() && verb_phrase[i + 1].lower == "to") ||
            (is(verb_phrase[i], {"has", "have", "had"}) && i + 1 < verb_phrase.size() && verb_phrase[i + 1].lower.ends_with("ed")) ||
            (verb_phrase[i].lower == "to" && i > 0)))
      ++i;
    if (i >= verb_phrase.size()) {
      fail(number, text, "no action after the agent; say what it does, e.g. 'checks for damage'");
      return;
    }
    if (mood != Mood::order && read_agent_state(verb_phrase, i, mood == Mood::order_to_agent, agents, seconds, step)) return finish(std::move(step));
    if (read_takeover(verb_phrase, i, agents, before, seconds, step)) return finish(std::move(step));
    read_task(verb_phrase, i, agents, seconds, step);
  }

  void finish(Step step) {
    if (!step.other.empty()) steps_.push_back(std::move(step));
  }

  // "r2 is down", "r2 is unavailable for 5 min", "tech_E is on a break", "arm_D2 breaks down", "r2 has stopped
  // responding", "tech_E leaves", "Take arm_D2 out of service", "Mark r2 as unavailable", "r2 is available again",
  // "tech_K is back in 10 minutes" (away until then).
  bool read_agent_state(const Tokens& v, std::size_t i, bool order, const std::vector<model::AgentId>& agents,
                        const std::vector<double>& seconds, Step& step) {
    auto word = [&](std::size_t k) { return k < v.size() ? v[k].lower : std::string(); };
    auto lemma = [&](std::size_t k) { return k < v.size() ? detail::lemma(v[k].lower, verbs_) : std::string(); };
    static const std::set<std::string> away{"unavailable", "down", "offline", "broken", "away", "faulty", "blocked", "sick",
                                            "ill", "absent", "injured", "gone", "missing", "disabled", "defective", "busy",
                                            "out", "unresponsive", "dead", "hurt", "unwell", "off"};
    static const std::set<std::string> back{"available", "back", "online", "repaired", "fixed", "operational", "ready"};
    // What keeps an agent busy with itself: "the agv is charging", "arm_J1 is rebooting".
    static const std::set<std::string> occupied{"charging", "recharging", "rebooting", "booting", "recalibrating", "calibrating",
                                                "cooling", "updating", "refuelling", "refueling", "restarting", "homing"};
    static const std::set<std::string> faults{"fault", "failure", "problem", "breakdown", "malfunction", "error", "defect",
                                              "issue", "accident", "injury", "emergency", "crash"};
    std::optional<std::string> state;
    std::size_t k = i;
    // The state a word or phrase at k names, and where it ends.
    auto state_words = [&](std::size_t at) -> std::optional<std::pair<std::string, std::size_t>> {
      if (word(at) == "not" && word(at + 1) == "available") return std::pair{std::string("unavailable"), at + 2};
      if (word(at) == "out" && word(at + 1) == "of") return std::pair{std::string("unavailable"), std::min(v.size(), at + 3)};
      if (word(at) == "on" && (is(v.size() > at + 1 ? v[at + 1] : Token{}, {"break", "leave", "lunch", "holiday", "vacation"}) ||
                               (word(at + 1) == "a" && is(v.size() > at + 2 ? v[at + 2] : Token{}, {"break", "leave"}))))
        return std::pair{std::string("unavailable"), at + (word(at + 1) == "a" ? 3 : 2)};
      if (word(at) == "at" && word(at + 1) == "lunch") return std::pair{std::string("unavailable"), at + 2};
      if (is(v.size() > at ? v[at] : Token{}, {"taken", "called", "shut", "switched", "locked", "powered", "sent"}))
        return std::pair{std::string("unavailable"), std::min(v.size(), at + 2)};
      if (away.contains(word(at)) || occupied.contains(word(at))) return std::pair{std::string("unavailable"), at + 1};
      if (back.contains(word(at)) || (word(at) == "in" && word(at + 1) == "service"))
        return std::pair{std::string("available"), at + (word(at) == "in" ? 2 : 1)};
      return std::nullopt;
    };
    const std::string verb = lemma(k);
    if (order) {
      if (is(v[k], {"take", "put"}) && (word(k + 1) == "out" || word(k + 1) == "offline"))
        state = "unavailable", k += word(k + 2) == "of" ? 4 : 2;
      else if (is(v[k], {"bring", "put"}) && word(k + 1) == "back") state = "available", k += 2;
      else if (is(v[k], {"mark", "set", "declare", "flag", "consider", "report", "treat", "list"})) {
        ++k;
        if (word(k) == "as") ++k;
        if (auto s = state_words(k)) state = s->first, k = s->second;
      } else if (is(v[k], {"shut", "switch", "turn", "power", "lock", "tag"}) && is(v.size() > k + 1 ? v[k + 1] : Token{}, {"down", "off", "out"}))
        state = "unavailable", k += 2;
      else if (is(v[k], {"disable", "deactivate", "isolate"})) state = "unavailable", ++k;
      else if (is(v[k], {"enable", "reactivate"})) state = "available", ++k;
    }
    if (!state) {
      std::size_t j = k;
      if (verb == "have" && detail::lemma(word(j + 1), verbs_) != word(j + 1) && !is(v.size() > j + 1 ? v[j + 1] : Token{}, {"a", "an", "some"}))
        ++j;  // "has stopped responding", "has broken down": read the participle
      const std::string base = lemma(j);
      if (is(Token{base, base}, {"be", "become", "go", "get", "stay", "remain", "seem", "fall"})) {
        std::size_t at = j + 1;
        bool being = false;
        while (at < v.size() && is(v[at], {"now", "temporarily", "currently", "still", "completely", "also", "been", "being", "totally", "again"}))
          being = being || v[at].lower == "being", ++at;
        if (being && at < v.size() && v[at].lower.ends_with("ed"))  // "is being serviced": away while that lasts
          state = "unavailable", k = at + 1;
        else if (word(at) == "under" && at + 1 < v.size())  // "under repair", "under maintenance"
          state = "unavailable", k = at + 2;
        else if (auto s = state_words(at))
          state = s->first, k = s->second;
        else if (base == "go" && is(v.size() > j + 1 ? v[j + 1] : Token{}, {"home", "offline", "down", "away", "out"})) state = "unavailable", k = j + 2;
      } else if ((base == "break" || base == "shut" || base == "power") && is(v.size() > j + 1 ? v[j + 1] : Token{}, {"down", "off"})) {
        state = "unavailable", k = j + 2;
      } else if (is(Token{base, base}, {"fail", "crash", "fault", "malfunction", "die", "collapse", "faint"})) {
        state = "unavailable", k = j + 1;
      } else if (base == "have" && is(v.size() > j + 1 ? v[j + 1] : Token{}, {"a", "an", "some"}) && faults.contains(word(j + 2))) {
        state = "unavailable", k = j + 3;
      } else if (is(Token{base, base}, {"stop", "cease", "quit"}) &&
                 is(Token{lemma(j + 1), lemma(j + 1)}, {"work", "respond", "function", "run", "operate"})) {
        state = "unavailable", k = j + 2;
      } else if (base == "leave" && (j + 1 == v.size() || is(v[j + 1], {"the", "work", "early"}))) {
        state = "unavailable", k = v.size();
      } else if (is(Token{base, base}, {"step", "drop", "walk"}) && is(v.size() > j + 1 ? v[j + 1] : Token{}, {"out", "away"})) {
        state = "unavailable", k = j + 2;
      } else if ((base == "return" || base == "recover") && (j + 1 == v.size() || is(v[j + 1], {"to", "back"}))) {
        state = "available", k = v.size();
      } else if (base == "come" && word(j + 1) == "back") {
        state = "available", k = j + 2;
      }
    }
    if (!state) return false;
    if (seconds.size() > 1) {
      fail(step.number, step.text, "two durations for one time away; give one");
      return true;
    }
    // "back in 10 minutes": away until then.
    if (*state == "available" && !seconds.empty()) state = "unavailable";
    Tokens rest = slice(v, k);
    while (!rest.empty() && (detail::is_adverb(rest.front()) || rest.front().text == ",")) rest.erase(rest.begin());
    const bool open_ended = reads(rest, 0, {"until", "further", "notice"}) || reads(rest, 0, {"for", "the", "rest"}) ||
                            reads(rest, 0, {"indefinitely"}) || reads(rest, 0, {"for", "now"}) || reads(rest, 0, {"for", "good"}) ||
                            reads(rest, 0, {"for", "the", "time", "being"}) || reads(rest, 0, {"until", "it"}) ||
                            reads(rest, 0, {"until", "repaired"}) || reads(rest, 0, {"until", "fixed"});
    if (!rest.empty() && !open_ended)
      notes_.push_back("step " + std::to_string(step.number) + ": '" + join(rest) + "' after the agent's state is not read");
    for (auto agent : agents) {
      procedure::SetAgentState s{name_of(agent), *state, std::nullopt};
      if (!seconds.empty() && *state == "unavailable") {
        const double now = req_.state ? req_.state->now : 0;
        s.until = now + seconds.front();
        notes_.push_back("step " + std::to_string(step.number) + ": " + s.agent + " away until " +
                         model::format_number(*s.until) + " (now + " + model::format_number(seconds.front()) + " s)");
      } else if (*state == "unavailable") {
        notes_.push_back("step " + std::to_string(step.number) + ": " + s.agent + " away with no return time");
      }
      step.other.push_back(s);
    }
    return true;
  }

  // The tasks still to do of `owner` that `taker` cannot do yet.
  std::vector<model::NodeId> open_tasks_of(model::AgentId owner, model::AgentId taker) const {
    std::vector<model::NodeId> out;
    for (auto task : cell_.atomic_tasks()) {
      const auto status = req_.state ? req_.state->status(task) : model::TaskStatus::pending;
      if (status == model::TaskStatus::done || status == model::TaskStatus::running) continue;
      if (cell_.capability(task, owner) && !cell_.capability(task, taker)) out.push_back(task);
    }
    return out;
  }

  // A task named in words ("routing the harness"), or a located question when several fit equally.
  std::optional<model::NodeId> named_task(const Tokens& words, Step& step, double at_least) {
    const auto ranked = detail::rank_tasks(cell_, words);
    if (ranked.empty() || ranked.front().score < at_least) return std::nullopt;
    if (const std::size_t tied = detail::tied_best(ranked); tied > 1) {
      std::vector<std::string> names;
      for (std::size_t n = 0; n < tied; ++n) names.push_back(cell_.node(ranked[n].task).name);
      fail(step.number, step.text, "which task is '" + join(words) + "'? it fits " + join_list(names, ", ") +
                                       " equally; name one, e.g. '" + names.front() + "'");
      asked_ = true;
      return std::nullopt;
    }
    notes_.push_back("step " + std::to_string(step.number) + ": '" + join(words) + "' read as the task " +
                     cell_.node(ranked.front().task).name);
    return ranked.front().task;
  }

  // "H takes over screw_screw1 (12 s)", "H does the failed task instead", "the human takes over the tasks of
  // r2" / "r2's tasks" / "its work", "arm_D1 covers for arm_D2", "tech_X stands in for tech_E", "tech_X takes
  // over routing the harness".
  bool read_takeover(const Tokens& v, std::size_t i, const std::vector<model::AgentId>& agents,
                     const std::vector<model::AgentId>& before, const std::vector<double>& seconds, Step& step) {
    auto word = [&](std::size_t k) { return k < v.size() ? v[k].lower : std::string(); };
    const std::string verb = detail::lemma(word(i), verbs_);
    std::size_t from = 0;
    bool agent_only = false;  // "covers for", "replaces": only an agent as the object makes it a takeover
    bool loose = false;       // "does", "handles": an object that is no task is an ordinary step
    if (verb == "take" && (word(i + 1) == "over" || word(i + 1) == "on")) from = i + 2;
    else if (verb == "take" && word(i + 1) == "care" && word(i + 2) == "of") from = i + 3;
    else if (is(Token{verb, verb}, {"cover", "substitute", "sub", "deputize"}) && word(i + 1) == "for") from = i + 2, agent_only = true;
    else if (is(Token{verb, verb}, {"stand", "fill", "step"}) && word(i + 1) == "in" && word(i + 2) == "for") from = i + 3, agent_only = true;
    else if (is(Token{verb, verb}, {"replace", "relieve"}) && i + 1 < v.size() && cell_.find_agent(v[i + 1].text.substr(0, v[i + 1].text.find('\'')))) from = i + 1, agent_only = true;
    else if (is(Token{verb, verb}, {"do", "perform", "handle", "cover"})) from = i + 1, loose = true;
    else return false;
    Tokens object = slice(v, from);
    if (auto until = std::ranges::find_if(object, [](const Token& x) { return is(x, {"until", "while", "till"}); }); until != object.end())
      object.erase(until, object.end());
    while (!object.empty() && (detail::is_adverb(object.back()) || is(object.back(), {"too", "also", "as", "well"}))) object.pop_back();
    bool possessive = false;
    for (auto& x : object)
      if (x.lower.ends_with("'s")) x.text.resize(x.text.size() - 2), x.lower.resize(x.lower.size() - 2), possessive = true;
    auto tasks_word = [](const Token& x) { return is(x, {"tasks", "task", "work", "job", "jobs", "duties", "duty", "place", "role"}); };
    std::vector<model::NodeId> tasks;
    std::optional<model::AgentId> owner;  // whose work it was, for the estimate
    if (object.empty()) {
      if (loose || agent_only) return false;
      fail(step.number, step.text, "takes over what? name a task, \"the failed task\" or \"the tasks of AGENT\"");
      return true;
    }
    if (reads(object, 0, {"the", "failed", "task"}) || reads(object, 0, {"the", "failed", "one"}) || reads(object, 0, {"the", "task", "that", "failed"})) {
      if (!scene_.failed) {
        fail(step.number, step.text, "the contingency names no failed task");
        return true;
      }
      tasks = cell_.atomic_tasks(*scene_.failed);
      owner = scene_.involved;
    } else if (is(object[0], {"its", "his", "her", "their"}) && object.size() == 2 && tasks_word(object[1])) {
      if (before.empty() && !scene_.involved) {
        fail(step.number, step.text, "'" + join(object) + "' refers to no agent named before");
        return true;
      }
      owner = before.empty() ? *scene_.involved : before.front();
    } else {
      std::size_t at = 0;
      if (reads(object, 0, {"the"}) && object.size() > 2 && tasks_word(object[1]) && object[2].lower == "of") at = 3;
      else if (object.size() > 1 && tasks_word(object[0]) && object[1].lower == "of") at = 2;
      const auto who = detail::read_agents(scene_, object, at, before);
      const std::size_t end = at + who.used;
      const bool whole = who.used > 0 && who.error.empty() &&
                         (end == object.size() || (end + 1 == object.size() && tasks_word(object[end]) && (possessive || at == 0)));
      if (whole && who.agents.size() == 1 && (at > 0 || possessive || end == object.size())) {
        owner = who.agents.front();
        if (std::ranges::find(agents, *owner) != agents.end()) {
          if (agent_only || loose) return false;
          fail(step.number, step.text, name_of(*owner) + " cannot take over its own tasks");
          return true;
        }
      } else if (agent_only) {
        return false;
      } else if (object.size() == 1 && detail::task_by_id(cell_, object[0])) {
        tasks.push_back(*detail::task_by_id(cell_, object[0]));
      } else if (auto task = named_task(object, step, 0.3)) {
        tasks.push_back(*task);
      } else if (asked_) {
        return true;
      } else if (loose) {
        return false;
      } else {
        fail(step.number, step.text, "'" + join(object) + "' names no task of the cell; name a task id, \"the failed task\" or \"the tasks of AGENT\"");
        return true;
      }
    }
    for (auto taker : agents) {
      std::vector<model::NodeId> handed = tasks;
      if (owner && tasks.empty()) {
        handed = open_tasks_of(*owner, taker);
        if (handed.empty()) {
          fail(step.number, step.text, name_of(*owner) + " has no task left that " + name_of(taker) + " cannot do already");
          return true;
        }
      }
      if (seconds.size() > 1) {
        fail(step.number, step.text, "two durations for one takeover; give one");
        return true;
      }
      for (auto task : handed)
        if (!add_model(task, taker, owner, seconds.empty() ? std::nullopt : std::optional(seconds.front()), step)) return true;
    }
    return true;
  }

  // One agent model: `taker` does `task`, in the time given or (estimated) the time of whose work it was.
  bool add_model(model::NodeId task, model::AgentId taker, std::optional<model::AgentId> owner, std::optional<double> d, Step& step) {
    const auto& node = cell_.node(task);
    if (node.kind != model::NodeKind::atomic) {
      fail(step.number, step.text, "'" + node.name + "' is not an atomic task; an agent takes over atomic tasks");
      return false;
    }
    if (cell_.capability(task, taker)) {
      fail(step.number, step.text, name_of(taker) + " can already do " + node.name + "; nothing to take over");
      return false;
    }
    const auto status = req_.state ? req_.state->status(task) : model::TaskStatus::pending;
    if (status == model::TaskStatus::done) {
      fail(step.number, step.text, node.name + " is done already; nothing to take over");
      return false;
    }
    if (!d) {
      if (owner) d = detail::duration_of(cell_, task, *owner);
      if (!d) d = node.fastest_duration();
      if (!d) {
        fail(step.number, step.text, "no duration for " + node.name + " and none in the task model; add one, e.g. '(10 s)'");
        return false;
      }
      estimated_++;
      notes_.push_back("step " + std::to_string(step.number) + ": " + node.name + " takes " + name_of(taker) + " " +
                       model::format_number(*d) + " s, estimated as the task model's time for it");
    }
    step.other.push_back(procedure::AddAgentModel{node.name, name_of(taker), d});
    return true;
  }

  std::string unique_id(const std::string& wanted) {
    std::string id = wanted;
    for (int n = 2; !taken_.insert(id).second; ++n) id = wanted + "_" + std::to_string(n);
    return id;
  }

  void read_task(const Tokens& v, std::size_t i, const std::vector<model::AgentId>& agents, const std::vector<double>& seconds,
                 Step& step) {
    if (!std::isalpha(static_cast<unsigned char>(v[i].lower[0]))) {
      fail(step.number, step.text, "no action after the agent" + stopped_at(v, i) + "; say what it does, e.g. 'checks for damage'");
      return;
    }
    const std::size_t verb_at = i;
    // The verbs: "picks and places", "unclips, straightens and routes".
    std::vector<std::string> verbs{detail::lemma(v[i++].lower, verbs_)};
    while (i + 1 < v.size() && (v[i].lower == "and" || v[i].text == ",") && detail::verb_like(v, i + 1, verbs_) &&
           !detail::is_particle(v[i + 1]))
      verbs.push_back(detail::lemma(v[i + 1].lower, verbs_)), i += 2;
    // "X screws in screw1 instead": a task of the cell another agent does.
    if (std::ranges::any_of(v, [](const Token& x) { return x.lower == "instead"; }) && verbs.size() == 1) {
      Tokens words = slice(v, verb_at);
      std::erase_if(words, [](const Token& x) { return x.lower == "instead"; });
      const auto ranked = detail::rank_tasks(cell_, words);
      if (!ranked.empty() && ranked.front().score >= 0.5 && detail::tied_best(ranked) == 1 &&
          std::ranges::none_of(agents, [&](model::AgentId a) { return cell_.capability(ranked.front().task, a) != nullptr; })) {
        notes_.push_back("step " + std::to_string(step.number) + ": '" + join(words) + "' read as taking over " +
                         cell_.node(ranked.front().task).name);
        if (seconds.size() > 1) {
          fail(step.number, step.text, "two durations for one takeover; give one");
          return;
        }
        for (auto a : agents)
          if (!add_model(ranked.front().task, a, scene_.involved, seconds.empty() ? std::nullopt : std::optional(seconds.front()), step)) return;
        finish(std::move(step));
        return;
      }
    }
    std::string particle;
    if (i < v.size() && detail::is_particle(v[i]) && !(i + 1 < v.size() && v[i].lower == "in" && detail::is_determiner(v[i + 1])))
      particle = v[i++].lower;
    auto noun_phrase = [&] {
      std::vector<std::string> np;
      while (i < v.size() && v[i].text != "," && !detail::is_preposition(v[i]) && v[i].lower != "and" && np.size() < 3) {
        if (is(v[i], {"is", "are", "was", "were"})) break;
        const Token& w = v[i++];
        if (detail::is_determiner(w) || detail::is_pronoun(w) || (detail::is_adverb(w) && !detail::names_side(v, i - 1)) || w.lower == "again") continue;
        if (w.number) {  // a measure: "the 3 mm pin"
          if (i < v.size() && !detail::is_preposition(v[i]) && v[i].text != ",") ++i;
          continue;
        }
        if (detail::is_particle(w) && particle.empty() && (i == v.size() || detail::is_preposition(v[i]) || v[i].text == ",")) {
          particle = w.lower;  // "take the wheel off", "lifts it off"
          continue;
        }
        if (auto s = detail::slug(w.lower); !s.empty()) np.push_back(s);
      }
      return np;
    };
    auto np = noun_phrase();
    if (np.empty() && particle.empty() && i < v.size() && detail::is_preposition(v[i])) {
      ++i;
      np = noun_phrase();
    }
    if (seconds.size() > 1 && seconds.size() != verbs.size()) {
      fail(step.number, step.text, std::to_string(seconds.size()) + " durations for " + std::to_string(verbs.size()) +
                                       (verbs.size() == 1 ? " action" : " actions") + "; give one per step");
      return;
    }
    if (seconds.size() == 1 && verbs.size() > 1) {
      fail(step.number, step.text, std::to_string(verbs.size()) + " actions (" + join_list(verbs, ", ") +
                                       ") and one duration; give one each, e.g. '8 s and 8 s'");
      return;
    }
    for (std::size_t n = 0; n < verbs.size(); ++n) {
      std::vector<std::string> parts = canonical(verbs[n], n + 1 == verbs.size() ? particle : std::string(), !np.empty());
      parts.insert(parts.end(), np.begin(), np.end());
      const std::string wanted = "recovery-" + join_list(parts, "_");
      for (std::size_t a = 0; a < agents.size(); ++a) {
        const std::string id = unique_id(wanted);
        std::optional<double> d = seconds.empty() ? std::nullopt : std::optional(seconds[std::min(n, seconds.size() - 1)]);
        if (!d && !(d = estimate(id, agents[a], step))) return;
        Step one{step.number, step.text, a > 0 ? After::together : (n == 0 ? step.relation : After::previous), {}, {}};
        one.task = procedure::AddNode{{}, id, "atomic", name_of(agents[a]), d, std::nullopt};
        steps_.push_back(std::move(one));
      }
    }
  }

  // The id words of a verb and its particle, with the motions that have a meaning of their own named alike:
  // waiting ("pauses", "holds still", "stands by") is wait, retreating ("backs off", "withdraws") is move_away
  // ("backs the bolt out" has an object: it is no retreat).
  static std::vector<std::string> canonical(const std::string& verb, const std::string& particle, bool object) {
    if (is(Token{verb, verb}, {"pause", "idle", "standby", "freeze"}) || (verb == "hold" && particle.empty() && !object) ||
        (verb == "stand" && particle == "by") || (verb == "stay" && particle.empty()))
      return {"wait"};
    if (is(Token{verb, verb}, {"retreat", "withdraw"}) || (verb == "back" && !object && (particle.empty() || is(Token{particle, particle}, {"off", "away", "up", "out"}))) ||
        (verb == "step" && is(Token{particle, particle}, {"back", "away", "aside"})))
      return {"move", "away"};
    std::vector<std::string> out{detail::slug(verb)};
    if (!particle.empty()) out.push_back(particle);
    return out;
  }

  std::vector<model::AgentId> all_agents() const {
    std::vector<model::AgentId> out;
    for (std::size_t i = 0; i < cell_.agents.size(); ++i) out.push_back(model::AgentId{i});
    return out;
  }

  // A duration for a step that gave none: the failed task's for a re-attempt (or the failed task's verb, again
  // or with re-), a like task's in the task model, a like task's in the examples, else the middle of the agent's
  // own task times. Every estimate is noted.
  std::optional<double> estimate(const std::string& id, model::AgentId agent, const Step& step) {
    static const std::set<std::string> redo{"reattempt", "retry", "redo", "repeat", "reinsert", "restart", "resume",
                                            "finish", "complete", "continue", "try", "reattach", "rescrew", "retighten"};
    const std::string verb = detail::words(id).front();
    const std::string& who = name_of(agent);
    auto noted = [&](double seconds, const std::string& from) {
      ++estimated_;
      notes_.push_back("step " + std::to_string(step.number) + ": no duration given; " + model::format_number(seconds) +
                       " s estimated from " + from);
      return seconds;
    };
    const bool again = redo.contains(verb) || (!failed_verb_.empty() && (verb == failed_verb_ || verb == "re" + failed_verb_));
    if (scene_.failed && again)
      if (auto seconds = detail::duration_of(cell_, *scene_.failed, agent))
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
    // No like task: the middle of the agent's own task times, else (an agent with no task of its own, such as a
    // repair technician) of the task times of agents of its kind.
    for (const bool kind : {false, true}) {
      std::vector<double> times;
      for (auto task : cell_.atomic_tasks())
        for (const auto& c : cell_.node(task).capabilities)
          if (kind ? cell_.agent(c.agent).kind == cell_.agent(agent).kind : c.agent == agent)
            if (auto d = detail::duration_of(cell_, task, c.agent)) times.push_back(*d);
      if (times.empty()) continue;
      std::ranges::sort(times);
      const std::string whose = kind ? "the " + std::string(model::to_string(cell_.agent(agent).kind)) + "s' " : who + "'s ";
      return noted(times[times.size() / 2], "the median of " + whose + std::to_string(times.size()) + " task times (no like task" +
                                                (kind ? ", and " + who + " has no task of its own" : "") + "; check it)");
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
      for (const auto& o : s.other) {
        // One state per agent: "has crashed and is out for half an hour" is one time away, the return time kept.
        const auto* set = std::get_if<procedure::SetAgentState>(&o);
        auto earlier = set ? std::ranges::find_if(ops, [&](const procedure::OperationKind& e) {
          const auto* x = std::get_if<procedure::SetAgentState>(&e);
          return x && x->agent == set->agent;
        }) : ops.end();
        if (earlier == ops.end()) {
          ops.push_back(o);
          continue;
        }
        auto& kept = std::get<procedure::SetAgentState>(*earlier);
        if (kept.state == set->state) {
          if (set->until) kept.until = set->until;
        } else {
          notes_.push_back("step " + std::to_string(s.number) + ": " + set->agent + " " + set->state + " replaces its earlier state " + kept.state);
          kept = *set;
        }
      }
    for (auto& o : ops) p.operations.push_back({std::move(o), {}});
    return p;
  }

  const Request& req_;
  const model::Cell& cell_;
  const std::set<std::string> verbs_;
  const detail::AgentScene scene_;
  std::string failed_verb_;
  std::vector<model::AgentId> last_agents_;
  std::set<std::string> taken_;
  std::vector<Step> steps_;
  std::vector<std::string> notes_;
  std::vector<std::string> not_read_;
  int estimated_ = 0;
  bool asked_ = false;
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
