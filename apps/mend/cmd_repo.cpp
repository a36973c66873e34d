// mend repo import|export|search|show: the procedure repository (docs/repository.md).
#include "cell_arguments.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"

#include <mend/io/contingency_io.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/procedure/validate.hpp>
#include <mend/report/repository.hpp>
#include <mend/repository/files.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace mend::cli {
namespace {

using repository::Entry;
using repository::Repository;

struct RepoArgs {
  std::string repo;
  std::vector<std::string> inputs;  // import: files and folders
  usecase::CellInput cells;  // import: the cells the procedures are for; search: the contingency's
  bool approve = false;
  std::string reviewer;
  std::string reason;
  std::string source;  // import: for procedures whose file does not say
  std::string out;     // export: a folder
  std::string status = "approved";
  std::vector<long long> ids;
  std::string cell_name;  // export: only this cell's entries
  std::vector<std::string> words;
  std::string contingency;
  std::string category;
  std::size_t k = 3;
  long long id = 0;
  bool texts = false;
  bool simulation = false;  // search: as a simulation does, approvals of simulated reviewers included
  bool json = false;
};

model::Error located(const std::string& file, int line, std::string message, std::string hint) {
  model::Error e{file + ":" + std::to_string(line) + ": " + message, {}, model::ErrorKind::unreadable};
  e.details.error("repository-import", std::move(message), {file, line, 0}, {}, std::move(hint));
  return e;
}

// The procedure files named: files as given, folders by their .py, .json, .yaml and .yml files (sorted).
std::expected<std::vector<std::string>, model::Error> procedure_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const auto& input : inputs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(input, ec)) {
      out.push_back(input);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::directory_iterator(input, ec)) {
      const auto ext = e.path().extension();
      if (e.is_regular_file() && (ext == ".py" || ext == ".json" || ext == ".yaml" || ext == ".yml"))
        found.push_back(e.path().string());
    }
    if (ec) return std::unexpected(model::Error{input + ": cannot list the folder: " + ec.message(), {}, model::ErrorKind::unreadable});
    if (found.empty())
      return std::unexpected(model::Error{input + ": the folder holds no procedure files (.py, .json, .yaml, .yml)", {},
                                          model::ErrorKind::unreadable});
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

struct Import {
  std::string file;
  repository::Proposal proposal;
  const CheckedCell* cell = nullptr;
  std::optional<repository::EntryId> entry;
  std::optional<repository::Status> already;  // stored before, with this status
};

// What the options of an import would have refused (the source, the reviewer, the reason), as a message.
std::optional<std::string> import_usage_problem(const RepoArgs& a) {
  if (!a.source.empty() && !repository::parse_source(a.source))
    return "unknown source '" + a.source + "': use one of " + repository::source_names();
  if (a.approve && reviewer_name(a.reviewer).empty())
    return "an approval names its reviewer: give --reviewer NAME ($USER is not set)";
  if (a.approve)
    if (auto refused = reviewer_problem(a.reviewer)) return refused;
  return text_option_problem("--reason", a.reason, repository::FreeText::reason);
}

// The procedures to import, each validated against its cell when that is given; the errors and warnings of
// the validation go to `problems` and `warnings`. A file that cannot be used is a failure (naming it).
std::expected<std::vector<Import>, std::pair<std::string, model::Error>> read_imports(
    const RepoArgs& a, const std::vector<std::string>& files, const std::vector<CheckedCell>& cells,
    const procedure::ValidateOptions& options, model::Diagnostics& problems, model::Diagnostics& warnings) {
  const repository::Source default_source = a.source.empty() ? repository::Source::human : *repository::parse_source(a.source);
  std::vector<Import> imports;
  for (const auto& file : files) {
    auto read = repository::read_procedure_file(file);
    if (!read) return std::unexpected(std::pair{file, read.error()});
    for (auto& fp : *read) {
      const int line = fp.procedure.mark.line;
      std::string cell = fp.cell;
      if (cell.empty() && cells.size() == 1) cell = cells.front().loaded.cell.name;
      if (cell.empty())
        return std::unexpected(std::pair{file, located(file, line, "procedure '" + fp.procedure.name + "' names no cell",
                                                       "write `# repository.cell: NAME` before its def, or give its "
                                                       "cell with --cell FILE")});
      const CheckedCell* checked = cell_named(cells, cell);
      if (a.approve && !checked)
        return std::unexpected(std::pair{file, located(file, line, "procedure '" + fp.procedure.name + "' is for cell '" +
                                                                       cell + "', which no --cell names",
                                                       "approval checks it against its cell: add --cell with that "
                                                       "cell's file")});
      Import imp{file, {std::move(fp.procedure), cell, fp.source.value_or(default_source), {}, {}}, checked, {}, {}};
      if (checked) {
        const auto& c = checked->loaded.cell;
        imp.proposal.signals = repository::signals(imp.proposal.procedure.contingency, c);
        const auto found = procedure::validate(imp.proposal.procedure, c, nullptr, options);
        for (const auto& d : found.items) (d.severity == model::Severity::error ? problems : warnings).items.push_back(d);
      }
      imports.push_back(std::move(imp));
    }
  }
  return imports;
}

// Stores each procedure not stored before (as proposed, or approved), all in one transaction.
std::expected<void, model::Error> store_imports(Repository& repo, const RepoArgs& a, std::vector<Import>& imports,
                                                const procedure::ValidateOptions& options) {
  const std::string reviewer = reviewer_name(a.reviewer);
  return repo.transaction([&]() -> std::expected<void, model::Error> {
    for (auto& imp : imports) {
      auto existing = repo.find(imp.proposal.cell, procedure::print_code({imp.proposal.procedure}));
      if (!existing) return std::unexpected(existing.error());
      if (*existing) {
        auto e = repo.get(**existing);
        if (!e) return std::unexpected(e.error());
        imp.entry = e->id;
        imp.already = e->status;
        continue;
      }
      auto id = repo.propose(imp.proposal);
      if (!id) return std::unexpected(id.error());
      imp.entry = *id;
      if (!a.approve) continue;
      const std::string reason = a.reason.empty() ? "imported from " + imp.file : a.reason;
      auto approved = repo.approve(*id, {{reviewer, reason, {}}, &imp.cell->loaded.cell, options});
      if (!approved) return std::unexpected(approved.error());
    }
    return {};
  });
}

int print_imports(const RepoArgs& a, const std::vector<Import>& imports, std::size_t files,
                  const model::Diagnostics& warnings) {
  std::size_t added = 0;
  for (const auto& imp : imports) added += !imp.already;
  const std::string status = a.approve ? "approved" : "proposed";
  if (a.json) {
    report::Json list = report::Json::array();
    for (const auto& imp : imports) {
      report::Json item{{"file", imp.file}, {"name", imp.proposal.procedure.name}, {"cell", imp.proposal.cell},
                        {"source", std::string(repository::to_string(imp.proposal.source))}, {"entry", *imp.entry},
                        {"status", imp.already ? std::string(repository::to_string(*imp.already)) : status},
                        {"already_stored", imp.already.has_value()}};
      list.push_back(std::move(item));
    }
    report::Json out{{"repository", repository_file(a.repo)}, {"ok", true}, {"imported", added},
                     {"already_stored", imports.size() - added}, {"procedures", list},
                     {"diagnostics", report::diagnostics(warnings)}};
    return print_json(out, Exit::ok);
  }
  print_diagnostics(std::cout, warnings);
  for (const auto& imp : imports)
    std::cout << imp.file << ": " << imp.proposal.procedure.name << " -> entry " << *imp.entry << " ("
              << (imp.already ? "already stored, " + std::string(repository::to_string(*imp.already)) : status) << ")\n";
  std::cout << repository_file(a.repo) << ": " << added << " procedure(s) stored as " << status << ", "
            << imports.size() - added << " already stored, from " << files << " file(s)\n";
  return Exit::ok;
}

int run_import(const RepoArgs& a, const GlobalOptions& global) {
  if (auto refused = import_usage_problem(a)) return report_usage("repo import", *refused, a.json);
  auto files = procedure_files(a.inputs);
  if (!files) return report_error({}, files.error(), a.json);
  auto cells = load_cells(a.cells, usecase::CellCount::many, global.compat);
  if (!cells) return report_failure(cells.error(), "repo import", a.repo, a.json);
  const auto options = usecase::validate_options(global.compat);
  // Everything is read and checked before the repository is opened: bad input leaves it untouched.
  model::Diagnostics problems;
  model::Diagnostics warnings;
  auto imports = read_imports(a, *files, *cells, options, problems, warnings);
  if (!imports) return report_error(imports.error().first, imports.error().second, a.json);
  if (problems.has_errors()) {
    model::Error e{std::to_string(problems.error_count()) + " error(s) in the procedures; nothing was imported",
                   problems, model::ErrorKind::invalid};
    if (a.json) return report_error({}, e, true);
    print_diagnostics(std::cerr, problems);
    std::cerr << "mend repo import: " << e.message << " (exit " << Exit::problems << ")\n";
    return Exit::problems;
  }
  auto repo = open_repository(a.repo, Repository::Open::create);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  if (auto stored = store_imports(*repo, a, *imports, options); !stored)
    return report_error(repository_file(a.repo), stored.error(), a.json);
  return print_imports(a, *imports, files->size(), warnings);
}

// The entries a command names: by id, else by status (and cell).
std::expected<std::vector<Entry>, model::Error> chosen_entries(const Repository& repo, const RepoArgs& a) {
  if (!a.ids.empty()) {
    std::vector<Entry> out;
    for (auto id : a.ids) {
      auto e = repo.get(id);
      if (!e) return std::unexpected(e.error());
      out.push_back(std::move(*e));
    }
    return out;
  }
  repository::Filter filter{.cell = a.cell_name};
  if (a.status != "all") filter.status = repository::parse_status(a.status);
  return repo.list(filter);
}

int run_export(const RepoArgs& a) {
  auto repo = open_repository(a.repo, Repository::Open::read);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), false);
  auto entries = chosen_entries(*repo, a);
  if (!entries) return report_error(repository_file(a.repo), entries.error(), false);
  std::map<std::string, int> uses;
  for (const auto& e : *entries) ++uses[e.procedure.name];
  if (a.out.empty()) {
    for (const auto& [name, n] : uses)
      if (n > 1)
        return report_usage("repo export",
                            std::to_string(n) + " entries are named '" + name +
                                "' and one code file cannot hold them all: export to a folder with --out DIR",
                            false);
    std::cout << repository::write_procedure_file(*entries);
    return Exit::ok;
  }
  std::vector<io::OutputFile> files;
  for (const auto& e : *entries) {
    const std::string name = uses[e.procedure.name] > 1 ? e.procedure.name + "-" + std::to_string(e.id) : e.procedure.name;
    files.push_back({std::filesystem::path(a.out) / (name + ".py"), repository::write_procedure_file({e})});
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) return report_error(a.out, {a.out + ": cannot create the folder: " + ec.message(), {}, model::ErrorKind::unwritable}, false);
  if (auto written = write_files(files); !written)
    return report_error(a.out, written.error(), false);
  std::cout << a.out << ": " << files.size() << " procedure file(s) written\n";
  return Exit::ok;
}

void print_match(std::size_t rank, const repository::Match& m) {
  std::string why = "text " + model::format_number(m.text, 2);
  if (m.same_category) why += ", category";
  if (m.same_agent_kind) why += ", agent kind";
  if (m.same_station) why += ", station";
  if (m.same_cell) why += ", cell";
  std::cout << rank << ". entry " << m.entry.id << "  score " << model::format_number(m.score, 2) << " (" << why
            << ")  " << m.entry.procedure.name << "  (cell " << m.entry.cell << ")";
  if (!m.entry.procedure.contingency.name.empty()) std::cout << "  \"" << m.entry.procedure.contingency.name << "\"";
  if (m.entry.review && m.entry.review->simulated) std::cout << "  [simulated review: simulations only]";
  std::cout << "\n";
  if (!m.shared_words.empty()) {
    std::string shared;
    for (const auto& w : m.shared_words) shared += (shared.empty() ? "" : ", ") + w;
    std::cout << "   shared words: " << shared << "\n";
  }
}

int run_search(const RepoArgs& a, const GlobalOptions& global) {
  if (a.words.empty() == a.contingency.empty())
    return report_usage("repo search", "give either WORDS or --contingency FILE (with --cell)", a.json);
  std::optional<model::Category> category;
  if (!a.category.empty() && !(category = model::parse_category(a.category)))
    return report_usage("repo search", "unknown category '" + a.category + "': use agent, task, motion, part or misc", a.json);
  auto cells = load_cells(a.cells, usecase::CellCount::one, global.compat);
  if (!cells) return report_failure(cells.error(), "repo search", a.repo, a.json);
  if (!a.contingency.empty() && cells->empty())
    return report_usage("repo search", "--contingency needs the cell it happened in: give --cell FILE", a.json);
  std::vector<model::Contingency> queries;
  if (!a.contingency.empty()) {
    auto entries = io::read_contingencies(a.contingency, cells->front().loaded.cell);
    if (!entries) return report_error(a.contingency, entries.error(), a.json);
    for (const auto& e : *entries) queries.push_back(e.contingency);
  } else {
    model::Contingency c;
    for (const auto& w : a.words) c.name += (c.name.empty() ? "" : " ") + w;
    queries.push_back(std::move(c));
  }
  auto repo = open_repository(a.repo, Repository::Open::read);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  report::Json results = report::Json::array();
  for (auto& c : queries) {
    if (category) c.category = category;
    repository::Query q{c, {}, {}, a.k, a.simulation ? repository::Use::simulation : repository::Use::real};
    if (!cells->empty()) {
      q.cell = cells->front().loaded.cell.name;
      q.signals = repository::signals(c, cells->front().loaded.cell);
    }
    auto found = repo->search(q);
    if (!found) return report_error(repository_file(a.repo), found.error(), a.json);
    if (a.json) {
      report::Json matches = report::Json::array();
      for (std::size_t i = 0; i < found->size(); ++i) matches.push_back(report::match(i + 1, (*found)[i]));
      results.push_back({{"contingency", report::contingency(c)}, {"cell", q.cell}, {"matches", matches}});
      continue;
    }
    std::cout << "search for \"" << (c.name.empty() ? c.failed : c.name) << "\""
              << (c.category ? " (" + std::string(model::to_string(*c.category)) + ")" : std::string())
              << (q.cell.empty() ? std::string() : " in cell " + q.cell) << ": " << found->size()
              << " approved procedure(s)\n";
    for (std::size_t i = 0; i < found->size(); ++i) print_match(i + 1, (*found)[i]);
  }
  if (a.json)
    return print_json({{"repository", repository_file(a.repo)}, {"ok", true}, {"searches", results},
                       {"diagnostics", report::Json::array()}},
                      Exit::ok);
  return Exit::ok;
}

const Registration registration{Command{
    "repo",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("The procedure repository: import and export procedure files, search, show an entry");
      app.footer(std::string("The repository is one SQLite file: --repo FILE, else $MEND_REPO, else ./") +
                 default_repository + " (docs/repository.md).");
      app.require_subcommand(1);
      auto a = std::make_shared<RepoArgs>();
      const auto statuses = CLI::IsMember({"proposed", "approved", "rejected", "superseded", "all"});

      auto* import = app.add_subcommand("import", "Store procedure files (proposed, or approved with --approve)");
      import->add_option("FILE", a->inputs, "Procedure files, or folders of them (.py, .json, .yaml, .yml)")->required();
      add_cell_arguments(*import, a->cells, usecase::CellCount::many, CellArgument::option);
      import->footer("The procedures are validated against their cell: the one `# repository.cell: NAME` in the file "
                     "names, or the only cell given.");
      import->add_flag("--approve", a->approve,
                       "Approve each procedure as it is stored (each is validated against its --cell first)");
      add_reviewer_option(*import, a->reviewer);
      import->add_option("--reason", a->reason, "The approval's reason (default: imported from FILE)");
      import->add_option("--source", a->source,
                         "Source of procedures whose file does not say (" + repository::source_names() +
                             "; default human)");
      add_json_flag(*import, a->json);

      auto* exp = app.add_subcommand("export", "Write entries as procedure files (`mend procedure` reads them)");
      exp->add_option("--out", a->out, "A folder: one file per entry (default: all to standard output)");
      exp->add_option("--status", a->status, "Only entries in this status, or all")->check(statuses)->capture_default_str();
      exp->add_option("--id", a->ids, "Only these entries (repeatable)");
      add_cell_name_option(*exp, a->cell_name, "Only entries for the cell of this name");

      auto* search = app.add_subcommand("search", "The approved procedures most like a contingency");
      search->add_option("WORDS", a->words, "Words describing the contingency (instead of --contingency)");
      search->add_option("--contingency", a->contingency, "A contingency file (docs/contingency.md); needs --cell");
      add_cell_arguments(*search, a->cells, usecase::CellCount::one, CellArgument::option);
      search->add_option("--category", a->category, "The contingency's category: agent, task, motion, part or misc");
      search->add_option("-k", a->k, "How many to list")->check(CLI::Range(1, 1000))->capture_default_str();
      search->add_flag("--simulation", a->simulation,
                       "Search as a simulation does: also the approvals of simulated reviewers, which real use "
                       "never retrieves");
      add_json_flag(*search, a->json);

      auto* show = app.add_subcommand("show", "One entry: its contingency, review, attempts and code");
      show->add_option("ID", a->id, "The entry's id")->required();
      show->add_flag("--texts", a->texts, "Also print each attempt's prompt and raw answer");
      add_json_flag(*show, a->json);

      for (auto* sub : {import, exp, search, show}) add_repository_option(*sub, a->repo);
      return [a, &global, import, exp, search, show]() -> int {
        if (import->parsed()) return run_import(*a, global);
        if (exp->parsed()) return run_export(*a);
        if (search->parsed()) return run_search(*a, global);
        if (show->parsed()) return show_entry(a->repo, a->id, a->texts, a->json);
        return Exit::bad_input;
      };
    },
    70}};

}  // namespace
}  // namespace mend::cli
