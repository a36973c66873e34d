// The robust-plan benchmark (`mend schedule --robust`): on the project's example cells, the P90 makespan over
// 1000 runs on sampled durations of the plan that is optimal on mean durations, next to that of the robust
// choice, with the same 1000 seeds for both. Prints one row per cell.
// Usage: bench_robust [--samples N] [--seconds S]
#include <mend/execute/robust.hpp>
#include <mend/io/cell_io.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  using namespace mend;
  std::size_t samples = 1000;
  double seconds = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--samples") == 0) samples = std::strtoul(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--seconds") == 0) seconds = std::strtod(argv[i + 1], nullptr);
  }
  std::printf("%-14s %9s %9s %9s %9s  %-44s %9s %9s %9s %9s %8s %7s\n", "cell", "makespan", "mean", "P90", "max",
              "robust choice (planned on)", "makespan", "mean", "P90", "max", "P90 gain", "time s");
  for (const char* name : {"atv", "toy"}) {
    auto loaded = io::load_cell(std::string(MEND_SOURCE_DIR) + "/examples/cells/" + name + ".yaml");
    if (!loaded) {
      std::printf("%-14s %s\n", name, loaded.error().str().c_str());
      return 1;
    }
    const model::Cell& cell = loaded->cell;
    const auto t = std::chrono::steady_clock::now();
    const schedule::PlanOptions plan{.time_limit_s = seconds};
    auto nominal = schedule::plan(cell, {}, plan);
    if (!nominal) return 1;
    auto choice = execute::choose_robust(cell, {}, nominal->schedule, plan,
                                         {.samples = samples, .seed = 1, .time_limit_s = seconds});
    if (!choice) {
      std::printf("%-14s %s\n", name, choice.error().str().c_str());
      return 1;
    }
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    const auto& n = choice->nominal;
    const auto& c = choice->chosen;
    std::printf("%-14s %9.1f %9.1f %9.1f %9.1f  %-44.44s %9.1f %9.1f %9.1f %9.1f %7.2f%% %7.1f\n", cell.name.c_str(),
                n.schedule.makespan, n.spread.mean, n.spread.p90, n.spread.max, c.origin.c_str(), c.schedule.makespan,
                c.spread.mean, c.spread.p90, c.spread.max, 100 * (n.spread.p90 - c.spread.p90) / n.spread.p90, took);
  }
  return 0;
}
