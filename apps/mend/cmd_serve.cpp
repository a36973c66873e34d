// mend serve CELL --scenario S: the cell console (docs/console.md), an HTTP server with a JSON API and the
// browser page, over one run of the cell through the scenario, reviewed by experts in the browser.
#include "cell_arguments.hpp"
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/usecase/cell_input.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/model/text_input.hpp>
#include <mend/serve/console.hpp>

#include <cstdlib>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ServeArgs {
  usecase::CellInput input;
  std::string scenario;
  std::string repo;
  std::string tokens;
  std::string host = "127.0.0.1";
  int port = 8080;
  double speed = 10;
  std::optional<std::uint64_t> seed;
  bool mean_durations = false;
  double time_limit = 10;
  std::string web = MEND_WEB_DIR;
  usecase::LlmSettings llm;
};

int serve(const ServeArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  std::string token_text, token_origin;
  if (!a.tokens.empty()) {
    if (auto exposed = serve::exposed_token_file(a.tokens)) return report_error(a.tokens, *exposed, false);
    auto text = model::read_input_text(a.tokens, 1 << 20);
    if (!text) return report_error(a.tokens, text.error(), false);
    token_text = *text;
    token_origin = a.tokens;
  } else if (const char* env = std::getenv("MEND_CONSOLE_TOKENS")) {
    token_text = env;
    for (char& c : token_text)
      if (c == ';') c = '\n';
    token_origin = "$MEND_CONSOLE_TOKENS";
  } else {
    return report_usage("serve",
                        "the console needs tokens: --tokens FILE or $MEND_CONSOLE_TOKENS, lines ROLE NAME SECRET "
                        "(role viewer, operator or expert)",
                        false);
  }
  auto tokens = serve::parse_tokens(token_text, token_origin);
  if (!tokens) return report_error(token_origin, tokens.error(), false);
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return report_usage("serve", cells.error().message, false);
  auto loaded = usecase::load(cells->front(), global.compat);
  if (!loaded) return report_error(cells->front().label(), loaded.error(), false);
  if (a.scenario.empty()) return report_usage("serve", "give the scenario: --scenario FILE (docs/run.md)", false);
  auto scenario = io::read_scenario(a.scenario, loaded->cell);
  if (!scenario) return report_error(a.scenario, scenario.error(), false);
  auto repo = open_repository(a.repo, repository::Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), false);

  serve::ConsoleOptions options{.host = a.host, .port = a.port, .speed = a.speed, .tokens = std::move(*tokens),
                                .web = a.web};
  options.run.seed = a.seed.value_or(scenario->seed.value_or(1));
  options.run.sample_durations = !a.mean_durations;
  options.run.recover.plan.time_limit_s = a.time_limit;
  options.run.recover.validate = usecase::validate_options(global.compat);
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  usecase::GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured) return report_usage("serve", configured.error().str(), false);
  announce(choice, "serve");
  serve::Console console(loaded->cell, *scenario, *repo, choice.generator(generate::LlmFormat::code, case_based),
                         choice.generator(generate::LlmFormat::language, reader), std::move(options));
  auto port = console.start();
  if (!port) return report_error(a.host, port.error(), false);
  std::cerr << "serve: the console of " << loaded->cell.name << " is at http://" << a.host << ":" << *port
            << "/ (scenario '" << scenario->name << "'; Ctrl-C or POST /api/run/stop ends it)" << std::endl;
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
          "docs/openapi.yaml. Exit codes: 0 stopped, 2 bad usage or unreadable input.");
      auto a = std::make_shared<ServeArgs>();
      add_cell_arguments(app, a->input, usecase::CellCount::one);
      app.add_option("--scenario", a->scenario, "Scenario file (docs/run.md)");
      add_repository_option(app, a->repo);
      app.add_option("--tokens", a->tokens, "Token file: lines ROLE NAME SECRET");
      app.add_option("--host", a->host, "Address to listen on")->capture_default_str();
      app.add_option("--port", a->port, "Port (0: any free one, printed)")->check(CLI::Range(0, 65535))->capture_default_str();
      app.add_option("--speed", a->speed, "Cell seconds per wall second")->check(number_option(0.01, 1e6))->capture_default_str();
      app.add_option("--seed", a->seed, "Seed of the sampled durations (default: the scenario's, else 1)");
      app.add_flag("--mean-durations", a->mean_durations, "Every task takes its mean duration");
      app.add_option("--time-limit", a->time_limit, "Planner time limit per plan, seconds")
          ->check(seconds_option(0, 1e6))
          ->capture_default_str();
      app.add_option("--web", a->web, "Folder of the console page")->capture_default_str();
      add_llm_options(app, a->llm);
      return [a, &global] { return serve(*a, global); };
    },
    78}};

}  // namespace
}  // namespace mend::cli
