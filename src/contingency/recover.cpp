#include <mend/contingency/recover.hpp>
#include <mend/model/detection.hpp>

#include <algorithm>
#include <set>

namespace mend::contingency {
namespace {

model::Error invalid(std::string message, std::string hint = {}) {
  model::Error e{std::move(message), {}, model::ErrorKind::invalid};
  if (!hint.empty()) e.details.error("contingency", e.message, {}, {}, std::move(hint));
  return e;
}

// One request per contingency: its failed node, and the part the repair must reach when the cell has it.
std::expected<std::vector<Request>, model::Error> requests_for(const model::Cell& cell,
                                                               const std::vector<Handling>& handlings,
                                                               std::vector<std::string>& notes) {
  std::vector<Request> requests;
  for (const Handling& h : handlings) {
    const auto& c = h.contingency;
    auto failed = cell.find_node(c.failed);
    if (!failed)
      return std::unexpected(invalid("contingency '" + c.name + "': failed node '" + c.failed +
                                         "' is not in the cell",
                                     "name the task or subtree where the contingency was detected"));
    Request r{.failed = *failed, .access = {}, .name = c.name.empty() ? c.failed : c.name};
    if (!c.part.empty()) {
      if (auto part = cell.find_part(c.part))
        r.access.push_back(*part);
      else
        notes.push_back("contingency '" + c.name + "': part '" + c.part +
                        "' is not a part of the cell, so no disassembly is derived for it");
    }
    requests.push_back(std::move(r));
  }
  return requests;
}

// The split moves the failed node's failed and pending tasks into the redo, as copies named redo-<id>: an agent
// model a procedure gives such a task (written against the cell as it was) goes to its copy, with a note. The
// name may still be there as the failed attempt, now history; the work to come is the copy's.
procedure::Procedure retarget(procedure::Procedure p, const Prepared& prepared, std::vector<std::string>& notes) {
  for (auto& op : p.operations) {
    auto* m = std::get_if<procedure::AddAgentModel>(&op.op);
    if (!m) continue;
    if (const auto kept = prepared.cell.find_node(m->task);
        kept && prepared.state.status(*kept) == model::TaskStatus::pending)
      continue;
    for (model::NodeId r : prepared.redo) {
      const std::string& copy = prepared.cell.node(r).name;
      if (copy == "redo-" + m->task || copy.starts_with("redo-" + m->task + "#")) {
        notes.push_back("procedure '" + p.name + "': the agent model for " + m->task + " goes to its redo copy " + copy);
        m->task = copy;
        break;
      }
    }
  }
  return p;
}

// Applies each procedure at its own planning node, deepest repair first (the order of the nodes), each as one
// transaction; a rejected procedure stops the recovery with its errors.
std::expected<void, model::Error> apply_procedures(Prepared& prepared, const std::vector<Handling>& handlings,
                                                   const procedure::ValidateOptions& validate, Recovery& out) {
  std::vector<std::size_t> order(handlings.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto rank = [&](std::size_t i) {
    const auto& kids = prepared.cell.node(prepared.contingency_op).children;
    return std::find(kids.begin(), kids.end(), prepared.planning_nodes[i]) - kids.begin();
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
  for (std::size_t i : order) {
    procedure::ValidateOptions vo = validate;
    vo.planning_node = prepared.cell.node(prepared.planning_nodes[i]).name;
    auto applied = procedure::apply(retarget(handlings[i].procedure, prepared, out.notes), prepared.cell,
                                    prepared.state, vo);
    if (!applied) {
      model::Error e = applied.error();
      e.message = "procedure '" + handlings[i].procedure.name + "' for contingency '" + handlings[i].contingency.name +
                  "' was rejected: " + e.message;
      return std::unexpected(e);
    }
    // apply() appends nodes, so the ids prepare() returned still name the same nodes.
    prepared.cell = std::move(applied->cell);
    prepared.state = std::move(applied->state);
    out.diffs.push_back(std::move(applied->diff));
    out.warnings.append(applied->warnings);
  }
  return {};
}

// The added nodes by role, as paths: what is not in the original cell is a parent (composite), a derived undo
// or redo task, or one of the procedures' tasks.
void record_added_nodes(const model::Cell& original, const Prepared& prepared, const std::set<std::string>& derived,
                        Recovery& out) {
  std::set<std::string> before;
  for (const auto& n : original.nodes) before.insert(n.name);
  const model::Cell& result = prepared.cell;
  for (model::NodeId id : prepared.undo) out.undo.push_back(result.path(id));
  for (model::NodeId id : prepared.redo) out.redo.push_back(result.path(id));
  for (model::NodeId id : prepared.undone_originals) out.undone_originals.push_back(result.node(id).name);
  for (model::NodeId id : prepared.redone_originals) out.redone_originals.push_back(result.node(id).name);
  for (model::NodeId id : result.preorder()) {
    const model::Node& n = result.node(id);
    if (before.contains(n.name)) continue;
    const bool is_derived_task = derived.contains(n.name) && n.kind == model::NodeKind::atomic;
    if (n.kind != model::NodeKind::atomic)
      out.parents.push_back(result.path(id));
    else if (!is_derived_task)
      out.recovery.push_back(result.path(id));
  }
}

// The derived work when each contingency is prepared on its own, summed.
std::expected<double, model::Error> separate_derived_work(const model::Cell& cell, const model::ExecutionState& state,
                                                          const std::vector<Request>& requests) {
  double total = 0;
  for (const Request& r : requests) {
    auto alone = prepare(cell, state, r);
    if (!alone) return std::unexpected(alone.error());
    total += added_work(*alone);
  }
  return total;
}

}  // namespace

std::expected<schedule::PlanResult, model::Error> plan_nominal(const model::Cell& cell,
                                                               const schedule::PlanOptions& options) {
  return schedule::plan(cell, model::ExecutionState{}, options);
}

std::expected<Recovery, model::Error> recover(const model::Cell& cell, const model::ExecutionState& state,
                                              const std::vector<Handling>& handlings,
                                              const RecoverOptions& options) {
  if (handlings.empty()) return std::unexpected(invalid("no contingency given"));
  Recovery out;
  auto requests = requests_for(cell, handlings, out.notes);
  if (!requests) return std::unexpected(requests.error());
  // The state at detection: the failed nodes' running tasks are failed attempts, redone by the split.
  model::ExecutionState detected = state;
  for (const Handling& h : handlings) model::stop_failed_work(cell, detected, h.contingency);
  auto prepared = prepare(cell, detected, *requests);
  if (!prepared) return std::unexpected(prepared.error());
  out.notes.insert(out.notes.end(), prepared->notes.begin(), prepared->notes.end());
  if (auto applied = apply_procedures(*prepared, handlings, options.validate, out); !applied)
    return std::unexpected(applied.error());
  std::set<std::string> derived;  // the names of what prepare() added, before finish() drops the empty nodes
  for (const auto* list : {&prepared->parents, &prepared->undo, &prepared->redo})
    for (model::NodeId id : *list) derived.insert(prepared->cell.node(id).name);
  finish(*prepared);
  record_added_nodes(cell, *prepared, derived, out);
  out.derived_work_s = added_work(*prepared);
  auto separate = separate_derived_work(cell, detected, *requests);
  if (!separate) return std::unexpected(separate.error());
  out.separate_derived_work_s = *separate;

  auto plan = schedule::plan(prepared->cell, prepared->state, options.plan);
  if (!plan) return std::unexpected(plan.error());
  out.plan = std::move(*plan);
  out.nominal_makespan = options.nominal_makespan;
  if (out.nominal_makespan <= 0) {
    schedule::PlanOptions from_start = options.plan;
    from_start.given = nullptr;  // a given plan is for the recovered cell, not the original
    auto nominal = plan_nominal(cell, from_start);
    if (!nominal) return std::unexpected(nominal.error());
    out.nominal_makespan = nominal->schedule.makespan;
  }
  out.cell = std::move(prepared->cell);
  out.state = std::move(prepared->state);
  return out;
}

}  // namespace mend::contingency
