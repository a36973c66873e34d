// mend recover CELL --contingency C (--procedure FILE | --from-repo | --entry ID) (--state S | --at T): split,
// derived disassembly and redo, the procedures applied, and a re-plan of everything left from now
// (docs/contingency.md). From the repository only approved procedures are taken, never those a simulated
// reviewer approved.
#include "cell_arguments.hpp"
#include "detection_arguments.hpp"
#include "formats.hpp"
#include "interrupt.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"

#include <mend/contingency/recover.hpp>
#include <mend/usecase/recover.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/report/text.hpp>

#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct RecoverArgs {
  usecase::CellInput input;
  DetectionArgs detection;
  std::string procedure;
  std::string from = "auto";
  std::string gantt;
  std::string out;
  std::string state_out;
  std::string schedule_out;
  std::string repo;
  bool from_repo = false;
  std::vector<long long> entries;
  bool json = false;
};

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
  if (auto w = write_files(outputs); !w)
    return std::unexpected(std::pair{outputs.front().path.string(), w.error()});
  return {};
}

// The request the options give; a usage error as the message.
std::expected<usecase::RecoverRequest, std::string> recover_request(const RecoverArgs& a, const GlobalOptions& global,
                                                                   const StopOnInterrupt& interrupt) {
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return std::unexpected(cells.error().message);
  usecase::RecoverRequest request{.inputs = detection_request(a.detection, cells->front(), global.compat),
                                  .from_repository = a.from_repo || !a.entries.empty(),
                                  .entries = {a.entries.begin(), a.entries.end()}};
  request.inputs.procedure_file = a.procedure;
  request.inputs.procedure_syntax = a.from;
  request.inputs.plan.cancel = interrupt.flag();
  if (auto usable = usecase::check(request.inputs.detection); !usable) return std::unexpected(usable.error().message);
  if (request.from_repository == !a.procedure.empty())
    return std::unexpected("give the procedure with --procedure FILE, or take it from the repository with "
                           "--from-repo or --entry ID");
  return request;
}

int run(const RecoverArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto request = recover_request(a, global, interrupt);
  if (!request) return report_usage("recover", request.error(), a.json);
  std::optional<repository::Repository> repo;
  if (request->from_repository) {
    auto opened = open_repository(a.repo, repository::Repository::Open::read);
    if (!opened) return report_error(repository_file(a.repo), opened.error(), a.json);
    repo.emplace(std::move(*opened));
  }
  auto result = usecase::recover(*request, repo ? &*repo : nullptr);
  if (!result) return report_failure(result.error(), "recover", a.repo, a.json);
  const auto& r = result->recovery;
  if (auto written = write_outputs(a, r, result->title); !written)
    return report_error(written.error().first, written.error().second, a.json);
  const int code = result->complete() ? Exit::ok : Exit::problems;
  if (a.json) return print_json(report::recovery(r, result->checked, interrupt.interrupted()), code);
  print_recovery(r, result->contingencies, result->checked, interrupt.interrupted());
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
      add_detection_options(app, a->detection, "Contingency file (docs/contingency.md)");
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
      app.add_option("--gantt", a->gantt, "Write the new schedule as an HTML Gantt chart");
      app.add_option("--out", a->out, "Write the new cell: native JSON when the name ends in .json, else YAML");
      app.add_option("--state-out", a->state_out,
                     "Write the new execution state: JSON when the name ends in .json, else YAML");
      app.add_option("--schedule-out", a->schedule_out,
                     "Write the new schedule, in the format its suffix says (.csv, .yaml/.yml the authors' "
                     "allocation, .html a Gantt chart, else mend JSON); with --out and --state-out it can be "
                     "checked again: mend check NEW_CELL SCHEDULE --state NEW_STATE");
      add_json_flag(app, a->json);
      return [a, &global] { return run(*a, global); };
    },
    60}};

}  // namespace
}  // namespace mend::cli
