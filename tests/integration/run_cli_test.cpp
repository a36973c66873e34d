// `mend run`: the ATV example cell through the example scenario with the seed set as its repository; the
// result as JSON, the JSON-lines trace and the Gantt chart of the run; bad scenarios refused at their place.
#include "chat_server.hpp"
#include "run_support.hpp"

#include <chrono>
#include <random>
#include <sstream>

using namespace mend::test;


TEST(RunCli, TheExampleScenarioRunsToTheEndWithItsTraceAndChart) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const auto trace = dir.path / "trace.jsonl", gantt = dir.path / "run.html", report = dir.path / "report.html";
  auto r = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--trace",
                     trace.string(), "--gantt", gantt.string(), "--report", report.string(), "--time-limit", "2",
                     "--samples", "200", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("seed"), 7) << "the scenario's seed";
  ASSERT_EQ(j.at("handled").size(), 3u) << j.dump(2);
  EXPECT_GT(j.at("makespan").get<double>(), j.at("nominal_makespan").get<double>());
  EXPECT_TRUE(contains(j["handled"][1].at("procedures").dump(), "approved by simulated reviewer"));
  EXPECT_TRUE(contains(r.err, "contingency: engine leak (part)")) << r.err;
  // The spread of every plan under sampled durations: the nominal plan and the three re-plans.
  ASSERT_EQ(j.at("robustness").size(), 4u);
  for (const auto& d : j["robustness"]) {
    EXPECT_EQ(d.at("samples"), 200);
    EXPECT_LE(d.at("min").get<double>(), d.at("mean").get<double>() + 1e-6);
    EXPECT_LE(d.at("mean").get<double>(), d.at("max").get<double>() + 1e-6);
    EXPECT_LE(d.at("p90").get<double>(), d.at("max").get<double>());
  }
  EXPECT_LT(j["robustness"][0].at("min").get<double>(), j["robustness"][0].at("max").get<double>())
      << "the ATV cell's durations are random";
  EXPECT_TRUE(contains(j["robustness"][1].at("plan").get<std::string>(), "blocked tasks"));

  std::istringstream lines(read_text(trace));
  std::string line, last;
  std::size_t count = 0;
  while (std::getline(lines, line)) {
    ASSERT_TRUE(nlohmann::json::accept(line)) << line;
    last = line;
    ++count;
  }
  EXPECT_GT(count, 200u);
  EXPECT_EQ(nlohmann::json::parse(last).at("event"), "end");
  EXPECT_TRUE(contains(read_text(gantt), "<svg"));
  // The report: a section per contingency with its procedure, diff and the plans before and after.
  const std::string page = read_text(report);
  for (const char* part : {"<h2>arm_C1 gripper fault at 120 s</h2>", "<h2>engine leak at 800 s</h2>",
                           "def recovery_front_caliper_misaligned():", "approved by simulated reviewer",
                           "tasks blocked until an agent returns", "<h3>the plan after (from 800 s)</h3>"})
    EXPECT_TRUE(contains(page, part)) << part;
  std::size_t charts = 0;
  for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1)) ++charts;
  EXPECT_EQ(charts, 7u) << "before and after each of 3 recoveries, and the run";

  // The run stored the generated procedure as approved by the simulated reviewer, with its attempt.
  r = run_mend({"review", "list", "--status", "approved", "--json", "--repo", repo.string()});
  MEND_ASSERT_JSON(listed, parse_json(r));
  EXPECT_EQ(listed.at("entries").size(), 17u) << "16 seeds and the generated one";
}

TEST(RunCli, ABadScenarioIsRefusedAtItsPlaceAndNothingRuns) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const auto bad = dir.file("bad.yaml", "name: bad\nevents:\n  - at: -5\n    agent_back: arm_C1\n");
  auto r = run_mend({"run", example("atv.yaml"), "--scenario", bad.string(), "--repo", repo.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "bad.yaml:3:9: error: event time -5 is negative")) << r.err;
  r = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", (dir.path / "none.db").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "no repository here")) << r.err;
}

TEST(RunCli, AConfiguredLlmWritesTheProcedureTheRepositoryLacks) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  ChatServer server;
  server.answer("def recovery_front_caliper_misaligned():\n"
                "    toolset.add_node(planning_node, \"recovery-front_caliper_misaligned\", \"sequential\")\n"
                "    toolset.add_node(\"recovery-front_caliper_misaligned\", \"recovery-align_front_calipers\", "
                "\"atomic\", agent=\"arm_G1\", duration=9)\n");
  auto r = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--time-limit", "2",
                     "--json"},
                    {}, {.environment = {{"OPENAI_BASE_URL", server.base_url()}, {"MEND_LLM_MODEL", "loopback"}}});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_TRUE(contains(j["handled"][1].at("procedures").dump(), "llm-code")) << j["handled"][1].dump(2);
  EXPECT_EQ(server.requests().size(), 1u) << "only the contingency without an approved procedure asks the model";
  EXPECT_FALSE(contains(r.err, "no LLM configured")) << r.err;
}

TEST(RunCli, EventsCanComeAsJsonLinesOnStandardInput) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const std::string events =
      "{\"at\": 120, \"contingency\": {\"name\": \"arm_C1 gripper fault\", \"category\": \"agent\", \"agent\": \"arm_C1\"}}\n"
      "\n"
      "{\"at\": 300, \"agent_back\": \"arm_C1\"}\n";
  auto r = run_mend({"run", example("atv.yaml"), "--events", "-", "--repo", repo.string(), "--time-limit", "2", "--json"},
                    events);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("scenario"), "events from standard input");
  EXPECT_EQ(j.at("handled").size(), 1u);
  r = run_mend({"run", example("atv.yaml"), "--events", "-", "--repo", repo.string()},
               "{\"at\": 120, \"agent_back\": \"arm_C1\"}\n{\"at\": 3, \"agent_back\": \"zz\"}\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "-:2:8: error: event at 3 s comes after one at 120 s")) << r.err;
  EXPECT_TRUE(contains(r.err, "-:2:25: error: agent 'zz' is not in the cell")) << r.err;
  r = run_mend({"run", example("atv.yaml"), "--repo", repo.string()});
  EXPECT_EQ(r.exit_code, 2) << "neither --scenario nor --events";
}

TEST(RunCli, APersonAtTheTerminalRejectsOneCandidateAndApprovesTheNext) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  auto r = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--review",
                     "terminal", "--reviewer", "alice", "--time-limit", "2", "--json"},
                    "the arm should not back off\ny\n");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_TRUE(contains(j["handled"][1].at("procedures").dump(), "approved by alice")) << j["handled"][1].dump(2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '?'), 2) << "two candidates were shown:\n" << r.err;
  r = run_mend({"review", "list", "--status", "rejected", "--json", "--repo", repo.string()});
  MEND_ASSERT_JSON(rejected, parse_json(r));
  ASSERT_EQ(rejected.at("entries").size(), 1u);
  EXPECT_TRUE(contains(rejected.dump(), "the arm should not back off")) << rejected.dump(2);
  // With nothing to read, every candidate is rejected and the run stops, saying so.
  TempDir other;
  seed_repository(other.path / "mend.db");
  r = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", (other.path / "mend.db").string(),
                "--review", "terminal", "--reviewer", "alice", "--time-limit", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "every candidate was rejected")) << r.out;
}

// Crash safety: the run is killed (SIGKILL) at random moments, resumed from its log, and must end with the
// very trace an uninterrupted run of the same seed writes, and the same approvals stored.
TEST(RunCli, AKilledRunResumesToTheTraceOfAnUninterruptedRun) {
  TempDir dir;
  const auto seeded = dir.path / "seed.db";
  seed_repository(seeded);
  auto run_to = [&](const std::filesystem::path& repo, const std::filesystem::path& trace, double kill_after_s) {
    std::filesystem::copy_file(seeded, repo, std::filesystem::copy_options::overwrite_existing);
    return run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--trace",
                     trace.string(), "--time-limit", "2"},
                    {}, {.kill_after_s = kill_after_s});
  };
  auto approved = [](const std::filesystem::path& repo) {
    auto r = run_mend({"review", "list", "--status", "approved", "--json", "--repo", repo.string()});
    return nlohmann::json::parse(r.out).at("entries").size();
  };
  const auto whole_trace = dir.path / "whole.jsonl";
  const auto started = std::chrono::steady_clock::now();
  auto whole = run_to(dir.path / "whole.db", whole_trace, 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_TRUE(contains(whole.err, "run 1 is logged in")) << whole.err;
  const std::string expected = read_text(whole_trace);

  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> moment(0.02 * run_s, run_s);
  std::size_t resumed = 0, before_start = 0, after_end = 0;
  for (int kill = 0; kill < 16; ++kill) {
    const auto repo = dir.path / ("killed" + std::to_string(kill) + ".db");
    const auto trace = dir.path / ("resumed" + std::to_string(kill) + ".jsonl");
    auto killed = run_to(repo, trace, moment(rng));
    if (killed.exit_code != 128 + 9) {
      ASSERT_EQ(killed.exit_code, 0) << killed.err;
      ++after_end;
      continue;
    }
    auto again = run_mend({"run", "--resume", "1", "--repo", repo.string(), "--trace", trace.string()});
    if (again.exit_code != 0 && contains(again.err, "has no run 1")) {
      ++before_start;  // killed before the run was logged: nothing of it happened
      continue;
    }
    if (again.exit_code != 0 && contains(again.err, "nothing to resume")) {
      ++after_end;  // killed after the run's log was closed, while the process was ending
      EXPECT_EQ(approved(repo), approved(dir.path / "whole.db")) << "kill " << kill;
      continue;
    }
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_text(trace), expected) << "kill " << kill;
    EXPECT_EQ(approved(repo), approved(dir.path / "whole.db")) << "kill " << kill;
    auto twice = run_mend({"run", "--resume", "1", "--repo", repo.string()});
    EXPECT_EQ(twice.exit_code, 2);
    EXPECT_TRUE(contains(twice.err, "nothing to resume")) << twice.err;
    ++resumed;
  }
  std::cout << "kill -9 test: 16 kills in a " << run_s << " s run: " << resumed << " resumed to the same trace, "
            << before_start << " before the run was logged, " << after_end << " after its end\n";
  EXPECT_GE(resumed, 4u) << "too few kills landed inside the run";
}

// A run resumes only on the cell it started with: changed files are refused, and nothing is appended.
TEST(RunCli, AResumedRunRefusesACellThatChanged) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  const std::string original = read_text(example("atv.yaml"));
  const auto cell = dir.file("atv.yaml", original);
  const std::vector<std::string> args = {"run", cell.string(), "--scenario", run_scenario(), "--repo", repo.string(),
                                         "--time-limit", "2"};
  // The kill moments are fractions of a whole run, measured here: a sanitizer build runs many times slower.
  seed_repository(repo);
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(run_mend(args).exit_code, 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  bool unfinished = false;
  for (int attempt = 0; attempt < 20 && !unfinished; ++attempt) {
    std::filesystem::remove(repo);
    seed_repository(repo);
    auto killed = run_mend(args, {}, {.kill_after_s = run_s * (0.3 + 0.03 * attempt)});
    unfinished = killed.exit_code == 128 + 9 && contains(killed.err, "run 1 is logged");
  }
  ASSERT_TRUE(unfinished) << "no kill landed inside the run";
  // A real change: an agent renamed, so the file gives another cell.
  std::string renamed = original;
  for (std::size_t p = renamed.find("arm_C1"); p != std::string::npos; p = renamed.find("arm_C1", p + 1))
    renamed.replace(p, 6, "arm_Cx");
  dir.file("atv.yaml", renamed);
  auto refused = run_mend({"run", "--resume", "1", "--repo", repo.string()});
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_TRUE(contains(refused.err, "is no longer the one run 1 started with")) << refused.err;
  dir.file("atv.yaml", original);
  auto resumed = run_mend({"run", "--resume", "1", "--repo", repo.string()});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(contains(resumed.err, "logged events are replayed first")) << resumed.err;
}
