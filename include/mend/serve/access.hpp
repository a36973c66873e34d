#pragma once
// Who may do what on the console (docs/console.md): tokens with a role. A viewer reads; an operator also
// controls the run and reports events; an expert also approves, rejects and instructs. Tokens come from a
// file or the environment, are compared in constant time and never written anywhere.
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::serve {

enum class Role { viewer, operator_, expert };
[[nodiscard]] std::string_view to_string(Role);

struct Token {
  Role role = Role::viewer;
  std::string name;    // who, as approvals record it
  std::string secret;  // what the client sends: Authorization: Bearer SECRET
};

// Lines "ROLE NAME SECRET" (role viewer, operator or expert; the secret at least 16 characters); blank lines
// and lines starting with # are skipped. Errors name `origin`:line and the fix; they never show a secret.
[[nodiscard]] std::expected<std::vector<Token>, model::Error> parse_tokens(std::string_view text,
                                                                            const std::string& origin);

// Why a token file must not be used: the group or others may read it (and take the secrets) or write it
// (and add their own). Nothing for a private file, or for what is not a regular file (a pipe, /dev/stdin).
[[nodiscard]] std::optional<model::Error> exposed_token_file(const std::filesystem::path& file);

// The token whose secret equals `presented`, or null. Every secret is compared in full, whatever matches.
[[nodiscard]] const Token* authenticate(const std::vector<Token>& tokens, std::string_view presented);

// Whether a token of role `has` may do what needs `needs` (operator and expert each include viewer).
[[nodiscard]] bool allows(Role has, Role needs);

}  // namespace mend::serve
