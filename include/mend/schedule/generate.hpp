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

}  // namespace mend::schedule
