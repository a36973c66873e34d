#include "repository_arguments.hpp"

#include "output.hpp"

#include <mend/report/repository.hpp>

#include <mend/model/number.hpp>

#include <cstdlib>
#include <iostream>

namespace mend::cli {
namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

void add_repository_option(CLI::App& app, std::string& file) {
  app.add_option("--repo", file,
                 std::string("The repository file (SQLite); default: $MEND_REPO, else ./") + default_repository);
}

void add_retrieval_options(CLI::App& app, std::size_t& k, std::size_t& candidates) {
  app.add_option("-k", k, "How many approved procedures to retrieve as examples")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--candidates", candidates, "How many candidates to offer at most")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
}

std::string repository_file(const std::string& option) {
  if (!option.empty()) return option;
  if (auto env = environment("MEND_REPO"); !env.empty()) return env;
  return default_repository;
}

std::expected<repository::Repository, model::Error> open_repository(const std::string& option,
                                                                  repository::Repository::Open mode) {
  return repository::Repository::open(repository_file(option), mode);
}

void add_reviewer_option(CLI::App& app, std::string& reviewer) {
  app.add_option("--reviewer", reviewer, "Who reviews (recorded with the decision); default: $USER");
}

std::string reviewer_name(const std::string& option) { return option.empty() ? environment("USER") : option; }

std::optional<std::string> text_option_problem(const std::string& option, std::string_view value,
                                               repository::FreeText kind) {
  auto problem = repository::stored_text_problem(value, kind);
  if (!problem) return std::nullopt;
  const bool name = kind == repository::FreeText::name;
  return option + " " + *problem + ": give it as UTF-8 text" + (name ? " on one line" : "") +
         " without control characters, of at most " +
         std::to_string(name ? repository::max_name_bytes : repository::max_reason_bytes) + " bytes";
}

std::optional<std::string> reviewer_problem(const std::string& option) {
  return text_option_problem(option.empty() ? "$USER" : "--reviewer", reviewer_name(option), repository::FreeText::name);
}

std::expected<std::vector<CheckedCell>, usecase::Failure> load_cells(const usecase::CellInput& input,
                                                                     usecase::CellCount count, io::Compat compat) {
  if (input.paths.empty() && !input.three_files()) return std::vector<CheckedCell>{};
  auto cells = usecase::cells(input, count);
  if (!cells) return std::unexpected(usecase::Failure{usecase::Failure::Kind::usage, {}, cells.error()});
  std::vector<CheckedCell> out;
  for (const auto& files : *cells) {
    auto loaded = usecase::load(files, compat);
    if (!loaded) return std::unexpected(usecase::Failure{usecase::Failure::Kind::input, files.label(), loaded.error()});
    out.push_back({files.label(), std::move(*loaded)});
  }
  return out;
}

int report_failure(const usecase::Failure& f, const std::string& command, const std::string& repo, bool json) {
  switch (f.kind) {
    case usecase::Failure::Kind::usage: return report_usage(command, f.error.message, json);
    case usecase::Failure::Kind::repository: return report_error(repository_file(repo), f.error, json);
    case usecase::Failure::Kind::input: break;
  }
  return report_error(f.input, f.error, json);
}

const CheckedCell* cell_named(const std::vector<CheckedCell>& cells, const std::string& name) {
  for (const auto& c : cells)
    if (c.loaded.cell.name == name) return &c;
  return nullptr;
}

void print_entry_line(std::ostream& out, const repository::Entry& e) {
  out << "entry " << e.id << "  " << repository::to_string(e.status) << "  " << e.procedure.name << "  (cell "
      << e.cell << ", " << repository::to_string(e.source);
  if (e.procedure.contingency.category) out << ", " << model::to_string(*e.procedure.contingency.category);
  if (e.review && e.review->simulated) out << ", simulated review: simulations only";
  out << ")";
  if (!e.procedure.contingency.name.empty()) out << "  " << e.procedure.contingency.name;
  out << "\n";
}

void print_entry(std::ostream& out, const repository::Entry& e, const std::vector<repository::StoredAttempt>& attempts,
                 bool texts) {
  print_entry_line(out, e);
  out << "  created " << e.created << "\n";
  if (e.review)
    out << "  " << (e.status == repository::Status::rejected ? "rejected" : "approved") << " by "
        << (e.review->simulated ? "a simulated reviewer, " : "") << e.review->reviewer << " at " << e.review->time
        << (e.review->reason.empty() ? std::string() : ": " + e.review->reason) << "\n";
  if (e.review && e.review->simulated && e.status == repository::Status::approved)
    out << "  served to simulations only: a run reviewed by a person and mend recover --from-repo never apply it\n";
  if (e.edits) out << "  an edit of entry " << *e.edits << "\n";
  if (e.superseded_by) out << "  superseded by entry " << *e.superseded_by << "\n";
  if (!e.signals.agent_kind.empty() || !e.signals.station.empty())
    out << "  signals: agent kind " << (e.signals.agent_kind.empty() ? "-" : e.signals.agent_kind) << ", station "
        << (e.signals.station.empty() ? "-" : e.signals.station) << "\n";
  out << "  attempts (" << attempts.size() << ")" << (attempts.empty() ? "" : ":") << "\n";
  auto count = [](const std::optional<long long>& n) { return n ? std::to_string(*n) : std::string("?"); };
  for (const auto& a : attempts) {
    const auto& t = a.attempt;
    out << "    #" << a.id << " " << t.generator << (t.model.empty() ? "" : " (" + t.model + ")") << " round "
        << t.repair_round << ": " << model::to_string(t.outcome)
        << (t.detail.empty() ? std::string() : " (" + t.detail + ")") << ", tokens " << count(t.tokens.prompt) << "+"
        << count(t.tokens.completion) << ", "
        << (t.latency_s ? model::format_number(*t.latency_s, 2) + " s" : std::string("latency unknown")) << ", prompt "
        << t.prompt.size() << " characters\n";
    if (!t.validation.empty()) out << "      validation: " << t.validation << "\n";
    if (texts) out << "      prompt:\n" << t.prompt << "\n      answer:\n" << t.raw_answer << "\n";
  }
  out << "\n" << e.code;
}

int show_entry(const std::string& repo, repository::EntryId id, bool texts, bool json) {
  auto r = open_repository(repo, repository::Repository::Open::read);
  if (!r) return report_error(repository_file(repo), r.error(), json);
  auto e = r->get(id);
  if (!e) return report_error(repository_file(repo), e.error(), json);
  auto attempts = r->attempts(id);
  if (!attempts) return report_error(repository_file(repo), attempts.error(), json);
  if (json) {
    report::Json list = report::Json::array();
    for (const auto& t : *attempts) list.push_back(report::attempt(t, texts));
    return print_json({{"repository", repository_file(repo)}, {"ok", true}, {"entry", report::entry(*e)},
                       {"attempts", list}, {"diagnostics", report::Json::array()}},
                      Exit::ok);
  }
  print_entry(std::cout, *e, *attempts, texts);
  return Exit::ok;
}

}  // namespace mend::cli
