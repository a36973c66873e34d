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

// Whether `got` matches `want`, where "~" in `want` stands for any (estimated) duration, and a `want` of
// "?WORDS" asks for no procedure, with WORDS in the reason (a question or a message at the step).
bool matches(const std::string& want, const std::string& got) {
  if (want.starts_with("?")) return got.starts_with("(none: ") && got.find(want.substr(1)) != std::string::npos;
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

// Written as a new user of the ATV line would write them, before the reader was changed for them: other
// contingencies, other stations, other verbs; the counts before and after are in docs/generation.md.
const model::Contingency chain{.name = "drive chain off", .category = Category::part, .failed = "C_connect_drive_chain", .agent = "tech_C"};
const model::Contingency weld{.name = "weld crack", .category = Category::part, .failed = "A_inspect_welds", .agent = "tech_A"};
const model::Contingency lever{.name = "brake lever loose", .category = Category::task, .failed = "K_attach_brake_levers", .agent = "tech_K"};
const model::Contingency bleed{.name = "air in the brake lines", .category = Category::task, .failed = "G_bleed_brakes", .agent = "arm_G1"};
const model::Contingency fender{.name = "front fender cracked", .category = Category::part, .failed = "L_place_front_fender", .agent = "tech_L"};
const model::Contingency lights{.name = "light connector bent", .category = Category::part, .failed = "I_connect_lights", .agent = "tech_I"};
const model::Contingency agv_flat{.name = "agv battery flat", .category = Category::agent, .agent = "agv"};
const model::Contingency h1_down{.name = "arm_H1 fault", .category = Category::agent, .agent = "arm_H1"};
const model::Contingency k_away{.name = "tech_K called away", .category = Category::agent, .agent = "tech_K"};
const model::Contingency column{.name = "steering column misaligned", .category = Category::motion, .failed = "F_insert_steering_column", .agent = "arm_F1"};
const model::Contingency tank{.name = "fuel tank dropped", .category = Category::motion, .failed = "H_place_fuel_tank", .agent = "arm_H1"};
const model::Contingency mount{.name = "engine mount bolt stripped", .category = Category::task, .failed = "B_fasten_mount_left", .agent = "arm_B2"};
const model::Contingency axle{.name = "rear axle jammed", .category = Category::motion, .failed = "C_insert_rear_axle", .agent = "arm_C1"};
const model::Contingency caliper{.name = "rear caliper bolt missing", .category = Category::part, .failed = "G_fasten_rear_caliper", .agent = "arm_G2"};
const model::Contingency shock{.name = "right shock seized", .category = Category::part, .failed = "D_insert_shock_right", .agent = "arm_D2"};

const std::string k_tasks_to_x =
    "model K_fasten_handlebar tech_X 12 | model K_attach_throttle_lever tech_X 9 | model K_attach_brake_levers tech_X 11 | "
    "model K_place_seat tech_X 10 | model K_fasten_seat tech_X 7";

const std::vector<DevCase>& new_user_set() {
  static const std::vector<DevCase> cases{
      {"atv_line", chain, "tech_C lifts the chain back onto the sprocket (15 s), then tensions it, 10 s.", "tech_C lift 15 | tech_C tension 10"},
      {"atv_line", chain, "The technician at station C re-fits the drive chain; it takes about 20 seconds.", "tech_C refit 20"},
      {"atv_line", chain, "Have the roaming technician check the sprocket for wear (30 s) while tech_C waits.", "[tech_X check 30 & tech_C wait ~]"},
      {"atv_line", chain, "Please have tech_C re-tension the chain, 12 s.", "tech_C retension 12"},
      {"atv_line", weld, "tech_A marks the cracked weld, 5 s, and the platform carries the frame to station X (40 s).", "tech_A mark 5 | agv carry 40"},
      {"atv_line", weld, "The repair technician re-welds the seam for half an hour.", "tech_X reweld 1800"},
      {"atv_line", weld, "arm_A1 holds the frame steady while tech_X grinds the crack out (2 min).", "[arm_A1 hold ~ & tech_X grind 120]"},
      {"atv_line", lever, "tech_K tightens the brake lever bolts again, 6 s.", "tech_K tighten 6"},
      {"atv_line", lever, "Whoever attaches the brake levers re-attaches them.", "tech_K reattach ~"},
      {"atv_line", lever, "tech_K removes the lever (4 s), fits a new one (8 s) and tests the brake (5 s).", "tech_K remove 4 | tech_K fit 8 | tech_K test 5"},
      {"atv_line", bleed, "arm_G1 bleeds the brakes a second time.", "arm_G1 bleed ~"},
      {"atv_line", bleed, "The robot that bleeds the brakes stops, then the repair technician tops up the brake fluid (20 s) and arm_G1 bleeds them again (25 s).",
       "arm_G1 stop ~ | tech_X top 20 | arm_G1 bleed 25"},
      {"atv_line", bleed, "Both arms at station G step back, 3 s, so that tech_X can check the lines for air (45 s).",
       "[arm_G1 move 3 & arm_G2 move 3] | tech_X check 45"},
      {"atv_line", bleed, "tech_X tests the brakes.", "tech_X test ~"},
      {"atv_line", fender, "tech_L takes the cracked fender off (6 s) and the platform brings a new one, 30 s.", "tech_L take 6 | agv bring 30"},
      {"atv_line", fender, "tech_L places a new front fender, 12 s, and screws it down, 10 s.", "tech_L place 12 | tech_L screw 10"},
      {"atv_line", fender, "The human at station L throws away the broken fender.", "tech_L throw ~"},
      {"atv_line", fender, "tech_X takes over fastening a fender.", "?which task is"},
      {"atv_line", lights, "tech_I unplugs the light connector (3 s), straightens the pins with pliers (20 s) and plugs it back in (4 s).",
       "tech_I unplug 3 | tech_I straighten 20 | tech_I plug 4"},
      {"atv_line", lights, "tech_X takes over the connection of the lights (12 s).", "model I_connect_lights tech_X 12"},
      {"atv_line", lights, "The operator at station I swaps the connector, about a minute, then reconnects the lights.", "tech_I swap 60 | tech_I reconnect ~"},
      {"atv_line", agv_flat, "The agv is out of order until further notice.", "state agv unavailable"},
      {"atv_line", agv_flat, "The agv is charging for 20 minutes.", "state agv unavailable until 1200"},
      {"atv_line", agv_flat, "The AGV will be back in 15 min.", "state agv unavailable until 900"},
      {"atv_line", h1_down, "arm_H1 faults. tech_H takes over placing the fuel tank, 15 s.", "state arm_H1 unavailable | model H_place_fuel_tank tech_H 15"},
      {"atv_line", h1_down, "arm_H1 is down for 5 minutes and the repair technician does its tasks in the meantime.",
       "state arm_H1 unavailable until 300 | model H_pick_fuel_tank tech_X 7 | model H_place_fuel_tank tech_X 9"},
      {"atv_line", h1_down, "Switch off arm_H1. The human at station H takes over picking the fuel tank, 12 s.",
       "state arm_H1 unavailable | model H_pick_fuel_tank tech_H 12"},
      {"atv_line", h1_down, "arm_H1 will be out for roughly a quarter of an hour.", "state arm_H1 unavailable until 900"},
      {"atv_line", k_away, "tech_K has to leave for about twenty minutes; tech_X covers for him.", "state tech_K unavailable until 1200 | " + k_tasks_to_x},
      {"atv_line", k_away, "The human at station K is gone until further notice.", "state tech_K unavailable"},
      {"atv_line", k_away, "tech_K goes on lunch break for 45 minutes.", "state tech_K unavailable until 2700"},
      {"atv_line", column, "arm_F1 pulls the steering column out (5 s), realigns it (4 s) and inserts it again.", "arm_F1 pull 5 | arm_F1 realign 4 | arm_F1 insert 12"},
      {"atv_line", column, "The robot at station F backs away 2 s; the repair technician guides the column in by hand, 25 s.", "arm_F1 move 2 | tech_X guide 25"},
      {"atv_line", column, "Freeze arm_F1 for 10 s, then let it re-insert the steering column.", "arm_F1 wait 10 | arm_F1 reinsert 12"},
      {"atv_line", tank, "arm_H1 picks up the dropped tank and places it again, 7 s and 9 s.", "arm_H1 pick 7 | arm_H1 place 9"},
      {"atv_line", tank, "tech_H looks the tank over for dents, about 40 seconds.", "tech_H look 40"},
      {"atv_line", tank, "Every agent at station H stops for 5 s.", "[arm_H1 stop 5 & tech_H stop 5]"},
      {"atv_line", mount, "arm_B2 backs the bolt out (3 s), arm_B1 holds the engine (10 s) and arm_B2 fastens a new bolt.",
       "arm_B2 back 3 | arm_B1 hold 10 | arm_B2 fasten 6"},
      {"atv_line", mount, "The technician from station X re-taps the thread, 90 seconds; meanwhile arm_B2 idles.", "[tech_X retap 90 & arm_B2 wait ~]"},
      {"atv_line", mount, "arm_B1 fastens the left engine mount instead of arm_B2 (7 s).", "arm_B1 fasten 7"},
      {"atv_line", axle, "arm_C1 wiggles the axle free, about 5 s, then inserts it again at lower speed, 15 s.", "arm_C1 wiggle 5 | arm_C1 insert 15"},
      {"atv_line", axle, "Halt every robot at station C.", "arm_C1 halt ~"},
      {"atv_line", axle, "tech_C greases the axle splines for 30 s after arm_C1 has pulled the axle back (4 s).", "arm_C1 pull 4 | tech_C grease 30"},
      // A stationary robot may not move parts on the ATV line: the reading does not validate and is not offered.
      {"atv_line", caliper, "arm_G2 fetches a new bolt from the feeder (6 s) and fastens the rear caliper again.", "?only humans and mobile agents move parts"},
      {"atv_line", caliper, "The roaming technician hands a spare bolt to arm_G2, 20 s.", "tech_X hand 20"},
      {"atv_line", caliper, "Whoever mounts the rear caliper checks it is seated, 4 s.", "arm_G2 check 4"},
      {"atv_line", latch, "The robot that fastens the seat retracts.", "?no agent"},
      {"atv_line", latch, "Whoever fastens the seat holds the latch open for 3 s while arm_K1 lifts the seat (4 s).", "[tech_K hold 3 & arm_K1 lift 4]"},
      {"atv_line", shock, "Every robot at station D stops, then tech_X checks the right shock (20 s).", "[arm_D1 stop ~ & arm_D2 stop ~] | tech_X check 20"},
      {"atv_line", shock, "arm_D2 twists the shock loose (5 s), draws it out (4 s) and discards it.", "arm_D2 twist 5 | arm_D2 draw 4 | arm_D2 discard ~"},
      {"atv_line", shock, "Next, arm_D2 re-inserts a new right shock, about 10 s.", "arm_D2 reinsert 10"},
      {"atv_line", shock, "arm_D1 takes over inserting the right shock (9 s) while arm_D2 is repaired for 10 minutes.",
       "model D_insert_shock_right arm_D1 9 | state arm_D2 unavailable until 600"},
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

TEST(GenerateInstructionDev, ANewUsersWordingGivesTheStepsAskedFor) {
  const int good = read_right(new_user_set());
  std::cout << "new user's set: " << good << "/" << new_user_set().size() << " sentences gave the steps asked for\n";
}
