// The grammars cannot drift from the parsers: random samples generated from the GBNF grammar and from the
// JSON Schema must all parse, and the checked-in copies in grammars/ must equal what mend prints.
#include "grammar_samples.hpp"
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

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ProcedureGrammar, EveryGbnfSampleParses) {
  mend::test::Gbnf grammar(gbnf_grammar());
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
    const std::string sample = mend::test::schema_instance(schema, rng).dump();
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
