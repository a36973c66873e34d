#include <mend/report/run.hpp>

namespace mend::report {

Json spread(const execute::Distribution& d) {
  return {{"samples", d.samples}, {"mean", d.mean}, {"min", d.min}, {"p90", d.p90}, {"max", d.max}};
}

Json robust(const execute::RobustChoice& choice, std::size_t samples) {
  auto plan = [](const execute::RobustCandidate& c) {
    return Json{{"planned_on", c.origin}, {"makespan", c.schedule.makespan}, {"spread", spread(c.spread)}};
  };
  return {{"samples", samples}, {"candidates", choice.candidates}, {"nominal", plan(choice.nominal)},
          {"chosen", plan(choice.chosen)}};
}

}  // namespace mend::report
