#pragma once
// The evaluation's report page (docs/eval.md): the notes, then per figure of the paper its table and chart
// (success per category, t_gen, t'), the plans' spread under sampled durations, the case study, and one
// section per scenario with its procedure and the plans before and after. Offline HTML, no scripts.
#include <mend/evaluate/summary.hpp>

#include <string>

namespace mend::usecase {

[[nodiscard]] std::string evaluation_page(const evaluate::Evaluation& evaluation, const evaluate::Summary& summary,
                                          const evaluate::EvalOptions& options);

}  // namespace mend::usecase
