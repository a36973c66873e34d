// The planner at the edges of its range: cells large enough to shrink the flexible bounds' window grid to
// one window, and plans that would end past the largest time mend reads back.
#include <mend/model/number.hpp>
#include <mend/schedule/bounds.hpp>
#include <mend/schedule/planner.hpp>

#include "schedule_fixtures.hpp"

using namespace mend;
using model::NodeKind;
using test::add_task;

namespace {

// Over about 41 700 task options the window grid of the flexible bounds is a single window; picking its
// one value divided by zero (SIGFPE, exit 136), as `mend show` and `mend schedule` did on such a chain.
TEST(ScheduleLimits, FlexibleBoundsOnALongChain) {
  model::Cell cell;
  const auto r1 = cell.add_agent({.name = "r1"});
  const auto root = cell.add_node("root", NodeKind::sequential, {});
  constexpr int tasks = 42'000;
  for (int i = 0; i < tasks; ++i) add_task(cell, "t" + std::to_string(i), root, {{r1, 1}});
  EXPECT_DOUBLE_EQ(schedule::lower_bounds(cell, {}).best, tasks);
}

// Times mend reads are within ±1e9 s: a plan that must end later is refused, not written for `check` to refuse.
TEST(ScheduleLimits, APlanEndingPastTheTimeRangeIsRefused) {
  model::Cell cell;
  const auto r1 = cell.add_agent({.name = "r1"});
  const auto root = cell.add_node("root", NodeKind::sequential, {});
  add_task(cell, "first", root, {{r1, 6e8}});
  add_task(cell, "second", root, {{r1, 6e8}});
  auto refused = schedule::plan(cell, {}, {.time_limit_s = 1});
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message.find("ends at 1200000000 s, beyond the largest time mend handles"),
            std::string::npos)
      << refused.error().message;
  EXPECT_EQ(refused.error().kind, model::ErrorKind::invalid);
  // Right at the limit it plans.
  cell.node(cell.node(root).children[1]).capabilities[0].duration = model::Duration::fixed(4e8);
  auto planned = test::plan_checked(cell, {}, {.time_limit_s = 1});
  EXPECT_DOUBLE_EQ(planned.schedule.makespan, 1e9);
}

}  // namespace
