// Golden scenarios on the project's own ATV line (examples/cells/atv.yaml): an engine leak at station L,
// alone and together with a cracked upper cover, handled by `mend recover` from the nominal plan at 871 s.
#include "test_support.hpp"

#include <nlohmann/json.hpp>

namespace {

nlohmann::json recover(const std::string& scenario) {
  const auto root = mend::test::source_dir();
  const auto dir = root / "examples/scenarios" / scenario;
  auto r = mend::test::run_mend({"recover", (root / "examples/cells/atv.yaml").string(), "--at", "871",
                                 "--contingency", (dir / "contingency.yaml").string(), "--procedure",
                                 (dir / "procedure.py").string(), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  return nlohmann::json::parse(r.out);
}

std::vector<std::string> names(const nlohmann::json& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    const std::string s = p.get<std::string>();
    out.push_back(s.substr(s.rfind('/') + 1));
  }
  return out;
}

}  // namespace

TEST(AtvExample, EngineLeakAtStationLTakesOffEverythingThatCoversTheEngine) {
  const auto j = recover("atv_engine_leak");
  EXPECT_TRUE(j["ok"].get<bool>()) << j.at("diagnostics").dump();
  EXPECT_EQ(j["nominal_makespan"], 977);
  EXPECT_DOUBLE_EQ(j["makespan"].get<double>(), 1436.2);
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["added"]["parents"].size(), 21u);
  EXPECT_EQ(j["added"]["undo"].size(), 19u);
  EXPECT_EQ(j["added"]["redo"].size(), 27u);
  EXPECT_EQ(j["added"]["recovery"].size(), 3u);
  // Body panels, seat, harness and fuel tank come off, newest first (the access rules of the cell).
  const auto undone = j["undone_originals"].get<std::vector<std::string>>();
  ASSERT_EQ(undone.size(), 19u);
  EXPECT_EQ(undone.front(), "L_place_upper_cover");
  EXPECT_EQ(undone.back(), "H_pick_fuel_tank");
  // The whole undo and redo sets, in their order: the trip out, the cover work undone newest first, the
  // trip back and the redo in the HTN's order, then the failed node's own pending tasks.
  EXPECT_EQ(names(j["added"]["undo"]),
            (std::vector<std::string>{
                "undo-transfer_to_X", "undo-L_pick_upper_cover", "undo-L_unscrew_rear_fender",
                "undo-L_unscrew_front_fender", "undo-L_pick_rear_fender", "undo-L_pick_front_fender",
                "undo-K_unfasten_seat", "undo-K_pick_seat", "undo-I_disconnect_brake_switch",
                "undo-I_disconnect_starter", "undo-I_disconnect_ignition", "undo-I_disconnect_lights",
                "undo-I_unclip_harness", "undo-I_unroute_harness", "undo-I_pick_harness",
                "undo-H_disconnect_vent_hose", "undo-H_disconnect_fuel_line", "undo-H_unfasten_tank_straps",
                "undo-H_pick_fuel_tank"}));
  EXPECT_EQ(names(j["added"]["redo"]),
            (std::vector<std::string>{
                "redo-transfer_from_X", "redo-H_pick_fuel_tank", "redo-H_place_fuel_tank",
                "redo-H_fasten_tank_straps", "redo-H_connect_fuel_line", "redo-H_connect_vent_hose",
                "redo-I_place_harness", "redo-I_route_harness", "redo-I_clip_harness", "redo-I_connect_ignition",
                "redo-I_connect_starter", "redo-I_connect_lights", "redo-I_connect_brake_switch",
                "redo-K_place_seat", "redo-K_fasten_seat", "redo-L_place_front_fender", "redo-L_screw_front_fender",
                "redo-L_place_rear_fender", "redo-L_screw_rear_fender", "redo-L_place_upper_cover",
                "redo-L_screw_upper_cover", "redo-L_inspect_fasteners", "redo-L_test_lights", "redo-L_test_brakes",
                "redo-L_label_vin", "redo-L_fill_fuel", "redo-L_agv_to_exit"}));
  EXPECT_TRUE(j["blocked"].empty());
}

TEST(AtvExample, LeakAndCrackedCoverTogetherShareOneDisassemblyEngineFirst) {
  const auto alone = recover("atv_engine_leak");
  const auto j = recover("atv_leak_and_cracked_cover");
  EXPECT_TRUE(j["ok"].get<bool>()) << j.at("diagnostics").dump();
  // Nothing undone or redone twice: the same undo and redo as the leak alone, plus the cover's recovery.
  EXPECT_EQ(j["undone_originals"], alone["undone_originals"]);
  EXPECT_EQ(j["added"]["redo"].size(), alone["added"]["redo"].size());
  EXPECT_EQ(j["added"]["recovery"].size(), 5u);
  // The deeper repair (the engine) runs before the cover's.
  const auto parents = names(j["added"]["parents"]);
  const auto at = [&](const std::string& n) { return std::find(parents.begin(), parents.end(), n) - parents.begin(); };
  EXPECT_LT(at("handling-engine_leak"), at("handling-cracked_upper_cover"));
  // Combined derived work 537.2 s against 754.2 s when each is prepared on its own.
  EXPECT_DOUBLE_EQ(j["derived_work"].get<double>(), 537.2);
  EXPECT_DOUBLE_EQ(j["separate_derived_work"].get<double>(), 754.2);
  EXPECT_DOUBLE_EQ(j["makespan"].get<double>(), 1461.2);  // the leak alone + 25 s of cover recovery
}

TEST(AtvExample, TheWrittenCellStateAndScheduleCheckOutAgain) {
  // What `mend recover` writes is what the cell runs next: the independent checker must accept it as is.
  const auto root = mend::test::source_dir();
  const auto dir = root / "examples/scenarios/atv_engine_leak";
  mend::test::TempDir out;
  const auto cell = out.path / "cell.yaml", state = out.path / "state.yaml";
  for (const char* schedule : {"schedule.json", "schedule.csv"}) {
    auto r = mend::test::run_mend({"recover", (root / "examples/cells/atv.yaml").string(), "--at", "871",
                                   "--contingency", (dir / "contingency.yaml").string(), "--procedure",
                                   (dir / "procedure.py").string(), "--out", cell.string(), "--state-out",
                                   state.string(), "--schedule-out", (out.path / schedule).string()});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    auto checked = mend::test::run_mend(
        {"check", cell.string(), (out.path / schedule).string(), "--state", state.string()});
    EXPECT_EQ(checked.exit_code, 0) << schedule << "\n" << checked.err << checked.out;
    EXPECT_NE(checked.out.find("1436.2"), std::string::npos) << checked.out;
  }
}
