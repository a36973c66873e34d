#pragma once
// Who a step of an instruction is about: agents named by id ("arm_D1", "arm_D1 and arm_D2"), by role and
// place ("the human at station E", "the robot of station C", "the station K robot"), by kind ("the platform",
// "the mobile robot"), as the cell's repair technician ("the roaming technician", "the operator from the
// repair cell"), by what they do ("whoever fastens the seat", "the robot that places the seat"), several at
// once ("every robot at station D", "both robots at station G"), or as "it", "the other robot", "the same arm".
#include "instruction_words.hpp"

#include <mend/model/cell.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mend::generate::detail {

// What agent phrases are resolved against.
struct AgentScene {
  const model::Cell& cell;
  std::optional<model::AgentId> involved;  // the agent the contingency concerns
  std::optional<std::string> station;      // where the contingency happened
  std::optional<model::NodeId> failed;     // the failed node
  const std::set<std::string>& verbs;      // verbs for lemmas (the cell's task verbs)
};

struct AgentReading {
  std::vector<model::AgentId> agents;
  std::size_t used = 0;  // tokens the phrase took; 0 when no agent phrase starts there
  std::string error;     // set when the phrase names no agent of the cell, or several where it means one
  std::vector<std::string> notes;  // how a role was resolved
};

// Reads the agent phrase starting at token i. `previous` are the agents of the step before ("it", "they").
[[nodiscard]] AgentReading read_agents(const AgentScene& scene, const Tokens& t, std::size_t i,
                                       const std::vector<model::AgentId>& previous);

// The agents' ids, comma separated.
[[nodiscard]] std::string agent_names(const model::Cell& cell, const std::vector<model::AgentId>& agents);

}  // namespace mend::generate::detail
