#pragma once
// Counts that describe a cell at a glance (what `mend show` prints under the tree): nodes by kind,
// agents by kind, parts, stations, and the total work.
#include <mend/model/cell.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace mend::model {

struct Summary {
  std::size_t nodes = 0;  // reachable from the root
  std::size_t atomic = 0;
  std::size_t sequential = 0;
  std::size_t parallel = 0;
  std::size_t independent = 0;
  std::size_t agents = 0;
  std::size_t humans = 0;
  std::size_t robots = 0;
  std::size_t mobiles = 0;
  std::size_t unavailable_agents = 0;
  std::size_t parts = 0;
  std::size_t stations = 0;
  std::size_t contingency_stations = 0;
  std::size_t multi_agent_tasks = 0;    // atomic tasks with more than one capable agent
  std::size_t random_durations = 0;     // capabilities whose duration is a distribution
  std::size_t tasks_without_duration = 0;  // atomic tasks where no capable agent has a duration
  // Sum over atomic tasks of the fastest capable agent's mean duration: the work the cell must do at least.
  double duration_sum = 0;
  // Precedence-only critical path, seconds. The model does not compute it (that is the schedule module's
  // job, schedule/bounds.hpp); callers that have it fill it in so the line below can print it.
  std::optional<double> critical_path;

  [[nodiscard]] std::size_t internal() const { return sequential + parallel + independent; }
};

[[nodiscard]] Summary summarize(const Cell& cell);

// One line: "148 nodes: 94 atomic, 54 internal (42 sequential, 6 parallel, 6 independent); 24 agents: ...".
[[nodiscard]] std::string summary_line(const Summary& summary);

}  // namespace mend::model
