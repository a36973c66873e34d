// The grammars cannot drift from the parsers: random samples generated from the GBNF grammar and from the
// JSON Schema must all parse, and the checked-in copies in grammars/ must equal what mend prints.
#include "test_support.hpp"

#include <mend/procedure/grammar.hpp>
#include <mend/procedure/syntax.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>

using namespace mend::procedure;

namespace {

// A small GBNF reader and sampler (the subset llama.cpp documents: literals, classes, groups, |, * + ? {m,n}).
struct Expr {
  enum class Kind { literal, cls, rule, seq, alt, repeat };
  Kind kind = Kind::seq;
  std::string text;                        // literal bytes or rule name
  std::vector<std::pair<int, int>> ranges;  // class ranges
  bool negated = false;
  std::vector<Expr> items;
  int min = 0, max = 0;
};

class Gbnf {
 public:
  explicit Gbnf(const std::string& text) {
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
  }
  [[nodiscard]] bool has(const std::string& rule) const { return rules_.count(rule) > 0; }

  std::string sample(std::mt19937& rng) const {
    std::string out;
    emit(rules_.at("root"), rng, out, 0);
    return out;
  }

 private:
  void skip() {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
  }
  int escape() {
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
  Expr alternatives() {
    Expr alt{Expr::Kind::alt};
    alt.items.push_back(sequence());
    while (i_ < s_.size() && s_[i_] == '|') {
      ++i_;
      alt.items.push_back(sequence());
    }
    return alt;
  }
  Expr sequence() {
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
      // postfix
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

  void emit(const Expr& e, std::mt19937& rng, std::string& out, int depth) const {
    if (depth > 200) throw std::runtime_error("grammar recursion too deep");
    switch (e.kind) {
      case Expr::Kind::literal: out += e.text; return;
      case Expr::Kind::cls: {
        auto in = [&](int ch) {
          for (auto [lo, hi] : e.ranges)
            if (ch >= lo && ch <= hi) return true;
          return false;
        };
        std::vector<int> choices;
        for (int ch = 0; ch < 128; ++ch)
          if (in(ch) != e.negated) choices.push_back(ch);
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
        int n = std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? max
                                                                   : std::uniform_int_distribution<int>(e.min, std::min(max, e.min + 4))(rng);
        for (int k = 0; k < n; ++k) emit(e.items[0], rng, out, depth + 1);
        return;
      }
    }
  }

  std::map<std::string, Expr> rules_;
  std::string s_;
  std::size_t i_ = 0;
};

// Random instances of a JSON Schema (the keywords ops_json_schema uses).
nlohmann::json instance(const nlohmann::json& s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  if (s.contains("const")) return s["const"];
  if (s.contains("enum")) return s["enum"][pick(s["enum"].size())];
  if (s.contains("oneOf")) return instance(s["oneOf"][pick(s["oneOf"].size())], rng);
  const std::string type = s.value("type", "");
  if (type == "object") {
    nlohmann::json o = nlohmann::json::object();
    const auto& required = s.value("required", nlohmann::json::array());
    for (const auto& [key, sub] : s["properties"].items()) {
      const bool needed = std::find(required.begin(), required.end(), key) != required.end();
      if (needed || pick(2) == 0) o[key] = instance(sub, rng);
    }
    return o;
  }
  if (type == "array") {
    nlohmann::json a = nlohmann::json::array();
    const std::size_t n = s.value("minItems", 0) + pick(6);
    for (std::size_t k = 0; k < n; ++k) a.push_back(instance(s["items"], rng));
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

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ProcedureGrammar, EveryGbnfSampleParses) {
  Gbnf grammar(gbnf_grammar());
  for (const char* rule : {"root", "add-node", "add-agent-model", "set-agent-state", "export"})
    EXPECT_TRUE(grammar.has(rule)) << rule;
  std::mt19937 rng(7);
  std::size_t operations = 0;
  for (int n = 0; n < 3000; ++n) {
    const std::string sample = grammar.sample(rng);
    auto parsed = parse_code(sample);
    ASSERT_TRUE(parsed) << parsed.error().str() << "\n--- sample:\n" << sample;
    ASSERT_EQ(parsed->size(), 1u);
    operations += parsed->front().operations.size();
    EXPECT_EQ(detect_syntax(sample), Syntax::code);
  }
  EXPECT_GT(operations, 3000u);
}

TEST(ProcedureGrammar, EveryCanonicalCodePrintMatchesTheGrammarShape) {
  // The other direction on a known procedure: the printer's lines are the grammar's statement forms.
  auto p = parse_code("def r():\n    toolset.add_node(planning_node, \"a\", \"sequential\")\n"
                      "    toolset.add_node(\"a\", \"b\", \"atomic\", agent=\"H\", duration=6, position=0)\n"
                      "    toolset.add_agent_model(\"b\", \"r1\", 4.5)\n"
                      "    toolset.set_agent_state(\"r1\", \"unavailable\", until=40)\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(print_code(*p), "def r():\n    toolset.add_node(planning_node, \"a\", \"sequential\")\n"
                            "    toolset.add_node(\"a\", \"b\", \"atomic\", agent=\"H\", duration=6, position=0)\n"
                            "    toolset.add_agent_model(\"b\", \"r1\", 4.5)\n"
                            "    toolset.set_agent_state(\"r1\", \"unavailable\", until=40)\n");
}

TEST(ProcedureGrammar, EveryJsonSchemaInstanceParses) {
  const auto schema = nlohmann::json::parse(ops_json_schema());
  EXPECT_EQ(schema["properties"]["operations"]["items"]["oneOf"].size(), 3u);
  std::mt19937 rng(11);
  for (int n = 0; n < 2000; ++n) {
    const std::string sample = instance(schema, rng).dump();
    auto parsed = parse_ops(sample);
    ASSERT_TRUE(parsed) << parsed.error().str() << "\n--- sample:\n" << sample;
    EXPECT_EQ(parse_ops(print_ops(*parsed)).value(), *parsed);
  }
}

TEST(ProcedureGrammar, CheckedInGrammarFilesAreCurrent) {
  const auto dir = mend::test::source_dir() / "grammars";
  EXPECT_EQ(file_text(dir / "procedure_code.gbnf"), gbnf_grammar())
      << "regenerate: mend procedure grammar --format gbnf > grammars/procedure_code.gbnf";
  EXPECT_EQ(file_text(dir / "procedure_ops.schema.json"), ops_json_schema())
      << "regenerate: mend procedure grammar --format json-schema > grammars/procedure_ops.schema.json";
}
