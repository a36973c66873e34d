// mend schedule / check / export-model end to end on the authors' files and on inline cells.
#include "cli_support.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/products.hpp>

#include <fstream>
#include <sstream>

using namespace mend::test;

namespace {

std::string lockheed(const std::string& rel) { return (mend::test::lockheed_dir() / rel).string(); }


}  // namespace

TEST(ScheduleCli, ToyIsOptimalAndEveryOutputPassesTheChecker) {
  MEND_REQUIRE_LOCKHEED();
  mend::test::TempDir dir;
  const auto cell = lockheed("toy/problem_description_toy.yaml");
  const auto json = (dir.path / "s.json").string(), csv = (dir.path / "s.csv").string(),
             yaml = (dir.path / "s.yaml").string(), html = (dir.path / "g.html").string();
  auto r = run_mend({"schedule", cell, "-o", json, "--csv", csv, "--allocation", yaml, "--gantt", html,
                     "--time-limit", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("status optimal (meets the lower bound): makespan 84 s, lower bound 84 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("checker: feasible"), std::string::npos) << r.out;
  for (const auto& file : {json, csv, yaml}) {
    auto c = run_mend({"check", cell, file});
    EXPECT_EQ(c.exit_code, 0) << file << "\n" << c.out << c.err;
    EXPECT_NE(c.out.find("makespan 84 s"), std::string::npos) << c.out;
  }
  const auto page = read_text(html);
  EXPECT_NE(page.find("<svg"), std::string::npos);
  EXPECT_NE(page.find("makespan 84 s, bound 84 s, gap 0 %, optimal"), std::string::npos);
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/2000/svg"));  // nothing fetched from the net
}

TEST(ScheduleCli, JsonOnStandardOutput) {
  MEND_REQUIRE_LOCKHEED();
  auto r = run_mend({"schedule", lockheed("toy/problem_description_toy.yaml"), "--json", "--time-limit", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("format"), "mend-schedule");
  EXPECT_EQ(j.at("makespan"), 84);
  EXPECT_EQ(j.at("status"), "optimal");
  EXPECT_EQ(j.at("ok"), true);
  EXPECT_EQ(j.at("exit_code"), 0);
  EXPECT_EQ(j.at("facts").at("interrupted"), 0);
  EXPECT_TRUE(j.at("diagnostics").empty());  // the checker found nothing
  EXPECT_EQ(j.at("assignments").size(), 6u);
  // What --json prints is a schedule file mend reads back (its extra fields are ignored).
  TempDir dir;
  auto file = dir.file("s.json", r.out);
  auto checked = run_mend({"check", lockheed("toy/problem_description_toy.yaml"), file.string(), "--json"});
  EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;
  MEND_ASSERT_JSON(c, parse_json(checked));
  EXPECT_EQ(c.at("format"), "mend-json");
  EXPECT_EQ(c.at("makespan"), 84);
}

TEST(ScheduleCli, ChecksTheAuthorsAllocations) {
  MEND_REQUIRE_LOCKHEED();
  struct Case {
    std::string cell, schedule, makespan;
  };
  const Case cases[] = {
      {"toy/problem_description_toy.yaml", "toy/task_allocation.yaml", "makespan 84 s"},
      {"atv_paper/problem_description_ATV.yaml", "atv_paper/initial_task_allocation.yaml", "makespan 800 s"},
      {"atv_case_study/current_problem_description_ATV.yaml", "atv_case_study/current_task_allocation.yaml",
       "makespan 892 s"},
  };
  for (const auto& c : cases) {
    auto r = run_mend({"--compat", "authors", "check", lockheed(c.cell), lockheed(c.schedule)});
    EXPECT_EQ(r.exit_code, 0) << c.schedule << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(c.makespan + " on"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("feasible (HTN order"), std::string::npos) << r.out;
  }
}

TEST(ScheduleCli, CatchesABrokenAllocation) {
  MEND_REQUIRE_LOCKHEED();
  mend::test::TempDir dir;
  // The toy schedule with a1 moved 1 s earlier: it now overlaps a3 under the other child of sub_task_1.
  auto text = read_text(lockheed("toy/task_allocation.yaml"));
  auto at = text.find("  start: 4\n  end: 10");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 19, "  start: 3\n  end: 9");
  auto bad = dir.file("bad.yaml", text);
  auto r = run_mend({"check", lockheed("toy/problem_description_toy.yaml"), bad.string(), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("ok"), false);
  EXPECT_EQ(j.at("exit_code"), 1);
  EXPECT_EQ(j.at("format"), "authors-yaml");
  bool overlap = false;
  for (const auto& d : j.at("diagnostics"))
    if (d.at("code") == "independent-overlap") {
      overlap = true;
      EXPECT_TRUE(contains(d.dump(), "toy_prob/sub_task_1/sub_task_2/a1")) << d;
    }
  EXPECT_TRUE(overlap) << j.dump(2);
}

TEST(ScheduleCli, PlansFromAStateAndListsBlockedTasks) {
  MEND_REQUIRE_LOCKHEED();
  mend::test::TempDir dir;
  // a3 done, a1 running; H leaves for good at 10 s: a5 and a6 (H only) are blocked.
  auto state = dir.file("state.yaml",
                        "now: 5\n"
                        "tasks:\n"
                        "  a3: {status: done, agent: r2, start: 0, end: 4}\n"
                        "  a1: {status: running, agent: r1, start: 4}\n"
                        "unavailable:\n"
                        "  - {agent: H, from: 0}\n");
  const auto json = (dir.path / "s.json").string();
  const auto cell = lockheed("toy/problem_description_toy.yaml");
  auto r = run_mend({"schedule", cell, "--state", state.string(), "-o", json, "--time-limit", "5"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // not every task can be planned
  EXPECT_NE(r.out.find("blocked (2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("toy_prob/sub_task_4/a5: every capable agent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("planned from now = 5 s"), std::string::npos) << r.out;
  auto c = run_mend({"check", cell, json, "--state", state.string()});
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("2 blocked"), std::string::npos) << c.out;
}

TEST(ScheduleCli, ReportsABadStateAtItsLine) {
  MEND_REQUIRE_LOCKHEED();
  mend::test::TempDir dir;
  auto state = dir.file("bad.yaml", "now: 5\ntasks:\n  a9: {status: done, agent: r1, start: 0, end: 1}\n");
  auto r = run_mend({"schedule", lockheed("toy/problem_description_toy.yaml"), "--state", state.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("bad.yaml:3:3: error: unknown task 'a9'"), std::string::npos) << r.err;
}

TEST(ScheduleCli, ExportsMiniZincAndLp) {
  MEND_REQUIRE_LOCKHEED();
  const auto cell = lockheed("toy/problem_description_toy.yaml");
  auto mzn = run_mend({"export-model", cell, "--format", "minizinc"});
  ASSERT_EQ(mzn.exit_code, 0) << mzn.err;
  EXPECT_NE(mzn.out.find("solve"), std::string::npos);
  EXPECT_NE(mzn.out.find("% 2: independent toy_prob/sub_task_1"), std::string::npos) << mzn.out;
  // Per agent the tasks it can do; the redundant cumulatives; the task children of the independent node
  // sub_task_3 on one unit resource; the complete search with restarts.
  EXPECT_TRUE(contains(mzn.out, "array[1..m] of set of int: capable = [{1}, {2, 3, 4}, {5, 6}];")) << mzn.out;
  EXPECT_TRUE(contains(mzn.out, "constraint cumulative(s, d, [1 | t in 1..n], m);"));
  EXPECT_TRUE(contains(mzn.out, "[1 | t in 1..4], 2);  % robots"));
  EXPECT_TRUE(contains(mzn.out, "constraint cumulative([s[2], s[3], s[4]], [d[2], d[3], d[4]], [1 | i in 1..3], 1);"));
  EXPECT_TRUE(contains(mzn.out, "constraint E[4] - S[4] >= 0 + max([d[2]]) + max([d[3]]) + max([d[4]]);"));
  EXPECT_TRUE(contains(mzn.out, ":: restart_luby(100)"));
  EXPECT_FALSE(contains(mzn.out, "e[2] <= s[3] \\/")) << "task children of one independent node need no pairwise disjunction";
  auto lp = run_mend({"export-model", cell, "--format", "lp"});
  ASSERT_EQ(lp.exit_code, 0) << lp.err;
  EXPECT_NE(lp.out.find("Minimize\n obj: C"), std::string::npos);
  EXPECT_NE(lp.out.find("Binary"), std::string::npos);
  auto bad = run_mend({"export-model", cell, "--format", "ampl"});
  EXPECT_EQ(bad.exit_code, 2);
  // Without --format the output's suffix decides.
  TempDir dir;
  const auto lp_file = (dir.path / "model.lp").string();
  auto by_suffix = run_mend({"export-model", cell, "-o", lp_file});
  ASSERT_EQ(by_suffix.exit_code, 0) << by_suffix.err;
  EXPECT_TRUE(read_text(lp_file).starts_with(lp.out.substr(0, 40))) << read_text(lp_file).substr(0, 200);
  EXPECT_TRUE(contains(by_suffix.err, "(lp, 6 tasks, 3 agents)")) << by_suffix.err;
}

TEST(ScheduleCli, TheOutputFormatIsNamedOrTakenFromTheSuffix) {
  MEND_REQUIRE_LOCKHEED();
  TempDir dir;
  const auto cell = lockheed("toy/problem_description_toy.yaml");
  const auto csv = (dir.path / "plan.csv").string(), html = (dir.path / "plan.html").string(),
             yaml = (dir.path / "plan.yaml").string(), named = (dir.path / "plan.out").string();
  for (const auto& out : {csv, html, yaml}) {
    auto r = run_mend({"schedule", cell, "-o", out, "--time-limit", "5"});
    ASSERT_EQ(r.exit_code, 0) << out << "\n" << r.err;
  }
  EXPECT_TRUE(read_text(csv).starts_with("task,path,agent,start,end")) << read_text(csv).substr(0, 100);
  EXPECT_TRUE(contains(read_text(html), "<svg"));
  EXPECT_TRUE(read_text(yaml).starts_with("- task_id: ")) << read_text(yaml).substr(0, 100);
  auto r = run_mend({"schedule", cell, "-o", named, "--format", "csv", "--time-limit", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(named), read_text(csv));
  // Every format written is one mend reads back: the checker accepts each.
  for (const auto& out : {csv, yaml}) EXPECT_EQ(run_mend({"check", cell, out}).exit_code, 0) << out;
  EXPECT_EQ(run_mend({"schedule", cell, "-o", named, "--format", "pdf"}).exit_code, 2);
}

// --robust: the technician is faster on average but erratic, the arm slower but steady; the plan on means
// gives the first task to the technician, the robust choice to the arm, and says why in numbers. The chosen
// schedule is timed on the cell's mean durations and passes the checker.
TEST(ScheduleCli, RobustChoosesTheSteadyAgentForAnErraticTask) {
  TempDir dir;
  const auto cell = dir.file("erratic.yaml", R"(mend: 1
name: erratic
agents:
  - {id: tech, kind: human}
  - {id: arm, kind: robot}
htn:
  id: job
  type: sequential
  children:
    - {id: fit, type: atomic, agents: {tech: {dist: normal, mean: 10, stddev: 8}, arm: 12}}
    - {id: fasten, type: atomic, agents: {arm: 5}}
)");
  auto nominal = run_mend({"schedule", cell.string(), "--json", "--time-limit", "1"});
  ASSERT_EQ(nominal.exit_code, 0) << nominal.err;
  MEND_ASSERT_JSON(n, parse_json(nominal));
  EXPECT_EQ(n.at("makespan"), 15);
  auto r = run_mend({"schedule", cell.string(), "--robust", "500", "--json", "--time-limit", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("makespan"), 17) << "the arm's 12 s, then 5 s";
  EXPECT_EQ(j.at("ok"), true) << "the checker passes the chosen schedule";
  const auto& robust = j.at("robust");
  EXPECT_EQ(robust.at("samples"), 500);
  EXPECT_EQ(robust.at("nominal").at("makespan"), 15);
  EXPECT_EQ(robust.at("chosen").at("p90"), 17) << robust.dump();
  EXPECT_GT(robust.at("nominal").at("p90").get<double>(), 22) << "about 10 + 1.28 x 8, then 5";
  for (const auto& a : j.at("assignments")) {
    if (a.at("task") == "fit") {
      EXPECT_EQ(a.at("agent"), "arm");
    }
  }
  auto text = run_mend({"schedule", cell.string(), "--robust", "500", "--time-limit", "1"});
  EXPECT_TRUE(text.out.find("chosen (planned on mean + ") != std::string::npos) << text.out;
}

TEST(ScheduleCli, SaysWhenPropagationProvesTheSchedule) {
  // The two-product flexible cell: the other bounds (the assignment load too) stop at 541 s, propagation refutes
  // everything below 551 s.
  mend::test::TempDir dir;
  const auto product = mend::schedule::generate_flexible_cell({.tasks = 40, .seed = 1});
  const auto file = (dir.path / "flexible.yaml").string();
  std::ofstream(file) << mend::io::write_native(*mend::schedule::replicate_products(product, 2), mend::io::Syntax::yaml).value();
  const auto json = (dir.path / "s.json").string();
  auto r = run_mend({"schedule", file, "-o", json, "--time-limit", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("status optimal (proven by propagation: it refutes every shorter makespan): makespan 551 s, "
                       "lower bound 551 s"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("one machine 541 s, assignment load 541 s, propagation 551 s"), std::string::npos) << r.out;
  EXPECT_NE(read_text(json).find("\"bound_propagation\": 551.0"), std::string::npos);
}
