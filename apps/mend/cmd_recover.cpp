// mend recover CELL --contingency C (--procedure FILE | --from-repo | --entry ID) (--state S | --at T): split,
// derived disassembly and redo, the procedures applied, and a re-plan of everything left from now
// (docs/contingency.md). From the repository only approved procedures are taken, never those a simulated
// reviewer approved.
#include "cell_arguments.hpp"
#include "detection_request.hpp"
#include "formats.hpp"
#include "interrupt.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/check/check.hpp>
#include <mend/contingency/recover.hpp>
#include <mend/usecase/recovery_input.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/report/text.hpp>
#include <mend/repository/examples.hpp>

#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct RecoverArgs {
  usecase::CellInput input;
  std::string state;
  double at = -1;       // < 0: not given
  std::string nominal;  // with --at: the plan whose state at that time is used (default: mend's own)
  std::string contingency;
  std::string procedure;
  std::string from = "auto";
  std::string rules;
  double time_limit = 10;
  std::uint64_t seed = 1;
  std::string gantt;
  std::string out;
  std::string state_out;
  std::string schedule_out;
  std::string repo;
  bool from_repo = false;
  std::vector<long long> entries;
  bool json = false;
};

// Why an entry approved by a simulated reviewer is not applied, and how a person makes it usable.
std::string simulated_only(const repository::Entry& e) {
  const std::string id = std::to_string(e.id);
  return "entry " + id + " was approved by a simulated reviewer (" + e.review->reviewer +
         "), which serves simulations only: review it yourself (mend repo export --id " + id +
         " > FILE; mend review edit " + id + " FILE; mend review approve the new entry)";
}

// The approved entry each contingency takes: the one named with --entry (in contingency order), else the
// best approved match for the same cell and category that validates in the state at detection.
std::expected<std::vector<repository::Entry>, usecase::InputFailure> approved_entries(
    const RecoverArgs& a, const usecase::DetectionInputs& in) {
  const std::string file = repository_file(a.repo);
  auto fail = [&](std::string message) {
    return std::unexpected(usecase::InputFailure{file, {file + ": " + message, {}, model::ErrorKind::invalid}});
  };
  auto repo = open_repository(a.repo, repository::Repository::Open::read);
  if (!repo) return std::unexpected(usecase::InputFailure{file, repo.error()});
  if (!a.entries.empty() && a.entries.size() != in.contingencies.size())
    return fail(std::to_string(a.entries.size()) + " --entry for " + std::to_string(in.contingencies.size()) +
                " contingencies: give one per contingency, in the contingency file's order");
  std::vector<repository::Entry> out;
  for (std::size_t i = 0; i < in.contingencies.size(); ++i) {
    const auto& c = in.contingencies[i].contingency;
    const std::string which = "contingency '" + (c.name.empty() ? c.failed : c.name) + "'";
    if (!a.entries.empty()) {
      auto e = repo->get(a.entries[i]);
      if (!e) return std::unexpected(usecase::InputFailure{file, e.error()});
      if (e->status != repository::Status::approved)
        return fail("entry " + std::to_string(e->id) + " is " + std::string(repository::to_string(e->status)) +
                    ": only approved procedures are applied (mend review approve " + std::to_string(e->id) + ")");
      if (e->cell != in.cell.name)
        return fail("entry " + std::to_string(e->id) + " was approved for cell '" + e->cell + "', not '" +
                    in.cell.name + "'");
      if (e->review->simulated) return fail(simulated_only(*e));
      out.push_back(std::move(*e));
      continue;
    }
    auto chosen = repository::best_approved(*repo, c, in.cell, in.state, in.options.validate, repository::Use::real);
    if (!chosen) return std::unexpected(usecase::InputFailure{file, chosen.error()});
    if (!*chosen) {
      // Say so when only a simulated reviewer's approval would fit: it is there, but not for real use.
      auto simulated = repository::best_approved(*repo, c, in.cell, in.state, in.options.validate,
                                                 repository::Use::simulation);
      if (!simulated) return std::unexpected(usecase::InputFailure{file, simulated.error()});
      if (*simulated) return fail("no approved procedure for " + which + " fits; " + simulated_only(**simulated));
      return fail("no approved procedure for " + which + " fits cell '" + in.cell.name +
                  "' (same cell and category, shared words, valid now): propose one with mend propose and "
                  "approve it, or name one with --entry ID");
    }
    out.push_back(std::move(**chosen));
  }
  return out;
}

void print_list(const char* title, const std::vector<std::string>& items) {
  std::cout << "  " << title << " (" << items.size() << ")" << (items.empty() ? "" : ":") << "\n";
  for (const auto& s : items) std::cout << "    " << s << "\n";
}

void print_recovery(const contingency::Recovery& r, std::size_t contingencies, const model::Diagnostics& checked,
                    bool interrupted) {
  const auto& sched = r.plan.schedule;
  const double pct = r.delta_percent();
  std::cout << "recovery from " << contingencies << " contingenc" << (contingencies == 1 ? "y" : "ies")
            << " detected at now = " << model::format_number(r.state.now) << " s\n";
  if (interrupted) std::cout << "  interrupted (Ctrl-C): the search stopped early; the best plan so far follows\n";
  std::cout << "  nominal makespan " << model::format_number(r.nominal_makespan) << " s -> new makespan "
            << model::format_number(sched.makespan) << " s (delta " << (r.delta() >= 0 ? "+" : "")
            << model::format_number(r.delta()) << " s, " << (pct >= 0 ? "+" : "")
            << model::format_number(pct, 1) << " %), lower bound "
            << model::format_number(sched.lower_bound) << " s, " << schedule::to_string(sched.status) << "\n";
  std::cout << "  added nodes: " << r.parents.size() << " parents, " << r.undo.size() << " undo, " << r.redo.size()
            << " redo, " << r.recovery.size() << " recovery; derived undo+redo work "
            << model::format_number(r.derived_work_s) << " s";
  if (contingencies > 1)
    std::cout << " combined vs " << model::format_number(r.separate_derived_work_s)
              << " s when each contingency is handled on its own";
  std::cout << "\n";
  print_list("parents", r.parents);
  print_list("undo", r.undo);
  print_list("redo", r.redo);
  print_list("recovery", r.recovery);
  print_list("undone originals", r.undone_originals);
  print_list("blocked tasks", report::blocked_text(r.cell, sched));
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  print_diagnostics(std::cout, r.warnings);
  std::cout << "  independent check: " << (checked.has_errors() ? "FAILED" : "ok") << " (" << checked.error_count()
            << " errors)\n";
  print_diagnostics(std::cout, checked);
}

// --out, --state-out and --schedule-out, each in the format its suffix says.
std::expected<void, std::pair<std::string, model::Error>> write_outputs(const RecoverArgs& a,
                                                                         const contingency::Recovery& r,
                                                                         const std::string& title) {
  std::vector<std::pair<std::string, std::string>> files;
  if (!a.gantt.empty())
    files.emplace_back(a.gantt, viz::gantt_html(r.cell, r.plan.schedule, {.title = title, .state = &r.state}));
  if (!a.out.empty()) {
    const auto format = *choose_format({}, a.out, cell_formats(), CellFormat::native_yaml);
    auto text = io::write_native(r.cell, format == CellFormat::native_json ? io::Syntax::json : io::Syntax::yaml);
    if (!text) return std::unexpected(std::pair{a.out, std::move(text.error())});
    files.emplace_back(a.out, std::move(*text));
  }
  if (!a.state_out.empty())
    files.emplace_back(a.state_out,
                       io::write_state(r.cell, r.state, *choose_format({}, a.state_out, state_formats(), io::Syntax::yaml)));
  if (!a.schedule_out.empty())
    files.emplace_back(a.schedule_out,
                       schedule_text(*choose_format({}, a.schedule_out, schedule_formats(), ScheduleFormat::json),
                                     r.cell, r.plan.schedule, {}, {.title = title, .state = &r.state}));
  std::vector<io::OutputFile> outputs;
  for (auto& [path, text] : files) outputs.push_back({path, std::move(text)});
  const auto& cell = a.input;
  std::vector<std::filesystem::path> cell_files(cell.paths.begin(), cell.paths.end());
  for (const auto* f : {&cell.htn, &cell.task_model, &cell.problem}) cell_files.emplace_back(*f);
  if (auto w = write_files(outputs, cell_files, {a.state, a.nominal, a.contingency, a.procedure, a.rules}); !w)
    return std::unexpected(std::pair{outputs.front().path.string(), w.error()});
  return {};
}

int run(const RecoverArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return report_usage("recover", cells.error().message, a.json);
  usecase::RecoveryRequest request = detection_request(a, cells->front(), global.compat);
  request.procedure_file = a.procedure;
  request.procedure_syntax = a.from;
  request.plan.cancel = interrupt.flag();
  if (auto usable = usecase::check(request.detection); !usable)
    return report_usage("recover", usable.error().message, a.json);
  const bool from_repo = a.from_repo || !a.entries.empty();
  if (from_repo == !a.procedure.empty())
    return report_usage("recover", "give the procedure with --procedure FILE, or take it from the repository with "
                                   "--from-repo or --entry ID", a.json);
  std::expected<usecase::RecoveryInputs, usecase::InputFailure> inputs;
  std::vector<std::string> chosen;  // which entries the procedures came from
  if (from_repo) {
    auto detected = usecase::read_detection_inputs(request);
    if (!detected) return report_error(detected.error().input, detected.error().error, a.json);
    auto entries = approved_entries(a, *detected);
    if (!entries) return report_error(entries.error().input, entries.error().error, a.json);
    usecase::RecoveryInputs in{.cell = std::move(detected->cell),
                                .state = std::move(detected->state),
                                .options = std::move(detected->options)};
    for (std::size_t i = 0; i < entries->size(); ++i) {
      const auto& e = (*entries)[i];
      in.handlings.push_back({detected->contingencies[i].contingency, e.procedure});
      chosen.push_back("procedure from entry " + std::to_string(e.id) + " (" + e.procedure.name + "), approved by " +
                       e.review->reviewer + " at " + e.review->time);
    }
    inputs = std::move(in);
  } else {
    inputs = usecase::read_recovery_inputs(request);
  }
  if (!inputs) return report_error(inputs.error().input, inputs.error().error, a.json);

  auto r = contingency::recover(inputs->cell, inputs->state, inputs->handlings, inputs->options);
  if (!r) return report_error(from_repo ? repository_file(a.repo) : a.procedure, r.error(), a.json);
  r->notes.insert(r->notes.begin(), chosen.begin(), chosen.end());
  const model::Diagnostics checked = check::check_schedule(r->cell, r->state, r->plan.schedule);
  const std::string title = inputs->cell.name + " after " + inputs->handlings.front().contingency.name;
  if (auto written = write_outputs(a, *r, title); !written)
    return report_error(written.error().first, written.error().second, a.json);

  // As `mend schedule` on the new cell and state: work left unplanned is a problem, not a success.
  const int code = report::complete(r->plan.schedule, checked) ? Exit::ok : Exit::problems;
  if (a.json) return print_json(report::recovery(*r, checked, interrupt.interrupted()), code);
  print_recovery(*r, inputs->handlings.size(), checked, interrupt.interrupted());
  return code;
}

const Registration registration{Command{
    "recover",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Handle contingencies: split, derived disassembly and redo, procedures, re-plan from now");
      app.footer(
          "The procedure file may hold several procedures (code, tree or ops syntax); each contingency takes the one\n"
          "its `procedure:` key names, or the one at its position. Prints the new makespan, the delta against the\n"
          "nominal plan, the added nodes by role and the blocked tasks; every schedule is checked independently.\n"
          "Ctrl-C stops the planning early: the best plan so far is reported, marked as interrupted.\n"
          "Exit codes (as `mend schedule`): 0 every remaining task is planned and the check passes; 1 a procedure\n"
          "was rejected, some work is not planned (blocked tasks, infeasible, no schedule within the limit) or the\n"
          "check failed; the files are still written; 2 unreadable input or bad usage.");
      auto a = std::make_shared<RecoverArgs>();
      add_cell_arguments(app, a->input, usecase::CellCount::one);
      app.add_option("--state", a->state, "Execution state at detection (docs/state-format.md)");
      app.add_option("--at", a->at, "Instead of --state: the detection time; the state is read off the nominal plan")
          ->check(seconds_option(0));
      app.add_option("--nominal", a->nominal,
                     "With --at: the nominal schedule (mend JSON, CSV or the authors' allocation YAML) to read "
                     "the state off; default: mend plans the cell");
      app.add_option("--contingency", a->contingency, "Contingency file (docs/contingency.md)")->required();
      app.add_option("--procedure", a->procedure, "Procedure file ('-' = standard input)");
      app.add_flag("--from-repo", a->from_repo,
                   "Take each contingency's procedure from the repository: the best approved match for the same "
                   "cell and category that is valid now; approvals of simulated reviewers are not applied "
                   "(docs/repository.md)");
      app.add_option("--entry", a->entries, "Take the procedures from these approved repository entries, one per "
                                            "contingency in order (repeatable; not one a simulated reviewer approved)");
      add_repository_option(app, a->repo);
      app.add_option("--from", a->from, "Procedure syntax")
          ->check(CLI::IsMember({"auto", "code", "tree", "ops", "raw"}))
          ->capture_default_str();
      app.add_option("--rules", a->rules,
                     "Rules file adding parts, task parts, stations and disassembly rules to the cell "
                     "(for cells in the authors' format; docs/contingency.md)");
      app.add_option("--time-limit", a->time_limit, "Planner time limit in seconds")
          ->check(seconds_option(0, 1e6))
          ->capture_default_str();
      app.add_option("--seed", a->seed, "Planner seed")->capture_default_str();
      app.add_option("--gantt", a->gantt, "Write the new schedule as an HTML Gantt chart");
      app.add_option("--out", a->out, "Write the new cell: native JSON when the name ends in .json, else YAML");
      app.add_option("--state-out", a->state_out,
                     "Write the new execution state: JSON when the name ends in .json, else YAML");
      app.add_option("--schedule-out", a->schedule_out,
                     "Write the new schedule, in the format its suffix says (.csv, .yaml/.yml the authors' "
                     "allocation, .html a Gantt chart, else mend JSON); with --out and --state-out it can be "
                     "checked again: mend check NEW_CELL SCHEDULE --state NEW_STATE");
      app.add_flag("--json", a->json, "Print the result as one JSON object");
      return [a, &global] { return run(*a, global); };
    },
    60}};

}  // namespace
}  // namespace mend::cli
