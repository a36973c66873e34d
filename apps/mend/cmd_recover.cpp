// mend recover CELL --contingency C --procedure FILE (--state S | --at T): split, derived disassembly and redo,
// the procedures applied, and a re-plan of everything left from now (docs/contingency.md).
#include "cell_options.hpp"
#include "seconds_option.hpp"

#include <mend/check/check.hpp>
#include <mend/contingency/recover.hpp>
#include <mend/io/cell_overlay.hpp>
#include <mend/io/contingency_io.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/source.hpp>
#include <mend/schedule/snapshot.hpp>
#include <mend/viz/gantt.hpp>

#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct RecoverArgs {
  CellSource source;
  std::string state;
  double at = -1;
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
  bool json = false;
};

model::Error usage_error(std::string message) { return {std::move(message), {}, model::ErrorKind::unreadable}; }

// Pairs each contingency with its procedure: by the entry's `procedure` name, else by position.
std::expected<std::vector<contingency::Handling>, model::Error> pair_up(
    const std::vector<io::ContingencyEntry>& entries, const std::vector<procedure::Procedure>& procedures,
    const std::string& procedure_file) {
  std::vector<contingency::Handling> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const procedure::Procedure* chosen = nullptr;
    if (!e.procedure.empty()) {
      for (const auto& p : procedures)
        if (p.name == e.procedure) chosen = &p;
      if (!chosen)
        return std::unexpected(usage_error(procedure_file + ": no procedure named '" + e.procedure +
                                           "' (asked for by contingency '" + e.contingency.name + "')"));
    } else if (i < procedures.size()) {
      chosen = &procedures[i];
    } else {
      return std::unexpected(usage_error("contingency '" + e.contingency.name + "' has no procedure: " +
                                         procedure_file + " holds " + std::to_string(procedures.size()) +
                                         "; name one with `procedure:` in the contingency file"));
    }
    out.push_back({e.contingency, *chosen});
  }
  return out;
}

nlohmann::json strings(const std::vector<std::string>& v) { return nlohmann::json(v); }

void print_list(const char* title, const std::vector<std::string>& items) {
  std::cout << "  " << title << " (" << items.size() << ")" << (items.empty() ? "" : ":") << "\n";
  for (const auto& s : items) std::cout << "    " << s << "\n";
}

int run(const RecoverArgs& a, const GlobalOptions& global) {
  auto refs = cells(a.source, CellArity::one);
  if (!refs) return report_usage("recover", refs.error(), a.json);
  if (a.state.empty() == (a.at < 0))
    return report_usage("recover", "give the execution state at detection: --state FILE or --at SECONDS", a.json);
  if (!a.nominal.empty() && a.at < 0)
    return report_usage("recover", "--nominal goes with --at: the state is read off that plan at that time", a.json);
  const CellRef& ref = refs->front();
  auto loaded = load(ref, a.source, global);
  if (!loaded) return report_error(ref.label, loaded.error(), a.json);
  model::Cell cell = std::move(loaded->cell);
  if (!a.rules.empty())
    if (auto applied = io::apply_rules(cell, a.rules); !applied) return report_error(a.rules, applied.error(), a.json);

  schedule::PlanOptions plan_options{.time_limit_s = a.time_limit, .seed = a.seed};
  contingency::RecoverOptions options{.plan = plan_options};
  if (global.compat == "authors") options.validate.allow_missing_durations = true;
  model::ExecutionState state;
  if (!a.state.empty()) {
    auto s = io::read_state(a.state, cell);
    if (!s) return report_error(a.state, s.error(), a.json);
    state = std::move(*s);
  } else if (!a.nominal.empty()) {
    auto nominal = io::read_schedule(a.nominal, cell);
    if (!nominal) return report_error(a.nominal, nominal.error(), a.json);
    state = schedule::state_at(nominal->schedule, a.at);
    for (const auto& as : nominal->schedule.assignments)
      options.nominal_makespan = std::max(options.nominal_makespan, as.end);
  } else {
    auto nominal = schedule::plan(cell, {}, plan_options);
    if (!nominal) return report_error(ref.label, nominal.error(), a.json);
    state = schedule::state_at(nominal->schedule, a.at);
    options.nominal_makespan = nominal->schedule.makespan;
  }

  auto entries = io::read_contingencies(a.contingency, cell);
  if (!entries) return report_error(a.contingency, entries.error(), a.json);
  auto procedures = procedure::read_procedures(a.procedure, {.from = a.from});
  if (!procedures) return report_error(a.procedure, procedures.error(), a.json);
  auto handlings = pair_up(*entries, *procedures, a.procedure);
  if (!handlings) return report_error(a.procedure, handlings.error(), a.json);

  auto r = contingency::recover(cell, state, *handlings, options);
  if (!r) return report_error(a.procedure, r.error(), a.json);
  const auto& sched = r->plan.schedule;
  const model::Diagnostics problems = check::check_schedule(r->cell, r->state, sched);

  if (!a.gantt.empty()) {
    const std::string title = cell.name + " after " + handlings->front().contingency.name;
    if (auto w = write_file(a.gantt, viz::gantt_html(r->cell, sched, {.title = title, .state = &r->state})); !w)
      return report_error(a.gantt, w.error(), a.json);
  }
  if (!a.out.empty())
    if (auto w = write_file(a.out, io::write_native(r->cell, io::NativeSyntax::yaml)); !w)
      return report_error(a.out, w.error(), a.json);
  if (!a.state_out.empty())
    if (auto w = write_file(a.state_out, io::write_state(r->cell, r->state, io::Syntax::yaml)); !w)
      return report_error(a.state_out, w.error(), a.json);
  if (!a.schedule_out.empty()) {
    const std::string text = a.schedule_out.ends_with(".csv") ? io::write_schedule_csv(r->cell, sched)
                                                              : io::write_schedule_json(r->cell, sched);
    if (auto w = write_file(a.schedule_out, text); !w) return report_error(a.schedule_out, w.error(), a.json);
  }

  std::vector<std::string> blocked;
  for (const auto& b : sched.blocked) blocked.push_back(r->cell.path(b.task) + ": " + b.reason);
  const double pct = r->nominal_makespan > 0 ? 100.0 * r->delta() / r->nominal_makespan : 0.0;
  if (a.json) {
    nlohmann::json j{{"ok", !problems.has_errors()},
                     {"now", r->state.now},
                     {"nominal_makespan", r->nominal_makespan},
                     {"makespan", sched.makespan},
                     {"delta", r->delta()},
                     {"delta_percent", pct},
                     {"lower_bound", sched.lower_bound},
                     {"status", std::string(schedule::to_string(sched.status))},
                     {"derived_work", r->derived_work_s},
                     {"separate_derived_work", r->separate_derived_work_s},
                     {"added", {{"parents", strings(r->parents)},
                                {"undo", strings(r->undo)},
                                {"redo", strings(r->redo)},
                                {"recovery", strings(r->recovery)}}},
                     {"undone_originals", strings(r->undone_originals)},
                     {"redone_originals", strings(r->redone_originals)},
                     {"blocked", strings(blocked)},
                     {"notes", strings(r->notes)},
                     {"warnings", to_json(r->warnings)},
                     {"check", to_json(problems)}};
    std::cout << dump(j) << "\n";
  } else {
    std::cout << "recovery from " << handlings->size() << " contingenc" << (handlings->size() == 1 ? "y" : "ies")
              << " detected at now = " << model::format_number(r->state.now) << " s\n";
    std::cout << "  nominal makespan " << model::format_number(r->nominal_makespan) << " s -> new makespan "
              << model::format_number(sched.makespan) << " s (delta " << (r->delta() >= 0 ? "+" : "")
              << model::format_number(r->delta()) << " s, " << (pct >= 0 ? "+" : "")
              << model::format_number(pct, 1) << " %), lower bound "
              << model::format_number(sched.lower_bound) << " s, " << schedule::to_string(sched.status) << "\n";
    std::cout << "  added nodes: " << r->parents.size() << " parents, " << r->undo.size() << " undo, "
              << r->redo.size() << " redo, " << r->recovery.size() << " recovery; derived undo+redo work "
              << model::format_number(r->derived_work_s) << " s";
    if (handlings->size() > 1)
      std::cout << " combined vs " << model::format_number(r->separate_derived_work_s)
                << " s when each contingency is handled on its own";
    std::cout << "\n";
    print_list("parents", r->parents);
    print_list("undo", r->undo);
    print_list("redo", r->redo);
    print_list("recovery", r->recovery);
    print_list("undone originals", r->undone_originals);
    print_list("blocked tasks", blocked);
    for (const auto& n : r->notes) std::cout << "  note: " << n << "\n";
    print_diagnostics(std::cout, r->warnings);
    std::cout << "  independent check: " << (problems.has_errors() ? "FAILED" : "ok") << " ("
              << problems.error_count() << " errors)\n";
    print_diagnostics(std::cout, problems);
  }
  return problems.has_errors() ? Exit::problems : Exit::ok;
}

const Registration registration{Command{
    "recover",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Handle contingencies: split, derived disassembly and redo, procedures, re-plan from now");
      app.footer(
          "The procedure file may hold several procedures (code, tree or ops syntax); each contingency takes the one\n"
          "its `procedure:` key names, or the one at its position. Prints the new makespan, the delta against the\n"
          "nominal plan, the added nodes by role and the blocked tasks; every schedule is checked independently.\n"
          "Exit codes: 0 ok, 1 a procedure was rejected or the check failed, 2 unreadable input or bad usage.");
      auto a = std::make_shared<RecoverArgs>();
      add_cell_options(app, a->source, CellArity::one);
      app.add_option("--state", a->state, "Execution state at detection (docs/state-format.md)");
      app.add_option("--at", a->at, "Instead of --state: the detection time; the state is read off the nominal plan")
          ->check(seconds_option(0));
      app.add_option("--nominal", a->nominal,
                     "With --at: the nominal schedule (mend JSON, CSV or the authors' allocation YAML) to read "
                     "the state off; default: mend plans the cell");
      app.add_option("--contingency", a->contingency, "Contingency file (docs/contingency.md)")->required();
      app.add_option("--procedure", a->procedure, "Procedure file ('-' = standard input)")->required();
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
      app.add_option("--out", a->out, "Write the new cell (native YAML)");
      app.add_option("--state-out", a->state_out, "Write the new execution state (YAML)");
      app.add_option("--schedule-out", a->schedule_out,
                     "Write the new schedule: mend JSON, or CSV when the name ends in .csv (with --out and "
                     "--state-out it can be checked again: mend check NEW_CELL SCHEDULE --state NEW_STATE)");
      app.add_flag("--json", a->json, "Print the result as one JSON object");
      return [a, &global] { return run(*a, global); };
    },
    60}};

}  // namespace
}  // namespace mend::cli
