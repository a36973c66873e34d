// A real inference engine once: llama.cpp (node-llama-cpp 3.21.1, the CPU binary shipped in its npm package)
// behind a small Chat Completions shim (chat_shim.mjs), running a tiny random-weight model the shim writes
// itself. mend's client sends the cell-specific GBNF grammar; every answer the engine samples under it must
// parse and pass validation against the cell. Skips, saying why, where Node.js or the package is absent
// (scripts/setup-llama-engine installs it; CTest runs that first).
#include "test_support.hpp"

#include <mend/generate/example.hpp>
#include <mend/generate/llm_generator.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/llm/chat.hpp>
#include <mend/procedure/extract.hpp>
#include <mend/procedure/grammar.hpp>
#include <mend/procedure/validate.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sys/wait.h>
#include <unistd.h>

namespace mend {
namespace {

namespace fs = std::filesystem;

// The shim as a child process: its standard input is a pipe (closing it stops the shim), its first output
// line tells the port.
class Shim {
 public:
  Shim(const fs::path& dir, const fs::path& model) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      const int err = open((dir / "shim.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (err >= 0) dup2(err, 2);
      close(in[1]);
      close(out[0]);
      if (chdir(dir.c_str()) != 0) _exit(127);
      execlp("node", "node", "chat_shim.mjs", model.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    stdin_ = in[1];
    FILE* from = fdopen(out[0], "r");
    char line[128] = {};
    if (from && std::fgets(line, sizeof line, from)) {
      const std::string text(line);
      if (text.starts_with("listening ")) port_ = std::atoi(text.c_str() + 10);
    }
    if (from) std::fclose(from);
  }
  ~Shim() {
    if (stdin_ >= 0) close(stdin_);
    if (pid_ > 0) {
      int status = 0;
      for (int i = 0; i < 50 && waitpid(pid_, &status, WNOHANG) == 0; ++i) usleep(100000);
      if (waitpid(pid_, &status, WNOHANG) == 0) {
        kill(pid_, SIGTERM);
        waitpid(pid_, &status, 0);
      }
    }
  }
  Shim(const Shim&) = delete;
  Shim& operator=(const Shim&) = delete;
  [[nodiscard]] int port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
  int port_ = 0;
};

bool node_installed() { return std::system("node --version > /dev/null 2>&1") == 0; }

struct Case {
  std::string cell;
  model::Contingency contingency;
};

// The engine's client, or the reason the test must skip.
struct Engine {
  std::string skip;
  std::unique_ptr<Shim> shim;
  std::optional<llm::Client> client;
};

Engine start_engine(const fs::path& model) {
  Engine e;
  if (!node_installed()) {
    e.skip = "Node.js is absent: the real-engine test needs node (and npm to install node-llama-cpp)";
    return e;
  }
  const char* dir_env = std::getenv("MEND_LLAMA_ENGINE_DIR");
  const fs::path dir = dir_env ? dir_env : "";
  if (dir.empty() || !fs::exists(dir / "node_modules/node-llama-cpp/package.json")) {
    e.skip = "node-llama-cpp is not installed in '" + dir.string() +
             "': run scripts/setup-llama-engine DIR and set MEND_LLAMA_ENGINE_DIR=DIR (CTest does both)";
    return e;
  }
  e.shim = std::make_unique<Shim>(dir, model);
  EXPECT_GT(e.shim->port(), 0) << "the shim did not start; see " << (dir / "shim.log").string() << ":\n"
                               << test::read_file(dir / "shim.log");
  llm::Config config;
  config.base_url = "http://127.0.0.1:" + std::to_string(e.shim->port()) + "/v1";
  config.model = "mend-tiny-random";
  config.constraint = llm::Constraint::grammar;
  config.request_timeout = std::chrono::seconds(300);
  config.max_retries = 0;
  e.client.emplace(config);
  return e;
}

#define MEND_START_ENGINE(engine, model)                    \
  Engine engine = start_engine(model);                      \
  if (!engine.skip.empty()) GTEST_SKIP() << engine.skip;    \
  ASSERT_GT(engine.shim->port(), 0)

TEST(RealEngine, EveryAnswerUnderTheCellGrammarParsesAndValidates) {
  test::TempDir tmp;
  MEND_START_ENGINE(engine, tmp.path / "tiny.gguf");
  const llm::Client& client = *engine.client;

  const std::vector<Case> cases = {
      {"examples/procedures/screw_cell.yaml",
       {.name = "screw not found", .category = model::Category::part, .failed = "insert_screw1", .agent = "r1"}},
      {"examples/procedures/screw_cell.yaml", {.name = "r2 down", .category = model::Category::agent, .agent = "r2"}},
      {"examples/cells/atv.yaml", {.name = "part dropped", .category = model::Category::part}},
  };
  int answers = 0;
  std::map<std::string, int> methods;
  for (const Case& c : cases) {
    auto loaded = io::load_cell(test::source_dir() / c.cell);
    ASSERT_TRUE(loaded) << loaded.error().str();
    model::Contingency contingency = c.contingency;
    if (contingency.failed.empty() && contingency.agent.empty()) {
      const auto tasks = loaded->cell.atomic_tasks();
      contingency.failed = loaded->cell.node(tasks.at(tasks.size() / 3)).name;
    }
    const std::string name = procedure::procedure_name(contingency);
    const auto vocabulary = procedure::vocabulary(loaded->cell, nullptr, contingency, name);
    const std::string grammar = procedure::gbnf_grammar(vocabulary);
    for (long long seed = 1; seed <= 5; ++seed) {
      llm::Request request{.messages = {{"system", "You write contingency handling procedures."},
                                        {"user", "Write " + name + " for cell " + loaded->cell.name + "."}},
                           .temperature = 0.9,
                           .seed = seed,
                           .max_tokens = 7000,
                           .grammar = grammar};
      const llm::Response r = client.complete(request);
      ASSERT_EQ(r.outcome, llm::Outcome::ok) << r.summary();
      EXPECT_EQ(r.constraint, "grammar");
      const auto found = procedure::extract(r.content);
      ASSERT_EQ(found.procedures.size(), 1u) << r.content;
      procedure::Procedure p = found.procedures.front();
      EXPECT_EQ(p.name, name);
      p.contingency = contingency;
      const auto diagnostics = procedure::validate(p, loaded->cell, nullptr);
      EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.str() << "\n--- answer:\n" << r.content;
      ++answers;
      for (const procedure::Operation& op : p.operations) ++methods[std::string(op.method())];
      std::cout << "[engine] " << loaded->cell.name << " / " << name << " seed " << seed << ": "
                << p.operations.size() << " operations, " << r.content.size() << " characters, tokens prompt "
                << r.usage.prompt_tokens.value_or(-1) << " completion " << r.usage.completion_tokens.value_or(-1)
                << ", grammar " << grammar.size() << " characters, " << diagnostics.warning_count()
                << " warnings, valid\n";
      if (seed == 1) std::cout << r.content;
    }
  }
  EXPECT_EQ(answers, 15);
  std::cout << "[engine] " << answers << " answers, all parsed and valid; operations:";
  for (const auto& [method, count] : methods) std::cout << " " << method << " " << count;
  std::cout << "\n";
}

}  // namespace
}  // namespace mend

namespace mend {
namespace {

// The code-to-code generator itself on the engine: the whole prompt (primitives, cell, HTN excerpt, retrieved
// examples, the empty function) with the cell-specific grammar; every first answer must be a valid candidate.
// Prints the prompt's size in characters and in the engine's own tokens.
TEST(RealEngine, TheCodeGeneratorsFirstAnswerIsValidWithTheWholePrompt) {
  test::TempDir tmp;
  MEND_START_ENGINE(engine, tmp.path / "tiny.gguf");
  struct Case {
    std::string cell, examples;
    model::Contingency contingency;
  };
  const std::vector<Case> cases = {
      {"examples/procedures/screw_cell.yaml", "screw_cell_examples.py",
       {.name = "screw not found", .category = model::Category::part, .failed = "insert_screw1", .agent = "r1"}},
      {"examples/cells/atv.yaml", "atv_line_examples.py",
       {.name = "engine leak", .category = model::Category::part, .failed = "L_screw_upper_cover",
        .agent = "tech_L", .part = "engine"}},
  };
  int valid = 0;
  for (const Case& c : cases) {
    auto loaded = io::load_cell(test::source_dir() / c.cell);
    ASSERT_TRUE(loaded) << loaded.error().str();
    auto examples = generate::read_examples((test::source_dir() / "tests/data/generate" / c.examples).string(),
                                            loaded->cell.name, "seed");
    ASSERT_TRUE(examples) << examples.error().str();
    examples->resize(std::min<std::size_t>(3, examples->size()));
    generate::Request request{.cell = &loaded->cell, .contingency = c.contingency, .examples = *examples};
    for (long long seed = 1; seed <= 3; ++seed) {
      generate::LlmGenerator generator(generate::LlmFormat::code, *engine.client,
                                       {.repair_rounds = 0, .temperature = 0.9, .seed = seed, .max_tokens = 7000});
      auto p = generator.generate(request);
      ASSERT_TRUE(p) << p.error().str();
      ASSERT_EQ(p->attempts.size(), 1u);
      const model::Attempt& a = p->attempts[0];
      EXPECT_EQ(a.outcome, model::AttemptOutcome::valid) << a.validation << "\n--- answer:\n" << a.raw_answer;
      ASSERT_TRUE(p->confident());
      valid += 1;
      std::cout << "[engine] llm-code " << loaded->cell.name << " / " << c.contingency.name << " seed " << seed
                << ": prompt " << a.prompt.size() << " characters, " << a.tokens.prompt.value_or(-1)
                << " tokens as the engine counts them; answer " << a.tokens.completion.value_or(-1) << " tokens, "
                << p->candidates[0].procedure.operations.size() << " operations, valid\n";
    }
  }
  EXPECT_EQ(valid, 6);
  std::cout << "[engine] llm-code: " << valid << " of 6 first answers valid\n";
}

}  // namespace
}  // namespace mend
