// mend procedure check|apply|convert|extract|grammar: contingency handling procedures (docs/procedures.md).
// Procedure text is parsed by mend's own parsers and never executed.
#include "cell_arguments.hpp"
#include "formats.hpp"
#include "output.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/io/contingency_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/procedure/extract.hpp>
#include <mend/procedure/grammar.hpp>
#include <mend/procedure/source.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/procedure/validate.hpp>
#include <mend/report/text.hpp>

#include <iostream>

namespace mend::cli {
namespace {

using procedure::Procedure;

struct ProcedureArgs {
  std::string file;
  std::string from = "auto";  // auto | code | tree | ops | raw
  usecase::CellInput cell;
  std::string state;
  std::string name;           // one procedure of a file with several
  std::string planning_node;
  std::string format;         // convert, extract: the syntax written; grammar: gbnf or json-schema
  std::string out;
  std::string state_out;
  std::string contingency;    // extract: binds function parameters; grammar: makes it cell-specific
  bool json = false;
};

const FormatTable<procedure::Syntax>& procedure_formats() {
  static const FormatTable<procedure::Syntax> table{
      {{"code", procedure::Syntax::code}, {"tree", procedure::Syntax::tree}, {"ops", procedure::Syntax::ops}},
      {{".py", procedure::Syntax::code}}};
  return table;
}

std::expected<std::vector<Procedure>, model::Error> read_procedures(const ProcedureArgs& args) {
  return procedure::read_procedures(args.file, {args.from, args.name});
}

struct Context {
  model::Cell cell;
  std::string label;
  model::ExecutionState state;
  bool has_state = false;
  procedure::ValidateOptions options;
  model::Diagnostics cell_warnings;
};

// The cell (in any of its forms) and the state; on failure the input it concerns and the error.
std::expected<Context, std::pair<std::string, model::Error>> read_context(const ProcedureArgs& args,
                                                                          const GlobalOptions& global) {
  auto cells = usecase::cells(args.cell, usecase::CellCount::one);
  if (!cells) return std::unexpected(std::pair{std::string(), cells.error()});
  Context c;
  c.label = cells->front().label();
  c.options = usecase::validate_options(global.compat);
  auto loaded = usecase::load(cells->front(), global.compat);
  if (!loaded) return std::unexpected(std::pair{c.label, loaded.error()});
  c.cell = std::move(loaded->cell);
  c.cell_warnings = std::move(loaded->diagnostics);
  if (!args.state.empty()) {
    auto s = io::read_state(args.state, c.cell);
    if (!s) return std::unexpected(std::pair{args.state, s.error()});
    c.state = std::move(*s);
    c.has_state = true;
  }
  c.options.planning_node = args.planning_node;
  return c;
}

// The cell and the one contingency of --contingency, read like `mend recover` reads them.
std::expected<std::pair<Context, model::Contingency>, std::pair<std::string, model::Error>> read_contingency(
    const ProcedureArgs& args, const GlobalOptions& global) {
  auto context = read_context(args, global);
  if (!context) return std::unexpected(context.error());
  auto entries = io::read_contingencies(args.contingency, context->cell);
  if (!entries) return std::unexpected(std::pair{args.contingency, entries.error()});
  if (entries->size() != 1) {
    model::Error e;
    e.kind = model::ErrorKind::invalid;
    e.message = "holds " + std::to_string(entries->size()) + " contingencies; give a file with exactly one";
    return std::unexpected(std::pair{args.contingency, e});
  }
  model::Contingency c = entries->front().contingency;
  return std::pair{std::move(*context), std::move(c)};
}

int run_check(const ProcedureArgs& args, const GlobalOptions& global) {
  auto procedures = read_procedures(args);
  if (!procedures) return report_error(args.file, procedures.error(), args.json);
  auto context = read_context(args, global);
  if (!context) return report_error(context.error().first, context.error().second, args.json);
  std::vector<report::ProcedureCheck> checks;
  for (const auto& p : *procedures)
    checks.push_back({p, procedure::validate(p, context->cell, context->has_state ? &context->state : nullptr,
                                             context->options)});
  bool ok = true;
  for (const auto& c : checks) ok = ok && !c.found.has_errors();
  const int code = ok ? Exit::ok : Exit::problems;
  if (args.json)
    return print_json(report::procedure_checks(args.file, context->label, checks, context->cell_warnings), code);
  print_diagnostics(std::cout, context->cell_warnings);
  for (const auto& c : checks) {
    std::cout << c.found.str();
    std::cout << args.file << ": procedure '" << c.procedure.name << "' (" << c.procedure.operations.size()
              << " operations): "
              << (c.found.has_errors() ? std::to_string(c.found.error_count()) + " error(s)" : std::string("ok"))
              << ", " << c.found.warning_count() << " warning(s)\n";
  }
  return code;
}

int run_apply(const ProcedureArgs& args, const GlobalOptions& global) {
  auto procedures = read_procedures(args);
  if (!procedures) return report_error(args.file, procedures.error(), args.json);
  if (procedures->size() != 1)
    return report_usage("procedure apply",
                        args.file + " holds " + std::to_string(procedures->size()) +
                            " procedures; choose one with --name NAME",
                        args.json);
  auto context = read_context(args, global);
  if (!context) return report_error(context.error().first, context.error().second, args.json);
  const Procedure& p = procedures->front();
  auto applied = procedure::apply(p, context->cell, context->state, context->options);
  if (!applied) return report_error(args.file, applied.error(), args.json);
  std::vector<io::OutputFile> files;
  if (!args.out.empty()) {
    const auto format = *choose_format({}, args.out, cell_formats(), CellFormat::native_yaml);
    const auto syntax = format == CellFormat::native_json ? io::Syntax::json : io::Syntax::yaml;
    auto text = io::write_native(applied->cell, syntax);
    if (!text) return report_error(args.out, text.error(), args.json);
    files.push_back({args.out, std::move(*text)});
  }
  if (!args.state_out.empty()) {
    const auto syntax = *choose_format({}, args.state_out, state_formats(), io::Syntax::yaml);
    files.push_back({args.state_out, io::write_state(applied->cell, applied->state, syntax)});
  }
  if (auto written = write_files(files); !written)
    return report_error(args.file, written.error(), args.json);
  if (args.json) return print_json(report::application(args.file, p, *applied), Exit::ok);
  const auto& d = applied->diff;
  std::cout << applied->warnings.str();
  std::cout << "applied '" << p.name << "' at " << applied->planning_node << ": " << d.added_nodes.size()
            << " node(s) added, " << d.agent_models.size() << " agent model(s), " << d.agent_states.size()
            << " agent state change(s)\n";
  for (const auto& line : report::diff_lines(d)) std::cout << line << "\n";
  for (const auto& b : applied->newly_blocked) std::cout << "blocked: " << b << "\n";
  for (const auto& b : applied->newly_unblocked) std::cout << "unblocked: " << b << "\n";
  if (!args.out.empty()) std::cout << "new cell written to " << args.out << "\n";
  return Exit::ok;
}

// Prints text, or writes it to `out` unless that is a file the command read.
int write_or_print(const std::string& out, const std::string& text) {
  if (out.empty()) {
    std::cout << text;
    return Exit::ok;
  }
  if (auto written = write_files({{out, text}}); !written) return report_error(out, written.error(), false);
  return Exit::ok;
}

// The generic grammar or schema, or with --contingency the one for that cell and contingency.
int run_grammar(const ProcedureArgs& args, const GlobalOptions& global) {
  const bool gbnf = args.format == "gbnf";
  if (args.contingency.empty()) return write_or_print({}, gbnf ? procedure::gbnf_grammar() : procedure::ops_json_schema());
  auto read = read_contingency(args, global);
  if (!read) return report_error(read.error().first, read.error().second, false);
  const auto& [context, contingency] = *read;
  const auto vocabulary = procedure::vocabulary(context.cell, context.has_state ? &context.state : nullptr, contingency,
                                                procedure::procedure_name(contingency), context.options);
  return write_or_print({}, gbnf ? procedure::gbnf_grammar(vocabulary) : procedure::ops_json_schema(vocabulary));
}

int run_convert(const ProcedureArgs& args) {
  auto syntax = choose_format(args.format, args.out, procedure_formats());
  if (!syntax) return report_usage("procedure convert", syntax.error(), false);
  auto procedures = read_procedures(args);
  if (!procedures) return report_error(args.file, procedures.error(), false);
  return write_or_print(args.out, procedure::print(*procedures, *syntax));
}

int run_extract(const ProcedureArgs& args, const GlobalOptions& global) {
  auto text = procedure::read_source_text(args.file);
  if (!text) return report_error(args.file, text.error(), args.json);
  model::Contingency context;
  if (!args.contingency.empty()) {
    auto read = read_contingency(args, global);
    if (!read) return report_error(read.error().first, read.error().second, args.json);
    context = std::move(read->second);
  }
  auto x = procedure::extract(*text, args.file, context);
  const int code = x.procedures.empty() ? Exit::problems : Exit::ok;
  if (args.json) return print_json(report::extraction(args.file, x), code);
  for (const auto& s : x.skipped)
    std::cerr << args.file << ":" << s.first_line << (s.last_line != s.first_line ? "-" + std::to_string(s.last_line) : "")
              << ": skipped (" << s.reason << "): " << s.excerpt << "\n";
  for (const auto& n : x.notes) std::cerr << args.file << ": " << n << "\n";
  std::cout << procedure::print(x.procedures, *choose_format(args.format, {}, procedure_formats(), procedure::Syntax::code));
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
        add_cell_arguments(*sub, args->cell, usecase::CellCount::one, CellArgument::option);
        sub->add_option("--state", args->state, "Execution state (done/running tasks, agents away)");
        sub->add_option("--planning-node", args->planning_node,
                        "The node planning_node stands for (default: the failed node's parent, else the root)");
        add_json_flag(*sub, args->json);
      };
      auto* check = app.add_subcommand("check", "Validate procedures against a cell; exit 1 when any has errors");
      file_options(check);
      cell_options(check);
      auto* apply = app.add_subcommand("apply", "Apply one procedure as a transaction and print what changed");
      file_options(apply);
      cell_options(apply);
      apply->add_option("--out", args->out, "Write the new cell (native format; .json for JSON, else YAML)");
      apply->add_option("--state-out", args->state_out, "Write the new execution state (.json for JSON, else YAML)");
      auto* convert = app.add_subcommand("convert", "Print procedures in another syntax");
      file_options(convert);
      add_format_option(*convert, args->format, procedure_formats(),
                        "Target syntax: code, tree or ops; default: code when --out ends in .py (--to is its older "
                        "name)",
                        "--format,--to");
      convert->add_option("--out", args->out, "Write to this file instead of standard output");
      auto* extract = app.add_subcommand("extract", "Find procedures in a raw LLM answer; report what was skipped");
      extract->add_option("FILE", args->file, "The answer text (- for standard input)")->required();
      add_format_option(*extract, args->format, procedure_formats(),
                        "Print the procedures in this syntax (default code; --to is its older name)", "--format,--to");
      add_json_flag(*extract, args->json);
      auto contingency_options = [&](CLI::App* sub, const std::string& what) {
        add_cell_arguments(*sub, args->cell, usecase::CellCount::one, CellArgument::option);
        sub->add_option("--contingency", args->contingency, "Contingency file (one contingency; needs --cell): " + what);
        sub->add_option("--state", args->state, "With --contingency: the execution state at detection");
        sub->add_option("--planning-node", args->planning_node,
                        "The node planning_node stands for (default: the failed node's parent, else the root)");
      };
      contingency_options(extract, "binds the parameters of functions such as `def r3_down(agent):`");
      auto* grammar = app.add_subcommand("grammar", "Print the GBNF grammar of the code syntax or the ops JSON Schema");
      grammar->add_option("--format", args->format, "gbnf or json-schema")
          ->required()
          ->check(CLI::IsMember({"gbnf", "json-schema"}));
      contingency_options(grammar, "the cell-specific grammar, which admits only its parents, agents and new ids");
      return [args, &global, check, apply, convert, extract, grammar]() -> int {
        if (check->parsed()) return run_check(*args, global);
        if (apply->parsed()) return run_apply(*args, global);
        if (convert->parsed()) return run_convert(*args);
        if (extract->parsed()) return run_extract(*args, global);
        if (grammar->parsed()) return run_grammar(*args, global);
        return Exit::bad_input;
      };
    },
    60}};

}  // namespace
}  // namespace mend::cli
