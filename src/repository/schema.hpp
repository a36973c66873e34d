#pragma once
// The repository's tables and how a file of an older schema is brought up to date. Private to the module.
#include "sqlite.hpp"

#include <mend/procedure/procedure.hpp>

namespace mend::repository::detail {

// Checks that the file is a mend repository (or empty): true when it is at Repository::schema_version, false
// when it needs migrating; a read that takes no lock beyond a reader's. Errors as migrate's.
[[nodiscard]] std::expected<bool, model::Error> up_to_date(const Connection& db);

// Checks that the file is a mend repository (or empty) and migrates it to Repository::schema_version inside
// the caller's transaction. Errors are `unreadable`: another program's file, a newer schema.
[[nodiscard]] std::expected<void, model::Error> migrate(const Connection& db);

// Adds an entry's words to the full-text index (rowid = the entry's id).
[[nodiscard]] std::expected<void, model::Error> index_words(const Connection& db, long long id,
                                                            const procedure::Procedure& procedure);

}  // namespace mend::repository::detail
