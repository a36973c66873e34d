#include <mend/serve/access.hpp>

#include <cstdio>
#include <sstream>

namespace mend::serve {

std::string_view to_string(Role r) {
  switch (r) {
    case Role::viewer: return "viewer";
    case Role::operator_: return "operator";
    case Role::expert: return "expert";
  }
  return "?";
}

std::expected<std::vector<Token>, model::Error> parse_tokens(std::string_view text, const std::string& origin) {
  std::vector<Token> out;
  model::Diagnostics problems;
  std::istringstream lines{std::string(text)};
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string role, name, secret, extra;
    words >> role;
    if (role.empty() || role.starts_with('#')) continue;
    words >> name >> secret >> extra;
    const model::SourceMark mark{origin, number, 1};
    Token t{.name = name, .secret = secret};
    if (role == "viewer") t.role = Role::viewer;
    else if (role == "operator") t.role = Role::operator_;
    else if (role == "expert") t.role = Role::expert;
    else {
      problems.error("unknown-role", "the role '" + role + "' is not one of viewer, operator, expert", mark, {},
                     "write ROLE NAME SECRET with a known role");
      continue;
    }
    if (name.empty() || secret.empty() || !extra.empty()) {
      problems.error("token-line", "a token line has three words: ROLE NAME SECRET", mark, {},
                     "write e.g. expert alice <a secret of at least 16 characters>");
      continue;
    }
    if (secret.size() < 16) {
      problems.error("short-secret", "the secret of " + name + " is shorter than 16 characters", mark, {},
                     "use a long random secret (e.g. from openssl rand -hex 16)");
      continue;
    }
    for (const auto& other : out)
      if (other.secret == secret)
        problems.error("shared-secret", name + " has the same secret as " + other.name, mark, {},
                       "give every person a secret of their own");
    out.push_back(std::move(t));
  }
  if (problems.has_errors()) return std::unexpected(model::Error{origin + ": the tokens have problems", problems});
  if (out.empty())
    return std::unexpected(model::Error{origin + ": no token is given", {}, model::ErrorKind::invalid});
  return out;
}

std::optional<model::Error> exposed_token_file(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::is_regular_file(st)) return std::nullopt;
  const auto shared = st.permissions() & (fs::perms::group_all | fs::perms::others_all);
  if (shared == fs::perms::none) return std::nullopt;
  char mode[8];
  std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.permissions() & fs::perms::mask));
  return model::Error{std::string("the token file may be read or written by other users (mode ") + mode +
                          "), who could take a secret or add their own; make it private: chmod 600 " + file.string(),
                      {}, model::ErrorKind::unreadable};
}

const Token* authenticate(const std::vector<Token>& tokens, std::string_view presented) {
  const Token* found = nullptr;
  for (const auto& t : tokens) {
    // Constant time in the secret's content: every byte is looked at, and the lengths are compared last.
    unsigned char diff = 0;
    const std::size_t n = std::max(t.secret.size(), presented.size());
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned char a = i < t.secret.size() ? static_cast<unsigned char>(t.secret[i]) : 0;
      const unsigned char b = i < presented.size() ? static_cast<unsigned char>(presented[i]) : 0;
      diff |= static_cast<unsigned char>(a ^ b);
    }
    diff |= static_cast<unsigned char>(t.secret.size() != presented.size());
    if (diff == 0 && !found) found = &t;
  }
  return found;
}

bool allows(Role has, Role needs) { return has == needs || needs == Role::viewer; }

}  // namespace mend::serve
