#include "grammar_samples.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mend::test {

using Expr = Gbnf::Expr;

Gbnf::Gbnf(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto sep = line.find("::=");
    if (sep == std::string::npos) throw std::runtime_error("not a rule: " + line);
    std::string name = line.substr(0, line.find_first_of(' '));
    s_ = line.substr(sep + 3);
    i_ = 0;
    rules_[name] = alternatives();
    skip();
    if (i_ != s_.size()) throw std::runtime_error("trailing text in rule " + name + ": " + s_.substr(i_));
  }
  // Every rule referenced is defined (llama.cpp refuses a grammar otherwise).
  std::vector<const Expr*> todo;
  for (const auto& [name, expr] : rules_) todo.push_back(&expr);
  while (!todo.empty()) {
    const Expr* e = todo.back();
    todo.pop_back();
    if (e->kind == Expr::Kind::rule && !rules_.count(e->text)) throw std::runtime_error("undefined rule " + e->text);
    for (const Expr& item : e->items) todo.push_back(&item);
  }
}

std::string Gbnf::sample(std::mt19937& rng) const {
  std::string out;
  emit(rules_.at("root"), rng, out, 0);
  return out;
}

bool Gbnf::matches(std::string_view text) const {
  std::map<std::pair<const Expr*, std::size_t>, std::vector<std::size_t>> memo;
  const auto ends_at = ends(rules_.at("root"), text, 0, memo);
  return std::ranges::find(ends_at, text.size()) != ends_at.end();
}

void Gbnf::skip() {
  while (i_ < s_.size() && s_[i_] == ' ') ++i_;
}

int Gbnf::escape() {
  const char c = s_[i_++];
  if (c == 'n') return '\n';
  if (c == 't') return '\t';
  if (c == 'x') {
    int v = std::stoi(s_.substr(i_, 2), nullptr, 16);
    i_ += 2;
    return v;
  }
  return c;
}

Expr Gbnf::alternatives() {
  Expr alt{Expr::Kind::alt};
  alt.items.push_back(sequence());
  while (i_ < s_.size() && s_[i_] == '|') {
    ++i_;
    alt.items.push_back(sequence());
  }
  return alt;
}

Expr Gbnf::sequence() {
  Expr seq{Expr::Kind::seq};
  while (true) {
    skip();
    if (i_ >= s_.size() || s_[i_] == '|' || s_[i_] == ')') return seq;
    Expr atom;
    const char c = s_[i_];
    if (c == '"') {
      atom.kind = Expr::Kind::literal;
      ++i_;
      while (s_[i_] != '"') {
        if (s_[i_] == '\\') {
          ++i_;
          atom.text += static_cast<char>(escape());
        } else {
          atom.text += s_[i_++];
        }
      }
      ++i_;
    } else if (c == '[') {
      atom.kind = Expr::Kind::cls;
      ++i_;
      if (s_[i_] == '^') {
        atom.negated = true;
        ++i_;
      }
      while (s_[i_] != ']') {
        int lo = s_[i_] == '\\' ? (++i_, escape()) : s_[i_++];
        int hi = lo;
        if (s_[i_] == '-' && s_[i_ + 1] != ']') {
          ++i_;
          hi = s_[i_] == '\\' ? (++i_, escape()) : s_[i_++];
        }
        atom.ranges.push_back({lo, hi});
      }
      ++i_;
    } else if (c == '(') {
      ++i_;
      atom = alternatives();
      ++i_;  // ')'
    } else {
      atom.kind = Expr::Kind::rule;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' || s_[i_] == '_'))
        atom.text += s_[i_++];
      if (atom.text.empty()) throw std::runtime_error("unexpected '" + std::string(1, c) + "' in " + s_);
    }
    if (i_ < s_.size() && (s_[i_] == '*' || s_[i_] == '+' || s_[i_] == '?' || s_[i_] == '{')) {
      Expr rep{Expr::Kind::repeat};
      if (s_[i_] == '*') rep.min = 0, rep.max = -1, ++i_;
      else if (s_[i_] == '+') rep.min = 1, rep.max = -1, ++i_;
      else if (s_[i_] == '?') rep.min = 0, rep.max = 1, ++i_;
      else {
        const auto close = s_.find('}', i_);
        const std::string body = s_.substr(i_ + 1, close - i_ - 1);
        const auto comma = body.find(',');
        rep.min = std::stoi(body.substr(0, comma));
        rep.max = comma == std::string::npos ? rep.min : (comma + 1 == body.size() ? -1 : std::stoi(body.substr(comma + 1)));
        i_ = close + 1;
      }
      rep.items.push_back(std::move(atom));
      atom = std::move(rep);
    }
    seq.items.push_back(std::move(atom));
  }
}

namespace {
bool in_class(const Expr& e, int ch) {
  for (auto [lo, hi] : e.ranges)
    if (ch >= lo && ch <= hi) return !e.negated;
  return e.negated;
}
}  // namespace

void Gbnf::emit(const Expr& e, std::mt19937& rng, std::string& out, int depth) const {
  if (depth > 4000) throw std::runtime_error("grammar recursion too deep");
  switch (e.kind) {
    case Expr::Kind::literal: out += e.text; return;
    case Expr::Kind::cls: {
      std::vector<int> choices;
      for (int ch = 0; ch < 128; ++ch)
        if (in_class(e, ch)) choices.push_back(ch);
      out += static_cast<char>(choices[std::uniform_int_distribution<std::size_t>(0, choices.size() - 1)(rng)]);
      return;
    }
    case Expr::Kind::rule: emit(rules_.at(e.text), rng, out, depth + 1); return;
    case Expr::Kind::seq:
      for (const auto& item : e.items) emit(item, rng, out, depth + 1);
      return;
    case Expr::Kind::alt:
      emit(e.items[std::uniform_int_distribution<std::size_t>(0, e.items.size() - 1)(rng)], rng, out, depth + 1);
      return;
    case Expr::Kind::repeat: {
      // Lengths near both ends of the range: short samples and the longest allowed ones.
      const int max = e.max < 0 ? e.min + 4 : e.max;
      int n = std::uniform_int_distribution<int>(0, 3)(rng) == 0
                  ? max
                  : std::uniform_int_distribution<int>(e.min, std::min(max, e.min + 4))(rng);
      for (int k = 0; k < n; ++k) emit(e.items[0], rng, out, depth + 1);
      return;
    }
  }
}

// Every position where a match of `e` starting at `at` can end (rules memoised by position).
std::vector<std::size_t> Gbnf::ends(const Expr& e, std::string_view text, std::size_t at,
                                    std::map<std::pair<const Expr*, std::size_t>, std::vector<std::size_t>>& memo) const {
  switch (e.kind) {
    case Expr::Kind::literal:
      if (text.substr(at).starts_with(e.text)) return {at + e.text.size()};
      return {};
    case Expr::Kind::cls:
      if (at < text.size() && in_class(e, static_cast<unsigned char>(text[at]))) return {at + 1};
      return {};
    case Expr::Kind::rule: {
      const Expr& rule = rules_.at(e.text);
      const auto key = std::make_pair(&rule, at);
      if (const auto it = memo.find(key); it != memo.end()) return it->second;
      auto result = ends(rule, text, at, memo);
      memo[key] = result;
      return result;
    }
    case Expr::Kind::seq: {
      std::set<std::size_t> current{at};
      for (const Expr& item : e.items) {
        std::set<std::size_t> next;
        for (std::size_t from : current)
          for (std::size_t to : ends(item, text, from, memo)) next.insert(to);
        current = std::move(next);
        if (current.empty()) break;
      }
      return {current.begin(), current.end()};
    }
    case Expr::Kind::alt: {
      std::set<std::size_t> all;
      for (const Expr& item : e.items)
        for (std::size_t to : ends(item, text, at, memo)) all.insert(to);
      return {all.begin(), all.end()};
    }
    case Expr::Kind::repeat: {
      std::set<std::size_t> all, frontier{at};
      if (e.min == 0) all.insert(at);
      for (int count = 1; (e.max < 0 || count <= e.max) && !frontier.empty(); ++count) {
        std::set<std::size_t> next;
        for (std::size_t from : frontier)
          for (std::size_t to : ends(e.items[0], text, from, memo))
            if (to > from || count <= e.min) next.insert(to);  // an empty match adds nothing past the minimum
        if (count >= e.min) all.insert(next.begin(), next.end());
        frontier = std::move(next);
      }
      return {all.begin(), all.end()};
    }
  }
  return {};
}

nlohmann::json schema_instance(const nlohmann::json& s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  if (s.contains("const")) return s["const"];
  if (s.contains("enum")) return s["enum"][pick(s["enum"].size())];
  if (s.contains("oneOf")) return schema_instance(s["oneOf"][pick(s["oneOf"].size())], rng);
  const std::string type = s.value("type", "");
  if (type == "object") {
    nlohmann::json o = nlohmann::json::object();
    const auto& required = s.value("required", nlohmann::json::array());
    for (const auto& [key, sub] : s["properties"].items()) {
      const bool needed = std::find(required.begin(), required.end(), key) != required.end();
      if (needed || pick(2) == 0) o[key] = schema_instance(sub, rng);
    }
    return o;
  }
  if (type == "array") {
    nlohmann::json a = nlohmann::json::array();
    const std::size_t n = s.value("minItems", 0) + pick(6);
    for (std::size_t k = 0; k < n; ++k) a.push_back(schema_instance(s["items"], rng));
    return a;
  }
  if (type == "integer") return static_cast<int>(s.value("minimum", 0) + pick(20));
  if (type == "number") {
    const double hi = s.value("maximum", 1000.0);
    return std::uniform_real_distribution<double>(1e-3, hi)(rng);
  }
  if (type == "string") {
    // Patterns here are ^[class]{m,n}$ or ^[first][class]{m,n}$: sample by the class of the last bracket.
    const std::string pattern = s.value("pattern", "");
    std::string chars = "abcXYZ019_.-";
    std::string out;
    if (!pattern.empty() && pattern.find("[A-Za-z_][") != std::string::npos) {
      out = "r";
      chars = "abcXYZ019_";
    }
    const std::size_t n = 1 + pick(pattern.empty() ? 40 : 20);
    std::string text = out;
    const std::string all = pattern.empty() ? "ab c\"\\\n\t{}'#:," : chars;
    for (std::size_t k = 0; k < n; ++k) text += all[pick(all.size())];
    return text;
  }
  throw std::runtime_error("schema keyword not handled: " + s.dump());
}

}  // namespace mend::test
