#include <mend/procedure/procedure.hpp>
#include <mend/procedure/syntax.hpp>

#include <array>

namespace mend::procedure {
namespace {
constexpr std::array<std::string_view, 3> syntax_names{"code", "tree", "ops"};

// Editors on some systems start UTF-8 files with a byte-order mark; it is not part of the procedure.
std::string_view without_byte_order_mark(std::string_view text) {
  return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text;
}
}  // namespace

std::string_view to_string(Syntax s) { return syntax_names.at(static_cast<std::size_t>(s)); }

std::optional<Syntax> parse_syntax(std::string_view text) {
  for (std::size_t i = 0; i < syntax_names.size(); ++i)
    if (syntax_names[i] == text) return static_cast<Syntax>(i);
  return std::nullopt;
}

std::string_view Operation::method() const {
  if (std::holds_alternative<AddNode>(op)) return "add_node";
  if (std::holds_alternative<AddAgentModel>(op)) return "add_agent_model";
  return "set_agent_state";
}

bool is_identifier(std::string_view name) {
  if (name.empty() || name.size() > 128) return false;
  auto start = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!start(name[0])) return false;
  for (char c : name)
    if (!start(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

std::expected<std::vector<Procedure>, model::Error> parse(std::string_view text, Syntax syntax,
                                                          const SourceInfo& source) {
  text = without_byte_order_mark(text);
  switch (syntax) {
    case Syntax::code: return parse_code(text, source);
    case Syntax::tree: return parse_tree(text, source);
    case Syntax::ops: return parse_ops(text, source);
  }
  return parse_code(text, source);
}

std::string print(const std::vector<Procedure>& procedures, Syntax syntax) {
  switch (syntax) {
    case Syntax::code: return print_code(procedures);
    case Syntax::tree: return print_tree(procedures);
    case Syntax::ops: return print_ops(procedures);
  }
  return print_code(procedures);
}

Syntax detect_syntax(std::string_view text) {
  text = without_byte_order_mark(text);
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
    } else if (c == '#') {
      // A comment could open a code or a YAML file: decide on what follows.
      while (i < text.size() && text[i] != '\n') ++i;
    } else {
      break;
    }
  }
  const std::string_view rest = text.substr(i);
  if (rest.starts_with("def ") || rest.starts_with("def\t")) return Syntax::code;
  if (rest.starts_with("[")) return Syntax::ops;
  if (rest.starts_with("{")) {
    // An object with an "operations" key is ops; anything else (node dictionaries) is a tree.
    const std::string_view head = rest.substr(0, 4096);
    if (head.find("\"operations\"") != std::string_view::npos || head.find("'operations'") != std::string_view::npos)
      return Syntax::ops;
  }
  return Syntax::tree;
}

}  // namespace mend::procedure
