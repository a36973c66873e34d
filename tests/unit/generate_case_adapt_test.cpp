// The case-based generator on new contingencies of the ATV line and the screw cell, adapted from the seed
// repository (examples/repository/*.py), each detected while its failed task runs (the state at detection read off the
// nominal plan, as `mend propose --at` reads it). None of these contingencies is among the examples. A case
// is met when every candidate is valid and the best one has the steps the situation needs: the ones it names,
// work only for the agents that can come and do it, and nothing about what the contingency is not about.
#include "generate_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/contingency/recover.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/model/detection.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/schedule/snapshot.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

using namespace mend;
using model::Category;

namespace {

struct DevCase {
  model::Contingency contingency;
  double at = 0;  // inside the failed task on the nominal plan (977 s)
  // Steps the best candidate must have: each is a list of words an added task's id must all hold
  // ("move|retreat" accepts either; words match on a common stem of four letters).
  std::vector<std::vector<std::string>> needs;
  std::vector<std::string> agents;  // who may get work (added tasks, agent models); empty = anyone
  std::vector<std::string> forbid;  // words no added task may hold
  bool declines = false;            // no confident procedure is right too (an offered one is checked as above)
  std::string cell = "atv_line";
};

model::Contingency c(std::string name, Category category, std::string failed, std::string agent, std::string part,
                     std::string description) {
  return {std::move(name), category, std::move(failed), std::move(agent), std::move(part), std::move(description)};
}

const std::vector<DevCase>& dev_cases() {
  static const std::vector<DevCase> cases{
      // agent: the agent leaves the plan; its work goes to who can do it, never to another station's operator
      {c("arm_D1 controller fault", Category::agent, "D_insert_shock_left", "arm_D1", "",
         "the controller of arm_D1 stops the arm while it inserts the left shock"),
       254, {}, {"arm_D2", "tech_X"}},
      {c("arm_J1 gripper fault", Category::agent, "J_fasten_wheel_fl", "arm_J1", "", "arm_J1 drops its nut runner"),
       705, {}, {"arm_J2", "tech_X"}},
      {c("tech_I sick", Category::agent, "I_route_harness", "tech_I", "", "the wiring technician feels unwell"), 610,
       {}, {"arm_I1", "tech_X"}},
      {c("arm_H1 fault", Category::agent, "H_place_fuel_tank", "arm_H1", "", "arm_H1 stops with a joint error"), 533,
       {}, {"tech_X"}},
      {c("arm_E1 fault", Category::agent, "E_insert_front_shocks", "arm_E1", "", "arm_E1 loses its tool"), 340, {},
       {"tech_E", "tech_X"}},
      {c("agv stuck", Category::agent, "E_agv_transfer", "agv", "", "the platform's wheel is stuck on a cable"), 285,
       {}, {"tech_E", "tech_X"}},
      // task: the task did not work; undo or check what it concerns, then do it again
      {c("front shock bolt torque not reached", Category::task, "E_fasten_front_shocks", "tech_E", "front_suspension",
         "the torque wrench stops short on one front shock bolt"),
       355, {{"fasten|retry|reattempt"}}, {"tech_E", "arm_E1", "tech_X"}, {"transmission"}},
      {c("swing arm bolt torque low", Category::task, "D_fasten_swing_arm", "arm_D1", "rear_suspension",
         "a swing arm bolt does not reach its torque"),
       272, {{"fasten|retry|reattempt"}}, {"arm_D1", "arm_D2", "tech_X"}, {"transmission"}},
      {c("caliper bolts not tight", Category::task, "G_fasten_front_calipers", "arm_G1", "brake_system",
         "a front caliper bolt does not reach its torque"),
       454, {{"fasten|retry|reattempt"}}, {"arm_G1", "arm_G2", "tech_X"}, {"transmission", "bleed"}},
      {c("fuel line clamp not closed", Category::task, "H_connect_fuel_line", "tech_H", "fuel_tank",
         "the clamp of the fuel line does not close"),
       555, {{"connect|retry|reattempt"}}, {"tech_H", "tech_X"}, {"brake", "transmission"}},
      // motion: move away, look, try again
      {c("wheel placement blocked", Category::motion, "J_place_wheel_rl", "arm_J2", "",
         "the wheel catches on the hub while arm_J2 places it"),
       691, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_J2", "arm_J1", "tech_X"}, {"engine", "handlebar"}},
      {c("tie rod collision", Category::motion, "F_connect_tie_rods", "arm_F1", "",
         "the tie rod end hits the A-arm while arm_F1 connects it"),
       410, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_F1", "tech_X"}, {"engine", "handlebar"}},
      {c("seat placement off", Category::motion, "K_place_seat", "arm_K1", "", "the seat does not line up with its latch"),
       782, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_K1", "tech_K", "tech_X"}, {"engine", "handlebar"}},
      {c("harness placement blocked", Category::motion, "I_place_harness", "arm_I1", "",
         "the harness snags on the frame while arm_I1 lays it in"),
       590, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_I1", "tech_I", "tech_X"}, {"engine", "handlebar"}},
      {c("rear caliper mount blocked", Category::motion, "G_mount_rear_caliper", "arm_G2", "",
         "the rear caliper touches the disc while arm_G2 mounts it"),
       445, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_G2", "arm_G1", "tech_X"}, {"engine", "handlebar"}},
      // part: the defective part is reached, repaired or replaced, by who can
      {c("transmission leak", Category::part, "C_connect_drive_chain", "tech_C", "transmission",
         "oil seeps from the transmission case seal"),
       215, {{"transmission|seal|leak"}}, {"tech_C", "arm_C1", "tech_X"}, {"drive_chain", "chain", "engine", "hose", "crankcase"}},
      {c("fuel line cracked", Category::part, "H_connect_fuel_line", "tech_H", "fuel_tank",
         "the fuel line has a crack near its end"),
       555, {{"remove", "fuel_line|line"}, {"install|replace", "fuel_line|line"}}, {"tech_H", "tech_X"},
       {"vent", "hose", "fitting"}},
      {c("wheel rl rim bent", Category::part, "J_fasten_wheel_rl", "arm_J2", "wheel_rl",
         "the rear left rim is bent and its nuts do not seat"),
       705, {{"remove", "wheel"}, {"place|fetch|install", "wheel"}}, {"arm_J2", "arm_J1", "agv", "tech_X"}, {"wheel_fl"}},
      {c("engine mount cracked", Category::part, "B_fasten_mount_left", "arm_B2", "engine",
         "the left engine mount has a crack"),
       103, {{"engine|mount|leak|gasket"}}, {"arm_B1", "arm_B2", "agv", "tech_X"}, {"hose", "wheel", "cover"}},
      {c("VIN label torn", Category::part, "L_label_vin", "tech_L", "frame", "the VIN label tears while it is applied"),
       975, {{"remove|install|replace|apply", "vin|label"}}, {"tech_L", "tech_X"}, {"hose", "fitting", "vent"}},
      // misc: what the example does must be about this contingency
      {c("seat barcode unreadable", Category::misc, "K_fasten_seat", "tech_K", "seat",
         "the scanner cannot read the seat's barcode label"),
       790, {{"label"}}, {"tech_K", "tech_X"}, {"vin"}},
      {c("light test fails", Category::misc, "L_test_lights", "tech_L", "wiring_harness",
         "a front light does not come on at the light test"),
       958, {}, {"tech_L", "tech_X"}, {"fender", "vin", "screw"}, true},
      {c("fuel clamp loose at inspection", Category::misc, "L_inspect_fasteners", "tech_L", "fuel_tank",
         "a fuel hose clamp is found loose at the final inspection"),
       900, {}, {"tech_L", "tech_X"}, {"fender", "vin"}, true},
      // the screw cell of the paper's figures (48 s): the human can place the cover, r2 only screws
      {c("r1 controller fault", Category::agent, "insert_screw1", "r1", "", "r1 stops with a controller fault"), 28,
       {}, {"H", "r2"}, {}, false, "screw_cell"},
      {c("cover placement blocked", Category::motion, "place_cover", "r1", "",
         "the cover catches on the plate's edge while r1 places it"),
       23, {{"move|retreat"}, {"reattempt|retry"}}, {"r1", "r2", "H"}, {"engine", "handlebar", "wheel"}, false,
       "screw_cell"},
      {c("screw head stripped", Category::task, "screw_screw1", "r2", "", "the screwdriver slips on the screw head"), 34,
       {{"screw|retry|reattempt"}}, {"r2", "r1", "H"}, {"transmission", "brake"}, false, "screw_cell"},
  };
  return cases;
}

// Written as a new user of the ATV line would describe them, before the generator was changed for them: other
// stations, parts and wordings than the cases above; the counts before and after are in docs/generation.md.
const std::vector<DevCase>& new_user_cases() {
  static const std::vector<DevCase> cases{
      {c("arm_G2 joint fault", Category::agent, "G_mount_rear_caliper", "arm_G2", "", "arm_G2 stops with a joint overload"),
       0, {}, {"arm_G1", "tech_X"}},
      {c("arm_B1 fault", Category::agent, "B_insert_engine", "arm_B1", "", "arm_B1 loses power while it inserts the engine"),
       0, {}, {"arm_B2", "tech_X"}},
      {c("tech_H unwell", Category::agent, "H_fasten_tank_straps", "tech_H", "", "the fuel station's technician feels dizzy"),
       0, {}, {"tech_X"}},
      {c("arm_K1 fault", Category::agent, "K_mount_handlebar", "arm_K1", "", "arm_K1 stops with a drive error"),
       0, {}, {"tech_K", "tech_X"}},
      {c("handlebar bolt torque low", Category::task, "K_fasten_handlebar", "tech_K", "handlebar",
         "a handlebar clamp bolt does not reach its torque"),
       0, {{"fasten|retry|reattempt"}}, {"tech_K", "tech_X"}, {"transmission"}},
      {c("tank strap not tight", Category::task, "H_fasten_tank_straps", "tech_H", "fuel_tank",
         "a tank strap buckle does not lock"),
       0, {{"fasten|retry|reattempt"}}, {"tech_H", "tech_X"}, {"transmission", "brake"}},
      {c("rear axle bolt torque low", Category::task, "C_fasten_rear_axle", "tech_C", "rear_axle",
         "an axle bearing bolt stops short of its torque"),
       0, {{"fasten|retry|reattempt"}}, {"tech_C", "arm_C1", "tech_X"}, {"transmission"}},
      {c("steering column bolt loose", Category::task, "F_fasten_steering_column", "arm_F1", "steering_column",
         "a steering column bolt turns freely after fastening"),
       0, {{"fasten|retry|reattempt"}}, {"arm_F1", "tech_X"}, {"transmission"}},
      {c("frame placement off", Category::motion, "A_place_frame", "arm_A1", "", "the frame lands beside the fixture pins"),
       0, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_A1", "tech_A", "tech_X"}, {"engine", "handlebar"}},
      {c("front caliper mount blocked", Category::motion, "G_mount_front_calipers", "arm_G1", "",
         "the front caliper hits the brake disc while arm_G1 mounts it"),
       0, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_G1", "arm_G2", "tech_X"}, {"engine", "handlebar"}},
      {c("transmission insertion blocked", Category::motion, "C_insert_transmission", "arm_C1", "",
         "the transmission catches on the frame rail while arm_C1 inserts it"),
       0, {{"move|retreat"}, {"reattempt|retry"}}, {"arm_C1", "tech_C", "tech_X"}, {"engine", "handlebar"}},
      {c("brake line cracked", Category::part, "G_route_brake_lines", "arm_G1", "brake_system",
         "the front brake line has a crack near its banjo"),
       0, {{"remove", "line|brake"}, {"install|replace|route", "line|brake"}}, {"arm_G1", "arm_G2", "tech_X"},
       {"hose", "vent"}},
      {c("wheel fr tyre flat", Category::part, "J_fasten_wheel_fr", "arm_J1", "wheel_fr",
         "the front right tyre is flat"),
       0, {{"remove", "wheel"}, {"place|fetch|install", "wheel"}}, {"arm_J1", "arm_J2", "agv", "tech_X"}, {"wheel_fl"}},
      {c("seat cover torn", Category::part, "K_place_seat", "arm_K1", "seat", "the seat cover is torn at its edge"),
       0, {{"remove|replace|install|place|fetch", "seat"}}, {"arm_K1", "tech_K", "agv", "tech_X"}, {"wheel", "hose", "engine"}},
      {c("rear fender screw stripped", Category::misc, "L_screw_rear_fender", "tech_L", "body_panels",
         "a rear fender screw spins without biting"),
       0, {{"screw"}}, {"tech_L", "tech_X"}, {"vin", "label"}},
      {c("brake test fails", Category::misc, "L_test_brakes", "tech_L", "brake_system",
         "the brakes do not hold at the final test"),
       0, {}, {"tech_L", "tech_X"}, {"fender", "vin", "screw"}, true},
  };
  return cases;
}

// Single words match on a common stem of four letters ("bolts", "bolt"); joined words only as a whole.
bool alike(const std::string& a, const std::string& b) {
  if (a.find('_') != std::string::npos || b.find('_') != std::string::npos) return a == b;
  const std::size_t n = std::min(a.size(), b.size());
  return a == b || (n >= 4 && a.compare(0, n, b, 0, n) == 0);
}

// The words of an id ("recovery-remove_fuel_line" -> recovery, remove, fuel, line, fuel_line, ...): single words
// and each pair of neighbours joined, so that a need may name a two-word object.
std::vector<std::string> id_words(const std::string& id) {
  std::vector<std::string> out, single;
  std::string w;
  for (char ch : id + "_") {
    if (std::isalnum(static_cast<unsigned char>(ch))) {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    } else if (!w.empty()) {
      single.push_back(w);
      w.clear();
    }
  }
  out = single;
  for (std::size_t i = 1; i < single.size(); ++i) out.push_back(single[i - 1] + "_" + single[i]);
  return out;
}

bool has_word(const std::vector<std::string>& words, const std::string& alternatives) {
  std::stringstream in(alternatives);
  for (std::string a; std::getline(in, a, '|');)
    if (std::ranges::any_of(words, [&](const std::string& w) { return alike(w, a); })) return true;
  return false;
}

// Empty when the procedure has what the case needs, else what it lacks.
std::string lacks(const DevCase& dev, const model::Cell& cell, const model::ExecutionState& state,
                  const generate::Candidate& best) {
  std::vector<std::pair<std::string, std::string>> work;  // (id, agent) of added tasks and agent models
  for (const auto& op : best.procedure.operations) {
    if (const auto* a = std::get_if<procedure::AddNode>(&op.op); a && a->type == "atomic")
      work.emplace_back(a->id, a->agent.value_or(""));
    if (const auto* m = std::get_if<procedure::AddAgentModel>(&op.op)) work.emplace_back("", m->agent);
  }
  for (const auto& need : dev.needs) {
    const bool met = std::ranges::any_of(work, [&](const auto& w) {
      const auto words = id_words(w.first);
      return std::ranges::all_of(need, [&](const std::string& n) { return has_word(words, n); });
    });
    if (!met) return "no step with " + need.front() + (need.size() > 1 ? " " + need.back() : std::string());
  }
  for (const auto& [id, agent] : work) {
    if (!dev.agents.empty() && agent != dev.contingency.agent && std::ranges::find(dev.agents, agent) == dev.agents.end())
      return (id.empty() ? "an agent model" : id) + " goes to " + agent + ", who should take no part";
    const auto words = id_words(id);
    for (const auto& f : dev.forbid)
      if (has_word(words, f)) return id + " is about " + f + ", which this contingency is not";
  }
  if (dev.contingency.category == Category::agent) {
    auto applied = procedure::apply(best.procedure, cell, state);
    if (!applied) return "does not apply: " + applied.error().str();
    const bool away = std::ranges::any_of(applied->diff.agent_states, [&](const procedure::AgentStateChange& s) {
      return s.agent == dev.contingency.agent && s.to == "unavailable";
    });
    if (!away) return dev.contingency.agent + " is not made unavailable";
    if (!applied->newly_blocked.empty()) return "blocked: " + applied->newly_blocked.front();
  }
  return "";
}

// The seed repository, both cells.
std::vector<generate::Example> seed_examples() {
  std::vector<generate::Example> out;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_dir() / "examples/repository")) {
    const bool atv = entry.path().filename().string().starts_with("atv_");
    auto read = generate::read_examples(entry.path().string(), atv ? "atv_line" : "screw_cell", "seed");
    if (!read) throw std::runtime_error(read.error().str());
    out.insert(out.end(), read->begin(), read->end());
  }
  std::ranges::sort(out, {}, &generate::Example::id);
  return out;
}

const schedule::Schedule& nominal_plan(const std::string& cell) {
  static std::map<std::string, schedule::Schedule> plans;
  if (!plans.contains(cell)) {
    auto planned = contingency::plan_nominal(test::example_cell(cell), {.time_limit_s = 5});
    if (!planned) throw std::runtime_error(planned.error().str());
    plans.emplace(cell, planned->schedule);
  }
  return plans.at(cell);
}

// When a case is detected: its `at`, or (0) the middle of its failed task on the nominal plan.
double detection_time(const DevCase& dev) {
  if (dev.at > 0) return dev.at;
  const auto task = *test::example_cell(dev.cell).find_node(dev.contingency.failed);
  for (const auto& a : nominal_plan(dev.cell).assignments)
    if (a.task == task) return (a.start + a.end) / 2;
  throw std::runtime_error(dev.contingency.failed + " is not on the nominal plan");
}

// The state at detection as the front ends make it: off the nominal plan, the failed task stopped.
model::ExecutionState detected(const DevCase& dev) {
  auto state = schedule::state_at(nominal_plan(dev.cell), detection_time(dev));
  model::stop_failed_work(test::example_cell(dev.cell), state, dev.contingency);
  return state;
}

struct Measured {
  int fitting = 0;
  std::string failures;
};

// Proposes for each case from the seed repository: every candidate must be valid; counts the cases whose best
// candidate has what the situation needs (or, for a case to decline, that none is offered), and prints them.
Measured measure(const std::vector<DevCase>& cases, const std::string& label) {
  const auto examples = seed_examples();
  EXPECT_EQ(examples.size(), 16u);
  std::map<Category, std::pair<int, int>> met;  // per category: (met, cases)
  int valid = 0, confident = 0;
  Measured m;
  for (const auto& dev : cases) {
    const auto& cell = test::example_cell(dev.cell);
    const auto state = detected(dev);
    auto request = test::request_for(cell, dev.contingency, examples);
    request.state = &state;
    const auto proposal = generate::propose(request);
    if (!proposal) {
      ADD_FAILURE() << proposal.error().str();
      continue;
    }
    for (const auto& cand : proposal->candidates) EXPECT_TRUE(cand.valid()) << dev.contingency.name << "\n" << cand.code;
    ++met[*dev.contingency.category].second;
    std::string why;
    if (proposal->confident()) {
      ++confident;
      valid += proposal->candidates.front().valid() ? 1 : 0;
      why = lacks(dev, cell, state, proposal->candidates.front());
    } else if (!dev.declines) {
      why = "no confident procedure: " + proposal->no_confident_reason;
    }
    if (why.empty()) {
      ++m.fitting;
      ++met[*dev.contingency.category].first;
    } else {
      m.failures += dev.contingency.name + ": " + why + "\n" +
                    (proposal->confident() ? proposal->candidates.front().code + test::notes_of(*proposal) : "") + "\n";
    }
  }
  std::cout << label << ": case-based on " << cases.size() << " new contingencies: " << confident << " with candidates, "
            << valid << " with a valid best candidate, " << m.fitting << " with what the situation needs\n";
  for (const auto& [category, n] : met) std::cout << "  " << model::to_string(category) << ": " << n.first << "/" << n.second << "\n";
  std::cout << m.failures;
  return m;
}

}  // namespace

TEST(CaseBasedDevSet, EveryCaseIsDetectedWhileItsFailedTaskRuns) {
  for (const auto* cases : {&dev_cases(), &new_user_cases()})
    for (const auto& dev : *cases) {
      const auto task = *test::example_cell(dev.cell).find_node(dev.contingency.failed);
      EXPECT_EQ(schedule::state_at(nominal_plan(dev.cell), detection_time(dev)).status(task), model::TaskStatus::running)
          << dev.contingency.name;
    }
}

TEST(CaseBasedDevSet, CandidatesAreValidAndHaveTheStepsTheSituationNeeds) {
  // Measured here (all 16 examples offered at once): 22 of 26. What it still misses is printed: no example
  // re-attempts a connection, and the motion examples nearest to some placements have no retreat.
  const auto m = measure(dev_cases(), "dev set");
  EXPECT_GE(m.fitting, 22) << m.failures;
}

TEST(CaseBasedDevSet, ANewUsersContingenciesGetTheStepsTheyNeed) {
  const auto m = measure(new_user_cases(), "new user's set");
  // Measured before the changes they called for: 13 of 16; after: 15 (brake line cracked still lacks an install step).
  EXPECT_GE(m.fitting, 15) << m.failures;
}

// A dropped step gets a note, and the confidence falls with what was dropped.
TEST(CaseBasedDevSet, AStepAboutSomethingElseIsLeftOutWithANoteAndLowersTheConfidence) {
  const auto& cell = test::example_cell("atv_line");
  const auto& dev = dev_cases()[16];  // fuel line cracked, from the vent hose example
  ASSERT_EQ(dev.contingency.name, "fuel line cracked");
  const auto state = detected(dev);
  std::vector<generate::Example> hose;
  for (const auto& e : seed_examples())
    if (e.id.find("vent_hose") != std::string::npos) hose.push_back(e);
  ASSERT_EQ(hose.size(), 1u);
  auto request = test::request_for(cell, dev.contingency, hose);
  request.state = &state;
  const auto proposal = generate::propose(request);
  ASSERT_TRUE(proposal && proposal->confident()) << (proposal ? test::notes_of(*proposal) : proposal.error().str());
  const auto& best = proposal->candidates.front();
  EXPECT_EQ(best.code.find("hose_fitting"), std::string::npos) << best.code;
  EXPECT_NE(best.code.find("recovery-remove_fuel_line"), std::string::npos) << best.code;
  const auto note = std::ranges::find_if(best.notes, [](const std::string& n) { return n.starts_with("left out recovery-inspect_hose_fitting"); });
  EXPECT_NE(note, best.notes.end()) << test::notes_of(*proposal);
  const auto lowered = std::ranges::find_if(best.notes, [](const std::string& n) { return n.starts_with("confidence "); });
  EXPECT_NE(lowered, best.notes.end()) << test::notes_of(*proposal);
  const auto sim = generate::similarity(dev.contingency, cell, &state, generate::parse_example(hose.front())->contingency, &cell);
  EXPECT_LT(best.score, sim.score);
}

// A human fault that no one at its station can cover (arm_H1 cannot do tech_H's tasks) goes to the repair
// technician, and that is the role the example's local operator had, not the closest stand-in: no lowered confidence.
TEST(CaseBasedDevSet, WorkNoOneAtTheStationCanDoGoesToTheRepairHumanAsAFittingRole) {
  const auto& dev = new_user_cases()[2];
  ASSERT_EQ(dev.contingency.name, "tech_H unwell");
  const auto& cell = test::example_cell(dev.cell);
  const auto state = detected(dev);
  auto request = test::request_for(cell, dev.contingency, seed_examples());
  request.state = &state;
  const auto proposal = generate::propose(request);
  ASSERT_TRUE(proposal && proposal->confident()) << (proposal ? test::notes_of(*proposal) : proposal.error().str());
  const auto& best = proposal->candidates.front();
  int models = 0;
  for (const auto& op : best.procedure.operations)
    if (const auto* m = std::get_if<procedure::AddAgentModel>(&op.op)) {
      ++models;
      EXPECT_EQ(m->agent, "tech_X") << best.code;
    }
  EXPECT_GT(models, 0) << best.code;
  EXPECT_EQ(test::notes_of(*proposal).find("no agent here fits the role of"), std::string::npos) << test::notes_of(*proposal);
}

// The spare wheel of the dented-rim example becomes a spare seat: the part's name without its position is renamed.
TEST(CaseBasedDevSet, APartsNameWithoutItsPositionIsRenamed) {
  const auto& dev = new_user_cases()[13];
  ASSERT_EQ(dev.contingency.name, "seat cover torn");
  const auto& cell = test::example_cell(dev.cell);
  const auto state = detected(dev);
  std::vector<generate::Example> rim;
  for (const auto& e : seed_examples())
    if (e.id.find("wheel_rim") != std::string::npos) rim.push_back(e);
  ASSERT_EQ(rim.size(), 1u);
  auto request = test::request_for(cell, dev.contingency, rim);
  request.state = &state;
  const auto proposal = generate::propose(request);
  ASSERT_TRUE(proposal && proposal->confident()) << (proposal ? test::notes_of(*proposal) : proposal.error().str());
  const auto& code = proposal->candidates.front().code;
  EXPECT_NE(code.find("recovery-place_spare_seat"), std::string::npos) << code;
  EXPECT_EQ(code.find("wheel"), std::string::npos) << code;
}
