// The console's run session (serve/session.hpp) without HTTP: the phases of a run, the review inbox and an
// expert's edit checked at the moment of detection, the node roles of the recovered cell, a stop, and the run
// log: a session stopped in a review is resumed from its log by a new session, which replays what was
// logged (events from outside included) and goes on live.
#include "console_run.hpp"
#include "test_support.hpp"

#include <mend/execute/trace.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/procedure/source.hpp>
#include <mend/serve/session.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <set>

using namespace mend;
using namespace mend::test;

namespace {

struct SessionFixture {
  TempDir dir;
  model::Cell cell;
  std::optional<repository::Repository> repo;

  SessionFixture() {
    cell = io::load_cell(source_dir() / "examples/cells/atv.yaml")->cell;
    repo.emplace(*repository::Repository::open(dir.path / "mend.db"));
    // The project's approved procedures of the ATV line: the first two contingencies have one.
    for (const auto& file : std::filesystem::directory_iterator(source_dir() / "examples/repository")) {
      if (!file.path().filename().string().starts_with("atv_")) continue;
      auto procedures = procedure::read_procedures(file.path().string());
      EXPECT_TRUE(procedures) << procedures.error().str();
      if (!procedures) continue;
      for (auto& p : *procedures) {
        const auto signals = repository::signals(p.contingency, cell);
        auto id = repo->propose({p, cell.name, repository::Source::human, signals, {}});
        EXPECT_TRUE(id) << id.error().str();
        EXPECT_TRUE(repo->approve(*id, {{"lead", "seed set", {}}, &cell, {}}));
      }
    }
  }

  std::unique_ptr<serve::Session> session() {
    return std::make_unique<serve::Session>(console_run(*repo), *repo, serve::SessionOptions{.speed = 2000});
  }
  std::unique_ptr<serve::Session> resumed(repository::RunId id) {
    auto run = usecase::RunSession::resume(id, {}, console_log(*repo));
    EXPECT_TRUE(run) << run.error().error.str();
    return std::make_unique<serve::Session>(std::move(*run), *repo, serve::SessionOptions{.speed = 2000});
  }
};

// Waits (at most about 40 s) until `done` holds.
template <class F>
bool until(const serve::Session& s, F done) {
  for (int i = 0; i < 400 && !done(); ++i) s.wait_change(std::chrono::milliseconds(100));
  return done();
}

std::vector<std::string> lines(const std::vector<execute::TraceEvent>& events) {
  std::vector<std::string> out;
  for (const auto& e : events) out.push_back(execute::trace_line(e));
  return out;
}

}  // namespace

TEST(ConsoleSession, PhasesHaveOneNameEach) {
  using serve::Phase;
  std::set<std::string> names;
  for (auto p : {Phase::idle, Phase::running, Phase::paused, Phase::review, Phase::instruction, Phase::finished,
                 Phase::stopped})
    names.insert(std::string(serve::to_string(p)));
  EXPECT_EQ(names, (std::set<std::string>{"idle", "running", "paused", "review", "instruction", "finished", "stopped"}));
}

TEST(ConsoleSession, AReviewWaitsForTheExpertAndAnEditIsCheckedAtTheMomentOfDetection) {
  SessionFixture f;
  auto s = f.session();
  EXPECT_EQ(s->status().phase, serve::Phase::idle);
  EXPECT_EQ(s->pause(true).error().kind, serve::Refusal::Kind::conflict) << "not going yet";
  ASSERT_TRUE(s->start());
  EXPECT_EQ(s->start().error().kind, serve::Refusal::Kind::conflict) << "started once";
  ASSERT_TRUE(until(*s, [&] { return s->status().reviews_waiting == 1; }));
  EXPECT_EQ(s->status().phase, serve::Phase::review);
  const auto waiting = s->reviews().at(0);
  EXPECT_EQ(waiting.contingency.name, "front caliper misaligned");
  EXPECT_TRUE(waiting.preview.recovery.has_value()) << waiting.preview.problem->str();

  // The same check as `mend review edit`, with the state at detection: an agent the cell lacks is a finding.
  auto broken = s->edit(1, "def recovery(:\n", "erin", "");
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().kind, serve::Refusal::Kind::malformed);
  std::string unknown_agent = waiting.candidate.code;
  ASSERT_NE(unknown_agent.find("agent=\""), std::string::npos) << unknown_agent;
  unknown_agent.replace(unknown_agent.find("agent=\""), 7, "agent=\"nobody_");
  auto refused = s->edit(1, unknown_agent, "erin", "");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, serve::Refusal::Kind::invalid);
  EXPECT_NE(refused.error().message.find("at the moment of detection"), std::string::npos) << refused.error().message;
  EXPECT_FALSE(refused.error().diagnostics.items.empty());
  EXPECT_EQ(s->status().reviews_waiting, 1u) << "a refused edit leaves the review open";
  EXPECT_EQ(s->decide(2, true, "erin", "").error().kind, serve::Refusal::Kind::not_found);

  auto approved = s->decide(1, true, "erin", "looks right");
  ASSERT_TRUE(approved);
  EXPECT_EQ(approved->state(), serve::ReviewState::approved);
  EXPECT_EQ(s->decide(1, false, "erin", "").error().kind, serve::Refusal::Kind::conflict) << "decided once";
  ASSERT_TRUE(until(*s, [&] { return s->status().phase == serve::Phase::finished; }));
  EXPECT_EQ(s->status().outcome, "every task done");
  EXPECT_EQ(s->handlings().size(), 3u);

  // The recovered cell says what each node is: what the recoveries added, and the tasks that failed (here
  // every failed task was still pending when its contingency came, so it moved into its redo copy and no
  // failed attempt stays in the cell).
  const auto view = s->cell();
  std::map<execute::NodeRole, std::size_t> roles;
  for (const auto& [path, role] : view.roles) ++roles[role];
  EXPECT_GE(roles[execute::NodeRole::recovery], 1u);
  EXPECT_GE(roles[execute::NodeRole::undo], 1u) << "the engine leak undoes work";
  EXPECT_GE(roles[execute::NodeRole::redo], 1u);
  EXPECT_EQ(view.roles.count(view.cell.path(view.cell.root)), 0u) << "the root is an original node";
  EXPECT_FALSE(view.cell.find_node("G_mount_front_calipers")) << "the pending caliper task moved";
  const auto redo = view.cell.find_node("redo-G_mount_front_calipers");
  ASSERT_TRUE(redo);
  EXPECT_EQ(view.roles.at(view.cell.path(*redo)), execute::NodeRole::redo) << "an earlier recovery's node keeps its role";
  for (const auto& [task, progress] : view.state.tasks)
    if (progress.status == model::TaskStatus::failed) EXPECT_EQ(view.roles.at(view.cell.path(task)), execute::NodeRole::failed);
}

TEST(ConsoleSession, AStopInAReviewStoresNoVerdictAndEndsTheRunStopped) {
  SessionFixture f;
  auto s = f.session();
  ASSERT_TRUE(s->start());
  ASSERT_TRUE(until(*s, [&] { return s->status().reviews_waiting == 1; }));
  s->stop();
  ASSERT_TRUE(until(*s, [&] { return s->status().phase == serve::Phase::stopped; }));
  EXPECT_FALSE(s->report(R"({"agent_back": "arm_C1"})")) << "no event into a stopped run";
  auto rejected = f.repo->list({.status = repository::Status::rejected});
  ASSERT_TRUE(rejected);
  EXPECT_TRUE(rejected->empty()) << "the review the stop cut off is not stored as a rejection";
}

// The run log: a session stopped while a review waits (as a crash would leave it) is continued by a new
// session on the same log. It replays the logged events, the reported event included, without pacing, then
// asks the same review again; approved, the run ends and the log is marked finished.
TEST(ConsoleSession, ALoggedRunResumesWhereItStoppedWithTheEventsReportedFromOutside) {
  SessionFixture f;
  repository::RunId id = 0;
  std::vector<std::string> before;
  {
    auto s = f.session();
    ASSERT_TRUE(s->start());
    id = *s->status().run;
    ASSERT_TRUE(until(*s, [&] { return s->status().now > 150; }));
    // The repaired arm reported back early, while the run goes: it must come back on resume.
    ASSERT_TRUE(s->report(R"({"agent_back": "arm_C1"})"));
    ASSERT_TRUE(until(*s, [&] { return s->status().reviews_waiting == 1; }));
    before = lines(s->events());
    s->stop();
    ASSERT_TRUE(until(*s, [&] { return s->status().phase == serve::Phase::stopped; }));
  }
  auto stored = f.repo->run(id);
  ASSERT_TRUE(stored);
  EXPECT_FALSE(stored->finished_at) << "a stopped run is not finished";
  std::size_t inputs = 0;
  for (const auto& r : stored->records) inputs += r.kind == "injection";
  EXPECT_EQ(inputs, 1u) << "the reported event is in the log";

  auto s = f.resumed(id);
  ASSERT_TRUE(s->start());
  ASSERT_TRUE(until(*s, [&] { return s->status().reviews_waiting == 1; })) << s->status().outcome;
  const auto replayed = lines(s->events());
  ASSERT_GE(replayed.size(), before.size());
  EXPECT_EQ(std::vector<std::string>(replayed.begin(), replayed.begin() + before.size()), before)
      << "the resumed run is the logged one";
  ASSERT_TRUE(s->decide(s->reviews().back().id, true, "erin", ""));
  ASSERT_TRUE(until(*s, [&] { return s->status().phase == serve::Phase::finished; }));
  EXPECT_EQ(s->status().outcome, "every task done");
  s.reset();
  EXPECT_TRUE(f.repo->run(id)->finished_at) << "the log says the run finished";
}
