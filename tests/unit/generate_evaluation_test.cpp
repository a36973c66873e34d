// Held-back evaluation of the offline generators: contingencies that are NOT among the examples of
// tests/data/generate/, several per category, on the project's example cells. A case succeeds when the best
// candidate is valid, applies, and has the properties the case states (checked here by code); a "none" case
// succeeds when the generator declines with a reason. The success rate per category is printed; the test fails
// when a category falls below the bar.
#include "generate_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/apply.hpp>

#include <algorithm>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace mend;
using model::Category;

namespace {

struct Applied {
  const model::Cell& cell;
  const model::Contingency& contingency;
  const procedure::Procedure& procedure;
  const procedure::ApplyResult& result;
  std::vector<procedure::AddNode> tasks;
};

// A property: empty when it holds, else what is wrong.
using Property = std::function<std::string(const Applied&)>;

std::string words_of(const procedure::AddNode& t) { return t.id + " by " + t.agent.value_or("?"); }

bool starts_with_any(const std::string& id, std::initializer_list<std::string_view> verbs) {
  const std::string rest = id.starts_with("recovery-") ? id.substr(9) : id;
  return std::ranges::any_of(verbs, [&](std::string_view v) { return rest.starts_with(v); });
}

// The agent the contingency concerns does a task starting with one of the verbs (and, when given, taking
// `seconds`).
Property involved_does(std::initializer_list<std::string_view> verbs, std::optional<double> seconds = {}) {
  std::vector<std::string_view> list(verbs);
  return [list, seconds](const Applied& a) -> std::string {
    for (const auto& t : a.tasks)
      if (t.agent == a.contingency.agent &&
          std::ranges::any_of(list, [&](std::string_view v) { return starts_with_any(t.id, {v}); }) &&
          (!seconds || t.duration == *seconds))
        return "";
    return "no task by " + a.contingency.agent + " starting with " + std::string(list.front()) +
           (seconds ? " taking " + std::to_string(*seconds) + " s" : "");
  };
}

// A re-attempt of the failed task by the agent concerned, taking its time in the task model.
Property redoes_failed_task() {
  return [](const Applied& a) -> std::string {
    const auto failed = *a.cell.find_node(a.contingency.failed);
    const auto agent = *a.cell.find_agent(a.contingency.agent);
    const double seconds = a.cell.capability(failed, agent)->duration->mean();
    for (const auto& t : a.tasks)
      if (t.agent == a.contingency.agent && starts_with_any(t.id, {"reattempt", "retry", "redo", "restart", "repeat"}) &&
          t.duration == seconds)
        return "";
    return "no re-attempt of " + a.contingency.failed + " by " + a.contingency.agent + " taking its " +
           std::to_string(seconds) + " s";
  };
}

Property some_task_by(model::AgentKind kind) {
  return [kind](const Applied& a) -> std::string {
    for (const auto& t : a.tasks)
      if (a.cell.agent(*a.cell.find_agent(*t.agent)).kind == kind) return "";
    return "no task by a " + std::string(model::to_string(kind));
  };
}

Property mentions(std::string word) {
  return [word](const Applied& a) -> std::string {
    for (const auto& t : a.tasks)
      if (t.id.find(word) != std::string::npos) return "";
    return "no task id mentions " + word;
  };
}

Property never_mentions(std::string word) {
  return [word](const Applied& a) -> std::string {
    for (const auto& t : a.tasks)
      if (t.id.find(word) != std::string::npos) return words_of(t) + " still names " + word;
    return "";
  };
}

// Agent faults: the agent is away and nothing is left that no one can do.
Property agent_replaced() {
  return [](const Applied& a) -> std::string {
    const bool away = std::ranges::any_of(a.result.diff.agent_states, [&](const procedure::AgentStateChange& s) {
      return s.agent == a.contingency.agent && s.to == "unavailable";
    });
    if (!away) return a.contingency.agent + " is not made unavailable";
    if (!a.result.newly_blocked.empty()) return "blocked: " + a.result.newly_blocked.front();
    for (const auto& m : a.result.diff.agent_models)
      if (m.agent == a.contingency.agent) return "work handed to the faulty agent itself";
    return "";
  };
}

// No added task goes to the agent the contingency concerns (an agent fault).
Property failed_agent_idle() {
  return [](const Applied& a) -> std::string {
    for (const auto& t : a.tasks)
      if (t.agent == a.contingency.agent) return words_of(t) + " goes to the faulty agent";
    return "";
  };
}

Property task_count(std::size_t n) {
  return [n](const Applied& a) -> std::string {
    return a.tasks.size() == n ? "" : std::to_string(a.tasks.size()) + " tasks, not " + std::to_string(n);
  };
}

struct Case {
  std::string category;  // agent task motion part misc, or none (the generator must decline)
  std::string cell;
  model::Contingency contingency;
  std::vector<Property> properties;
  std::string instruction;  // for the instruction reader
};

// Empty when the case succeeds, else why not.
std::string judge(const Case& c, const std::expected<generate::Proposal, model::Error>& proposal) {
  if (!proposal) return "error: " + proposal.error().str();
  if (c.category == "none")
    return proposal->confident() ? "proposed " + proposal->candidates.front().procedure.name + " for a case with no fit"
           : proposal->no_confident_reason.empty() ? "declined without a reason"
                                                   : "";
  if (!proposal->confident()) return "no confident procedure: " + proposal->no_confident_reason;
  const auto& best = proposal->candidates.front();
  if (!best.valid()) return "invalid: " + best.diagnostics.str();
  const auto& cell = test::example_cell(c.cell);
  auto applied = procedure::apply(best.procedure, cell, {});
  if (!applied) return "does not apply: " + applied.error().str();
  const Applied a{cell, c.contingency, best.procedure, *applied, test::atomic_tasks(best.procedure)};
  for (const auto& property : c.properties)
    if (auto wrong = property(a); !wrong.empty()) return wrong + "\n" + best.code;
  return "";
}

struct Tally {
  int cases = 0;
  int successes = 0;
};

// Runs every case, prints one line per failure and the table, returns the tally per category.
std::map<std::string, Tally> evaluate(const std::string& generator, const std::vector<Case>& cases,
                                      const std::function<std::expected<generate::Proposal, model::Error>(const Case&)>& run) {
  std::map<std::string, Tally> tally;
  for (const auto& c : cases) {
    const auto proposal = run(c);
    const std::string wrong = judge(c, proposal);
    ++tally[c.category].cases;
    if (wrong.empty())
      ++tally[c.category].successes;
    std::cout << (wrong.empty() ? "  ok   " : "  FAIL ") << c.category << " '" << c.contingency.name << "': ";
    if (proposal && proposal->confident()) {
      const auto& best = proposal->candidates.front();
      std::cout << best.procedure.name << " (" << best.procedure.operations.size() << " operations, score "
                << model::format_number(best.score, 2)
                << (best.example_id.empty() ? std::string() : ", from " + best.example_id) << ")";
    } else if (proposal) {
      std::cout << "declined: " << model::excerpt(proposal->no_confident_reason, 110);
    }
    std::cout << (wrong.empty() ? "" : "\n    " + wrong) << "\n";
  }
  std::ostringstream table;
  table << generator << " on held-back contingencies (success = valid, applies, has the stated properties):\n";
  int all = 0, ok = 0;
  for (const auto& [category, t] : tally) {
    table << "  " << std::left << std::setw(8) << category << std::right << std::setw(3) << t.successes << " / "
          << t.cases << "  " << std::setw(5) << std::fixed << std::setprecision(1)
          << 100.0 * t.successes / t.cases << " %\n";
    all += t.cases;
    ok += t.successes;
  }
  table << "  " << std::left << std::setw(8) << "all" << std::right << std::setw(3) << ok << " / " << all << "  "
        << std::setw(5) << std::fixed << std::setprecision(1) << 100.0 * ok / all << " %\n";
  std::cout << table.str();
  return tally;
}

// Contingencies that are not among the examples (their names, failed tasks and parts differ from every example's).
std::vector<Case> case_based_cases() {
  using model::AgentKind;
  return {
      // part
      {"part", "atv_line", {.name = "wheel rr defective", .category = Category::part, .failed = "J_fasten_wheel_rr",
                            .agent = "arm_J2", .part = "wheel_rr", .description = "the rear right rim is cracked"},
       {involved_does({"place"}, 6), involved_does({"fasten"}, 10), mentions("wheel_rr"), never_mentions("wheel_fl")}},
      {"part", "atv_line", {.name = "transmission leak", .category = Category::part, .failed = "C_fasten_transmission",
                            .agent = "tech_C", .part = "transmission", .description = "oil seeps from the transmission case"},
       {some_task_by(AgentKind::human), never_mentions("engine"), task_count(3)}},
      {"part", "atv_line", {.name = "wheel fr defective", .category = Category::part, .failed = "J_fasten_wheel_fr",
                            .agent = "arm_J1", .part = "wheel_fr"},
       {involved_does({"remove"}), mentions("wheel_fr"), never_mentions("wheel_fl")}},
      {"part", "screw_cell", {.name = "screw missing", .category = Category::part, .failed = "screw_screw1",
                              .agent = "r2", .description = "no screw is found for the screwing step"},
       {some_task_by(AgentKind::human), involved_does({"pick"})}},
      // motion
      {"motion", "screw_cell", {.name = "screw collision", .category = Category::motion, .failed = "insert_screw1",
                                .agent = "r1", .description = "the screw hits the cover's edge"},
       {involved_does({"move"}), redoes_failed_task(), some_task_by(AgentKind::human)}},
      {"motion", "atv_line", {.name = "shock collision", .category = Category::motion, .failed = "D_insert_shock_left",
                              .agent = "arm_D1", .description = "the shock touches the swing arm on insertion"},
       {involved_does({"move"}), redoes_failed_task()}},
      {"motion", "atv_line", {.name = "caliper misaligned", .category = Category::motion,
                              .failed = "G_mount_front_calipers", .agent = "arm_G1"},
       {involved_does({"move"}), redoes_failed_task()}},
      {"motion", "atv_line", {.name = "steering column collision", .category = Category::motion,
                              .failed = "F_insert_steering_column", .agent = "arm_F1"},
       {involved_does({"move"}), redoes_failed_task()}},
      // agent
      {"agent", "atv_line", {.name = "arm_J2 gripper fault", .category = Category::agent, .agent = "arm_J2"},
       {agent_replaced(), failed_agent_idle()}},
      {"agent", "screw_cell", {.name = "r1 power loss", .category = Category::agent, .agent = "r1"},
       {agent_replaced(), failed_agent_idle()}},
      {"agent", "atv_line", {.name = "tech_E sick", .category = Category::agent, .agent = "tech_E",
                             .description = "the technician at station E goes home"},
       {agent_replaced(), failed_agent_idle()}},
      {"agent", "atv_line", {.name = "arm_G2 vision fault", .category = Category::agent, .agent = "arm_G2"},
       {agent_replaced(), failed_agent_idle()}},
      // task
      {"task", "atv_line", {.name = "vent hose not seated", .category = Category::task, .failed = "H_connect_vent_hose",
                            .agent = "tech_H"},
       {redoes_failed_task(), never_mentions("fuel_line")}},
      {"task", "atv_line", {.name = "brake switch not seated", .category = Category::task,
                            .failed = "I_connect_brake_switch", .agent = "tech_I"},
       {redoes_failed_task(), mentions("brake_switch")}},
      {"task", "atv_line", {.name = "rear axle bolt loose", .category = Category::task, .failed = "C_fasten_rear_axle",
                            .agent = "tech_C"},
       {redoes_failed_task()}},
      // misc
      {"misc", "atv_line", {.name = "light curtain tripped", .category = Category::misc, .failed = "J_fasten_wheel_fl",
                            .agent = "arm_J1"},
       {involved_does({"wait"}), redoes_failed_task()}},
      {"misc", "screw_cell", {.name = "safety stop", .category = Category::misc, .failed = "insert_screw1",
                              .agent = "r1"},
       {involved_does({"wait"}), redoes_failed_task(), some_task_by(AgentKind::human)}},
      {"misc", "atv_line", {.name = "power dip at station F", .category = Category::misc,
                            .failed = "F_fasten_steering_column", .agent = "arm_F1"},
       {involved_does({"wait"}), redoes_failed_task()}},
      // none: nothing among the examples fits, so the generator must decline
      {"none", "screw_cell", {.name = "r1 power loss", .category = {}, .description = "the cell's lights flicker"}, {}},
      {"none", "atv_line", {.name = "some robot stopped", .category = Category::agent}, {}},
      {"none", "screw_cell", {.name = "m1 battery low", .category = Category::agent, .agent = "m1"}, {},
       "only-kinds"},
  };
}

}  // namespace

TEST(GenerateEvaluation, CaseBasedOnHeldBackContingencies) {
  const auto examples = test::generate_examples();
  auto cases = case_based_cases();
  auto tally = evaluate("case-based", cases, [&](const Case& c) {
    auto examples_here = examples;
    // "only-kinds": examples of other categories only, so nothing fits the contingency's category.
    if (c.instruction == "only-kinds")
      std::erase_if(examples_here, [&](const generate::Example& e) { return e.contingency.category == c.contingency.category; });
    auto r = test::request_for(test::example_cell(c.cell), c.contingency, examples_here);
    return generate::propose(r);
  });
  for (const auto& [category, t] : tally) {
    EXPECT_GE(t.cases, 3) << category;
    EXPECT_EQ(t.successes, t.cases) << category << ": see the failures printed above";
  }
}

namespace {

std::vector<Case> instruction_cases() {
  using model::AgentKind;
  const model::Contingency screw_jam{.name = "screw jammed", .category = Category::motion, .failed = "insert_screw1", .agent = "r1"};
  return {
      {"motion", "screw_cell", screw_jam,
       {involved_does({"move"}, 4), redoes_failed_task(), some_task_by(AgentKind::human), task_count(3)},
       "r1 moves away from the cover (4 s). Then the human clears the jammed screw, 8 s. Finally r1 "
       "re-attempts the insertion."},
      {"motion", "atv_line", {.name = "caliper misaligned", .category = Category::motion,
                              .failed = "G_mount_front_calipers", .agent = "arm_G1"},
       {involved_does({"move"}, 5), redoes_failed_task(), task_count(3)},
       "The robot at station G moves away (5 s). Then the other robot at station G inspects the caliper (6 s). "
       "Then arm_G1 retries the mounting."},
      {"part", "atv_line", {.name = "wheel rl defective", .category = Category::part, .failed = "J_fasten_wheel_rl",
                            .agent = "arm_J2", .part = "wheel_rl"},
       {involved_does({"place"}, 6), involved_does({"remove"}, 8), task_count(3)},
       "arm_J2 removes the wheel (8 s). Then tech_X inspects the hub (10 s). Then arm_J2 places a new wheel."},
      {"part", "screw_cell", {.name = "screw lost", .category = Category::part, .failed = "insert_screw1", .agent = "r1"},
       {involved_does({"pick"}, 8), some_task_by(AgentKind::human)},
       "The human scans the workspace for the screw. Then r1 picks a new screw."},
      {"agent", "screw_cell", {.name = "r2 controller fault", .category = Category::agent, .agent = "r2"},
       {agent_replaced(), failed_agent_idle()},
       "r2 is down. The human takes over the tasks of r2."},
      {"agent", "atv_line", {.name = "arm_B2 fault", .category = Category::agent, .agent = "arm_B2"},
       {agent_replaced(), failed_agent_idle()},
       "arm_B2 is out of service. arm_B1 takes over arm_B2's tasks."},
      {"task", "atv_line", {.name = "vent hose loose", .category = Category::task, .failed = "H_connect_vent_hose",
                            .agent = "tech_H"},
       {redoes_failed_task(), involved_does({"disconnect"}, 3)},
       "tech_H disconnects the vent hose (3 s), then it re-attempts the connection."},
      {"task", "screw_cell", {.name = "screw cross-threaded", .category = Category::task, .failed = "screw_screw1",
                              .agent = "r2"},
       {redoes_failed_task(), some_task_by(AgentKind::human)},
       "The human unscrews the screw (6 s). After that the robot retries the screwing."},
      {"misc", "atv_line", {.name = "emergency stop at G", .category = Category::misc, .failed = "G_route_brake_lines",
                            .agent = "arm_G1"},
       {involved_does({"wait"}, 30), redoes_failed_task(), task_count(3)},
       "The robot at station G waits for the reset (30 s). Meanwhile the technician at station H inspects the brake "
       "lines, 20 s. Finally the robot restarts the routing."},
      {"misc", "screw_cell", {.name = "intrusion", .category = Category::misc, .failed = "place_cover", .agent = "r1"},
       {involved_does({"wait"}, 12), redoes_failed_task()},
       "While r1 waits for clearance (12 s), the human checks the workspace (5 s). Then r1 restarts the placing."},
      // none: an instruction it cannot read must give no procedure
      {"none", "screw_cell", screw_jam, {}, "The welder grinds the burr off (5 s)."},
      {"none", "atv_line", {.name = "engine stuck", .category = Category::motion, .failed = "B_insert_engine",
                            .agent = "arm_B1"},
       {}, "The human inspects the engine (8 s)."},
      {"none", "screw_cell", screw_jam, {}, "r1 wiggles the screw twice."},
  };
}

}  // namespace

TEST(GenerateEvaluation, InstructionReaderOnHeldBackInstructions) {
  const auto examples = test::generate_examples();
  auto cases = instruction_cases();
  auto tally = evaluate("instruction reader", cases, [&](const Case& c) {
    auto r = test::request_for(test::example_cell(c.cell), c.contingency, examples);
    r.instruction = c.instruction;
    return generate::instruct(r);
  });
  for (const auto& [category, t] : tally) {
    EXPECT_GE(t.cases, 2) << category;
    EXPECT_EQ(t.successes, t.cases) << category << ": see the failures printed above";
  }
}
