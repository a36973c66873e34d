// The run session without any front end: a run's request is what its log's header keeps (its own field
// names; the command line's older headers still resume), a run ends logged and finished, a stopped run
// resumes to the trace of an uninterrupted one (events from outside included), a resumed run checks that its
// cell is the logged one, and a person reviews through the front end's hook.
#include "repository_fixtures.hpp"
#include "test_support.hpp"

#include <mend/execute/journal.hpp>
#include <mend/execute/trace.hpp>
#include <mend/usecase/run_session.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>

namespace mend {
namespace {

const std::filesystem::path& examples() {
  static const std::filesystem::path dir = test::source_dir() / "examples";
  return dir;
}

usecase::RunRequest atv_request() {
  usecase::RunRequest r;
  r.cell.path = (examples() / "cells/atv.yaml").string();
  r.scenario_file = (examples() / "scenarios/atv_run/scenario.yaml").string();
  r.time_limit_s = 2;
  r.llm.offline = true;
  return r;
}

usecase::RunLog log_in(repository::Repository& repo) {
  return {&repo, "mend.db", [](repository::RunId id) { return "resume " + std::to_string(id); }};
}

// Every trace line the run gave its observers.
struct Lines final : execute::Observer {
  std::vector<std::string> lines;
  void on(const execute::TraceEvent& e) override { lines.push_back(execute::trace_line(e)); }
};

// Sets the flag once it has seen `after` events: the run stops there, as with Ctrl-C.
struct StopAfter final : execute::Observer {
  std::size_t after;
  std::atomic<bool> flag{false};
  std::size_t seen = 0;
  explicit StopAfter(std::size_t n) : after(n) {}
  void on(const execute::TraceEvent&) override {
    if (++seen == after) flag = true;
  }
};

std::expected<usecase::RunOutcome, usecase::RunFailure> start_and_run(repository::Repository& repo,
                                                                      usecase::RunRequest request,
                                                                      const usecase::RunHooks& hooks) {
  auto inputs = usecase::read_run_inputs(std::move(request));
  if (!inputs) return std::unexpected(inputs.error());
  auto session = usecase::RunSession::start(std::move(*inputs), log_in(repo));
  if (!session) return std::unexpected(session.error());
  return session->run(hooks);
}

std::vector<std::string> uninterrupted_trace(const usecase::RunRequest& request, usecase::RunHooks hooks = {}) {
  test::repo::SeededAtvRepository seeded;
  Lines lines;
  hooks.observers.push_back(&lines);
  auto outcome = start_and_run(seeded.repo, request, hooks);
  EXPECT_TRUE(outcome) << (outcome ? "" : outcome.error().error.str());
  return lines.lines;
}

}  // namespace

TEST(UsecaseRunRequest, TheHeaderReadsBackAsWritten) {
  usecase::RunRequest r = atv_request();
  r.compat = io::Compat::authors;
  r.seed = 11;
  r.mean_durations = true;
  r.samples = 40;
  r.review = usecase::ReviewMode::person;
  r.reviewer = "alice";
  r.review_delay = {12, 0.25, 99};
  r.llm = {"http://127.0.0.1:9/v1", "m", false, 3, 0.5, 4};
  r.outputs = {"t.jsonl", "g.html", "r.html", true};
  const std::string text = usecase::write_header({r, "{cell}", "events"});
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("request_version"), 1);
  EXPECT_FALSE(j.contains("args")) << "the header names its fields itself, not after the command line's options";
  auto back = usecase::read_header(text);
  ASSERT_TRUE(back) << back.error().str();
  const usecase::RunRequest& b = back->request;
  EXPECT_EQ(b.cell.path, r.cell.path);
  EXPECT_EQ(b.compat, io::Compat::authors);
  EXPECT_EQ(b.scenario_file, r.scenario_file);
  EXPECT_EQ(b.seed, 11u);
  EXPECT_TRUE(b.mean_durations);
  EXPECT_EQ(b.time_limit_s, 2);
  EXPECT_EQ(b.samples, 40u);
  EXPECT_EQ(b.review, usecase::ReviewMode::person);
  EXPECT_EQ(b.reviewer, "alice");
  EXPECT_EQ(b.review_delay.median_s, 12);
  EXPECT_EQ(b.review_delay.cap_s, 99);
  EXPECT_EQ(b.llm.url, r.llm.url);
  EXPECT_EQ(b.llm.repair_rounds, 3);
  EXPECT_EQ(b.llm.seed, 4);
  EXPECT_EQ(b.outputs.report, "r.html");
  EXPECT_TRUE(b.outputs.json);
  EXPECT_EQ(back->cell, "{cell}");
  EXPECT_EQ(back->events_text, "events");
}

TEST(UsecaseRunRequest, AHeaderOfAnotherVersionOrUnreadableIsRefusedWithTheReason) {
  auto newer = usecase::read_header(R"({"request_version": 2, "request": {}})");
  ASSERT_FALSE(newer);
  EXPECT_NE(newer.error().message.find("version 2"), std::string::npos) << newer.error().message;
  auto cut = usecase::read_header(R"({"request_version": 1, "request": {"cell": {}}})");
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error().kind, model::ErrorKind::unreadable);
}

// A header as `mend run` wrote it before the request had names of its own: the command line's option names.
std::string command_line_header(const std::string& cell_json, const std::string& events_text) {
  const usecase::RunRequest r = atv_request();
  const nlohmann::ordered_json args{
      {"paths", {r.cell.path}}, {"htn", ""}, {"task_model", ""}, {"problem", ""}, {"scenario", r.scenario_file},
      {"events", ""}, {"repo", "mend.db"}, {"seed", nullptr}, {"mean_durations", false}, {"trace", ""},
      {"gantt", ""}, {"report", ""}, {"review_median", 30}, {"review_sigma", 0.5}, {"review_cap", 600},
      {"review_mode", "simulated"}, {"reviewer", ""}, {"time_limit", 2}, {"samples", 0}, {"json", false},
      {"llm_url", ""}, {"llm_model", ""}, {"offline", true}, {"repair_rounds", 2}, {"temperature", 0},
      {"llm_seed", nullptr}};
  return nlohmann::ordered_json{{"args", args}, {"compat", "strict"}, {"cell", cell_json}, {"events_text", events_text}}
      .dump();
}

TEST(UsecaseRunSession, ARunWhoseHeaderHasTheCommandLinesOptionNamesResumes) {
  const auto reference = uninterrupted_trace(atv_request());
  test::repo::SeededAtvRepository seeded;
  auto inputs = usecase::read_run_inputs(atv_request());
  ASSERT_TRUE(inputs);
  const std::string cell_json = io::write_native(inputs->cell, io::Syntax::json).value();
  repository::RunId id = 0;
  {
    auto journal = execute::Journal::start(seeded.repo, command_line_header(cell_json, inputs->events_text));
    ASSERT_TRUE(journal) << journal.error().str();
    id = journal->id();
  }  // as if the process was killed before its first event
  auto session = usecase::RunSession::resume(id, {}, log_in(seeded.repo));
  ASSERT_TRUE(session) << session.error().error.str();
  EXPECT_EQ(session->request().time_limit_s, 2);
  EXPECT_EQ(session->seed(), 7u) << "the scenario's seed";
  Lines lines;
  auto outcome = session->run({.observers = {&lines}});
  ASSERT_TRUE(outcome) << outcome.error().error.str();
  EXPECT_TRUE(outcome->result.complete) << outcome->result.stopped;
  EXPECT_EQ(lines.lines, reference);
  auto stored = seeded.repo.run(id);
  ASSERT_TRUE(stored);
  EXPECT_TRUE(stored->finished_at.has_value());
}

TEST(UsecaseRunSession, ARunEndsFinishedWithItsOutputsWritten) {
  test::repo::SeededAtvRepository seeded;
  usecase::RunRequest r = atv_request();
  r.samples = 20;
  r.outputs = {(seeded.dir.path / "run.jsonl").string(), (seeded.dir.path / "run.html").string(),
               (seeded.dir.path / "report.html").string(), false};
  auto outcome = start_and_run(seeded.repo, r, {});
  ASSERT_TRUE(outcome) << outcome.error().error.str();
  EXPECT_TRUE(outcome->result.complete) << outcome->result.stopped;
  ASSERT_EQ(outcome->result.handled.size(), 3u);
  ASSERT_EQ(outcome->spread.size(), 4u) << "the nominal plan and each re-plan";
  EXPECT_EQ(outcome->spread.front().plan, "nominal plan");
  EXPECT_EQ(outcome->spread.front().distribution.samples, 20u);
  EXPECT_NE(test::read_file(seeded.dir.path / "report.html").find("The run as it happened"), std::string::npos);
  EXPECT_NE(test::read_file(seeded.dir.path / "run.html").find("<svg"), std::string::npos);
  const std::string trace = test::read_file(seeded.dir.path / "run.jsonl");
  EXPECT_NE(trace.find(R"("event":"end")"), std::string::npos);
  auto stored = seeded.repo.run(1);
  ASSERT_TRUE(stored);
  EXPECT_TRUE(stored->finished_at.has_value());
  EXPECT_EQ(stored->outcome, "every task done");
  auto header = usecase::read_header(stored->header);
  ASSERT_TRUE(header) << header.error().str();
  EXPECT_TRUE(std::filesystem::path(header->request.cell.path).is_absolute());
  EXPECT_EQ(header->request.samples, 20u);
}

TEST(UsecaseRunSession, AStoppedRunResumesToTheTraceOfAnUninterruptedOne) {
  const auto reference = uninterrupted_trace(atv_request());
  test::repo::SeededAtvRepository seeded;
  StopAfter stop(reference.size() / 2);
  auto first = start_and_run(seeded.repo, atv_request(), {.observers = {&stop}, .cancel = &stop.flag});
  ASSERT_TRUE(first) << first.error().error.str();
  EXPECT_TRUE(first->result.interrupted);
  auto stored = seeded.repo.run(1);
  ASSERT_TRUE(stored);
  EXPECT_FALSE(stored->finished_at.has_value()) << "a stopped run stays resumable";

  {
    auto session = usecase::RunSession::resume(1, {}, log_in(seeded.repo));
    ASSERT_TRUE(session) << session.error().error.str();
    EXPECT_TRUE(session->resumed());
    EXPECT_GT(session->logged_events(), 0u);
    Lines lines;
    auto outcome = session->run({.observers = {&lines}});
    ASSERT_TRUE(outcome) << outcome.error().error.str();
    EXPECT_TRUE(outcome->result.complete);
    EXPECT_EQ(lines.lines, reference);
  }  // the session holds its run while it lives

  auto again = usecase::RunSession::resume(1, {}, log_in(seeded.repo));
  ASSERT_FALSE(again) << "a finished run is not resumed";
  EXPECT_NE(again.error().error.message.find("nothing to resume"), std::string::npos) << again.error().error.message;
}

TEST(UsecaseRunSession, EventsFromOutsideAreLoggedAndReplayedWhenTheRunResumes) {
  // The same run without its scenario: the arm's fault comes from outside, as an operator reports it.
  usecase::RunRequest r = atv_request();
  r.scenario_file.clear();
  test::TempDir dir;
  // One event of its own: an agent back that was never away, ignored.
  r.event_lines_file = dir.file("quiet.jsonl", R"({"at": 1, "agent_back": "arm_C1"})" "\n").string();
  r.seed = 7;
  const model::ScenarioEvent fault{
      .contingencies = {{.name = "arm_C1 gripper fault", .category = model::Category::agent, .agent = "arm_C1"}}};
  const model::ScenarioEvent back{.agent_back = "arm_C1"};
  // The fault at 120 s, the arm back at 150 s (before the work it leaves runs out): the clock stops there,
  // as a console's does when an event comes in.
  auto hooks_reporting = [&](std::size_t& sent) {
    usecase::RunHooks hooks;
    hooks.advance = [](double now, double next) -> std::optional<double> {
      for (double t : {120.0, 150.0})
        if (now < t && t < next) return t;
      return next;
    };
    hooks.incoming = [&sent, fault, back](double now) -> std::vector<model::ScenarioEvent> {
      if (sent == 0 && now >= 120) return ++sent, std::vector{fault};
      if (sent == 1 && now >= 150) return ++sent, std::vector{back};
      return {};
    };
    return hooks;
  };
  std::size_t sent = 0;
  const auto reference = uninterrupted_trace(r, hooks_reporting(sent));
  ASSERT_EQ(sent, 2u) << reference.back();
  EXPECT_NE(std::ranges::count_if(reference, [](const std::string& l) { return l.contains("arm_C1 gripper fault"); }), 0);

  test::repo::SeededAtvRepository seeded;
  std::size_t sent_first = 0;
  StopAfter stop(reference.size() - 10);
  usecase::RunHooks first_hooks = hooks_reporting(sent_first);
  first_hooks.observers = {&stop};
  first_hooks.cancel = &stop.flag;
  auto first = start_and_run(seeded.repo, r, first_hooks);
  ASSERT_TRUE(first) << first.error().error.str();
  ASSERT_TRUE(first->result.interrupted);

  // The resumed run's front end reports nothing: the logged fault is given back at its step.
  auto session = usecase::RunSession::resume(1, {}, log_in(seeded.repo));
  ASSERT_TRUE(session) << session.error().error.str();
  Lines lines;
  usecase::RunHooks quiet;
  quiet.incoming = [](double) { return std::vector<model::ScenarioEvent>{}; };
  quiet.observers = {&lines};
  auto outcome = session->run(quiet);
  ASSERT_TRUE(outcome) << outcome.error().error.str();
  EXPECT_TRUE(outcome->result.complete) << outcome->result.stopped;
  EXPECT_EQ(lines.lines, reference);
}

TEST(UsecaseRunSession, AResumedRunWhoseCellFileChangedIsRefused) {
  test::repo::SeededAtvRepository seeded;
  const std::string text = test::read_file(examples() / "cells/atv.yaml");
  const auto cell = seeded.dir.file("atv.yaml", text);
  usecase::RunRequest r = atv_request();
  r.cell.path = cell.string();
  StopAfter stop(5);
  auto first = start_and_run(seeded.repo, r, {.observers = {&stop}, .cancel = &stop.flag});
  ASSERT_TRUE(first && first->result.interrupted);
  std::string changed = text;
  changed.replace(changed.find("name: atv_line"), 14, "name: atv_other");
  std::ofstream(cell) << changed;
  auto session = usecase::RunSession::resume(1, {}, log_in(seeded.repo));
  ASSERT_FALSE(session);
  EXPECT_EQ(session.error().input, cell.string());
  EXPECT_NE(session.error().error.message.find("no longer the one run 1 started with"), std::string::npos)
      << session.error().error.message;
  auto stored = seeded.repo.run(1);
  ASSERT_TRUE(stored);
  EXPECT_FALSE(stored->finished_at.has_value()) << "the log is left as it was";
}

TEST(UsecaseRunSession, APersonReviewsThroughTheFrontEndsHook) {
  test::repo::SeededAtvRepository seeded;
  usecase::RunRequest r = atv_request();
  r.review = usecase::ReviewMode::person;
  r.reviewer = "alice";
  auto without = start_and_run(seeded.repo, r, {});
  ASSERT_FALSE(without);
  EXPECT_TRUE(without.error().usage);

  test::repo::SeededAtvRepository fresh;
  std::vector<std::string> asked;
  usecase::RunHooks hooks;
  hooks.reviewer = [&](const generate::Candidate&, const model::Contingency& k) {
    asked.push_back(k.name);
    return execute::Verdict{.approve = true, .reviewer = "alice", .reason = "looks right", .delay_s = 5};
  };
  std::vector<std::string> detected;
  hooks.on_detection = [&](const model::Cell&, const model::ExecutionState&, const model::Contingency& k) {
    detected.push_back(k.name);
  };
  auto outcome = start_and_run(fresh.repo, r, hooks);
  ASSERT_TRUE(outcome) << outcome.error().error.str();
  EXPECT_TRUE(outcome->result.complete);
  EXPECT_EQ(asked, std::vector<std::string>{"front caliper misaligned"}) << "the other two are approved entries";
  EXPECT_EQ(detected.size(), 3u);
  EXPECT_NE(outcome->result.handled[1].origins.front().find("approved by alice"), std::string::npos);
}

}  // namespace mend
