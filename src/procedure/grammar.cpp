#include <mend/procedure/grammar.hpp>

#include <nlohmann/json.hpp>

namespace mend::procedure {

std::string gbnf_grammar() {
  // Strict form: closed method list, node types and argument order; ids are quoted, durations in seconds.
  // What the grammar cannot say (does the parent exist, is the agent in the cell) the validator checks.
  return R"gbnf(# mend contingency handling procedure, code syntax (docs/procedures.md)
root            ::= "def " name "():\n" stmt{1,64}
stmt            ::= "    " (call | comment) "\n"
comment         ::= "# " [^\n\x00]{0,120}
call            ::= add-node | add-agent-model | set-agent-state | export
add-node        ::= "toolset.add_node(" parent ", " ref ", " (atomic | composite) position? ")"
atomic          ::= "\"atomic\", agent=" ref ", duration=" seconds
composite       ::= "\"" ("sequential" | "parallel" | "independent") "\""
position        ::= ", position=" [0-9]{1,3}
add-agent-model ::= "toolset.add_agent_model(" ref ", " ref ", " seconds ")"
set-agent-state ::= "toolset.set_agent_state(" ref ", " ("\"available\"" | "\"unavailable\"" (", until=" seconds)?) ")"
export          ::= "toolset.export_new_htn()"
parent          ::= "planning_node" | ref
ref             ::= "\"" [a-zA-Z0-9_.-]{1,64} "\""
seconds         ::= [1-9] [0-9]{0,4} ("." [0-9]{1,2})?
name            ::= [a-zA-Z_] [a-zA-Z0-9_]{0,63}
)gbnf";
}

std::string ops_json_schema() {
  using nlohmann::ordered_json;
  const ordered_json id = {{"type", "string"}, {"pattern", "^[A-Za-z0-9_.-]{1,128}$"}};
  const ordered_json seconds = {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 28800}};
  ordered_json add_node = {
      {"type", "object"},
      {"description", "Add a node under parent (omit parent for the planning node) at position (default: last)."},
      {"properties",
       {{"op", {{"const", "add_node"}}},
        {"parent", id},
        {"id", id},
        {"type", {{"enum", {"sequential", "parallel", "independent", "atomic"}}}},
        {"agent", id},
        {"duration", seconds},
        {"position", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999}}}}},
      {"required", {"op", "id", "type"}},
      {"additionalProperties", false}};
  ordered_json add_agent_model = {
      {"type", "object"},
      {"description", "One more agent able to do an atomic task, with its duration in seconds."},
      {"properties", {{"op", {{"const", "add_agent_model"}}}, {"task", id}, {"agent", id}, {"duration", seconds}}},
      {"required", {"op", "task", "agent", "duration"}},
      {"additionalProperties", false}};
  ordered_json set_agent_state = {
      {"type", "object"},
      {"description", "Make an agent available or unavailable (until: expected return time, seconds)."},
      {"properties",
       {{"op", {{"const", "set_agent_state"}}},
        {"agent", id},
        {"state", {{"enum", {"available", "unavailable"}}}},
        {"until", {{"type", "number"}, {"minimum", 0}}}}},
      {"required", {"op", "agent", "state"}},
      {"additionalProperties", false}};
  const ordered_json text = {{"type", "string"}, {"maxLength", 1000}};
  ordered_json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", "https://mend.invalid/schemas/procedure-ops.json"},
      {"title", "mend contingency handling procedure (ops syntax)"},
      {"type", "object"},
      {"properties",
       {{"name", {{"type", "string"}, {"pattern", "^[A-Za-z_][A-Za-z0-9_]{0,127}$"}}},
        {"contingency",
         {{"type", "object"},
          {"properties",
           {{"name", text},
            {"category", {{"enum", {"agent", "task", "motion", "part", "misc"}}}},
            {"failed", text},
            {"agent", text},
            {"part", text},
            {"description", text}}},
          {"additionalProperties", false}}},
        {"operations",
         {{"type", "array"},
          {"minItems", 1},
          {"maxItems", 200},
          {"items", {{"oneOf", {add_node, add_agent_model, set_agent_state}}}}}}}},
      {"required", {"name", "operations"}},
      {"additionalProperties", false}};
  return schema.dump(2) + "\n";
}

}  // namespace mend::procedure
