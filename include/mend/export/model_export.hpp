#pragma once
// Writes a cell's scheduling problem (docs/semantics.md) as a model for other solvers, so users can compare:
// MiniZinc (a span/interval formulation: per-agent cumulative over optional assignments, one span per
// composite node for sequential order, leaf-pair disjunctions for independent nodes) and CPLEX-LP text
// (a MILP with big-M disjunctions, readable by CBC, GLPK, HiGHS, SCIP...). Both minimise the makespan
// of a cell planned from the start (no execution state).
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <string>

namespace mend::exporter {

enum class ModelFormat { minizinc, lp };

struct ExportedModel {
  std::string text;
  double time_unit_s = 1;  // MiniZinc times are integers in this unit (the coarsest exact one of 1 .. 0.001 s)
};

// Error (naming the node path) when a task has no capable agent with a duration, or when durations need a
// finer unit than 1 ms.
[[nodiscard]] std::expected<ExportedModel, model::Error> export_model(const model::Cell& cell, ModelFormat format);

}  // namespace mend::exporter
