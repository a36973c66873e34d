// The LLM generators against a loopback Chat Completions server replaying recorded answers (tests/data/llm/):
// every answer ends in the right recorded outcome, a valid candidate only when the answer validates, a repair
// round carries the problems back, the fallback answers when the model never gives a valid procedure, and the
// key never reaches an attempt.
#include "chat_server.hpp"
#include "generate_fixtures.hpp"

#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/generate/llm_generator.hpp>

#include <nlohmann/json.hpp>

namespace mend {
namespace {

using namespace std::chrono_literals;
using generate::LlmFormat;
using model::AttemptOutcome;
using nlohmann::json;

constexpr std::string_view test_key = "sk-test-generator-77e2b14d0c9e";

std::string recorded(const std::string& name) { return test::read_file(test::source_dir() / "tests/data/llm" / name); }

model::Contingency screw_not_found() {
  return {.name = "screw not found",
          .category = model::Category::part,
          .failed = "insert_screw1",
          .agent = "r1",
          .description = "the robot finds no screw at the feeder"};
}

struct Loopback {
  test::ChatServer server;
  llm::Config config;
  std::optional<llm::Client> client;
  generate::CaseBasedGenerator case_based;
  generate::Request request = test::request_for(test::example_cell("screw_cell"), screw_not_found());

  explicit Loopback(llm::Constraint constraint = llm::Constraint::automatic) {
    config.base_url = server.base_url();
    config.model = "recorded-model";
    config.api_key = llm::Secret(std::string(test_key));
    config.constraint = constraint;
    config.request_timeout = 1500ms;
    config.max_retries = 1;
    config.initial_backoff = 10ms;
    config.max_backoff = 50ms;
    client.emplace(config, llm::Client::Log{}, [](std::chrono::milliseconds) {});
    // Leave out the example written for this very contingency, so the fallback has to adapt another one.
    std::erase_if(request.examples, [](const generate::Example& e) { return e.contingency.name == "screw not found"; });
  }

  generate::Proposal run(LlmFormat format = LlmFormat::code, int repair_rounds = 2) {
    generate::LlmGenerator generator(format, *client, {.repair_rounds = repair_rounds}, &case_based);
    auto p = generator.generate(request);
    if (!p) throw std::runtime_error(p.error().str());
    return *p;
  }

  json request_body(std::size_t i) const { return json::parse(server.requests().at(i).body); }
};

std::vector<AttemptOutcome> outcomes(const generate::Proposal& p) {
  std::vector<AttemptOutcome> out;
  for (const auto& a : p.attempts) out.push_back(a.outcome);
  return out;
}

void expect_no_key(const generate::Proposal& p) {
  for (const auto& a : p.attempts)
    for (const std::string* text : {&a.prompt, &a.raw_answer, &a.detail, &a.validation, &a.model})
      EXPECT_EQ(text->find(test_key), std::string::npos) << *text;
  for (const auto& n : p.notes) EXPECT_EQ(n.find(test_key), std::string::npos) << n;
}

TEST(LlmGenerator, CleanCodeIsOneValidAttemptSentWithTheCellGrammar) {
  Loopback s;
  s.server.answer(recorded("clean.py"));
  const auto p = s.run();
  ASSERT_TRUE(p.confident()) << test::notes_of(p);
  EXPECT_EQ(p.generator, "llm-code");
  EXPECT_EQ(outcomes(p), std::vector{AttemptOutcome::valid});
  ASSERT_EQ(p.candidates.size(), 1u);
  EXPECT_EQ(p.candidates[0].attempt, 0u);
  EXPECT_EQ(p.candidates[0].procedure.name, "recovery_screw_not_found");
  EXPECT_EQ(p.candidates[0].procedure.contingency, screw_not_found());
  const auto& a = p.attempts[0];
  EXPECT_EQ(a.generator, "llm-code");
  EXPECT_EQ(a.model, "recorded-model");
  EXPECT_EQ(a.raw_answer, recorded("clean.py"));
  EXPECT_TRUE(a.tokens.prompt && *a.tokens.prompt > 100) << "the server's usage is kept";
  EXPECT_TRUE(a.latency_s.has_value());
  EXPECT_EQ(a.repair_round, 0);
  // The prompt: primitives, agents, the HTN around the failure, examples, and the empty function last.
  const json body = s.request_body(0);
  const std::string user = body["messages"][1]["content"];
  for (const char* part : {"toolset.add_node(", "- r1: robot at station A", "insert_screw1 (atomic: r1 5 s)",
                           "<- the contingency was detected here", "### Example 1", "failed task: \"insert_screw1\""})
    EXPECT_NE(user.find(part), std::string::npos) << part;
  EXPECT_TRUE(user.ends_with("def recovery_screw_not_found():\n")) << user.substr(user.size() - 200);
  ASSERT_TRUE(body.contains("grammar")) << "127.0.0.1 is not OpenAI: the GBNF grammar is sent";
  const std::string grammar = body["grammar"];
  EXPECT_NE(grammar.find("recovery_screw_not_found"), std::string::npos) << "the grammar is the cell's own";
  EXPECT_NE(grammar.find("r2"), std::string::npos) << grammar.substr(0, 2000);
  EXPECT_EQ(a.prompt.find("[system]"), 0u);
  EXPECT_TRUE(p.first_answer_valid());
  EXPECT_EQ(p.valid_at_round, 0);
  expect_no_key(p);
}

TEST(LlmGenerator, EveryFormModelsWriteEndsInAValidCandidateWithItsRepairNoted) {
  // file, the procedure expected, a note the extractor must have made (empty: none needed)
  const std::vector<std::tuple<std::string, std::string, std::string>> forms = {
      {"markdown.md", "recovery_screw_not_found", ""},
      {"no_def.md", "recovery_screw_not_found", "without a `def`"},
      {"return_glued.py", "recovery_screw_not_found", "glued"},
      {"same_name.py", "recovery_screw_not_found", "renamed `recovery_screw_not_found_2`"},
      {"agent_list.py", "recovery_screw_not_found", ""},
      {"parameter.py", "recovery_screw_not_found", ""},
      {"wait_zero.py", "recovery_screw_not_found", ""},
  };
  for (const auto& [file, name, note] : forms) {
    SCOPED_TRACE(file);
    Loopback s;
    s.server.answer(recorded(file));
    const auto p = s.run();
    ASSERT_TRUE(p.confident()) << test::notes_of(p);
    EXPECT_EQ(p.generator, "llm-code");
    EXPECT_EQ(outcomes(p), std::vector{AttemptOutcome::valid});
    bool named = false;
    for (const auto& c : p.candidates) named = named || c.procedure.name == name;
    EXPECT_TRUE(named);
    if (!note.empty()) {
      EXPECT_NE(p.attempts[0].detail.find(note), std::string::npos) << p.attempts[0].detail;
    }
  }
}

TEST(LlmGenerator, AnUnknownDurationIsAWarningOnAValidCandidate) {
  Loopback s;
  s.server.answer(recorded("wait_zero.py"));
  const auto p = s.run();
  ASSERT_TRUE(p.confident());
  EXPECT_NE(p.candidates[0].diagnostics.str().find("unknown-duration"), std::string::npos)
      << p.candidates[0].diagnostics.str();
}

TEST(LlmGenerator, ARepairRoundSendsTheProblemsAndTheLastAnswerBack) {
  Loopback s;
  s.server.answer(recorded("unknown_agent.py"));
  s.server.answer(recorded("clean.py"));
  const auto p = s.run();
  ASSERT_TRUE(p.confident()) << test::notes_of(p);
  EXPECT_EQ(p.generator, "llm-code");
  EXPECT_EQ(outcomes(p), (std::vector{AttemptOutcome::invalid, AttemptOutcome::valid}));
  EXPECT_NE(p.attempts[0].validation.find("H2"), std::string::npos) << p.attempts[0].validation;
  EXPECT_EQ(p.attempts[1].repair_round, 1);
  EXPECT_EQ(p.candidates[0].attempt, 1u);
  EXPECT_LT(p.candidates[0].score, 0.9) << "a repaired answer is trusted a little less";
  EXPECT_FALSE(p.first_answer_valid()) << "valid only after a repair round";
  EXPECT_EQ(p.valid_at_round, 1);
  const json second = s.request_body(1);
  ASSERT_EQ(second["messages"].size(), 4u);
  EXPECT_EQ(second["messages"][2]["role"], "assistant");
  EXPECT_EQ(second["messages"][2]["content"], recorded("unknown_agent.py"));
  const std::string repair = second["messages"][3]["content"];
  EXPECT_NE(repair.find("H2"), std::string::npos) << repair;
  EXPECT_NE(repair.find("def recovery_screw_not_found():"), std::string::npos) << repair;
}

TEST(LlmGenerator, RefusedFormsAreRepairedByName) {
  // order_number is refused by name, a robot may not carry parts, a cut-off function does not parse.
  for (const auto& [file, says] : std::vector<std::pair<std::string, std::string>>{
           {"order_number.py", "order_number"}, {"robot_carries.py", "r2"}, {"cut_off.py", "never closed"}}) {
    SCOPED_TRACE(file);
    Loopback s;
    s.server.answer(recorded(file));
    s.server.answer(recorded("markdown.md"));
    const auto p = s.run();
    ASSERT_EQ(p.attempts.size(), 2u);
    EXPECT_NE(p.attempts[0].outcome, AttemptOutcome::valid);
    EXPECT_NE(p.attempts[0].validation.find(says), std::string::npos) << p.attempts[0].validation;
    EXPECT_EQ(p.attempts[1].outcome, AttemptOutcome::valid);
    EXPECT_EQ(p.generator, "llm-code");
  }
}

TEST(LlmGenerator, AnswersThatNeverValidateFallBackToTheCaseBasedGenerator) {
  Loopback s;
  for (int i = 0; i < 3; ++i) s.server.answer(recorded(i == 1 ? "prose_only.md" : "unknown_agent.py"));
  const auto p = s.run();
  EXPECT_EQ(outcomes(p), (std::vector{AttemptOutcome::invalid, AttemptOutcome::unparsable, AttemptOutcome::invalid}));
  EXPECT_EQ(s.server.pending(), 0u);
  EXPECT_EQ(p.generator, "case-based");
  ASSERT_TRUE(p.confident()) << test::notes_of(p);
  for (const auto& c : p.candidates) {
    EXPECT_TRUE(c.valid());
    EXPECT_FALSE(c.attempt.has_value());
  }
  EXPECT_NE(test::notes_of(p).find("llm-code gave no procedure (no valid procedure after 3 request(s)"),
            std::string::npos)
      << test::notes_of(p);
  EXPECT_FALSE(p.valid_at_round.has_value()) << "the fallback's candidates are no valid answer of the model";
}

TEST(LlmGenerator, WithoutAFallbackNoValidAnswerIsNoConfidentProcedure) {
  Loopback s;
  s.server.answer(recorded("prose_only.md"));
  generate::LlmGenerator generator(LlmFormat::code, *s.client, {.repair_rounds = 0});
  auto p = generator.generate(s.request);
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->confident());
  EXPECT_NE(p->no_confident_reason.find("no procedure was found"), std::string::npos) << p->no_confident_reason;
  EXPECT_EQ(outcomes(*p), std::vector{AttemptOutcome::unparsable});
}

TEST(LlmGenerator, ServerFailuresAreRecordedOnceAndTheFallbackAnswers) {
  struct Case {
    std::string what;
    std::function<void(test::ChatServer&)> script;
    std::string detail;
  };
  const std::vector<Case> cases = {
      {"500 twice", [](test::ChatServer& s) { for (int i = 0; i < 2; ++i) s.error(500, "server_error", "boom"); },
       "http-error"},
      {"401", [](test::ChatServer& s) { s.error(401, "invalid_api_key", "Incorrect API key provided: " + std::string(test_key)); },
       "unauthorized"},
      {"hang past the timeout", [](test::ChatServer& s) { s.reply({.status = 200, .body = "{}", .delay = 2500ms}); },
       "timeout"},
      {"malformed JSON", [](test::ChatServer& s) { s.reply({.status = 200, .body = "{\"choices\": [ {\"mess"}); },
       "malformed"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Loopback s;
    c.script(s.server);
    const auto p = s.run();
    ASSERT_EQ(p.attempts.size(), 1u);
    EXPECT_EQ(p.attempts[0].outcome, AttemptOutcome::failed);
    EXPECT_NE(p.attempts[0].detail.find(c.detail), std::string::npos) << p.attempts[0].detail;
    EXPECT_EQ(p.generator, "case-based");
    EXPECT_TRUE(p.confident()) << test::notes_of(p);
    expect_no_key(p);
  }
}

TEST(LlmGenerator, RateLimitedThenAnsweredIsOneValidAttempt) {
  Loopback s;
  s.server.error(429, "rate_limit_exceeded", "slow down", {{"retry-after-ms", "20"}});
  s.server.answer(recorded("clean.py"));
  const auto p = s.run();
  EXPECT_EQ(outcomes(p), std::vector{AttemptOutcome::valid});
  EXPECT_EQ(p.generator, "llm-code");
  EXPECT_EQ(s.server.requests().size(), 2u) << "the client retried the 429 itself";
}

TEST(LlmGenerator, ACutOffAnswerIsTruncatedAndRepaired) {
  Loopback s;
  s.server.answer_with({.content = recorded("cut_off.py"), .finish_reason = "length"});
  s.server.answer(recorded("clean.py"));
  const auto p = s.run();
  EXPECT_EQ(outcomes(p), (std::vector{AttemptOutcome::truncated, AttemptOutcome::valid}));
  const std::string repair = s.request_body(1)["messages"][3]["content"];
  EXPECT_NE(repair.find("token limit"), std::string::npos) << repair;
}

// An answer close to the client's limit (here 900 000 bytes of prose, then cut off at the token limit) is
// neither kept whole in its attempt nor sent back whole in the repair requests: the first 64 KiB are, and the
// attempt says so. Three rounds of it add a bounded amount to the stored attempts, not three answers' worth.
TEST(LlmGenerator, AnAnswerNearTheLimitIsKeptAndQuotedBackOnlyInPart) {
  Loopback s;
  std::string prose;
  while (prose.size() < 900'000) prose += "This line is prose that holds no procedure, as a runaway model writes.\n";
  s.server.answer(prose);
  s.server.answer_with({.content = prose, .finish_reason = "length"});
  s.server.answer(prose);
  const auto p = s.run(LlmFormat::code, 2);
  ASSERT_GE(p.attempts.size(), 3u) << test::notes_of(p);  // three LLM requests, then the case-based fallback
  std::size_t stored = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = p.attempts[i];
    EXPECT_EQ(a.generator, "llm-code");
    EXPECT_EQ(a.raw_answer.size(), 65536u);
    EXPECT_TRUE(prose.starts_with(a.raw_answer));
    EXPECT_NE(a.detail.find("the answer holds " + std::to_string(prose.size()) + " bytes: only its first 65536 are kept"),
              std::string::npos)
        << a.detail;
    stored += a.raw_answer.size() + a.prompt.size() + a.validation.size() + a.detail.size();
  }
  EXPECT_EQ(p.attempts[1].outcome, AttemptOutcome::truncated);
  EXPECT_LT(stored, std::size_t{600} << 10) << "the attempts must not hold the answers whole";
  for (std::size_t i = 1; i < 3; ++i) {
    const json body = s.request_body(i);
    EXPECT_EQ(body["messages"][2]["content"], prose.substr(0, 65536));
    EXPECT_LT(s.server.requests()[i].body.size(), std::size_t{200} << 10);
  }
}

TEST(LlmGenerator, TheTreeBaselineReadsJsonAndPythonDictionaries) {
  for (const char* file : {"tree.md", "tree_python.md"}) {
    SCOPED_TRACE(file);
    Loopback s;
    s.server.answer(recorded(file));
    const auto p = s.run(LlmFormat::tree);
    ASSERT_TRUE(p.confident()) << test::notes_of(p);
    EXPECT_EQ(p.generator, "llm-tree");
    EXPECT_EQ(p.attempts[0].generator, "llm-tree");
    EXPECT_EQ(test::atomic_tasks(p.candidates[0].procedure).size(), 2u);
    const json body = s.request_body(0);
    EXPECT_FALSE(body.contains("grammar")) << "the code grammar is not the tree's";
    const std::string user = body["messages"][1]["content"];
    EXPECT_NE(user.find("\"policy\""), std::string::npos) << "examples are shown as trees";
    EXPECT_EQ(user.find("def recovery_"), std::string::npos) << "and not as code";
  }
}

// The tree is held to a constraint of its own, as the code is to its grammar: the cell-specific tree schema,
// sent as response_format (the loopback server is no OpenAI and the tree has no GBNF, so auto picks the schema),
// and the prompt still asks for a tree, not for ops JSON.
TEST(LlmGenerator, TheTreeIsSentWithItsOwnCellSpecificSchema) {
  for (auto constraint : {llm::Constraint::automatic, llm::Constraint::json_schema}) {
    Loopback s(constraint);
    s.server.answer(recorded("tree.md"));
    const auto p = s.run(LlmFormat::tree);
    ASSERT_TRUE(p.confident()) << test::notes_of(p);
    const json body = s.request_body(0);
    ASSERT_TRUE(body.contains("response_format")) << body.dump().substr(0, 400);
    EXPECT_EQ(body["response_format"]["type"], "json_schema");
    const json& schema = body["response_format"]["json_schema"]["schema"];
    EXPECT_NE(schema.value("title", "").find("tree syntax"), std::string::npos) << schema.dump().substr(0, 300);
    EXPECT_EQ(schema["required"], json::array({"recovery_screw_not_found"}));
    const json& entry = schema["properties"]["recovery_screw_not_found"];
    EXPECT_EQ(entry["properties"]["policy"]["$ref"], "#/$defs/top");
    // Agents and composite ids are the cell's and the contingency's own.
    const std::string nodes = schema["$defs"]["node"].dump();
    EXPECT_NE(nodes.find("\"r2\""), std::string::npos) << nodes.substr(0, 600);
    EXPECT_NE(nodes.find("recovery-screw_not_found"), std::string::npos) << nodes.substr(0, 600);
    EXPECT_NE(nodes.find("#/$defs/node"), std::string::npos) << "composite nodes nest";
    const std::string user = body["messages"][1]["content"];
    EXPECT_NE(user.find("one JSON dictionary"), std::string::npos);
    EXPECT_EQ(user.find("\"op\": \"add_node\""), std::string::npos) << "no ops examples for the tree";
    EXPECT_EQ(p.valid_at_round, 0);
  }
}

TEST(LlmGenerator, HeldToTheOpsSchemaTheModelIsAskedForOpsJson) {
  Loopback s(llm::Constraint::json_schema);
  s.server.answer(recorded("ops.json"));
  const auto p = s.run();
  ASSERT_TRUE(p.confident()) << test::notes_of(p);
  const json body = s.request_body(0);
  ASSERT_TRUE(body.contains("response_format"));
  EXPECT_EQ(body["response_format"]["json_schema"]["name"], "procedure");
  const std::string user = body["messages"][1]["content"];
  EXPECT_NE(user.find("\"op\": \"add_node\""), std::string::npos) << "the examples are shown as ops";
  EXPECT_NE(user.find("JSON object"), std::string::npos);
}

TEST(LlmGenerator, LanguageToCodeSendsTheInstructionAndFallsBackToTheOfflineReader) {
  Loopback s;
  s.request.instruction = "The human scans the workspace for the screw (6 s). Then r1 picks a new screw, 8 s.";
  generate::InstructionReader reader;
  generate::LlmGenerator generator(LlmFormat::language, *s.client, {.repair_rounds = 0}, &reader);
  s.server.answer(recorded("prose_only.md"));
  auto p = generator.generate(s.request);
  ASSERT_TRUE(p) << p.error().str();
  const std::string user = s.request_body(0)["messages"][1]["content"];
  EXPECT_NE(user.find("## The expert's instruction\n"), std::string::npos);
  EXPECT_NE(user.find("\n\"" + s.request.instruction + "\"\n"), std::string::npos) << "quoted, as data";
  EXPECT_EQ(p->attempts.at(0).generator, "llm-language");
  EXPECT_EQ(p->generator, "instruction");
  ASSERT_TRUE(p->confident()) << test::notes_of(*p);
  EXPECT_EQ(test::atomic_tasks(p->candidates[0].procedure).size(), 2u);

  s.request.instruction.clear();
  auto none = generator.generate(s.request);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no instruction"), std::string::npos);
}

TEST(LlmGenerator, PromptStaysFarBelowThePapersSize) {
  // The ATV cell (148 nodes) with three examples: the authors' prompt was about 30 000 characters.
  const model::Cell& atv = test::example_cell("atv_line");
  auto request = test::request_for(atv, {.name = "engine leak",
                                         .category = model::Category::part,
                                         .failed = "L_screw_upper_cover",
                                         .agent = "tech_L",
                                         .part = "engine"});
  request.examples.resize(std::min<std::size_t>(3, request.examples.size()));
  for (LlmFormat f : {LlmFormat::code, LlmFormat::tree}) {
    const auto prompt = generate::build_prompt(request, f);
    std::cout << "[prompt] atv_line engine leak, " << generate::to_string(generate::source_of(f)) << ": " << prompt.characters()
              << " characters, " << request.examples.size() << " examples\n";
    EXPECT_LT(prompt.characters(), 15000u);
    EXPECT_NE(prompt.text().find("L_screw_upper_cover (atomic: tech_L"), std::string::npos);
  }
}

}  // namespace
}  // namespace mend
