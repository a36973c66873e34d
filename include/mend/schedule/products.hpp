#pragma once
// The authors' multi-product convention: N copies of a cell's HTN, node ids prefixed p1_..pN_,
// under one `parallel` root; for every HTN parent, the atomic children of product k all finish
// before those of product k+1 start (added as Cell::precedences).
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>

#include <expected>

namespace mend::schedule {

// n >= 1. With n == 1 the result still has the p1_ prefix and the parallel root, as the authors did.
// Error when n < 1 or n is too large (more than 100 000 atomic tasks in the result).
[[nodiscard]] std::expected<model::Cell, model::Error> replicate_products(const model::Cell& cell, int n);

}  // namespace mend::schedule
