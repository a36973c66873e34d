#include <mend/schedule/replay.hpp>

#include <algorithm>
#include <vector>

namespace mend::schedule {

std::optional<double> moment_with(const Schedule& schedule, std::size_t done, std::size_t running) {
  std::vector<double> moments;
  for (const auto& a : schedule.assignments) {
    moments.push_back(a.start);
    moments.push_back(a.end);
  }
  std::sort(moments.begin(), moments.end());
  moments.erase(std::unique(moments.begin(), moments.end()), moments.end());
  std::vector<double> candidates;
  for (std::size_t i = 0; i < moments.size(); ++i) {
    candidates.push_back(moments[i]);
    if (i + 1 < moments.size()) candidates.push_back((moments[i] + moments[i + 1]) / 2);
  }
  for (double t : candidates) {
    std::size_t d = 0;
    std::size_t r = 0;
    for (const auto& a : schedule.assignments) {
      if (a.end <= t) ++d;
      else if (a.start < t) ++r;
    }
    if (d >= done && r == running) return t;
  }
  return std::nullopt;
}

}  // namespace mend::schedule
