#pragma once
// Checks a cell's content (format-independent): the loaders add format-level problems.
#include <mend/model/cell.hpp>

namespace mend::model {

struct ValidationOptions {
  bool allow_zero_durations = false;  // the authors' compatibility reading gives 0 s to missing durations
};

[[nodiscard]] Diagnostics validate(const Cell& cell, const ValidationOptions& options = {});

}  // namespace mend::model
