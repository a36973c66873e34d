#pragma once
// Reading procedures from a file (or standard input as "-") in a named syntax, by content ("auto"), or
// through the LLM-answer extractor ("raw"); optionally keeping only the procedure with a given name.
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/extract.hpp>
#include <mend/procedure/procedure.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::procedure {

struct SourceOptions {
  std::string from = "auto";  // auto | code | tree | ops | raw
  std::string name;           // keep only this procedure; empty = all
};

// The text of a file, or of standard input for "-"; the error (`unreadable`) names the file.
std::expected<std::string, model::Error> read_source_text(const std::string& path);

// Errors are `unreadable` and name the file: missing or unreadable, nothing found, no procedure of that name.
std::expected<std::vector<Procedure>, model::Error> read_procedures(const std::string& path,
                                                                    const SourceOptions& options = {},
                                                                    Extraction* extraction = nullptr);

}  // namespace mend::procedure
