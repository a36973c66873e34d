// The seeded cell generator used by the benchmark: exact task counts, reproducible, valid input
// for the planner (every schedule passes the checker).
#include <mend/schedule/generate.hpp>

#include "schedule_fixtures.hpp"

using namespace mend;

namespace {

TEST(ScheduleGenerate, SameSeedSameCellWithTheRequestedSize) {
  const schedule::GenerateOptions options{.tasks = 250, .agents = 7, .max_capable = 3, .seed = 42};
  const auto a = schedule::generate_cell(options);
  const auto b = schedule::generate_cell(options);
  ASSERT_EQ(a.atomic_tasks().size(), 250u);
  EXPECT_EQ(a.agents.size(), 7u);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].name, b.nodes[i].name);
    EXPECT_EQ(a.nodes[i].kind, b.nodes[i].kind);
    EXPECT_EQ(a.nodes[i].children, b.nodes[i].children);
    ASSERT_EQ(a.nodes[i].capabilities.size(), b.nodes[i].capabilities.size());
    for (std::size_t c = 0; c < a.nodes[i].capabilities.size(); ++c)
      EXPECT_EQ(a.nodes[i].capabilities[c].duration, b.nodes[i].capabilities[c].duration);
  }
  const auto other = schedule::generate_cell({.tasks = 250, .agents = 7, .max_capable = 3, .seed = 43});
  bool differs = other.nodes.size() != a.nodes.size();
  for (std::size_t i = 0; !differs && i < a.nodes.size(); ++i) differs = a.nodes[i].kind != other.nodes[i].kind;
  EXPECT_TRUE(differs);
  for (const auto task : a.atomic_tasks()) {
    const auto& caps = a.node(task).capabilities;
    EXPECT_GE(caps.size(), 1u);
    EXPECT_LE(caps.size(), 3u);
  }
  const auto result = test::plan_checked(a, {}, {.time_limit_s = 0.2});
  EXPECT_EQ(result.schedule.assignments.size(), 250u);
}

}  // namespace
