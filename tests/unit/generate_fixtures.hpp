#pragma once
// The cells and example procedures the generate module's tests use: the project's example cells and the
// examples written for them in tests/data/generate/ (several per contingency category).
#include <mend/generate/example.hpp>
#include <mend/generate/generator.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/model/cell.hpp>

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace mend::test {

inline const model::Cell& example_cell(const std::string& name) {
  static const std::map<std::string, model::Cell> cells = [] {
    std::map<std::string, model::Cell> out;
    for (const char* path : {"examples/procedures/screw_cell.yaml", "examples/cells/atv.yaml"}) {
      auto loaded = io::load_cell(source_dir() / path);
      if (!loaded) throw std::runtime_error(loaded.error().str());
      out.emplace(loaded->cell.name, std::move(loaded->cell));
    }
    return out;
  }();
  return cells.at(name);
}

inline const model::Cell* find_example_cell(std::string_view name) {
  if (name != "screw_cell" && name != "atv_line") return nullptr;
  return &example_cell(std::string(name));
}

// Every example of tests/data/generate/, both cells.
inline std::vector<generate::Example> generate_examples() {
  std::vector<generate::Example> out;
  for (auto [file, cell] : {std::pair{"screw_cell_examples.py", "screw_cell"}, {"atv_line_examples.py", "atv_line"}}) {
    auto read = generate::read_examples((source_dir() / "tests/data/generate" / file).string(), cell, "seed");
    if (!read) throw std::runtime_error(read.error().str());
    out.insert(out.end(), read->begin(), read->end());
  }
  return out;
}

inline generate::Request request_for(const model::Cell& cell, model::Contingency contingency,
                                     std::vector<generate::Example> examples = generate_examples()) {
  generate::Request r;
  r.cell = &cell;
  r.contingency = std::move(contingency);
  r.examples = std::move(examples);
  r.example_cell = find_example_cell;
  return r;
}

// The added atomic tasks of a procedure, in order.
inline std::vector<procedure::AddNode> atomic_tasks(const procedure::Procedure& p) {
  std::vector<procedure::AddNode> out;
  for (const auto& op : p.operations)
    if (const auto* a = std::get_if<procedure::AddNode>(&op.op); a && a->type == "atomic") out.push_back(*a);
  return out;
}

// A proposal's reason and notes, its candidates' notes indented: what a failing assertion shows.
inline std::string notes_of(const generate::Proposal& p) {
  std::string out = p.no_confident_reason + "\n";
  for (const auto& n : p.notes) out += n + "\n";
  for (const auto& c : p.candidates)
    for (const auto& n : c.notes) out += "  " + n + "\n";
  return out;
}

}  // namespace mend::test
