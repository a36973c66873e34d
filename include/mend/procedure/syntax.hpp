#pragma once
// The three surface syntaxes of a procedure, each with its own hand-written parser (no interpreter ever
// runs procedure text) and a canonical printer: parse(print(p)) == p for every syntax.
//   code: the paper's Python-style form, `def name():` with `toolset.<method>(...)` lines (docs/procedures.md)
//   tree: the paper's baseline, a nested dictionary of nodes (JSON, Python dict literal, or block YAML as in
//         the authors' contingency_policies.yaml)
//   ops:  a JSON object {"name", "contingency", "operations": [...]} (or a bare list of operations), with a
//         published JSON Schema (grammar.hpp)
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/procedure.hpp>

#include <expected>
#include <string>
#include <string_view>
#include <vector>

namespace mend::procedure {

enum class Syntax { code, tree, ops };
[[nodiscard]] std::string_view to_string(Syntax);
[[nodiscard]] std::optional<Syntax> parse_syntax(std::string_view);

// Where the text came from, so every mark points into the original file (the extractor parses pieces).
struct SourceInfo {
  std::string file;
  int first_line = 1;    // line number of the text's first line
  int column_shift = 0;  // added to every column (text that was dedented)
};

// Hard limits on input, checked before parsing: they keep hostile or runaway input cheap to reject.
struct InputLimits {
  static constexpr std::size_t max_bytes = 1 << 20;
  static constexpr std::size_t max_line_length = 4096;
  static constexpr std::size_t max_string_length = 1024;
  static constexpr std::size_t max_depth = 32;
  static constexpr std::size_t max_operations = 10000;  // parse-level; validation has a tighter limit
};

// Each returns every procedure in the text (a code file may hold several functions, a tree file several
// entries). Errors are ErrorKind::unreadable and name line:column and the fix.
// A code function may take parameters named after contingency fields (`def r3_down(agent):`); each is bound to
// that field's value from the function's `# contingency.` lines, else from `context`, and is an error if neither
// names it.
std::expected<std::vector<Procedure>, model::Error> parse_code(std::string_view text, const SourceInfo& = {},
                                                               const model::Contingency& context = {});
std::expected<std::vector<Procedure>, model::Error> parse_tree(std::string_view text, const SourceInfo& = {});
std::expected<std::vector<Procedure>, model::Error> parse_ops(std::string_view text, const SourceInfo& = {});
std::expected<std::vector<Procedure>, model::Error> parse(std::string_view text, Syntax, const SourceInfo& = {});

// Guesses the syntax: `def`/`#` → code; a JSON list, or an object with "operations" → ops; otherwise tree.
[[nodiscard]] Syntax detect_syntax(std::string_view text);

std::string print_code(const std::vector<Procedure>&);
std::string print_tree(const std::vector<Procedure>&);  // JSON; add_node ops in tree (pre-)order
std::string print_ops(const std::vector<Procedure>&);
std::string print(const std::vector<Procedure>&, Syntax);

}  // namespace mend::procedure
