// `mend show` through the built binary: the tree, the summary line and its JSON form.
#include "cli_support.hpp"

namespace {
using namespace mend::test;

TEST(CliShow, AtvExampleMatchesThePapersFigures) {
  RunResult r = run_mend({"show", "--summary", example("atv.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "148 nodes: 94 atomic, 54 internal (")) << r.out;
  EXPECT_TRUE(contains(r.out, "24 agents: 8 human, 15 robot, 1 mobile;")) << r.out;
  EXPECT_TRUE(contains(r.out, "17 parts; 12 stations + 1 contingency cell;")) << r.out;

  MEND_ASSERT_JSON(s, summary_of(example("atv.yaml")));
  EXPECT_EQ(s["nodes"], 148);
  EXPECT_EQ(s["atomic"], 94);
  EXPECT_EQ(s["internal"], 54);
  EXPECT_GT(s["sequential"].get<int>(), 0);  // all three composite kinds are used
  EXPECT_GT(s["parallel"].get<int>(), 0);
  EXPECT_GT(s["independent"].get<int>(), 0);
  EXPECT_EQ(s["agents"], 24);
  EXPECT_EQ(s["humans"], 8);
  EXPECT_EQ(s["robots"], 15);
  EXPECT_EQ(s["mobiles"], 1);
  EXPECT_EQ(s["parts"], 17);
  EXPECT_EQ(s["stations"], 13);
  EXPECT_EQ(s["contingency_stations"], 1);
  EXPECT_GT(s["multi_agent_tasks"].get<int>(), 5);  // a realistic mix: choices of agent, random durations
  EXPECT_GT(s["random_durations"].get<int>(), 5);
  EXPECT_GT(s["critical_path"].get<double>(), 0);
  EXPECT_LT(s["critical_path"].get<double>(), s["duration_sum"].get<double>());
}

TEST(CliShow, ToyTreeWithKindsAgentsAndDurations) {
  RunResult r = run_mend({"show", example("toy.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "bracket_assembly  (sequential, 4 children)\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n  fetch_parts  (parallel, 2 children)\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n    pick_bracket  [arm2 3 s, tech uniform(4, 6) s]\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n  bolt_bracket  (independent, 2 children)\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n    place_cover  [tech lognormal(10, 2) s]\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "bracket_cell: 11 nodes: 7 atomic, 4 internal (2 sequential, 1 parallel, 1 independent); "
                              "3 agents: 1 human, 2 robot, 0 mobile; 3 parts; 1 stations; duration sum 41 s"))
      << r.out;
  // 4 + 5 + (6 + 6: the bolts are independent, they cannot overlap) + 10 + 7
  EXPECT_TRUE(contains(r.out, "critical path 38 s")) << r.out;

  RunResult shallow = run_mend({"show", "--depth", "1", example("toy.yaml")});
  EXPECT_TRUE(contains(shallow.out, "\n  finish  (sequential, 2 children)\n")) << shallow.out;
  EXPECT_FALSE(contains(shallow.out, "pick_base")) << shallow.out;
}

TEST(CliShow, TaskStatesFromAStateFile) {
  TempDir tmp;
  auto state = tmp.file("state.yaml",
                        "now: 12\n"
                        "tasks:\n"
                        "  pick_base: {status: done, agent: arm1, start: 0, end: 4}\n"
                        "  pick_bracket: {status: done, agent: arm2, start: 0, end: 3}\n"
                        "  place_bracket: {status: running, agent: arm1, start: 10}\n"
                        "unavailable:\n"
                        "  - {agent: arm2, from: 10}\n");
  RunResult r = run_mend({"show", example("toy.yaml"), "--state", state.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "    pick_base  [arm1 4 s]  done by arm1, 0-4 s\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "  place_bracket  [arm1 5 s, arm2 6 s]  running on arm1 since 10 s\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "    inspect  [tech 7 s]  pending\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "state: now 12 s; 2 done, 1 running, 0 failed, 4 pending; arm2 away from 10 s, return "
                              "unknown\n"))
      << r.out;
  RunResult shown = run_mend({"show", "--json", example("toy.yaml"), "--state", state.string()});
  EXPECT_EQ(shown.exit_code, 0) << shown.err;
  MEND_ASSERT_JSON(j, parse_json(shown));
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_EQ(j["state"]["now"], 12);
  EXPECT_EQ(j["state"]["tasks"], "2 done, 1 running, 0 failed, 4 pending");
  const auto& pick_base = j["tree"]["children"][0]["children"][0];
  EXPECT_EQ(pick_base["id"], "pick_base") << j["tree"].dump();
  EXPECT_EQ(pick_base["status"], "done");

  auto bad = tmp.file("bad_state.yaml", "now: 3\ntasks:\n  no_such_task: {status: done}\n");
  RunResult refused = run_mend({"show", example("toy.yaml"), "--state", bad.string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_TRUE(contains(refused.err, "bad_state.yaml:3:")) << refused.err;
  EXPECT_TRUE(contains(refused.err, "unknown task 'no_such_task'")) << refused.err;
}

TEST(CliShow, JsonTree) {
  RunResult r = run_mend({"show", "--json", example("atv.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j["name"], "atv_line");
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_TRUE(j.at("diagnostics").is_array());
  EXPECT_TRUE(j.at("diagnostics").empty());
  EXPECT_EQ(j["tree"]["id"], "atv_line");
  EXPECT_EQ(j["agents"].size(), 24u);
  // The tree nests every one of the 148 nodes under the root, each with its path.
  std::size_t nodes = 0;
  int atomic = 0;
  std::vector<const nlohmann::json*> stack{&j["tree"]};
  while (!stack.empty()) {
    const auto& n = *stack.back();
    stack.pop_back();
    ++nodes;
    EXPECT_TRUE(n["path"] == "atv_line" || n["path"].get<std::string>().starts_with("atv_line/")) << n.dump();
    if (n["kind"] == "atomic") {
      ++atomic;
      EXPECT_FALSE(n["capable"].empty()) << n.dump();
    } else {
      for (const auto& c : n.at("children")) stack.push_back(&c);
    }
  }
  EXPECT_EQ(nodes, 148u);
  EXPECT_EQ(atomic, 94);
}

TEST(CliShow, SharedCellsCounts) {
  MEND_REQUIRE_LOCKHEED();
  // the authors' ATV: 148 nodes, 94 tasks, 42/6/6 internal, 26 agent ids; 870 s of work, of which the 6 s of
  // stationI_fasten_wheel44 are read as 0 s in the compatibility reading
  MEND_ASSERT_JSON(atv, summary_of(shared("atv_paper/problem_description_ATV.yaml"), {"--compat", "authors"}));
  EXPECT_EQ(atv["nodes"], 148);
  EXPECT_EQ(atv["atomic"], 94);
  EXPECT_EQ(atv["sequential"], 42);
  EXPECT_EQ(atv["parallel"], 6);
  EXPECT_EQ(atv["independent"], 6);
  EXPECT_EQ(atv["agents"], 26);
  EXPECT_DOUBLE_EQ(atv["duration_sum"].get<double>(), 864.0);
  EXPECT_DOUBLE_EQ(atv["critical_path"].get<double>(), 705.0);  // the README's precedence-only figure
  MEND_ASSERT_JSON(study, summary_of(shared("atv_case_study/current_problem_description_ATV.yaml"), {"--compat", "authors"}));
  EXPECT_EQ(study["nodes"], 163);
  EXPECT_EQ(study["atomic"], 102);
  MEND_ASSERT_JSON(toy, summary_of(shared("toy/problem_description_toy.yaml")));
  EXPECT_EQ(toy["atomic"], 6);
  EXPECT_EQ(toy["agents"], 3);
  EXPECT_DOUBLE_EQ(toy["duration_sum"].get<double>(), 84.0);
  MEND_ASSERT_JSON(other, summary_of(shared("another_atv/problem_description_toy.yaml")));
  EXPECT_EQ(other["atomic"], 99);
  EXPECT_EQ(other["multi_agent_tasks"], 99);  // every task: r1, r2 or H1
}

TEST(CliShow, RefusesAnInvalidCellAndPointsToValidate) {
  MEND_REQUIRE_LOCKHEED();
  RunResult r = run_mend({"show", shared("atv_paper/problem_description_ATV.yaml")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(contains(r.err, "'stationC_suspension_assembly' is used twice")) << r.err;
  RunResult compat = run_mend({"show", "-s", shared("atv_paper/problem_description_ATV.yaml"), "--compat", "authors"});
  EXPECT_EQ(compat.exit_code, 0);
  EXPECT_TRUE(contains(compat.err, "7 warnings while reading (`mend validate` lists them)")) << compat.err;
  // In JSON the same 7 warnings are the object's diagnostics.
  RunResult compat_json =
      run_mend({"--compat", "authors", "show", "--json", "-s", shared("atv_paper/problem_description_ATV.yaml")});
  EXPECT_EQ(compat_json.exit_code, 0);
  MEND_ASSERT_JSON(j, parse_json(compat_json));
  EXPECT_EQ(j.at("diagnostics").size(), 7u);
  EXPECT_EQ(j.at("diagnostics").at(0).at("severity"), "warning");
  EXPECT_EQ(run_mend({"show", example("toy.yaml"), example("atv.yaml")}).exit_code, 2);  // one cell at a time
}

}  // namespace
