#pragma once
// Grammars for constrained decoding, kept in step with the parsers by tests (every sample the grammar or
// the schema can produce parses): a GBNF grammar of the code syntax (llama.cpp's llama-server, vLLM) and
// the JSON Schema of the ops syntax. Checked-in copies live in grammars/. The cell-specific forms close the
// vocabularies (parents, agents, node ids) to what one cell and contingency allow.
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/validate.hpp>

#include <string>
#include <utility>
#include <vector>

namespace mend::procedure {

// One `def name():` function of 1..64 toolset calls, each atomic add_node with agent= and duration=.
std::string gbnf_grammar();

// JSON Schema (draft 2020-12) of one ops procedure {"name", "contingency", "operations"}.
std::string ops_json_schema();

// The name of the procedure for a contingency, as the paper names them: "recovery_" and the words of its name
// (else of its failed node), e.g. "recovery_screw_not_found".
[[nodiscard]] std::string procedure_name(const model::Contingency&);

// What a procedure for one contingency in one cell may name, for a cell-specific grammar: every single
// operation it lists passed the validator on its own (so parents, agents and agent models are ones the cell
// has and the state allows), and the ids of new nodes are fixed so that none can clash. See
// docs/procedures.md, "Cell-specific grammars".
struct Vocabulary {
  std::string function_name;                 // the one `def` the answer must hold
  bool planning_node = true;                 // planning_node may be a parent
  std::vector<std::string> parents;          // cell nodes a new node may go under, besides planning_node
  std::vector<std::string> composite_ids;    // the ids new composite nodes take, in the order they are added
  std::string task_prefix = "recovery-";     // new task ids: prefix verb words "_" number
  long long first_number = 1;                // the n-th added node line (from 0) ends in first_number + n
  std::vector<std::string> verbs;            // first word of a task any agent may do
  std::vector<std::string> transport_verbs;  // first word of a task that moves parts
  std::vector<std::string> agents;           // may do a new task
  std::vector<std::string> movers;           // may do a new task that moves parts
  std::vector<std::pair<std::string, std::string>> agent_models;  // (task, agent) pairs that may be added
  std::vector<std::string> may_become_unavailable;
  std::vector<std::string> may_become_available;
  int until_digits = 0;                      // `until` has more digits than this: as many as now's whole part
  std::size_t max_node_lines = 16;
};

// The vocabulary for a contingency in a cell (and state, when known), with the given validation options.
[[nodiscard]] Vocabulary vocabulary(const model::Cell& cell, const model::ExecutionState* state,
                                    const model::Contingency& contingency, std::string function_name,
                                    const ValidateOptions& options = {});

// The GBNF grammar of exactly the procedures the vocabulary allows: one `def function_name():`, node lines
// whose parent is planning_node, a listed cell node or a composite node added on an earlier line (each composite
// gets a first child at once), then agent models and agent states, each at most once, in the vocabulary's order.
[[nodiscard]] std::string gbnf_grammar(const Vocabulary&);

// The JSON Schema of the ops procedures the vocabulary allows (enums for parents, ids, agents and tasks; the
// order "added earlier" is left to validation, which JSON Schema cannot express).
[[nodiscard]] std::string ops_json_schema(const Vocabulary&);

// The JSON Schema of the tree procedures (the paper's dictionary baseline) the vocabulary allows: one object
// with the single key function_name, its policy a node whose ids, verbs and agents are those of the ops
// schema (composite nodes nest through $defs), and the agent models and agent states the vocabulary allows.
[[nodiscard]] std::string tree_json_schema(const Vocabulary&);

}  // namespace mend::procedure
