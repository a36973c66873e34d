#pragma once
// What the repository commands (repo, review, and those that store proposals) share: which file is the
// repository (--repo FILE, else $MEND_REPO, else ./mend.db), who reviews (--reviewer, else $USER), the cells
// procedures are checked against, and how an entry is shown.
#include "command.hpp"

#include <mend/usecase/cell_input.hpp>
#include <mend/usecase/failure.hpp>
#include <mend/repository/repository.hpp>

#include <CLI/CLI.hpp>

#include <expected>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::cli {

inline constexpr const char* default_repository = "mend.db";

// Adds --repo FILE to a command.
void add_repository_option(CLI::App& app, std::string& file);
// The repository file: the option, else $MEND_REPO, else ./mend.db.
[[nodiscard]] std::string repository_file(const std::string& option);
[[nodiscard]] std::expected<repository::Repository, model::Error> open_repository(const std::string& option,
                                                                                repository::Repository::Open mode);

// Adds -k N (approved procedures retrieved as a generator's examples) and --candidates N (offered at most).
void add_retrieval_options(CLI::App& app, std::size_t& k, std::size_t& candidates);

// Adds --reviewer NAME to a command.
void add_reviewer_option(CLI::App& app, std::string& reviewer);
// The reviewer: the option, else $USER; empty when neither says.
[[nodiscard]] std::string reviewer_name(const std::string& option);

// What the repository would refuse in a free text given with `option` (--reason, --reviewer): "--reason holds
// the control character U+001B at byte offset 4: give it as UTF-8 text without control characters"; nullopt
// when it is fine. Checked before anything is opened, so nothing is stored.
[[nodiscard]] std::optional<std::string> text_option_problem(const std::string& option, std::string_view value,
                                                             repository::FreeText kind);
// The same for the reviewer's name: the option (named --reviewer), else $USER (named so).
[[nodiscard]] std::optional<std::string> reviewer_problem(const std::string& option);

// A cell read for checking procedures, with the file it came from.
struct CheckedCell {
  std::string file;
  io::LoadedCell loaded;
};
// The cells given (--cell FILE, or the authors' three files: cell_arguments.hpp), each loaded strictly (as
// `mend validate` would accept it); none when none is given. Failures: usage (both forms, an incomplete
// three, several cells where `count` is one), input (naming the file).
[[nodiscard]] std::expected<std::vector<CheckedCell>, usecase::Failure> load_cells(const usecase::CellInput& input,
                                                                                   usecase::CellCount count,
                                                                                   io::Compat compat);

// Reports a use case's failure and returns the exit code: a usage error names `command`, a repository
// error the repository file (`repo` is the --repo option), an input error its file.
int report_failure(const usecase::Failure& failure, const std::string& command, const std::string& repo, bool json);
// The cell named `name` among them, or null.
[[nodiscard]] const CheckedCell* cell_named(const std::vector<CheckedCell>& cells, const std::string& name);

// One line: "entry 3  approved  recovery_x  (cell atv_line, seed) contingency name" (a simulated reviewer's
// decision says so in the parentheses).
void print_entry_line(std::ostream& out, const repository::Entry& entry);
// The entry with its review and its attempts (the prompts and answers too when `texts`), then its code.
void print_entry(std::ostream& out, const repository::Entry& entry,
                 const std::vector<repository::StoredAttempt>& attempts, bool texts);
// `repo show` and `review show`: the entry as text (print_entry) or JSON; returns the exit code.
int show_entry(const std::string& repo, repository::EntryId id, bool texts, bool json);

}  // namespace mend::cli
