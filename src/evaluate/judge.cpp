#include <mend/evaluate/judge.hpp>
#include <mend/procedure/apply.hpp>

#include <algorithm>
#include <cctype>
#include <initializer_list>

namespace mend::evaluate {
namespace {

bool starts_with_any(std::string_view id, std::initializer_list<std::string_view> verbs) {
  return std::ranges::any_of(verbs, [&](std::string_view v) { return id.starts_with(v); });
}

template <class T>
std::vector<const T*> operations_of(const procedure::Procedure& p) {
  std::vector<const T*> out;
  for (const auto& o : p.operations)
    if (const auto* x = std::get_if<T>(&o.op)) out.push_back(x);
  return out;
}

std::vector<const procedure::AddNode*> added_tasks(const procedure::Procedure& p) {
  auto nodes = operations_of<procedure::AddNode>(p);
  std::erase_if(nodes, [](const procedure::AddNode* n) { return n->type != "atomic"; });
  return nodes;
}

// The verb of a task id: its first word after a one-letter station prefix ("C_fasten_transmission": fasten).
std::string verb_of(std::string_view id) {
  if (id.size() > 2 && id[1] == '_' && std::isupper(static_cast<unsigned char>(id[0]))) id.remove_prefix(2);
  return std::string(id.substr(0, id.find('_')));
}

bool has_step(const procedure::Procedure& p, model::StepKind kind, const model::Cell& cell, const std::string& failed) {
  using model::StepKind;
  switch (kind) {
    case StepKind::set_unavailable:
      return std::ranges::any_of(operations_of<procedure::SetAgentState>(p),
                                 [](const auto* s) { return s->state == "unavailable"; });
    case StepKind::reassign: return !operations_of<procedure::AddAgentModel>(p).empty();
    case StepKind::human:
      return std::ranges::any_of(added_tasks(p), [&](const procedure::AddNode* t) {
        const auto agent = t->agent ? cell.find_agent(*t->agent) : std::nullopt;
        return agent && cell.agent(*agent).kind == model::AgentKind::human;
      });
    case StepKind::reattempt: {
      // A re-attempt is also the failed task's own work done again ("fasten_new_bolts" after a failed fastening).
      const std::string verb = failed.empty() ? std::string() : verb_of(failed);
      return std::ranges::any_of(added_tasks(p), [&](const procedure::AddNode* t) {
        std::string_view id = t->id;
        if (id.starts_with("recovery-")) id.remove_prefix(9);
        return is_step(id, kind) || (!verb.empty() && id.starts_with(verb + "_"));
      });
    }
    default:
      return std::ranges::any_of(added_tasks(p), [&](const procedure::AddNode* t) { return is_step(t->id, kind); });
  }
}

}  // namespace

bool is_step(std::string_view id, model::StepKind kind) {
  using model::StepKind;
  if (id.starts_with("recovery-")) id.remove_prefix(9);
  switch (kind) {
    case StepKind::retreat: return starts_with_any(id, {"move", "retreat", "back_off", "withdraw"});
    case StepKind::reattempt:
      return starts_with_any(id, {"reattempt", "re_attempt", "retry", "redo", "restart", "repeat", "resume"});
    case StepKind::wait: return starts_with_any(id, {"wait", "pause", "hold"});
    case StepKind::inspect:
      return starts_with_any(id, {"inspect", "check", "scan", "locate", "test", "verify", "examine", "measure"});
    case StepKind::remove:
      return starts_with_any(id, {"remove", "unscrew", "disconnect", "detach", "dismount", "take_off", "unmount"});
    case StepKind::replace:
      return starts_with_any(id, {"replace", "install", "place", "fetch", "apply", "mount", "fit", "insert",
                                  "exchange", "swap", "screw", "reconnect"});
    default: return false;
  }
}

std::vector<std::string> judge_procedure(const model::SuiteScenario& s, const model::Cell& cell,
                                         const model::ExecutionState& state, const procedure::Procedure& p,
                                         const procedure::ValidateOptions& validate) {
  std::vector<std::string> findings;
  const model::Expectation& e = s.expect;
  const std::string& agent = s.contingency.agent;
  for (model::StepKind kind : e.steps)
    if (!has_step(p, kind, cell, s.contingency.failed)) findings.push_back("it has no " + std::string(model::to_string(kind)) + " step");
  if (e.unavailable && std::ranges::none_of(operations_of<procedure::SetAgentState>(p), [&](const auto* x) {
        return x->agent == agent && x->state == "unavailable";
      }))
    findings.push_back("it does not set " + agent + " unavailable");
  // Who does added work: the agents of added tasks and of added task models.
  std::vector<std::string> workers;
  for (const auto* t : added_tasks(p))
    if (t->agent) workers.push_back(*t->agent);
  for (const auto* m : operations_of<procedure::AddAgentModel>(p)) workers.push_back(m->agent);
  for (const auto& w : workers) {
    if (e.idle_agent && w == agent) findings.push_back("it gives work to " + agent + ", which is out of service");
    if (!e.agents.empty() && std::ranges::find(e.agents, w) == e.agents.end())
      findings.push_back("it gives work to " + w + ", which should take no part");
    if (std::ranges::find(e.agents_not, w) != e.agents_not.end())
      findings.push_back("it gives work to " + w + ", which must take no part");
  }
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

std::vector<std::string> judge_recovery(const model::SuiteScenario& s, std::size_t undo, std::size_t redo) {
  std::vector<std::string> findings;
  if (s.expect.disassembly && *s.expect.disassembly != (undo > 0))
    findings.push_back(undo > 0 ? "the recovery undoes " + std::to_string(undo) + " finished tasks, none expected"
                                : "the recovery undoes no finished work, but disassembly is expected");
  if (s.expect.redo && *s.expect.redo != (redo > 0))
    findings.push_back(redo > 0 ? "the recovery redoes " + std::to_string(redo) + " tasks, none expected"
                                : "the recovery redoes nothing, but a redo is expected");
  return findings;
}

}  // namespace mend::evaluate
