#include <mend/contingency/prepare.hpp>
#include <mend/model/id_text.hpp>

#include <mend/model/number.hpp>

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace mend::contingency {
namespace {

using model::Cell;
using model::NodeId;
using model::NodeKind;
using model::TaskStatus;

std::string fresh_name(const Cell& cell, const std::string& base) {
  if (!cell.find_node(base)) return base;
  for (int n = 2;; ++n) {
    std::string candidate = base + "#" + std::to_string(n);
    if (!cell.find_node(candidate)) return candidate;
  }
}

// The bound of the search for work done after an installation step: the rules' named node, or by
// default the subassembly the step belongs to (the installation task's grandparent).
NodeId scope_of(const Cell& cell, NodeId installer) {
  if (cell.disassembly && cell.disassembly->scope && *cell.disassembly->scope != "subassembly")
    if (auto named = cell.find_node(*cell.disassembly->scope); named && cell.is_under(installer, *named))
      return *named;
  NodeId step = cell.node(installer).parent;
  if (!step.valid()) return installer;
  NodeId sub = cell.node(step).parent;
  return sub.valid() ? sub : step;
}

std::vector<NodeId> installers_of(const Cell& cell, model::PartId part) {
  std::vector<NodeId> out;
  for (NodeId t : cell.atomic_tasks())
    if (std::find(cell.node(t).parts.begin(), cell.node(t).parts.end(), part) != cell.node(t).parts.end())
      out.push_back(t);
  return out;
}

double history_duration(const Cell& cell, const model::ExecutionState& state, NodeId task) {
  auto it = state.tasks.find(task);
  if (it != state.tasks.end() && it->second.agent.valid())
    if (const auto* c = cell.capability(task, it->second.agent); c && c->duration) return c->duration->mean();
  if (it != state.tasks.end() && it->second.start && it->second.end) return *it->second.end - *it->second.start;
  return cell.node(task).fastest_duration().value_or(0);
}

// "stationG_fasten_upper_cover1" with {fasten: unfasten} -> "stationG_unfasten_upper_cover1".
// Returns nullopt when the verb's inverse is empty (the step needs no undo task of its own, e.g. a pick).
struct Inverse {
  std::optional<std::string> name;
  bool verb_found = false;
};
Inverse invert_name(const Cell& cell, const std::string& name) {
  if (!cell.disassembly) return {name, false};
  for (const auto& word : model::id_words(name)) {
    for (const auto& [verb, inverse] : cell.disassembly->inverse_verbs) {
      if (word.text == verb) {
        if (inverse.empty()) return {std::nullopt, true};
        return {name.substr(0, word.offset) + inverse + name.substr(word.offset + word.text.size()), true};
      }
    }
  }
  return {name, false};
}

// Detaches nodes from their parents; composite parents left empty go too (never `keep`).
void detach(Cell& cell, const std::vector<NodeId>& nodes, NodeId keep) {
  for (NodeId n : nodes) {
    NodeId at = n;
    while (at.valid() && at != keep) {
      NodeId parent = cell.node(at).parent;
      if (!parent.valid()) break;
      auto& siblings = cell.node(parent).children;
      siblings.erase(std::remove(siblings.begin(), siblings.end(), at), siblings.end());
      cell.node(at).parent = NodeId{};
      if (!siblings.empty() || parent == keep) break;
      at = parent;
    }
  }
}

// Rebuilds the cell with only the nodes reachable from the root; remaps ids in the state and the result.
void compact(Prepared& p) {
  Cell& cell = p.cell;
  std::vector<NodeId> order = cell.preorder();
  std::vector<NodeId> remap(cell.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) remap[order[i].index()] = NodeId(i);
  auto map = [&](NodeId id) { return id.valid() ? remap[id.index()] : id; };
  std::vector<model::Node> nodes;
  nodes.reserve(order.size());
  for (NodeId old : order) {
    model::Node n = cell.node(old);
    n.parent = map(n.parent);
    for (auto& c : n.children) c = map(c);
    nodes.push_back(std::move(n));
  }
  cell.nodes = std::move(nodes);
  cell.root = map(cell.root);
  std::vector<model::Precedence> kept;
  for (auto pr : cell.precedences) {
    pr.before = map(pr.before);
    pr.after = map(pr.after);
    if (pr.before.valid() && pr.after.valid()) kept.push_back(pr);
  }
  cell.precedences = std::move(kept);
  cell.reindex();
  std::map<NodeId, model::TaskProgress> tasks;
  for (const auto& [id, progress] : p.state.tasks)
    if (NodeId m = map(id); m.valid()) tasks.emplace(m, progress);
  p.state.tasks = std::move(tasks);
  auto remap_all = [&](std::vector<NodeId>& v) {
    for (auto& id : v) id = map(id);
    v.erase(std::remove_if(v.begin(), v.end(), [](NodeId id) { return !id.valid(); }), v.end());
  };
  p.contingency_op = map(p.contingency_op);
  p.planning_node = map(p.planning_node);
  for (auto& id : p.planning_nodes) id = map(id);  // stays aligned with the requests; invalid once removed
  remap_all(p.parents);
  remap_all(p.undo);
  remap_all(p.redo);
  remap_all(p.undone_originals);
  remap_all(p.redone_originals);
}

struct Builder {
  Prepared& p;
  Cell& cell() { return p.cell; }

  NodeId composite(const std::string& base, NodeKind kind, NodeId parent) {
    NodeId id = cell().add_node(fresh_name(cell(), base), kind, parent);
    p.parents.push_back(id);
    return id;
  }
  NodeId task(const std::string& base, NodeId parent, model::AgentId agent, double duration) {
    NodeId id = cell().add_node(fresh_name(cell(), base), NodeKind::atomic, parent);
    cell().node(id).capabilities.push_back({agent, model::Duration::fixed(duration), {}});
    return id;
  }
  // Copies `source`'s subtree under `parent`, keeping only the atomic tasks in `keep` (and their structure).
  void copy_pruned(NodeId source, NodeId parent, const std::unordered_set<NodeId>& keep) {
    const model::Node original = cell().node(source);
    if (original.kind == NodeKind::atomic) {
      if (!keep.contains(source)) return;
      NodeId id = cell().add_node(fresh_name(cell(), "redo-" + original.name), NodeKind::atomic, parent);
      cell().node(id).capabilities = original.capabilities;
      cell().node(id).parts = original.parts;
      p.redo.push_back(id);
      p.redone_originals.push_back(source);
      return;
    }
    if (source == p.contingency_op) {  // the split's own node: only its failed node is original work
      copy_pruned(original.children.front(), parent, keep);
      return;
    }
    bool any = false;
    for (NodeId t : cell().atomic_tasks(source)) any = any || keep.contains(t);
    if (!any) return;
    NodeId id = cell().add_node(fresh_name(cell(), "redo-" + original.name), original.kind, parent);
    p.parents.push_back(id);
    for (NodeId child : original.children) copy_pruned(child, id, keep);
  }
};

std::optional<model::AgentId> first_mobile(const Cell& cell) {
  for (std::size_t i = 0; i < cell.agents.size(); ++i)
    if (cell.agents[i].kind == model::AgentKind::mobile) return model::AgentId(i);
  return std::nullopt;
}

const model::Station* contingency_station(const Cell& cell) {
  for (const auto& s : cell.stations)
    if (s.contingency) return &s;
  return nullptr;
}

double transfer_duration(const Cell& cell, model::AgentId mobile, std::vector<std::string>& notes) {
  if (cell.disassembly && cell.disassembly->transfer_duration) return *cell.disassembly->transfer_duration;
  double longest = 0;
  for (NodeId t : cell.atomic_tasks())
    if (const auto* c = cell.capability(t, mobile); c && c->duration) longest = std::max(longest, c->duration->mean());
  notes.push_back("no disassembly.transfer_duration in the cell: the trip takes the mobile platform's longest task, " +
                  model::format_number(longest) + " s");
  return longest;
}

model::Error invalid(std::string message) { return {std::move(message), {}, model::ErrorKind::invalid}; }

// Every request names a node of the cell below the root (the root has no parent to split).
std::expected<void, model::Error> check_requests(const Cell& cell, const std::vector<Request>& requests) {
  if (requests.empty()) return std::unexpected(invalid("no contingency to prepare"));
  for (const Request& request : requests) {
    if (!request.failed.valid() || request.failed.index() >= cell.nodes.size())
      return std::unexpected(invalid("the failed node is not in the cell"));
    if (!cell.node(request.failed).parent.valid())
      return std::unexpected(invalid("the failed node '" + cell.node(request.failed).name +
                                     "' is the HTN root, which has no parent to split; name the subtree or task "
                                     "that failed"));
  }
  return {};
}

// Position of each node in the HTN's pre-order: "earlier in HTN order".
using Ranks = std::unordered_map<NodeId, std::size_t>;
Ranks ranks(const Cell& cell) {
  Ranks rank;
  std::vector<NodeId> pre = cell.preorder();
  for (std::size_t i = 0; i < pre.size(); ++i) rank[pre[i]] = i;
  return rank;
}

// The combined operation sits where the work front is: the failed node latest in HTN order.
NodeId latest_failed(const std::vector<Request>& requests, const Ranks& rank) {
  NodeId failed = requests.front().failed;
  for (const Request& r : requests)
    if (rank.at(r.failed) > rank.at(failed)) failed = r.failed;
  return failed;
}

struct Undo {
  std::set<NodeId> tasks;          // done tasks to undo; a set, so work two repairs need undone is undone once
  std::vector<std::size_t> depth;  // per request: HTN rank of the earliest installation it must reach
};

// Work to undo: done tasks bound after the installation of each part to reach (within its scope), and the
// parts covering it (by the cell's access rules) with what was done after them.
Undo work_to_undo(const Cell& cell, const model::ExecutionState& state, const std::vector<Request>& requests,
                  const Ranks& rank) {
  Undo undo;
  auto add_after = [&](NodeId installer) {
    NodeId scope = scope_of(cell, installer);
    for (NodeId y : cell.atomic_tasks(scope))
      if (state.status(y) == TaskStatus::done && cell.precedes(installer, y)) undo.tasks.insert(y);
  };
  undo.depth.resize(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    undo.depth[i] = rank.at(requests[i].failed);
    for (model::PartId part : requests[i].access) {
      // The cell's access rules say what covers the part; without one, what was done after its installation.
      bool ruled = false;
      if (cell.disassembly)
        for (const auto& rule : cell.disassembly->access) {
          if (rule.part != part) continue;
          ruled = true;
          for (model::PartId cover : rule.covered_by)
            for (NodeId x : installers_of(cell, cover)) {
              if (state.status(x) == TaskStatus::done) undo.tasks.insert(x);
              add_after(x);
            }
        }
      for (NodeId x : installers_of(cell, part)) {
        if (!ruled) add_after(x);
        undo.depth[i] = std::min(undo.depth[i], rank.at(x));
      }
    }
  }
  return undo;
}

// The undo runs backwards: latest completed first.
std::vector<NodeId> undo_order(const std::set<NodeId>& tasks, const model::ExecutionState& state, const Ranks& rank) {
  std::vector<NodeId> order(tasks.begin(), tasks.end());
  std::sort(order.begin(), order.end(), [&](NodeId a, NodeId b) {
    double ea = state.tasks.at(a).end.value_or(0), eb = state.tasks.at(b).end.value_or(0);
    return ea != eb ? ea > eb : rank.at(a) > rank.at(b);
  });
  return order;
}

struct Redo {
  std::unordered_set<NodeId> tasks;
  std::vector<NodeId> moved_pending;  // pending tasks that move into the redo copy and leave their old place
  NodeId root;                        // the subtree the redo copy is pruned from
};

// Work to redo: everything undone, the failed subtrees' failed and pending tasks, and pending tasks that sit
// after the undone work in the same subtree (they would otherwise be done before the repair).
Redo work_to_redo(const Cell& cell, const model::ExecutionState& state, const std::vector<Request>& requests,
                  const std::set<NodeId>& undone) {
  Redo redo{.tasks = {undone.begin(), undone.end()}};
  std::vector<NodeId> span(undone.begin(), undone.end());
  for (const Request& r : requests) {
    span.push_back(r.failed);
    for (NodeId t : cell.atomic_tasks(r.failed)) {
      TaskStatus s = state.status(t);
      if (s == TaskStatus::failed || s == TaskStatus::pending) redo.tasks.insert(t);
      if (s == TaskStatus::pending) redo.moved_pending.push_back(t);
    }
  }
  redo.root = cell.lowest_common_ancestor(span);
  auto in_a_failed_node = [&](NodeId t) {
    return std::any_of(requests.begin(), requests.end(), [&](const Request& r) { return cell.is_under(t, r.failed); });
  };
  if (!undone.empty()) {
    bool after_first = false;
    for (NodeId t : cell.atomic_tasks(redo.root)) {
      after_first = after_first || undone.contains(t);
      if (after_first && state.status(t) == TaskStatus::pending && !in_a_failed_node(t)) {
        redo.tasks.insert(t);
        redo.moved_pending.push_back(t);
      }
    }
  }
  return redo;
}

// The split: the contingency operation takes the failed node's place in its parent, the failed node its first
// child.
void split(Prepared& p, Builder& build, NodeId failed) {
  Cell& cell = p.cell;
  const NodeId parent = cell.node(failed).parent;
  p.contingency_op = build.composite("contingency-" + cell.node(failed).name, NodeKind::sequential, NodeId{});
  auto& kids = cell.node(parent).children;
  *std::find(kids.begin(), kids.end(), failed) = p.contingency_op;
  cell.node(p.contingency_op).parent = parent;
  cell.node(p.contingency_op).children.push_back(failed);
  cell.node(failed).parent = p.contingency_op;
}

// Trips between the station and the contingency cell exist when there is undo work, a contingency station and
// a mobile agent to make them.
struct Trips {
  const model::Station* station = nullptr;
  std::optional<model::AgentId> mobile;
  double duration = 0;
};
Trips trips(Prepared& p, bool undo_work) {
  Trips t{contingency_station(p.cell), first_mobile(p.cell), 0};
  if (!undo_work || !t.station || !t.mobile) return {};
  t.duration = transfer_duration(p.cell, *t.mobile, p.notes);
  return t;
}

// disassemble-<F>: the trip to the contingency cell, then an inverse task for each undone task.
void add_disassembly(Prepared& p, Builder& build, const std::string& failed_name, const std::vector<NodeId>& order,
                     const Trips& trip) {
  if (order.empty()) return;
  Cell& cell = p.cell;
  NodeId undo_node = build.composite("disassemble-" + failed_name, NodeKind::sequential, p.contingency_op);
  if (trip.station)
    p.undo.push_back(build.task("undo-transfer_to_" + trip.station->name, undo_node, *trip.mobile, trip.duration));
  const double factor = cell.disassembly ? cell.disassembly->duration_factor : 1.0;
  for (NodeId y : order) {
    const std::string original = cell.node(y).name;
    Inverse inv = invert_name(cell, original);
    p.undone_originals.push_back(y);
    if (!inv.name) {
      p.notes.push_back("'" + original + "' needs no undo task of its own (its verb's inverse is empty)");
      continue;
    }
    if (!inv.verb_found) p.notes.push_back("'" + original + "' has no verb with an inverse in the rules");
    model::AgentId agent = cell.disassembly && cell.disassembly->agent ? *cell.disassembly->agent
                                                                        : p.state.tasks.at(y).agent;
    if (!agent.valid()) agent = cell.node(y).capabilities.front().agent;
    p.undo.push_back(build.task("undo-" + *inv.name, undo_node, agent, factor * history_duration(cell, p.state, y)));
  }
}

// handling-<name>: one planning node per contingency, deepest repair first.
void add_recovery_nodes(Prepared& p, Builder& build, const Cell& input, const std::vector<Request>& requests,
                        const std::vector<std::size_t>& depth) {
  std::vector<std::size_t> order(requests.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  p.planning_nodes.resize(requests.size());
  for (std::size_t i : order) {
    const std::string label = requests[i].name.empty() ? input.node(requests[i].failed).name : requests[i].name;
    p.planning_nodes[i] = build.composite("handling-" + label, NodeKind::sequential, p.contingency_op);
  }
}

// reassemble-<F>: the trip back, then copies of the redone tasks in their HTN structure.
void add_reassembly(Prepared& p, Builder& build, const std::string& failed_name, const Redo& redo,
                    const Trips& trip) {
  if (redo.tasks.empty()) return;
  NodeId redo_node = build.composite("reassemble-" + failed_name, NodeKind::sequential, p.contingency_op);
  if (trip.station)
    p.redo.push_back(build.task("redo-transfer_from_" + trip.station->name, redo_node, *trip.mobile, trip.duration));
  build.copy_pruned(redo.root, redo_node, redo.tasks);
}

// The failed attempts become history (done at their end); a failed task without a recorded attempt leaves its
// place like the pending work that moved into the redo copy.
void record_failed_attempts(Prepared& p, const std::vector<Request>& requests, std::vector<NodeId>& leaving) {
  for (const Request& r : requests) {
    for (NodeId t : p.cell.atomic_tasks(r.failed)) {
      auto it = p.state.tasks.find(t);
      if (it == p.state.tasks.end() || it->second.status != TaskStatus::failed) continue;
      if (it->second.start && it->second.agent.valid()) {
        it->second.status = TaskStatus::done;
        if (!it->second.end) it->second.end = std::max(p.state.now, *it->second.start);
      } else {
        leaving.push_back(t);
        p.state.tasks.erase(it);
      }
    }
  }
}

}  // namespace

std::expected<Prepared, model::Error> prepare(const Cell& input, const model::ExecutionState& state,
                                              const Request& request) {
  return prepare(input, state, std::vector<Request>{request});
}

std::expected<Prepared, model::Error> prepare(const Cell& input, const model::ExecutionState& state,
                                              const std::vector<Request>& requests) {
  if (auto usable = check_requests(input, requests); !usable) return std::unexpected(usable.error());
  Prepared p{.cell = input, .state = state};
  const Ranks rank = ranks(p.cell);
  const NodeId failed = latest_failed(requests, rank);
  const Undo undo = work_to_undo(p.cell, state, requests, rank);
  const Redo redo = work_to_redo(p.cell, state, requests, undo.tasks);
  Builder build{p};
  split(p, build, failed);
  const Trips trip = trips(p, !undo.tasks.empty());
  add_disassembly(p, build, input.node(failed).name, undo_order(undo.tasks, state, rank), trip);
  add_recovery_nodes(p, build, input, requests, undo.depth);
  add_reassembly(p, build, input.node(failed).name, redo, trip);
  std::vector<NodeId> leaving = redo.moved_pending;
  record_failed_attempts(p, requests, leaving);
  detach(p.cell, leaving, p.contingency_op);
  compact(p);
  p.planning_node = p.planning_nodes.front();
  return p;
}

double added_work(const Prepared& prepared) {
  double total = 0;
  for (const auto* list : {&prepared.undo, &prepared.redo})
    for (NodeId t : *list) {
      total += prepared.cell.node(t).fastest_duration().value_or(0);
    }
  return total;
}

void finish(Prepared& prepared) {
  Cell& cell = prepared.cell;
  prepared.planning_node = prepared.planning_nodes.empty() ? NodeId{} : prepared.planning_nodes.front();
  std::vector<NodeId> empty;
  for (NodeId id : prepared.parents)
    if (cell.node(id).kind != NodeKind::atomic && cell.node(id).children.empty()) empty.push_back(id);
  if (empty.empty()) return;
  detach(cell, empty, prepared.contingency_op);
  compact(prepared);
}

}  // namespace mend::contingency
