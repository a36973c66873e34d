#pragma once
// A scenario (docs/run.md): what happens to a cell while it runs, for `mend run` to simulate. Each event
// comes at a time on the cell clock: contingencies detected together (handled as one operation), with an
// optional expert instruction, or an agent coming back. Read by io (scenario_io.hpp); the executor plays it.
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mend::model {

struct ScenarioEvent {
  double at = 0;                           // seconds on the cell clock
  std::vector<Contingency> contingencies;  // detected together; `failed` empty = the agent's running task
  std::string instruction;                 // an expert's instruction for the recovery, if any
  std::string agent_back;                  // an agent that returns (ends its unavailability)
  SourceMark mark;
};

struct Scenario {
  std::string name;
  std::optional<std::uint64_t> seed;  // the run's seed unless the command line gives one
  std::vector<ScenarioEvent> events;  // in time order
};

}  // namespace mend::model
