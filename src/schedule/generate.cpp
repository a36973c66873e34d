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

model::Cell generate_flexible_cell(const FlexibleOptions& options) {
  std::mt19937_64 rng(options.seed);
  auto uniform = [&](std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi)(rng); };
  auto real = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  model::Cell cell;
  cell.name = "flexible-" + std::to_string(options.seed);
  struct Kind {
    const char* name;
    model::AgentKind kind;
    double slowness;  // duration factor against the task's base
    double alone;     // weight when the task has one agent
  };
  constexpr std::array agents{Kind{"r1", model::AgentKind::robot, 1.0, 0.35}, Kind{"r2", model::AgentKind::robot, 1.25, 0.3},
                              Kind{"H1", model::AgentKind::human, 1.5, 0.2}, Kind{"m1", model::AgentKind::mobile, 1.15, 0.15}};
  for (const auto& a : agents) cell.add_agent({.name = a.name, .kind = a.kind});
  const model::AgentId human(2);

  std::size_t next_name = 0;
  auto name = [&](const char* prefix) { return prefix + std::to_string(next_name++); };
  auto add_task = [&](model::NodeId parent) {
    const model::NodeId id = cell.add_node(name("step"), model::NodeKind::atomic, parent);
    const double draw = real(0, 1);
    const std::size_t capable = draw < 0.40 ? 1 : draw < 0.50 ? 2 : draw < 0.95 ? 3 : 4;
    std::vector<std::size_t> order{0, 1, 2, 3};
    if (capable == 1) {
      std::discrete_distribution<std::size_t> pick{agents[0].alone, agents[1].alone, agents[2].alone, agents[3].alone};
      order = {pick(rng)};
    } else {
      std::shuffle(order.begin(), order.end(), rng);
      order.resize(capable);
      std::sort(order.begin(), order.end());
    }
    const double base = static_cast<double>(uniform(4, 20));
    for (auto a : order) {
      const double d = std::max(1.0, std::round(base * agents[a].slowness * real(0.8, 1.25)));
      cell.node(id).capabilities.push_back({model::AgentId(a), model::Duration::fixed(d), {}});
    }
  };

  // Stations in order; each runs two or three branches side by side, a branch being a chain of steps
  // where a step is a task or two tasks in either order.
  const model::NodeId root = cell.add_node("product", model::NodeKind::sequential, {});
  const std::size_t steps = std::max<std::size_t>(2, options.tasks) - 1;  // besides the human's task
  const std::size_t stations = std::max<std::size_t>(1, (steps + 6) / 12);
  for (std::size_t s = 0; s < stations; ++s) {
    const model::NodeId station = cell.add_node(name("station"), model::NodeKind::parallel, root);
    const std::size_t share = steps * (s + 1) / stations - steps * s / stations;
    const std::size_t branches = std::min<std::size_t>(share, uniform(2, 3));
    for (std::size_t b = 0; b < branches; ++b) {
      const model::NodeId chain = cell.add_node(name("branch"), model::NodeKind::sequential, station);
      if (s == stations / 2 && b == 0) {
        const model::NodeId inspect = cell.add_node(name("inspect"), model::NodeKind::atomic, chain);
        cell.node(inspect).capabilities.push_back({human, model::Duration::fixed(120), {}});
      }
      for (std::size_t left = share * (b + 1) / branches - share * b / branches; left > 0;) {
        if (left >= 2 && real(0, 1) < 0.2) {
          const model::NodeId any = cell.add_node(name("any"), model::NodeKind::independent, chain);
          add_task(any);
          add_task(any);
          left -= 2;
        } else {
          add_task(chain);
          --left;
        }
      }
    }
  }
  cell.reindex();
  return cell;
}

}  // namespace mend::schedule
