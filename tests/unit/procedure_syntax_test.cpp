// The three procedure syntaxes: the paper's figures, the authors' policy file, round trips.
#include "procedure_fixtures.hpp"
#include "test_support.hpp"

#include <mend/procedure/syntax.hpp>

#include <fstream>
#include <sstream>

using namespace mend::procedure;

namespace {

std::vector<Procedure> must_parse(const std::string& text, Syntax syntax) {
  auto parsed = parse(text, syntax, {"test"});
  EXPECT_TRUE(parsed.has_value()) << (parsed ? "" : parsed.error().str()) << "\n--- input:\n" << text;
  return parsed ? *parsed : std::vector<Procedure>{};
}

const AddNode& node_op(const Procedure& p, std::size_t i) { return std::get<AddNode>(p.operations.at(i).op); }

}  // namespace

TEST(ProcedureSyntax, Fig5ParsesWithKeywordsCommentsAndContinuationLines) {
  auto ps = must_parse(mend::test::fig5(), Syntax::code);
  ASSERT_EQ(ps.size(), 1u);
  const auto& p = ps[0];
  EXPECT_EQ(p.name, "recovery_screw_not_found");
  ASSERT_EQ(p.operations.size(), 5u);
  EXPECT_TRUE(node_op(p, 0).parent.planning_node);
  EXPECT_EQ(node_op(p, 0).type, "sequential");
  EXPECT_EQ(node_op(p, 2).parent.name, "recovery-search_screw");
  EXPECT_EQ(node_op(p, 2).agent, "H");
  EXPECT_EQ(node_op(p, 2).duration, 6.0);
  EXPECT_EQ(node_op(p, 4).id, "recovery-pick_new_screw");
  EXPECT_EQ(node_op(p, 4).agent, "r1");
  EXPECT_EQ(node_op(p, 4).duration, 8.0);
  EXPECT_EQ(p.contingency.failed, "insert_screw1");
  EXPECT_EQ(p.contingency.category, mend::model::Category::part);
  // Marks point at the call: line 11, column 5 for the third add_node.
  EXPECT_EQ(p.operations[2].mark.line, 11);
  EXPECT_EQ(p.operations[2].mark.column, 5);
}

TEST(ProcedureSyntax, Fig6Parses) {
  auto ps = must_parse(mend::test::fig6(), Syntax::code);
  ASSERT_EQ(ps.size(), 1u);
  ASSERT_EQ(ps[0].operations.size(), 4u);
  EXPECT_EQ(node_op(ps[0], 1).id, "recovery-move_away");
  EXPECT_EQ(node_op(ps[0], 3).duration, 12.0);
}

TEST(ProcedureSyntax, ExportNewHtnIsANoOpAndPositionalOrKeywordArgumentsAgree) {
  auto a = must_parse("def r():\n    toolset.add_node(\"p\", \"x\", \"atomic\", \"r1\", 4, 0)\n    toolset.export_new_htn()\n",
                      Syntax::code);
  auto b = must_parse(
      "def r():\n    toolset.add_node(task_parent='p', task_child='x', type='atomic', position=0, duration=4.0, agent='r1')\n",
      Syntax::code);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(a[0].operations.size(), 1u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(node_op(a[0], 0).position, 0);
}

TEST(ProcedureSyntax, ContingencyCommentsDescribeTheNextFunction) {
  auto ps = must_parse(
      "# contingency.name: \"screw not found\"\n# contingency.category: part\n# contingency.failed: insert_screw1\n"
      "# an ordinary comment\ndef r():\n    toolset.set_agent_state('r1', 'unavailable', until=90)\n"
      "def s():\n    toolset.add_agent_model('t', 'H', 3)\n",
      Syntax::code);
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].contingency.name, "screw not found");
  EXPECT_EQ(ps[0].contingency.category, mend::model::Category::part);
  EXPECT_EQ(ps[0].contingency.failed, "insert_screw1");
  EXPECT_TRUE(ps[1].contingency.empty());
  EXPECT_EQ(std::get<SetAgentState>(ps[0].operations[0].op).until, 90.0);
  EXPECT_EQ(std::get<AddAgentModel>(ps[1].operations[0].op).duration, 3.0);
}

TEST(ProcedureSyntax, TheFailedNodeHasTheSameKeyInEverySyntaxAndTheOldKeyIsNamed) {
  const std::string body = "    toolset.add_agent_model('t', 'H', 3)\n";
  auto code = must_parse("# contingency.failed: insert_screw1\ndef r():\n" + body, Syntax::code);
  auto tree = must_parse("r:\n  contingency: {failed: insert_screw1}\n  policy: {id: recovery-x, type: atomic, agent: H, duration: 3}\n",
                         Syntax::tree);
  auto ops = must_parse(R"({"name": "r", "contingency": {"failed": "insert_screw1"},
                           "operations": [{"op": "add_agent_model", "task": "t", "agent": "H", "duration": 3}]})",
                        Syntax::ops);
  for (const auto* ps : {&code, &tree, &ops}) {
    ASSERT_EQ(ps->size(), 1u);
    EXPECT_EQ(ps->front().contingency.failed, "insert_screw1");
  }

  // The key's earlier name in procedure headers is an error that names the new one, not an ignored comment.
  auto old = parse("# contingency.failed_node: insert_screw1\ndef r():\n" + body, Syntax::code, {"test"});
  ASSERT_FALSE(old.has_value());
  ASSERT_FALSE(old.error().details.items.empty());
  EXPECT_EQ(old.error().details.items.front().code, "renamed-key");
  EXPECT_NE(old.error().str().find("contingency.failed"), std::string::npos) << old.error().str();
  auto old_tree = parse("r:\n  contingency: {failed_node: x}\n  policy: {id: recovery-x, type: atomic, agent: H, duration: 3}\n",
                        Syntax::tree, {"test"});
  ASSERT_FALSE(old_tree.has_value());
  EXPECT_NE(old_tree.error().str().find("category, failed, agent"), std::string::npos) << old_tree.error().str();
}

TEST(ProcedureSyntax, ReadsEveryEntryOfTheAuthorsPolicyFile) {
  MEND_REQUIRE_LOCKHEED();
  std::ifstream in(mend::test::lockheed_dir() / "contingency_policies.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(detect_syntax(text.str()), Syntax::tree);
  auto ps = must_parse(text.str(), Syntax::tree);
  ASSERT_EQ(ps.size(), 9u);
  EXPECT_EQ(ps[0].name, "defective_ATV_rear_left_wheel");
  EXPECT_EQ(ps[0].operations.size(), 14u);  // root + 3 groups + 10 tasks
  EXPECT_EQ(node_op(ps[0], 0).id, "recovery-defective_rear_left_wheel");
  EXPECT_TRUE(node_op(ps[0], 0).parent.planning_node);
  EXPECT_EQ(node_op(ps[0], 2).parent.name, "recovery-unscrew_operation");
  EXPECT_EQ(node_op(ps[0], 2).agent, "I_r12");
  EXPECT_FALSE(node_op(ps[0], 2).duration.has_value());  // the authors give none
  EXPECT_EQ(ps[5].name, "ATV_shorted_battery");
  EXPECT_EQ(node_op(ps[5], 1).agent, "m1");
  EXPECT_EQ(ps[8].name, "agent_I_r11_motor_malfunction");
  // Every entry survives a round trip through the other syntaxes.
  EXPECT_EQ(must_parse(print_code(ps), Syntax::code), ps);
  EXPECT_EQ(must_parse(print_ops(ps), Syntax::ops), ps);
  EXPECT_EQ(must_parse(print_tree(ps), Syntax::tree), ps);
}

TEST(ProcedureSyntax, TreeFromPythonDictJsonAndYamlAgree) {
  const std::string python =
      "{'rec': {'contingency': {'category': 'agent', 'agent': 'r2'},\n"
      "  'policy': {'id': 'a', 'type': 'sequential', 'children': [\n"
      "     {'id': 'wait_for_r2', 'type': 'atomic', 'agent': ['H', 'm1'], 'duration': 3.5,},  # trailing comma\n"
      "  ]}, 'agent_states': [{'agent': 'r2', 'state': 'unavailable', 'until': None}]}}";
  const std::string json =
      R"({"rec": {"contingency": {"category": "agent", "agent": "r2"}, "policy": {"id": "a", "type": "sequential",
      "children": [{"id": "wait_for_r2", "type": "atomic", "agent": ["H", "m1"], "duration": 3.5}]},
      "agent_states": [{"agent": "r2", "state": "unavailable"}]}})";
  const std::string yaml =
      "rec:\n  contingency: {category: agent, agent: r2}\n  policy:\n    id: a\n    type: sequential\n    children:\n"
      "    - id: wait_for_r2\n      type: atomic\n      agent: ['H', 'm1']\n      duration: 3.5\n  agent_states:\n"
      "    - agent: r2\n      state: unavailable\n";
  auto a = must_parse(python, Syntax::tree);
  ASSERT_EQ(a.size(), 1u);
  // The second agent of the list becomes an agent model with the node's duration, after the nodes.
  ASSERT_EQ(a[0].operations.size(), 4u);
  EXPECT_EQ(std::get<AddAgentModel>(a[0].operations[2].op).agent, "m1");
  EXPECT_EQ(std::get<AddAgentModel>(a[0].operations[2].op).duration, 3.5);
  EXPECT_EQ(std::get<SetAgentState>(a[0].operations[3].op).state, "unavailable");
  EXPECT_EQ(a, must_parse(json, Syntax::tree));
  EXPECT_EQ(a, must_parse(yaml, Syntax::tree));
}

TEST(ProcedureSyntax, RoundTripsAcrossAllSyntaxes) {
  auto ps = must_parse(mend::test::fig5() + "\n" + mend::test::fig6(), Syntax::code);
  ASSERT_EQ(ps.size(), 2u);
  ps[0].contingency = {"screw \"not\" found", mend::model::Category::part, "insert_screw1", "r1", "screw1", "line one\nline two"};
  std::get<AddNode>(ps[1].operations[1].op).position = 0;
  ps[1].operations.push_back({AddAgentModel{"recovery-check_damage", "r1", 4.25}, {}});
  ps[1].operations.push_back({SetAgentState{"r2", "unavailable", 1e3}, {}});
  for (Syntax from : {Syntax::code, Syntax::tree, Syntax::ops}) {
    const std::string text = print(ps, from);
    auto back = must_parse(text, from);
    EXPECT_EQ(back, ps) << to_string(from) << ":\n" << text;
    EXPECT_EQ(print(back, from), text) << "canonical print of " << to_string(from);
    EXPECT_EQ(detect_syntax(text), from) << text;
    for (Syntax to : {Syntax::code, Syntax::tree, Syntax::ops})
      EXPECT_EQ(must_parse(print(back, to), to), ps) << to_string(from) << " -> " << to_string(to);
  }
}

TEST(ProcedureSyntax, TreePrintOrdersNodesDepthFirst) {
  // add a, add b, then a child of a: the tree puts the child under a; reading it back gives pre-order.
  auto ps = must_parse(
      "def r():\n    toolset.add_node(planning_node, 'a', 'sequential')\n    toolset.add_node(planning_node, 'b', "
      "'atomic', agent='H', duration=1)\n    toolset.add_node('a', 'c', 'atomic', agent='H', duration=2)\n",
      Syntax::code);
  auto tree = must_parse(print_tree(ps), Syntax::tree);
  ASSERT_EQ(tree.size(), 1u);
  ASSERT_EQ(tree[0].operations.size(), 3u);
  EXPECT_EQ(node_op(tree[0], 1).id, "c");
  EXPECT_EQ(node_op(tree[0], 2).id, "b");
  EXPECT_EQ(print_tree(tree), print_tree(ps));
}

TEST(ProcedureSyntax, OpsBareListAndPlanningNodeAsMissingParent) {
  auto ps = must_parse(R"([{"op": "add_node", "id": "x", "type": "parallel"},
    {"op": "add_node", "parent": "x", "id": "y", "type": "atomic", "agent": "H", "duration": 2, "position": 0}])",
                       Syntax::ops);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].name, "recovery");
  EXPECT_TRUE(node_op(ps[0], 0).parent.planning_node);
  EXPECT_EQ(node_op(ps[0], 1).parent.name, "x");
  EXPECT_EQ(node_op(ps[0], 1).position, 0);
  EXPECT_EQ(ps[0].operations[1].mark.line, 2);
}

// Found by fuzz_code: a node added before its parent is printed apart in the tree form and reads back nested
// under it; the tree print is still canonical (printing what it reads back gives the same text).
TEST(ProcedureSyntax, TreePrintIsCanonicalWhenANodeComesBeforeItsParent) {
  auto p = parse_code(
      "def recovery_x():\n"
      "    toolset.add_node(planning_node, 'recovery-x', 'sequential')\n"
      "    toolset.add_node('recovery-search', 'recovery-scan', 'atomic', agent='H', duration=6)\n"
      "    toolset.add_node('recovery-x', 'recovery-search', 'sequential')\n"
      "    toolset.add_node('recovery-search', 'recovery-notify', 'atomic', agent='H', duration=6)\n");
  ASSERT_TRUE(p) << p.error().str();
  const std::string tree = print_tree(*p);
  auto back = parse_tree(tree);
  ASSERT_TRUE(back) << back.error().str();
  EXPECT_EQ(print_tree(*back), tree);
}
