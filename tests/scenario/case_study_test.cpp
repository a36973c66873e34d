// Golden scenario: the paper's case study on the authors' ATV cell (atv_paper), an engine leak seen while
// the upper cover is being fastened at station G, handled by `mend recover` end to end with the paper's own
// handling tasks (revert to normal operation, notify the monitor). Expected figures are the ones mend derives
// (docs/contingency.md explains how they differ from the paper's counts).
#include "test_support.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace {

using mend::test::run_mend;

std::vector<std::string> last_segments(const nlohmann::json& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    const std::string s = p.get<std::string>();
    out.push_back(s.substr(s.rfind('/') + 1));
  }
  return out;
}

nlohmann::json recover_case_study(double at) {
  const auto dir = mend::test::lockheed_dir() / "atv_paper";
  const auto scenario = mend::test::source_dir() / "examples/scenarios/atv_paper_engine_leak";
  auto r = run_mend({"--compat", "authors", "recover", (dir / "problem_description_ATV.yaml").string(), "--at",
                     std::to_string(at), "--nominal", (dir / "initial_task_allocation.yaml").string(), "--rules",
                     (scenario / "rules.yaml").string(), "--contingency", (scenario / "contingency.yaml").string(),
                     "--procedure", (scenario / "procedure.py").string(), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST(CaseStudy, EngineLeakDuringUpperCoverFasteningOnTheAuthorsCell) {
  MEND_REQUIRE_LOCKHEED();
  // At 677 s the authors' 800 s schedule has picked and inserted the cover and driven three of four screws.
  const auto j = recover_case_study(677);
  EXPECT_TRUE(j["ok"].get<bool>()) << j.at("diagnostics").dump();
  EXPECT_EQ(j["nominal_makespan"], 800);
  EXPECT_EQ(j["makespan"], 922);  // +15.3 %
  EXPECT_EQ(j["status"], "optimal");
  // The paper's five undo tasks: the trip to the contingency cell, three unscrews, the cover's removal.
  EXPECT_EQ(last_segments(j["added"]["undo"]),
            (std::vector<std::string>{"undo-transfer_to_contingency_cell", "undo-stationG_unfasten_upper_cover3",
                                      "undo-stationG_unfasten_upper_cover2", "undo-stationG_unfasten_upper_cover1",
                                      "undo-stationG_remove_upper_cover"}));
  // Redo: the trip back and the whole cover assembly (the paper's α did not redo it).
  EXPECT_EQ(last_segments(j["added"]["redo"]),
            (std::vector<std::string>{"redo-transfer_from_contingency_cell", "redo-stationG_pick_upper_cover",
                                      "redo-stationG_insert_upper_cover", "redo-stationG_fasten_upper_cover1",
                                      "redo-stationG_fasten_upper_cover2", "redo-stationG_fasten_upper_cover3",
                                      "redo-stationG_fasten_upper_cover4"}));
  EXPECT_EQ(j["added"]["parents"].size(), 7u);
  // The procedure's part: the paper's α's own handling tasks, in the authors' order.
  EXPECT_EQ(last_segments(j["added"]["recovery"]),
            (std::vector<std::string>{"recovery-revert_to_normal_operation",
                                      "recovery-notify_monitor_for_completion"}));
  EXPECT_EQ(j["derived_work"], 116);
  EXPECT_TRUE(j.at("diagnostics").empty()) << j["diagnostics"].dump();
  EXPECT_EQ(j["undone_originals"],
            (nlohmann::json{"stationG_fasten_upper_cover3", "stationG_fasten_upper_cover2",
                            "stationG_fasten_upper_cover1", "stationG_insert_upper_cover",
                            "stationG_pick_upper_cover"}));
  EXPECT_TRUE(j["blocked"].empty());
}

TEST(CaseStudy, SeenBeforeAnyScrewOnlyTheCoverComesOff) {
  MEND_REQUIRE_LOCKHEED();
  // At 659 s the cover is in but not fastened: only the trip and the removal are undone.
  const auto j = recover_case_study(659);
  EXPECT_TRUE(j["ok"].get<bool>()) << j.at("diagnostics").dump();
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(last_segments(j["added"]["undo"]),
            (std::vector<std::string>{"undo-transfer_to_contingency_cell", "undo-stationG_remove_upper_cover"}));
  EXPECT_EQ(j["added"]["redo"].size(), 7u);
  EXPECT_EQ(j["added"]["recovery"].size(), 2u);
  // 659 + 25 (trip) + 8 (removal) + 12 (revert 6 + notify 6) + 25 (trip back) + 40 (cover again) + 117 (stations H-K)
  EXPECT_EQ(j["makespan"], 886);
}
