// `mend propose` and `mend instruct` with an LLM: configured from the environment or --llm-url/--llm-model,
// the answer read, validated and stored with its attempts; the fallback and the one-line notice without one;
// the key in no output and nowhere in the repository file. A loopback server replays the answers.
#include "chat_server.hpp"
#include "cli_support.hpp"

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
  EXPECT_TRUE(j["candidates"][0].at("makespan").is_number());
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
