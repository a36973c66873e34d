// The code syntax: the paper's Python-style procedures, read by a small lexer and a recursive-descent
// parser over a closed grammar (docs/procedures.md, grammars/procedure_code.gbnf). Nothing is evaluated.
#include "text.hpp"

#include <mend/model/number.hpp>
#include <mend/procedure/syntax.hpp>

#include <array>
#include <map>

namespace mend::procedure {
namespace {

using detail::Positions;
using detail::syntax_error;

struct Token {
  enum class Kind { name, string, number, punct, newline, comment, end };
  Kind kind = Kind::end;
  std::size_t begin = 0, end = 0;  // offsets in the text
  std::string text;                // name, string value, comment text, punctuation
  double number = 0;
  bool integer = false;
  bool line_start = false;  // first token of a logical line
  std::size_t indent = 0;   // for line_start tokens: width of the leading blanks
  std::string indent_text;
};

using Tokens = std::vector<Token>;

// Splits the text into tokens. Newlines inside brackets are not tokens (implicit line joining, as Python).
std::expected<Tokens, model::Error> lex(std::string_view text, const Positions& positions) {
  Tokens out;
  std::size_t pos = 0, depth = 0;
  std::vector<std::size_t> opens;
  bool at_line_start = true;
  bool measure_indent = true;  // at the first byte of a physical line outside brackets
  std::size_t indent = 0;
  std::string indent_text;
  auto push = [&](Token t) {
    if (at_line_start && t.kind != Token::Kind::newline) {
      t.line_start = true;
      t.indent = indent;
      t.indent_text = indent_text;
      at_line_start = false;
    }
    out.push_back(std::move(t));
  };
  while (pos < text.size()) {
    const char c = text[pos];
    if (measure_indent) {
      measure_indent = false;
      std::size_t i = pos;
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      indent = i - pos;
      indent_text = std::string(text.substr(pos, i - pos));
      pos = i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f') {
      ++pos;
    } else if (c == '\n') {
      if (depth == 0) {
        if (!at_line_start) push({Token::Kind::newline, pos, pos + 1});
        at_line_start = true;
        measure_indent = true;
      }
      ++pos;
    } else if (c == '#') {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      Token t{Token::Kind::comment, pos, end};
      t.text = std::string(text.substr(pos + 1, end - pos - 1));
      push(std::move(t));
      pos = end;
    } else if (c == '"' || c == '\'') {
      const std::size_t begin = pos;
      auto s = detail::read_string(text, pos, positions, true);
      if (!s) return std::unexpected(s.error());
      Token t{Token::Kind::string, begin, pos};
      t.text = std::move(*s);
      push(std::move(t));
    } else if (detail::is_name_start(c)) {
      std::size_t end = pos;
      while (end < text.size() && detail::is_name_char(text[end])) ++end;
      Token t{Token::Kind::name, pos, end};
      t.text = std::string(text.substr(pos, end - pos));
      auto is_prefix = [](std::string_view w) {
        if (w.empty() || w.size() > 2) return false;
        for (char p : w)
          if (std::string_view("fFrRbBuU").find(p) == std::string_view::npos) return false;
        return true;
      };
      if (end < text.size() && (text[end] == '"' || text[end] == '\'') && is_prefix(t.text))  // f"...", rb'...'
        return std::unexpected(syntax_error(positions.at(pos), "string-prefix",
                                            "string prefixes such as " + detail::shown(t.text) +
                                                " are not part of the procedure language",
                                            "write a plain quoted string"));
      push(std::move(t));
      pos = end;
    } else if ((c >= '0' && c <= '9') || (c == '.' && pos + 1 < text.size() && text[pos + 1] >= '0' &&
                                          text[pos + 1] <= '9')) {
      const std::size_t begin = pos;
      auto n = detail::read_number(text, pos);
      if (!n || (pos < text.size() && detail::is_name_char(text[pos])))
        return std::unexpected(syntax_error(positions.at(begin), "bad-number", "this is not a number",
                                            "write a decimal number such as 8 or 2.5"));
      Token t{Token::Kind::number, begin, pos};
      t.number = n->value;
      t.integer = n->integer;
      push(std::move(t));
    } else if (c == '(' || c == ')' || c == '[' || c == ']' || c == ',' || c == '=' || c == '.' || c == ':' ||
               c == '-' || c == '+') {
      if (c == '(' || c == '[') {  // brackets: a list of agents
        if (opens.size() >= InputLimits::max_depth)
          return std::unexpected(syntax_error(positions.at(pos), "too-deep", "too many nested parentheses",
                                              "a call takes plain values as arguments"));
        opens.push_back(pos);
        ++depth;
      } else if (c == ')' || c == ']') {
        const char open = c == ')' ? '(' : '[';
        if (depth == 0 || text[opens.back()] != open)
          return std::unexpected(syntax_error(positions.at(pos), "unbalanced-bracket",
                                              std::string("'") + c + "' has no matching '" + open + "'",
                                              std::string("remove it or add the missing '") + open + "'"));
        opens.pop_back();
        --depth;
      }
      Token t{Token::Kind::punct, pos, pos + 1};
      t.text = std::string(1, c);
      push(std::move(t));
      ++pos;
    } else if (c == '\\' && pos + 1 < text.size() && (text[pos + 1] == '\n' || text[pos + 1] == '\r')) {
      return std::unexpected(syntax_error(positions.at(pos), "line-continuation",
                                          "backslash line continuation is not supported",
                                          "break the line inside the call's parentheses instead"));
    } else {
      std::string what = (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
                             ? "byte " + std::to_string(static_cast<unsigned char>(c))
                             : std::string("'") + c + "'";
      std::string hint = c == '{' ? "dictionaries are not procedure values"
                         : c == ';'           ? "write one call per line"
                                              : "procedures hold only toolset.<method>(...) calls with quoted "
                                                "strings and numbers as arguments";
      return std::unexpected(syntax_error(positions.at(pos), "unexpected-character",
                                          "unexpected character " + what, std::move(hint)));
    }
  }
  if (depth > 0)
    return std::unexpected(syntax_error(positions.at(opens.back()), "unbalanced-bracket",
                                        "the '(' opened here is never closed", "add the missing ')'"));
  if (!at_line_start) out.push_back({Token::Kind::newline, text.size(), text.size()});
  out.push_back({Token::Kind::end, text.size(), text.size()});
  return out;
}

// One argument value as written.
struct Arg {
  enum class Kind { string, number, planning_node, none, list };
  Kind kind = Kind::none;
  std::string text;                 // a string; a list's first string
  std::vector<std::string> others;  // a list's further strings
  double number = 0;
  bool integer = false;
  std::size_t at = 0;
};

struct Signature {
  std::string_view method;
  std::array<std::string_view, 6> params;
  std::size_t required = 0;
  std::size_t count = 0;
};

constexpr std::array<Signature, 4> signatures{{
    {"add_node", {"parent", "id", "type", "agent", "duration", "position"}, 3, 6},
    {"add_agent_model", {"task", "agent", "duration"}, 2, 3},  // duration checked by validation
    {"set_agent_state", {"agent", "state", "until"}, 2, 3},
    {"export_new_htn", {}, 0, 0},
}};

// Keyword spellings of the paper's AlterTree signatures, accepted as synonyms.
std::string_view canonical_keyword(std::string_view method, std::string_view key) {
  if (method == "add_node") {
    if (key == "task_parent") return "parent";
    if (key == "task_child" || key == "node") return "id";
    if (key == "node_type" || key == "kind") return "type";
  }
  if (method == "add_agent_model" && key == "Task") return "task";
  if (key == "Agent") return "agent";
  if (key == "Duration") return "duration";
  if (method == "set_agent_state" && (key == "Availability" || key == "availability")) return "state";
  return key;
}

std::string signature_text(const Signature& s) {
  std::string out = "toolset." + std::string(s.method) + "(";
  for (std::size_t i = 0; i < s.count; ++i) {
    if (i) out += ", ";
    out += s.params[i];
    if (i >= s.required) out += "=...";
  }
  return out + ")";
}

const std::string_view pragma_prefix = "contingency.";

class Parser {
 public:
  Parser(const Tokens& tokens, const Positions& positions, const model::Contingency& context)
      : t_(tokens), positions_(positions), context_(context) {}

  std::expected<std::vector<Procedure>, model::Error> file() {
    std::vector<Procedure> out;
    model::Contingency pending;  // from `# contingency.<field>: value` lines before a def
    while (peek().kind != Token::Kind::end) {
      const Token& tok = peek();
      if (tok.kind == Token::Kind::newline) {
        ++i_;
      } else if (tok.kind == Token::Kind::comment) {
        if (auto bad = pragma(tok, pending)) return std::unexpected(*bad);
        ++i_;
      } else if (tok.kind == Token::Kind::name && tok.text == "def" && tok.line_start) {
        if (tok.indent != 0) return fail(tok, "unexpected-indent", "a function must start at column 1",
                                         "remove the blanks before `def`");
        auto p = function(std::move(pending));
        if (!p) return std::unexpected(p.error());
        for (const auto& earlier : out)
          if (earlier.name == p->name)
            return fail(tok, "duplicate-procedure", "the function '" + p->name + "' is defined twice",
                        "give each procedure its own name");
        out.push_back(std::move(*p));
        pending = {};
      } else {
        return fail(tok, "not-a-function",
                    "only `def name():` functions and comments may appear at the top level, found " +
                        describe(tok),
                    "put the toolset calls inside `def recovery_...():`; imports, assignments, loops and other "
                    "statements are not part of the procedure language");
      }
    }
    if (out.empty())
      return std::unexpected(syntax_error(positions_.at(0), "no-procedure", "the text holds no `def name():` function",
                                          "write `def recovery_name():` followed by indented toolset calls"));
    return out;
  }

 private:
  // `# contingency.category: part` and friends describe the contingency of the next function.
  std::optional<model::Error> pragma(const Token& tok, model::Contingency& c) {
    std::string_view body = tok.text;
    while (!body.empty() && body.front() == ' ') body.remove_prefix(1);
    if (!body.starts_with(pragma_prefix)) return std::nullopt;
    body.remove_prefix(pragma_prefix.size());
    const std::size_t colon = body.find(':');
    if (colon == std::string_view::npos) return std::nullopt;  // an ordinary comment
    const std::string_view field = body.substr(0, colon);
    std::string_view raw = body.substr(colon + 1);
    while (!raw.empty() && raw.front() == ' ') raw.remove_prefix(1);
    while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\r')) raw.remove_suffix(1);
    std::string value(raw);
    if (!raw.empty() && (raw.front() == '"' || raw.front() == '\'')) {
      std::size_t p = 0;
      Positions local(raw, positions_.source());
      auto s = detail::read_string(raw, p, local, false);
      if (!s || p != raw.size())
        return syntax_error(positions_.at(tok.begin), "bad-pragma", "the quoted value of `contingency." +
                                                                         std::string(field) + "` is malformed",
                            "write one quoted string with \\\" for quotes inside");
      value = std::move(*s);
    }
    if (field == "name") c.name = value;
    else if (field == "failed") c.failed = value;
    else if (field == "failed_node")  // the earlier name; contingency files have always said `failed`
      return syntax_error(positions_.at(tok.begin), "renamed-key", "`contingency.failed_node` is now `contingency.failed`",
                          "write `# contingency.failed: <node id>`, the key contingency files use");
    else if (field == "agent") c.agent = value;
    else if (field == "part") c.part = value;
    else if (field == "description") c.description = value;
    else if (field == "category") {
      auto cat = model::parse_category(value);
      if (!cat)
        return syntax_error(positions_.at(tok.begin), "unknown-category",
                            "unknown contingency category " + detail::shown(value),
                            "use agent, task, motion, part or misc");
      c.category = cat;
    } else {
      return std::nullopt;  // not one of ours: an ordinary comment
    }
    return std::nullopt;
  }

  std::expected<Procedure, model::Error> function(model::Contingency contingency) {
    const Token& def = t_[i_++];
    Procedure p;
    p.contingency = std::move(contingency);
    p.mark = positions_.at(def.begin);
    const Token& name = peek();
    if (name.kind != Token::Kind::name)
      return fail(name, "expected-name", "expected the function name after `def`", "write `def recovery_name():`");
    if (!is_identifier(name.text))
      return fail(name, "bad-name", "the function name is longer than 128 characters", "use a shorter name");
    p.name = name.text;
    ++i_;
    if (!expect("("))
      return fail(peek(), "expected-parameters", "expected `()` after the function name", "write `def " + p.name + "():`");
    if (auto bad = parameters(p)) return std::unexpected(*bad);
    if (!expect(":")) return fail(peek(), "expected-colon", "expected ':' after `def " + p.name + "()`",
                                  "write `def " + p.name + "():`");
    while (peek().kind == Token::Kind::comment) ++i_;
    if (peek().kind != Token::Kind::newline)
      return fail(peek(), "expected-newline", "the function body must start on the next line",
                  "put each toolset call on its own indented line");
    ++i_;
    std::optional<std::string> body_indent;
    bool first_statement = true;
    while (true) {
      const Token& tok = peek();
      if (tok.kind == Token::Kind::end) break;
      if (tok.kind == Token::Kind::newline) {
        ++i_;
        continue;
      }
      if (tok.kind == Token::Kind::comment) {
        // A comment at column 1 still belongs to the body when an indented line follows it; before a
        // `def` it may describe the next function's contingency.
        if (tok.line_start && tok.indent == 0 && !indented_line_follows()) break;
        ++i_;
        continue;
      }
      if (tok.line_start && tok.indent == 0) break;  // back at the top level
      if (!body_indent) body_indent = tok.indent_text;
      if (tok.line_start && tok.indent_text != *body_indent)
        return fail(tok, "inconsistent-indent", "this line is indented differently from the first line of the body",
                    "indent every statement of the function by the same blanks (" +
                        std::to_string(body_indent->size()) + ")");
      if (!tok.line_start)
        return fail(tok, "expected-newline", "expected the end of the line after the previous statement, found " +
                                                 describe(tok),
                    "write one call per line");
      if (tok.kind == Token::Kind::string && first_statement) {  // a docstring: documentation only
        ++i_;
        if (peek().kind != Token::Kind::newline)
          return fail(peek(), "expected-newline", "unexpected text after the docstring", "end the line");
        first_statement = false;
        continue;
      }
      first_statement = false;
      auto ops = statement(p.operations.size());
      if (!ops) return std::unexpected(ops.error());
      for (auto& op : *ops) p.operations.push_back(std::move(op));
    }
    return p;
  }

  // `(PARAM, ...):` after a function's name. A parameter names a field of the contingency (agent, part, failed)
  // and is bound to its value, from the function's `# contingency.` lines or else from the caller's context.
  std::optional<model::Error> parameters(const Procedure& p) {
    bindings_.clear();
    while (!at(")")) {
      const Token& tok = peek();
      if (tok.kind != Token::Kind::name)
        return syntax_error(positions_.at(tok.begin), "expected-parameters",
                            "expected `)` or a parameter name after `def " + p.name + "(`",
                            "write `def " + p.name + "():`");
      const std::string* value = nullptr;
      const model::Contingency& own = p.contingency;
      if (tok.text == "agent") value = !own.agent.empty() ? &own.agent : &context_.agent;
      else if (tok.text == "part") value = !own.part.empty() ? &own.part : &context_.part;
      else if (tok.text == "failed" || tok.text == "task") value = !own.failed.empty() ? &own.failed : &context_.failed;
      else
        return syntax_error(positions_.at(tok.begin), "unknown-parameter",
                            "the function's parameter `" + tok.text +
                                "` is not a contingency field (agent, part, failed), so it cannot be bound",
                            "write `def " + p.name + "():` and put the value in quotes where `" + tok.text +
                                "` is used");
      if (value->empty())
        return syntax_error(positions_.at(tok.begin), "unbound-parameter",
                            "the parameter `" + tok.text + "` is bound from the contingency, which names no " +
                                (tok.text == "task" ? std::string("failed") : tok.text),
                            "add `# contingency." + std::string(tok.text == "task" ? "failed" : tok.text) +
                                ": <id>` above the def, or write `def " + p.name + "():` with the value in quotes");
      bindings_[tok.text] = *value;
      ++i_;
      if (!expect(",") && !at(")"))
        return syntax_error(positions_.at(peek().begin), "expected-parameters",
                            "expected ',' or ')' in the parameter list, found " + describe(peek()),
                            "write `def " + p.name + "():`");
    }
    ++i_;  // ')'
    return std::nullopt;
  }

  // One `toolset.<method>(...)` line as its operations: none for the no-op export_new_htn(), several when a list
  // of agents is given (the first agent on the call itself, one add_agent_model per further agent).
  std::expected<std::vector<Operation>, model::Error> statement(std::size_t count) {
    const Token& head = peek();
    if (count >= InputLimits::max_operations)
      return fail(head, "too-many-operations", "the procedure has too many operations", "split it");
    if (head.kind != Token::Kind::name || head.text != "toolset")
      return fail(head, "not-a-toolset-call",
                  "only toolset.<method>(...) calls may appear in a procedure, found " + describe(head),
                  "use toolset.add_node, toolset.add_agent_model or toolset.set_agent_state; nothing else is run");
    ++i_;
    if (!expect("."))
      return fail(peek(), "not-a-toolset-call", "expected '.' after `toolset`", "write toolset.add_node(...)");
    const Token& method = peek();
    if (method.kind != Token::Kind::name)
      return fail(method, "expected-method", "expected a method name after `toolset.`", "write toolset.add_node(...)");
    const Signature* sig = nullptr;
    for (const auto& s : signatures)
      if (s.method == method.text) sig = &s;
    if (!sig)
      return fail(method, "unknown-method", "unknown method toolset." + method.text,
                  "use add_node, add_agent_model, set_agent_state or export_new_htn");
    ++i_;
    if (!expect("("))
      return fail(peek(), "expected-call", "expected '(' after toolset." + method.text,
                  "call it: " + signature_text(*sig));
    std::array<std::optional<Arg>, 6> args;
    std::size_t positional = 0;
    bool keyword_seen = false;
    while (!at(")")) {
      const Token& start = peek();
      std::string key;
      if (start.kind == Token::Kind::name && t_[i_ + 1].kind == Token::Kind::punct && t_[i_ + 1].text == "=") {
        key = canonical_keyword(sig->method, start.text);
        if (key == "order_number")
          return fail(start, "unsupported-argument",
                      "toolset." + std::string(sig->method) + "'s `order_number` is not supported: where it counts "
                      "from is not defined",
                      "write position=N (the 0-based index among the parent's children), or leave it out to add the "
                      "node last");
        i_ += 2;
        keyword_seen = true;
      } else if (keyword_seen) {
        return fail(start, "positional-after-keyword", "a positional argument follows a keyword argument",
                    "write the positional arguments first: " + signature_text(*sig));
      }
      std::size_t slot = sig->count;
      if (key.empty()) {
        slot = positional++;
        if (slot >= sig->count)
          return fail(start, "wrong-arity",
                      "toolset." + std::string(sig->method) + " takes at most " + std::to_string(sig->count) +
                          " arguments",
                      "call it as " + signature_text(*sig));
      } else {
        for (std::size_t k = 0; k < sig->count; ++k)
          if (sig->params[k] == key) slot = k;
        if (slot == sig->count)
          return fail(start, "unknown-argument",
                      "toolset." + std::string(sig->method) + " has no argument `" + key + "`",
                      "call it as " + signature_text(*sig));
      }
      if (args[slot])
        return fail(start, "duplicate-argument", "the argument `" + std::string(sig->params[slot]) + "` is given twice",
                    "give each argument once");
      auto value = argument(sig->params[slot] == "agent");
      if (!value) return std::unexpected(value.error());
      args[slot] = std::move(*value);
      if (at(",")) {
        ++i_;
      } else if (!at(")")) {
        return fail(peek(), "expected-separator",
                    "expected ',' or ')' after the argument, found " + describe(peek()),
                    "arguments are quoted strings, numbers, planning_node or None, separated by commas; "
                    "expressions and nested calls are not allowed");
      }
    }
    ++i_;  // ')'
    if (peek().kind == Token::Kind::comment) ++i_;
    if (peek().kind != Token::Kind::newline)
      return fail(peek(), "expected-newline", "unexpected " + describe(peek()) + " after the call",
                  "end the line after ')'; chained calls and operators are not allowed");
    for (std::size_t k = 0; k < sig->required; ++k)
      if (!args[k] || args[k]->kind == Arg::Kind::none)
        return fail(method, "wrong-arity",
                    "toolset." + std::string(sig->method) + " needs the argument `" + std::string(sig->params[k]) +
                        "`",
                    "call it as " + signature_text(*sig));
    Operation op;
    op.mark = positions_.at(head.begin);
    std::vector<Operation> out;
    if (sig->method == "export_new_htn") return out;
    std::vector<std::string> other_agents;
    if (sig->method == "add_node") {
      AddNode a;
      if (args[0]->kind == Arg::Kind::planning_node) {
        a.parent.planning_node = true;
      } else if (auto bad = want_string(args[0], "parent", "add_node", true)) {
        return std::unexpected(*bad);
      } else {
        a.parent.name = args[0]->text;
      }
      if (auto bad = want_string(args[1], "id", "add_node")) return std::unexpected(*bad);
      if (auto bad = want_string(args[2], "type", "add_node")) return std::unexpected(*bad);
      a.id = args[1]->text;
      a.type = args[2]->text;
      if (args[3] && args[3]->kind != Arg::Kind::none) {
        if (auto bad = want_string(args[3], "agent", "add_node", false, true)) return std::unexpected(*bad);
        a.agent = args[3]->text;
        other_agents = args[3]->others;
      }
      if (auto bad = want_number(args[4], "duration", a.duration)) return std::unexpected(*bad);
      std::optional<double> position;
      if (auto bad = want_number(args[5], "position", position)) return std::unexpected(*bad);
      if (position) {
        if (!args[5]->integer || *position < 0 || *position > 1e9)
          return std::unexpected(syntax_error(positions_.at(args[5]->at), "bad-position",
                                              "position must be a whole number >= 0",
                                              "give the 0-based index among the parent's children, or omit it"));
        a.position = static_cast<long long>(*position);
      }
      const std::string task = a.id;
      const std::optional<double> duration = a.duration;
      op.op = std::move(a);
      out.push_back(op);
      for (const auto& agent : other_agents) out.push_back({AddAgentModel{task, agent, duration}, op.mark});
    } else if (sig->method == "add_agent_model") {
      AddAgentModel a;
      if (auto bad = want_string(args[0], "task", "add_agent_model")) return std::unexpected(*bad);
      if (auto bad = want_string(args[1], "agent", "add_agent_model", false, true)) return std::unexpected(*bad);
      a.task = args[0]->text;
      if (auto bad = want_number(args[2], "duration", a.duration)) return std::unexpected(*bad);
      for (const auto& agent : with_others(*args[1])) {
        a.agent = agent;
        op.op = a;
        out.push_back(op);
      }
    } else {
      SetAgentState a;
      if (auto bad = want_string(args[0], "agent", "set_agent_state", false, true)) return std::unexpected(*bad);
      if (auto bad = want_string(args[1], "state", "set_agent_state")) return std::unexpected(*bad);
      a.state = args[1]->text;
      if (auto bad = want_number(args[2], "until", a.until)) return std::unexpected(*bad);
      for (const auto& agent : with_others(*args[0])) {
        a.agent = agent;
        op.op = a;
        out.push_back(op);
      }
    }
    return out;
  }

  static std::vector<std::string> with_others(const Arg& a) {
    std::vector<std::string> all{a.text};
    all.insert(all.end(), a.others.begin(), a.others.end());
    return all;
  }

  // One argument; `agents` allows a list of quoted agent ids, `['r1', 'H']`.
  std::expected<Arg, model::Error> argument(bool agents) {
    const Token& tok = peek();
    Arg a;
    a.at = tok.begin;
    if (agents && tok.kind == Token::Kind::punct && tok.text == "[") {
      ++i_;
      a.kind = Arg::Kind::list;
      std::vector<std::string> ids;
      while (!at("]")) {
        if (peek().kind != Token::Kind::string)
          return fail(peek(), "bad-argument", "a list of agents holds quoted agent ids, found " + describe(peek()),
                      "write agent=['r1', 'H']");
        ids.push_back(peek().text);
        ++i_;
        if (!expect(",") && !at("]"))
          return fail(peek(), "expected-separator", "expected ',' or ']' in the list of agents, found " + describe(peek()),
                      "write agent=['r1', 'H']");
      }
      ++i_;  // ']'
      if (ids.empty())
        return fail(tok, "bad-argument", "the list of agents is empty", "name at least one agent: agent=['r1']");
      a.text = ids.front();
      a.others.assign(ids.begin() + 1, ids.end());
      return a;
    }
    if (tok.kind == Token::Kind::name && bindings_.count(tok.text)) {  // a bound parameter
      a.kind = Arg::Kind::string;
      a.text = bindings_.at(tok.text);
      ++i_;
      return a;
    }
    if (tok.kind == Token::Kind::string) {
      a.kind = Arg::Kind::string;
      a.text = tok.text;
      ++i_;
    } else if (tok.kind == Token::Kind::number || (tok.kind == Token::Kind::punct && (tok.text == "-" || tok.text == "+") &&
                                                   t_[i_ + 1].kind == Token::Kind::number)) {
      double sign = 1;
      if (tok.kind == Token::Kind::punct) {
        sign = tok.text == "-" ? -1 : 1;
        ++i_;
      }
      a.kind = Arg::Kind::number;
      a.number = sign * peek().number;
      a.integer = peek().integer;
      ++i_;
    } else if (tok.kind == Token::Kind::name && tok.text == "planning_node") {
      a.kind = Arg::Kind::planning_node;
      ++i_;
    } else if (tok.kind == Token::Kind::name && tok.text == "None") {
      a.kind = Arg::Kind::none;
      ++i_;
    } else {
      return fail(tok, "bad-argument",
                  "an argument must be a quoted string, a number, planning_node or None, found " + describe(tok),
                  "quote names: agent='r1'; variables, calls and expressions are not allowed");
    }
    return a;
  }

  std::optional<model::Error> want_string(const std::optional<Arg>& a, std::string_view param, std::string_view method,
                                          bool parent = false, bool list = false) const {
    if (a->kind == Arg::Kind::string || (list && a->kind == Arg::Kind::list)) return std::nullopt;
    if (a->kind == Arg::Kind::planning_node)
      return syntax_error(positions_.at(a->at), "misplaced-planning-node",
                          "planning_node can only be the parent (first argument) of add_node",
                          "write the node's id as a quoted string");
    return syntax_error(positions_.at(a->at), "bad-argument",
                        "argument `" + std::string(param) + "` of " + std::string(method) + " must be a quoted string",
                        parent ? "write planning_node or the parent's id in quotes"
                               : "write it in quotes, e.g. " + std::string(param) + "='...'");
  }

  std::optional<model::Error> want_number(const std::optional<Arg>& a, std::string_view param,
                                          std::optional<double>& out) const {
    if (!a || a->kind == Arg::Kind::none) return std::nullopt;
    if (a->kind != Arg::Kind::number)
      return syntax_error(positions_.at(a->at), "bad-argument",
                          "argument `" + std::string(param) + "` must be a number (seconds), not a string",
                          "write it without quotes, e.g. " + std::string(param) + "=8");
    out = a->number;
    return std::nullopt;
  }

  [[nodiscard]] bool indented_line_follows() const {
    for (std::size_t k = i_ + 1; k < t_.size(); ++k) {
      const Token& t = t_[k];
      if (t.kind == Token::Kind::newline || t.kind == Token::Kind::comment) continue;
      return t.kind != Token::Kind::end && t.line_start && t.indent > 0;
    }
    return false;
  }
  [[nodiscard]] const Token& peek() const { return t_[std::min(i_, t_.size() - 1)]; }
  [[nodiscard]] bool at(std::string_view punct) const {
    return peek().kind == Token::Kind::punct && peek().text == punct;
  }
  bool expect(std::string_view punct) {
    if (!at(punct)) return false;
    ++i_;
    return true;
  }
  [[nodiscard]] std::string describe(const Token& tok) const {
    switch (tok.kind) {
      case Token::Kind::name: return "`" + tok.text + "`";
      case Token::Kind::string: return "the string " + detail::shown(tok.text);
      case Token::Kind::number: return "a number";
      case Token::Kind::punct: return "'" + tok.text + "'";
      case Token::Kind::newline: return "the end of the line";
      case Token::Kind::comment: return "a comment";
      case Token::Kind::end: return "the end of the text";
    }
    return "a token";
  }
  std::unexpected<model::Error> fail(const Token& tok, std::string code, std::string message,
                                     std::string hint) const {
    return std::unexpected(syntax_error(positions_.at(tok.begin), std::move(code), std::move(message), std::move(hint)));
  }

  const Tokens& t_;
  const Positions& positions_;
  const model::Contingency& context_;                  // binds parameters a function's own lines do not
  std::map<std::string, std::string> bindings_;        // the current function's parameters and their values
  std::size_t i_ = 0;
};

}  // namespace

std::expected<std::vector<Procedure>, model::Error> parse_code(std::string_view text, const SourceInfo& source,
                                                               const model::Contingency& context) {
  Positions positions(text, source);
  if (auto bad = detail::check_input(text, positions)) return std::unexpected(*bad);
  auto tokens = lex(text, positions);
  if (!tokens) return std::unexpected(tokens.error());
  return Parser(*tokens, positions, context).file();
}

std::string print_code(const std::vector<Procedure>& procedures) {
  using model::exact_number;
  using detail::quote;
  std::string out;
  for (const auto& p : procedures) {
    if (!out.empty()) out += "\n";
    const model::Contingency& c = p.contingency;
    auto field = [&](std::string_view key, const std::string& value) {
      if (!value.empty()) out += "# contingency." + std::string(key) + ": " + quote(value) + "\n";
    };
    field("name", c.name);
    if (c.category) out += "# contingency.category: " + std::string(model::to_string(*c.category)) + "\n";
    field("failed", c.failed);
    field("agent", c.agent);
    field("part", c.part);
    field("description", c.description);
    out += "def " + p.name + "():\n";
    if (p.operations.empty()) out += "    toolset.export_new_htn()\n";
    for (const auto& op : p.operations) {
      out += "    toolset." + std::string(op.method()) + "(";
      if (const auto* a = std::get_if<AddNode>(&op.op)) {
        out += a->parent.planning_node ? std::string("planning_node") : quote(a->parent.name);
        out += ", " + quote(a->id) + ", " + quote(a->type);
        if (a->agent) out += ", agent=" + quote(*a->agent);
        if (a->duration) out += ", duration=" + exact_number(*a->duration);
        if (a->position) out += ", position=" + std::to_string(*a->position);
      } else if (const auto* m = std::get_if<AddAgentModel>(&op.op)) {
        out += quote(m->task) + ", " + quote(m->agent) + ", " + (m->duration ? exact_number(*m->duration) : "None");
      } else if (const auto* s = std::get_if<SetAgentState>(&op.op)) {
        out += quote(s->agent) + ", " + quote(s->state);
        if (s->until) out += ", until=" + exact_number(*s->until);
      }
      out += ")\n";
    }
  }
  return out;
}

}  // namespace mend::procedure
