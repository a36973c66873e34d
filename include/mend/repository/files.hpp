#pragma once
// Procedure files with the repository's header lines (docs/repository.md): ordinary procedure files, which
// `mend procedure` reads as they are (to it the header lines are comments). Before each function:
//   # repository.cell: "atv_line"      the cell it was written for (its `name:`)
//   # repository.source: seed          where it came from
// and, in an export, the entry's id, status, review and the entry it edits, for the reader: import takes
// only the cell and the source (a file cannot approve itself).
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/repository/repository.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::repository {

struct FileProcedure {
  procedure::Procedure procedure;
  std::string cell;              // empty when the file does not say
  std::optional<Source> source;  // empty when the file does not say
};

// Reads every procedure of a file in any syntax (the header lines only exist in the code syntax). Errors are
// `unreadable` and name file:line:column: the parser's, an unknown source word, a malformed header value.
[[nodiscard]] std::expected<std::vector<FileProcedure>, model::Error> read_procedure_file(const std::string& path);

// The entries as one code file, each with its header lines. The function names must differ (a code file
// cannot hold two functions of one name): export entries of one name to separate files.
[[nodiscard]] std::string write_procedure_file(const std::vector<Entry>& entries);

}  // namespace mend::repository
