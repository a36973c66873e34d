#pragma once
// The evaluation's report page (docs/eval.md): the notes, the splits side by side and every setting, then per
// split and per figure of the paper its table and chart (success per category, t_gen, t'), the plans' spread
// under sampled durations, the case study, and one section per scenario of each split's first seed with its
// procedure and the plans before and after. Offline HTML, no scripts.
#include <mend/evaluate/summary.hpp>

#include <string>
#include <vector>

namespace mend::usecase {

[[nodiscard]] std::string evaluation_page(const std::vector<evaluate::SplitEvaluation>& splits,
                                         const evaluate::Summary& summary,
                                          const evaluate::EvalOptions& options);

}  // namespace mend::usecase
