// The seed set (examples/repository/): the project's own approved procedures for its example cells. Each
// must validate against its cell without errors or warnings, name a contingency whose failed node, agent and
// part are the cell's, and the set must cover every category at least twice.
#include "repository_fixtures.hpp"

#include <mend/repository/files.hpp>

#include <map>
#include <set>

using namespace mend;
using namespace mend::test;
using namespace mend::test::repo;

TEST(RepositorySeed, EveryProcedureIsValidOnItsCell) {
  const std::map<std::string, model::Cell> cells{{"atv_line", example_cell("cells/atv.yaml")},
                                                 {"screw_cell", example_cell("procedures/screw_cell.yaml")}};
  std::map<model::Category, int> per_category;
  std::set<std::string> names;
  int procedures = 0;
  for (const auto& e : std::filesystem::directory_iterator(source_dir() / "examples/repository")) {
    if (e.path().extension() != ".py") continue;
    auto read = repository::read_procedure_file(e.path().string());
    ASSERT_TRUE(read) << read.error().str();
    ASSERT_EQ(read->size(), 1u) << e.path();
    const auto& fp = read->front();
    const auto& c = fp.procedure.contingency;
    EXPECT_EQ(fp.source, repository::Source::seed) << e.path();
    ASSERT_TRUE(cells.contains(fp.cell)) << e.path() << ": cell '" << fp.cell << "'";
    const model::Cell& cell = cells.at(fp.cell);
    const auto found = procedure::validate(fp.procedure, cell, nullptr);
    EXPECT_EQ(found.items.size(), 0u) << e.path() << "\n" << found.str();
    ASSERT_TRUE(c.category) << e.path();
    EXPECT_FALSE(c.name.empty()) << e.path();
    EXPECT_FALSE(c.description.empty()) << e.path();
    EXPECT_TRUE(cell.find_node(c.failed)) << e.path() << ": failed node '" << c.failed << "'";
    EXPECT_TRUE(c.agent.empty() || cell.find_agent(c.agent)) << e.path() << ": agent '" << c.agent << "'";
    EXPECT_TRUE(c.part.empty() || cell.find_part(c.part)) << e.path() << ": part '" << c.part << "'";
    EXPECT_TRUE(names.insert(fp.procedure.name).second) << "two seeds named " << fp.procedure.name;
    ++per_category[*c.category];
    ++procedures;
  }
  EXPECT_GE(procedures, 9);
  for (auto category : {model::Category::agent, model::Category::task, model::Category::motion, model::Category::part,
                        model::Category::misc})
    EXPECT_GE(per_category[category], 2) << model::to_string(category);
  std::cout << "seed set: " << procedures << " procedures";
  for (const auto& [category, n] : per_category) std::cout << ", " << model::to_string(category) << " " << n;
  std::cout << "\n";
}
