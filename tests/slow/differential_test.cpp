// Differential test: on many small random cells (every node kind, 2-4 agents, <= 12 tasks, extra
// precedences) the planner proves an optimum, and it equals the optimum of a plain exhaustive search
// written here and, where MiniZinc is installed, the optimum Gecode finds on `mend export-model`'s model. Every planner
// schedule passes the independent checker.
#include <mend/check/check.hpp>
#include <mend/export/model_export.hpp>
#include <mend/model/validate.hpp>
#include <mend/schedule/planner.hpp>

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

// Exhaustive search over semi-active schedules: tasks are placed one at a time, each at its earliest
// feasible start on a chosen agent, in non-decreasing (start, task) order. Some optimal schedule is
// reproduced this way (left-shift any optimal schedule until placing its tasks in start order changes
// nothing), so the minimum over all branches is the optimum. Returns -1 when the node budget runs out.
class Exhaustive {
 public:
  explicit Exhaustive(const model::Cell& cell) : cell_(cell) {
    tasks_ = cell.atomic_tasks();
    const std::size_t n = tasks_.size();
    index_.assign(cell.nodes.size(), -1);
    for (std::size_t i = 0; i < n; ++i) index_[tasks_[i].index()] = static_cast<int>(i);
    preds_.assign(n, {});
    conflict_.assign(n, std::vector<bool>(n, false));
    for (NodeId id : cell.preorder()) {
      const auto& node = cell.node(id);
      std::vector<std::vector<int>> under;
      for (NodeId c : node.children) {
        under.emplace_back();
        for (NodeId t : cell.atomic_tasks(c)) under.back().push_back(index_[t.index()]);
      }
      for (std::size_t a = 0; a < under.size(); ++a)
        for (std::size_t b = a + 1; b < under.size(); ++b)
          for (int i : under[a])
            for (int j : under[b]) {
              if (node.kind == NodeKind::sequential) preds_[static_cast<std::size_t>(j)].push_back(i);
              if (node.kind == NodeKind::independent)
                conflict_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
                    conflict_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = true;
            }
    }
    for (const auto& p : cell.precedences)
      preds_[static_cast<std::size_t>(index_[p.after.index()])].push_back(index_[p.before.index()]);
    min_dur_.assign(n, std::numeric_limits<int>::max());
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& c : cell.node(tasks_[i]).capabilities)
        min_dur_[i] = std::min(min_dur_[i], static_cast<int>(c.duration->mean()));
    // Longest chain of fastest durations after each task (a static tail bound).
    tail_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) tail(static_cast<int>(i));
    for (int d : min_dur_) min_work_ += d;
  }

  long optimum(long node_budget) {
    budget_ = node_budget;
    const std::size_t n = tasks_.size();
    placed_.assign(n, false);
    start_.assign(n, 0);
    end_.assign(n, 0);
    agent_.assign(n, -1);
    best_ = std::numeric_limits<int>::max();
    dfs(-1, -1, 0, 0, 0);
    return budget_ < 0 ? -1 : best_;
  }

 private:
  int tail(int i) {
    auto& t = tail_[static_cast<std::size_t>(i)];
    if (t >= 0) return t;
    t = 0;
    for (std::size_t j = 0; j < tasks_.size(); ++j)
      for (int p : preds_[j])
        if (p == i) t = std::max(t, min_dur_[j] + tail(static_cast<int>(j)));
    return t;
  }

  void dfs(int last_start, int last_task, int makespan, std::size_t count, int work_done) {
    if (--budget_ < 0) return;
    const std::size_t n = tasks_.size();
    if (count == n) {
      best_ = std::min(best_, makespan);
      return;
    }
    const int agents = static_cast<int>(cell_.agents.size());
    int bound = std::max(makespan, (work_done + remaining_min_work_ + agents - 1) / agents);
    for (std::size_t i = 0; i < n; ++i)
      if (!placed_[i] && eligible(i)) bound = std::max(bound, ready(i) + min_dur_[i] + tail_[i]);
    if (bound >= best_) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed_[i] || !eligible(i)) continue;
      const int r = ready(i);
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
        dfs(s, static_cast<int>(i), std::max(makespan, s + d), count + 1, work_done + d);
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
  // The first start >= r where task i on agent a overlaps neither a's tasks nor tasks it is independent of.
  int earliest(std::size_t i, int a, int d, int r) const {
    std::vector<int> candidates{r};
    for (std::size_t j = 0; j < tasks_.size(); ++j)
      if (placed_[j] && (agent_[j] == a || conflict_[i][j]) && end_[j] > r) candidates.push_back(end_[j]);
    std::sort(candidates.begin(), candidates.end());
    for (int s : candidates) {
      bool free = true;
      for (std::size_t j = 0; j < tasks_.size() && free; ++j)
        if (placed_[j] && (agent_[j] == a || conflict_[i][j]) && s < end_[j] && start_[j] < s + d) free = false;
      if (free) return s;
    }
    return candidates.back();  // unreachable: after every conflicting task ends, the slot is free
  }

  const model::Cell& cell_;
  std::vector<NodeId> tasks_;
  std::vector<int> index_;
  std::vector<std::vector<int>> preds_;
  std::vector<std::vector<bool>> conflict_;
  std::vector<int> min_dur_, tail_;
  int min_work_ = 0;
  int remaining_min_work_ = 0;
  std::vector<bool> placed_;
  std::vector<int> start_, end_, agent_;
  int best_ = 0;
  long budget_ = 0;

 public:
  void reset_work() { remaining_min_work_ = min_work_; }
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

}  // namespace

TEST(Differential, PlannerOptimumEqualsExhaustiveSearchAndMiniZinc) {
  const bool minizinc = have_minizinc();
  if (!minizinc) std::cerr << "minizinc is not installed: comparing with the exhaustive search only\n";
  int compared = 0, with_minizinc = 0, minizinc_open = 0, skipped = 0, by_search = 0;
  const std::uint64_t cells = std::getenv("MEND_DIFF_CELLS") ? std::stoull(std::getenv("MEND_DIFF_CELLS")) : 100;
  for (std::uint64_t seed = 1; seed <= cells; ++seed) {
    auto g = random_cell(seed);
    SCOPED_TRACE(g.description);
    ASSERT_TRUE(model::validate(g.cell).items.empty()) << model::validate(g.cell).str();
    schedule::PlanOptions options;
    options.time_limit_s = 1;  // ample for <= 12 tasks; keeps the suite within minutes
    options.seed = seed;
    auto result = schedule::plan(g.cell, {}, options);
    ASSERT_TRUE(result) << result.error().str();
    const auto& s = result->schedule;
    auto checked = check::check_schedule(g.cell, {}, s);
    EXPECT_FALSE(checked.has_errors()) << checked.str();
    // Proven either by the lower bound or, where the bound is not tight, by the engine's exact search.
    EXPECT_EQ(s.status, schedule::Status::optimal) << "not proven optimal within 1 s";
    by_search += result->stats.exhaustive;

    Exhaustive search(g.cell);
    search.reset_work();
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
            << " proven by the planner's exact search, the others by its lower bound\n";
  EXPECT_GE(compared, static_cast<int>(cells * 9 / 10));
}
