#pragma once
// Shared by the procedure fuzz targets: the round-trip oracle. A parse that succeeds must print in every
// syntax, and each print must parse back to an equal procedure list (tree: to the same canonical print).
#include "fuzz_require.hpp"

#include <mend/procedure/syntax.hpp>

#include <string_view>

namespace mend::fuzz {

inline void round_trip(const std::vector<procedure::Procedure>& procedures) {
  using namespace procedure;
  const std::string code = print_code(procedures);
  auto code_back = parse_code(code);
  require(code_back && *code_back == procedures, "code print does not parse back equal");
  const std::string ops = print_ops(procedures);
  auto ops_back = parse_ops(ops);
  require(ops_back && *ops_back == procedures, "ops print does not parse back equal");
  const std::string tree = print_tree(procedures);
  auto tree_back = parse_tree(tree);
  require(tree_back.has_value(), "tree print does not parse");
  require(print_tree(*tree_back) == tree, "tree print is not canonical");
}

}  // namespace mend::fuzz
