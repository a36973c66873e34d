// The executor: dispatching a plan reproduces it with mean durations, the same seed gives the same run, and a
// run through the example scenario (three contingencies, one with disassembly, one generated and reviewed)
// ends with every task done once, none on an agent while it is away, and each undone task redone.
#include "repository_fixtures.hpp"
#include "test_support.hpp"

#include <mend/execute/pipeline.hpp>
#include <mend/execute/trace.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/repository/files.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <set>

namespace mend {
namespace {

struct Recorder final : execute::Observer {
  std::vector<execute::TraceEvent> events;
  void on(const execute::TraceEvent& e) override { events.push_back(e); }
  [[nodiscard]] std::vector<std::string> kinds(const std::string& kind) const {
    std::vector<std::string> out;
    for (const auto& e : events)
      if (e.kind == kind) out.push_back(e.task);
    return out;
  }
};

const model::Cell& atv() {
  static const model::Cell cell = test::repo::example_cell("cells/atv.yaml");
  return cell;
}

execute::Procure no_procedures() {
  return [](const model::Cell&, const model::ExecutionState&, const model::Contingency& c,
            const std::string&) -> std::expected<execute::Approval, model::Error> {
    model::Error e;
    e.message = "nobody wrote one for " + c.name;
    return std::unexpected(e);
  };
}

using SeededRepository = test::repo::SeededAtv;

TEST(Executor, WithMeanDurationsAndNoEventsTheRunIsThePlan) {
  Recorder trace;
  auto r = execute::run(atv(), {.name = "quiet"}, no_procedures(), {.sample_durations = false}, {&trace});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(r->complete) << r->stopped;
  EXPECT_DOUBLE_EQ(r->makespan, r->nominal.schedule.makespan);
  EXPECT_EQ(r->tasks_done, atv().atomic_tasks().size());
  EXPECT_EQ(trace.kinds("done").size(), atv().atomic_tasks().size());
  EXPECT_EQ(trace.events.back().kind, "end");
}

TEST(Executor, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  auto makespan = [](std::uint64_t seed) {
    Recorder trace;
    auto r = execute::run(atv(), {.name = "quiet"}, no_procedures(), {.seed = seed}, {&trace});
    EXPECT_TRUE(r && r->complete);
    std::string text;
    for (const auto& e : trace.events) text += e.kind + e.task + e.agent + std::to_string(e.time) + "\n";
    return std::pair{r ? r->makespan : 0.0, text};
  };
  const auto a = makespan(3), b = makespan(3), c = makespan(4);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first) << "the ATV cell has random durations";
}

TEST(Executor, APlansSpreadUnderSampledDurationsSurroundsItsMeanMakespan) {
  auto r = execute::run(atv(), {.name = "quiet"}, no_procedures(), {.sample_durations = false});
  ASSERT_TRUE(r && r->complete);
  const auto d = execute::makespan_distribution(r->nominal, 200, 1);
  EXPECT_EQ(d.samples, 200u);
  EXPECT_LT(d.min, r->nominal.schedule.makespan);
  EXPECT_GT(d.max, r->nominal.schedule.makespan);
  EXPECT_NEAR(d.mean, r->nominal.schedule.makespan, 0.05 * r->nominal.schedule.makespan);
  EXPECT_LE(d.p90, d.max);
  const auto again = execute::makespan_distribution(r->nominal, 200, 1);
  EXPECT_EQ(again.mean, d.mean) << "the same seeds give the same spread";
}

TEST(Executor, AContingencyWithoutAProcedureStopsTheRunAndSaysWhy) {
  model::Scenario s{.name = "leak",
                    .events = {{.at = 300,
                                .contingencies = {{.name = "engine leak",
                                                   .category = model::Category::part,
                                                   .failed = "L_screw_upper_cover",
                                                   .part = "engine"}}}}};
  auto r = execute::run(atv(), s, no_procedures(), {});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_FALSE(r->complete);
  EXPECT_NE(r->stopped.find("nobody wrote one for engine leak"), std::string::npos) << r->stopped;
}

TEST(Executor, TheExampleScenarioEndsWithEveryTaskDoneOnceAndNothingOnAnAbsentAgent) {
  SeededRepository seeded;
  auto scenario = io::read_scenario(test::source_dir() / "examples/scenarios/atv_run/scenario.yaml", atv());
  ASSERT_TRUE(scenario) << scenario.error().str();
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  execute::RepositoryPipeline pipeline(seeded.repo, case_based, reader,
                                       {.reviewer = execute::simulated_reviewer({}, "simulated reviewer", 7)});
  Recorder trace;
  execute::RunOptions options{.seed = 7};
  options.recover.plan.time_limit_s = 2;
  auto r = execute::run(atv(), *scenario, pipeline.procure(), options, {&trace});
  ASSERT_TRUE(r) << r.error().str();
  ASSERT_TRUE(r->complete) << r->stopped;
  ASSERT_EQ(r->handled.size(), 3u);
  EXPECT_GT(r->handled[1].resumed, r->handled[1].detected) << "the generated procedure waited for its review";
  EXPECT_NE(r->handled[1].origins[0].find("case-based"), std::string::npos) << r->handled[1].origins[0];
  EXPECT_GT(r->handled[2].undo, 0u) << "the engine leak needs disassembly";

  // Every task of the final cell is done, each started and finished once; a failed attempt is history.
  std::map<std::string, int> done;
  for (const auto& t : trace.kinds("done")) ++done[t];
  for (const auto& [task, count] : done) EXPECT_EQ(count, 1) << task;
  const std::set<std::string> failed(trace.kinds("failed").begin(), trace.kinds("failed").end());
  for (model::NodeId t : r->cell.atomic_tasks()) {
    const std::string& name = r->cell.node(t).name;
    EXPECT_EQ(r->state.status(t), model::TaskStatus::done) << name;
    EXPECT_TRUE(done.contains(name) || failed.contains(name)) << name << " was never run";
  }
  // The redo copies the engine leak's recovery derived were all run.
  std::size_t redone = 0;
  for (const auto& [task, count] : done) redone += task.starts_with("redo-");
  EXPECT_GE(redone, r->handled[2].redo);
  // The children of an independent node never ran at the same time.
  for (model::NodeId n : r->cell.preorder()) {
    if (r->cell.node(n).kind != model::NodeKind::independent) continue;
    const auto& kids = r->cell.node(n).children;
    for (std::size_t i = 0; i < kids.size(); ++i)
      for (std::size_t j = i + 1; j < kids.size(); ++j)
        for (model::NodeId a : r->cell.atomic_tasks(kids[i]))
          for (model::NodeId b : r->cell.atomic_tasks(kids[j])) {
            const auto& pa = r->state.tasks.at(a);
            const auto& pb = r->state.tasks.at(b);
            EXPECT_TRUE(*pa.end <= *pb.start || *pb.end <= *pa.start)
                << r->cell.node(a).name << " and " << r->cell.node(b).name << " overlap";
          }
  }
  // No task ran on an agent while it was away.
  for (const auto& u : r->state.unavailable)
    for (const auto& [id, p] : r->state.tasks)
      if (p.agent == u.agent && p.start && p.end) {
        EXPECT_FALSE(*p.start < u.until.value_or(1e18) && *p.end > u.from) << r->cell.node(id).name;
      }
}

// check_run, the trace check behind the golden runs of mend eval: a sound run has no findings, and a trace
// with a task done twice or started while its agent was away is caught.
TEST(Executor, TheTraceCheckFindsWhatASoundRunNeverDoes) {
  SeededRepository seeded;
  auto scenario = io::read_scenario(test::source_dir() / "examples/scenarios/atv_run/scenario.yaml", atv());
  ASSERT_TRUE(scenario) << scenario.error().str();
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  execute::RepositoryPipeline pipeline(seeded.repo, case_based, reader, {});
  execute::TraceRecorder trace;
  execute::RunOptions options{.seed = 7};
  options.recover.plan.time_limit_s = 2;
  auto r = execute::run(atv(), *scenario, pipeline.procure(), options, {&trace});
  ASSERT_TRUE(r && r->complete);
  EXPECT_EQ(execute::check_run(*r, trace.events), std::vector<std::string>{});

  auto events = trace.events;
  const execute::TraceEvent done =
      *std::ranges::find_if(events, [](const execute::TraceEvent& e) { return e.kind == "done"; });
  events.push_back(done);
  ASSERT_FALSE(r->state.unavailable.empty()) << "the scenario takes arm_C1 away";
  const auto& away = r->state.unavailable.front();
  events.push_back({.time = away.from + 1, .kind = "start", .task = "X", .agent = r->cell.agent(away.agent).name});
  const auto findings = execute::check_run(*r, events);
  ASSERT_EQ(findings.size(), 2u);
  EXPECT_EQ(findings[0], done.task + " was done twice");
  EXPECT_NE(findings[1].find("X started at"), std::string::npos) << findings[1];
  EXPECT_NE(findings[1].find("which was away then"), std::string::npos) << findings[1];
}

TEST(Scenario, ProblemsAreNamedAtTheirPlace) {
  test::TempDir dir;
  const auto file = dir.file("s.yaml",
                             "name: bad\nevents:\n  - at: 300\n    agent_back: nobody\n  - at: 100\n"
                             "    contingency: {name: x, failed: nowhere}\n    colour: red\n");
  auto s = io::read_scenario(file, atv());
  ASSERT_FALSE(s);
  const std::string text = s.error().details.str();
  for (const char* part : {"s.yaml:4:17: error: agent 'nobody' is not in the cell", "s.yaml:5:9: error: event at 100 s",
                           "failed node 'nowhere' is not in the cell", "unknown key 'colour'"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  // An event that is not a map as the first one (found by fuzz_scenario: no event to compare the next with).
  auto first_not_a_map = io::read_scenario(dir.file("n.yaml", "events:\n  - 5\n  - {at: 3, agent_back: arm_C1}\n"), atv());
  ASSERT_FALSE(first_not_a_map);
  EXPECT_NE(first_not_a_map.error().details.str().find("n.yaml:2:5: error: an event must be a map"), std::string::npos)
      << first_not_a_map.error().details.str();
}

// The executor at its edges: a plan made while Ctrl-C came is neither taken nor logged (a resumed run makes
// it anew), a logged plan is taken all the same, and an agent coming back that was never away changes nothing.
std::size_t count(const execute::TraceRecorder& trace, const std::string& kind) {
  return static_cast<std::size_t>(
      std::count_if(trace.events.begin(), trace.events.end(), [&](const auto& e) { return e.kind == kind; }));
}

TEST(ExecutorEdges, APlanMadeWhileCtrlCCameIsNeitherTakenNorLogged) {
  std::atomic<bool> cancel{true};  // Ctrl-C came while the first plan was made
  std::vector<schedule::Schedule> logged;
  execute::RunOptions options{.sample_durations = false};
  options.recover.plan.cancel = &cancel;
  options.on_plan = [&](const schedule::Schedule& s) -> std::expected<void, model::Error> {
    logged.push_back(s);
    return {};
  };
  execute::TraceRecorder trace;
  auto r = execute::run(atv(), {.name = "quiet"}, no_procedures(), options, {&trace});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(r->interrupted);
  EXPECT_FALSE(r->complete);
  EXPECT_TRUE(logged.empty()) << "a plan the planner may have cut short was logged";
  EXPECT_EQ(count(trace, "replan"), 0u);
  EXPECT_EQ(count(trace, "start"), 0u);
}

TEST(ExecutorEdges, AResumedRunTakesItsLoggedPlanEvenAfterCtrlC) {
  std::vector<schedule::Schedule> logged;
  execute::RunOptions first{.sample_durations = false};
  first.on_plan = [&](const schedule::Schedule& s) -> std::expected<void, model::Error> {
    logged.push_back(s);
    return {};
  };
  ASSERT_TRUE(execute::run(atv(), {.name = "quiet"}, no_procedures(), first));
  ASSERT_EQ(logged.size(), 1u);

  std::atomic<bool> cancel{true};
  execute::RunOptions resumed{.sample_durations = false, .logged_plans = logged};
  resumed.recover.plan.cancel = &cancel;
  execute::TraceRecorder trace;
  auto r = execute::run(atv(), {.name = "quiet"}, no_procedures(), resumed, {&trace});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(r->interrupted);
  EXPECT_EQ(count(trace, "replan"), 1u) << "the logged nominal plan is taken";
}

TEST(ExecutorEdges, AnAgentBackThatWasNeverAwayIsIgnored) {
  model::Scenario late{.name = "late"};
  late.events.push_back({.at = 1e5, .agent_back = "arm_C1"});  // after every task is done
  late.events.push_back({.at = 2e5, .agent_back = "arm_C1"});
  execute::TraceRecorder trace;
  auto r = execute::run(atv(), late, no_procedures(), {.sample_durations = false}, {&trace});
  ASSERT_TRUE(r) << r.error().str();
  EXPECT_TRUE(r->complete) << r->stopped;
  EXPECT_EQ(count(trace, "replan"), 1u) << "only the nominal plan";
  EXPECT_EQ(count(trace, "agent_back"), 0u);
  ASSERT_EQ(count(trace, "ignored"), 2u);
  const auto ignored = std::find_if(trace.events.begin(), trace.events.end(), [](const auto& e) { return e.kind == "ignored"; });
  EXPECT_EQ(ignored->agent, "arm_C1");
  EXPECT_EQ(ignored->detail, "agent arm_C1 is back but was not away");
  EXPECT_DOUBLE_EQ(r->makespan, r->nominal.schedule.makespan) << "the late events change nothing";
}

}  // namespace
}  // namespace mend
