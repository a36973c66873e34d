// Differential test: on many small random cells (every node kind, 2-4 agents, <= 12 tasks, extra
// precedences) the planner proves an optimum, and it equals the optimum of a plain exhaustive search
// written here and, where MiniZinc is installed, the optimum Gecode finds on `mend export-model`'s model.
// The same holds when the planner starts from an execution state (done and running tasks, `now`, an
// agent away for a while), as every re-plan after a contingency does. Every planner schedule passes the
// independent checker.
#include <mend/check/check.hpp>
#include <mend/export/model_export.hpp>
#include <mend/model/validate.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/snapshot.hpp>

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

using namespace mend;
using model::NodeId;
using model::NodeKind;

namespace {

struct Generated {
  model::Cell cell;
  std::string description;
};

// A random HTN: composites of random kind with 2-3 children, tasks with 1-3 capable agents, 1-9 s.
Generated random_cell(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  model::Cell cell;
  cell.name = "random" + std::to_string(seed);
  const int agents = pick(2, 4);
  const int tasks = pick(3, 12);
  for (int a = 0; a < agents; ++a) cell.add_agent({.name = "a" + std::to_string(a)});
  const NodeKind kinds[] = {NodeKind::sequential, NodeKind::parallel, NodeKind::independent};
  int made = 0, composites = 0;
  // Grow the tree breadth-first: each composite gets 2-3 children until the task budget is used.
  std::vector<NodeId> open{cell.add_node("n0", kinds[pick(0, 2)], {})};
  std::vector<NodeId> leaves;
  while (!open.empty()) {
    NodeId parent = open.front();
    open.erase(open.begin());
    const int children = pick(2, 3);
    for (int c = 0; c < children && made < tasks; ++c) {
      const int remaining = tasks - made - static_cast<int>(open.size());
      if (remaining > 2 && pick(0, 2) == 0 && composites < 6) {
        open.push_back(cell.add_node("g" + std::to_string(++composites), kinds[pick(0, 2)], parent));
        continue;
      }
      NodeId t = cell.add_node("t" + std::to_string(made++), NodeKind::atomic, parent);
      std::vector<int> order(static_cast<std::size_t>(agents));
      for (int a = 0; a < agents; ++a) order[static_cast<std::size_t>(a)] = a;
      std::shuffle(order.begin(), order.end(), rng);
      const int capable = pick(1, std::min(3, agents));
      for (int k = 0; k < capable; ++k)
        cell.node(t).capabilities.push_back(
            {model::AgentId(order[static_cast<std::size_t>(k)]), model::Duration::fixed(pick(1, 9)), {}});
      leaves.push_back(t);
    }
    if (open.empty() && made < tasks && cell.node(parent).children.empty()) open.push_back(parent);
  }
  // Composites that got no task would be empty: give each one task.
  for (NodeId id : cell.preorder())
    if (cell.node(id).kind != NodeKind::atomic && cell.atomic_tasks(id).empty()) {
      NodeId t = cell.add_node("t" + std::to_string(made++), NodeKind::atomic, id);
      cell.node(t).capabilities.push_back({model::AgentId(0), model::Duration::fixed(pick(1, 9)), {}});
    }
  // Sometimes one extra precedence, from an earlier task to a later one in HTN order (never a cycle).
  auto order = cell.atomic_tasks();
  if (order.size() >= 3 && pick(0, 2) == 0) {
    std::size_t i = static_cast<std::size_t>(pick(0, static_cast<int>(order.size()) - 2));
    std::size_t j = static_cast<std::size_t>(pick(static_cast<int>(i) + 1, static_cast<int>(order.size()) - 1));
    cell.precedences.push_back({order[i], order[j]});
  }
  std::ostringstream d;
  d << cell.name << ": " << order.size() << " tasks, " << agents << " agents, " << cell.precedences.size()
    << " extra precedences";
  return {std::move(cell), d.str()};
}

// Exhaustive search over semi-active schedules, from an execution state (docs/semantics.md): done and running
// tasks are placed before the search starts (done ones as the state records them, running ones on their
// agent from their start for their duration there, or until now if overdue); windows of unavailability
// are busy intervals of their agent. The pending tasks are placed one at a time, each at its earliest
// feasible start (>= now, after its predecessors, clear of its agent's tasks and windows and of the tasks
// it is independent of) on a chosen agent, in non-decreasing (start, task) order. Some optimal schedule
// is reproduced this way (among the optimal schedules take one with the least sum of pending starts: a
// pending task that could start earlier, given the tasks that start before it, could move there without
// touching those that start after it, durations being positive), so the minimum over all branches is the optimum. The makespan is
// the latest end of any task, done and running ones included. Returns -1 when the node budget runs out.
//
// Bounds prune branches whose every completion is no shorter than the best so far; all of them rest on
// the start order: every task still to place starts at or after T0 = max(now, start of the last one
// placed), and every placed task starts at or before T0.
class Exhaustive {
 public:
  explicit Exhaustive(const model::Cell& cell, const model::ExecutionState& state = {}) : cell_(cell) {
    tasks_ = cell.atomic_tasks();
    const std::size_t n = tasks_.size();
    agents_ = static_cast<int>(cell.agents.size());
    index_.assign(cell.nodes.size(), -1);
    for (std::size_t i = 0; i < n; ++i) index_[tasks_[i].index()] = static_cast<int>(i);
    preds_.assign(n, {});
    succs_.assign(n, {});
    conflict_.assign(n, std::vector<bool>(n, false));
    for (NodeId id : cell.preorder()) {
      const auto& node = cell.node(id);
      std::vector<std::vector<int>> under;
      for (NodeId c : node.children) {
        under.emplace_back();
        for (NodeId t : cell.atomic_tasks(c)) under.back().push_back(index_[t.index()]);
      }
      if (node.kind == NodeKind::independent) groups_.push_back(under);
      for (std::size_t a = 0; a < under.size(); ++a)
        for (std::size_t b = a + 1; b < under.size(); ++b)
          for (int i : under[a])
            for (int j : under[b]) {
              if (node.kind == NodeKind::sequential) add_edge(i, j);
              if (node.kind == NodeKind::independent)
                conflict_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
                    conflict_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = true;
            }
    }
    for (const auto& p : cell.precedences) add_edge(index_[p.before.index()], index_[p.after.index()]);
    min_dur_.assign(n, std::numeric_limits<int>::max());
    only_agent_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& caps = cell.node(tasks_[i]).capabilities;
      for (const auto& c : caps) min_dur_[i] = std::min(min_dur_[i], static_cast<int>(c.duration->mean()));
      if (caps.size() == 1) only_agent_[i] = static_cast<int>(caps.front().agent.index());
    }
    // Longest chain of fastest durations after each task (a static tail bound).
    tail_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) tail(static_cast<int>(i));
    chain_memo_.assign(n, -1);
    in_child_.assign(n, false);

    // The execution state.
    now_ = to_int(state.now);
    windows_.assign(static_cast<std::size_t>(agents_), {});
    for (const auto& w : state.unavailable) {
      EXPECT_TRUE(w.until.has_value()) << "the exhaustive search takes windows with a known end only";
      if (w.until) windows_[w.agent.index()].push_back({to_int(w.from), to_int(*w.until)});
    }
    placed0_.assign(n, false);
    start0_.assign(n, 0);
    end0_.assign(n, 0);
    agent0_.assign(n, -1);
    for (const auto& [task, progress] : state.tasks) {
      const auto i = static_cast<std::size_t>(index_[task.index()]);
      if (progress.status == model::TaskStatus::done) {
        placed0_[i] = true;
        agent0_[i] = static_cast<int>(progress.agent.index());
        start0_[i] = to_int(*progress.start);
        end0_[i] = to_int(*progress.end);
      } else if (progress.status == model::TaskStatus::running) {
        placed0_[i] = true;
        agent0_[i] = static_cast<int>(progress.agent.index());
        start0_[i] = to_int(*progress.start);
        end0_[i] = std::max(start0_[i] + duration(i, agent0_[i]), now_);
      } else {
        ADD_FAILURE() << "the exhaustive search takes done, running and pending tasks only";
      }
    }
  }

  long optimum(long node_budget) {
    budget_ = node_budget;
    const std::size_t n = tasks_.size();
    placed_ = placed0_;
    start_ = start0_;
    end_ = end0_;
    agent_ = agent0_;
    int makespan = 0, work = 0;
    std::size_t count = 0;
    remaining_min_work_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed_[i]) {
        ++count;
        makespan = std::max(makespan, end_[i]);
        work += end_[i] - start_[i];
      } else {
        remaining_min_work_ += min_dur_[i];
      }
    }
    best_ = std::numeric_limits<int>::max();
    dfs(-1, -1, makespan, count, work);
    nodes_ = node_budget - budget_;
    return budget_ < 0 ? -1 : best_;
  }

  long nodes() const { return nodes_; }
  // The optimal schedule found, one line per task: "t3 a1 4..9".
  std::string best_schedule() const {
    std::ostringstream out;
    for (std::size_t i = 0; i < tasks_.size(); ++i)
      out << "  " << cell_.node(tasks_[i]).name << " " << cell_.agents[static_cast<std::size_t>(best_agent_[i])].name
          << " " << best_start_[i] << ".." << best_end_[i] << (placed0_[i] ? " (from the state)" : "") << "\n";
    return out.str();
  }

 private:
  static int to_int(double t) { return static_cast<int>(std::lround(t)); }
  void add_edge(int before, int after) {
    preds_[static_cast<std::size_t>(after)].push_back(before);
    succs_[static_cast<std::size_t>(before)].push_back(after);
  }
  int duration(std::size_t i, int agent) const {
    for (const auto& c : cell_.node(tasks_[i]).capabilities)
      if (static_cast<int>(c.agent.index()) == agent) return static_cast<int>(c.duration->mean());
    ADD_FAILURE() << "agent " << agent << " cannot do " << cell_.node(tasks_[i]).name;
    return 0;
  }
  int tail(int i) {
    auto& t = tail_[static_cast<std::size_t>(i)];
    if (t >= 0) return t;
    t = 0;
    for (int j : succs_[static_cast<std::size_t>(i)])
      t = std::max(t, min_dur_[static_cast<std::size_t>(j)] + tail(j));
    return t;
  }

  // The longest chain of fastest durations through unplaced tasks of `members`, along direct
  // precedences between them: those tasks occupy disjoint times.
  int chain(const std::vector<int>& members) {
    int longest = 0;
    for (int i : members) chain_memo_[static_cast<std::size_t>(i)] = -1;
    for (int i : members) in_child_[static_cast<std::size_t>(i)] = true;
    for (int i : members)
      if (!placed_[static_cast<std::size_t>(i)]) longest = std::max(longest, chain_from(i));
    for (int i : members) in_child_[static_cast<std::size_t>(i)] = false;
    return longest;
  }
  int chain_from(int i) {
    auto& memo = chain_memo_[static_cast<std::size_t>(i)];
    if (memo >= 0) return memo;
    int after = 0;
    for (int j : succs_[static_cast<std::size_t>(i)])
      if (in_child_[static_cast<std::size_t>(j)] && !placed_[static_cast<std::size_t>(j)])
        after = std::max(after, chain_from(j));
    return memo = min_dur_[static_cast<std::size_t>(i)] + after;
  }

  // A lower bound on the makespan of every completion of the current partial schedule.
  int bound(int last_start, int makespan, int work) {
    const std::size_t n = tasks_.size();
    const int t0 = std::max(last_start, now_);
    // Every task runs in [0, makespan] on one of the agents.
    int b = std::max(makespan, (work + remaining_min_work_ + agents_ - 1) / agents_);
    // Each task that can start next, then the longest chain after it.
    for (std::size_t i = 0; i < n; ++i)
      if (!placed_[i] && eligible(i)) b = std::max(b, std::max(ready(i), t0) + min_dur_[i] + tail_[i]);
    // Per agent: it is free from avail (t0, or the end of its placed task that runs across t0); its
    // share of the unplaced work fits after that, and so does all the work only it can do.
    avail_.assign(static_cast<std::size_t>(agents_), t0);
    for (std::size_t i = 0; i < n; ++i)
      if (placed_[i] && end_[i] > t0) {
        auto& a = avail_[static_cast<std::size_t>(agent_[i])];
        a = std::max(a, end_[i]);
      }
    int avail_sum = 0;
    for (int a : avail_) avail_sum += a;
    b = std::max(b, (remaining_min_work_ + avail_sum + agents_ - 1) / agents_);
    own_work_.assign(static_cast<std::size_t>(agents_), 0);
    for (std::size_t i = 0; i < n; ++i)
      if (!placed_[i] && only_agent_[i] >= 0) own_work_[static_cast<std::size_t>(only_agent_[i])] += min_dur_[i];
    for (int a = 0; a < agents_; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      if (own_work_[ua] == 0) continue;
      int from = avail_[ua];
      for (bool moved = true; moved;) {  // not inside a window
        moved = false;
        for (const auto& [f, u] : windows_[ua])
          if (f <= from && from < u) from = u, moved = true;
      }
      b = std::max(b, from + own_work_[ua]);
    }
    // Per independent node: the children's unplaced tasks occupy disjoint times after t0, each child at
    // least its longest chain; a placed task running across t0 keeps the other children out until it ends.
    for (const auto& children : groups_) {
      int sum = 0, crossing_child = -1, crossing_end = t0;
      for (std::size_t c = 0; c < children.size(); ++c)
        for (int i : children[c]) {
          const auto ui = static_cast<std::size_t>(i);
          if (placed_[ui] && end_[ui] > crossing_end) crossing_end = end_[ui], crossing_child = static_cast<int>(c);
        }
      for (std::size_t c = 0; c < children.size(); ++c) {
        const int own = chain(children[c]);
        sum += static_cast<int>(c) == crossing_child ? std::max(own, crossing_end - t0) : own;
      }
      b = std::max(b, t0 + sum);
    }
    return b;
  }

  void dfs(int last_start, int last_task, int makespan, std::size_t count, int work) {
    if (--budget_ < 0) return;
    const std::size_t n = tasks_.size();
    if (count == n) {
      if (makespan < best_) {
        best_ = makespan;
        best_start_ = start_;
        best_end_ = end_;
        best_agent_ = agent_;
      }
      return;
    }
    if (bound(last_start, makespan, work) >= best_) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed_[i] || !eligible(i)) continue;
      const int r = std::max(ready(i), now_);
      for (const auto& c : cell_.node(tasks_[i]).capabilities) {
        const int a = static_cast<int>(c.agent.index());
        const int d = static_cast<int>(c.duration->mean());
        const int s = earliest(i, a, d, r);
        if (s < last_start || (s == last_start && static_cast<int>(i) < last_task)) continue;
        placed_[i] = true;
        start_[i] = s;
        end_[i] = s + d;
        agent_[i] = a;
        remaining_min_work_ -= min_dur_[i];
        dfs(s, static_cast<int>(i), std::max(makespan, s + d), count + 1, work + d);
        remaining_min_work_ += min_dur_[i];
        placed_[i] = false;
        if (budget_ < 0) return;
      }
    }
  }

  bool eligible(std::size_t i) const {
    for (int p : preds_[i])
      if (!placed_[static_cast<std::size_t>(p)]) return false;
    return true;
  }
  int ready(std::size_t i) const {
    int r = 0;
    for (int p : preds_[i]) r = std::max(r, end_[static_cast<std::size_t>(p)]);
    return r;
  }
  // The first start >= r where task i on agent a overlaps neither a's tasks and windows nor the tasks it
  // is independent of (placed ones, done and running included).
  int earliest(std::size_t i, int a, int d, int r) const {
    const auto& windows = windows_[static_cast<std::size_t>(a)];
    auto blocks = [&](std::size_t j) { return placed_[j] && (agent_[j] == a || conflict_[i][j]); };
    std::vector<int> candidates{r};
    for (std::size_t j = 0; j < tasks_.size(); ++j)
      if (blocks(j) && end_[j] > r) candidates.push_back(end_[j]);
    for (const auto& [f, u] : windows)
      if (u > r) candidates.push_back(u);
    std::sort(candidates.begin(), candidates.end());
    for (int s : candidates) {
      bool free = true;
      for (std::size_t j = 0; j < tasks_.size() && free; ++j)
        if (blocks(j) && s < end_[j] && start_[j] < s + d) free = false;
      for (const auto& [f, u] : windows)
        if (s < u && f < s + d) free = false;
      if (free) return s;
    }
    return candidates.back();  // unreachable: after every blocker ends, the slot is free
  }

  const model::Cell& cell_;
  int agents_ = 0;
  std::vector<NodeId> tasks_;
  std::vector<int> index_;
  std::vector<std::vector<int>> preds_, succs_;
  std::vector<std::vector<bool>> conflict_;
  std::vector<std::vector<std::vector<int>>> groups_;  // per independent node: the tasks under each child
  std::vector<int> min_dur_, tail_, only_agent_;
  int now_ = 0;
  std::vector<std::vector<std::pair<int, int>>> windows_;  // per agent: [from, until)
  std::vector<bool> placed0_;
  std::vector<int> start0_, end0_, agent0_;
  int remaining_min_work_ = 0;
  std::vector<bool> placed_;
  std::vector<int> start_, end_, agent_;
  std::vector<int> best_start_, best_end_, best_agent_;
  std::vector<int> chain_memo_, avail_, own_work_;
  std::vector<bool> in_child_;
  int best_ = 0;
  long budget_ = 0, nodes_ = 0;
};

bool have_minizinc() { return std::system("minizinc --version > /dev/null 2>&1") == 0; }

// Runs MiniZinc + Debian's Gecode on the exported model; -1 when it gives no optimum.
long minizinc_optimum(const model::Cell& cell, const test::TempDir& dir) {
  auto model = exporter::export_model(cell, exporter::ModelFormat::minizinc);
  if (!model) return -1;
  // Debian's gecode.msc points at an outdated library folder; this configuration uses the presolver one.
  std::filesystem::create_directories(dir.path / "solvers");
  dir.file("solvers/mend-gecode.msc",
           R"json({"id": "org.mend.gecode", "name": "Gecode (mend tests)", "version": "6.2.0",
  "mznlib": "/usr/share/minizinc/gecode_presolver", "executable": "/usr/bin/fzn-gecode",
  "tags": ["cp", "int"], "stdFlags": ["-a", "-f", "-n", "-p", "-r", "-s", "-t"],
  "supportsMzn": false, "supportsFzn": true, "needsSolns2Out": true})json");
  auto mzn = dir.file("model.mzn", model->text);
  const auto out = dir.path / "out.txt";
  const std::string command = "MZN_SOLVER_PATH='" + (dir.path / "solvers").string() +
                              "' timeout 60 minizinc --solver org.mend.gecode --time-limit 30000 '" + mzn.string() +
                              "' > '" + out.string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) return -1;
  std::ifstream in(out);
  std::string line, last;
  bool proven = false;
  while (std::getline(in, line)) {
    if (line.rfind("makespan = ", 0) == 0) last = line.substr(11);
    if (line == "==========") proven = true;
  }
  return proven && !last.empty() ? std::stol(last) : -1;
}

// For failure messages: the state and a schedule, one line per task.
std::string describe(const model::Cell& cell, const model::ExecutionState& state) {
  std::ostringstream out;
  out << "now = " << state.now << "\n";
  for (const auto& [task, p] : state.tasks) {
    out << "  " << cell.node(task).name << " " << model::to_string(p.status) << " on "
        << cell.agents[p.agent.index()].name << " from " << p.start.value_or(-1);
    if (p.end) out << " to " << *p.end;
    out << "\n";
  }
  for (const auto& w : state.unavailable)
    out << "  " << cell.agents[w.agent.index()].name << " unavailable [" << w.from << ", "
        << (w.until ? std::to_string(*w.until) : std::string("?")) << ")\n";
  return out.str();
}
// The planner's effort is bounded by its node count, not by the clock, so whether it proves an optimum is
// the same on every machine and under the sanitizers (timing is bench/'s business). The budget is the
// exhaustive search's own; the time limit is only a safety net that a working search never reaches.
schedule::PlanOptions proving_options(std::uint64_t seed) {
  schedule::PlanOptions options;
  options.node_limit = 20'000'000;
  options.time_limit_s = 3600;
  options.seed = seed;
  return options;
}

std::string describe(const model::Cell& cell, const schedule::Schedule& s) {
  std::ostringstream out;
  for (const auto& a : s.assignments)
    out << "  " << cell.node(a.task).name << " " << cell.agents[a.agent.index()].name << " " << a.start << ".." << a.end
        << " (" << model::to_string(a.origin) << ")\n";
  return out.str();
}

}  // namespace

TEST(Differential, PlannerOptimumEqualsExhaustiveSearchAndMiniZinc) {
  const bool minizinc = have_minizinc();
  if (!minizinc) std::cerr << "minizinc is not installed: comparing with the exhaustive search only\n";
  int compared = 0, with_minizinc = 0, minizinc_open = 0, skipped = 0, by_search = 0;
  std::uint64_t most_nodes = 0;
  const std::uint64_t cells = std::getenv("MEND_DIFF_CELLS") ? std::stoull(std::getenv("MEND_DIFF_CELLS")) : 100;
  for (std::uint64_t seed = 1; seed <= cells; ++seed) {
    auto g = random_cell(seed);
    SCOPED_TRACE(g.description);
    ASSERT_TRUE(model::validate(g.cell).items.empty()) << model::validate(g.cell).str();
    const auto options = proving_options(seed);
    auto result = schedule::plan(g.cell, {}, options);
    ASSERT_TRUE(result) << result.error().str();
    const auto& s = result->schedule;
    auto checked = check::check_schedule(g.cell, {}, s);
    EXPECT_FALSE(checked.has_errors()) << checked.str();
    // Proven either by the lower bound or, where the bound is not tight, by the engine's exact search.
    EXPECT_EQ(s.status, schedule::Status::optimal) << "not proven optimal within the node budget";
    by_search += result->stats.exhaustive;
    most_nodes = std::max(most_nodes, result->stats.nodes);

    Exhaustive search(g.cell);
    const long exhaustive = search.optimum(20'000'000);
    if (exhaustive < 0) {
      ++skipped;
    } else {
      ++compared;
      EXPECT_EQ(s.makespan, static_cast<double>(exhaustive)) << "planner vs exhaustive search";
      EXPECT_LE(s.lower_bound, static_cast<double>(exhaustive)) << "the planner's lower bound exceeds the optimum";
    }
    if (minizinc && seed % 4 == 0) {
      test::TempDir dir;
      // Gecode does not always prove an optimum within its 30 s; only a proven one is compared.
      const long mzn = minizinc_optimum(g.cell, dir);
      if (mzn < 0) ++minizinc_open;
      if (mzn >= 0) {
        ++with_minizinc;
        EXPECT_EQ(s.makespan, static_cast<double>(mzn)) << "planner vs MiniZinc+Gecode";
      }
    }
  }
  std::cerr << "differential: " << cells << " cells; " << compared << " compared with the exhaustive search ("
            << skipped << " over its node budget), " << with_minizinc << " with MiniZinc+Gecode (" << minizinc_open << " unproven by Gecode in 30 s); " << by_search
            << " proven by the planner's exact search, the others by its lower bound; at most " << most_nodes
            << " search nodes\n";
  EXPECT_GE(compared, static_cast<int>(cells * 9 / 10));
}

// The same cells, re-planned from the middle of their own optimal schedule, as after a contingency:
// at a `now` drawn from the seed inside (0, makespan), the tasks that have ended are done, those under
// way are running, the others pending (schedule::state_at), and one agent, also drawn, is away over a
// window. Each cell is cut at several moments: the first window is [now + 1, now + 1 + k), k in 1..6;
// the others start anywhere in [now - 2, now + 3], so the agent may be away already, or while its running
// task goes on (which still runs to its end). From each state the planner proves an optimum equal to the
// exhaustive search's, its bound does not exceed it, and its schedule passes the independent checker.
TEST(Differential, FromAnExecutionStatePlannerOptimumEqualsExhaustiveSearch) {
  constexpr int cuts = 5;  // states per cell
  int cases = 0, compared = 0, skipped = 0, by_search = 0, too_short = 0, done = 0, running = 0;
  std::uint64_t most_nodes = 0;
  const std::uint64_t cells = std::getenv("MEND_DIFF_CELLS") ? std::stoull(std::getenv("MEND_DIFF_CELLS")) : 100;
  for (std::uint64_t seed = 1; seed <= cells; ++seed) {
    auto g = random_cell(seed);
    const auto options = proving_options(seed);
    auto first = schedule::plan(g.cell, {}, options);
    ASSERT_TRUE(first) << g.description << ": " << first.error().str();
    const int makespan = static_cast<int>(std::lround(first->schedule.makespan));
    if (makespan < 2) {  // no whole second strictly inside (0, makespan)
      ++too_short;
      continue;
    }
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 7);
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    for (int cut = 0; cut < cuts; ++cut) {
      const int now = pick(1, makespan - 1);
      auto state = schedule::state_at(first->schedule, now);
      const int away = pick(0, static_cast<int>(g.cell.agents.size()) - 1);
      const int from = cut == 0 ? now + 1 : std::max(0, now + pick(-2, 3));
      const int length = pick(1, 6);
      state.unavailable.push_back({model::AgentId(away), static_cast<double>(from), static_cast<double>(from + length)});
      for (const auto& [task, p] : state.tasks) (p.status == model::TaskStatus::done ? done : running) += 1;
      ++cases;
      SCOPED_TRACE(g.description + "; cut " + std::to_string(cut) + " from the state\n" + describe(g.cell, state));

      auto result = schedule::plan(g.cell, state, options);
      ASSERT_TRUE(result) << result.error().str();
      const auto& s = result->schedule;
      auto checked = check::check_schedule(g.cell, state, s);
      EXPECT_FALSE(checked.has_errors()) << checked.str() << "\nplanner's schedule:\n" << describe(g.cell, s);
      EXPECT_EQ(s.status, schedule::Status::optimal) << "not proven optimal within the node budget";
      by_search += result->stats.exhaustive;
      most_nodes = std::max(most_nodes, result->stats.nodes);

      Exhaustive search(g.cell, state);
      const long exhaustive = search.optimum(20'000'000);
      if (exhaustive < 0) {
        ++skipped;
        continue;
      }
      ++compared;
      EXPECT_EQ(s.makespan, static_cast<double>(exhaustive))
          << "planner vs exhaustive search\nplanner's schedule:\n"
          << describe(g.cell, s) << "exhaustive search's schedule:\n"
          << search.best_schedule();
      EXPECT_LE(s.lower_bound, static_cast<double>(exhaustive)) << "the planner's lower bound exceeds the optimum";
    }
  }
  std::cerr << "differential from a state: " << cases << " states of " << cells - too_short << " cells (" << done
            << " done, " << running << " running tasks in all; " << too_short << " cells too short to cut); "
            << compared << " compared with the exhaustive search (" << skipped << " over its node budget); "
            << by_search << " proven by the planner's exact search, the others by its lower bound; at most "
            << most_nodes << " search nodes\n";
  EXPECT_GE(compared, cases * 9 / 10);
}
