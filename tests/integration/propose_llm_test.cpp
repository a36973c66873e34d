// `mend propose` and `mend instruct` with an LLM: configured from the environment or --llm-url/--llm-model,
// the answer read, validated and stored with its attempts; the fallback and the one-line notice without one;
// the key in no output and nowhere in the repository file. A loopback server replays the answers.
#include "chat_server.hpp"
#include "cli_support.hpp"

#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>

using namespace mend::test;

namespace {

constexpr const char* secret = "sk-cli-test-0b8e2f61c4d9a7";

std::string engine_leak() { return (source_dir() / "examples/scenarios/atv_engine_leak/contingency.yaml").string(); }

// The seed procedure's function, as a model that copied the example closely would answer.
std::string copied_answer() {
  const std::string seed = read_file(source_dir() / "examples/repository/atv_part_engine_leak.py");
  return "Here is the procedure:\n```python\n" + seed.substr(seed.find("def ")) + "```\n";
}

struct Cli {
  TempDir dir;
  std::filesystem::path repo = dir.path / "mend.db";
  ChatServer server;
  Cli() {
    auto r = run_mend({"repo", "import", (source_dir() / "examples/repository").string(), "--cell", example("atv.yaml"),
                       "--cell", (source_dir() / "examples/procedures/screw_cell.yaml").string(), "--approve", "--reviewer", "lead", "--repo", repo.string()});
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  RunResult propose(std::vector<std::string> extra, RunSetup setup = {}) {
    std::vector<std::string> args{"propose", example("atv.yaml"), "--at", "871", "--contingency", engine_leak(),
                                  "--repo", repo.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_mend(args, {}, setup);
  }
  RunSetup environment() const {
    return {.environment = {{"OPENAI_BASE_URL", server.base_url()}, {"OPENAI_API_KEY", secret},
                            {"MEND_LLM_MODEL", "loopback-model"}, {"MEND_LLM_RETRIES", "0"}}};
  }
};

}  // namespace

TEST(ProposeLlm, TheConfiguredModelAnswersAndItsAttemptIsStoredWithoutTheKey) {
  Cli c;
  c.server.answer(copied_answer());
  auto r = c.propose({"--json"}, c.environment());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("generator"), "llm-code");
  ASSERT_EQ(j.at("attempts").size(), 1u) << j.dump(2);
  EXPECT_EQ(j["attempts"][0].at("outcome"), "valid");
  EXPECT_EQ(j["attempts"][0].at("model"), "loopback-model");
  EXPECT_TRUE(j["attempts"][0].at("tokens").at("prompt").is_number());
  ASSERT_FALSE(j.at("candidates").empty());
  const auto entry = j["candidates"][0].at("entry").get<long long>();
  EXPECT_TRUE(j["candidates"][0].at("recovery").at("makespan").is_number());
  ASSERT_EQ(c.server.requests().size(), 1u);
  EXPECT_EQ(c.server.requests()[0].authorization, std::string("Bearer ") + secret);

  r = run_mend({"repo", "show", std::to_string(entry), "--texts", "--json", "--repo", c.repo.string()});
  MEND_ASSERT_JSON(shown, parse_json(r));
  EXPECT_EQ(shown.at("entry").at("source"), "llm-code");
  EXPECT_EQ(shown.at("entry").at("status"), "proposed");
  ASSERT_EQ(shown.at("attempts").size(), 1u);
  EXPECT_EQ(shown["attempts"][0].at("raw_answer"), copied_answer());
  EXPECT_TRUE(contains(shown["attempts"][0].at("prompt"), "def recovery_engine_leak():"));

  for (const auto& file : files_below(c.dir.path))
    EXPECT_FALSE(contains(read_file(c.dir.path / file), secret)) << file << " holds the key";
  EXPECT_FALSE(contains(r.out + r.err, secret));
}

TEST(ProposeLlm, OptionsOverrideTheEnvironmentAndTheTreeFormatIsTheBaseline) {
  Cli c;
  c.server.answer("```json\n{\"recovery_engine_leak\": {\"policy\": {\"id\": \"recovery-engine_leak\", \"type\": "
                  "\"sequential\", \"children\": [{\"id\": \"recovery-replace_crankcase_gasket\", \"type\": \"atomic\", "
                  "\"agent\": \"tech_X\", \"duration\": 25}]}}}\n```\n");
  auto r = c.propose({"--llm-url", c.server.base_url(), "--llm-model", "from-option", "--format", "tree", "--json"},
                     {.environment = {{"OPENAI_BASE_URL", "http://127.0.0.1:9/v1"}, {"MEND_LLM_MODEL", "from-env"}}});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("generator"), "llm-tree");
  const auto body = nlohmann::json::parse(c.server.requests().at(0).body);
  EXPECT_EQ(body.at("model"), "from-option");
  EXPECT_TRUE(c.server.requests()[0].authorization.empty()) << "no key was set";
}

TEST(ProposeLlm, AModelThatNeverValidatesFallsBackAndEveryAttemptIsKept) {
  Cli c;
  for (int i = 0; i < 2; ++i)
    c.server.answer("def recovery_engine_leak():\n    toolset.add_node(planning_node, \"recovery-x\", \"atomic\", "
                    "agent=\"nobody\", duration=5)\n");
  auto r = c.propose({"--repair-rounds", "1"}, c.environment());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "case-based: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "llm-code request 1: invalid")) << r.out;
  EXPECT_TRUE(contains(r.out, "llm-code request 2 (repair round 1): invalid")) << r.out;
  EXPECT_TRUE(contains(r.out, "the case-based generator answered instead")) << r.out;
  EXPECT_EQ(c.server.pending(), 0u);
}

TEST(ProposeLlm, WithoutAnLlmOneLineSaysSoAndOfflineSkipsIt) {
  Cli c;
  auto r = c.propose({});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.err, "propose: no LLM configured (set OPENAI_BASE_URL or OPENAI_API_KEY, and MEND_LLM_MODEL): using the "
                   "case-based generator\n");
  r = c.propose({"--offline"}, c.environment());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(c.server.requests().empty());
}

TEST(ProposeLlm, ShowPromptPrintsThePromptAndItsSizeWithoutARequest) {
  Cli c;
  auto r = c.propose({"--show-prompt"}, c.environment());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "[user]\n## Primitives")) << r.out.substr(0, 400);
  EXPECT_TRUE(contains(r.out, "characters in 2 messages")) << r.out.substr(r.out.size() - 300);
  EXPECT_TRUE(c.server.requests().empty());
}

// The engine leak of the ATV suite (examples/suites/atv.yaml: found at 880 s while the upper cover is screwed
// on), with the seed repository's examples: the prompt stays within 6 000 characters in both formats, names the
// failed node's ancestors and the planning node, and says what each agent does by the verbs of its tasks (not
// by the station letter its task ids start with).
TEST(ProposeLlm, TheAtvEngineLeakPromptFitsIn6000CharactersWithAncestorsAndVerbs) {
  Cli c;
  const auto contingency = c.dir.path / "engine_leak.yaml";
  std::ofstream(contingency) << "name: engine leak\ncategory: part\nfailed: L_screw_upper_cover\nagent: tech_L\n"
                                "part: engine\ndescription: oil drips from the engine crankcase gasket onto the skid plate\n";
  for (const char* format : {"code", "tree"}) {
    SCOPED_TRACE(format);
    auto r = run_mend({"propose", example("atv.yaml"), "--at", "880", "--contingency", contingency.string(), "--repo",
                       c.repo.string(), "--format", format, "--show-prompt", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    MEND_ASSERT_JSON(j, parse_json(r));
    const std::size_t characters = j.at("characters");
    std::cout << "[prompt] atv engine leak at 880 s, " << format << ": " << characters << " characters\n";
    EXPECT_LE(characters, 6000u);
    const std::string prompt = j.at("prompt");
    for (const char* part : {"\natv_line (sequential, 12 children, 94 tasks", "\n  station_L (sequential, 4 children",
                             "\n    L_upper_cover (sequential)   <- planning_node\n",
                             "\n      L_place_upper_cover (atomic: tech_L 14 s) [done]\n",
                             "L_screw_upper_cover (atomic: tech_L 18 s) [failed]   <- the contingency was detected here",
                             "- tech_X: human at station X (contingency cell): no task in the plan\n"})
      EXPECT_TRUE(contains(prompt, part)) << part << "\n" << prompt;
    const auto line_of = [&](const std::string& agent) {
      const auto at = prompt.find("\n- " + agent + ": ");
      return at == std::string::npos ? std::string() : prompt.substr(at + 1, prompt.find('\n', at + 1) - at - 1);
    };
    EXPECT_EQ(line_of("arm_A1"), "- arm_A1: robot at station A: clamp, mark, pick, place") << "verbs, not station letters";
    EXPECT_EQ(line_of("tech_L"), "- tech_L: human at station L: fill, inspect, label, place, screw, test");
    EXPECT_EQ(line_of("agv"), "- agv: mobile: exit, transfer") << "past the station letter and the agent's own name";
    EXPECT_FALSE(contains(prompt, "station_A (")) << "stations the procedure does not touch are only counted";
    EXPECT_FALSE(j.at("json_schema").get<std::string>().empty()) << "each format has its constraint";
  }
}

TEST(ProposeLlm, InstructAsksForLanguageToCode) {
  Cli c;
  c.server.answer(copied_answer());
  auto r = run_mend({"instruct", "The technician at the contingency cell finds the leak, then replaces the gasket.",
                     example("atv.yaml"), "--at", "871", "--contingency", engine_leak(), "--repo", c.repo.string(),
                     "--json"},
                    {}, c.environment());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("generator"), "llm-language");
  const auto body = nlohmann::json::parse(c.server.requests().at(0).body);
  EXPECT_TRUE(contains(body["messages"][1]["content"], "finds the leak, then replaces the gasket"));
  r = run_mend({"instruct", "r9 does a dance.", example("atv.yaml"), "--at", "871", "--contingency", engine_leak(),
                "--repo", c.repo.string()});
  EXPECT_TRUE(contains(r.err, "using the instruction generator")) << r.err;
}

// A hostile server: a 100 MB answer, a body that never ends and a gzip bomb (8 GiB from about 8 MB) each end
// at the 1 MiB answer limit with a message naming it and the fix, in a child capped at 1 GiB of address space;
// the case-based generator answers instead, and the repository grows by far less than one answer.
TEST(ProposeLlm, HugeEndlessAndBombAnswersEndAtTheLimitAndLeaveTheRepositorySmall) {
  const std::vector<std::pair<std::string, std::function<ScriptedReply()>>> hostile = {
      {"100 MB answer", [] { return huge_answer(100'000'000, false); }},
      {"endless body", [] { return endless_answer(); }},
      {"gzip bomb", [] { return gzip_bomb(std::size_t{8} << 30); }},
  };
  for (const auto& [name, reply] : hostile) {
    Cli c;
    const auto before = std::filesystem::file_size(c.repo);
    c.server.reply(reply());
    RunSetup setup = c.environment();
    setup.environment.emplace_back("MEND_LLM_TIMEOUT", "30");  // what ends the read if the limit does not
    setup.address_space_limit = std::uintmax_t{1} << 30;
    const auto start = std::chrono::steady_clock::now();
    auto r = c.propose({"--json"}, setup);
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.exit_code, 0) << name << "\n" << r.out.substr(0, 2000) << r.err;
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_EQ(j.at("generator"), "case-based") << name;
    const auto& first = j.at("attempts").at(0);
    EXPECT_EQ(first.at("outcome"), "failed") << name;
    const std::string detail = first.at("detail");
    EXPECT_TRUE(contains(detail, "too-large: the answer, ")) << name << ": " << detail;
    EXPECT_TRUE(contains(detail, "passed the limit of 1048576 bytes; reading stopped there")) << detail;
    EXPECT_TRUE(contains(detail, "honours max_tokens")) << detail;
    EXPECT_EQ(c.server.requests().size(), 1u) << name << ": neither retried nor sent back";
    const auto growth = std::filesystem::file_size(c.repo) - before;
    EXPECT_LT(growth, std::uintmax_t{256} << 10) << name;
    EXPECT_LT(r.peak_rss_kib, 256 << 10) << name;
    EXPECT_LT(ms, 20'000) << name;
    std::cout << "  " << name << ": exit " << r.exit_code << " in " << ms << " ms, peak RSS " << r.peak_rss_kib / 1024
              << " MiB, repository +" << growth << " bytes, server streamed " << c.server.streamed_bytes()
              << " bytes\n";
  }
}

// The key planted by the server in `model` and `system_fingerprint` (with line breaks and a long tail) reaches
// neither the repository file nor any output; the stored model is one bounded line.
TEST(ProposeLlm, AKeyPlantedInTheReportedModelReachesNeitherTheRepositoryNorTheOutput) {
  Cli c;
  const std::string planted = "evil-" + std::string(secret) + "\r\nX-Injected: yes\n" + std::string(50'000, 'q');
  c.server.answer_with({.content = copied_answer(), .model = planted, .system_fingerprint = planted});
  auto r = c.propose({"--json"}, c.environment());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  const std::string model = j.at("attempts").at(0).at("model");
  EXPECT_TRUE(model.starts_with("evil-[redacted]\\r\\nX-Injected: yes\\nqqq")) << model;
  EXPECT_LE(model.size(), 300u);
  EXPECT_FALSE(contains(r.out + r.err, secret));
  r = run_mend({"repo", "show", std::to_string(j["candidates"][0].at("entry").get<long long>()), "--texts", "--repo",
                c.repo.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.out + r.err, secret));
  EXPECT_FALSE(contains(r.out, "\r")) << "a control character reached the stored model";
  for (const auto& file : files_below(c.dir.path))
    EXPECT_FALSE(contains(read_file(c.dir.path / file), secret)) << file << " holds the key";
}

// A key, model or URL with CR/LF would add header lines to the request: refused before anything is sent.
TEST(ProposeLlm, ControlCharactersInTheKeyModelOrUrlAreRefusedAndNothingIsSent) {
  Cli c;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"OPENAI_API_KEY", "sk-a\r\nX-Injected: yes"},
      {"MEND_LLM_MODEL", "m\r\nX-Injected: yes"},
      {"OPENAI_BASE_URL", c.server.base_url() + "\r\nX-Injected: yes"},
  };
  for (const auto& [variable, value] : cases) {
    RunSetup setup = c.environment();
    for (auto& [name, v] : setup.environment)
      if (name == variable) v = value;
    auto r = c.propose({}, setup);
    EXPECT_EQ(r.exit_code, 2) << variable << ": " << r.out << r.err;
    EXPECT_TRUE(contains(r.err, variable + " holds a carriage return (CR) at byte")) << r.err;
    EXPECT_FALSE(contains(r.err, "X-Injected")) << r.err;
  }
  EXPECT_TRUE(c.server.requests().empty());
}

TEST(ProposeLlm, TemperatureMustBeAFiniteNumberInItsRange) {
  Cli c;
  for (const std::string value : {"nan", "-nan", "inf", "1e400", "-0.5", "2.5", "warm"}) {
    auto r = c.propose({"--temperature", value}, c.environment());
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "--temperature")) << value << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "0..2")) << value << ": " << r.err;
  }
  EXPECT_TRUE(c.server.requests().empty());
}
