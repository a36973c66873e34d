// The console's API (serve/console.hpp), in process over loopback: tokens and roles (401, 403), a run started
// by an operator, a generated procedure waiting in the inbox until an expert approves it, the events and the
// plan afterwards, and bad requests answered with clear 4xx errors.
#include "cli_support.hpp"
#include "console_run.hpp"

#include <mend/io/document.hpp>
#include <mend/serve/console.hpp>

#include <httplib.h>

#include <chrono>
#include <map>
#include <random>
#include <regex>
#include <thread>

using namespace mend;
using namespace mend::test;

namespace {

const char* viewer = "viewer-secret-0123456789";
const char* operator_ = "operator-secret-0123456789";
const char* expert = "expert-secret-0123456789";

struct Fixture {
  TempDir dir;
  std::filesystem::path repo_file = dir.path / "mend.db";
  std::optional<repository::Repository> repo;
  std::optional<serve::Console> console;
  std::optional<httplib::Client> client;

  static std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  }

  Fixture() {
    auto r = run_mend({"repo", "import", (source_dir() / "examples/repository").string(), "--cell", example("atv.yaml"),
                       "--cell", (source_dir() / "examples/procedures/screw_cell.yaml").string(), "--approve",
                       "--reviewer", "lead", "--repo", repo_file.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    repo.emplace(*repository::Repository::open(repo_file));
    auto tokens = serve::parse_tokens(std::string("viewer vera ") + viewer + "\noperator otto " + operator_ +
                                          "\nexpert erin " + expert + "\n",
                                      "tokens");
    EXPECT_TRUE(tokens) << tokens.error().str();
    serve::ConsoleOptions options{.port = 0, .speed = 2000, .tokens = *tokens,
                                  .web = source_dir() / "web", .limits = {.body = 4096}};
    console.emplace(console_run(*repo), *repo, options);
    auto port = console->start();
    EXPECT_TRUE(port) << port.error().str();
    client.emplace("127.0.0.1", *port);
    client->set_read_timeout(10, 0);
  }

  httplib::Result get(const std::string& path, const char* token) {
    httplib::Headers h;
    if (token) h.emplace("Authorization", std::string("Bearer ") + token);
    return client->Get(path, h);
  }
  httplib::Result post(const std::string& path, const char* token, const std::string& body = "") {
    httplib::Headers h;
    if (token) h.emplace("Authorization", std::string("Bearer ") + token);
    return client->Post(path, h, body, "application/json");
  }
  nlohmann::json status() { return nlohmann::json::parse(get("/api/status", viewer)->body); }
  // Polls until `done` holds (or 20 s pass).
  template <class F>
  bool until(F done) {
    for (int i = 0; i < 400; ++i) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
};

}  // namespace

TEST(Console, TokensAndRolesGuardEveryCall) {
  Fixture f;
  auto none = f.get("/api/status", nullptr);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  EXPECT_EQ(none->get_header_value("WWW-Authenticate"), "Bearer");
  EXPECT_EQ(f.get("/api/status", "wrong-secret-0123456789")->status, 401);
  EXPECT_EQ(f.get("/api/status", viewer)->status, 200);
  auto refused = f.post("/api/run/start", viewer);
  EXPECT_EQ(refused->status, 403);
  EXPECT_TRUE(contains(refused->body, "a viewer may not do this; it needs the operator role")) << refused->body;
  EXPECT_EQ(f.post("/api/reviews/1/approve", operator_)->status, 403) << "an operator does not review";
  EXPECT_EQ(f.get("/api/schedule", viewer)->status, 404) << "no plan before the start";
  // The page itself needs no token: it holds no data.
  auto page = f.get("/index.html", nullptr);
  EXPECT_EQ(page->status, 200);
  EXPECT_TRUE(contains(page->body, "mend console"));
}

TEST(Console, AnExpertApprovesTheGeneratedProcedureAndTheRunGoesOn) {
  Fixture f;
  ASSERT_EQ(f.post("/api/run/start", operator_)->status, 200);
  EXPECT_EQ(f.post("/api/run/start", operator_)->status, 409) << "started once";
  ASSERT_TRUE(f.until([&] { return f.status().at("reviews_waiting") == 1; })) << f.status().dump();
  EXPECT_EQ(f.status().at("phase"), "review");
  auto reviews = nlohmann::json::parse(f.get("/api/reviews", viewer)->body).at("reviews");
  ASSERT_EQ(reviews.size(), 1u);
  EXPECT_EQ(reviews[0].at("contingency").at("name"), "front caliper misaligned");
  EXPECT_TRUE(contains(reviews[0].at("code").get<std::string>(), "def recovery_"));
  EXPECT_EQ(f.post("/api/reviews/1/approve", viewer)->status, 403);
  auto approved = f.post("/api/reviews/1/approve", expert, R"({"reason": "looks right"})");
  ASSERT_EQ(approved->status, 200) << approved->body;
  EXPECT_EQ(f.post("/api/reviews/1/reject", expert)->status, 409) << "decided once";
  ASSERT_TRUE(f.until([&] { return f.status().at("phase") == "finished"; })) << f.status().dump();
  EXPECT_EQ(f.status().at("outcome"), "every task done");
  const auto events = nlohmann::json::parse(f.get("/api/events?since=0", viewer)->body).at("events");
  std::size_t replans = 0;
  bool by_erin = false;
  for (const auto& e : events) {
    replans += e.at("event") == "replan";
    if (e.at("event") == "procedure" && contains(e.value("detail", ""), "approved by erin")) by_erin = true;
  }
  EXPECT_EQ(replans, 5u) << "the nominal plan, an agent back and three recoveries";
  EXPECT_TRUE(by_erin) << events.dump(1);
  EXPECT_EQ(events.back().at("event"), "end");
  auto later = nlohmann::json::parse(f.get("/api/events?since=" + std::to_string(events.size() - 1), viewer)->body);
  EXPECT_EQ(later.at("events").size(), 1u);
  auto handled = nlohmann::json::parse(f.get("/api/contingencies", viewer)->body).at("contingencies");
  ASSERT_EQ(handled.size(), 3u) << handled.dump(1);
  EXPECT_EQ(handled[1].at("detected"), 420);
  EXPECT_TRUE(contains(handled[1].at("procedures").dump(), "approved by erin")) << handled[1].dump(1);
  EXPECT_TRUE(handled[2].at("plan_after").is_number());
  auto gantt = f.get("/api/gantt.svg", viewer);
  EXPECT_EQ(gantt->status, 200);
  EXPECT_TRUE(contains(gantt->body, "<svg"));
  auto cell = nlohmann::json::parse(f.get("/api/cell", viewer)->body);
  EXPECT_TRUE(contains(cell.dump(), "recovery-")) << "the tree holds the recovery";
  // The approval is stored with who gave it.
  auto list = run_mend({"review", "list", "--status", "approved", "--json", "--repo", f.repo_file.string()});
  EXPECT_TRUE(contains(list.out, "erin")) << list.out;
}

// An expert changes the generated procedure before approving it: a change that does not parse, or does not
// validate, is refused with the place named and the review stays open; a sound one is approved in place of
// the candidate, applied, and stored as an edit that supersedes it.
TEST(Console, AnExpertsEditIsCheckedAppliedAndStoredAsAnEdit) {
  Fixture f;
  ASSERT_EQ(f.post("/api/run/start", operator_)->status, 200);
  ASSERT_TRUE(f.until([&] { return f.status().at("reviews_waiting") == 1; })) << f.status().dump();
  const auto review = nlohmann::json::parse(f.get("/api/reviews", viewer)->body).at("reviews").at(0);
  const std::string code = review.at("code");
  auto broken = f.post("/api/reviews/1/edit", expert, nlohmann::json{{"code", "def recovery(:\n"}}.dump());
  EXPECT_EQ(broken->status, 400);
  EXPECT_TRUE(contains(broken->body, "edit:1:")) << broken->body;
  EXPECT_EQ(f.post("/api/reviews/1/edit", operator_, nlohmann::json{{"code", code}}.dump())->status, 403);
  EXPECT_EQ(f.post("/api/reviews/1/edit", expert, R"({"code": 3})")->status, 400);
  auto unknown_agent = f.post("/api/reviews/1/edit", expert,
                              nlohmann::json{{"code", Fixture::replace_all(code, "agent=\"tech_X\"", "agent=\"tech_Z9\"")}}.dump());
  EXPECT_EQ(unknown_agent->status, 422);
  EXPECT_TRUE(contains(unknown_agent->body, "tech_Z9")) << unknown_agent->body;
  EXPECT_TRUE(contains(unknown_agent->body, R"("file":"edit","line":9,"column":5)")) << "the place of the finding";
  EXPECT_TRUE(contains(unknown_agent->body, "\"diagnostics\"")) << unknown_agent->body;
  EXPECT_EQ(f.status().at("reviews_waiting"), 1) << "a refused edit leaves the review open";

  // The repair technician takes longer to align the calipers than the generator estimated.
  const std::string longer = Fixture::replace_all(code, "agent=\"tech_X\", duration=8", "agent=\"tech_X\", duration=40");
  ASSERT_NE(longer, code);
  auto edited = f.post("/api/reviews/1/edit", expert, nlohmann::json{{"code", longer}, {"reason", "align takes longer"}}.dump());
  ASSERT_EQ(edited->status, 200) << edited->body;
  const auto answer = nlohmann::json::parse(edited->body);
  EXPECT_EQ(answer.at("state"), "edited");
  const auto& edit = answer.at("edited");
  EXPECT_TRUE(contains(edit.at("code").get<std::string>(), "duration=40"));
  ASSERT_TRUE(edit.at("recovery").is_object()) << answer.dump(1);
  ASSERT_TRUE(review.at("recovery").is_object()) << review.dump(1);
  EXPECT_GT(edit["recovery"].at("makespan").get<double>(), review["recovery"].at("makespan").get<double>())
      << "a longer recovery step gives a longer plan";
  EXPECT_EQ(f.post("/api/reviews/1/approve", expert)->status, 409) << "decided once";
  ASSERT_TRUE(f.until([&] { return f.status().at("phase") == "finished"; })) << f.status().dump();
  EXPECT_EQ(f.status().at("outcome"), "every task done");
  const auto reviews = nlohmann::json::parse(f.get("/api/reviews", viewer)->body).at("reviews");
  EXPECT_EQ(reviews.at(0).at("state"), "edited");
  EXPECT_EQ(reviews.at(0).at("reviewer"), "erin");
  bool applied = false;
  const auto events = nlohmann::json::parse(f.get("/api/events", viewer)->body).at("events");
  for (const auto& e : events)
    if (e.at("event") == "procedure" && contains(e.value("detail", ""), "edited by erin")) applied = true;
  EXPECT_TRUE(applied) << "the trace says the edit was applied: " << events.dump(1);
  // In the repository: the candidate superseded by the approved edit, which holds the change.
  auto superseded = run_mend({"review", "list", "--status", "superseded", "--json", "--repo", f.repo_file.string()});
  EXPECT_TRUE(contains(superseded.out, "recovery_front_caliper_misaligned")) << superseded.out;
  auto approved = run_mend({"repo", "export", "--status", "approved", "--repo", f.repo_file.string()});
  EXPECT_TRUE(contains(approved.out, "duration=40")) << approved.out;
}

TEST(Console, BadRequestsGetClearErrors) {
  Fixture f;
  auto garbage = f.post("/api/events", operator_, "{not json");
  EXPECT_EQ(garbage->status, 400);
  EXPECT_TRUE(contains(garbage->body, "JSON")) << garbage->body;
  auto unknown = f.post("/api/events", operator_, R"({"contingency": {"name": "x", "failed": "no_such_task"}})");
  EXPECT_EQ(unknown->status, 400);
  EXPECT_TRUE(contains(unknown->body, "no_such_task")) << unknown->body;
  EXPECT_EQ(f.post("/api/events", operator_, R"({"contingency": {"name": "x", "agent": "arm_G1"}})")->status, 409)
      << "not before the run";
  EXPECT_EQ(f.post("/api/events", operator_, std::string(8000, 'x'))->status, 413);
  EXPECT_EQ(f.post("/api/reviews/9/approve", expert)->status, 404);
  EXPECT_EQ(f.post("/api/reviews/1/approve", expert, "[1, 2]")->status, 400);
  EXPECT_EQ(f.get("/api/events?since=abc", viewer)->status, 400);
  EXPECT_EQ(f.post("/api/run/pause", operator_)->status, 409);
}

// Requests made from valid ones by a seeded generator (mutated bodies, paths, numbers and tokens), sent while
// the run goes on: none gets a server error, every refusal is a JSON error with its message, and the console
// still answers. (fuzz/fuzz_console.cpp does the same with raw bytes, under sanitizers, for longer.)
TEST(Console, NoRequestGetsAServerError) {
  Fixture f;
  ASSERT_EQ(f.post("/api/run/start", operator_)->status, 200);
  ASSERT_TRUE(f.until([&] { return f.status().at("reviews_waiting") == 1; })) << "the reviews are there to be hit";
  std::mt19937_64 random(2026);
  const auto pick = [&](const auto& list) -> const auto& { return list[random() % list.size()]; };
  const std::vector<std::pair<std::string, std::string>> routes = {
      {"GET", "/api/status"}, {"GET", "/api/cell"}, {"GET", "/api/schedule"}, {"GET", "/api/gantt.svg"},
      {"GET", "/api/events?since="}, {"GET", "/api/contingencies"}, {"GET", "/api/reviews"},
      {"GET", "/api/repository?q="}, {"POST", "/api/reviews/1/approve"}, {"POST", "/api/reviews/1/reject"},
      {"POST", "/api/reviews/1/edit"}, {"POST", "/api/instruction"}, {"POST", "/api/run/pause"},
      {"POST", "/api/run/resume"}, {"POST", "/api/events"}, {"GET", "/api/nothing"}, {"POST", "/api/status"}};
  const std::vector<std::string> bodies = {
      "", "{}", "[]", "null", "\"x\"", R"({"reason": 5})", R"({"reason": "ok"})", R"({"code": "def x(:"})",
      R"({"code": "def recovery_x():\n    toolset.add_node(planning_node, \"recovery-x\", \"sequential\")\n"})",
      R"({"text": ""})", R"({"text": "arm_J1 waits 20 s."})", R"({"contingency": {"name": "x", "agent": "arm_G1"}})",
      R"({"agent_back": "arm_G1"})", R"({"at": 1e308, "agent_back": "arm_G1"})", R"({"code": "\u0000"})",
      R"({"contingency": {"name": "y", "failed": "G_mount_front_calipers", "category": "motion"}})",
      std::string(3000, '['), "\xff\xfe{\"a\":", R"({"a": {"a": {"a": 1}}, "a": 2})"};
  const std::vector<std::string> numbers = {"0", "1", "2", "-1", "99999999999999999999999", "1e3", "", "%00", "abc"};
  const std::vector<const char*> tokens = {nullptr, viewer, operator_, expert, expert, "x"};
  const auto mutate = [&](std::string text) {
    const int changes = static_cast<int>(random() % 4);
    for (int i = 0; i < changes && !text.empty(); ++i) {
      const std::size_t at = random() % text.size();
      switch (random() % 4) {
        case 0: text[at] = static_cast<char>(random() % 256); break;
        case 1: text.erase(at); break;
        case 2: text.insert(at, text.substr(0, at)); break;
        default: {
          const std::string_view syntax = "{}[]\",:0-e\\u";
          text.insert(at, 1, syntax[random() % syntax.size()]);
          break;
        }
      }
    }
    return text;
  };
  std::map<int, int> statuses;
  for (int i = 0; i < 600; ++i) {
    const auto& [method, route] = pick(routes);
    std::string path = route;
    if (path.ends_with("=")) path += pick(numbers);
    if (path.find("/1/") != std::string::npos && random() % 2) path.replace(path.find("/1/") + 1, 1, pick(numbers));
    httplib::Headers h;
    if (const char* token = pick(tokens)) h.emplace("Authorization", std::string("Bearer ") + token);
    auto res = method == "GET" ? f.client->Get(path, h) : f.client->Post(path, h, mutate(pick(bodies)), "application/json");
    ASSERT_TRUE(res) << method << " " << path << ": no answer";
    ++statuses[res->status];
    EXPECT_LT(res->status, 500) << method << " " << path << ": " << res->body;
    if (res->status >= 400) {
      const auto body = nlohmann::json::parse(res->body, nullptr, false);
      EXPECT_TRUE(body.is_object() && body.contains("error")) << method << " " << path << ": " << res->body;
    }
  }
  EXPECT_EQ(f.get("/api/status", viewer)->status, 200);
  std::string seen;
  for (const auto& [status, n] : statuses) seen += std::to_string(status) + ": " + std::to_string(n) + "  ";
  std::cout << "answers by status: " << seen << "\n";
  EXPECT_GE(statuses.size(), 5u) << "the requests reach more than the token check: " << seen;
}

// When the expert rejects every candidate, the console asks for an instruction; the procedure read from it
// comes to the inbox with its diff and re-planned makespan, and once approved the run goes on.
TEST(Console, AfterEveryCandidateIsRejectedTheExpertsInstructionIsRead) {
  Fixture f;
  const auto scenario = f.dir.file("light_curtain.yaml",
                                   "name: light curtain\nevents:\n  - at: 705\n    contingency: {name: light curtain "
                                   "tripped, category: misc, failed: J_fasten_wheel_fl, agent: arm_J1}\n");
  f.console.reset();
  auto tokens = serve::parse_tokens(std::string("operator otto ") + operator_ + "\nexpert erin " + expert + "\n", "t");
  serve::ConsoleOptions options{.port = 0, .speed = 2000, .tokens = *tokens};
  f.console.emplace(console_run(*f.repo, {.scenario = scenario.string(), .seed = std::nullopt, .mean_durations = true}),
                    *f.repo, options);
  const int port = *f.console->start();
  f.client.emplace("127.0.0.1", port);
  auto status = [&] { return nlohmann::json::parse(f.get("/api/status", expert)->body); };
  EXPECT_EQ(f.post("/api/instruction", expert, R"({"text": "wait"})")->status, 409) << "none asked for yet";
  ASSERT_EQ(f.post("/api/run/start", operator_)->status, 200);
  // Reject whatever the generator offers, until the console asks for an instruction.
  ASSERT_TRUE(f.until([&] {
    auto s = status();
    if (s.at("reviews_waiting") == 1) {
      auto reviews = nlohmann::json::parse(f.get("/api/reviews", expert)->body).at("reviews");
      f.post("/api/reviews/" + std::to_string(reviews.back().at("id").get<int>()) + "/reject", expert,
             R"({"reason": "not this"})");
    }
    return !s.at("instruction_wanted").get<std::string>().empty();
  })) << status().dump();
  EXPECT_EQ(status().at("phase"), "instruction");
  EXPECT_TRUE(contains(status().at("instruction_wanted").get<std::string>(), "light curtain tripped")) << status().dump();
  EXPECT_EQ(f.post("/api/instruction", expert, R"({"text": 5})")->status, 400);
  EXPECT_EQ(f.post("/api/instruction", operator_, R"({"text": "x"})")->status, 403);
  ASSERT_EQ(f.post("/api/instruction", expert,
                   R"({"text": "arm_J1 waits for the reset (20 s). Then arm_J1 restarts the fastening."})")
                ->status,
            202);
  ASSERT_TRUE(f.until([&] { return status().at("reviews_waiting") == 1; })) << status().dump();
  auto reviews = nlohmann::json::parse(f.get("/api/reviews", expert)->body).at("reviews");
  const auto& last = reviews.back();
  EXPECT_TRUE(contains(last.at("code").get<std::string>(), "wait")) << last.dump(2);
  ASSERT_TRUE(last.at("recovery").is_object()) << last.dump(2);
  EXPECT_FALSE(last["recovery"].at("procedures").at(0).at("added_nodes").empty()) << last.dump(2);
  EXPECT_GT(last["recovery"].at("makespan").get<double>(), last["recovery"].at("nominal_makespan").get<double>());
  ASSERT_EQ(f.post("/api/reviews/" + std::to_string(last.at("id").get<int>()) + "/approve", expert)->status, 200);
  ASSERT_TRUE(f.until([&] { return status().at("phase") == "finished"; })) << status().dump();
  EXPECT_EQ(status().at("outcome"), "every task done");
}

// docs/openapi.yaml describes exactly the routes the server registers: each described method and path is
// answered by a route, and each route is described.
TEST(Console, TheOpenApiDescriptionIsTheRoutesTheServerRegisters) {
  Fixture f;
  auto spec = io::read_document(source_dir() / "docs/openapi.yaml");
  ASSERT_TRUE(spec) << spec.error().str();
  const model::Value* paths = spec->find("paths");
  ASSERT_TRUE(paths && paths->is_map());
  // Each described method and path, its path parameters filled in: an enum by each of its values, others by 1.
  std::vector<std::pair<std::string, std::string>> described;
  for (std::size_t i = 0; i < paths->keys.size(); ++i) {
    const model::Value& item = paths->items[i];
    for (std::size_t m = 0; m < item.keys.size(); ++m) {
      std::string method = item.keys[m].name;
      if (method != "get" && method != "post") continue;
      for (char& c : method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      std::vector<std::string> filled{paths->keys[i].name};
      if (const model::Value* params = item.items[m].find("parameters"))
        for (std::size_t p = 0; p < params->items.size(); ++p) {
          const model::Value& param = params->items[p];
          if (!param.find("in") || param.find("in")->text != "path") continue;
          const std::string slot = "{" + param.find("name")->text + "}";
          std::vector<std::string> values{"1"};
          if (const model::Value* schema = param.find("schema"); schema && schema->find("enum")) {
            values.clear();
            for (std::size_t v = 0; v < schema->find("enum")->items.size(); ++v) values.push_back(schema->find("enum")->items[v].text);
          }
          std::vector<std::string> next;
          for (const auto& path : filled)
            for (const auto& v : values) next.push_back(std::string(path).replace(path.find(slot), slot.size(), v));
          filled = std::move(next);
        }
      for (const auto& path : filled) described.emplace_back(method, path);
    }
  }
  const auto routes = f.console->routes();
  ASSERT_FALSE(routes.empty());
  auto serves = [](const serve::http::Server::RouteName& r, const std::pair<std::string, std::string>& d) {
    return r.method == d.first && std::regex_match(d.second, std::regex(r.pattern));
  };
  for (const auto& d : described)
    EXPECT_TRUE(std::any_of(routes.begin(), routes.end(), [&](const auto& r) { return serves(r, d); }))
        << d.first << " " << d.second << " is described in docs/openapi.yaml but the server has no such route";
  for (const auto& r : routes)
    EXPECT_TRUE(std::any_of(described.begin(), described.end(), [&](const auto& d) { return serves(r, d); }))
        << r.method << " " << r.pattern << " is served but docs/openapi.yaml does not describe it";
}
