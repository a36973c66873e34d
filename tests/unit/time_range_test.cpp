// The range of times (model/number.hpp) and where it is enforced: every reader refuses NaN, infinity and
// values beyond it with a located message, the planner and the model export refuse what other callers
// build, and the planner's arithmetic stays exact at the edge of the range (run under UBSan by
// `make test-asan`, where a signed overflow aborts the test).
#include <mend/export/model_export.hpp>
#include <mend/io/cell_io.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/schedule/bounds.hpp>

#include "schedule_fixtures.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

using namespace mend;
using model::AgentId;
using model::NodeKind;
using test::add_task;

namespace {

bool has_code(const model::Diagnostics& diagnostics, const std::string& code) {
  for (const auto& d : diagnostics.items)
    if (d.code == code) return true;
  return false;
}

// A one-task cell file whose duration for r1 is written as `duration` (YAML).
std::string cell_with_duration(const std::string& duration) {
  return "mend: 1\nname: range\nagents:\n  - {id: r1, kind: robot}\n  - {id: r2, kind: robot}\n"
         "htn:\n  id: root\n  type: parallel\n  children:\n"
         "    - {id: a, type: atomic, agents: {r1: " + duration + "}}\n"
         "    - {id: b, type: atomic, agents: {r2: 3}}\n";
}

model::Cell two_agent_cell(double a, double b) {
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::parallel, {});
  add_task(cell, "a", root, {{r1, a}});
  add_task(cell, "b", root, {{r2, b}});
  return cell;
}

}  // namespace

TEST(TimeRange, AcceptsTheRangeAndRefusesEverythingElse) {
  EXPECT_FALSE(model::time_range_problem(0));
  EXPECT_FALSE(model::time_range_problem(model::max_time_s));
  EXPECT_FALSE(model::time_range_problem(-model::max_time_s));
  for (double bad : {1e308, 1e29, 1e19, 1e18, model::max_time_s * (1 + 1e-15), -1e300,
                     std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()})
    EXPECT_TRUE(model::time_range_problem(bad)) << bad;
  EXPECT_EQ(*model::time_range_problem(std::nan("")), "not a number");
}

TEST(NumberFormat, PeopleSeeAtMostFifteenDigits) {
  EXPECT_EQ(model::format_number(870), "870");
  EXPECT_EQ(model::format_number(2.5), "2.5");
  EXPECT_EQ(model::format_number(0), "0");
  EXPECT_EQ(model::format_number(-0.0), "0");
  EXPECT_EQ(model::format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(model::format_number(999999999.999), "999999999.999");
  EXPECT_EQ(model::format_number(1e29), "1e+29");
  EXPECT_EQ(model::format_number(-std::numeric_limits<double>::max()), "-1.79769313486232e+308");
  EXPECT_EQ(model::format_number(std::nan("")), "nan");
  EXPECT_EQ(model::format_number(100.0 / 3, 2), "33.33");
  EXPECT_EQ(model::format_number(0.0004, 3), "0");
  EXPECT_EQ(model::format_number(12.04, 1), "12");
}

TEST(NumberFormat, FilesGetTextThatReadsBackExactly) {
  for (double v : {0.1 + 0.2, 1.0 / 3, 1e6, 123456789.123, 5e-324, 1e300, -2.5, 1e9, 0.001})
    EXPECT_EQ(std::strtod(model::exact_number(v).c_str(), nullptr), v) << model::exact_number(v);
  EXPECT_EQ(model::exact_number(1e6), "1000000");
  EXPECT_EQ(model::exact_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(model::exact_number(1e300), "1e+300");
}

TEST(TimeRange, CellDurationsOutsideTheRangeAreUnreadableInEveryForm) {
  test::TempDir dir;
  // The issue's reproductions, the YAML special floats, and the distribution fields.
  for (const std::string duration : {"1e308", "1e29", "1e18", ".inf", "-.inf", ".nan", "{dist: uniform, low: 1, high: 1e300}",
                                     "{dist: normal, mean: .inf, stddev: 1}", "{dist: det, mean: 1e10}"}) {
    auto loaded = io::check_cell(dir.file("cell.yaml", cell_with_duration(duration)));
    ASSERT_FALSE(loaded.has_value()) << duration;
    EXPECT_EQ(loaded.error().kind, model::ErrorKind::unreadable) << duration;
    const std::string text = loaded.error().str();
    EXPECT_NE(text.find("cell.yaml:10:"), std::string::npos) << duration << ": " << text;
    EXPECT_TRUE(has_code(loaded.error().details, "time-out-of-range") || has_code(loaded.error().details, "wrong-type"))
        << text;
  }
  auto ok = io::check_cell(dir.file("cell.yaml", cell_with_duration("1e9")));
  ASSERT_TRUE(ok.has_value()) << ok.error().str();
  EXPECT_FALSE(ok->diagnostics.has_errors()) << ok->diagnostics.str();
  // The same in JSON, where the mark is the document path.
  auto json = io::check_cell(dir.file(
      "cell.json", R"({"mend": 1, "agents": [{"id": "r1"}], "htn": {"id": "a", "type": "atomic", "agents": {"r1": 1e29}}})"));
  ASSERT_FALSE(json.has_value());
  EXPECT_EQ(json.error().kind, model::ErrorKind::unreadable);
  EXPECT_TRUE(has_code(json.error().details, "time-out-of-range")) << json.error().str();
}

TEST(TimeRange, StateTimesOutsideTheRangeAreRefusedAtTheirLine) {
  const model::Cell cell = two_agent_cell(4, 3);
  for (const std::string text : {"now: 1e19\n", "now: .inf\n", "now: .nan\n",
                                 "now: 5\nunavailable:\n  - {agent: r1, from: 1, until: 1e300}\n",
                                 "now: 5\ntasks:\n  a: {status: done, agent: r1, start: 0, end: 1e30}\n"}) {
    auto state = io::parse_state(text, io::Syntax::yaml, cell, "s.yaml");
    ASSERT_FALSE(state.has_value()) << text;
    const std::string all = state.error().str();
    EXPECT_NE(all.find("s.yaml:"), std::string::npos) << all;
    EXPECT_TRUE(has_code(state.error().details, "time-out-of-range") || has_code(state.error().details, "bad-time"))
        << all;
    // One class for every value that is not a usable time: NaN and infinity like 1e19.
    EXPECT_EQ(state.error().kind, model::ErrorKind::invalid) << text;
  }
}

TEST(TimeRange, ScheduleFileTimesOutsideTheRangeAreRefused) {
  const model::Cell cell = two_agent_cell(4, 3);
  auto csv = io::parse_schedule("task,path,agent,start,end,duration,origin,reason\na,root/a,r1,0,1e300,,pending,\n",
                                "s.csv", cell);
  ASSERT_FALSE(csv.has_value());
  EXPECT_TRUE(has_code(csv.error().details, "time-out-of-range")) << csv.error().str();
  auto json = io::parse_schedule(R"({"assignments": [{"task": "a", "agent": "r1", "start": -1e20, "end": 4}]})",
                                 "s.json", cell);
  ASSERT_FALSE(json.has_value());
  EXPECT_TRUE(has_code(json.error().details, "time-out-of-range")) << json.error().str();
}

TEST(TimeRange, ThePlannerRefusesCellsBuiltOutsideTheRange) {
  // {1e18, 3}: once ticks overflowed and the plan claimed "optimal, makespan 2.5 s".
  for (double huge : {1e18, 1e29, 1e308, std::numeric_limits<double>::infinity()}) {
    const model::Cell cell = two_agent_cell(huge, 3);
    auto result = schedule::plan(cell, {}, {.time_limit_s = 0.1});
    ASSERT_FALSE(result.has_value()) << huge;
    EXPECT_TRUE(has_code(result.error().details, "time-out-of-range")) << result.error().str();
    EXPECT_NE(result.error().str().find("root/a"), std::string::npos) << result.error().str();
    const auto bounds = schedule::lower_bounds(cell, {});
    EXPECT_EQ(bounds.best, 0);  // no bound from a problem that cannot be compiled
  }
  model::ExecutionState late;
  late.now = 1e19;
  EXPECT_FALSE(schedule::plan(two_agent_cell(4, 3), late, {.time_limit_s = 0.1}).has_value());
}

TEST(TimeRange, ThePlannersSumsStayExactAtTheEdgeOfTheRange) {
  // 200 tasks of almost the largest duration on a 1 ms clock: each is about 1e12 ticks, their sums 2e14;
  // every bound is exact and no sum overflows (UBSan aborts the sanitizer build if one does). The clock
  // keeps the last millisecond: large values are not rounded to whole seconds. A plan ending there could not
  // be read back (times are within 1e9 s), so the planner refuses it, from the bound, before searching.
  model::Cell cell;
  const AgentId r1 = cell.add_agent({.name = "r1"});
  const AgentId r2 = cell.add_agent({.name = "r2"});
  const auto root = cell.add_node("root", NodeKind::independent, {});
  const double longest = model::max_time_s - 0.001;
  for (int i = 0; i < 200; ++i) add_task(cell, "t" + std::to_string(i), root, {{r1, longest}, {r2, longest}});
  const auto bounds = schedule::lower_bounds(cell, {});
  EXPECT_DOUBLE_EQ(bounds.critical_path, 200 * longest);  // independent: the children's work adds up
  EXPECT_DOUBLE_EQ(bounds.best, 200 * longest);
  auto refused = schedule::plan(cell, {}, {.time_limit_s = 1});
  ASSERT_FALSE(refused.has_value());
  EXPECT_TRUE(has_code(refused.error().details, "schedule-out-of-range")) << refused.error().str();
}

TEST(TimeRange, LargeTimesKeepTheirFractionOnThePlannersClock) {
  // Once a relative tolerance took 600000.5 s for whole seconds and planned 600001 s.
  const auto result = test::plan_checked(two_agent_cell(600000.5, 3));
  EXPECT_EQ(result.schedule.makespan, 600000.5);
  EXPECT_EQ(result.schedule.lower_bound, 600000.5);
}

TEST(TimeRange, AHorizonBeyondThePlannersClockIsRefusedNotWrapped) {
  // Valid values, but a clock so fine that their sum cannot be counted in 64 bits.
  const model::Cell cell = two_agent_cell(model::max_time_s, model::max_time_s);
  auto result = schedule::plan(cell, {}, {.time_limit_s = 0.1, .resolution_s = 1e-12});
  ASSERT_FALSE(result.has_value());
  EXPECT_TRUE(has_code(result.error().details, "horizon-too-long")) << result.error().str();
}

TEST(TimeRange, TheModelExportRefusesDurationsOutsideTheRange) {
  for (auto format : {exporter::ModelFormat::minizinc, exporter::ModelFormat::lp}) {
    auto exported = exporter::export_model(two_agent_cell(1e18, 3), format);
    ASSERT_FALSE(exported.has_value());
    EXPECT_TRUE(has_code(exported.error().details, "time-out-of-range")) << exported.error().str();
  }
  // At the edge of the range the numbers are written exactly: no "inf", no wrapped integer.
  auto lp = exporter::export_model(two_agent_cell(model::max_time_s, 0.5), exporter::ModelFormat::lp);
  ASSERT_TRUE(lp.has_value()) << lp.error().str();
  EXPECT_EQ(lp->text.find("inf"), std::string::npos);
  EXPECT_NE(lp->text.find("big M = 1000000000.5\n"), std::string::npos) << lp->text;
  EXPECT_NE(lp->text.find(" 0 <= s1 <= 1000000000.5\n"), std::string::npos) << lp->text;
  auto mzn = exporter::export_model(two_agent_cell(model::max_time_s, 0.5), exporter::ModelFormat::minizinc);
  ASSERT_TRUE(mzn.has_value()) << mzn.error().str();
  EXPECT_NE(mzn->text.find("int: horizon = 10000000005;"), std::string::npos) << mzn->text;
  EXPECT_EQ(mzn->text.find("-9223372036854775808"), std::string::npos);
}
