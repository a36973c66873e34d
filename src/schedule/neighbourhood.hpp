#pragma once
// Large-neighbourhood search around a schedule: which tasks to free. The planner re-builds the freed
// tasks (new agents, new places in the order) around the others, which keep their agents and order.
#include "decoder.hpp"

#include <random>
#include <vector>

namespace mend::schedule::detail {

enum class Neighbourhood {
  time_window,  // the tasks that start inside a window of 5 to 20 % of the makespan
  agent,        // a run of up to 40 consecutive tasks of one agent
  product,      // every task of one child of the HTN root (a product of a multi-product cell)
  critical,     // a stretch of up to 30 tasks of a critical chain: from the last task back, each
                // task's predecessor or agent neighbour that ends exactly when it starts
};

class Neighbourhoods {
 public:
  Neighbourhoods(const model::Cell& cell, const Problem& problem);
  // Marks the freed tasks of `around` in `freed` (resized to the jobs); false when the neighbourhood
  // frees nothing (e.g. product on a cell with one product).
  bool choose(Neighbourhood kind, const Decoded& around, std::mt19937_64& rng, std::vector<bool>& freed) const;
  [[nodiscard]] bool has_products() const { return parts_ > 1; }

 private:
  const Problem& p_;
  std::vector<std::uint32_t> part_;  // per job: which child of the root holds it
  std::uint32_t parts_ = 0;
};

}  // namespace mend::schedule::detail
