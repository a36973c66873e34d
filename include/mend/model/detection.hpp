#pragma once
// The state a contingency is handled from (docs/contingency.md, "The state at detection"): a contingency stops
// the work of its failed node, so the failed node's tasks still running when it is detected are failed
// attempts, ended then. The contingency manager redoes them (a copy redo-<id>), and an agent model a procedure
// gives such a task goes to that copy. Every front end (mend run, propose, instruct, recover, the console) and
// contingency::recover take the state through this one rule.
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>
#include <mend/model/state.hpp>

#include <vector>

namespace mend::model {

// Marks the failed node's running tasks as failed attempts ending at `state.now`; returns them, in HTN order.
// A contingency without a failed node, or one the cell does not have, stops nothing. Applying it twice
// changes nothing more.
std::vector<NodeId> stop_failed_work(const Cell& cell, ExecutionState& state, const Contingency& contingency);

}  // namespace mend::model
