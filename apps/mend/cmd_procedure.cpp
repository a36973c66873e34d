// mend procedure check|apply|convert|extract|grammar: contingency handling procedures (docs/procedures.md).
// Procedure text is parsed by mend's own parsers and never executed.
#include "cell_options.hpp"
#include "command.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/procedure/extract.hpp>
#include <mend/procedure/grammar.hpp>
#include <mend/procedure/source.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/procedure/validate.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

namespace mend::cli {
namespace {

using nlohmann::ordered_json;
using procedure::Procedure;

struct ProcedureArgs {
  std::string file;
  std::string from = "auto";  // auto | code | tree | ops | raw
  std::string cell;
  std::string state;
  std::string name;           // one procedure of a file with several
  std::string planning_node;
  std::string to;             // convert
  std::string out;
  std::string state_out;
  std::string format;         // grammar
  bool json = false;
};

int fail(const std::string& message, int code, bool json) {
  if (json) {
    std::cout << dump(ordered_json{{"ok", false}, {"exit_code", code}, {"error", message}}) << "\n";
  } else {
    std::cerr << "mend procedure: " << message << "\n";
  }
  return code;
}

int fail(const model::Error& error, bool json) {
  const int code = error.kind == model::ErrorKind::unreadable ? Exit::bad_input : Exit::problems;
  std::string message = error.message;
  for (const auto& d : error.details.items)
    if (d.message != error.message && message.find(d.message) == std::string::npos) message += "\n" + d.str();
    else if (!d.hint.empty()) message += " (fix: " + d.hint + ")";
  return fail(message, code, json);
}

std::expected<std::vector<Procedure>, model::Error> read_procedures(const ProcedureArgs& args) {
  return procedure::read_procedures(args.file, {args.from, args.name});
}

struct Context {
  model::Cell cell;
  model::ExecutionState state;
  bool has_state = false;
  procedure::ValidateOptions options;
  model::Diagnostics cell_warnings;
};

std::expected<Context, model::Error> read_context(const ProcedureArgs& args, const GlobalOptions& global) {
  Context c;
  io::LoadOptions load;
  if (global.compat == "authors") {
    load.compat = io::Compat::authors;
    c.options.allow_missing_durations = true;
  }
  auto loaded = io::load_cell(args.cell, load);
  if (!loaded) return std::unexpected(loaded.error());
  c.cell = std::move(loaded->cell);
  c.cell_warnings = std::move(loaded->diagnostics);
  if (!args.state.empty()) {
    auto s = io::read_state(args.state, c.cell);
    if (!s) return std::unexpected(s.error());
    c.state = std::move(*s);
    c.has_state = true;
  }
  c.options.planning_node = args.planning_node;
  return c;
}


int run_check(const ProcedureArgs& args, const GlobalOptions& global) {
  auto procedures = read_procedures(args);
  if (!procedures) return fail(procedures.error(), args.json);
  auto context = read_context(args, global);
  if (!context) return fail(context.error(), args.json);
  bool ok = true;
  ordered_json list = ordered_json::array();
  for (const auto& p : *procedures) {
    auto found = procedure::validate(p, context->cell, context->has_state ? &context->state : nullptr, context->options);
    ok = ok && !found.has_errors();
    if (args.json) {
      list.push_back({{"name", p.name},
                      {"operations", p.operations.size()},
                      {"ok", !found.has_errors()},
                      {"errors", found.error_count()},
                      {"warnings", found.warning_count()},
                      {"diagnostics", ordered_json(to_json(found))}});
    } else {
      std::cout << found.str();
      std::cout << args.file << ": procedure '" << p.name << "' (" << p.operations.size() << " operations): "
                << (found.has_errors() ? std::to_string(found.error_count()) + " error(s)" : std::string("ok"))
                << ", " << found.warning_count() << " warning(s)\n";
    }
  }
  const int code = ok ? Exit::ok : Exit::problems;
  if (args.json)
    std::cout << dump(ordered_json{{"file", args.file}, {"cell", args.cell}, {"ok", ok}, {"exit_code", code}, {"procedures", list}})
              << "\n";
  return code;
}

int run_apply(const ProcedureArgs& args, const GlobalOptions& global) {
  auto procedures = read_procedures(args);
  if (!procedures) return fail(procedures.error(), args.json);
  if (procedures->size() != 1)
    return fail(args.file + " holds " + std::to_string(procedures->size()) +
                    " procedures; choose one with --name NAME",
                Exit::bad_input, args.json);
  auto context = read_context(args, global);
  if (!context) return fail(context.error(), args.json);
  const Procedure& p = procedures->front();
  auto applied = procedure::apply(p, context->cell, context->state, context->options);
  if (!applied) {
    if (args.json)
      std::cout << dump(ordered_json{{"file", args.file},
                         {"ok", false},
                         {"exit_code", Exit::problems},
                         {"error", applied.error().message},
                         {"diagnostics", ordered_json(to_json(applied.error().details))}})
                << "\n";
    else
      std::cout << applied.error().details.str() << applied.error().message << "\n";
    return Exit::problems;
  }
  if (!args.out.empty()) {
    const auto syntax = args.out.ends_with(".json") ? io::NativeSyntax::json : io::NativeSyntax::yaml;
    if (auto written = write_file(args.out, io::write_native(applied->cell, syntax)); !written)
      return fail(written.error(), args.json);
  }
  if (!args.state_out.empty()) {
    const auto syntax = args.state_out.ends_with(".json") ? io::Syntax::json : io::Syntax::yaml;
    if (auto written = write_file(args.state_out, io::write_state(applied->cell, applied->state, syntax)); !written)
      return fail(written.error(), args.json);
  }
  const auto& d = applied->diff;
  if (args.json) {
    ordered_json nodes = ordered_json::array(), models = ordered_json::array(), states = ordered_json::array();
    for (const auto& n : d.added_nodes) {
      ordered_json j = {{"path", n.path}, {"type", n.kind}, {"position", n.position}};
      if (n.agent) j["agent"] = *n.agent;
      if (n.duration) j["duration"] = *n.duration;
      nodes.push_back(std::move(j));
    }
    for (const auto& m : d.agent_models) models.push_back({{"task", m.task}, {"agent", m.agent}, {"duration", m.duration}});
    for (const auto& s : d.agent_states) {
      ordered_json j = {{"agent", s.agent}, {"from", s.from}, {"to", s.to}};
      if (s.until) j["until"] = *s.until;
      states.push_back(std::move(j));
    }
    std::cout << dump(ordered_json{{"file", args.file},
                       {"procedure", p.name},
                       {"ok", true},
                       {"exit_code", Exit::ok},
                       {"planning_node", applied->planning_node},
                       {"added_nodes", nodes},
                       {"agent_models", models},
                       {"agent_states", states},
                       {"newly_blocked", applied->newly_blocked},
                       {"newly_unblocked", applied->newly_unblocked},
                       {"diagnostics", ordered_json(to_json(applied->warnings))}})
              << "\n";
    return Exit::ok;
  }
  std::cout << applied->warnings.str();
  std::cout << "applied '" << p.name << "' at " << applied->planning_node << ": " << d.added_nodes.size()
            << " node(s) added, " << d.agent_models.size() << " agent model(s), " << d.agent_states.size()
            << " agent state change(s)\n";
  for (const auto& n : d.added_nodes) {
    std::cout << "+ " << n.path << " (" << n.kind << ", position " << n.position;
    if (n.agent) std::cout << ", " << *n.agent << " " << model::format_number(n.duration.value_or(0)) << " s";
    std::cout << ")\n";
  }
  for (const auto& m : d.agent_models)
    std::cout << "+ model " << m.task << ": " << m.agent << " " << model::format_number(m.duration) << " s\n";
  for (const auto& s : d.agent_states)
    std::cout << "~ agent " << s.agent << ": " << s.from << " -> " << s.to
              << (s.until ? " until " + model::format_number(*s.until) : std::string()) << "\n";
  for (const auto& b : applied->newly_blocked) std::cout << "blocked: " << b << "\n";
  for (const auto& b : applied->newly_unblocked) std::cout << "unblocked: " << b << "\n";
  if (!args.out.empty()) std::cout << "new cell written to " << args.out << "\n";
  return Exit::ok;
}

int write_or_print(const std::string& out, const std::string& text) {
  if (out.empty()) {
    std::cout << text;
    return Exit::ok;
  }
  if (auto written = write_file(out, text); !written) return fail(written.error(), false);
  return Exit::ok;
}

int run_convert(const ProcedureArgs& args) {
  auto procedures = read_procedures(args);
  if (!procedures) return fail(procedures.error(), false);
  return write_or_print(args.out, procedure::print(*procedures, *procedure::parse_syntax(args.to)));
}

int run_extract(const ProcedureArgs& args) {
  auto text = procedure::read_source_text(args.file);
  if (!text) return fail(text.error(), args.json);
  auto x = procedure::extract(*text, args.file);
  const int code = x.procedures.empty() ? Exit::problems : Exit::ok;
  if (args.json) {
    ordered_json skipped = ordered_json::array();
    for (const auto& s : x.skipped)
      skipped.push_back({{"first_line", s.first_line}, {"last_line", s.last_line}, {"reason", s.reason}, {"text", s.excerpt}});
    ordered_json names = ordered_json::array();
    for (const auto& p : x.procedures) names.push_back(p.name);
    std::cout << dump(ordered_json{{"file", args.file},
                       {"ok", code == Exit::ok},
                       {"exit_code", code},
                       {"procedures", names},
                       {"code", procedure::print_code(x.procedures)},
                       {"skipped", skipped},
                       {"notes", x.notes}})
              << "\n";
    return code;
  }
  for (const auto& s : x.skipped)
    std::cerr << args.file << ":" << s.first_line << (s.last_line != s.first_line ? "-" + std::to_string(s.last_line) : "")
              << ": skipped (" << s.reason << "): " << s.excerpt << "\n";
  for (const auto& n : x.notes) std::cerr << args.file << ": " << n << "\n";
  std::cout << procedure::print(x.procedures, args.to.empty() ? procedure::Syntax::code : *procedure::parse_syntax(args.to));
  if (x.procedures.empty()) std::cerr << args.file << ": no procedure found\n";
  return code;
}

const Registration registration{Command{
    "procedure",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Contingency handling procedures: check, apply, convert, extract from LLM answers, grammars");
      app.require_subcommand(1);
      auto args = std::make_shared<ProcedureArgs>();
      const auto syntaxes = CLI::IsMember({"auto", "code", "tree", "ops", "raw"});
      auto file_options = [&](CLI::App* sub) {
        sub->add_option("FILE", args->file, "The procedure file (- for standard input)")->required();
        sub->add_option("--from", args->from, "Syntax of FILE: auto (by content), code, tree, ops, or raw (an LLM answer)")
            ->check(syntaxes);
        sub->add_option("--name", args->name, "Only the procedure with this name (files may hold several)");
      };
      auto cell_options = [&](CLI::App* sub) {
        sub->add_option("--cell", args->cell, "The cell the procedure edits (native file or authors' problem description)")
            ->required();
        sub->add_option("--state", args->state, "Execution state (done/running tasks, agents away)");
        sub->add_option("--planning-node", args->planning_node,
                        "The node planning_node stands for (default: the failed node's parent, else the root)");
        sub->add_flag("--json", args->json, "Machine-readable output on stdout");
      };
      auto* check = app.add_subcommand("check", "Validate procedures against a cell; exit 1 when any has errors");
      file_options(check);
      cell_options(check);
      auto* apply = app.add_subcommand("apply", "Apply one procedure as a transaction and print what changed");
      file_options(apply);
      cell_options(apply);
      apply->add_option("--out", args->out, "Write the new cell (native format; .json for JSON, else YAML)");
      apply->add_option("--state-out", args->state_out, "Write the new execution state");
      auto* convert = app.add_subcommand("convert", "Print procedures in another syntax");
      file_options(convert);
      convert->add_option("--to", args->to, "Target syntax")->required()->check(CLI::IsMember({"code", "tree", "ops"}));
      convert->add_option("--out", args->out, "Write to this file instead of standard output");
      auto* extract = app.add_subcommand("extract", "Find procedures in a raw LLM answer; report what was skipped");
      extract->add_option("FILE", args->file, "The answer text (- for standard input)")->required();
      extract->add_option("--to", args->to, "Print the procedures in this syntax (default code)")
          ->check(CLI::IsMember({"code", "tree", "ops"}));
      extract->add_flag("--json", args->json, "Machine-readable output on stdout");
      auto* grammar = app.add_subcommand("grammar", "Print the GBNF grammar of the code syntax or the ops JSON Schema");
      grammar->add_option("--format", args->format, "gbnf or json-schema")
          ->required()
          ->check(CLI::IsMember({"gbnf", "json-schema"}));
      return [args, &global, check, apply, convert, extract, grammar]() -> int {
        if (check->parsed()) return run_check(*args, global);
        if (apply->parsed()) return run_apply(*args, global);
        if (convert->parsed()) return run_convert(*args);
        if (extract->parsed()) return run_extract(*args);
        if (grammar->parsed())
          return write_or_print({}, args->format == "gbnf" ? procedure::gbnf_grammar() : procedure::ops_json_schema());
        return Exit::bad_input;
      };
    },
    60}};

}  // namespace
}  // namespace mend::cli
