#pragma once
// The contingency manager's structural step (paper §IV-B, Fig. 3; docs/contingency.md): split the failed node's
// parent, derive the disassembly that a repair needs and the redo of what it undoes, and return the
// restructured cell and state with the planning node, where the procedure attaches.
//
// Shape of the result, at the failed node's old place (its parent keeps its kind and every other child):
//   contingency-<F>   sequential
//     <F>             the failed node: its history (done/running tasks; the failed attempt becomes history)
//     disassemble-<F> sequential: trip to the contingency cell, then inverse tasks in reverse completion order
//     handling-<F>    sequential: the planning node: the procedure's operations attach here
//     reassemble-<F>  sequential: trip back, then copies of the undone and failed tasks in their HTN structure
// Replacing F in place keeps every ordering the original HTN implied: siblings before F stay before the
// whole contingency operation, those after stay after (the authors' split moved F before earlier siblings).
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::contingency {

struct Request {
  model::NodeId failed;                // atomic or composite
  std::vector<model::PartId> access;   // parts the repair must reach (e.g. the defective part); may be empty
  std::string name;                    // names the planning node handling-<name> (default: the failed node's id)
};

struct Prepared {
  model::Cell cell;
  model::ExecutionState state;
  model::NodeId contingency_op;
  model::NodeId planning_node;  // handling-<F>: attach the procedure here; removed by finish() if left empty
  // With several requests: one planning node per request (same order as the requests); they run in the
  // order of depth, the repair of the part installed earliest first. planning_node is planning_nodes[0].
  std::vector<model::NodeId> planning_nodes;
  // Nodes this step added, by role (ids in `cell`).
  std::vector<model::NodeId> parents;
  std::vector<model::NodeId> undo;  // atomic disassembly tasks, including the trip to the contingency cell
  std::vector<model::NodeId> redo;  // atomic redo tasks, including the trip back
  // The original tasks (ids in `cell`) that were undone, in undo order, and those whose work is redone.
  std::vector<model::NodeId> undone_originals;
  std::vector<model::NodeId> redone_originals;
  std::vector<std::string> notes;  // why each derived task exists, for the user
};

// Precondition: cell is valid and state refers to its tasks. The failed node must not be the root.
std::expected<Prepared, model::Error> prepare(const model::Cell& cell, const model::ExecutionState& state,
                                              const Request& request);
// Several contingencies detected together, combined into one contingency operation at the place of the
// failed node latest in HTN order: the union of their disassembly (nothing undone or redone twice), the
// recoveries deepest first, one reassembly. Its recovery time never exceeds handling them one by one.
std::expected<Prepared, model::Error> prepare(const model::Cell& cell, const model::ExecutionState& state,
                                              const std::vector<Request>& requests);

// After the procedure has been applied at planning_node: drops composite nodes the step added that stayed
// empty (an empty recovery), so the cell validates.
void finish(Prepared& prepared);

// Seconds of work this step added (undo and redo tasks at their fastest agent): the derived part of the
// recovery time, comparable between combined and one-by-one handling.
[[nodiscard]] double added_work(const Prepared& prepared);

}  // namespace mend::contingency
