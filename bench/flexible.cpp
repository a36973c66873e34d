// The flexible-cell benchmark: generated lines where most tasks can go to two or three agents
// (generate_flexible_cell, 40 tasks per product) at 1, 2, 3 and 6 products, and the generated
// 1000- and 10000-task cells of bench_schedule. Per cell: the bound from the load and structure
// bounds alone, with the flexible-cell bounds, and the propagation bound the 10 s search computed below
// its best schedule; which bound decides, mend's makespan after 1 s and 10 s (and 10 s with two
// threads) and its gap to the bounds, and MiniZinc + Gecode on the exported model.
// Usage: bench_flexible [--quick] [--no-minizinc] [--gecode-limit S]
#include "gecode.hpp"

#include <mend/schedule/bounds.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>
#include <mend/schedule/products.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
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
};

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

// The named bound that gives the best one.
std::string deciding(const schedule::Bounds& b) {
  const std::pair<const char*, double> named[] = {
      {"critical_path", b.critical_path}, {"agent_load", b.agent_load}, {"fractional_load", b.fractional_load},
      {"subtree", b.subtree}, {"weighted_load", b.weighted_load}, {"energetic", b.energetic},
      {"one_machine", b.one_machine}, {"assignment_load", b.assignment_load},
  };
  for (const auto& [name, value] : named)
    if (value == b.best) return name;
  return "?";
}

double before_new_bounds(const schedule::Bounds& b) {
  return std::max({b.critical_path, b.agent_load, b.fractional_load, b.subtree});
}

std::string percent(double makespan, double bound) {
  return bound > 0 ? fixed(100 * (makespan - bound) / bound, 1) + " %" : "-";
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  bool no_minizinc = false;
  int gecode_limit_s = 60;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") quick = true;
    else if (arg == "--no-minizinc") no_minizinc = true;
    else if (arg == "--gecode-limit" && i + 1 < argc) gecode_limit_s = std::max(1, std::atoi(argv[++i]));
    else {
      std::cerr << "usage: bench_flexible [--quick] [--no-minizinc] [--gecode-limit S]\n";
      return 2;
    }
  }
  const bool gecode = !quick && !no_minizinc && bench::have_minizinc();
  std::vector<Instance> instances;
  const auto product = schedule::generate_flexible_cell({.tasks = 40, .seed = 1});
  for (int n : {1, 2, 3, 6}) {
    auto cell = schedule::replicate_products(product, n);
    if (!cell) {
      std::cerr << "bench: " << cell.error().message << "\n";
      return 1;
    }
    instances.push_back({"flexible, " + std::to_string(n) + " product" + (n > 1 ? "s" : ""), *cell});
  }
  instances.push_back({"generated 1000 tasks, 10 agents",
                       schedule::generate_cell({.tasks = 1000, .agents = 10, .max_capable = 4, .seed = 1000})});
  instances.push_back({"generated 10000 tasks, 50 agents",
                       schedule::generate_cell({.tasks = 10000, .agents = 50, .max_capable = 4, .seed = 10000})});

  std::cout << "| cell | tasks | bound before | flexible bounds | propagation | deciding bound | bounds (ms) | mend 1 s | mend 10 s | "
               "mend 10 s, 2 threads | gap 10 s to bound before | gap 10 s to best bound | Gecode " << gecode_limit_s << " s |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& instance : instances) {
    const auto clock = std::chrono::steady_clock::now();
    const auto bounds = schedule::lower_bounds(instance.cell, {});
    const double bounds_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - clock).count();
    const bool big = instance.cell.atomic_tasks().size() > 2000;
    std::string at[2] = {"-", "-"};
    double last = 0;
    double propagation = 0;  // the last run's
    double proven = 0;       // the last run's lower bound (the exact search's or propagation's proof included)
    const double limits[2] = {1, 10};
    for (int l = 0; l < (quick ? 1 : 2); ++l) {
      auto result = schedule::plan(instance.cell, {}, {.time_limit_s = limits[l], .seed = 1});
      if (!result) {
        std::cerr << "bench: " << instance.name << ": " << result.error().message << "\n";
        return 1;
      }
      last = result->schedule.makespan;
      propagation = result->stats.propagation_bound;
      proven = result->schedule.lower_bound;
      at[l] = fixed(last, 0) + (result->schedule.status == schedule::Status::optimal ? " optimal" : "");
    }
    std::string two_threads = "-";
    if (!quick) {
      auto result = schedule::plan(instance.cell, {}, {.time_limit_s = 10, .seed = 1, .threads = 2});
      if (result)
        two_threads = fixed(result->schedule.makespan, 0) +
                      (result->schedule.status == schedule::Status::optimal ? " optimal" : "");
    }
    std::string gecode_cell = "-";
    if (gecode && !big) {
      const auto g = bench::gecode_makespan(instance.cell, gecode_limit_s);
      gecode_cell = g.makespan < 0 ? "no schedule" : std::to_string(g.makespan) + (g.proven ? " optimal" : "");
    }
    const double best_bound = std::max(bounds.best, proven);
    std::cout << "| " << instance.name << " | " << instance.cell.atomic_tasks().size() << " | "
              << fixed(before_new_bounds(bounds), 0) << " | " << fixed(bounds.best, 0) << " | "
              << (propagation > 0 ? fixed(propagation, 0) : "-") << " | "
              << (propagation > bounds.best ? "propagation" : deciding(bounds)) << " | " << fixed(bounds_ms, 1) << " | "
              << at[0] << " | " << at[1] << " | " << two_threads << " | " << percent(last, before_new_bounds(bounds)) << " | "
              << percent(last, best_bound) << " | " << gecode_cell << " |" << std::endl;
  }
  std::cout << "\nEach named bound (s):\n\n| cell | critical_path | agent_load | fractional_load | subtree | "
               "weighted_load | energetic | one_machine | assignment_load |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& instance : instances) {
    const auto b = schedule::lower_bounds(instance.cell, {});
    std::cout << "| " << instance.name;
    for (double v : {b.critical_path, b.agent_load, b.fractional_load, b.subtree, b.weighted_load, b.energetic,
                     b.one_machine, b.assignment_load})
      std::cout << " | " << fixed(v, 0);
    std::cout << " |\n";
  }
  std::cout << "\none run each (seed 1), 2 cores shared; gaps use the last limit run ("
            << (quick ? "1 s, --quick" : "10 s") << ")\n"
            << "Gecode column: MiniZinc + Gecode on `mend export-model --format minizinc`, " << gecode_limit_s
            << " s, one run" << (gecode ? "" : " (skipped: --quick, --no-minizinc or minizinc not installed)")
            << "; not run on the 10000-task cell\n";
  return 0;
}
