#pragma once
// Tabu search on the critical path of a schedule (the flexible job shop's classic neighbourhood, on any cell).
//
// A schedule is held as a graph: the precedence DAG, for each agent the sequence of its tasks, and for each
// independent node the order of its runs (tasks of one child that follow tasks of another). Its heads (the
// earliest starts these orders allow: a semi-active schedule, windows of unavailability skipped) give the
// schedule; its tails, the longest chain after each job. A move takes one task of a critical path out of its
// agent's sequence and inserts it elsewhere in that sequence or in the sequence of another capable agent. Every
// insertion is first estimated in O(1) from the heads and tails of the graph as it stands (the longest path
// through the task at its new place), and only the few best not tabu are evaluated in full. The independent
// nodes' run order is kept during a walk (a move that would need another one makes a cycle and is refused); a
// restart takes it anew from the schedule it starts from.
#include "decoder.hpp"

#include <functional>
#include <random>
#include <unordered_map>
#include <vector>

namespace mend::schedule::detail {

class TabuWalk {
 public:
  explicit TabuWalk(const Problem& problem);
  // Starts from a schedule of the problem (its agents, and the order of its tasks on each agent and inside each
  // independent node). False when its orders make no acyclic graph (then the walk cannot start).
  bool reset(const Decoded& from);
  // Makes up to `moves` moves (fewer when no task of the critical path can move); calls `better` on every
  // schedule shorter than `target`, which then becomes the target. Returns the moves made.
  std::uint64_t walk(std::uint64_t moves, std::mt19937_64& rng, Time target,
                     const std::function<void(const Decoded&)>& better);
  // Moves since the walk last improved on its own best.
  [[nodiscard]] std::uint64_t stale() const { return stale_; }
  [[nodiscard]] Time makespan() const { return makespan_; }

 private:
  struct Candidate {
    Time key;       // the estimated makespan
    Time tie;       // random, to break ties
    std::uint32_t job;
    std::uint32_t agent;
    std::uint32_t after;  // the task it follows on `agent`, no_job for the first place
  };

  // Orders the graph (Kahn); false on a cycle.
  bool order();
  // Heads and makespan in topological order; tails in reverse.
  void heads();
  void tails();
  std::vector<std::uint32_t> critical_tasks(std::mt19937_64& rng) const;
  void unlink(std::uint32_t v);
  void link(std::uint32_t v, std::uint32_t agent, std::uint32_t after);
  Time duration_on(std::uint32_t v, std::uint32_t agent) const;
  Time place(std::uint32_t v, Time ready) const;  // earliest start at or after `ready` outside v's agent's windows
  Decoded decoded() const;
  template <typename F>
  void each_pred(std::uint32_t v, F&& f) const;
  template <typename F>
  void each_succ(std::uint32_t v, F&& f) const;

  const Problem& p_;
  std::size_t jobs_ = 0;      // job nodes; the run nodes of the independent nodes follow them
  std::vector<bool> active_;  // nodes of the graph: tasks and milestones that are not blocked nor contracted
  std::vector<std::uint32_t> contracted_;  // milestones replaced by direct arcs, in topological order
  std::vector<std::vector<std::uint32_t>> pred_;  // DAG arcs between active nodes, and run arcs
  std::vector<std::vector<std::uint32_t>> succ_;
  std::vector<Time> release_;     // per job: now, fixed predecessors, running tasks of other children
  std::vector<Time> agent_free_;  // per agent: the end of its running task
  std::vector<std::vector<AgentWindow>> windows_of_;
  std::vector<std::uint32_t> agent_;
  std::vector<Time> length_;
  std::vector<std::uint32_t> prev_;  // on the agent
  std::vector<std::uint32_t> next_;
  std::vector<std::uint32_t> first_;  // per agent
  std::vector<std::uint32_t> topo_;
  std::vector<Time> head_;
  std::vector<Time> tail_;  // longest chain after the node's end
  std::vector<std::uint32_t> indegree_;
  Time floor_ = 0;  // now, and the end of every running task
  Time makespan_ = 0;
  Time own_best_ = time_infinity;
  std::uint64_t stale_ = 0;
  std::uint64_t moves_ = 0;
  std::size_t run_arcs_from_ = 0;  // pred_/succ_ entries past the DAG's belong to the runs (rebuilt on reset)
  std::vector<std::size_t> dag_pred_count_;
  std::vector<std::size_t> dag_succ_count_;
  std::unordered_map<std::uint64_t, std::uint64_t> tabu_;  // (job, agent, task before) -> last tabu move
  std::vector<Candidate> candidates_;
  static constexpr std::size_t evaluated = 4;  // the best estimated moves evaluated in full at each step
};

}  // namespace mend::schedule::detail
