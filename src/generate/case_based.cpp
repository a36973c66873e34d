#include <mend/generate/case_based.hpp>
#include <mend/model/number.hpp>

#include "cell_roles.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <span>
#include <type_traits>

namespace mend::generate {
namespace {

using detail::words;

std::string first_word(std::string_view id) {
  auto w = words(id);
  return w.empty() ? std::string() : w.front();
}

std::optional<model::AgentKind> involved_kind(const model::Cell* cell, const model::ExecutionState* state,
                                              const model::Contingency& c) {
  if (!cell) return std::nullopt;
  auto agent = detail::involved_agent(*cell, state, c);
  if (!agent) return std::nullopt;
  return cell->agent(*agent).kind;
}

// The words that say what a contingency is about, without the little words every description has.
std::vector<std::string> described_words(const model::Contingency& c) {
  static const std::set<std::string> little{"the", "an", "of", "at", "in", "on", "to", "from", "for", "with", "is",
                                            "it", "its", "and", "or", "by", "while", "into", "after", "before"};
  auto w = words(c.name + " " + c.description + " " + c.failed + " " + c.part);
  std::erase_if(w, [](const std::string& x) { return little.contains(x); });
  return w;
}

}  // namespace

Similarity similarity(const model::Contingency& wanted, const model::Cell& cell, const model::ExecutionState* state,
                      const model::Contingency& example, const model::Cell* example_cell) {
  Similarity s;
  // Weights: the category decides what kind of answer fits; the failed task, the agent's kind and the part
  // decide how much of the example carries over; the words of names and descriptions break ties.
  if (wanted.category && example.category) {
    if (*wanted.category != *example.category) {
      s.differ.push_back("category " + std::string(model::to_string(*example.category)) + ", not " +
                         std::string(model::to_string(*wanted.category)));
      return s;
    }
    s.score += 0.4;
    s.agree.push_back("same category (" + std::string(model::to_string(*wanted.category)) + ")");
  } else {
    s.score += 0.2;
    s.differ.push_back("category not known on both sides");
  }
  if (!wanted.failed.empty() && !example.failed.empty()) {
    const std::string verb = first_word(wanted.failed);
    if (!verb.empty() && verb == first_word(example.failed)) {
      s.score += 0.1;
      s.agree.push_back("same failed-task verb (" + verb + ")");
    }
    s.score += 0.1 * detail::overlap(words(wanted.failed), words(example.failed));
  } else if (wanted.failed.empty() && example.failed.empty()) {
    s.score += 0.2;
  } else {
    s.score += 0.05;
    s.differ.push_back(wanted.failed.empty() ? "the example has a failed task, this contingency none"
                                             : "the example has no failed task");
  }
  const auto kind = involved_kind(&cell, state, wanted);
  const auto example_kind = involved_kind(example_cell, nullptr, example);
  if (kind && example_kind) {
    if (*kind == *example_kind) {
      s.score += 0.15;
      s.agree.push_back("same agent kind (" + std::string(model::to_string(*kind)) + ")");
    } else if (wanted.category == model::Category::agent) {
      // An agent leaving the plan is handled alike whatever its kind: its work goes to who can do it.
      s.score += 0.075;
      s.differ.push_back("agent kind " + std::string(model::to_string(*example_kind)) + ", not " +
                         std::string(model::to_string(*kind)) + " (half weight for an agent fault)");
    } else {
      s.differ.push_back("agent kind " + std::string(model::to_string(*example_kind)) + ", not " +
                         std::string(model::to_string(*kind)));
    }
  } else if (!kind && !example_kind) {
    s.score += 0.075;
  }
  if (wanted.part.empty() == example.part.empty()) {
    s.score += 0.1;
    if (!wanted.part.empty()) s.agree.push_back("both concern a part");
  } else {
    s.differ.push_back(wanted.part.empty() ? "the example concerns a part, this contingency none"
                                           : "the example concerns no part");
  }
  s.score += 0.15 * detail::overlap(described_words(wanted), described_words(example));
  s.score = std::min(s.score, 1.0);
  return s;
}

namespace {

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
  return out;
}

const std::set<std::string>& redo_verbs() {
  static const std::set<std::string> verbs{"reattempt", "retry", "redo", "repeat", "reinsert", "resume", "restart"};
  return verbs;
}

// Adapts one example to the request; on failure `failure` says why and the result is empty.
class Adapter {
 public:
  Adapter(const Request& request, const Example& example, const model::Cell* example_cell)
      : req_(request), cell_(*request.cell), ec_(example_cell), example_(example) {}

  std::optional<procedure::Procedure> adapt(const procedure::Procedure& source) {
    ce_ = source.contingency;
    if (ec_) a_e_ = detail::involved_agent(*ec_, nullptr, ce_);
    a_t_ = detail::involved_agent(cell_, req_.state, req_.contingency);
    station_t_ = detail::contingency_station(cell_, req_.state, req_.contingency);
    if (ec_) station_e_ = detail::contingency_station(*ec_, nullptr, ce_);
    for (const auto& n : cell_.nodes) taken_.insert(n.name);

    procedure::Procedure out;
    out.contingency = req_.contingency;
    out.name = procedure_name(source);
    for (const auto& op : source.operations)
      if (const auto* m = std::get_if<procedure::AddAgentModel>(&op.op)) takers_.insert(m->agent);
    // Agents first: their names may appear in ids, which are renamed next.
    for (const auto& op : source.operations) {
      std::visit([&](const auto& o) {
        if constexpr (requires { o.agent; }) {
          if constexpr (std::is_same_v<std::decay_t<decltype(o.agent)>, std::string>)
            map_agent(o.agent);
          else if (o.agent)
            map_agent(*o.agent);
        }
      }, op.op);
      if (!failure_.empty()) return std::nullopt;
    }
    build_renames();
    for (const auto& op : source.operations) {
      if (const auto* a = std::get_if<procedure::AddNode>(&op.op))
        add_node(*a, op, out);
      else if (const auto* m = std::get_if<procedure::AddAgentModel>(&op.op))
        add_agent_model(*m, op, out);
      else
        set_agent_state(std::get<procedure::SetAgentState>(op.op), op, out);
      if (!failure_.empty()) return std::nullopt;
    }
    drop_empty_composites(out);
    if (out.operations.empty()) {
      failure_ = "nothing of it applies to this contingency" +
                 (dropped_.empty() ? std::string() : " (every step is about something else)");
      return std::nullopt;
    }
    return out;
  }

  const std::string& failure() const { return failure_; }
  std::vector<std::string>& notes() { return notes_; }
  double quality() const { return quality_; }
  const std::vector<std::string>& lowered() const { return lowered_; }

 private:
  std::string procedure_name(const procedure::Procedure& source) const {
    const std::string base = detail::contingency_slug(req_.contingency);
    return base.empty() ? source.name : "recovery_" + base;
  }

  const model::Agent* example_agent(const std::string& name) const {
    if (!ec_) return nullptr;
    auto id = ec_->find_agent(name);
    return id ? &ec_->agent(*id) : nullptr;
  }

  bool example_agent_is_involved(const std::string& name) const {
    if (name == ce_.agent) return true;
    return ec_ && a_e_ && ec_->agent(*a_e_).name == name;
  }

  // Whether the agent can do (part of) the failed node.
  static bool can_do_failed(const model::Cell& cell, const std::string& failed, model::AgentId agent) {
    auto node = cell.find_node(failed);
    if (!node) return false;
    return std::ranges::any_of(cell.atomic_tasks(*node), [&](model::NodeId t) { return cell.capability(t, agent); });
  }

  void map_agent(const std::string& name) {
    if (agents_.contains(name)) return;
    if (example_agent_is_involved(name)) {
      if (!a_t_) {
        failure_ = "its agent '" + name +
                   "' is the one its contingency concerns, and this contingency names no agent (nor a failed task "
                   "with one)";
        return;
      }
      agents_[name] = cell_.agent(*a_t_).name;
      used_.insert(*a_t_);
      if (agents_[name] != name) notes_.push_back("agent " + name + " -> " + agents_[name] + " (the agent the contingency concerns)");
      return;
    }
    const model::Agent* original = example_agent(name);
    if (!original) {
      if (auto same = cell_.find_agent(name)) {  // the example's cell is not known: the same name is the same agent
        agents_[name] = name;
        used_.insert(*same);
        return;
      }
      failure_ = ec_ ? "its agent '" + name + "' is not in the cell it was written for ('" + example_.cell + "')"
                     : "its agent '" + name + "' is not in cell '" + cell_.name + "', and the cell it was written for ('" +
                           example_.cell + "') is not known here";
      return;
    }
    const auto original_id = *ec_->find_agent(name);
    // A taker (an agent model's agent) is judged by whether it could do work of the agent concerned; any other
    // role by whether it could do the failed task.
    const bool taker = takers_.contains(name);
    const bool was_capable = taker ? a_e_ && can_do_some(*ec_, tasks_of(*ec_, nullptr, *a_e_), original_id)
                                   : can_do_failed(*ec_, ce_.failed, original_id);
    const auto was_place = detail::place_of(*ec_, original_id, station_e_);
    const auto class_of = [](detail::Place p) { return p == detail::Place::local ? 0 : p == detail::Place::elsewhere ? 2 : 1; };
    const std::vector<model::NodeId> work = a_t_ ? tasks_of(cell_, req_.state, *a_t_) : std::vector<model::NodeId>{};
    const bool robot_fault = a_t_ && cell_.agent(*a_t_).kind == model::AgentKind::robot;
    std::optional<model::AgentId> best;
    int best_fit = -1;
    bool best_exact = false;
    for (std::size_t i = 0; i < cell_.agents.size(); ++i) {
      const model::AgentId id{i};
      const auto& agent = cell_.agents[i];
      if (used_.contains(id) || (a_t_ && id == *a_t_) || detail::is_away(cell_, req_.state, id)) continue;
      const auto place = detail::place_of(cell_, id, station_t_);
      if (!detail::can_come(place)) continue;
      if ((agent.kind == model::AgentKind::mobile) != (original->kind == model::AgentKind::mobile)) continue;
      const bool same_kind = agent.kind == original->kind;
      const bool same_place = class_of(place) == class_of(was_place);
      int fit;
      bool capable;
      if (taker) {
        // Work of the agent concerned goes to who can do some of it (another arm of the station, a technician
        // of the task model), else to another of its kind at the station, else to a repair or roaming human;
        // a station's operator takes a robot's work only when it can do some of it.
        capable = can_do_some(cell_, work, id);
        if (robot_fault && agent.kind == model::AgentKind::human && place == detail::Place::local && !capable) continue;
        const bool local_peer = place == detail::Place::local && a_t_ && agent.kind == cell_.agent(*a_t_).kind;
        fit = (capable ? 16 : 0) + (local_peer ? 8 : 0) + (same_kind ? 4 : 0) + (same_place ? 2 : 0);
      } else {
        // A human's step needs a human; a robot's step a robot, or a human where no robot fits.
        capable = can_do_failed(cell_, req_.contingency.failed, id);
        const int kind_fit = same_kind ? 8 : original->kind == model::AgentKind::robot ? 6 : -100;
        fit = kind_fit + (same_place ? 4 : 0) + (capable == was_capable ? 2 : 0);
      }
      fit += agent.name == name ? 1 : 0;
      // A taker fits exactly when it can do that work as the example's could, or when no one here can and it is
      // the cell's repair or roaming human (what that agent is there for); any other role needs its kind too.
      const bool repair_human = agent.kind == model::AgentKind::human && (place == detail::Place::repair || place == detail::Place::roaming);
      const bool exact = (same_place && capable == was_capable && (taker || same_kind)) || (taker && !capable && repair_human);
      if (fit > best_fit) best = id, best_fit = fit, best_exact = exact;
    }
    if (!best || best_fit < 0) {
      failure_ = "no available agent in cell '" + cell_.name + "' can take the role of its agent '" + name +
                 "' (a " + std::string(model::to_string(original->kind)) + (taker ? " taking over work" : "") +
                 "; agents of other production stations are not taken)";
      return;
    }
    used_.insert(*best);
    const std::string& chosen = cell_.agent(*best).name;
    agents_[name] = chosen;
    static constexpr std::array<std::string_view, 4> places{"at the contingency's station", "a repair agent",
                                                            "a roaming agent", "at another station"};
    std::string role = std::string(model::to_string(original->kind)) + " " +
                       std::string(places[static_cast<std::size_t>(was_place)]);
    if (was_capable) role += taker ? ", able to do work of the agent concerned" : ", able to do the failed task";
    if (!best_exact) {
      lower(0.1, "no agent here fits the role of " + name + " exactly");
      role += "; no agent here fits that role exactly, this is the closest";
    }
    if (chosen != name) notes_.push_back("agent " + name + " -> " + chosen + " (" + role + ")");
  }

  // The atomic tasks an agent does in a cell that are still to do (failed attempts are redone).
  static std::vector<model::NodeId> tasks_of(const model::Cell& cell, const model::ExecutionState* state,
                                             model::AgentId agent) {
    std::vector<model::NodeId> out;
    for (auto task : cell.atomic_tasks()) {
      const auto status = state ? state->status(task) : model::TaskStatus::pending;
      if (status != model::TaskStatus::done && status != model::TaskStatus::running && cell.capability(task, agent))
        out.push_back(task);
    }
    return out;
  }

  static bool can_do_some(const model::Cell& cell, const std::vector<model::NodeId>& tasks, model::AgentId agent) {
    return std::ranges::any_of(tasks, [&](model::NodeId t) { return cell.capability(t, agent) != nullptr; });
  }

  // Lowers the confidence in the candidate, with the reason (the reviewer sees it among the notes).
  void lower(double by, std::string why) {
    quality_ = std::max(0.0, quality_ - by);
    lowered_.push_back(std::move(why));
  }

  void build_renames() {
    auto add = [&](const std::string& from, const std::string& to) {
      if (!from.empty() && !to.empty() && from != to) renames_.emplace_back(from, to);
    };
    add(detail::slug(ce_.name), detail::slug(req_.contingency.name));
    add(ce_.failed, req_.contingency.failed);
    // The failed task's words without a station prefix, and its object without the verb: "connect_fuel_line"
    // and "fuel_line" in ids such as recovery-reattempt_connect_fuel_line.
    const auto failed_e = words(ce_.failed), failed_t = words(req_.contingency.failed);
    auto joined = [](std::span<const std::string> w) {
      std::string out;
      for (const auto& x : w) out += (out.empty() ? "" : "_") + x;
      return out;
    };
    if (!failed_e.empty() && !failed_t.empty()) {
      add(joined(failed_e), joined(failed_t));
      const std::string object_e = joined(std::span(failed_e).subspan(1));
      std::string object_t = joined(std::span(failed_t).subspan(1));
      // What the example repairs is its failed task's object when its description names that object (a
      // cracked vent hose found while connecting it). When this contingency's words name its part but not its
      // failed task's object (a transmission leak found while connecting the drive chain), the part is what
      // is repaired here.
      if (describes(ce_, std::span(failed_e).subspan(1)) && !req_.contingency.part.empty() &&
          !describes(req_.contingency, std::span(failed_t).subspan(1)) &&
          describes(req_.contingency, words(req_.contingency.part))) {
        notes_.push_back("the example repairs what its failed task acts on (" + object_e + "); here the contingency is about the part " +
                         req_.contingency.part + ", so " + object_e + " becomes " + req_.contingency.part);
        object_t = req_.contingency.part;
      }
      add(object_e, object_t);
    }
    add(ce_.part, req_.contingency.part);
    // A part's name without what tells one of several apart: trailing digits (screw1: screw) and a two-letter
    // position (wheel_fl: wheel), so that a spare wheel becomes a spare seat.
    auto stem = [](const std::string& part) {
      std::string s = part;
      while (!s.empty() && std::isdigit(static_cast<unsigned char>(s.back()))) s.pop_back();
      if (s.size() > 3 && s[s.size() - 3] == '_') s.resize(s.size() - 3);
      return s.size() >= 3 ? s : std::string();
    };
    add(stem(ce_.part), stem(req_.contingency.part).empty() ? req_.contingency.part : stem(req_.contingency.part));
    for (const auto& [from, to] : agents_) add(from, to);
    // Longest first, so a whole name is replaced before a word inside it.
    std::ranges::stable_sort(renames_, [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  }

  // Whether a contingency's name or description holds every one of the words.
  static bool describes(const model::Contingency& c, std::span<const std::string> wanted) {
    const auto said = words(c.name + " " + c.description);
    return !wanted.empty() && std::ranges::all_of(wanted, [&](const std::string& w) { return std::ranges::find(said, w) != said.end(); });
  }

  static bool separator(char c) { return c == '_' || c == '-' || c == '.'; }

  // One pass over the id: at each word start the longest rename that covers whole words is applied.
  std::string rename(const std::string& id) const {
    std::string out;
    std::size_t i = 0;
    while (i < id.size()) {
      bool replaced = false;
      if (i == 0 || separator(id[i - 1]))
        for (const auto& [from, to] : renames_) {
          const std::size_t end = i + from.size();
          if (id.compare(i, from.size(), from) == 0 &&
              (end == id.size() || separator(id[end]) || std::isdigit(static_cast<unsigned char>(id[end])))) {
            out += to;
            i = end;
            replaced = true;
            break;
          }
        }
      if (!replaced) out += id[i++];
    }
    return out;
  }

  std::string unique(std::string id) {
    if (taken_.insert(id).second) return id;
    for (int n = 2;; ++n)
      if (std::string candidate = id + "_" + std::to_string(n); taken_.insert(candidate).second) {
        notes_.push_back("id " + id + " is taken; " + candidate + " instead");
        return candidate;
      }
  }

  std::optional<std::string> map_node(const std::string& name) {
    if (name == ce_.failed && !req_.contingency.failed.empty()) return req_.contingency.failed;
    if (ec_ && !ce_.failed.empty()) {
      auto failed = ec_->find_node(ce_.failed);
      auto target = cell_.find_node(req_.contingency.failed);
      if (failed && target && ec_->node(*failed).parent.valid() && ec_->node(ec_->node(*failed).parent).name == name &&
          cell_.node(*target).parent.valid())
        return cell_.node(cell_.node(*target).parent).name;
    }
    if ((!ec_ || ec_ == &cell_ || ec_->name == cell_.name) && cell_.find_node(name)) return name;
    failure_ = "it names the node '" + name + "', which has no counterpart in cell '" + cell_.name + "'";
    return std::nullopt;
  }

  std::optional<double> atomic_duration(const std::string& new_id, const std::string& agent, double example_seconds) {
    const auto agent_id = *cell_.find_agent(agent);
    const auto id_words = words(new_id);
    const bool redo = !id_words.empty() && redo_verbs().contains(id_words.front());
    if (auto failed = cell_.find_node(req_.contingency.failed); redo && failed) {
      if (auto seconds = detail::duration_of(cell_, *failed, agent_id)) {
        notes_.push_back(new_id + ": " + model::format_number(*seconds) + " s, " + agent + "'s time for the failed task " +
                         req_.contingency.failed);
        return seconds;
      }
    }
    if (auto estimate = detail::similar_task_duration(cell_, agent_id, new_id)) {
      notes_.push_back(new_id + ": " + model::format_number(estimate->seconds) + " s from the task model (" +
                       estimate->task + " by " + estimate->agent + ")");
      return estimate->seconds;
    }
    notes_.push_back(new_id + ": " + model::format_number(example_seconds) + " s as in the example");
    return example_seconds;
  }

  void add_node(const procedure::AddNode& a, const procedure::Operation& op, procedure::Procedure& out) {
    if (dropped_.contains(a.parent.name)) {
      dropped_.insert(a.id);
      return;
    }
    procedure::AddNode n = a;
    if (!a.parent.planning_node) {
      if (auto added = ids_.find(a.parent.name); added != ids_.end())
        n.parent.name = added->second;
      else if (auto mapped = map_node(a.parent.name))
        n.parent.name = *mapped;
      else
        return;
      // A position among a cell node's children means something else in another cell: first stays first.
      if (!ids_.contains(a.parent.name) && n.position && *n.position != 0) n.position.reset();
    } else if (n.position && *n.position != 0) {
      n.position.reset();
    }
    const std::string renamed = rename(a.id);
    if (a.type == "atomic" && !concerns_this_case(renamed)) {
      dropped_.insert(a.id);
      lower(0.15, "the example's step " + a.id + " is about something this contingency is not");
      notes_.push_back("left out " + a.id + (a.agent ? " (" + *a.agent + ")" : std::string()) + ": it is about " +
                       join(object_words(renamed), ", ") +
                       ", none of which is the failed task, the part, the agent or a word of this contingency");
      return;
    }
    n.id = unique(renamed);
    ids_[a.id] = n.id;
    if (a.agent) n.agent = agents_.at(*a.agent);
    if (a.agent && a.duration) n.duration = atomic_duration(n.id, *n.agent, *a.duration);
    out.operations.push_back({n, op.mark});
  }

  // A composite whose steps were all left out goes too (and then its parent, if that empties it).
  static void drop_empty_composites(procedure::Procedure& p) {
    for (;;) {
      std::set<std::string> parents, empty;
      for (const auto& op : p.operations)
        if (const auto* a = std::get_if<procedure::AddNode>(&op.op); a && !a->parent.planning_node)
          parents.insert(a->parent.name);
      for (const auto& op : p.operations)
        if (const auto* a = std::get_if<procedure::AddNode>(&op.op); a && a->type != "atomic" && !parents.contains(a->id))
          empty.insert(a->id);
      if (empty.empty()) return;
      std::erase_if(p.operations, [&](const procedure::Operation& op) {
        const auto* a = std::get_if<procedure::AddNode>(&op.op);
        return a && empty.contains(a->id);
      });
    }
  }

  // The words of a step's id that say what it acts on: without its verb and the words any step may have.
  static std::vector<std::string> object_words(const std::string& id) {
    static const std::set<std::string> any_step{"away", "back", "up", "off", "out", "down", "new", "spare", "again",
                                                "all", "it", "the", "of", "for", "with", "motion", "task", "work",
                                                "position", "plan", "reset", "clearance", "area", "workspace",
                                                "station", "cell", "zone", "clear", "damage", "fault", "cause"};
    auto w = words(id);
    if (!w.empty()) w.erase(w.begin());
    std::erase_if(w, [](const std::string& x) { return any_step.contains(x); });
    return w;
  }

  // A step carries over when it re-attempts the failed task, acts on nothing in particular (moving away,
  // waiting, checking for damage), or acts on what this contingency is about: its failed task, part, agent or described words
  // (after the renames, which bring the example's own failed task and part to the new ones). Words match on a
  // common stem of at least four letters ("bolts" and "bolt").
  bool concerns_this_case(const std::string& id) const {
    const auto w = words(id);
    if (w.empty() || redo_verbs().contains(w.front())) return true;
    // Doing again what the failed task does (fastening new bolts after a fastening failed) concerns it too; an
    // inspection of something else does not, whatever inspection failed.
    static const std::set<std::string> looking{"inspect", "check", "scan", "test", "verify", "examine"};
    if (const auto failed = words(req_.contingency.failed);
        !failed.empty() && failed.front() == w.front() && !looking.contains(w.front()))
      return true;
    const auto objects = object_words(id);
    if (objects.empty()) return true;
    if (case_words_.empty()) {
      const auto& c = req_.contingency;
      for (auto& x : words(c.name + " " + c.description + " " + c.failed + " " + c.part + " " + c.agent))
        case_words_.insert(std::move(x));
    }
    const auto alike = [](const std::string& a, const std::string& b) {
      const std::size_t n = std::min(a.size(), b.size());
      return a == b || (n >= 4 && a.compare(0, n, b, 0, n) == 0);
    };
    return std::ranges::any_of(objects, [&](const std::string& o) {
      return std::ranges::any_of(case_words_, [&](const std::string& c) { return alike(o, c); });
    });
  }

  // Whether an available agent other than the involved one can already do the task.
  bool someone_else_can(model::NodeId task) const {
    return std::ranges::any_of(cell_.node(task).capabilities, [&](const model::Capability& c) {
      return c.agent != *a_t_ && !detail::is_away(cell_, req_.state, c.agent);
    });
  }

  // The tasks an example's agent model stands for here: the failed task for the failed task; for a task of the
  // agent the contingency concerns, every task of that agent here that is still to do and no one else can do.
  void add_agent_model(const procedure::AddAgentModel& m, const procedure::Operation& op, procedure::Procedure& out) {
    const std::string& agent = agents_.at(m.agent);
    std::optional<double> scale;  // the example's time relative to the involved agent's
    std::vector<model::NodeId> tasks;
    const auto example_task = ec_ ? ec_->find_node(m.task) : std::nullopt;
    if (ec_ && a_e_ && example_task && m.task != ce_.failed && ec_->capability(*example_task, *a_e_)) {
      if (!a_t_) {
        failure_ = "it hands work of its agent to " + m.agent + ", and this contingency names no agent";
        return;
      }
      if (auto base = detail::duration_of(*ec_, *example_task, *a_e_); base && m.duration && *base > 0)
        scale = *m.duration / *base;
      for (auto task : cell_.atomic_tasks()) {
        const auto status = req_.state ? req_.state->status(task) : model::TaskStatus::pending;
        if (status == model::TaskStatus::done || status == model::TaskStatus::running) continue;
        if (cell_.capability(task, *a_t_) && !someone_else_can(task)) tasks.push_back(task);
      }
    } else if (auto mapped = map_node(m.task)) {
      tasks.push_back(*cell_.find_node(*mapped));
    } else {
      return;
    }
    const auto agent_id = *cell_.find_agent(agent);
    for (auto task : tasks) {
      const std::string& name = cell_.node(task).name;
      if (cell_.capability(task, agent_id)) {  // the agent taking over can do it already (another arm of the station)
        notes_.push_back("model " + name + ": " + agent + " can do it already; no agent model needed");
        continue;
      }
      if (!models_.insert({name, agent}).second) continue;
      procedure::AddAgentModel n{name, agent, m.duration};
      if (scale && a_t_)
        if (auto own = detail::duration_of(cell_, task, *a_t_)) {
          n.duration = *own * *scale;
          notes_.push_back("model " + name + ": " + agent + " " + model::format_number(*n.duration) + " s (" +
                           cell_.agent(*a_t_).name + "'s " + model::format_number(*own) + " s times the example's " +
                           model::format_number(*scale) + ")");
        }
      out.operations.push_back({n, op.mark});
    }
  }

  void set_agent_state(const procedure::SetAgentState& s, const procedure::Operation& op, procedure::Procedure& out) {
    procedure::SetAgentState n = s;
    n.agent = agents_.at(s.agent);
    if (n.until) {
      notes_.push_back("agent " + n.agent + ": the example's return time " + model::format_number(*n.until) +
                       " is on its own clock; left unknown");
      n.until.reset();
    }
    out.operations.push_back({n, op.mark});
  }

  const Request& req_;
  const model::Cell& cell_;
  const model::Cell* ec_;
  const Example& example_;
  model::Contingency ce_;
  std::optional<model::AgentId> a_e_, a_t_;
  std::optional<std::string> station_e_, station_t_;
  std::map<std::string, std::string> agents_;  // example agent -> agent here
  std::set<model::AgentId> used_;
  std::set<std::string> takers_;  // the example's agents that take over work (agent models)
  std::vector<std::pair<std::string, std::string>> renames_;
  std::map<std::string, std::string> ids_;  // example id -> new id
  std::set<std::string> taken_;
  std::set<std::pair<std::string, std::string>> models_;
  std::vector<std::string> notes_;
  mutable std::set<std::string> case_words_;  // what this contingency is about, filled on first use
  std::set<std::string> dropped_;             // the example's steps left out (their children go too)
  std::vector<std::string> lowered_;  // why the confidence is lower than the similarity
  std::string failure_;
  double quality_ = 1;
};

}  // namespace

std::expected<Proposal, model::Error> CaseBasedGenerator::generate(const Request& request) const {
  if (auto checked = check_request(request); !checked) return std::unexpected(checked.error());
  Proposal proposal;
  proposal.source = source();
  proposal.generator = std::string(name());
  std::vector<Candidate> candidates;
  std::vector<std::string> refusals;  // one line per example not offered, for the reason
  for (const auto& example : request.examples) {
    auto source = parse_example(example);
    if (!source) {
      proposal.notes.push_back("skipped " + source.error().message);
      continue;
    }
    const model::Cell* example_cell =
        example.cell == request.cell->name ? request.cell : (request.example_cell ? request.example_cell(example.cell) : nullptr);
    const auto sim = similarity(request.contingency, *request.cell, request.state, source->contingency, example_cell);
    if (sim.score < min_confidence) {
      refusals.push_back(example.id + " is too unlike (similarity " + model::format_number(sim.score, 2) +
                         (sim.differ.empty() ? std::string() : ": " + join(sim.differ, "; ")) + ")");
      continue;
    }
    Adapter adapter(request, example, example_cell);
    auto adapted = adapter.adapt(*source);
    if (!adapted) {
      refusals.push_back(example.id + " does not adapt: " + adapter.failure());
      continue;
    }
    std::vector<std::string> notes{"adapted from " + example.id + " (similarity " +
                                   model::format_number(sim.score, 2) + ": " + join(sim.agree, ", ") + ")"};
    notes.insert(notes.end(), adapter.notes().begin(), adapter.notes().end());
    const std::string lowered = join(adapter.lowered(), "; ");
    if (!lowered.empty())
      notes.push_back("confidence " + model::format_number(sim.score * adapter.quality(), 2) + ", lower than the similarity: " + lowered);
    auto candidate = make_candidate(std::move(*adapted), request, sim.score * adapter.quality(), std::move(notes), example.id);
    candidate.score = std::max(0.0, candidate.score - 0.05 * static_cast<double>(candidate.diagnostics.warning_count()));
    if (!candidate.valid()) {
      const auto& first = *std::ranges::find_if(candidate.diagnostics.items,
                                                [](const model::Diagnostic& d) { return d.severity == model::Severity::error; });
      refusals.push_back(example.id + " adapts to an invalid procedure: " + first.message);
      continue;
    }
    if (candidate.score < min_confidence) {
      refusals.push_back(example.id + " adapts with too little confidence (" +
                         model::format_number(candidate.score, 2) + (lowered.empty() ? "" : ": " + lowered) + ")");
      continue;
    }
    candidates.push_back(std::move(candidate));
  }
  rank(candidates, request.max_candidates);
  proposal.candidates = std::move(candidates);
  proposal.notes.insert(proposal.notes.end(), refusals.begin(), refusals.end());
  if (!proposal.confident())
    proposal.no_confident_reason =
        request.examples.empty() ? "no example procedures to adapt"
                                 : "no example is close enough to adapt: " + join(refusals, "; ");
  return proposal;
}

std::expected<Proposal, model::Error> propose(const Request& request) { return CaseBasedGenerator{}.generate(request); }

}  // namespace mend::generate
