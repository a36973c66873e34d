// The instruction reader on plain language: recoveries on the ATV line and the screw cell phrased the many ways
// experts phrase them (any verb, several steps and durations in one sentence, agents by role, place, kind or
// task, tasks in words, loose times away, imperatives). Each sentence states the steps it asks for; the test
// prints how many readings give exactly those steps and fails on any that does not.
#include "generate_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/generate/instruction.hpp>
#include <mend/model/number.hpp>

#include <iostream>

using namespace mend;
using model::Category;

namespace {

// A procedure in one line: its atomic tasks in order ("AGENT VERB SECONDS", a parallel group in [ & ]), then
// "state AGENT STATE [until T]" and "model TASK AGENT SECONDS". An estimated duration is "~" when `loose`.
std::string describe(const generate::Proposal& proposal) {
  if (!proposal.confident()) return "(none: " + proposal.no_confident_reason + ")";
  const auto& p = proposal.candidates.front().procedure;
  std::map<std::string, std::string> type_of;
  for (const auto& op : p.operations)
    if (const auto* a = std::get_if<procedure::AddNode>(&op.op)) type_of[a->id] = a->type;
  std::vector<std::string> parts;
  std::string open_group;
  for (const auto& op : p.operations) {
    const auto* a = std::get_if<procedure::AddNode>(&op.op);
    if (!a || a->type != "atomic") continue;
    std::string verb = a->id.substr(a->id.find('-') + 1);
    verb = verb.substr(0, verb.find('_'));
    std::string step = a->agent.value_or("?") + " " + verb + " " + model::format_number(a->duration.value_or(0));
    const bool grouped = type_of[a->parent.name] == "parallel";
    if (grouped && open_group == a->parent.name) {
      parts.back().pop_back();
      parts.back() += " & " + step + "]";
    } else {
      parts.push_back(grouped ? "[" + step + "]" : step);
    }
    open_group = grouped ? a->parent.name : "";
  }
  for (const auto& op : p.operations) {
    if (const auto* s = std::get_if<procedure::SetAgentState>(&op.op))
      parts.push_back("state " + s->agent + " " + s->state + (s->until ? " until " + model::format_number(*s->until) : ""));
    if (const auto* m = std::get_if<procedure::AddAgentModel>(&op.op))
      parts.push_back("model " + m->task + " " + m->agent + " " + model::format_number(m->duration.value_or(0)));
  }
  std::string out;
  for (const auto& s : parts) out += (out.empty() ? "" : " | ") + s;
  return out;
}

// Whether `got` matches `want`, where "~" in `want` stands for any (estimated) duration.
bool matches(const std::string& want, const std::string& got) {
  std::size_t w = 0, g = 0;
  while (w < want.size() && g < got.size()) {
    if (want[w] == '~') {
      ++w;
      while (g < got.size() && (std::isdigit(static_cast<unsigned char>(got[g])) || got[g] == '.')) ++g;
    } else if (want[w++] != got[g++]) {
      return false;
    }
  }
  return w == want.size() && g == got.size();
}

struct DevCase {
  std::string cell;
  model::Contingency contingency;
  std::string text;
  std::string want;
};

const model::Contingency bracket{.name = "bracket bent", .category = Category::part, .failed = "E_place_arm_left", .agent = "arm_E1"};
const model::Contingency nut{.name = "wheel nut jammed", .category = Category::motion, .failed = "J_fasten_wheel_fl", .agent = "arm_J1"};
const model::Contingency oil{.name = "oil spill", .category = Category::part, .failed = "B_fill_engine_oil", .agent = "arm_B2"};
const model::Contingency d2_down{.name = "arm_D2 fault", .category = Category::agent, .agent = "arm_D2"};
const model::Contingency e_sick{.name = "tech_E sick", .category = Category::agent, .agent = "tech_E"};
const model::Contingency curtain{.name = "light curtain tripped", .category = Category::misc, .failed = "G_route_brake_lines", .agent = "arm_G1"};
const model::Contingency harness{.name = "harness snagged", .category = Category::part, .failed = "I_route_harness", .agent = "tech_I"};
const model::Contingency latch{.name = "seat latch stuck", .category = Category::part, .failed = "K_fasten_seat", .agent = "tech_K"};
const model::Contingency fuel{.name = "fuel line leak", .category = Category::part, .failed = "H_connect_fuel_line", .agent = "tech_H"};
const model::Contingency f1_down{.name = "arm_F1 fault", .category = Category::agent, .agent = "arm_F1"};
const model::Contingency collision{.name = "part collision", .category = Category::motion, .failed = "place_cover", .agent = "r1"};
const model::Contingency r2_down{.name = "r2 down", .category = Category::agent, .agent = "r2"};
const model::Contingency lost{.name = "screw lost", .category = Category::part, .failed = "insert_screw1"};

const std::string e_tasks_to_x =
    "model E_fasten_arm_left tech_X 12 | model E_fasten_arm_right tech_X 12 | model E_fasten_front_shocks tech_X 14";
const std::string d2_tasks_to_d1 = "model D_pick_shock_right arm_D1 6 | model D_insert_shock_right arm_D1 9";
const std::string f1_tasks_to_x =
    "model F_pick_steering_column tech_X 6 | model F_insert_steering_column tech_X 12 | model F_fasten_steering_column tech_X 9 | "
    "model F_connect_tie_rods tech_X 14";

const std::vector<DevCase>& dev_set() {
  static const std::vector<DevCase> cases{
      // two steps, two durations; coordination; any verb; imperatives; agents by place and task
      {"atv_line", bracket, "arm_E1 unbolts the bracket, 6 s, and lifts it off, 4 s.", "arm_E1 unbolt 6 | arm_E1 lift 4"},
      {"atv_line", bracket,
       "The robot at station E retracts (3 s). The human at station E straightens the bracket, 20 s, then the robot re-places the arm.",
       "arm_E1 retract 3 | tech_E straighten 20 | arm_E1 replace 8"},
      {"atv_line", bracket, "The repair technician brings a new bracket (40 s); meanwhile arm_E1 moves clear, 3 s.",
       "[tech_X bring 40 & arm_E1 move 3]"},
      {"atv_line", bracket, "Take the bracket off (5 s) and fit a new one (7 s).", "arm_E1 take 5 | arm_E1 fit 7"},
      {"atv_line", bracket, "Whoever fastens the left arm checks the bracket for cracks, 6 s.", "tech_E check 6"},
      {"atv_line", nut, "Stop the arm. Then tech_X frees the jammed nut (30 s) and arm_J1 finishes the fastening.",
       "arm_J1 stop ~ | tech_X free 30 | arm_J1 finish 10"},
      {"atv_line", nut,
       "arm_J1 backs off (2 s), then the roaming technician loosens the nut with a breaker bar, about 1 minute, and re-torques it "
       "to 120 Nm (20 s).",
       "arm_J1 move 2 | tech_X loosen 60 | tech_X retorque 20"},
      {"atv_line", nut, "Every robot at station J halts (2 s).", "[arm_J1 halt 2 & arm_J2 halt 2]"},
      {"atv_line", nut, "The robot that places the rear wheels waits for 15 s while tech_X checks the hub, 10 s.",
       "[arm_J2 wait 15 & tech_X check 10]"},
      {"atv_line", nut, "arm_J1 drills out the 3 mm pin (12 s), then arm_J1 re-fastens the wheel.", "arm_J1 drill 12 | arm_J1 refasten 10"},
      {"atv_line", nut, "Both robots at station J wait 20 s for the reset, then arm_J1 retries.",
       "[arm_J1 wait 20 & arm_J2 wait 20] | arm_J1 retry 10"},
      {"atv_line", oil,
       "arm_B2 stops filling. The operator from the repair cell wipes up the spilled oil for about five minutes, then the arm that "
       "fills the oil tops up the engine.",
       "arm_B2 stop ~ | tech_X wipe 300 | arm_B2 top ~"},
      {"atv_line", oil,
       "arm_B1 moves back to its home position (6 s), then arm_B2 wipes the oil off the engine (15 s) and refills it (10 s).",
       "arm_B1 move 6 | arm_B2 wipe 15 | arm_B2 refill 10"},
      {"atv_line", oil, "arm_B2 halts, 1 s. tech_X inspects the oil pan for leaks, 2 min. arm_B2 fills the engine oil again.",
       "arm_B2 halt 1 | tech_X inspect 120 | arm_B2 fill 10"},
      // time away, with and without a return; takeovers in many words
      {"atv_line", d2_down, "arm_D2 breaks down. arm_D1 takes over arm_D2's tasks.", "state arm_D2 unavailable | " + d2_tasks_to_d1},
      {"atv_line", d2_down, "arm_D2 is unavailable for about ten minutes.", "state arm_D2 unavailable until 600"},
      {"atv_line", d2_down, "arm_D2 goes offline for 90 s; arm_D1 covers for it.",
       "state arm_D2 unavailable until 90 | " + d2_tasks_to_d1},
      {"atv_line", d2_down, "Take arm_D2 out of service until further notice and have arm_D1 do its work.",
       "state arm_D2 unavailable | " + d2_tasks_to_d1},
      {"atv_line", d2_down, "arm_D2 has a fault; the other robot at station D takes over its tasks.",
       "state arm_D2 unavailable | " + d2_tasks_to_d1},
      {"atv_line", e_sick, "tech_E is sick for the rest of the shift. The repair technician takes over the tasks of tech_E.",
       "state tech_E unavailable | " + e_tasks_to_x},
      {"atv_line", e_sick, "The human at station E leaves for about 15 minutes. tech_X stands in for tech_E.",
       "state tech_E unavailable until 900 | " + e_tasks_to_x},
      {"atv_line", e_sick, "tech_E is on a break for 10 min; meanwhile tech_X fastens the left arm instead.",
       "state tech_E unavailable until 600 | model E_fasten_arm_left tech_X 12"},
      {"atv_line", curtain,
       "Every robot at station G pauses until the light curtain is reset, 30 s. Then arm_G1 resumes the routing.",
       "[arm_G1 wait 30 & arm_G2 wait 30] | arm_G1 resume 16"},
      {"atv_line", curtain, "Halt arm_G1 and arm_G2, 2 s.", "[arm_G1 halt 2 & arm_G2 halt 2]"},
      {"atv_line", curtain, "The robot which routes the brake lines holds still for 20 s, then restarts the routing.",
       "arm_G1 wait 20 | arm_G1 restart 16"},
      {"atv_line", harness, "tech_I unclips the harness (5 s), straightens it (10 s) and routes it again.",
       "tech_I unclip 5 | tech_I straighten 10 | tech_I route 30"},
      {"atv_line", harness,
       "The worker at station I pulls the harness back out, 8 s. The robot at station I places it again (10 s). Then the human at "
       "station I re-routes the harness.",
       "tech_I pull 8 | arm_I1 place 10 | tech_I reroute 30"},
      {"atv_line", harness, "tech_I is injured. tech_X takes over routing the harness (35 s).",
       "state tech_I unavailable | model I_route_harness tech_X 35"},
      {"atv_line", latch, "Whoever places the seat lifts it off again.", "tech_K lift ~"},
      {"atv_line", latch, "The robot that places the seat retracts, 2 s, and the human at station K checks the latch, 5 s.",
       "arm_K1 retract 2 | tech_K check 5"},
      {"atv_line", latch, "tech_K re-seats the seat (6 s) and fastens it again, about 7 seconds.", "tech_K reseat 6 | tech_K fasten 7"},
      {"atv_line", fuel, "tech_H undoes the fuel line (4 s) and reconnects it (10 s).", "tech_H undo 4 | tech_H reconnect 10"},
      {"atv_line", fuel,
       "First, the human at station H replaces the clamp, which takes about 8 seconds. Then she tightens it to 3 Nm (5 s).",
       "tech_H replace 8 | tech_H tighten 5"},
      {"atv_line", fuel, "Shut off the fuel supply, 2 s. Drain the line into a tray (30 s). Then reconnect the fuel line.",
       "tech_H shut 2 | tech_H drain 30 | tech_H reconnect 10"},
      {"atv_line", f1_down, "arm_F1 stops working. tech_X does arm_F1's work.", "state arm_F1 unavailable | " + f1_tasks_to_x},
      {"atv_line", f1_down,
       "Mark arm_F1 as unavailable for 30 minutes. The repair technician takes over connecting the tie rods, 20 s.",
       "state arm_F1 unavailable until 1800 | model F_connect_tie_rods tech_X 20"},
      // the screw cell
      {"screw_cell", collision, "Pull r1 back (3 s), have the human look the cover over (5 s), then let r1 try again.",
       "r1 pull 3 | H look 5 | r1 try 6"},
      {"screw_cell", collision, "r1 backs off 10 s and H checks for damage (6 s), after which r1 reattempts.",
       "r1 move 10 | H check 6 | r1 reattempt 6"},
      {"screw_cell", collision, "Stop r1. The operator inspects the cover (9 s). r1 retries the placement.",
       "r1 stop ~ | H inspect 9 | r1 retry 6"},
      {"screw_cell", collision, "The platform brings a spare cover (20 s) while the human clears the debris (15 s).",
       "[m1 bring 20 & H clear 15]"},
      {"screw_cell", r2_down, "r2 has stopped responding; the human screws in screw1 instead, 12 s.",
       "state r2 unavailable | model screw_screw1 H 12"},
      {"screw_cell", r2_down, "Mark r2 as unavailable until further notice. H takes over screwing the screw (9 s).",
       "state r2 unavailable | model screw_screw1 H 9"},
      {"screw_cell", r2_down, "r2 is down for a couple of minutes.", "state r2 unavailable until 120"},
      {"screw_cell", lost, "r1 picks and places a new screw, 8 s and 5 s.", "r1 pick 8 | r1 place 5"},
      {"screw_cell", lost, "The human searches for the screw, about 30 seconds, and hands r1 a new one.", "H search 30 | H hand ~"},
      {"screw_cell", lost, "Have the robot that inserts screws wait 5 s, then let it insert a new screw.", "r1 wait 5 | r1 insert 5"},
  };
  return cases;
}

// Written after the reader read every sentence above, and run before any change for them: how it does on
// phrasings it was not built on.
const std::vector<DevCase>& fresh_set() {
  static const std::vector<DevCase> cases{
      {"atv_line", nut, "Arm_J1 should halt immediately, then the technician from the contingency cell removes the stuck nut in about 45 seconds.",
       "arm_J1 halt ~ | tech_X remove 45"},
      {"atv_line", nut, "While tech_X frees the nut (25 s), both arms at station J wait.", "[tech_X free 25 & arm_J1 wait ~ & arm_J2 wait ~]"},
      {"atv_line", oil, "First arm_B2 retracts the nozzle, 3 s; then tech_X mops up the oil, 2 minutes; finally arm_B2 fills the oil once more.",
       "arm_B2 retract 3 | tech_X mop 120 | arm_B2 fill 10"},
      {"atv_line", bracket, "The operator at station E holds the arm in place for 10 seconds and the robot at station E re-inserts the bolt, 5 s.",
       "tech_E hold 10 | arm_E1 reinsert 5"},
      {"atv_line", d2_down, "arm_D2 has crashed and is out of action for half an hour.", "state arm_D2 unavailable until 1800"},
      {"atv_line", e_sick, "tech_E went home sick; tech_X will do tech_E's jobs.", "state tech_E unavailable | " + e_tasks_to_x},
      {"atv_line", curtain, "Both arms at station G stop for 15 s, then arm_G1 continues routing the brake lines.",
       "[arm_G1 stop 15 & arm_G2 stop 15] | arm_G1 continue 16"},
      {"atv_line", harness, "Get the technician at station I to free the snagged harness (12 s), then route it again (30 s).",
       "tech_I free 12 | tech_I route 30"},
      {"atv_line", latch, "tech_K wiggles the latch loose, 4 s, then pushes the seat down firmly (3 s) and fastens it.",
       "tech_K wiggle 4 | tech_K push 3 | tech_K fasten 7"},
      {"atv_line", fuel, "tech_H clamps the hose (5 s), swaps the leaking fitting (40 s) and tests it for leaks (10 s).",
       "tech_H clamp 5 | tech_H swap 40 | tech_H test 10"},
      {"atv_line", f1_down, "arm_F1 is being serviced for the next 20 minutes, so tech_X covers its work.",
       "state arm_F1 unavailable until 1200 | " + f1_tasks_to_x},
      {"screw_cell", collision, "Back r1 away from the cover (4 s). Let the human inspect the edge, 7 s, then have r1 redo the placement.",
       "r1 move 4 | H inspect 7 | r1 redo 6"},
      {"screw_cell", r2_down, "r2 is broken; H screws the screw in by hand instead (15 s).", "state r2 unavailable | model screw_screw1 H 15"},
      {"screw_cell", lost, "r1 looks for the dropped screw with its camera for 5 s, then grabs another one from the feeder (4 s) and inserts it.",
       "r1 look 5 | r1 grab 4 | r1 insert 5"},
      {"screw_cell", lost, "The mobile platform delivers a box of screws, 25 s.", "m1 deliver 25"},
      {"atv_line", nut, "Have both robots at station J back off, 2 s.", "[arm_J1 move 2 & arm_J2 move 2]"},
      {"atv_line", bracket, "tech_X takes over placing the left arm while arm_E1 is down for 5 minutes.",
       "model E_place_arm_left tech_X 8 | state arm_E1 unavailable until 300"},
      {"atv_line", oil, "Pause arm_B2 for 30 s and let tech_X wipe the floor meanwhile (60 s).", "[arm_B2 wait 30 & tech_X wipe 60]"},
      {"atv_line", harness, "Every human at station I unplugs the harness connectors, 6 s.", "tech_I unplug 6"},
      {"atv_line", latch, "tech_K is called away for ten minutes; arm_K1 places the seat and tech_X fastens it (7 s).",
       "arm_K1 place 8 | tech_X fasten 7 | state tech_K unavailable until 600"},
  };
  return cases;
}

// How many of the cases read as the steps they ask for; every other one is a failure with what it gave.
int read_right(const std::vector<DevCase>& cases) {
  int good = 0;
  for (const auto& c : cases) {
    const auto& cell = test::example_cell(c.cell);
    auto request = test::request_for(cell, c.contingency);
    request.instruction = c.text;
    const auto proposal = generate::instruct(request);
    if (!proposal) {
      ADD_FAILURE() << proposal.error().str();
      continue;
    }
    const std::string got = describe(*proposal);
    if (matches(c.want, got))
      ++good;
    else
      ADD_FAILURE() << c.text << "\n  want: " << c.want << "\n  got:  " << got;
  }
  return good;
}

}  // namespace

TEST(GenerateInstructionDev, PlainLanguageGivesTheStepsAskedFor) {
  const int good = read_right(dev_set());
  std::cout << "dev set: " << good << "/" << dev_set().size() << " sentences gave the steps asked for\n";
}

TEST(GenerateInstructionDev, FreshPhrasingsGiveTheStepsAskedFor) {
  const int good = read_right(fresh_set());
  std::cout << "fresh set: " << good << "/" << fresh_set().size() << " sentences gave the steps asked for\n";
}
