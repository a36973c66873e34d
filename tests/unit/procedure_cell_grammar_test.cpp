// The cell-specific grammars: every sample of the GBNF grammar for a cell and contingency parses and passes
// validation against that cell, and procedures naming an unknown parent, agent, node kind or a composite node
// before it is added are outside the grammar.
#include "grammar_samples.hpp"
#include "test_support.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/procedure/grammar.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/procedure/validate.hpp>

#include <nlohmann/json.hpp>

#include <random>

using namespace mend;
using namespace mend::procedure;

namespace {

model::Cell screw_cell() {
  auto loaded = io::load_cell(test::source_dir() / "examples/procedures/screw_cell.yaml");
  EXPECT_TRUE(loaded) << loaded.error().str();
  return loaded->cell;
}

model::Contingency screw_not_found() {
  return {.name = "screw not found", .category = model::Category::part, .failed = "insert_screw1", .agent = "r1"};
}

// Samples `count` procedures; each must parse to one procedure and validate without errors. Returns how many
// operations of each method they held, so the test can see the grammar's whole range was used.
std::map<std::string, std::size_t> sample_valid(const std::string& grammar_text, const model::Cell& cell,
                                                const model::ExecutionState* state, const model::Contingency& c,
                                                int count, unsigned seed) {
  test::Gbnf grammar(grammar_text);
  std::mt19937 rng(seed);
  std::map<std::string, std::size_t> methods;
  for (int n = 0; n < count; ++n) {
    const std::string sample = grammar.sample(rng);
    auto parsed = parse_code(sample);
    EXPECT_TRUE(parsed) << parsed.error().str() << "\n--- sample:\n" << sample;
    if (!parsed) break;
    EXPECT_EQ(parsed->size(), 1u);
    Procedure p = parsed->front();
    p.contingency = c;
    const auto diagnostics = validate(p, cell, state);
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.str() << "\n--- sample:\n" << sample;
    if (diagnostics.has_errors()) break;
    EXPECT_TRUE(grammar.matches(sample));
    for (const Operation& op : p.operations) ++methods[std::string(op.method())];
  }
  return methods;
}

TEST(CellGrammar, VocabularyHoldsWhatTheCellAllows) {
  const model::Cell cell = screw_cell();
  const Vocabulary v = vocabulary(cell, nullptr, screw_not_found(), "recovery_screw_not_found");
  EXPECT_EQ(v.agents, (std::vector<std::string>{"H", "r1", "r2", "m1"}));
  // Two stations and a mobile platform: only the human and the platform move parts.
  EXPECT_EQ(v.movers, (std::vector<std::string>{"H", "m1"}));
  EXPECT_TRUE(v.planning_node);
  EXPECT_TRUE(v.parents.empty());  // fasten_cover, the planning node, has only atomic children
  EXPECT_EQ(v.composite_ids.front(), "recovery-screw_not_found");
  EXPECT_EQ(v.first_number, 1);
  // insert_screw1 (the failed task) first: r1 can do it already, so H, r2 and m1 may be added.
  ASSERT_FALSE(v.agent_models.empty());
  EXPECT_EQ(v.agent_models.front(), (std::pair<std::string, std::string>{"insert_screw1", "H"}));
  for (const auto& [task, agent] : v.agent_models) EXPECT_FALSE(task == "insert_screw1" && agent == "r1");
  EXPECT_EQ(v.may_become_unavailable.size(), 4u);
}

TEST(CellGrammar, EverySampleParsesAndValidates) {
  const model::Cell cell = screw_cell();
  const auto c = screw_not_found();
  const std::string grammar = gbnf_grammar(vocabulary(cell, nullptr, c, "recovery_screw_not_found"));
  const auto methods = sample_valid(grammar, cell, nullptr, c, 1500, 5);
  EXPECT_GT(methods.count("add_node") ? methods.at("add_node") : 0, 1500u);
  EXPECT_GT(methods.count("add_agent_model") ? methods.at("add_agent_model") : 0, 100u);
  EXPECT_GT(methods.count("set_agent_state") ? methods.at("set_agent_state") : 0, 100u);
}

TEST(CellGrammar, WithAStateDoneTasksGetNoAgentModelsAndUntilIsAfterNow) {
  const model::Cell cell = screw_cell();
  const auto state = io::read_state(test::source_dir() / "examples/procedures/screw_state.yaml", cell);
  ASSERT_TRUE(state) << state.error().str();
  const auto c = screw_not_found();
  const Vocabulary v = vocabulary(cell, &*state, c, "recovery_screw_not_found");
  for (const auto& [task, agent] : v.agent_models) {
    EXPECT_NE(task, "bring_plate");  // done
    EXPECT_NE(task, "place_cover");  // done
  }
  EXPECT_EQ(v.until_digits, 2);  // now = 31: until has three digits or more, so it is at least 100
  sample_valid(gbnf_grammar(v), cell, &*state, c, 800, 9);
}

TEST(CellGrammar, UnknownNamesAndEarlyParentsAreOutsideTheGrammar) {
  const model::Cell cell = screw_cell();
  test::Gbnf grammar(gbnf_grammar(vocabulary(cell, nullptr, screw_not_found(), "recovery_screw_not_found")));
  const std::string head = "def recovery_screw_not_found():\n";
  const std::string ok_line =
      "    toolset.add_node(planning_node, \"recovery-screw_not_found\", \"sequential\")\n"
      "    toolset.add_node(\"recovery-screw_not_found\", \"recovery-scan_workspace_2\", \"atomic\", agent=\"H\", duration=6)\n"
      "    toolset.add_node(\"recovery-screw_not_found\", \"recovery-bring_screw_3\", \"atomic\", agent=\"m1\", duration=20)\n"
      "    toolset.add_agent_model(\"insert_screw1\", \"H\", 9)\n"
      "    toolset.set_agent_state(\"r2\", \"unavailable\", until=300)\n";
  EXPECT_TRUE(grammar.matches(head + ok_line));
  auto p = parse_code(head + ok_line);
  ASSERT_TRUE(p);
  EXPECT_FALSE(validate(p->front(), cell, nullptr).has_errors());
  const std::vector<std::pair<std::string, std::string>> outside = {
      {"an unknown parent", "    toolset.add_node(\"nowhere\", \"recovery-pick_x_1\", \"atomic\", agent=\"H\", duration=6)\n"},
      {"an atomic parent", "    toolset.add_node(\"insert_screw1\", \"recovery-pick_x_1\", \"atomic\", agent=\"H\", duration=6)\n"},
      {"an unknown agent", "    toolset.add_node(planning_node, \"recovery-pick_x_1\", \"atomic\", agent=\"r9\", duration=6)\n"},
      {"a robot carrying parts", "    toolset.add_node(planning_node, \"recovery-bring_x_1\", \"atomic\", agent=\"r1\", duration=6)\n"},
      {"an unknown node kind", "    toolset.add_node(planning_node, \"recovery-screw_not_found\", \"teleport\")\n"
                               "    toolset.add_node(\"recovery-screw_not_found\", \"recovery-pick_x_2\", \"atomic\", agent=\"H\", duration=6)\n"},
      {"a composite used before it is added",
       "    toolset.add_node(\"recovery-screw_not_found\", \"recovery-pick_x_1\", \"atomic\", agent=\"H\", duration=6)\n"},
      {"a composite without a child", "    toolset.add_node(planning_node, \"recovery-screw_not_found\", \"sequential\")\n"},
      {"an existing id", "    toolset.add_node(planning_node, \"insert_screw1\", \"atomic\", agent=\"H\", duration=6)\n"},
      {"a repeated number", "    toolset.add_node(planning_node, \"recovery-pick_x_1\", \"atomic\", agent=\"H\", duration=6)\n"
                            "    toolset.add_node(planning_node, \"recovery-pick_x_1\", \"atomic\", agent=\"H\", duration=6)\n"},
      {"a model the agent already has", "    toolset.add_agent_model(\"insert_screw1\", \"r1\", 9)\n"},
      {"the same model twice", "    toolset.add_agent_model(\"insert_screw1\", \"H\", 9)\n"
                               "    toolset.add_agent_model(\"insert_screw1\", \"H\", 9)\n"},
      {"a duration past one shift", "    toolset.add_node(planning_node, \"recovery-pick_x_1\", \"atomic\", agent=\"H\", duration=99999)\n"},
      {"no call at all", "    # nothing\n"},
      {"another function name", ""},
  };
  for (const auto& [what, body] : outside) {
    const std::string text = (what == "another function name" ? "def recovery_other():\n" + ok_line : head + body);
    EXPECT_FALSE(grammar.matches(text)) << what << "\n" << text;
  }
}

TEST(CellGrammar, NumbersOfNewTasksStartAboveTheCellsOwn) {
  model::Cell cell = screw_cell();
  cell.add_node("recovery-pick_old_7", model::NodeKind::atomic, *cell.find_node("fasten_cover"));
  cell.reindex();
  const Vocabulary v = vocabulary(cell, nullptr, screw_not_found(), "recovery_screw_not_found");
  EXPECT_EQ(v.first_number, 8);
}

TEST(CellGrammar, CellSpecificSchemaInstancesParseAndNameOnlyCellIds) {
  const model::Cell cell = screw_cell();
  const Vocabulary v = vocabulary(cell, nullptr, screw_not_found(), "recovery_screw_not_found");
  const auto schema = nlohmann::json::parse(ops_json_schema(v));
  EXPECT_EQ(schema["properties"]["name"]["const"], "recovery_screw_not_found");
  std::mt19937 rng(3);
  for (int n = 0; n < 500; ++n) {
    const nlohmann::json sample = test::schema_instance(schema, rng);
    auto parsed = parse_ops(sample.dump());
    ASSERT_TRUE(parsed) << parsed.error().str() << "\n" << sample.dump();
    for (const Operation& op : parsed->front().operations) {
      if (const auto* add = std::get_if<AddNode>(&op.op); add && add->agent) {
        EXPECT_TRUE(cell.find_agent(*add->agent)) << *add->agent;
      }
      if (const auto* model = std::get_if<AddAgentModel>(&op.op)) {
        EXPECT_TRUE(cell.find_node(model->task)) << model->task;
        EXPECT_TRUE(cell.find_agent(model->agent)) << model->agent;
      }
    }
  }
}

TEST(CellGrammar, TheAtvCellGivesAGrammarWhoseSamplesValidate) {
  auto loaded = io::load_cell(test::source_dir() / "examples/cells/atv.yaml");
  ASSERT_TRUE(loaded) << loaded.error().str();
  const model::Cell& cell = loaded->cell;
  // Some atomic task of the cell fails.
  const model::Node& task = cell.node(cell.atomic_tasks().at(cell.atomic_tasks().size() / 2));
  const model::Contingency c{.name = "part dropped", .category = model::Category::part, .failed = task.name};
  const Vocabulary v = vocabulary(cell, nullptr, c, "recovery_part_dropped");
  EXPECT_LE(v.agent_models.size(), 24u);
  const std::string grammar = gbnf_grammar(v);
  EXPECT_LT(grammar.size(), 200000u);
  sample_valid(grammar, cell, nullptr, c, 300, 13);
}

}  // namespace
