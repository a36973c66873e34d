// mend review list|show|approve|reject|edit: the review step, so that nothing reaches a cell unapproved
// (docs/review.md).
#include "cell_arguments.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"

#include <mend/contingency/plausibility.hpp>
#include <mend/procedure/source.hpp>
#include <mend/procedure/validate.hpp>
#include <mend/report/repository.hpp>
#include <mend/usecase/review.hpp>

#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

using repository::Repository;

struct ReviewArgs {
  std::string repo;
  std::string status = "proposed";
  std::string cell_name;
  long long id = 0;
  usecase::CellInput cell;  // approve, edit: the entry's cell
  std::string reviewer;
  std::string reason;
  std::string file;  // edit: the changed procedure
  std::string name;  // edit: which procedure of the file
  bool accept_implausible = false;  // approve: the reviewer read the plausibility warnings and approves anyway
  bool texts = false;
  bool json = false;
};

int run_list(const ReviewArgs& a) {
  auto repo = open_repository(a.repo, Repository::Open::read);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  repository::Filter filter{.cell = a.cell_name};
  if (a.status != "all") filter.status = repository::parse_status(a.status);
  auto entries = repo->list(filter);
  if (!entries) return report_error(repository_file(a.repo), entries.error(), a.json);
  if (a.json) {
    report::Json list = report::Json::array();
    for (const auto& e : *entries) list.push_back(report::entry(e));
    return print_json({{"repository", repository_file(a.repo)}, {"ok", true}, {"status", a.status},
                       {"entries", list}, {"diagnostics", report::Json::array()}},
                      Exit::ok);
  }
  for (const auto& e : *entries) print_entry_line(std::cout, e);
  std::cout << entries->size() << " " << (a.status == "all" ? std::string("") : a.status + " ") << "entr"
            << (entries->size() == 1 ? "y" : "ies") << " in " << repository_file(a.repo) << "\n";
  return Exit::ok;
}

// The one cell of approve and edit, loaded; the error as the command reports it.
std::expected<CheckedCell, int> one_cell(const ReviewArgs& a, const GlobalOptions& global, const char* command) {
  auto cells = load_cells(a.cell, usecase::CellCount::one, global.compat);
  if (!cells) return std::unexpected(report_failure(cells.error(), command, a.repo, a.json));
  if (cells->empty())
    return std::unexpected(report_usage(
        command, "give the entry's cell with --cell FILE or --htn/--task-model/--problem (it is checked against it)",
        a.json));
  return std::move(cells->front());
}

int run_approve(const ReviewArgs& a, const GlobalOptions& global) {
  const std::string reviewer = reviewer_name(a.reviewer);
  if (reviewer.empty())
    return report_usage("review approve", "an approval names its reviewer: give --reviewer NAME ($USER is not set)", a.json);
  if (auto refused = reviewer_problem(a.reviewer)) return report_usage("review approve", *refused, a.json);
  if (auto refused = text_option_problem("--reason", a.reason, repository::FreeText::reason))
    return report_usage("review approve", *refused, a.json);
  auto cell = one_cell(a, global, "review approve");
  if (!cell) return cell.error();
  auto repo = open_repository(a.repo, Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  // The plausibility findings a reviewer must have read: an implausible entry is approved only on purpose,
  // and the reason then says what was accepted.
  std::string reason = a.reason;
  if (auto entry = repo->get(a.id); entry && entry->status == repository::Status::proposed) {
    const model::Cell& c = cell->loaded.cell;
    auto nominal = contingency::plan_nominal(c, {});
    const auto findings = contingency::implausibilities(
        entry->procedure, c, contingency::cell_ranges(c, nominal ? nominal->schedule.makespan : 0), {}, {});
    std::string joined;
    for (const auto& f : findings) joined += (joined.empty() ? "" : "; ") + f;
    if (!findings.empty() && !a.accept_implausible) {
      model::Error e{"entry " + std::to_string(a.id) + " is implausible for cell '" + c.name + "': " + joined +
                         ". Nothing was approved: reject it, correct it in an edit (mend review edit " +
                         std::to_string(a.id) + " FILE), or approve it knowingly with --accept-implausible",
                     {}, model::ErrorKind::invalid};
      return report_error(repository_file(a.repo), e, a.json);
    }
    if (!findings.empty()) reason += (reason.empty() ? "" : "; ") + std::string("accepted as plausible despite: ") + joined;
  }
  auto warnings = repo->approve(
      a.id, {{reviewer, reason, {}}, &cell->loaded.cell, usecase::validate_options(global.compat)});
  if (!warnings) return report_error(repository_file(a.repo), warnings.error(), a.json);
  auto e = repo->get(a.id);
  if (!e) return report_error(repository_file(a.repo), e.error(), a.json);
  if (a.json)
    return print_json({{"repository", repository_file(a.repo)}, {"ok", true}, {"entry", report::entry(*e)},
                       {"diagnostics", report::diagnostics(*warnings)}},
                      Exit::ok);
  print_diagnostics(std::cout, *warnings);
  std::cout << "entry " << a.id << " (" << e->procedure.name << ") approved by " << reviewer << " at "
            << e->review->time << (e->edits ? "; it supersedes entry " + std::to_string(*e->edits) : std::string())
            << "\n";
  return Exit::ok;
}

int run_reject(const ReviewArgs& a) {
  const std::string reviewer = reviewer_name(a.reviewer);
  if (reviewer.empty())
    return report_usage("review reject", "a rejection names its reviewer: give --reviewer NAME ($USER is not set)", a.json);
  if (auto refused = reviewer_problem(a.reviewer)) return report_usage("review reject", *refused, a.json);
  if (auto refused = text_option_problem("--reason", a.reason, repository::FreeText::reason))
    return report_usage("review reject", *refused, a.json);
  auto repo = open_repository(a.repo, Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  if (auto rejected = repo->reject(a.id, {reviewer, a.reason, {}}); !rejected)
    return report_error(repository_file(a.repo), rejected.error(), a.json);
  auto e = repo->get(a.id);
  if (!e) return report_error(repository_file(a.repo), e.error(), a.json);
  if (a.json)
    return print_json({{"repository", repository_file(a.repo)}, {"ok", true}, {"entry", report::entry(*e)},
                       {"diagnostics", report::Json::array()}},
                      Exit::ok);
  std::cout << "entry " << a.id << " (" << e->procedure.name << ") rejected by " << reviewer << " at "
            << e->review->time << ": " << a.reason << "\n";
  return Exit::ok;
}

int run_edit(const ReviewArgs& a, const GlobalOptions& global) {
  auto procedures = procedure::read_procedures(a.file, {"auto", a.name});
  if (!procedures) return report_error(a.file, procedures.error(), a.json);
  if (procedures->size() != 1)
    return report_usage("review edit",
                        a.file + " holds " + std::to_string(procedures->size()) + " procedures; choose one with --name NAME",
                        a.json);
  auto repo = open_repository(a.repo, Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  auto edited = repo->get(a.id);
  if (!edited) return report_error(repository_file(a.repo), edited.error(), a.json);
  std::optional<CheckedCell> cell;
  if (!a.cell.paths.empty() || a.cell.three_files()) {
    auto given = one_cell(a, global, "review edit");
    if (!given) return given.error();
    if (given->loaded.cell.name != edited->cell)
      return report_usage("review edit",
                          "entry " + std::to_string(a.id) + " is for cell '" + edited->cell + "', not '" +
                              given->loaded.cell.name + "'",
                          a.json);
    cell = std::move(*given);
  }
  // The console's rules: an entry keeps no state at detection, so the edit is checked against the cell.
  auto checked = usecase::check_edit(std::move(*procedures), a.file, edited->procedure.contingency,
                                     {.cell = cell ? &cell->loaded.cell : nullptr},
                                     {.validate = usecase::validate_options(global.compat)});
  if (!checked)
    return report_error(a.file, {checked.error().message + "; nothing was stored", checked.error().details,
                                 model::ErrorKind::invalid},
                        a.json);
  repository::Proposal proposal{std::move(checked->procedure), edited->cell, repository::Source::human,
                                edited->signals, a.id};
  if (cell) proposal.signals = repository::signals(proposal.procedure.contingency, cell->loaded.cell);
  const model::Diagnostics warnings = std::move(checked->warnings);
  auto id = repo->propose(proposal);
  if (!id) return report_error(repository_file(a.repo), id.error(), a.json);
  auto e = repo->get(*id);
  if (!e) return report_error(repository_file(a.repo), e.error(), a.json);
  if (a.json)
    return print_json({{"repository", repository_file(a.repo)}, {"ok", true}, {"entry", report::entry(*e)},
                       {"diagnostics", report::diagnostics(warnings)}},
                      Exit::ok);
  print_diagnostics(std::cout, warnings);
  std::cout << "entry " << *id << " (" << e->procedure.name << ") proposed as an edit of entry " << a.id
            << "; approving it supersedes entry " << a.id << ": mend review approve " << *id << " --cell CELL\n";
  return Exit::ok;
}

const Registration registration{Command{
    "review",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Review proposed procedures: list, show, approve, reject, edit");
      app.footer("Only approved procedures are retrieved and applied. An approval checks the procedure against its "
                 "cell;\nan approved procedure is never changed: an edit is a new proposal, and approving it "
                 "supersedes the old one\n(docs/review.md).");
      app.require_subcommand(1);
      auto a = std::make_shared<ReviewArgs>();
      const auto statuses = CLI::IsMember({"proposed", "approved", "rejected", "superseded", "all"});

      auto* list = app.add_subcommand("list", "Entries waiting for review (or in another status)");
      list->add_option("--status", a->status, "Entries in this status, or all")->check(statuses)->capture_default_str();
      add_cell_name_option(*list, a->cell_name, "Only entries for the cell of this name");
      add_json_flag(*list, a->json);

      auto* show = app.add_subcommand("show", "One entry: its contingency, review, attempts and code");
      show->add_option("ID", a->id, "The entry's id")->required();
      show->add_flag("--texts", a->texts, "Also print each attempt's prompt and raw answer");
      add_json_flag(*show, a->json);

      auto* approve = app.add_subcommand("approve", "Approve a proposed entry after checking it against its cell");
      approve->add_option("ID", a->id, "The entry's id")->required();
      add_cell_arguments(*approve, a->cell, usecase::CellCount::one, CellArgument::option);
      add_reviewer_option(*approve, a->reviewer);
      approve->add_option("--reason", a->reason, "Why it is approved (recorded)");
      approve->add_flag("--accept-implausible", a->accept_implausible,
                        "Approve although the plausibility checks warn (an added task far longer than its agent's "
                        "tasks in the cell, a wait longer than the cell's nominal plan); the warnings join the "
                        "reason");
      add_json_flag(*approve, a->json);

      auto* reject = app.add_subcommand("reject", "Reject a proposed entry, saying why");
      reject->add_option("ID", a->id, "The entry's id")->required();
      add_reviewer_option(*reject, a->reviewer);
      reject->add_option("--reason", a->reason, "Why it is rejected (recorded)")->required();
      add_json_flag(*reject, a->json);

      auto* edit = app.add_subcommand("edit", "Propose a changed version of an entry (from a procedure file)");
      edit->add_option("ID", a->id, "The entry's id")->required();
      edit->add_option("FILE", a->file, "The changed procedure (any syntax; `mend repo export --id ID` gives the "
                                        "current one to start from)")
          ->required();
      edit->add_option("--name", a->name, "The procedure of FILE, when it holds several");
      add_cell_arguments(*edit, a->cell, usecase::CellCount::one, CellArgument::option);
      add_json_flag(*edit, a->json);

      for (auto* sub : {list, show, approve, reject, edit}) add_repository_option(*sub, a->repo);
      return [a, &global, list, show, approve, reject, edit]() -> int {
        if (list->parsed()) return run_list(*a);
        if (show->parsed()) return show_entry(a->repo, a->id, a->texts, a->json);
        if (approve->parsed()) return run_approve(*a, global);
        if (reject->parsed()) return run_reject(*a);
        if (edit->parsed()) return run_edit(*a, global);
        return Exit::bad_input;
      };
    },
    71}};

}  // namespace
}  // namespace mend::cli
