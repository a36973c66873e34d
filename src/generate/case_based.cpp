#include <mend/generate/case_based.hpp>
#include <mend/model/number.hpp>

#include "cell_roles.hpp"

#include <algorithm>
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
    if (out.operations.empty()) {
      failure_ = "nothing of it applies to this contingency";
      return std::nullopt;
    }
    return out;
  }

  const std::string& failure() const { return failure_; }
  std::vector<std::string>& notes() { return notes_; }
  double quality() const { return quality_; }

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
    const bool was_capable = can_do_failed(*ec_, ce_.failed, original_id);
    const bool was_local = station_e_ && original->station == station_e_;
    std::optional<model::AgentId> best;
    int best_fit = -1;
    for (std::size_t i = 0; i < cell_.agents.size(); ++i) {
      const model::AgentId id{i};
      const auto& agent = cell_.agents[i];
      if (agent.kind != original->kind || used_.contains(id) || (a_t_ && id == *a_t_) ||
          detail::is_away(cell_, req_.state, id))
        continue;
      const bool capable = can_do_failed(cell_, req_.contingency.failed, id);
      const bool local = station_t_ && agent.station == station_t_;
      const int fit = (capable == was_capable ? 4 : 0) + (local == was_local ? 2 : 0) + (agent.name == name ? 1 : 0);
      if (fit > best_fit) best = id, best_fit = fit;
    }
    if (!best) {
      failure_ = "no available " + std::string(model::to_string(original->kind)) + " in cell '" + cell_.name +
                 "' can take the role of its agent '" + name + "'";
      return;
    }
    used_.insert(*best);
    const std::string& chosen = cell_.agent(*best).name;
    agents_[name] = chosen;
    std::string role = std::string(model::to_string(original->kind));
    if (was_local) role += " at the contingency's station";
    if (was_capable) role += " able to do the failed task";
    if (best_fit < 6) {
      quality_ -= 0.1;
      role += "; no agent here fits that role exactly, this is the closest";
    }
    if (chosen != name) notes_.push_back("agent " + name + " -> " + chosen + " (" + role + ")");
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
      add(joined(std::span(failed_e).subspan(1)), joined(std::span(failed_t).subspan(1)));
    }
    add(ce_.part, req_.contingency.part);
    auto stem = [](const std::string& part) {
      std::string s = part;
      while (!s.empty() && std::isdigit(static_cast<unsigned char>(s.back()))) s.pop_back();
      return s.size() >= 3 ? s : std::string();
    };
    add(stem(ce_.part), stem(req_.contingency.part).empty() ? req_.contingency.part : stem(req_.contingency.part));
    for (const auto& [from, to] : agents_) add(from, to);
    // Longest first, so a whole name is replaced before a word inside it.
    std::ranges::stable_sort(renames_, [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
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
    n.id = unique(rename(a.id));
    ids_[a.id] = n.id;
    if (a.agent) n.agent = agents_.at(*a.agent);
    if (a.agent && a.duration) n.duration = atomic_duration(n.id, *n.agent, *a.duration);
    out.operations.push_back({n, op.mark});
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
    for (auto task : tasks) {
      const std::string& name = cell_.node(task).name;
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
  std::vector<std::pair<std::string, std::string>> renames_;
  std::map<std::string, std::string> ids_;  // example id -> new id
  std::set<std::string> taken_;
  std::set<std::pair<std::string, std::string>> models_;
  std::vector<std::string> notes_;
  std::string failure_;
  double quality_ = 1;
};

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
  return out;
}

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
                         model::format_number(candidate.score, 2) + ")");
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
