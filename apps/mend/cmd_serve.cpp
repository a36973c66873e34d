// mend serve CELL --scenario S: the cell console (docs/console.md), an HTTP server with a JSON API and the
// browser page, over one run of the cell through the scenario, reviewed by experts in the browser.
#include "cell_arguments.hpp"
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/model/text_input.hpp>
#include <mend/serve/console.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/usecase/run_session.hpp>

#include <cstdlib>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ServeArgs {
  usecase::CellInput input;
  usecase::RunRequest request;  // the run's options; reviewed by a person (the console's experts)
  std::string repo;
  std::string tokens;
  std::string host = "127.0.0.1";
  int port = 8080;
  double speed = 10;
  std::string web = MEND_WEB_DIR;
  std::optional<long long> resume;
};

// The tokens of --tokens FILE, else of $MEND_CONSOLE_TOKENS; the exit code when there are none usable.
std::expected<std::vector<serve::Token>, int> read_tokens(const std::string& file) {
  std::string text, origin;
  if (!file.empty()) {
    if (auto exposed = serve::exposed_token_file(file)) return std::unexpected(report_error(file, *exposed, false));
    auto read = model::read_input_text(file, 1 << 20);
    if (!read) return std::unexpected(report_error(file, read.error(), false));
    text = *read;
    origin = file;
  } else if (const char* env = std::getenv("MEND_CONSOLE_TOKENS")) {
    text = env;
    for (char& c : text)
      if (c == ';') c = '\n';
    origin = "$MEND_CONSOLE_TOKENS";
  } else {
    return std::unexpected(report_usage("serve",
                                        "the console needs tokens: --tokens FILE or $MEND_CONSOLE_TOKENS, lines ROLE "
                                        "NAME SECRET (role viewer, operator or expert)",
                                        false));
  }
  auto tokens = serve::parse_tokens(text, origin);
  if (!tokens) return std::unexpected(report_error(origin, tokens.error(), false));
  return std::move(*tokens);
}

int fail(const usecase::RunFailure& failure) {
  if (failure.usage) return report_usage("serve", failure.error.message, false);
  return report_error(failure.input, failure.error, false);
}

// The run the console serves: a new run of the options' request, or the logged run --resume names, which a
// console started (its experts review it).
std::expected<usecase::RunSession, int> open_session(const ServeArgs& a, repository::Repository& repo,
                                                     io::Compat compat) {
  const std::string repo_file = repository_file(a.repo);
  usecase::RunLog log{&repo, repo_file, [repo_file](repository::RunId id) {
                        return "mend serve --resume " + std::to_string(id) + " --repo " + repo_file + " --tokens FILE";
                      }};
  if (a.resume) {
    if (!a.input.paths.empty() || a.input.three_files() || !a.request.scenario_file.empty())
      return std::unexpected(report_usage("serve",
                                          "--resume takes the cell, the scenario and the run's options from its log: "
                                          "give only --repo, --tokens and the console's --host, --port, --speed, --web",
                                          false));
    auto session = usecase::RunSession::resume(*a.resume, {}, std::move(log));
    if (!session) return std::unexpected(fail(session.error()));
    if (session->request().review != usecase::ReviewMode::person)
      return std::unexpected(report_usage("serve",
                                          "run " + std::to_string(*a.resume) +
                                              " is reviewed by the simulated reviewer: continue it with mend run --resume " +
                                              std::to_string(*a.resume) + " --repo " + repo_file,
                                          false));
    return std::move(*session);
  }
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return std::unexpected(report_usage("serve", cells.error().message, false));
  if (a.request.scenario_file.empty())
    return std::unexpected(report_usage("serve", "give the scenario: --scenario FILE (docs/run.md)", false));
  usecase::RunRequest request = a.request;
  request.cell = cells->front();
  request.compat = compat;
  request.review = usecase::ReviewMode::person;
  auto inputs = usecase::read_run_inputs(std::move(request));
  if (!inputs) return std::unexpected(fail(inputs.error()));
  auto session = usecase::RunSession::start(std::move(*inputs), std::move(log));
  if (!session) return std::unexpected(fail(session.error()));
  return std::move(*session);
}

int serve(const ServeArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto tokens = read_tokens(a.tokens);
  if (!tokens) return tokens.error();
  auto repo = open_repository(a.repo, repository::Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), false);
  auto session = open_session(a, *repo, global.compat);
  if (!session) return session.error();
  if (auto notice = session->offline_notice()) std::cerr << "serve: " << *notice << "\n";
  const auto id = session->id();
  const bool resumed = session->resumed();
  const std::size_t replayed = session->logged_events();
  const std::string cell = session->cell().name, scenario = session->scenario().name;
  const std::string resume_command = session->resume_command();
  serve::Console console(std::move(*session), *repo,
                         {.host = a.host, .port = a.port, .speed = a.speed, .tokens = std::move(*tokens), .web = a.web});
  auto port = console.start();
  if (!port) return report_error(a.host, port.error(), false);
  std::cerr << "serve: run " << id << " is logged in " << repository_file(a.repo);
  if (resumed) {
    std::cerr << "; it resumes: its " << replayed << " logged events are replayed first\n";
    (void)console.session().start();
  } else {
    std::cerr << "; if the console stops before the run ends, continue it with: " << resume_command << "\n";
  }
  std::cerr << "serve: the console of " << cell << " is at http://" << a.host << ":" << *port << "/ (scenario '"
            << scenario << "'; Ctrl-C or POST /api/run/stop ends it)" << std::endl;
  console.wait(interrupt.flag());
  console.stop();
  return Exit::ok;
}

const Registration registration{Command{
    "serve",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Serve the cell console: a JSON API and a browser page to watch a run, review and approve");
      app.footer(
          "Tokens (--tokens FILE, else $MEND_CONSOLE_TOKENS with ';' between lines) are lines ROLE NAME SECRET\n"
          "(a token file must be private: chmod 600 FILE):\n"
          "a viewer reads, an operator also starts, pauses and reports events, an expert also approves,\n"
          "rejects and edits procedures and writes the instruction the console asks for when none was accepted.\n"
          "Requests send Authorization: Bearer SECRET. The API is described in docs/console.md and\n"
          "docs/openapi.yaml. Procedures come as in mend run: the repository's approved one, else the LLM's\n"
          "when one is configured (--llm-url, --llm-model or the environment; --offline: never), else the\n"
          "case-based generator's or the instruction reader's, reviewed by an expert in the inbox. Every\n"
          "event, plan, approval and reported event is logged in the repository before it takes effect: a\n"
          "console stopped or killed before its run ended continues it with --resume N.\n"
          "Exit codes: 0 stopped, 2 bad usage or unreadable input.");
      auto a = std::make_shared<ServeArgs>();
      add_cell_arguments(app, a->input, usecase::CellCount::one);
      app.add_option("--scenario", a->request.scenario_file, "Scenario file (docs/run.md)");
      add_repository_option(app, a->repo);
      app.add_option("--tokens", a->tokens, "Token file: lines ROLE NAME SECRET");
      app.add_option("--host", a->host, "Address to listen on")->capture_default_str();
      app.add_option("--port", a->port, "Port (0: any free one, printed)")->check(CLI::Range(0, 65535))->capture_default_str();
      app.add_option("--speed", a->speed, "Cell seconds per wall second")->check(number_option(0.01, 1e6))->capture_default_str();
      add_retrieval_options(app, a->request.k, a->request.candidates);
      app.add_option("--seed", a->request.seed, "Seed of the sampled durations (default: the scenario's, else 1)");
      app.add_flag("--mean-durations", a->request.mean_durations, "Every task takes its mean duration");
      app.add_option("--time-limit", a->request.time_limit_s, "Planner time limit per plan, seconds")
          ->check(seconds_option(0, 1e6))
          ->capture_default_str();
      app.add_option("--web", a->web, "Folder of the console page")->capture_default_str();
      add_llm_options(app, a->request.llm);
      app.add_option("--resume", a->resume,
                     "Continue run N of the repository's run log, which a console started and did not finish (it "
                     "was stopped or killed): the same cell, scenario and options; the log is replayed, then the "
                     "run goes on")
          ->check(CLI::PositiveNumber);
      return [a, &global] { return serve(*a, global); };
    },
    78}};

}  // namespace
}  // namespace mend::cli
