// A contingency detected while its failed task runs (the usual case in a cell), in every category: the running
// task is a failed attempt, redone, and an agent model a procedure gives it goes to the redo copy, whether the
// procedure comes from `mend instruct`, `mend propose` or a file given to `mend recover` (docs/contingency.md,
// "The state at detection").
#include "cli_support.hpp"
#include "run_support.hpp"

using namespace mend::test;

namespace {

struct Running {
  std::string category;
  std::string failed;
  std::string agent;  // the agent concerned, running the failed task at `at`
  std::string at;     // inside the failed task on the nominal plan
  std::string taker;  // who is handed the failed task
};

// One per category, each inside its failed task on the ATV line's nominal plan (977 s).
const std::vector<Running>& running_cases() {
  static const std::vector<Running> cases{{"agent", "C_insert_transmission", "arm_C1", "175", "tech_C"},
                                          {"task", "C_fasten_rear_axle", "tech_C", "187", "tech_X"},
                                          {"motion", "A_place_frame", "arm_A1", "27", "tech_A"},
                                          {"part", "K_place_seat", "arm_K1", "782", "tech_X"},
                                          {"misc", "J_fasten_wheel_fl", "arm_J1", "705", "arm_J2"}};
  return cases;
}

std::filesystem::path contingency_file(TempDir& dir, const Running& c) {
  return dir.file(c.category + ".yaml", "name: " + c.category + " fault\ncategory: " + c.category + "\nfailed: " +
                                            c.failed + "\nagent: " + c.agent + "\n");
}

bool has_redo_of(const nlohmann::json& redo, const std::string& task) {
  return std::ranges::any_of(redo, [&](const nlohmann::json& path) {
    const std::string p = path.get<std::string>();
    return p.ends_with("/redo-" + task) || p == "redo-" + task;
  });
}

}  // namespace

TEST(RecoverRunningTask, AnAgentModelForTheRunningFailedTaskGoesToItsRedoCopyInEveryCategory) {
  for (const auto& c : running_cases()) {
    SCOPED_TRACE(c.category);
    TempDir dir;
    const auto procedure = dir.file("p.py", "def recovery_handover():\n    toolset.add_agent_model(\"" + c.failed +
                                                "\", \"" + c.taker + "\", 12)\n");
    auto r = run_mend({"recover", example("atv.yaml"), "--at", c.at, "--contingency",
                       contingency_file(dir, c).string(), "--procedure", procedure.string(), "--time-limit", "1",
                       "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    MEND_ASSERT_JSON(j, parse_json(r));
    EXPECT_TRUE(has_redo_of(j.at("added").at("redo"), c.failed)) << j.at("added").dump(2);
    const auto notes = j.at("notes").dump();
    EXPECT_TRUE(contains(notes, "the agent model for " + c.failed + " goes to its redo copy redo-" + c.failed)) << notes;
  }
}

TEST(ProposeRunningTask, AnInstructionHandingOverTheRunningFailedTaskIsValidInEveryCategory) {
  for (const auto& c : running_cases()) {
    SCOPED_TRACE(c.category);
    TempDir dir;
    auto r = run_mend({"repo", "import", (source_dir() / "examples/repository/atv_part_engine_leak.py").string(),
                       "--repo", (dir.path / "mend.db").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    r = run_mend({"instruct", c.taker + " does the failed task instead (12 s).", example("atv.yaml"), "--at",
                       c.at, "--contingency", contingency_file(dir, c).string(), "--repo",
                       (dir.path / "mend.db").string(), "--time-limit", "1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    MEND_ASSERT_JSON(j, parse_json(r));
    ASSERT_EQ(j.at("candidates").size(), 1u) << j.dump(2);
    const auto& best = j["candidates"][0];
    EXPECT_EQ(best.at("valid"), true) << best.dump(2);
    EXPECT_TRUE(best.at("recovery").at("makespan").is_number()) << best.dump(2);
    EXPECT_GE(best.at("recovery").at("added").at("redo").size(), 1u) << best.dump(2);
  }
}

// The case-based generator adapts the seed repository's arm_C1 fault, detected while arm_C1 inserts the
// transmission: its agent model for the failed task is valid and re-planned.
TEST(ProposeRunningTask, TheCaseBasedAdaptationOfAnAgentFaultIsValidInsideTheFailedTask) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const auto contingency = dir.file("c.yaml", "name: arm_C1 stops\ncategory: agent\nfailed: C_insert_transmission\n"
                                              "agent: arm_C1\ndescription: the arm stops with a joint error\n");
  auto r = run_mend({"propose", example("atv.yaml"), "--at", "175", "--contingency", contingency.string(), "--repo",
                repo.string(), "--offline", "--time-limit", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  ASSERT_FALSE(j.at("candidates").empty()) << j.dump(2);
  const auto& best = j["candidates"][0];
  EXPECT_EQ(best.at("valid"), true) << best.dump(2);
  EXPECT_TRUE(contains(best.at("code").get<std::string>(), "add_agent_model(\"C_insert_transmission\"")) << best.dump(2);
  EXPECT_TRUE(best.at("recovery").at("makespan").is_number()) << best.dump(2);
}

// `mend propose --at` inside the failed task, in every category, from the seed repository: whatever the
// case-based generator adapts (agent models, re-attempts, steps under the failed task's parent) is valid there.
TEST(ProposeRunningTask, EveryCaseBasedCandidateIsValidInsideTheFailedTaskInEveryCategory) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  int offered = 0;
  for (const auto& c : running_cases()) {
    SCOPED_TRACE(c.category);
    auto r = run_mend({"propose", example("atv.yaml"), "--at", c.at, "--contingency", contingency_file(dir, c).string(), "--repo",
                  repo.string(), "--offline", "--time-limit", "1", "--json"});
    MEND_ASSERT_JSON(j, parse_json(r));
    // These contingencies carry no description or part: declining (exit 1, no candidate) is an answer too.
    ASSERT_EQ(r.exit_code, j.at("candidates").empty() ? 1 : 0) << r.out << r.err;
    offered += j["candidates"].empty() ? 0 : 1;
    for (const auto& candidate : j["candidates"]) {
      EXPECT_EQ(candidate.at("valid"), true) << candidate.dump(2);
      EXPECT_TRUE(candidate.at("recovery").at("makespan").is_number()) << candidate.dump(2);
    }
  }
  EXPECT_GE(offered, 3) << "categories with a candidate";
}
