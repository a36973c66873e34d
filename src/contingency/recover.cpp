#include <mend/contingency/recover.hpp>

#include <algorithm>
#include <set>

namespace mend::contingency {
namespace {

model::Error invalid(std::string message, std::string hint = {}) {
  model::Error e{std::move(message), {}, model::ErrorKind::invalid};
  if (!hint.empty()) e.details.error("contingency", e.message, {}, {}, std::move(hint));
  return e;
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
  std::vector<Request> requests;
  for (const Handling& h : handlings) {
    const auto& c = h.contingency;
    auto failed = cell.find_node(c.failed_node);
    if (!failed)
      return std::unexpected(invalid("contingency '" + c.name + "': failed node '" + c.failed_node +
                                         "' is not in the cell",
                                     "name the task or subtree where the contingency was detected"));
    Request r{.failed = *failed, .access = {}, .name = c.name.empty() ? c.failed_node : c.name};
    if (!c.part.empty()) {
      if (auto part = cell.find_part(c.part))
        r.access.push_back(*part);
      else
        out.notes.push_back("contingency '" + c.name + "': part '" + c.part +
                            "' is not a part of the cell, so no disassembly is derived for it");
    }
    requests.push_back(std::move(r));
  }

  auto prepared = prepare(cell, state, requests);
  if (!prepared) return std::unexpected(prepared.error());
  out.notes.insert(out.notes.end(), prepared->notes.begin(), prepared->notes.end());

  // Apply each procedure at its own recovery node, deepest repair first (the order of the nodes).
  std::vector<std::size_t> order(handlings.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto rank = [&](std::size_t i) {
    const auto& kids = prepared->cell.node(prepared->contingency_op).children;
    return std::find(kids.begin(), kids.end(), prepared->planning_nodes[i]) - kids.begin();
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
  std::set<std::string> before;  // the original cell's ids: everything else was added by this recovery
  for (const auto& n : cell.nodes) before.insert(n.name);
  for (std::size_t i : order) {
    procedure::ValidateOptions vo = options.validate;
    vo.planning_node = prepared->cell.node(prepared->planning_nodes[i]).name;
    auto applied = procedure::apply(handlings[i].procedure, prepared->cell, prepared->state, vo);
    if (!applied) {
      model::Error e = applied.error();
      e.message = "procedure '" + handlings[i].procedure.name + "' for contingency '" + handlings[i].contingency.name +
                  "' was rejected: " + e.message;
      return std::unexpected(e);
    }
    // apply() appends nodes, so the ids prepare() returned still name the same nodes.
    prepared->cell = std::move(applied->cell);
    prepared->state = std::move(applied->state);
    out.diffs.push_back(std::move(applied->diff));
    out.warnings.append(applied->warnings);
  }
  std::set<std::string> derived;
  for (const auto* list : {&prepared->parents, &prepared->undo, &prepared->redo})
    for (model::NodeId id : *list) derived.insert(prepared->cell.node(id).name);
  finish(*prepared);

  const model::Cell& result = prepared->cell;
  for (model::NodeId id : prepared->undo) out.undo.push_back(result.path(id));
  for (model::NodeId id : prepared->redo) out.redo.push_back(result.path(id));
  for (model::NodeId id : prepared->undone_originals) out.undone_originals.push_back(result.node(id).name);
  for (model::NodeId id : prepared->redone_originals) out.redone_originals.push_back(result.node(id).name);
  for (model::NodeId id : result.preorder()) {
    const model::Node& n = result.node(id);
    if (before.contains(n.name)) continue;
    const bool is_derived_task = derived.contains(n.name) && n.kind == model::NodeKind::atomic;
    if (n.kind != model::NodeKind::atomic)
      out.parents.push_back(result.path(id));
    else if (!is_derived_task)
      out.recovery.push_back(result.path(id));
  }
  out.derived_work_s = added_work(*prepared);
  for (const Request& r : requests) {
    auto alone = prepare(cell, state, r);
    if (!alone) return std::unexpected(alone.error());
    out.separate_derived_work_s += added_work(*alone);
  }

  auto plan = schedule::plan(result, prepared->state, options.plan);
  if (!plan) return std::unexpected(plan.error());
  out.plan = std::move(*plan);
  out.nominal_makespan = options.nominal_makespan;
  if (out.nominal_makespan <= 0) {
    auto nominal = plan_nominal(cell, options.plan);
    if (!nominal) return std::unexpected(nominal.error());
    out.nominal_makespan = nominal->schedule.makespan;
  }
  out.cell = std::move(prepared->cell);
  out.state = std::move(prepared->state);
  return out;
}

}  // namespace mend::contingency
