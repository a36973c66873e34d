#pragma once
// What the judge's tests share: the project's ATV cell, read once, and a procedure from its code.
#include "test_support.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/procedure/syntax.hpp>

#include <gtest/gtest.h>

#include <string>

namespace mend::test {

inline const model::Cell& atv() {
  static const auto loaded = io::load_cell(source_dir() / "examples/cells/atv.yaml");
  return loaded->cell;
}

inline procedure::Procedure parsed(const std::string& code) {
  auto p = procedure::parse_code(code);
  EXPECT_TRUE(p) << p.error().str();
  return p->front();
}

}  // namespace mend::test
