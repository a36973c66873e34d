#pragma once
// Seeded random cells for benchmarks and tests: an HTN of every node kind over several agents,
// each task capable on one or more agents with agent-specific whole-second durations.
#include <mend/model/cell.hpp>

#include <cstddef>
#include <cstdint>

namespace mend::schedule {

struct GenerateOptions {
  std::size_t tasks = 100;      // atomic tasks (>= 1)
  std::size_t agents = 10;      // >= 1
  std::size_t max_capable = 3;  // capable agents per task: 1..max_capable
  std::size_t max_children = 6; // children per composite node: 2..max_children
  int min_duration = 1;         // seconds, whole
  int max_duration = 20;
  std::uint64_t seed = 1;
};

// The same options give the same cell. Node names: n<index>; agents: a<index>.
[[nodiscard]] model::Cell generate_cell(const GenerateOptions& options);

// The flexible profile: one product of a line where most tasks can go to two or three agents with
// agent-specific durations (40 % one agent, 10 % two, 45 % three, 5 % all four), a deep sequential
// structure (stations in order, each two or three chains of steps side by side, some steps two tasks
// in either order), and one
// fixed 120 s task per product for the human. Agents: r1, r2 (robots), H1 (human), m1 (mobile platform).
// Several products: replicate_products on the result (products.hpp).
struct FlexibleOptions {
  std::size_t tasks = 40;  // atomic tasks of the product, the human's 120 s task included (>= 2)
  std::uint64_t seed = 1;
};
[[nodiscard]] model::Cell generate_flexible_cell(const FlexibleOptions& options);

}  // namespace mend::schedule
