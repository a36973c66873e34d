#pragma once
// Exact branch and bound for small problems, run when the lower bounds cannot prove the best schedule
// found by the heuristics.
//
// Some optimal schedule S is reproduced exactly by the serial schedule generation when the jobs are
// listed by (start in S, topological rank) and each keeps its agent: place every job at its earliest
// feasible start, compare with S, re-sort, repeat; starts only decrease, so this reaches such an S.
// The search therefore enumerates lists × agents, placing each job at its earliest feasible start, and
// drops every branch where a job would land before the previous one in (start, rank) order: what
// remains are these canonical schedules, each reached once. Branches are cut by a critical-path and
// two load bounds computed from the previous start (no later job can start before it).
#include "decoder.hpp"

#include <cstdint>
#include <functional>

namespace mend::schedule::detail {

struct ExactOutcome {
  bool complete = false;   // the tree was searched to the end (or a schedule met `bound`): optimal
  std::uint64_t nodes = 0;
};

// Looks for schedules shorter than `incumbent` (the makespan of a known schedule); calls `improved` on
// each better one. `stop` is polled every few hundred nodes; when it returns true the search ends
// with complete = false.
[[nodiscard]] ExactOutcome exact_search(const Problem& problem, const std::vector<Time>& tail, Time bound,
                                        Time incumbent, const std::function<void(const Decoded&)>& improved,
                                        const std::function<bool()>& stop);

}  // namespace mend::schedule::detail
