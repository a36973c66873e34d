// The console under load (docs/performance.md): `mend serve`'s server in process on loopback, with the ATV
// example running through its scenario (an expert thread approves the generated procedure), 50 clients on
// the event stream, and reads at a fixed total rate for a fixed time. Prints per endpoint the requests, the
// errors and the latency percentiles, and what the stream clients received.
// Usage: bench_console_load [--seconds S] [--rate R] [--streams N]
#include <mend/evaluate/evaluation.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/serve/console.hpp>
#include <mend/usecase/run_session.hpp>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace mend;
using Clock = std::chrono::steady_clock;

const char* viewer = "viewer-secret-0123456789";
const char* expert = "expert-secret-0123456789";
const char* operator_ = "operator-secret-0123456789";

httplib::Headers bearer(const char* secret) { return {{"Authorization", std::string("Bearer ") + secret}}; }

double percentile(std::vector<double> xs, double p) {
  if (xs.empty()) return 0;
  std::sort(xs.begin(), xs.end());
  return xs[std::min(xs.size() - 1, static_cast<std::size_t>(p * static_cast<double>(xs.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 60, rate = 200;
  int streams = 50;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--rate")) rate = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--streams")) streams = std::atoi(argv[i + 1]);
  }
  const std::filesystem::path source = MEND_SOURCE_DIR;
  std::optional<io::LoadedCell> loaded;
  auto suite = io::read_suite(source / "examples/suites/atv.yaml",
                              [&](const std::filesystem::path& p) -> std::expected<const model::Cell*, model::Error> {
                                auto c = io::load_cell(p);
                                if (!c) return std::unexpected(c.error());
                                loaded = std::move(*c);
                                return &loaded->cell;
                              });
  if (!suite) {
    std::cerr << suite.error().str() << "\n";
    return 2;
  }
  const auto folder = std::filesystem::temp_directory_path() / ("mend-console-load-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  auto repo = repository::Repository::open(folder / "mend.db");
  if (!repo || !evaluate::seed_repository(*repo, *suite, loaded->cell, {})) {
    std::cerr << "cannot prepare the repository\n";
    return 2;
  }
  // The console's run as `mend serve` starts it: the ATV run scenario, reviewed by the bench's expert, offline.
  usecase::RunRequest request;
  request.cell = {.path = (source / "examples/cells/atv.yaml").string()};
  request.scenario_file = (source / "examples/scenarios/atv_run/scenario.yaml").string();
  request.seed = 7;
  request.time_limit_s = 2;
  request.review = usecase::ReviewMode::person;
  request.llm.offline = true;
  auto inputs = usecase::read_run_inputs(std::move(request));
  if (!inputs) {
    std::cerr << "cannot read the run: " << inputs.error().error.str() << "\n";
    return 2;
  }
  auto session = usecase::RunSession::start(std::move(*inputs), {&*repo, (folder / "mend.db").string(), {}});
  if (!session) {
    std::cerr << "cannot start the run: " << session.error().error.str() << "\n";
    return 2;
  }
  auto tokens = serve::parse_tokens(std::string("viewer v ") + viewer + "\nexpert e " + expert + "\noperator o " +
                                        operator_ + "\n",
                                    "bench");
  // The run lasts about as long as the measurement: 1350 cell seconds at this speed.
  const double speed = 1400 / seconds;
  serve::Console console(std::move(*session), *repo, {.port = 0, .speed = speed, .tokens = *tokens});
  const int port = *console.start();
  httplib::Client control("127.0.0.1", port);
  control.Post("/api/run/start", bearer(operator_), "", "application/json");

  std::atomic<bool> stop{false};
  // The expert: approves whatever waits, after a second.
  std::thread approver([&] {
    httplib::Client c("127.0.0.1", port);
    c.set_connection_timeout(2, 0);
    while (!stop) {
      std::this_thread::sleep_for(std::chrono::seconds(1));

      auto r = c.Get("/api/reviews", bearer(expert));
      if (!r || r->status != 200) continue;
      const auto listed = nlohmann::json::parse(r->body);
      for (const auto& review : listed.at("reviews"))
        if (review.at("state") == "waiting")
          c.Post("/api/reviews/" + std::to_string(review.at("id").get<int>()) + "/approve", bearer(expert),
                 std::string("{}"), "application/json");
    }
  });
  // The stream clients: each counts the trace events it receives.
  std::vector<std::size_t> received(static_cast<std::size_t>(streams), 0);
  std::atomic<int> stream_failures{0};
  std::vector<std::thread> listeners;
  for (int i = 0; i < streams; ++i)
    listeners.emplace_back([&, i] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(30, 0);
      auto r = c.Get("/api/stream", bearer(viewer), [&](const char* data, std::size_t n) {
        const std::string_view chunk(data, n);
        for (std::size_t at = chunk.find("event: trace"); at != std::string_view::npos;
             at = chunk.find("event: trace", at + 1))
          ++received[static_cast<std::size_t>(i)];
        return !stop.load();
      });
      if (!r && r.error() != httplib::Error::Canceled) ++stream_failures;
    });
  // The readers: a fixed total rate over the read endpoints, round robin.
  const std::vector<std::string> paths{"/api/status", "/api/events?since=0", "/api/cell", "/api/gantt.svg",
                                       "/api/schedule", "/api/reviews"};
  const int readers = 4;
  std::mutex m;
  std::map<std::string, std::vector<double>> latency_ms;
  std::map<std::string, int> errors;
  std::vector<std::thread> workers;
  const auto begin = Clock::now();
  for (int w = 0; w < readers; ++w)
    workers.emplace_back([&, w] {
      httplib::Client c("127.0.0.1", port);
      const auto period = std::chrono::duration<double>(readers / rate);
      auto next = Clock::now();
      for (std::size_t k = static_cast<std::size_t>(w); Clock::now() - begin < std::chrono::duration<double>(seconds);
           k += readers) {
        std::this_thread::sleep_until(next);
        next += std::chrono::duration_cast<Clock::duration>(period);
        const std::string& path = paths[k % paths.size()];
        const auto t0 = Clock::now();
        auto r = c.Get(path, bearer(viewer));
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        std::lock_guard lock(m);
        latency_ms[path].push_back(ms);
        if (!r || r->status != 200) ++errors[path];
      }
    });
  for (auto& t : workers) t.join();
  const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
  stop = true;
  auto status = control.Get("/api/status", bearer(viewer));
  console.stop();
  for (auto& t : listeners) t.join();
  approver.join();
  std::filesystem::remove_all(folder);

  std::printf("console load: %d stream clients, reads at %.0f/s for %.0f s on loopback (the run at %.1f cell s per s)\n",
              streams, rate, seconds, speed);
  std::printf("%-22s %9s %7s %9s %9s %9s %9s\n", "endpoint", "requests", "errors", "p50 ms", "p90 ms", "p99 ms", "max ms");
  std::vector<double> all;
  int all_errors = 0;
  for (const auto& path : paths) {
    const auto& xs = latency_ms[path];
    all.insert(all.end(), xs.begin(), xs.end());
    all_errors += errors[path];
    std::printf("%-22s %9zu %7d %9.2f %9.2f %9.2f %9.2f\n", path.c_str(), xs.size(), errors[path], percentile(xs, 0.5),
                percentile(xs, 0.9), percentile(xs, 0.99), percentile(xs, 1.0));
  }
  std::printf("%-22s %9zu %7d %9.2f %9.2f %9.2f %9.2f\n", "all", all.size(), all_errors, percentile(all, 0.5),
              percentile(all, 0.9), percentile(all, 0.99), percentile(all, 1.0));
  const auto [least, most] = std::minmax_element(received.begin(), received.end());
  std::printf("achieved %.1f reads/s; stream clients: %d, failures %d, trace events received per client %zu to %zu\n",
              static_cast<double>(all.size()) / elapsed, streams, stream_failures.load(), *least, *most);
  if (status && status->status == 200) std::printf("run at the end: %s\n", status->body.c_str());
  return all_errors == 0 && stream_failures == 0 ? 0 : 1;
}
