#pragma once
// What a recovery needs read before it can start, named the way a user names it: the cell (and a rules
// file that adds parts, stations and disassembly rules to it), the execution state at detection (a state
// file, or a time on the nominal plan: a schedule file, or mend's own plan of the cell), the contingencies
// and the procedures that handle them.
#include <mend/contingency/recover.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/io/contingency_io.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/schedule/planner.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::usecase {

// The state at detection: a state file, or a time on the nominal plan.
struct Detection {
  std::string state_file;
  std::optional<double> at;
  std::string nominal_file;  // with `at`: the plan the state is read off; empty = mend plans the cell
};

struct DetectedState {
  model::ExecutionState state;
  double nominal_makespan = 0;  // of the plan the state was read off; 0 with a state file
};

// A usage error (kind `unreadable`) unless exactly one of a state file and a time is given, and a nominal
// plan only with a time.
[[nodiscard]] std::expected<void, model::Error> check(const Detection& detection);

// Reads the state file, or the state at `at` on the nominal plan (read from its file, or planned once from
// the start with `plan`).
[[nodiscard]] std::expected<DetectedState, model::Error> state_at_detection(const model::Cell& cell,
                                                                            const Detection& detection,
                                                                            const schedule::PlanOptions& plan);

// Pairs each contingency with its procedure: the one its `procedure` key names, else the one at its position.
// Errors (kind `unreadable`) name the procedure file and the contingency left without a procedure.
[[nodiscard]] std::expected<std::vector<contingency::Handling>, model::Error> pair_procedures(
    const std::vector<io::ContingencyEntry>& entries, const std::vector<procedure::Procedure>& procedures,
    const std::string& procedure_file);

struct RecoveryRequest {
  CellFiles cell;
  io::Compat compat = io::Compat::strict;
  std::string rules;  // optional
  Detection detection;
  std::string contingency_file;
  std::string procedure_file;  // "-" = standard input
  std::string procedure_syntax = "auto";
  schedule::PlanOptions plan;
};

// An input that could not be used, named (its file) so that every front end can say which one it was.
struct InputFailure {
  std::string input;
  model::Error error;
};

struct RecoveryInputs {
  model::Cell cell;  // with the rules applied
  model::ExecutionState state;
  std::vector<contingency::Handling> handlings;
  contingency::RecoverOptions options;  // the plan options, the validation the reading implies, the nominal makespan
};

// What a recovery needs before its procedures: the cell with its rules, the state at detection and the
// contingencies (for front ends that take the procedures from elsewhere, such as the repository).
struct DetectionInputs {
  model::Cell cell;  // with the rules applied
  model::ExecutionState state;
  std::vector<io::ContingencyEntry> contingencies;
  contingency::RecoverOptions options;  // the plan options, the validation the reading implies, the nominal makespan
};

// Read and checked in order: the detection (usage), the cell, the rules, the state at detection, the
// contingencies; the contingencies then stop their failed nodes' running tasks (model/detection.hpp). The
// request's procedure file is not read.
[[nodiscard]] std::expected<DetectionInputs, InputFailure> read_detection_inputs(const RecoveryRequest& request);

// Everything contingency::recover needs: read_detection_inputs, then the procedures and their pairing.
[[nodiscard]] std::expected<RecoveryInputs, InputFailure> read_recovery_inputs(const RecoveryRequest& request);

}  // namespace mend::usecase
