// The flexible job-shop benchmark: Brandimarte's mk01-mk15 (../shared/fjsp/brandimarte, read in the FJSP
// text format, never copied into the project; skipped with a message when absent). Per instance: the best
// known value or bounds (instances.json), mend's static bounds (the best without and with the assignment load),
// mend's makespan, bound, gap to the best known and time to its best schedule for each time limit and
// thread count, every schedule checked by the independent checker, and MiniZinc + Gecode on the exported
// model.
// Usage: bench_fjsp [--seconds 10,60] [--threads 1,2] [--instances mk01,mk04] [--gecode-limit S (0: none)]
//                   [--dir DIR]
#include "gecode.hpp"

#include <mend/check/check.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/planner.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace mend;

namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

struct BestKnown {
  double lower = 0;
  double upper = 0;  // the optimum when lower == upper
  [[nodiscard]] std::string str() const {
    return lower == upper ? fixed(upper, 0) : fixed(lower, 0) + "–" + fixed(upper, 0);
  }
};

BestKnown best_known(const nlohmann::json& instance) {
  if (instance.contains("optimum") && !instance["optimum"].is_null()) {
    const double v = instance["optimum"].get<double>();
    return {v, v};
  }
  const auto& b = instance.at("bounds");
  return {b.at("lower").get<double>(), b.at("upper").get<double>()};
}

int usage() {
  std::cerr << "usage: bench_fjsp [--seconds 10,60] [--threads 1,2] [--instances mk01,mk04] [--gecode-limit S] "
               "[--dir DIR]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> seconds{10, 60};
  std::vector<std::uint32_t> threads{1, 2};
  std::vector<std::string> only;
  int gecode_limit_s = 60;
  std::filesystem::path dir = std::filesystem::path(MEND_SHARED_DIR) / "fjsp" / "brandimarte";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage();
    const std::string value = argv[++i];
    if (arg == "--seconds") {
      seconds.clear();
      for (const auto& s : split(value)) seconds.push_back(std::max(0.1, std::atof(s.c_str())));
    } else if (arg == "--threads") {
      threads.clear();
      for (const auto& s : split(value)) threads.push_back(static_cast<std::uint32_t>(std::clamp(std::atoi(s.c_str()), 1, 64)));
    } else if (arg == "--instances") {
      only = split(value);
    } else if (arg == "--gecode-limit") {
      gecode_limit_s = std::max(0, std::atoi(value.c_str()));
    } else if (arg == "--dir") {
      dir = value;
    } else {
      return usage();
    }
  }
  if (seconds.empty() || threads.empty()) return usage();
  std::ifstream index(dir / "instances.json");
  if (!index) {
    std::cout << "bench_fjsp: skipped: " << (dir / "instances.json").string()
              << " is absent (the Brandimarte instances are not beside the checkout)\n";
    return 0;
  }
  const auto instances = nlohmann::json::parse(index);
  const bool gecode = gecode_limit_s > 0 && bench::have_minizinc();

  std::cout << "| instance | tasks | best known | mend's bounds: before the assignment load / with it (ms) |";
  std::string rule = "|---|---|---|---|";
  for (double s : seconds)
    for (auto t : threads) {
      std::cout << " mend " << fixed(s, 0) << " s, " << t << (t == 1 ? " thread" : " threads")
                << ": makespan (bound) gap, time to best |";
      rule += "---|";
    }
  std::cout << " Gecode " << (gecode ? std::to_string(gecode_limit_s) + " s" : std::string("(not run)")) << " |\n"
            << rule << "---|\n";
  int checker_failures = 0;
  for (const auto& instance : instances) {
    const std::string name = instance.at("name");
    if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
    auto loaded = io::load_cell(dir / (name + ".txt"));
    if (!loaded) {
      std::cerr << "bench_fjsp: " << loaded.error().str() << "\n";
      return 1;
    }
    const model::Cell& cell = loaded->cell;
    const BestKnown best = best_known(instance);
    const auto clock = std::chrono::steady_clock::now();
    const auto bounds = schedule::lower_bounds(cell, {});
    const double bounds_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - clock).count();
    const double before = std::max({bounds.critical_path, bounds.agent_load, bounds.fractional_load, bounds.subtree,
                                    bounds.weighted_load, bounds.energetic, bounds.one_machine});
    std::cout << "| " << name << " | " << cell.atomic_tasks().size() << " | " << best.str() << " | "
              << fixed(before, 0) << " / " << fixed(bounds.best, 0) << " (" << fixed(bounds_ms, 0) << ") |"
              << std::flush;
    for (double s : seconds)
      for (auto t : threads) {
        auto result = schedule::plan(cell, {}, {.time_limit_s = s, .seed = 1, .threads = t});
        if (!result) {
          std::cerr << "bench_fjsp: " << name << ": " << result.error().message << "\n";
          return 1;
        }
        const auto& sc = result->schedule;
        const auto checked = check::check_schedule(cell, {}, sc);
        checker_failures += checked.has_errors();
        std::cout << " " << fixed(sc.makespan, 0) << (sc.status == schedule::Status::optimal ? " optimal" : "")
                  << " (" << fixed(sc.lower_bound, 0) << ") " << fixed(100 * (sc.makespan - best.upper) / best.upper, 1)
                  << " %, " << fixed(result->stats.time_to_best_s, 1) << " s"
                  << (checked.has_errors() ? ", CHECKER: " + std::to_string(checked.error_count()) + " violations" : "")
                  << " |" << std::flush;
      }
    std::string gecode_cell = "-";
    if (gecode) {
      const auto g = bench::gecode_makespan(cell, gecode_limit_s);
      gecode_cell = g.makespan < 0 ? "no schedule" : std::to_string(g.makespan) + (g.proven ? " optimal" : "");
    }
    std::cout << " " << gecode_cell << " |" << std::endl;
  }
  std::cout << "\none run each (seed 1); gap = (makespan - best known upper) / best known upper; bound = the "
               "planner's proven lower bound; every schedule checked by the independent checker: "
            << (checker_failures == 0 ? "all feasible" : std::to_string(checker_failures) + " with violations")
            << "\nGecode column: "
            << (gecode ? "MiniZinc + Gecode on `mend export-model --format minizinc`, " + std::to_string(gecode_limit_s) +
                             " s, one run"
                       : std::string("not run (--gecode-limit 0, or minizinc not installed)"))
            << "\n";
  return checker_failures == 0 ? 0 : 1;
}
