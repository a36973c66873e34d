// The engine benchmark: the authors' instances, multi-product another_atv, a re-plan after a
// failure, a small cell only the exact search proves, and seeded generated cells; one table with makespan, bound, status, time to first and
// to best schedule (medians of several runs) beside the reference figures.
// Usage: bench_schedule [--quick] [--runs N] [--no-minizinc]
#include "gecode.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/products.hpp>
#include <mend/schedule/replay.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace mend;

namespace {

struct Instance {
  std::string name;
  model::Cell cell;
  model::ExecutionState state;
  double time_limit_s = 10;
  std::string reference;  // the known optimum or figure to compare with
  std::string target;     // what the issue asks for
  std::function<bool(const schedule::PlanResult&)> met;
  bool minizinc = false;  // also solve it with MiniZinc + Gecode (when installed) for the ratio column
};

struct Row {
  std::string name;
  std::size_t tasks = 0;
  std::size_t agents = 0;
  double makespan = 0, bound = 0, gap = 0, first_ms = 0, best_ms = 0, total_ms = 0;
  std::string status, reference, target;
  bool met = false;
  int runs = 0;
  std::string gecode = "-";  // MiniZinc + Gecode makespan after its limit, and its ratio to ours
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2);
}

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

// `runs` runs with seeds 1..runs; when each of them takes under 0.5 s, `fast_runs` in all: how many
// rounds a proof needs varies with the seed, and a median of 3 is then mostly luck.
Row measure(const Instance& instance, int runs, int fast_runs) {
  Row row{.name = instance.name, .reference = instance.reference, .target = instance.target};
  row.tasks = instance.cell.atomic_tasks().size();
  row.agents = instance.cell.agents.size();
  std::vector<double> makespan, first, best, total;
  bool all_met = true;
  for (int r = 0; r < runs; ++r) {
    auto result = schedule::plan(instance.cell, instance.state,
                                 {.time_limit_s = instance.time_limit_s, .seed = static_cast<std::uint64_t>(r + 1)});
    if (!result) {
      row.status = "error: " + result.error().message;
      return row;
    }
    makespan.push_back(result->schedule.makespan);
    first.push_back(result->stats.time_to_first_s * 1e3);
    best.push_back(result->stats.time_to_best_s * 1e3);
    total.push_back(result->stats.total_s * 1e3);
    row.bound = result->schedule.lower_bound;
    row.status = std::string(to_string(result->schedule.status));
    all_met = all_met && instance.met(*result);
    if (r + 1 == runs && runs < fast_runs && *std::max_element(total.begin(), total.end()) < 500) runs = fast_runs;
  }
  row.makespan = median(makespan);
  row.gap = row.bound > 0 ? (row.makespan - row.bound) / row.bound : 0;
  row.first_ms = median(first);
  row.best_ms = median(best);
  row.total_ms = median(total);
  row.met = all_met;
  row.runs = runs;
  return row;
}

// Whole seconds as integers, others with the tenths they need (a re-plan from 364.5 s ends at 800.5 s).
std::string seconds(double v) { return fixed(v, v == std::floor(v) ? 0 : 1); }

std::function<bool(const schedule::PlanResult&)> optimal_value_within(double value, double ms) {
  return [=](const schedule::PlanResult& r) {
    return r.schedule.status == schedule::Status::optimal && r.schedule.makespan == value &&
           r.stats.time_to_best_s * 1e3 <= ms;
  };
}

std::optional<model::Cell> load(const std::filesystem::path& file) {
  auto loaded = io::load_cell(file, {.compat = io::Compat::authors});
  if (!loaded) {
    std::cerr << "bench: cannot read " << file << ": " << loaded.error().str() << "\n";
    return std::nullopt;
  }
  return loaded->cell;
}

// The lowest common ancestor of two nodes of one HTN.
model::NodeId common_ancestor(const model::Cell& cell, model::NodeId a, model::NodeId b) {
  std::vector<model::NodeId> up;
  for (auto n = a; n.valid(); n = cell.node(n).parent) up.push_back(n);
  for (auto n = b; n.valid(); n = cell.node(n).parent)
    if (std::find(up.begin(), up.end(), n) != up.end()) return n;
  return {};
}

// The re-plan state: 30 tasks done and 2 running. The ATV's optimal schedule never runs two tasks
// while 30-39 are done (the chassis line is one chain there), but the HTN allows it. So: the first pair
// of tasks (in the schedule's order) that may run side by side on different agents, the tasks the HTN
// puts before them, and more tasks in the schedule's order (never after the pair) until 30 are done;
// done tasks keep the schedule's times, and the pair starts when the last of them ends, on agents of
// their own, half a second before now.
std::optional<model::ExecutionState> thirty_done_two_running(const model::Cell& cell, const schedule::Schedule& s) {
  constexpr std::size_t wanted = 30;
  std::vector<const schedule::Assignment*> order;
  for (const auto& a : s.assignments) order.push_back(&a);
  std::sort(order.begin(), order.end(), [](auto* x, auto* y) { return x->start < y->start; });
  auto before = [&](const schedule::Assignment* x, const schedule::Assignment* y) {
    return cell.precedes(x->task, y->task);
  };
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const auto *a = order[i], *b = order[j];
      if (before(a, b) || before(b, a) || a->agent == b->agent) continue;
      if (cell.node(common_ancestor(cell, a->task, b->task)).kind == model::NodeKind::independent) continue;
      std::vector<const schedule::Assignment*> done;
      auto is_done = [&](const schedule::Assignment* x) { return std::find(done.begin(), done.end(), x) != done.end(); };
      auto addable = [&](const schedule::Assignment* x) {
        if (x == a || x == b || is_done(x) || before(a, x) || before(b, x)) return false;
        return std::all_of(order.begin(), order.end(), [&](auto* y) { return !before(y, x) || is_done(y); });
      };
      // The pair's predecessors first (in the schedule's order each has its own before it), then others.
      for (auto* x : order)
        if ((before(x, a) || before(x, b)) && addable(x)) done.push_back(x);
      for (auto* x : order)
        if (done.size() < wanted && addable(x)) done.push_back(x);
      if (done.size() != wanted || std::any_of(order.begin(), order.end(), [&](auto* y) {
            return (before(y, a) || before(y, b)) && !is_done(y);
          }))
        continue;
      model::ExecutionState state;
      double last = 0;
      for (auto* x : done) {
        state.tasks[x->task] = {model::TaskStatus::done, x->agent, x->start, x->end};
        last = std::max(last, x->end);
      }
      state.now = last + 0.5;
      state.tasks[a->task] = {model::TaskStatus::running, a->agent, last, {}};
      state.tasks[b->task] = {model::TaskStatus::running, b->agent, last, {}};
      if (a->end - a->start > 0.5 && b->end - b->start > 0.5) return state;
    }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int runs = 3;
  bool no_minizinc = false;
  const bool have_minizinc = bench::have_minizinc();
  constexpr int gecode_limit_s = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") quick = true;
    else if (arg == "--no-minizinc") no_minizinc = true;
    else if (arg == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else {
      std::cerr << "usage: bench_schedule [--quick] [--runs N] [--no-minizinc]\n";
      return 2;
    }
  }
  std::vector<Instance> instances;
  const std::filesystem::path lockheed = std::filesystem::path(MEND_SHARED_DIR) / "lockheed";
  if (!std::filesystem::is_directory(lockheed)) {
    std::cout << "note: " << lockheed.string() << " is absent: the authors' instances are skipped\n";
  } else {
    if (auto paper = load(lockheed / "atv_paper" / "problem_description_ATV.yaml")) {
      instances.push_back({"atv_paper (compat authors)", *paper, {}, 10, "800 optimal", "800, optimal, <= 100 ms",
                           optimal_value_within(800, 100), true});
      auto first = schedule::plan(*paper, {}, {});
      auto override_cell = *paper;
      const auto wheel = override_cell.find_node("stationI_fasten_wheel44");
      const auto r12 = override_cell.find_agent("I_r12");
      if (wheel && r12) {
        override_cell.node(*wheel).capabilities = {{*r12, model::Duration::fixed(6), {}}};
        instances.push_back({"atv_paper, fasten_wheel44 = 6 s on I_r12", override_cell, {}, 10, "806 optimal",
                             "806, optimal, <= 100 ms", optimal_value_within(806, 100)});
      }
      // Re-plan: 30 tasks done and 2 running when one of them fails.
      if (first) {
        if (const auto state = thirty_done_two_running(*paper, first->schedule)) {
          auto failed = *state;
          for (auto& [task, progress] : failed.tasks)
            if (progress.status == model::TaskStatus::running) {
              progress = {model::TaskStatus::failed, progress.agent, progress.start, failed.now};
              break;
            }
          instances.push_back({"re-plan atv_paper at " + fixed(failed.now, 1) +
                                   " s (30 done, 2 running; one of them fails)",
                               *paper, failed, 10, "-", "optimal, <= 50 ms", [](const schedule::PlanResult& r) {
                                 return r.schedule.status == schedule::Status::optimal &&
                                        r.stats.total_s * 1e3 <= 50;
                               }});
        } else {
          std::cout << "note: no state with 30 done and 2 running was found; the re-plan row is skipped\n";
        }
      }
    }
    if (auto study = load(lockheed / "atv_case_study" / "current_problem_description_ATV.yaml"))
      instances.push_back({"atv_case_study (compat authors)", *study, {}, 10, "892 optimal (paper: 915)",
                           "892, optimal, <= 100 ms", optimal_value_within(892, 100)});
    if (auto another = load(lockheed / "another_atv" / "problem_description_toy.yaml")) {
      const double optimum[] = {248, 495, 741, 988, 1235, 1480, 1728};
      const double cpsat[] = {248, 515, 1060, 1415, 1902, 2965, 2519};
      for (int n = 1; n <= 7; ++n) {
        auto products = schedule::replicate_products(*another, n);
        if (!products) continue;
        instances.push_back({"another_atv N=" + std::to_string(n), *products, {}, 2,
                             fixed(optimum[n - 1], 0) + " (CP-SAT 60 s: " + fixed(cpsat[n - 1], 0) + ")",
                             fixed(optimum[n - 1], 0) + ", optimal, <= 2 s",
                             optimal_value_within(optimum[n - 1], 2000), n <= 3 || n == 6});
      }
      for (int n : {10, 20}) {
        auto products = schedule::replicate_products(*another, n);
        if (!products) continue;
        instances.push_back({"another_atv N=" + std::to_string(n), *products, {}, 5, "load bound",
                             "within 1 % of the bound, <= 5 s", [](const schedule::PlanResult& r) {
                               return r.schedule.gap() <= 0.01 && r.stats.time_to_best_s <= 5;
                             }});
      }
    }
  }
  // A small generated cell whose bounds are 5 % short of the optimum: the exact search proves it.
  instances.push_back({"generated 12 tasks, 4 agents (exact search)",
                       schedule::generate_cell({.tasks = 12, .agents = 4, .max_capable = 2, .max_children = 4, .seed = 32}),
                       {}, 10, "-", "proven optimal", [](const schedule::PlanResult& r) {
                         return r.schedule.status == schedule::Status::optimal && r.stats.exhaustive;
                       },
                       true});
  // Generated cells: several capable agents per task, every node kind.
  const double generated_limit = quick ? 2 : 10;
  instances.push_back({"generated 1000 tasks, 10 agents",
                       schedule::generate_cell({.tasks = 1000, .agents = 10, .max_capable = 4, .seed = 1000}), {},
                       generated_limit, "-", "within 1 % of the bound after 10 s",
                       [](const schedule::PlanResult& r) { return r.schedule.gap() <= 0.01; }});
  instances.push_back({"generated 10000 tasks, 50 agents",
                       schedule::generate_cell({.tasks = 10000, .agents = 50, .max_capable = 4, .seed = 10000}), {},
                       generated_limit, "-", "first schedule <= 1 s",
                       [](const schedule::PlanResult& r) { return r.stats.time_to_first_s <= 1; }});

  std::cout << "| instance | tasks | agents | makespan | bound | gap | status | first (ms) | best (ms) | total (ms) | runs | "
               "reference | target | met | Gecode " << gecode_limit_s << " s (ratio) |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& instance : instances) {
    Row row = measure(instance, quick ? 1 : runs, quick ? 1 : std::max(runs, 31));
    if (instance.minizinc && have_minizinc && !no_minizinc && !quick) {
      const auto [gecode, proven] = bench::gecode_makespan(instance.cell, gecode_limit_s);
      row.gecode = gecode < 0 ? "no schedule" : std::to_string(gecode) + (proven ? " optimal" : "") + " (" +
                                                    fixed(static_cast<double>(gecode) / row.makespan, 3) + ")";
    }
    std::cout << "| " << row.name << " | " << row.tasks << " | " << row.agents << " | " << seconds(row.makespan)
              << " | " << seconds(row.bound) << " | " << fixed(100 * row.gap, 2) << " % | " << row.status << " | "
              << fixed(row.first_ms, 2) << " | " << fixed(row.best_ms, 2) << " | " << fixed(row.total_ms, 1) << " | "
              << row.runs << " | " << row.reference << " | " << row.target << " | " << (row.met ? "yes" : "**no**") << " | " << row.gecode
              << " |" << std::endl;
  }
  std::cout << "\nmedians of the runs column (seeds 1..; " << (quick ? 1 : runs) << " runs, " << (quick ? 1 : std::max(runs, 31))
            << " when each takes under 0.5 s), 2 cores shared; times are wall clock\n";
  std::cout << "Gecode column: MiniZinc + Gecode on `mend export-model --format minizinc`, " << gecode_limit_s
            << " s, one run; ratio = its makespan / mend's"
            << (have_minizinc ? (quick || no_minizinc ? " (skipped: --quick / --no-minizinc)" : "") : " (minizinc is not installed)")
            << "\n";
  return 0;
}
