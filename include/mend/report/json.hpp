#pragma once
// The JSON of every result mend reports, one serialiser for every front end (the command line's --json,
// the executor's trace, the server's API): diagnostics and failures, a validation, a cell's summary and
// tree, a conversion, a checked schedule, a plan, a procedure check, an extraction, an applied procedure's
// diff, a recovery. Every result object carries `ok` and a `diagnostics` array of one shape; front ends
// add their own fields (the command line adds `exit_code`).
#include <mend/contingency/recover.hpp>
#include <mend/execute/executor.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/model/summary.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/procedure/extract.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/planner.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string_view>
#include <string>
#include <vector>

namespace mend::report {

using Json = nlohmann::ordered_json;  // fields stay in the order written: ok and the verdict first

// Serialises for output; bytes that are not UTF-8 (names from a malformed file) become U+FFFD instead of
// throwing.
[[nodiscard]] std::string dump(const Json& value);

// {severity, code, message, file?, line?, column?, node_path?, hint?}: fields without a value are left out.
[[nodiscard]] Json diagnostic(const model::Diagnostic& diagnostic);
[[nodiscard]] Json diagnostics(const model::Diagnostics& diagnostics);

// A request that failed, the one error body of the command line (`--json`, which adds `exit_code`) and of the
// console's API: {ok: false, error: {kind, message, where?, fix?}, diagnostics}. `kind` is a stable key (a
// library error's kind: invalid, unreadable, unwritable; a front end's own: usage, unauthorized, forbidden,
// not-found, conflict, too-large, ...); `where` names what the failure concerns (a file, an option, a part of
// a request); `fix` says what to do; `diagnostics` holds each problem with its place.
struct Failure {
  std::string kind;
  std::string message;
  std::string where;
  std::string fix;
  model::Diagnostics details;
};
[[nodiscard]] Json failure(const Failure& failure);
// A library error: its kind and message, its details as the diagnostics.
[[nodiscard]] Json failure(const std::string& where, const model::Error& error, const std::string& fix = {});
[[nodiscard]] std::string_view error_kind(model::ErrorKind kind);  // "invalid", "unreadable", "unwritable"

// One cell checked: {cell, ok, errors, warnings, diagnostics}.
[[nodiscard]] Json validation(const std::string& cell, const model::Diagnostics& found);

// What a node is in a cell that recovered: an original task, a failed one, or added by a recovery (a derived
// undo or redo task, or a procedure's node), so that clients need not guess from names.
// (the executor's roles, as it reports a recovery's nodes to live runs: one enum, one to_string)
using NodeRole = execute::NodeRole;
using NodeRoles = execute::NodeRoles;  // a node not listed is original, or failed when the state shown says so
using execute::node_roles;

// How much of a cell to serialise: the tree down to max_depth (-1 = all; a composite below it has
// `truncated: true` and no children), each task's status with a state, each node's role with roles.
struct CellView {
  bool tree = true;
  int max_depth = -1;
  const model::ExecutionState* state = nullptr;
  const NodeRoles* roles = nullptr;
};
// The cell, one shape for every front end: {name, agents: [{id, kind, state, station?}], tree?, state?}. The
// tree is the HTN itself, each node {id, path, kind, role?, line?, then children: [node] (composites) or
// capable: [{agent, duration?}], parts?, status?, status_text? (atomic tasks)}; `state` is {now, tasks,
// unavailable: [{agent, from, until?}]}. Built without recursion; its depth is the cell's, which readers bound.
[[nodiscard]] Json cell(const model::Cell& cell, const CellView& view = {});
// A cell shown (`mend show`): {cell: its label, ok, summary, name, agents, tree?, state?, diagnostics}.
[[nodiscard]] Json cell(const std::string& label, const model::Cell& cell, const model::Summary& summary,
                        const model::Diagnostics& warnings, const CellView& view = {});
[[nodiscard]] Json summary(const model::Summary& summary);

// A conversion: {cell, ok, to, written: [files], diagnostics}.
[[nodiscard]] Json conversion(const std::string& cell, const std::string& to, const std::vector<std::string>& written,
                              const model::Diagnostics& warnings);

// A schedule file judged by the checker: {cell, schedule, ok, format, tasks, blocked, makespan, errors,
// diagnostics}.
[[nodiscard]] Json schedule_check(const std::string& cell, const std::string& schedule_file,
                                  const io::LoadedSchedule& file, const model::Diagnostics& found);

// A schedule has one shape, mend's schedule document (io::schedule_document, docs/schedule-format.md), for
// files, `--json` and the API alike. A plan is that document with its facts (search statistics, bounds,
// seed, products, checker errors), `ok` and the checker's diagnostics.
struct PlanReport {
  const schedule::PlanResult& result;
  const schedule::Bounds& bounds;
  const model::ExecutionState& state;
  const model::Diagnostics& checked;  // the independent checker's findings
  std::uint64_t seed = 1;
  int products = 0;
  bool interrupted = false;  // the search was stopped early (Ctrl-C)
};
[[nodiscard]] io::ScheduleFacts plan_facts(const PlanReport& plan);
[[nodiscard]] Json plan(const model::Cell& cell, const PlanReport& plan);
// A plan is complete when every task is scheduled, it is optimal or feasible, and the checker found nothing.
[[nodiscard]] bool complete(const schedule::Schedule& schedule, const model::Diagnostics& checked);

// Procedures checked against a cell: {file, cell, ok, procedures: [{name, operations, ok, errors, warnings,
// diagnostics}], diagnostics: the cell's own warnings}.
struct ProcedureCheck {
  const procedure::Procedure& procedure;
  model::Diagnostics found;
};
[[nodiscard]] Json procedure_checks(const std::string& file, const std::string& cell,
                                    const std::vector<ProcedureCheck>& checks, const model::Diagnostics& cell_warnings);

// What applying a procedure changed: {added_nodes: [{path, type, position, agent?, duration?}],
// agent_models: [{task, agent, duration}], agent_states: [{agent, from, to, until?}]}.
[[nodiscard]] Json diff(const procedure::Diff& diff);
// {file, procedure, ok, planning_node, added_nodes, agent_models, agent_states, newly_blocked, newly_unblocked,
// diagnostics}.
[[nodiscard]] Json application(const std::string& file, const procedure::Procedure& procedure,
                               const procedure::ApplyResult& applied);

// Procedures found in an LLM answer: {file, ok, procedures: [names], code, skipped: [{first_line, last_line,
// reason, text}], notes, diagnostics}.
[[nodiscard]] Json extraction(const std::string& file, const procedure::Extraction& extraction);

// A recovery: {ok, interrupted, now, nominal_makespan, makespan, delta, delta_percent, lower_bound, status,
// derived_work, separate_derived_work, added: {parents, undo, redo, recovery}, undone_originals,
// redone_originals, blocked, notes, procedures: [diff], diagnostics: the procedures' warnings and the
// checker's findings}.
[[nodiscard]] Json recovery(const contingency::Recovery& recovery, const model::Diagnostics& checked,
                            bool interrupted = false);

}  // namespace mend::report
