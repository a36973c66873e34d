// `mend serve` as a peer of `mend run`: it proposes through the LLM it is configured with (a loopback Chat
// Completions server here), with the same options; and its run is logged, so that after a kill -9 the console
// started with --resume N replays the log and goes on where the run was, to the end.
#include "chat_server.hpp"
#include "run_support.hpp"

#include <mend/repository/repository.hpp>

#include <httplib.h>

#include <chrono>
#include <csignal>
#include <thread>

using namespace mend::test;

namespace {

constexpr const char* viewer = "viewer-secret-0123456789";
constexpr const char* operator_ = "operator-secret-0123456789";
constexpr const char* expert = "expert-secret-0123456789";
constexpr const char* key = "sk-console-test-5c1d0e9a7b";

// A `mend serve` process of the ATV example on a free port, killed at destruction unless it ended.
struct Served {
  pid_t pid = -1;
  int port = 0;
  std::filesystem::path err;
  std::optional<httplib::Client> client;

  Served(const TempDir& dir, const std::string& name, const std::vector<std::string>& args,
         const std::vector<std::string>& environment = {}) {
    const auto tokens = dir.file("tokens.txt", std::string("viewer vera ") + viewer + "\noperator otto " + operator_ +
                                                   "\nexpert erin " + expert + "\n");
    std::filesystem::permissions(tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    err = dir.path / (name + ".err");
    std::vector<std::string> all{"serve", "--tokens", tokens.string(), "--port", "0"};
    all.insert(all.end(), args.begin(), args.end());
    pid = spawn_mend(all, {}, err, environment);
    const std::string marker = "is at http://127.0.0.1:";
    for (int i = 0; i < 600 && port == 0; ++i) {
      const std::string said = read_text(err);
      if (const auto at = said.find(marker); at != std::string::npos) port = std::atoi(said.c_str() + at + marker.size());
      else std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_GT(port, 0) << read_text(err);
    client.emplace("127.0.0.1", port);
    client->set_read_timeout(10, 0);
  }
  ~Served() {
    if (pid <= 0) return;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  nlohmann::json get(const std::string& path) {
    auto r = client->Get(path, {{"Authorization", std::string("Bearer ") + viewer}});
    return r ? nlohmann::json::parse(r->body, nullptr, false) : nlohmann::json();
  }
  int post(const std::string& path, const char* token, const std::string& body = "") {
    auto r = client->Post(path, {{"Authorization", std::string("Bearer ") + token}}, body, "application/json");
    return r ? r->status : -1;
  }
  nlohmann::json status() { return get("/api/status"); }
  std::vector<std::string> events() {
    std::vector<std::string> out;
    for (const auto& e : get("/api/events").value("events", nlohmann::json::array())) out.push_back(e.dump());
    return out;
  }
  // Polls until `done` holds (at most about 60 s).
  template <class F>
  bool until(F done) {
    for (int i = 0; i < 1200; ++i) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  // Ends with the operator's stop; the exit code.
  int stop() {
    post("/api/run/stop", operator_);
    const int code = wait_for_exit(pid);
    pid = -1;
    return code;
  }
};

std::vector<std::string> atv_run(const std::filesystem::path& repo, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(),
                                "--speed", "500", "--seed", "7", "--time-limit", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// What a model would answer for the misaligned caliper: a procedure of its own, unlike the seed set's.
const std::string caliper_answer =
    "```python\n"
    "def recovery_front_caliper_misaligned():\n"
    "    toolset.add_node(planning_node, \"recovery-front_caliper_misaligned\", \"sequential\")\n"
    "    toolset.add_node(\"recovery-front_caliper_misaligned\", \"recovery-back_off_caliper\", \"atomic\", agent=\"arm_G1\", duration=3)\n"
    "    toolset.add_node(\"recovery-front_caliper_misaligned\", \"recovery-llm_realign_caliper\", \"atomic\", agent=\"arm_G1\", duration=7)\n"
    "    toolset.add_node(\"recovery-front_caliper_misaligned\", \"recovery-remount_caliper\", \"atomic\", agent=\"arm_G1\", duration=10)\n"
    "```\n";

}  // namespace

TEST(ConsoleRun, TheConsoleProposesThroughTheConfiguredLlm) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  ChatServer llm;
  for (int i = 0; i < 8; ++i) llm.answer(caliper_answer);
  Served served(dir, "llm",
                atv_run(repo, {"--llm-url", llm.base_url(), "--llm-model", "loopback-model", "--repair-rounds", "0",
                               "--temperature", "0.2", "--llm-seed", "11"}),
                {std::string("OPENAI_API_KEY=") + key, "MEND_LLM_RETRIES=0"});
  ASSERT_EQ(served.post("/api/run/start", operator_), 200);
  ASSERT_TRUE(served.until([&] { return served.status().value("reviews_waiting", 0) == 1; })) << served.status().dump();
  const auto review = served.get("/api/reviews").at("reviews").at(0);
  EXPECT_EQ(review.at("contingency").at("name"), "front caliper misaligned");
  EXPECT_TRUE(contains(review.at("code").get<std::string>(), "recovery-llm_realign_caliper")) << review.dump(2);
  ASSERT_FALSE(llm.requests().empty());
  EXPECT_EQ(llm.requests()[0].authorization, std::string("Bearer ") + key);
  const auto request = nlohmann::json::parse(llm.requests()[0].body);
  EXPECT_EQ(request.at("model"), "loopback-model");
  EXPECT_EQ(request.at("temperature"), 0.2);
  EXPECT_EQ(request.at("seed"), 11);
  ASSERT_EQ(served.post("/api/reviews/1/approve", expert), 200);
  ASSERT_TRUE(served.until([&] { return served.status().value("phase", "") == "finished"; })) << served.status().dump();
  EXPECT_EQ(served.status().at("outcome"), "every task done");
  EXPECT_EQ(served.stop(), 0);
  // The LLM's procedure is stored as the LLM's, approved by the expert; the key is nowhere.
  auto list = run_mend({"review", "list", "--status", "approved", "--json", "--repo", repo.string()});
  EXPECT_TRUE(contains(list.out, "llm-code")) << list.out;
  EXPECT_TRUE(contains(list.out, "erin")) << list.out;
  for (const auto& file : files_below(dir.path))
    EXPECT_FALSE(contains(read_file(dir.path / file), key)) << file << " holds the key";
}

TEST(ConsoleRun, OfflineTheConsoleAsksNoLlm) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  ChatServer llm;
  Served served(dir, "offline", atv_run(repo, {"--offline"}),
                {"OPENAI_BASE_URL=" + llm.base_url(), std::string("OPENAI_API_KEY=") + key, "MEND_LLM_MODEL=m"});
  ASSERT_EQ(served.post("/api/run/start", operator_), 200);
  ASSERT_TRUE(served.until([&] { return served.status().value("reviews_waiting", 0) == 1; })) << served.status().dump();
  EXPECT_TRUE(llm.requests().empty()) << "--offline: the case-based generator answers";
  EXPECT_EQ(served.stop(), 0);
}

// kill -9 while a review waits: the run's log holds everything up to it; `mend serve --resume N` (no cell,
// no scenario: they come from the log) replays it, asks the same review again, and the run ends as a whole
// one would, its log marked finished. A finished run is not resumed again.
TEST(ConsoleRun, AKilledConsoleResumesItsRunFromTheLog) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  std::vector<std::string> before;
  long long run = 0;
  {
    Served first(dir, "first", atv_run(repo));
    ASSERT_EQ(first.post("/api/run/start", operator_), 200);
    ASSERT_TRUE(first.until([&] { return first.status().value("reviews_waiting", 0) == 1; })) << first.status().dump();
    run = first.status().at("run").get<long long>();
    EXPECT_TRUE(contains(read_text(first.err), "--resume " + std::to_string(run))) << read_text(first.err);
    before = first.events();
    ASSERT_FALSE(before.empty());
    ::kill(first.pid, SIGKILL);
    EXPECT_EQ(wait_for_exit(first.pid), 128 + SIGKILL);
    first.pid = -1;
  }
  Served again(dir, "again", {"--resume", std::to_string(run), "--repo", repo.string(), "--speed", "500"});
  EXPECT_TRUE(contains(read_text(again.err), "resumes")) << read_text(again.err);
  ASSERT_TRUE(again.until([&] { return again.status().value("reviews_waiting", 0) == 1; })) << again.status().dump();
  EXPECT_EQ(again.status().at("run"), run);
  const auto replayed = again.events();
  ASSERT_GE(replayed.size(), before.size());
  EXPECT_EQ(std::vector<std::string>(replayed.begin(), replayed.begin() + static_cast<long>(before.size())), before)
      << "the resumed run is the logged one, event by event";
  ASSERT_EQ(again.post("/api/reviews/1/approve", expert), 200);
  ASSERT_TRUE(again.until([&] { return again.status().value("phase", "") == "finished"; })) << again.status().dump();
  EXPECT_EQ(again.status().at("outcome"), "every task done");
  EXPECT_EQ(again.stop(), 0);
  auto opened = mend::repository::Repository::open(repo, mend::repository::Repository::Open::existing);
  ASSERT_TRUE(opened);
  EXPECT_TRUE(opened->run(run)->finished_at) << "the log is marked finished";
  auto twice = run_mend({"serve", "--resume", std::to_string(run), "--repo", repo.string(), "--tokens",
                         (dir.path / "tokens.txt").string(), "--port", "0"});
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_TRUE(contains(twice.err, "nothing to resume")) << twice.err;
}
