#pragma once
// An example procedure as the generators take it: a plain value, so that the generators need not know where
// examples are kept (the repository converts its rows to and from this type). The procedure is held as its
// canonical code text, the form procedure files are written in (docs/procedures.md).
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/procedure.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::generate {

struct Example {
  std::string id;                   // unique among the examples handed to a generator
  std::string cell;                 // the name of the cell it was written for (model::Cell::name)
  model::Contingency contingency;   // what it answers
  std::string code;                 // canonical code text (procedure::print_code) with its contingency header
  std::string source;               // seed | case-based | llm-code | llm-tree | llm-language | human
};

// The example of a procedure: its canonical code, and its contingency taken from the procedure.
[[nodiscard]] Example make_example(const procedure::Procedure& procedure, std::string cell, std::string source,
                                   std::string id);

// The one procedure of an example's code. Errors (kind unreadable) name the example's id: code that does not
// parse, or that holds no procedure or several.
[[nodiscard]] std::expected<procedure::Procedure, model::Error> parse_example(const Example& example);

// Every procedure of a procedure file (any syntax `mend procedure` reads), each as an example for `cell`; ids are
// "<file stem>/<procedure name>".
[[nodiscard]] std::expected<std::vector<Example>, model::Error> read_examples(const std::string& path,
                                                                              const std::string& cell,
                                                                              const std::string& source);

}  // namespace mend::generate
