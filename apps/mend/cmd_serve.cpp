// mend serve CELL --scenario S: the cell console (docs/console.md), an HTTP server with a JSON API and the
// browser page, over one run of the cell through the scenario, reviewed by experts in the browser.
#include "cell_arguments.hpp"
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/execute/journal.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/report/json.hpp>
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

// A path as the log keeps it: absolute, so that --resume finds the same files from any folder.
std::string absolute_path(const std::string& path) {
  if (path.empty()) return path;
  std::error_code ec;
  const auto full = std::filesystem::absolute(path, ec);
  return ec ? path : full.lexically_normal().string();
}

// What a console run is started with, as its log's header keeps it: --resume starts it again the same way.
report::Json header_of(ServeArgs a, io::Compat compat, const model::Cell& cell, const std::string& events_text) {
  for (auto& p : a.input.paths) p = absolute_path(p);
  for (auto* p : {&a.input.htn, &a.input.task_model, &a.input.problem, &a.scenario}) *p = absolute_path(*p);
  return {{"console", {{"paths", a.input.paths}, {"htn", a.input.htn}, {"task_model", a.input.task_model},
                       {"problem", a.input.problem}, {"scenario", a.scenario},
                       {"seed", a.seed ? report::Json(*a.seed) : report::Json()}, {"mean_durations", a.mean_durations},
                       {"time_limit", a.time_limit}, {"llm_url", a.llm.url}, {"llm_model", a.llm.model},
                       {"offline", a.llm.offline}, {"repair_rounds", a.llm.repair_rounds},
                       {"temperature", a.llm.temperature},
                       {"llm_seed", a.llm.seed ? report::Json(*a.llm.seed) : report::Json()}}},
          {"compat", usecase::compat_name(compat)},
          {"cell", io::write_native(cell, io::Syntax::json).value()},
          {"events_text", events_text}};
}

// The logged run's options, in place of those given (the console's own, --host, --port, --speed, --web and
// --tokens, stay as given).
std::expected<std::pair<ServeArgs, io::Compat>, std::string> logged_args(const report::Json& header, ServeArgs a) {
  try {
    const auto& j = header.at("console");
    a.input.paths = j.at("paths").get<std::vector<std::string>>();
    a.input.htn = j.at("htn").get<std::string>();
    a.input.task_model = j.at("task_model").get<std::string>();
    a.input.problem = j.at("problem").get<std::string>();
    a.scenario = j.at("scenario").get<std::string>();
    if (!j.at("seed").is_null()) a.seed = j.at("seed").get<std::uint64_t>();
    a.mean_durations = j.at("mean_durations").get<bool>();
    a.time_limit = j.at("time_limit").get<double>();
    a.llm = {j.at("llm_url").get<std::string>(), j.at("llm_model").get<std::string>(), j.at("offline").get<bool>(),
             j.at("repair_rounds").get<int>(), j.at("temperature").get<double>(), std::nullopt};
    if (!j.at("llm_seed").is_null()) a.llm.seed = j.at("llm_seed").get<long long>();
    io::Compat compat = io::Compat::strict;
    for (const auto& [name, value] : usecase::compat_names())
      if (name == header.at("compat").get<std::string>()) compat = value;
    return std::pair{std::move(a), compat};
  } catch (const report::Json::exception& e) {
    return std::unexpected(std::string("it was not started by mend serve, or by another version of it: ") + e.what());
  }
}

// The run the console serves: a new one, or the logged run --resume names, on the same cell and events.
struct ServedRun {
  ServeArgs args;
  io::Compat compat = io::Compat::strict;
  model::Cell cell;
  model::Scenario scenario;
  std::string events_text;                  // as read, for a new run's log
  std::optional<execute::Journal> journal;  // a resumed run's; a new run's is started once all else is ready
};

std::expected<ServedRun, int> served_run(const ServeArgs& given, repository::Repository& repo, io::Compat compat) {
  const std::string repo_file = repository_file(given.repo);
  ServedRun r{given, compat, {}, {}, {}, std::nullopt};
  std::string logged_cell, events_text;
  if (given.resume) {
    if (!given.input.paths.empty() || given.input.three_files() || !given.scenario.empty())
      return std::unexpected(report_usage("serve",
                                          "--resume takes the cell, the scenario and the run's options from its log: "
                                          "give only --repo, --tokens and the console's --host, --port, --speed, --web",
                                          false));
    auto resumed = execute::Journal::resume(repo, *given.resume);
    if (!resumed) return std::unexpected(report_error(repo_file, resumed.error(), false));
    r.journal.emplace(std::move(*resumed));
    const auto header = report::Json::parse(r.journal->header(), nullptr, false);
    auto logged = logged_args(header, given);
    if (!logged)
      return std::unexpected(report_error(repo_file, {"run " + std::to_string(*given.resume) + " cannot be resumed by the console: " + logged.error(), {}, model::ErrorKind::unreadable}, false));
    std::tie(r.args, r.compat) = std::move(*logged);
    logged_cell = header.at("cell").get<std::string>();
    events_text = header.at("events_text").get<std::string>();
  }
  auto cells = usecase::cells(r.args.input, usecase::CellCount::one);
  if (!cells) return std::unexpected(report_usage("serve", cells.error().message, false));
  auto loaded = usecase::load(cells->front(), r.compat);
  if (!loaded) return std::unexpected(report_error(cells->front().label(), loaded.error(), false));
  r.cell = std::move(loaded->cell);
  if (given.resume && io::write_native(r.cell, io::Syntax::json) != logged_cell)
    return std::unexpected(report_error(cells->front().label(),
                                        {"the cell is no longer the one run " + std::to_string(*given.resume) +
                                             " started with (its files changed since): restore them to resume, or start a new run",
                                         {}, model::ErrorKind::invalid},
                                        false));
  if (!given.resume) {
    if (r.args.scenario.empty()) return std::unexpected(report_usage("serve", "give the scenario: --scenario FILE (docs/run.md)", false));
    auto text = model::read_input_text(r.args.scenario, io::DocumentLimits{}.max_bytes);
    if (!text) return std::unexpected(report_error(r.args.scenario, text.error(), false));
    events_text = std::move(*text);
  }
  auto scenario = io::scenario_from_text(events_text, r.args.scenario, r.cell);
  if (!scenario) return std::unexpected(report_error(r.args.scenario, scenario.error(), false));
  r.scenario = std::move(*scenario);
  r.events_text = std::move(events_text);
  return r;
}

int serve(const ServeArgs& given, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto tokens = read_tokens(given.tokens);
  if (!tokens) return tokens.error();
  auto repo = open_repository(given.repo, repository::Repository::Open::existing);
  if (!repo) return report_error(repository_file(given.repo), repo.error(), false);
  auto run = served_run(given, *repo, global.compat);
  if (!run) return run.error();
  const ServeArgs& a = run->args;
  serve::ConsoleOptions options{.host = a.host, .port = a.port, .speed = a.speed, .tokens = std::move(*tokens),
                                .web = a.web};
  options.run.seed = a.seed.value_or(run->scenario.seed.value_or(1));
  options.run.sample_durations = !a.mean_durations;
  options.run.recover.plan.time_limit_s = a.time_limit;
  options.run.recover.validate = usecase::validate_options(run->compat);
  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  usecase::GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured) return report_usage("serve", configured.error().str(), false);
  announce(choice, "serve");
  const std::string repo_file = repository_file(given.repo);
  if (!run->journal) {
    auto started = execute::Journal::start(*repo, header_of(a, run->compat, run->cell, run->events_text).dump());
    if (!started) return report_error(repo_file, started.error(), false);
    run->journal.emplace(std::move(*started));
  }
  const auto id = run->journal->id();
  const std::size_t replayed = run->journal->logged_events();
  serve::Console console(run->cell, run->scenario, *repo, choice.generator(generate::LlmFormat::code, case_based),
                         choice.generator(generate::LlmFormat::language, reader), std::move(options),
                         std::move(run->journal));
  auto port = console.start();
  if (!port) return report_error(a.host, port.error(), false);
  std::cerr << "serve: run " << id << " is logged in " << repo_file;
  if (given.resume) {
    std::cerr << "; it resumes: its " << replayed << " logged events are replayed first\n";
    (void)console.session().start();
  } else {
    std::cerr << "; if the console stops before the run ends, continue it with: mend serve --resume " << id
              << " --repo " << repo_file << " --tokens FILE\n";
  }
  std::cerr << "serve: the console of " << run->cell.name << " is at http://" << a.host << ":" << *port
            << "/ (scenario '" << run->scenario.name << "'; Ctrl-C or POST /api/run/stop ends it)" << std::endl;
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
