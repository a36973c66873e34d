// The large-input benchmark: a generated 200 000-node HTN cell (native YAML and JSON) loaded, validated and
// given a first schedule, and a 20 MB YAML list of numbers read up to the value limit. Each case runs in its
// own child process so its peak resident memory (getrusage) is its own. Prints one table.
// Usage: bench_large_input [--nodes N] [--list-mb M]
#include <mend/io/cell_io.hpp>
#include <mend/io/document.hpp>
#include <mend/model/validate.hpp>
#include <mend/schedule/planner.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace mend;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// A cell of `nodes` HTN nodes: a parallel root over sequential subassemblies of ten atomic tasks, each task
// doable by two of eight robots. Written as native YAML or JSON (same content).
void write_cell(const std::filesystem::path& path, std::size_t nodes, bool json) {
  std::ofstream out(path);
  const std::size_t groups = (nodes - 1) / 11;  // each group: one sequential node and ten tasks
  const int robots = 8;
  if (json) {
    out << "{\"mend\": 1, \"name\": \"large\", \"agents\": [";
    for (int r = 0; r < robots; ++r) out << (r ? ", " : "") << "{\"id\": \"r" << r << "\", \"kind\": \"robot\"}";
    out << "],\n\"htn\": {\"id\": \"root\", \"type\": \"parallel\", \"children\": [\n";
    for (std::size_t g = 0; g < groups; ++g) {
      out << (g ? ",\n" : "") << "{\"id\": \"sub" << g << "\", \"type\": \"sequential\", \"children\": [";
      for (int t = 0; t < 10; ++t)
        out << (t ? ", " : "") << "{\"id\": \"sub" << g << "_task" << t << "\", \"type\": \"atomic\", \"agents\": {\"r"
            << (g + t) % robots << "\": " << 2 + t % 5 << ", \"r" << (g + t + 3) % robots << "\": " << 3 + t % 4
            << "}}";
      out << "]}";
    }
    out << "]}}\n";
    return;
  }
  out << "mend: 1\nname: large\nagents:\n";
  for (int r = 0; r < robots; ++r) out << "  - {id: r" << r << ", kind: robot}\n";
  out << "htn:\n  id: root\n  type: parallel\n  children:\n";
  for (std::size_t g = 0; g < groups; ++g) {
    out << "    - id: sub" << g << "\n      type: sequential\n      children:\n";
    for (int t = 0; t < 10; ++t)
      out << "        - {id: sub" << g << "_task" << t << ", type: atomic, agents: {r" << (g + t) % robots << ": "
          << 2 + t % 5 << ", r" << (g + t + 3) % robots << ": " << 3 + t % 4 << "}}\n";
  }
}

struct Figures {
  char status[160] = {};
  double load_s = 0, load_mib = 0, validate_s = 0, validate_mib = 0, first_s = 0, first_mib = 0;
  double makespan = 0;
  std::size_t nodes = 0;
};

// Runs one step, recording its wall time and the peak memory so far.
template <class Step>
auto timed(double& seconds, double& mib, Step step) {
  const auto t = Clock::now();
  auto result = step();
  seconds = seconds_since(t);
  mib = peak_rss_mib();
  return result;
}

Figures run_cell(const std::filesystem::path& path) {
  Figures f;
  auto loaded = timed(f.load_s, f.load_mib, [&] { return io::load_cell(path); });
  if (!loaded) {
    std::snprintf(f.status, sizeof f.status, "load failed: %.140s", loaded.error().message.c_str());
    return f;
  }
  f.nodes = loaded->cell.nodes.size();
  auto problems = timed(f.validate_s, f.validate_mib, [&] { return model::validate(loaded->cell); });
  if (problems.has_errors()) {
    std::snprintf(f.status, sizeof f.status, "invalid: %zu errors", problems.error_count());
    return f;
  }
  // The first complete schedule: the planner is stopped as soon as it has one.
  std::atomic<bool> stop{false};
  auto result = timed(f.first_s, f.first_mib, [&] {
    return schedule::plan(loaded->cell, {},
                          {.time_limit_s = 600, .cancel = &stop,
                           .on_improvement = [&](const schedule::Schedule&) { stop = true; }});
  });
  if (!result) {
    std::snprintf(f.status, sizeof f.status, "plan failed: %.140s", result.error().message.c_str());
    return f;
  }
  f.makespan = result->schedule.makespan;
  std::snprintf(f.status, sizeof f.status, "%s", "ok");
  return f;
}

Figures run_list(const std::filesystem::path& path) {
  Figures f;
  auto doc = timed(f.load_s, f.load_mib, [&] { return io::read_document(path); });
  const std::string what = doc ? std::string("read") : doc.error().details.items.empty()
                                                           ? doc.error().message
                                                           : "refused [" + doc.error().details.items[0].code + "]";
  std::snprintf(f.status, sizeof f.status, "%.150s", what.c_str());
  return f;
}

// Runs `body` in a child process and returns what it measured.
template <class Body>
Figures in_child(Body body) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) std::exit(2);
  const pid_t child = fork();
  if (child == 0) {
    close(pipe_fds[0]);
    Figures f = body();
    if (write(pipe_fds[1], &f, sizeof f) != static_cast<ssize_t>(sizeof f)) _exit(2);
    _exit(0);
  }
  close(pipe_fds[1]);
  Figures f;
  if (read(pipe_fds[0], &f, sizeof f) != static_cast<ssize_t>(sizeof f))
    std::snprintf(f.status, sizeof f.status, "%s", "the child process died (out of memory?)");
  close(pipe_fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return f;
}

double mib(const std::filesystem::path& p) { return static_cast<double>(std::filesystem::file_size(p)) / (1 << 20); }

}  // namespace

int main(int argc, char** argv) {
  std::size_t nodes = 200'000;
  double list_mb = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--nodes") == 0) nodes = std::strtoul(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--list-mb") == 0) list_mb = std::strtod(argv[i + 1], nullptr);
  }
  const auto dir = std::filesystem::temp_directory_path() / ("mend-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);

  std::printf("%-22s %9s %8s %10s %9s %11s %10s %9s %10s  %s\n", "case", "input MiB", "load s", "load MiB",
              "valid. s", "valid. MiB", "1st sch. s", "1st MiB", "MiB/input", "status");
  for (bool json : {false, true}) {
    const auto path = dir / (json ? "large.json" : "large.yaml");
    write_cell(path, nodes, json);
    const Figures f = in_child([&] { return run_cell(path); });
    const double peak = std::max({f.load_mib, f.validate_mib, f.first_mib});
    const double seconds = f.load_s + f.validate_s + f.first_s;
    std::printf("%-22s %9.1f %8.2f %10.0f %9.2f %11.0f %10.2f %9.0f %10.1f  %s (%zu nodes, makespan %.0f s; "
                "targets: %.1f s <= 10 s %s, %.0f MiB <= 1024 MiB %s, %.1fx <= 20x %s)\n",
                (std::to_string(nodes) + "-node cell " + (json ? "JSON" : "YAML")).c_str(), mib(path), f.load_s,
                f.load_mib, f.validate_s, f.validate_mib, f.first_s, f.first_mib, peak / mib(path), f.status,
                f.nodes, f.makespan, seconds, seconds <= 10 ? "met" : "MISSED", peak, peak <= 1024 ? "met" : "MISSED",
                peak / mib(path), peak / mib(path) <= 20 ? "met" : "MISSED");
  }
  {
    const auto path = dir / "numbers.yaml";
    {
      std::ofstream out(path);
      const auto bytes = static_cast<std::size_t>(list_mb * 1e6);
      std::size_t written = 0;
      for (std::size_t i = 0; written < bytes; ++i) {
        const std::string line = "- " + std::to_string(i % 1000) + "\n";
        out << line;
        written += line.size();
      }
    }
    const Figures f = in_child([&] { return run_list(path); });
    std::printf("%-22s %9.1f %8.2f %10.0f %9s %11s %10s %9s %10.1f  %s (target: %.1fx <= 20x %s)\n",
                "YAML list of numbers", mib(path), f.load_s, f.load_mib, "-", "-", "-", "-", f.load_mib / mib(path),
                f.status, f.load_mib / mib(path), f.load_mib / mib(path) <= 20 ? "met" : "MISSED");
  }
  std::filesystem::remove_all(dir);
  return 0;
}
