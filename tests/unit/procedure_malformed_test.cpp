// Malformed procedures: each is refused by the parser with a message that names the place and the fix.
#include <gtest/gtest.h>

#include <mend/procedure/syntax.hpp>

using namespace mend::procedure;

namespace {

struct Bad {
  const char* what;
  Syntax syntax;
  std::string text;
  std::string expected;  // substring of the error
  int line = 0;          // expected line of the first diagnostic (0: not checked)
};

std::string def(const std::string& body) { return "def recovery_x():\n    " + body + "\n"; }

std::vector<Bad> table() {
  std::vector<Bad> t = {
      {"unbalanced quote", Syntax::code, def("toolset.add_node(planning_node, \"a, 'sequential')"),
       "no closing \"", 2},
      {"string across lines (PDF break)", Syntax::code,
       def("toolset.add_node(\"p\", \"recovery\n    -pick\", \"atomic\", agent='r1', duration=8)"), "no closing", 2},
      {"unbalanced paren", Syntax::code, def("toolset.add_node(planning_node, 'a', 'sequential'"), "never closed", 2},
      {"extra paren", Syntax::code, def("toolset.add_node(planning_node, 'a', 'sequential'))"), "no matching '('", 2},
      {"unknown method", Syntax::code, def("toolset.remove_node('a')"), "unknown method toolset.remove_node", 2},
      {"too few arguments", Syntax::code, def("toolset.add_node(planning_node, 'a')"), "needs the argument `type`", 2},
      {"too many arguments", Syntax::code, def("toolset.add_agent_model('t', 'H', 3, 4)"), "takes at most 3", 2},
      {"unknown keyword", Syntax::code, def("toolset.add_node(planning_node, 'a', 'atomic', robot='r1')"),
       "has no argument `robot`", 2},
      {"argument twice", Syntax::code, def("toolset.add_node(planning_node, 'a', 'atomic', 'H', agent='r1')"),
       "given twice", 2},
      {"positional after keyword", Syntax::code, def("toolset.add_node(planning_node, id='a', 'atomic')"),
       "positional argument follows a keyword", 2},
      {"duration as string", Syntax::code, def("toolset.add_node('p', 'a', 'atomic', agent='H', duration='8')"),
       "must be a number", 2},
      {"agent unquoted", Syntax::code, def("toolset.add_node('p', 'a', 'atomic', agent=r1, duration=8)"),
       "must be a quoted string, a number, planning_node or None", 2},
      {"planning_node misplaced", Syntax::code, def("toolset.add_node('p', planning_node, 'atomic')"),
       "planning_node can only be the parent", 2},
      {"negative position", Syntax::code, def("toolset.add_node('p', 'a', 'sequential', position=-1)"),
       "position must be a whole number", 2},
      {"fractional position", Syntax::code, def("toolset.add_node('p', 'a', 'sequential', position=1.5)"),
       "position must be a whole number", 2},
      {"import", Syntax::code, "import os\n" + def("toolset.export_new_htn()"), "only `def name():` functions", 1},
      {"__import__ injection at top level", Syntax::code, "__import__('os').system('rm -rf /')\n",
       "only `def name():` functions", 1},
      {"__import__ injection in the body", Syntax::code, def("__import__('os').system('rm -rf /')"),
       "only toolset.<method>(...) calls", 2},
      {"eval in an argument", Syntax::code, def("toolset.add_node(eval('x'), 'a', 'sequential')"),
       "must be a quoted string, a number, planning_node or None", 2},
      {"os.system via toolset attribute", Syntax::code, def("toolset.os.system('ls')"), "unknown method toolset.os", 2},
      {"chained call", Syntax::code, def("toolset.export_new_htn().system('ls')"), "after the call", 2},
      {"expression", Syntax::code, def("toolset.add_node('p', 'a' + 'b', 'sequential')"), "found '+'", 2},
      {"semicolon", Syntax::code, def("toolset.export_new_htn(); toolset.export_new_htn()"), "one call per line", 2},
      {"loop", Syntax::code, def("for i in range(3):"), "found `for`", 2},
      {"assignment", Syntax::code, def("x = 1"), "found `x`", 2},
      {"lambda", Syntax::code, def("toolset.add_node(lambda: 0, 'a', 'sequential')"), "found `lambda`", 2},
      {"f-string", Syntax::code, def("toolset.add_node(f'{x}', 'a', 'sequential')"), "string prefixes", 2},
      {"list argument", Syntax::code, def("toolset.add_node(['p'], 'a', 'sequential')"),
       "an argument must be a quoted string", 2},
      {"dictionary argument", Syntax::code, def("toolset.add_node({'p': 1}, 'a', 'sequential')"),
       "dictionaries are not procedure values", 2},
      {"unbalanced list", Syntax::code, def("toolset.set_agent_state(['r1', 'r2'), 'unavailable')"),
       "')' has no matching '('", 2},
      {"backslash continuation", Syntax::code, def("toolset.add_node('p', \\\n 'a', 'sequential')"),
       "backslash line continuation", 2},
      {"parameters", Syntax::code, "def r(toolset):\n    toolset.export_new_htn()\n", "`toolset` is not a contingency field", 1},
      {"inconsistent indent", Syntax::code,
       "def r():\n    toolset.export_new_htn()\n  toolset.export_new_htn()\n", "indented differently", 3},
      {"indented def", Syntax::code, "  def r():\n    toolset.export_new_htn()\n", "must start at column 1", 1},
      {"no function", Syntax::code, "# only a comment\n", "holds no `def name():` function", 0},
      {"duplicate function", Syntax::code, def("toolset.export_new_htn()") + def("toolset.export_new_htn()"),
       "defined twice", 3},
      {"bad escape", Syntax::code, def("toolset.add_node('p', 'a\\q', 'sequential')"), "unknown escape", 2},
      {"unknown category", Syntax::code, "# contingency.category: weather\n" + def("toolset.export_new_htn()"),
       "unknown contingency category", 1},
      {"NUL byte", Syntax::code, def("toolset.add_node('p', 'a" + std::string(1, '\0') + "', 'sequential')"),
       "NUL byte", 2},
      {"very long line", Syntax::code, def("toolset.add_node('p', '" + std::string(5000, 'a') + "', 'sequential')"),
       "more than 4096", 2},
      {"very long string", Syntax::code,
       def("toolset.add_node('p',\n '" + std::string(2000, 'a') + "', 'sequential')"), "string is longer than", 3},
      {"too deep parens", Syntax::code, def("toolset.export_new_htn" + std::string(40, '(') + std::string(40, ')')),
       "too many nested parentheses", 2},
      // tree
      {"tree: unbalanced bracket", Syntax::tree, "{'r': {'policy': {'id': 'a', 'type': 'atomic'}}", "never closed", 1},
      {"tree: unknown key", Syntax::tree, "{'r': {'policy': {'id': 'a', 'type': 'atomic', 'agnet': 'H'}}}",
       "unknown key 'agnet'", 1},
      {"tree: missing id", Syntax::tree, "{'r': {'policy': {'type': 'atomic'}}}", "has no `id`", 1},
      {"tree: duration as string", Syntax::tree,
       "{'r': {'policy': {'id': 'a', 'type': 'atomic', 'agent': 'H', 'duration': '5'}}}", "must be a number", 1},
      {"tree: nested parent", Syntax::tree,
       "{'r': {'policy': {'id': 'a', 'type': 'sequential', 'children': [{'id': 'b', 'type': 'atomic', 'parent': "
       "'x'}]}}}",
       "only a top node of the policy may name its `parent`", 1},
      {"tree: bad procedure name", Syntax::tree, "{'my procedure': {'policy': {'id': 'a', 'type': 'atomic'}}}",
       "is not an identifier", 1},
      {"tree: call inside", Syntax::tree, "{'r': {'policy': __import__('os')}}", "expected a value", 1},
      {"tree: yaml anchor", Syntax::tree, "r:\n  policy: &x\n    id: a\n", "anchors", 2},
      {"tree: yaml tab indent", Syntax::tree, "r:\n\tpolicy: 1\n", "must use spaces", 2},
      {"tree: yaml duplicate key", Syntax::tree, "r:\n  policy: {id: a, type: atomic}\n  policy: {id: b}\n",
       "appears twice", 3},
      {"tree: yaml bad indentation", Syntax::tree, "r:\n  policy:\n    id: a\n      type: atomic\n",
       "indentation does not match", 4},
      {"tree: too deep", Syntax::tree, std::string(100, '[') + std::string(100, ']'), "nested more than", 1},
      // ops
      {"ops: unknown op", Syntax::ops, R"([{"op": "delete_everything"}])", "unknown operation 'delete_everything'", 1},
      {"ops: missing op", Syntax::ops, R"([{"id": "a"}])", "has no `op`", 1},
      {"ops: wrong type", Syntax::ops, R"([{"op": "add_node", "id": 5, "type": "atomic"}])", "must be a string", 1},
      {"ops: trailing text", Syntax::ops, R"([] extra)", "unexpected text after the end", 1},
      {"ops: missing comma", Syntax::ops, "[{\"op\": \"add_node\"}\n {\"op\": \"add_node\"}]", "expected ',' or ']'",
       2},
      {"ops: unknown key", Syntax::ops, R"({"name": "r", "operations": [], "run": "rm"})", "unknown key 'run'", 1},
      {"ops: not identifier name", Syntax::ops, R"({"name": "r; rm", "operations": []})", "is not an identifier", 1},
      {"ops: NaN", Syntax::ops, R"([{"op": "add_agent_model", "task": "t", "agent": "H", "duration": NaN}])",
       "expected a value", 1},
      {"code: string that is not UTF-8", Syntax::code,
       def("toolset.add_node(planning_node, 'recovery_\xff\xfe', 'atomic')"), "not UTF-8 (byte 0xff)", 2},
      {"ops: string that is not UTF-8", Syntax::ops, "[{\"op\": \"add_node\", \"id\": \"a\xc3\"}]", "not UTF-8", 1},
      {"ops: lone surrogate escape", Syntax::ops, R"([{"op": "add_node", "id": "a\ud800"}])", "surrogates", 1},
      {"ops: duplicate procedure", Syntax::ops,
       R"([{"name": "r", "operations": []}, {"name": "r", "operations": []}])", "appears twice", 1},
  };
  return t;
}

}  // namespace

TEST(ProcedureMalformed, EveryBadInputIsRefusedWithPlaceAndFix) {
  for (const auto& bad : table()) {
    SCOPED_TRACE(bad.what);
    auto parsed = parse(bad.text, bad.syntax, {"bad.txt"});
    ASSERT_FALSE(parsed.has_value()) << print_code(*parsed);
    const auto& e = parsed.error();
    EXPECT_EQ(e.kind, mend::model::ErrorKind::unreadable);
    EXPECT_NE(e.str().find(bad.expected), std::string::npos) << "got: " << e.str();
    ASSERT_FALSE(e.details.items.empty());
    const auto& d = e.details.items.front();
    EXPECT_FALSE(d.hint.empty()) << "no fix given: " << e.str();
    if (bad.line > 0) {
      EXPECT_EQ(d.mark.line, bad.line) << e.str();
      EXPECT_GT(d.mark.column, 0) << e.str();
      EXPECT_NE(e.message.find("bad.txt:" + std::to_string(bad.line) + ":"), std::string::npos) << e.message;
    }
  }
}

TEST(ProcedureMalformed, HugeInputIsRefusedBeforeParsing) {
  std::string text = "def r():\n";
  while (text.size() <= InputLimits::max_bytes) text += "    toolset.export_new_htn()\n";
  auto parsed = parse_code(text);
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("more than the limit"), std::string::npos);
}
