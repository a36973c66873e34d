#pragma once
// Grammars for constrained decoding, kept in step with the parsers by tests (every sample the grammar or
// the schema can produce parses): a GBNF grammar of the code syntax (llama.cpp's llama-server, vLLM) and
// the JSON Schema of the ops syntax. Checked-in copies live in grammars/.
#include <string>

namespace mend::procedure {

// One `def name():` function of 1..64 toolset calls, each atomic add_node with agent= and duration=.
std::string gbnf_grammar();

// JSON Schema (draft 2020-12) of one ops procedure {"name", "contingency", "operations"}.
std::string ops_json_schema();

}  // namespace mend::procedure
