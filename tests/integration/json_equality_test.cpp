// `mend ... --json` and the console's API give the same JSON for the same result (docs/cli.md, "JSON
// shapes"): the cell, the schedule, a proposal, its recovery, a repository entry and an error body. The
// console runs the ATV line with one engine leak at 871 s; the command line is given the state the run was
// in then (written from the console's trace as a state file), so both work on the same moment.
#include "cli_support.hpp"
#include "console_run.hpp"

#include <mend/serve/console.hpp>

#include <httplib.h>

#include <chrono>
#include <map>
#include <thread>

using namespace mend;
using namespace mend::test;
using nlohmann::json;

namespace {

const char* viewer = "viewer-secret-0123456789";
const char* operator_ = "operator-secret-0123456789";
const char* expert = "expert-secret-0123456789";

std::filesystem::path engine_leak() { return source_dir() / "examples/scenarios/atv_engine_leak/contingency.yaml"; }

struct Served {
  TempDir dir;
  std::filesystem::path repo_file = dir.path / "mend.db";
  std::filesystem::path scenario = dir.file("leak.yaml", R"(name: one engine leak
events:
  - at: 871
    contingency:
      name: engine_leak
      category: part
      failed: L_screw_upper_cover
      agent: tech_L
      part: engine
      description: oil drips from the engine's crankcase gasket onto the skid plate
)");
  std::optional<repository::Repository> repo;
  std::optional<serve::Console> console;
  std::optional<httplib::Client> client;

  Served() {
    // The approved examples without the leak's own procedure, so that the leak goes to review.
    auto r = run_mend({"repo", "import", (source_dir() / "examples/repository/atv_agent_arm_C1_fault.py").string(),
                       (source_dir() / "examples/repository/atv_part_vent_hose_cracked.py").string(),
                       (source_dir() / "examples/repository/atv_part_wheel_rim_dented.py").string(), "--cell",
                       example("atv.yaml"), "--approve", "--reviewer", "lead", "--repo", repo_file.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    repo.emplace(*repository::Repository::open(repo_file));
    auto tokens = serve::parse_tokens(std::string("viewer vera ") + viewer + "\noperator otto " + operator_ +
                                          "\nexpert erin " + expert + "\n",
                                      "tokens");
    EXPECT_TRUE(tokens) << tokens.error().str();
    console.emplace(console_run(*repo, {.scenario = scenario.string(), .seed = 7, .mean_durations = true}), *repo,
                    serve::ConsoleOptions{.port = 0, .speed = 2000, .tokens = *tokens});
    auto port = console->start();
    EXPECT_TRUE(port) << port.error().str();
    client.emplace("127.0.0.1", *port);
    client->set_read_timeout(20, 0);
  }
  std::pair<int, json> get(const std::string& path) {
    auto res = client->Get(path, {{"Authorization", std::string("Bearer ") + viewer}});
    if (!res) return {0, json()};
    return {res->status, json::parse(res->body, nullptr, false)};
  }
  // Starts the run and waits (up to 60 s) for the leak's first review.
  json first_review() {
    auto started = client->Post("/api/run/start", {{"Authorization", std::string("Bearer ") + operator_}}, "", "application/json");
    EXPECT_TRUE(started && started->status == 200);
    for (int i = 0; i < 1200; ++i) {
      const auto [status, body] = get("/api/reviews");
      if (status == 200 && !body.at("reviews").empty()) return body["reviews"][0];
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ADD_FAILURE() << "no review appeared";
    return json();
  }
};

// The JSON without some keys, at every level.
json without(json j, const std::vector<std::string>& keys) {
  if (j.is_object()) {
    for (const auto& k : keys) j.erase(k);
    for (auto& [k, v] : j.items()) v = without(v, keys);
  } else if (j.is_array()) {
    for (auto& v : j) v = without(v, keys);
  }
  return j;
}

// The state at detection as a state file (docs/state-format.md), from the run's trace up to the contingency.
json state_at_detection(const json& events) {
  json tasks = json::object();
  double now = 0;
  for (const auto& e : events) {
    if (e.at("event") == "contingency") {
      now = e.at("t").get<double>();
      break;
    }
    const std::string task = e.value("task", "");
    if (e.at("event") == "start") tasks[task] = {{"status", "running"}, {"agent", e.at("agent")}, {"start", e.at("t")}};
    if (e.at("event") == "done") tasks[task]["status"] = "done", tasks[task]["end"] = e.at("t");
  }
  // The failed task's event comes with the contingency, at the same time.
  for (const auto& e : events)
    if (e.at("event") == "failed" && e.at("t").get<double>() == now)
      tasks[e.at("task").get<std::string>()]["status"] = "failed", tasks[e.at("task").get<std::string>()]["end"] = now;
  return {{"now", now}, {"tasks", tasks}};
}

json cli_json(const std::vector<std::string>& args) {
  auto r = run_mend(args);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  auto j = parse_json(r);
  EXPECT_TRUE(j) << r.out;
  return j ? *j : json();
}

}  // namespace

TEST(JsonEquality, TheCellIsOneShape) {
  Served s;
  TempDir dir;
  const auto state = dir.file("start.yaml", "now: 0\n");
  const json cli = cli_json({"show", "--json", example("atv.yaml"), "--state", state.string()});
  const auto [status, api] = s.get("/api/cell");
  ASSERT_EQ(status, 200) << api.dump();
  for (const char* key : {"name", "agents", "state"}) EXPECT_EQ(api.at(key), cli.at(key)) << key;
  // The API adds each node's role in the run (all original before it starts); the rest is the same tree.
  EXPECT_EQ(without(api.at("tree"), {"role"}), cli.at("tree"));
  EXPECT_EQ(api["tree"].at("role"), "original");
}

TEST(JsonEquality, TheScheduleIsOneDocument) {
  Served s;
  const json review = s.first_review();  // the nominal plan is in force by then
  const auto [status, api] = s.get("/api/schedule");
  ASSERT_EQ(status, 200) << api.dump();
  const json cli = cli_json({"schedule", example("atv.yaml"), "--time-limit", "2", "--json"});
  // The command line's plan is the document with its search facts, `ok` and the checker's diagnostics.
  for (const auto& [key, value] : api.items()) EXPECT_EQ(value, cli.at(key)) << key;
  EXPECT_EQ(cli.at("ok"), true);
}

TEST(JsonEquality, AProposalAndItsRecoveryAreOneShape) {
  Served s;
  const json review = s.first_review();
  ASSERT_TRUE(review.is_object());
  TempDir dir;
  const auto state = dir.file("state.json", state_at_detection(s.get("/api/events").second.at("events")).dump());
  const json cli = cli_json({"propose", example("atv.yaml"), "--state", state.string(), "--time-limit", "2",
                             "--contingency", engine_leak().string(), "--repo", s.repo_file.string(), "--json"});
  ASSERT_FALSE(cli.at("candidates").empty()) << cli.dump(1);
  const json& offered = cli["candidates"][0];
  // The review is the proposal with the review's own fields; `entry` is where `mend propose` stored it.
  for (const auto& [key, value] : offered.items())
    if (key != "entry") EXPECT_EQ(review.at(key), value) << key;
  ASSERT_TRUE(review.at("recovery").is_object()) << review.dump(1);

  // The recovery is what `mend recover` gives for that procedure at that moment.
  const auto procedure = dir.file("proposal.py", review.at("code").get<std::string>());
  const json recovered = cli_json({"recover", example("atv.yaml"), "--state", state.string(), "--time-limit", "2", "--contingency",
                                   engine_leak().string(), "--procedure", procedure.string(), "--json"});
  for (const auto& [key, value] : review.at("recovery").items()) EXPECT_EQ(recovered.at(key), value) << key;
}

// Each node's role in the recovered cell, as the recovery the review showed added them: the page need not guess.
TEST(JsonEquality, TheRecoveredCellSaysWhatEachNodeIs) {
  Served s;
  const json review = s.first_review();
  ASSERT_TRUE(review.at("recovery").is_object()) << review.dump(1);
  auto approved = s.client->Post("/api/reviews/1/approve", {{"Authorization", std::string("Bearer ") + expert}}, "{}",
                                 "application/json");
  ASSERT_TRUE(approved && approved->status == 200) << (approved ? approved->body : "no answer");
  json cell;
  for (int i = 0; i < 1200; ++i) {
    cell = s.get("/api/cell").second;
    if (cell.dump().find("\"undo\"") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(cell.is_object() && cell.contains("tree")) << cell.dump();
  std::map<std::string, std::vector<std::string>> by_role;
  std::vector<const json*> open{&cell.at("tree")};
  while (!open.empty()) {
    const json* n = open.back();
    open.pop_back();
    by_role[n->at("role")].push_back(n->at("path"));
    if (n->contains("children"))
      for (const auto& c : n->at("children")) open.push_back(&c);
  }
  const json& added = review["recovery"].at("added");
  EXPECT_EQ(by_role["undo"].size(), added.at("undo").size());
  EXPECT_EQ(by_role["redo"].size(), added.at("redo").size());
  EXPECT_EQ(by_role["recovery"].size(), added.at("recovery").size() + added.at("parents").size());
  ASSERT_EQ(by_role["failed"].size(), 1u) << cell.dump();
  EXPECT_TRUE(by_role["failed"][0].ends_with("/L_screw_upper_cover")) << by_role["failed"][0];
}

TEST(JsonEquality, ARepositoryEntryIsOneObject) {
  Served s;
  const auto [status, api] = s.get("/api/repository?q=hose");
  ASSERT_EQ(status, 200) << api.dump();
  ASSERT_FALSE(api.at("matches").empty()) << api.dump();
  const json& match = api["matches"][0];
  const json cli = cli_json({"repo", "show", std::to_string(match.at("entry").at("id").get<long long>()), "--json",
                             "--repo", s.repo_file.string()});
  EXPECT_EQ(match.at("entry"), cli.at("entry"));
  const json search = cli_json({"repo", "search", "hose", "--cell", example("atv.yaml"), "--json", "--repo", s.repo_file.string()});
  // A search from the command line gives one list of matches per contingency searched for.
  const json& searched = search.at("searches").at(0).at("matches").at(0);
  for (const auto& [key, value] : match.items()) EXPECT_EQ(value, searched.at(key)) << key;
}

TEST(JsonEquality, AnErrorIsOneBody) {
  Served s;
  const auto [status, api] = s.get("/api/events?since=x");
  EXPECT_EQ(status, 400);
  auto r = run_mend({"show", "--json", "/no/such/cell.yaml"});
  EXPECT_NE(r.exit_code, 0);
  MEND_ASSERT_JSON(cli, parse_json(r));
  std::vector<std::string> api_keys, cli_keys;
  for (const auto& [key, value] : api.items()) api_keys.push_back(key);
  for (const auto& [key, value] : without(cli, {"exit_code", "cell"}).items()) cli_keys.push_back(key);
  EXPECT_EQ(api_keys, cli_keys) << api.dump() << "\n" << cli.dump();
  for (const json* body : std::initializer_list<const json*>{&api, &cli}) {
    EXPECT_EQ(body->at("ok"), false);
    for (const auto& [key, value] : body->at("error").items())
      EXPECT_TRUE(key == "kind" || key == "message" || key == "where" || key == "fix") << key;
    EXPECT_TRUE(body->at("error").at("kind").is_string());
    EXPECT_TRUE(body->at("error").at("message").is_string());
    EXPECT_TRUE(body->at("diagnostics").is_array());
  }
  EXPECT_EQ(api["error"]["kind"], "bad-request");
}
