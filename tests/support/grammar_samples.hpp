#pragma once
// Grammar helpers for the tests: a small GBNF reader that samples strings from a grammar and decides whether
// a string is in it (the subset llama.cpp documents: literals, classes, groups, |, * + ? {m,n}), and random
// instances of a JSON Schema (the keywords mend's schemas use).
#include <nlohmann/json.hpp>

#include <map>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mend::test {

class Gbnf {
 public:
  explicit Gbnf(const std::string& text);
  [[nodiscard]] bool has(const std::string& rule) const { return rules_.count(rule) > 0; }
  [[nodiscard]] std::size_t rule_count() const { return rules_.size(); }
  // A random string of the language (lengths of repetitions near both ends of their range).
  std::string sample(std::mt19937& rng) const;
  // True when the whole text is in the language of `root`.
  [[nodiscard]] bool matches(std::string_view text) const;

  struct Expr {
    enum class Kind { literal, cls, rule, seq, alt, repeat };
    Kind kind = Kind::seq;
    std::string text;                         // literal bytes or rule name
    std::vector<std::pair<int, int>> ranges;  // class ranges
    bool negated = false;
    std::vector<Expr> items;
    int min = 0, max = 0;
  };

 private:
  void skip();
  int escape();
  Expr alternatives();
  Expr sequence();
  void emit(const Expr& e, std::mt19937& rng, std::string& out, int depth) const;
  std::vector<std::size_t> ends(const Expr& e, std::string_view text, std::size_t at,
                                std::map<std::pair<const Expr*, std::size_t>, std::vector<std::size_t>>& memo) const;

  std::map<std::string, Expr> rules_;
  std::string s_;
  std::size_t i_ = 0;
};

// A random instance of a JSON Schema (const, enum, oneOf, object, array, integer, number, string).
nlohmann::json schema_instance(const nlohmann::json& schema, std::mt19937& rng);

}  // namespace mend::test
