#include <mend/schedule/generate.hpp>

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace mend::schedule {

model::Cell generate_cell(const GenerateOptions& options) {
  std::mt19937_64 rng(options.seed);
  auto uniform = [&](std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi)(rng); };
  model::Cell cell;
  cell.name = "generated-" + std::to_string(options.seed);
  const std::size_t agent_count = std::max<std::size_t>(1, options.agents);
  for (std::size_t a = 0; a < agent_count; ++a)
    cell.add_agent({.name = "a" + std::to_string(a), .kind = a % 3 == 2 ? model::AgentKind::human : model::AgentKind::robot});
  const int lo = std::max(0, options.min_duration);
  const int hi = std::max(lo, options.max_duration);
  std::vector<std::size_t> agent_order(agent_count);
  std::iota(agent_order.begin(), agent_order.end(), 0);

  std::size_t next_name = 0;
  auto name = [&] { return "n" + std::to_string(next_name++); };
  constexpr std::array kinds{model::NodeKind::sequential, model::NodeKind::parallel, model::NodeKind::independent};
  // Each pending entry: a parent and how many tasks its new subtree holds (iterative: no recursion depth).
  struct Pending {
    model::NodeId parent;
    std::size_t tasks;
  };
  std::vector<Pending> stack{{model::NodeId{}, std::max<std::size_t>(1, options.tasks)}};
  while (!stack.empty()) {
    const Pending item = stack.back();
    stack.pop_back();
    if (item.tasks == 1 && item.parent.valid()) {
      const model::NodeId id = cell.add_node(name(), model::NodeKind::atomic, item.parent);
      std::shuffle(agent_order.begin(), agent_order.end(), rng);
      const std::size_t capable = uniform(1, std::min(std::max<std::size_t>(1, options.max_capable), agent_count));
      const int base = static_cast<int>(uniform(static_cast<std::size_t>(lo), static_cast<std::size_t>(hi)));
      for (std::size_t c = 0; c < capable; ++c) {
        // Agents differ in speed around the task's base duration.
        const int d = std::clamp(base + static_cast<int>(uniform(0, 6)) - 3, lo, hi);
        cell.node(id).capabilities.push_back(
            {model::AgentId(agent_order[c]), model::Duration::fixed(static_cast<double>(d)), {}});
      }
      continue;
    }
    const model::NodeId id = cell.add_node(name(), kinds[uniform(0, kinds.size() - 1)], item.parent);
    const std::size_t children =
        item.tasks == 1 ? 1 : uniform(2, std::min(std::max<std::size_t>(2, options.max_children), item.tasks));
    // Split the tasks into `children` positive parts.
    std::vector<std::size_t> cuts;
    for (std::size_t c = 0; c + 1 < children; ++c) cuts.push_back(uniform(1, item.tasks - 1));
    std::sort(cuts.begin(), cuts.end());
    std::vector<std::size_t> sizes;
    std::size_t previous = 0;
    for (auto cut : cuts) {
      sizes.push_back(cut - previous);
      previous = cut;
    }
    sizes.push_back(item.tasks - previous);
    sizes.erase(std::remove(sizes.begin(), sizes.end(), 0), sizes.end());
    // Children are created in order when popped, so push them reversed.
    for (auto it = sizes.rbegin(); it != sizes.rend(); ++it) stack.push_back({id, *it});
  }
  cell.reindex();
  return cell;
}

}  // namespace mend::schedule
