#include <mend/schedule/products.hpp>

#include <string>

namespace mend::schedule {

std::expected<model::Cell, model::Error> replicate_products(const model::Cell& cell, int n) {
  auto fail = [](std::string message, std::string hint) {
    model::Error error;
    error.message = message + " (" + hint + ")";
    error.details.error("products", std::move(message), {}, {}, std::move(hint));
    return std::unexpected(std::move(error));
  };
  if (n < 1) return fail("the number of products is " + std::to_string(n), "give --products 1 or more");
  if (!cell.root.valid()) return fail("the cell has no HTN root", "add a root node before replicating it");
  const auto order = cell.preorder();
  const auto atomic = cell.atomic_tasks().size();
  constexpr std::size_t max_tasks = 100000;
  if (atomic * static_cast<std::size_t>(n) > max_tasks)
    return fail(std::to_string(n) + " products of " + std::to_string(atomic) + " tasks exceed " +
                    std::to_string(max_tasks) + " tasks",
                "plan fewer products at a time");

  model::Cell out;
  out.name = cell.name;
  out.agents = cell.agents;
  out.parts = cell.parts;
  out.stations = cell.stations;
  out.disassembly = cell.disassembly;
  const model::NodeId root = out.add_node("Multi_Product_Assembly", model::NodeKind::parallel, {});
  // copies[k][old node] = node of product k+1
  std::vector<std::vector<model::NodeId>> copies(static_cast<std::size_t>(n),
                                                 std::vector<model::NodeId>(cell.nodes.size()));
  for (int k = 0; k < n; ++k) {
    const std::string prefix = "p" + std::to_string(k + 1) + "_";
    auto& map = copies[static_cast<std::size_t>(k)];
    for (auto id : order) {  // pre-order: a parent is copied before its children, in sibling order
      const model::Node& node = cell.node(id);
      const model::NodeId parent = id == cell.root ? root : map[node.parent.index()];
      const model::NodeId copy = out.add_node(prefix + node.name, node.kind, parent);
      model::Node& c = out.node(copy);
      c.capabilities = node.capabilities;
      c.parts = node.parts;
      c.mark = node.mark;
      map[id.index()] = copy;
    }
    for (const auto& precedence : cell.precedences)
      if (precedence.before.valid() && precedence.after.valid())
        out.precedences.push_back({map[precedence.before.index()], map[precedence.after.index()]});
  }
  // First in, first out per sub-task: product k's atomic children of a parent before product k+1's.
  for (auto id : order) {
    const model::Node& node = cell.node(id);
    std::vector<model::NodeId> leaves;
    for (auto child : node.children)
      if (cell.node(child).kind == model::NodeKind::atomic) leaves.push_back(child);
    if (leaves.empty()) continue;
    for (std::size_t k = 0; k + 1 < copies.size(); ++k)
      for (auto before : leaves)
        for (auto after : leaves) out.precedences.push_back({copies[k][before.index()], copies[k + 1][after.index()]});
  }
  out.reindex();
  return out;
}

}  // namespace mend::schedule
