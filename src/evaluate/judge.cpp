#include <mend/evaluate/judge.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/apply.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace mend::evaluate {
namespace {

using model::StepKind;
using Words = std::vector<std::string>;

// What verbs mean (docs/eval.md lists them): one word, or two joined by '_' ("back_off").
const std::map<std::string, StepKind, std::less<>>& lexicon() {
  static const std::map<std::string, StepKind, std::less<>> verbs = [] {
    std::map<std::string, StepKind, std::less<>> m;
    auto add = [&](StepKind k, std::initializer_list<std::string_view> words) {
      for (auto w : words) m.emplace(std::string(w), k);
    };
    add(StepKind::retreat, {"move", "retreat", "retract", "withdraw", "back", "back_off", "back_out", "reverse",
                            "pull", "pull_back", "move_away", "move_back", "move_clear", "move_out", "set_back",
                            "clear_out"});
    add(StepKind::home, {"home", "rehome", "homing", "go_home", "move_home", "return_home", "return"});
    add(StepKind::reattempt, {"reattempt", "retry", "redo", "restart", "repeat", "resume", "continue", "again"});
    add(StepKind::wait, {"wait", "pause", "hold", "idle", "await"});
    add(StepKind::inspect, {"inspect", "check", "scan", "test", "verify", "examine", "measure", "look", "read",
                            "locate", "find", "diagnose", "confirm", "probe", "survey"});
    add(StepKind::remove, {"remove", "unscrew", "unbolt", "disconnect", "detach", "dismount", "unmount", "unfasten",
                           "unclip", "unplug", "unroute", "extract", "loosen", "dismantle", "disassemble",
                           "uninstall", "lift", "take_off", "take_out", "pull_off", "pull_out", "lift_off",
                           "lift_out", "strip", "undo"});
    add(StepKind::replace, {"replace", "exchange", "swap", "fit", "install", "mount", "place", "insert", "put",
                            "apply", "renew", "substitute", "change", "put_on"});
    add(StepKind::repair, {"repair", "weld", "tap", "chase", "free", "straighten", "fix", "mend", "patch", "seal",
                           "thread", "release", "unjam", "untangle", "unsnag", "bend"});
    add(StepKind::finish, {"grind", "finish", "deburr", "polish", "smooth", "sand"});
    add(StepKind::fasten, {"fasten", "tighten", "torque", "screw", "bolt", "secure", "clip", "latch", "rivet",
                           "clamp", "nut", "snug"});
    add(StepKind::connect, {"connect", "plug", "attach", "couple", "hook", "seat", "push", "join", "push_on"});
    add(StepKind::fill, {"fill", "top", "top_up", "pour", "bleed"});
    add(StepKind::adjust, {"adjust", "set", "align", "reset", "open", "calibrate", "correct", "center", "centre",
                           "position", "level", "square", "tune", "shim", "orient", "guide", "lay"});
    add(StepKind::clean, {"clean", "wipe", "mop", "absorb", "sweep", "degrease", "dry", "vacuum"});
    add(StepKind::fetch, {"fetch", "get", "bring", "collect", "deliver", "carry", "supply", "obtain", "retrieve",
                          "pick_up", "order"});
    add(StepKind::move_aside, {"move_aside", "push_aside", "clear", "shift", "roll_away", "relocate"});
    add(StepKind::enter_data, {"enter", "key", "key_in", "type", "input", "record", "keyin"});
    add(StepKind::discard, {"discard", "scrap", "reject", "bin", "dispose", "quarantine", "set_aside"});
    return m;
  }();
  return verbs;
}

// Words that name no object: how, when, with what.
bool filler(std::string_view w) {
  static const std::set<std::string_view> words{
      "again", "new", "spare", "slowly", "slow", "carefully", "once", "more", "same", "by", "hand", "manually",
      "with", "the", "a", "an", "of", "on", "in", "to", "from", "for", "and", "it", "at", "its", "off", "up",
      "down", "into", "onto", "over", "then", "first", "second", "old", "replacement", "fresh", "calibrated",
      "correct", "other", "good", "whole", "all", "main", "single", "this", "that", "before", "after", "away",
      "back", "out", "clear", "aside", "home", "position", "nothing"};
  return words.contains(w);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A plural's singular, so that "rods" names the tie rod ("axis", "glass", "chassis" stay).
std::string singular(std::string w) {
  if (w.size() > 3 && w.back() == 's' && !w.ends_with("ss") && !w.ends_with("is") && !w.ends_with("us")) w.pop_back();
  return w;
}

// The words of an id or a text: lower case, singular, without `recovery-`, a station prefix ("C_") or the
// names of agents (an agent is not what a task acts on).
Words words_of(std::string_view text, const model::Cell* cell = nullptr) {
  if (text.starts_with("recovery-")) text.remove_prefix(9);
  if (text.size() > 2 && text[1] == '_' && std::isupper(static_cast<unsigned char>(text[0]))) text.remove_prefix(2);
  std::string s = lower(text);
  if (cell)
    for (const auto& a : cell->agents) {
      const std::string name = lower(a.name);
      for (auto at = s.find(name); at != std::string::npos; at = s.find(name)) s.replace(at, name.size(), " ");
    }
  Words out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(singular(word));
    word.clear();
  };
  for (char c : s)
    if (std::isalnum(static_cast<unsigned char>(c))) word += c;
    else flush();
  flush();
  return out;
}

// A task id read as verb and object: the verb (one or two words, "re" joined to the next), its action by
// the lexicon, and the remaining words that can name an object.
struct Reading {
  std::string verb;  // without a leading "re" of a repeated action ("reconnect": connect)
  std::optional<StepKind> action;
  bool repeated = false;  // "re-" + verb, or "again" / "same" among its words
  Words object;           // without filler
  Words all;              // every word, for sides
};

Reading read_id(std::string_view id, const model::Cell* cell) {
  Reading r;
  Words w = words_of(id, cell);
  r.all = w;
  if (w.size() > 1 && w[0] == "re") {
    w[1] = "re" + w[1];
    w.erase(w.begin());
  }
  std::size_t used = 0;
  if (!w.empty()) {
    const auto& verbs = lexicon();
    std::string first = w[0];
    if (w.size() > 1 && verbs.contains(first + "_" + w[1])) {
      r.verb = first + "_" + w[1];
      used = 2;
    } else {
      // "reconnect" is connect again; "reattempt", "rehome", "reset" are verbs of their own.
      if (!verbs.contains(first) && first.starts_with("re") && first.size() > 4 && verbs.contains(first.substr(2))) {
        first = first.substr(2);
        r.repeated = true;
      }
      r.verb = first;
      used = 1;
    }
    if (auto it = verbs.find(r.verb); it != verbs.end()) r.action = it->second;
  }
  // A particle anywhere turns a motion verb into its phrase ("move_cart_aside": move aside).
  for (std::size_t i = used; i < w.size(); ++i) {
    if (w[i] == "aside" && r.action == StepKind::retreat) r.action = StepKind::move_aside;
    if (w[i] == "home" && (r.action == StepKind::retreat || r.verb == "go")) r.action = StepKind::home;
    if (w[i] == "again" || w[i] == "same") r.repeated = true;
    if (!filler(w[i])) r.object.push_back(w[i]);
  }
  return r;
}

// The words a part is known by: its id and its description, without sides.
bool is_side(std::string_view w) {
  return w == "left" || w == "right" || w == "front" || w == "rear" || w == "fl" || w == "fr" || w == "rl" ||
         w == "rr";
}

Words part_words(const model::Part& p) {
  Words out = words_of(p.name);
  for (auto& w : words_of(p.description))
    if (!filler(w) && !is_side(w)) out.push_back(w);
  return out;
}

std::size_t overlap(const Words& a, const Words& b) {
  std::size_t n = 0;
  for (const auto& w : std::set<std::string>(a.begin(), a.end()))
    if (std::ranges::find(b, w) != b.end()) ++n;
  return n;
}

// What one added task or operation does, read by meaning.
struct Act {
  std::string id;  // the added task's id, or the task an agent model is for
  std::set<StepKind> actions;
  std::optional<std::string> agent;
  std::optional<double> duration;
  std::set<std::string> tasks, parts;  // what it acts on
  Words sides;
};

// The side words a text names, with fl/fr/rl/rr spelt out.
Words sides_of(const Words& words) {
  Words out;
  for (const auto& w : words) {
    if (w == "left" || w == "right" || w == "front" || w == "rear") out.push_back(w);
    if (w.size() == 2 && (w == "fl" || w == "fr" || w == "rl" || w == "rr")) {
      out.push_back(w[0] == 'f' ? "front" : "rear");
      out.push_back(w[1] == 'l' ? "left" : "right");
    }
  }
  return out;
}

std::string_view opposite(std::string_view side) {
  if (side == "left") return "right";
  if (side == "right") return "left";
  if (side == "front") return "rear";
  return "front";
}

class Reader {
 public:
  Reader(const model::Cell& cell, const model::Contingency& contingency) : cell_(cell), contingency_(contingency) {
    for (const auto& n : cell.nodes)
      if (n.kind == model::NodeKind::atomic) {
        Reading r = read_id(n.name, nullptr);
        tasks_.push_back({&n, r.verb, r.object});
      }
    for (const auto& p : cell.parts) parts_.push_back({&p, part_words(p)});
  }

  Act added_task(const procedure::AddNode& t) const {
    const Reading r = read_id(t.id, &cell_);
    Act a{.id = t.id, .agent = t.agent, .duration = t.duration, .sides = sides_of(r.all)};
    if (r.action) a.actions.insert(*r.action);
    // Fitting the same part again is a re-attempt, not an exchange ("refit_same_wheel").
    if (r.repeated && r.action == StepKind::replace) a.actions = {StepKind::reattempt};
    if (r.repeated) a.actions.insert(StepKind::reattempt);
    // Named in full: every word of a task's object, or of a part's id.
    bool named = false;
    std::size_t best = 0;
    for (const auto& task : tasks_) best = std::max(best, overlap(r.object, task.object));
    if (best > 0)
      for (const auto& task : tasks_)
        if (overlap(r.object, task.object) == best) {
          a.tasks.insert(task.node->name);
          named = named || best == task.object.size();
          // The failed task's own verb on its object is the failed task done again ("fasten_new_bolts").
          if (task.verb == r.verb) a.actions.insert(StepKind::reattempt);
        }
    best = 0;
    for (const auto& part : parts_) best = std::max(best, overlap(r.object, part.words));
    if (best > 0)
      for (const auto& part : parts_)
        if (overlap(r.object, part.words) == best) {
          a.parts.insert(part.part->name);
          named = named || overlap(r.object, words_of(part.part->name)) == words_of(part.part->name).size();
        }
    // It names nothing of the cell in full ("wait_for_drives": a word of the drive chain): it is about the
    // failed task and the contingency's part.
    if (!named) {
      if (!contingency_.failed.empty()) {
        a.tasks.insert(contingency_.failed);
        if (const auto* failed = task_named(contingency_.failed); failed && failed->verb == r.verb)
          a.actions.insert(StepKind::reattempt);
      }
      if (!contingency_.part.empty()) a.parts.insert(contingency_.part);
    }
    // A task on one part acts on that part; one that joins several (the drive chain) is a thing of its own.
    for (const auto& task : a.tasks)
        if (auto id = cell_.find_node(task); id && cell_.node(*id).parts.size() == 1)
          a.parts.insert(cell_.part(cell_.node(*id).parts.front()).name);
    return a;
  }

 private:
  struct Task {
    const model::Node* node;
    std::string verb;
    Words object;
  };
  struct PartWords {
    const model::Part* part;
    Words words;
  };
  const Task* task_named(const std::string& id) const {
    auto it = std::ranges::find_if(tasks_, [&](const Task& t) { return t.node->name == id; });
    return it == tasks_.end() ? nullptr : &*it;
  }

  const model::Cell& cell_;
  const model::Contingency& contingency_;
  std::vector<Task> tasks_;
  std::vector<PartWords> parts_;
};

template <class T>
std::vector<const T*> operations_of(const procedure::Procedure& p) {
  std::vector<const T*> out;
  for (const auto& o : p.operations)
    if (const auto* x = std::get_if<T>(&o.op)) out.push_back(x);
  return out;
}

std::vector<Act> acts_of(const procedure::Procedure& p, const Reader& reader) {
  std::vector<Act> acts;
  for (const auto* n : operations_of<procedure::AddNode>(p))
    if (n->type == "atomic") acts.push_back(reader.added_task(*n));
  for (const auto* m : operations_of<procedure::AddAgentModel>(p))
    acts.push_back({.id = m->task, .actions = {StepKind::reassign}, .agent = m->agent, .duration = m->duration,
                    .tasks = {m->task}});
  return acts;
}

std::string seconds(double s) { return model::format_number(s, s < 10 ? 1 : 0) + " s"; }

std::string range_text(const model::SecondsRange& r) {
  return model::format_number(r.lo) + " to " + model::format_number(r.hi) + " s";
}

std::string agents_text(const std::vector<std::string>& agents) {
  std::string out;
  for (std::size_t i = 0; i < agents.size(); ++i) out += (i == 0 ? "" : i + 1 == agents.size() ? " or " : ", ") + agents[i];
  return out;
}

bool has_step(const std::vector<Act>& acts, const procedure::Procedure& p, StepKind kind, const model::Cell& cell) {
  switch (kind) {
    case StepKind::set_unavailable:
      return std::ranges::any_of(operations_of<procedure::SetAgentState>(p),
                                 [](const auto* s) { return s->state == "unavailable"; });
    case StepKind::human:
      return std::ranges::any_of(acts, [&](const Act& a) {
        const auto agent = a.agent && !a.actions.contains(StepKind::reassign) ? cell.find_agent(*a.agent) : std::nullopt;
        return agent && cell.agent(*agent).kind == model::AgentKind::human;
      });
    case StepKind::retreat:  // going to the home position takes the arm away too
      return std::ranges::any_of(acts, [](const Act& a) {
        return a.actions.contains(StepKind::retreat) || a.actions.contains(StepKind::home);
      });
    default: return std::ranges::any_of(acts, [&](const Act& a) { return a.actions.contains(kind); });
  }
}

// The findings of one required action.
void check_required(const model::RequiredAction& r, const std::vector<Act>& acts, const procedure::Procedure& p,
                    std::vector<std::string>& findings) {
  const std::string what = std::string(model::to_string(r.action)) + " of " + r.object;
  if (r.action == StepKind::set_unavailable) {
    const auto states = operations_of<procedure::SetAgentState>(p);
    auto it = std::ranges::find_if(states, [&](const auto* s) { return s->agent == r.object && s->state == "unavailable"; });
    if (it == states.end()) {
      findings.push_back("it does not set " + r.object + " unavailable");
      return;
    }
    if (r.no_return && (*it)->until)
      findings.push_back("it has " + r.object + " back at " + seconds(*(*it)->until) + ", but no return is expected");
    if (r.until && !(*it)->until)
      findings.push_back("it gives " + r.object + " no return time; expected " + range_text(*r.until));
    else if (r.until && !r.until->contains(*(*it)->until))
      findings.push_back("it has " + r.object + " back at " + seconds(*(*it)->until) + "; expected " +
                         range_text(*r.until));
    return;
  }
  auto does = [&](const Act& a) {
    return a.actions.contains(r.action) && (r.action == StepKind::reassign ? a.id == r.object : a.tasks.contains(r.object) || a.parts.contains(r.object));
  };
  auto by = [&](const Act& a) { return r.agents.empty() || (a.agent && std::ranges::find(r.agents, *a.agent) != r.agents.end()); };
  std::vector<const Act*> found;
  for (const auto& a : acts)
    if (does(a) && by(a)) found.push_back(&a);
  if (found.empty()) {
    auto other = std::ranges::find_if(acts, does);
    std::string f = "it has no " + what + (r.agents.empty() ? "" : " by " + agents_text(r.agents));
    if (other != acts.end()) f += " (" + other->id + " is done by " + other->agent.value_or("nobody") + ")";
    findings.push_back(f);
    return;
  }
  if (!r.duration) return;
  if (std::ranges::none_of(found, [&](const Act* a) { return a->duration && r.duration->contains(*a->duration); })) {
    const Act& a = *found.front();
    findings.push_back(a.id + " takes " + (a.duration ? seconds(*a.duration) : std::string("no time")) +
                       "; a plausible " + what + " takes " + range_text(*r.duration));
  }
}

void check_workers(const std::vector<Act>& acts, const std::optional<std::vector<std::string>>& allowed,
                   const std::vector<std::string>& forbidden, std::vector<std::string>& findings) {
  for (const auto& a : acts) {
    if (!a.agent) continue;
    if (allowed && std::ranges::find(*allowed, *a.agent) == allowed->end())
      findings.push_back("it gives work to " + *a.agent + ", which should take no part");
    if (std::ranges::find(forbidden, *a.agent) != forbidden.end())
      findings.push_back("it gives work to " + *a.agent + ", which must take no part");
  }
}

// An added task on the side opposite the one the contingency names ("right tie rod" for a left one).
void check_sides(const model::SuiteScenario& s, const std::vector<Act>& acts, std::vector<std::string>& findings) {
  Words named = sides_of(words_of(s.name));
  for (auto& w : sides_of(words_of(s.contingency.description))) named.push_back(w);
  if (!s.contingency.part.empty())
    for (auto& w : sides_of(words_of(s.contingency.part))) named.push_back(w);
  for (const auto& a : acts) {
    if (a.actions.contains(StepKind::reassign)) continue;
    for (const auto& side : a.sides)
      if (std::ranges::find(named, std::string(opposite(side))) != named.end() &&
          std::ranges::find(named, side) == named.end()) {
        findings.push_back(a.id + " works on the " + side + " side; the contingency is on the " +
                           std::string(opposite(side)));
        break;
      }
  }
}

}  // namespace

std::optional<StepKind> action_of(std::string_view id) { return read_id(id, nullptr).action; }

std::vector<std::string> judge_procedure(const model::SuiteScenario& s, const model::Cell& cell,
                                         const model::ExecutionState& state, const procedure::Procedure& p,
                                         const procedure::ValidateOptions& validate) {
  std::vector<std::string> findings;
  const Reader reader(cell, s.contingency);
  const std::vector<Act> acts = acts_of(p, reader);
  const model::Expectation& e = s.expect;
  const std::string& agent = s.contingency.agent;
  for (StepKind kind : e.steps)
    if (!has_step(acts, p, kind, cell)) findings.push_back("it has no " + std::string(model::to_string(kind)) + " step");
  if (e.unavailable && std::ranges::none_of(operations_of<procedure::SetAgentState>(p), [&](const auto* x) {
        return x->agent == agent && x->state == "unavailable";
      }))
    findings.push_back("it does not set " + agent + " unavailable");
  if (e.idle_agent && std::ranges::any_of(acts, [&](const Act& a) { return a.agent == agent; }))
    findings.push_back("it gives work to " + agent + ", which is out of service");
  check_workers(acts, e.agents.empty() ? std::nullopt : std::optional(e.agents), e.agents_not, findings);
  if (s.requirements) {
    for (const auto& r : s.requirements->required) check_required(r, acts, p, findings);
    check_workers(acts, s.requirements->allowed_agents, s.requirements->forbidden_agents, findings);
  }
  check_sides(s, acts, findings);
  if (e.nothing_blocked) {
    auto applied = procedure::apply(p, cell, state, validate);
    if (!applied)
      findings.push_back("it does not apply: " + applied.error().message);
    else if (!applied->newly_blocked.empty())
      findings.push_back("it leaves " + applied->newly_blocked.front() + " with no agent that can do it" +
                         (applied->newly_blocked.size() > 1
                              ? " (and " + std::to_string(applied->newly_blocked.size() - 1) + " more)"
                              : std::string()));
  }
  std::ranges::sort(findings);
  findings.erase(std::unique(findings.begin(), findings.end()), findings.end());
  return findings;
}

std::vector<std::string> judge_recovery(const execute::HandledContingency& h, double makespan) {
  const double before = h.before.schedule.makespan;
  if (makespan + 1e-6 >= before) return {};  // equal up to rounding
  return {"the line ends at " + model::format_number(makespan, 1) + " s, before the " +
          model::format_number(before, 1) + " s planned before the contingency: no recovery makes it faster"};
}

}  // namespace mend::evaluate
