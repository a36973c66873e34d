#pragma once
// Serial schedule generation: places jobs one at a time, in a precedence-feasible list, at the
// earliest time their agent, their independent groups and their predecessors allow (holes left
// by earlier jobs are filled). Every schedule of the search is built here.
#include "problem.hpp"

#include <random>

namespace mend::schedule::detail {

// Busy segments on one timeline, sorted, labelled; a query with label L conflicts only with
// segments of other labels (agents use one label for all their work and query with another).
class Timeline {
 public:
  struct Segment {
    Time from;
    Time to;
    std::uint32_t label;
  };
  // Earliest s >= at such that [s, s + length) strictly overlaps no segment of another label.
  [[nodiscard]] Time earliest(Time at, Time length, std::uint32_t label) const;
  void insert(Time from, Time to, std::uint32_t label);
  void clear() { segments_.clear(); }

 private:
  std::vector<Segment> segments_;
};

enum class AgentRule {
  earliest_finish,  // the option that ends first (ties: shorter duration, then the list order)
  random_near,      // a random option among those ending within a small slack of the earliest
  keep,             // the agent given in Decoded::agent where it is usable, else earliest_finish
};

struct Decoded {
  std::vector<Time> start;           // per job
  std::vector<std::uint32_t> agent;  // per job (task jobs)
  Time makespan = 0;
};

class Decoder {
 public:
  explicit Decoder(const Problem& problem);
  // list holds every non-fixed, non-blocked job once, predecessors first. Fills out.start/out.agent.
  Time run(const std::vector<std::uint32_t>& list, AgentRule rule, std::mt19937_64& rng, Decoded& out);
  // Parallel (event-driven) generation: whenever agents are free, start the eligible tasks of highest
  // priority that can start now (a non-delay schedule). Options that would end after `target`
  // are avoided while another option can still meet it; `wait_for_faster` keeps a task for a busy
  // agent that would still finish it first.
  Time dispatch(const std::vector<double>& priority, Time target, bool wait_for_faster, Decoded& out);
  // A precedence-feasible list that takes, among the jobs whose predecessors are listed, the one of
  // highest priority (milestones go as soon as they can).
  [[nodiscard]] std::vector<std::uint32_t> list_by_priority(const std::vector<double>& priority) const;

 private:
  const Problem& p_;
  std::vector<Timeline> agents_;
  std::vector<Timeline> groups_;
  std::vector<Time> end_;
  std::vector<std::vector<AgentWindow>> windows_of_;  // per agent, for dispatch
};

}  // namespace mend::schedule::detail
