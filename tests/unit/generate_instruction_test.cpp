// The offline instruction reader: plain structured instructions to procedures, and what it cannot read.
#include "generate_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/generate/instruction.hpp>
#include <mend/procedure/syntax.hpp>

using namespace mend;
using model::Category;

namespace {

generate::Proposal instruct(const model::Cell& cell, const model::Contingency& c, const std::string& text,
                            std::vector<generate::Example> examples = {}) {
  auto r = test::request_for(cell, c, std::move(examples));
  r.instruction = text;
  auto p = generate::instruct(r);
  EXPECT_TRUE(p) << (p ? "" : p.error().str());
  return p ? *p : generate::Proposal{};
}


const model::Contingency collision{.name = "part collision", .category = Category::motion, .failed = "place_cover",
                                   .agent = "r1"};

}  // namespace

TEST(GenerateInstruction, ThePapersInstructionReadsAsItsProcedure) {
  const auto& cell = test::example_cell("screw_cell");
  const auto proposal =
      instruct(cell, collision,
               "r1 slowly moves away from the platform (10 s). Then a human checks for damage, 6 s. Then r1 "
               "re-attempts the motion with a new plan.");
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto& c = proposal.candidates.front();
  EXPECT_EQ(procedure::print_code({c.procedure}), c.code);
  const std::string body = c.code.substr(c.code.find("def "));
  EXPECT_EQ(body,
            "def recovery_part_collision():\n"
            "    toolset.add_node(planning_node, \"recovery-part_collision\", \"sequential\")\n"
            "    toolset.add_node(\"recovery-part_collision\", \"recovery-move_away\", \"atomic\", agent=\"r1\", duration=10)\n"
            "    toolset.add_node(\"recovery-part_collision\", \"recovery-check_damage\", \"atomic\", agent=\"H\", duration=6)\n"
            "    toolset.add_node(\"recovery-part_collision\", \"recovery-reattempt_motion\", \"atomic\", agent=\"r1\", duration=6)\n")
      << c.code;
  // The third step's time is r1's for the failed task, and the reader says so.
  EXPECT_NE(test::notes_of(proposal).find("step 3: no duration given; 6 s estimated from r1's time for the failed task place_cover"),
            std::string::npos)
      << test::notes_of(proposal);
  EXPECT_LT(c.score, 1.0);
}

TEST(GenerateInstruction, ConcurrencyWordsMakeAParallelGroup) {
  const auto& cell = test::example_cell("screw_cell");
  for (const std::string text : {"r1 moves away (10 s). While r1 waits for clearance (5 s), the human checks for damage (6 s). "
                                 "Finally r1 re-attempts the motion (7 s).",
                                 "r1 moves away (10 s). r1 waits for clearance (5 s) while the human checks for damage (6 s). "
                                 "Finally r1 re-attempts the motion (7 s).",
                                 "r1 moves away (10 s). Then r1 waits for clearance (5 s). At the same time the human checks "
                                 "for damage (6 s). After that r1 re-attempts the motion (7 s)."}) {
    const auto proposal = instruct(cell, collision, text);
    ASSERT_TRUE(proposal.confident()) << text << "\n" << test::notes_of(proposal);
    const auto& p = proposal.candidates.front().procedure;
    ASSERT_EQ(p.operations.size(), 6u) << proposal.candidates.front().code;
    const auto& group = std::get<procedure::AddNode>(p.operations[2].op);
    EXPECT_EQ(group.type, "parallel");
    EXPECT_EQ(std::get<procedure::AddNode>(p.operations[3].op).parent.name, group.id);
    EXPECT_EQ(std::get<procedure::AddNode>(p.operations[4].op).parent.name, group.id);
    EXPECT_EQ(std::get<procedure::AddNode>(p.operations[5].op).id, "recovery-reattempt_motion");
    EXPECT_EQ(std::get<procedure::AddNode>(p.operations[5].op).parent.name, "recovery-part_collision");
  }
}

TEST(GenerateInstruction, AfterAndBeforeReorderTheirClauses) {
  const auto& cell = test::example_cell("screw_cell");
  const auto proposal = instruct(cell, collision,
                                 "After r1 moves away (10 s), the human checks for damage (6 s). r1 re-attempts the motion "
                                 "(7 s) after the human clears the workspace (3 s).");
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto tasks = test::atomic_tasks(proposal.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks[0].id, "recovery-move_away");
  EXPECT_EQ(tasks[1].id, "recovery-check_damage");
  EXPECT_EQ(tasks[2].id, "recovery-clear_workspace");
  EXPECT_EQ(tasks[3].id, "recovery-reattempt_motion");
  const auto before = instruct(cell, collision,
                               "Before r1 re-attempts the motion (7 s), the human checks for damage (6 s). r1 moves away "
                               "(2 s) before the human clears the workspace (3 s).");
  ASSERT_TRUE(before.confident()) << test::notes_of(before);
  const auto order = test::atomic_tasks(before.candidates.front().procedure);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0].id, "recovery-check_damage");
  EXPECT_EQ(order[1].id, "recovery-reattempt_motion");
  EXPECT_EQ(order[2].id, "recovery-move_away");
  EXPECT_EQ(order[3].id, "recovery-clear_workspace");
}

TEST(GenerateInstruction, RolesResolveToTheCellsAgents) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency stop{.name = "emergency stop at G", .category = Category::misc, .failed = "G_route_brake_lines",
                                .agent = "arm_G1"};
  const auto proposal = instruct(atv, stop,
                                 "The robot at station G waits for the reset (30 s). Meanwhile the technician at station H "
                                 "inspects the brake lines, 20 s. Then the other robot at station G checks the lines "
                                 "(5 s). Finally the robot restarts the routing.");
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto tasks = test::atomic_tasks(proposal.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks[0].agent, "arm_G1");  // two robots at G: the one the contingency concerns
  EXPECT_EQ(tasks[1].agent, "tech_H");
  EXPECT_EQ(tasks[2].agent, "arm_G2");
  EXPECT_EQ(tasks[3].agent, "arm_G1");
  EXPECT_EQ(tasks[3].duration, 16);  // arm_G1's time for G_route_brake_lines
  EXPECT_EQ(tasks[1].duration, 20);
}

TEST(GenerateInstruction, AgentStatesAndTakeovers) {
  const auto& cell = test::example_cell("screw_cell");
  const model::Contingency fault{.name = "r2 down", .category = Category::agent, .agent = "r2"};
  const auto proposal = instruct(cell, fault, "r2 is down. The human takes over the tasks of r2.");
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto& p = proposal.candidates.front().procedure;
  // In the order written; the takeover without a time takes r2's.
  ASSERT_EQ(p.operations.size(), 2u) << proposal.candidates.front().code;
  ASSERT_TRUE(std::holds_alternative<procedure::SetAgentState>(p.operations[0].op)) << proposal.candidates.front().code;
  EXPECT_EQ(std::get<procedure::SetAgentState>(p.operations[0].op).agent, "r2");
  EXPECT_EQ(std::get<procedure::SetAgentState>(p.operations[0].op).state, "unavailable");
  ASSERT_TRUE(std::holds_alternative<procedure::AddAgentModel>(p.operations[1].op));
  EXPECT_EQ(std::get<procedure::AddAgentModel>(p.operations[1].op),
            (procedure::AddAgentModel{"screw_screw1", "H", 7.0}));
  const auto timed = instruct(cell, fault, "r2 is unavailable for 2 min. H takes over screw_screw1 (12 s).");
  ASSERT_TRUE(timed.confident()) << test::notes_of(timed);
  const auto& q = timed.candidates.front().procedure;
  ASSERT_EQ(q.operations.size(), 2u);
  EXPECT_EQ(std::get<procedure::SetAgentState>(q.operations[0].op).until, 120);
  EXPECT_EQ(std::get<procedure::AddAgentModel>(q.operations[1].op).duration, 12);
}

TEST(GenerateInstruction, MissingDurationsAreEstimatedFromExamplesAndSaidSo) {
  const auto& cell = test::example_cell("screw_cell");
  const model::Contingency lost{.name = "screw lost", .category = Category::part, .failed = "insert_screw1"};
  const auto proposal = instruct(cell, lost, "The human scans the workspace. Then r1 picks a new screw.", test::generate_examples());
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto tasks = test::atomic_tasks(proposal.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].duration, 6);
  EXPECT_EQ(tasks[1].id, "recovery-pick_new_screw");
  EXPECT_EQ(tasks[1].duration, 8);
  EXPECT_NE(test::notes_of(proposal).find("from the example screw_cell_examples/recovery_screw_not_found (recovery-pick_new_screw)"),
            std::string::npos)
      << test::notes_of(proposal);
}

TEST(GenerateInstruction, WhatItCannotReadIsNamed) {
  const auto& cell = test::example_cell("screw_cell");
  struct Case {
    std::string text;
    std::string reason;
  };
  std::string many_steps = "r1 moves away (1 s)";  // one sentence of 100 steps
  for (int i = 0; i < 100; ++i) many_steps += " then r1 waits (1 s)";
  for (const auto& c : std::vector<Case>{
           {"The welder fixes the cover (5 s).", "'welder' is neither an agent of the cell (H, r1, r2, m1)"},
           {"r1 re-attempts the motion 3 times.", "'3 times' is a number but not a duration"},
           {"r1 waits (5 s) (6 s).", "2 durations for 1 action"},
           {"r1 picks and places the cover, 8 s.", "2 actions (pick, place) and one duration; give one each"},
           {"If the cover is scratched, H replaces it (20 s).",
            "step 1 (\"If the cover is scratched\"): a condition is not read (stopped at 'If the cover is scratched')"},
           {"r1 moves away (2 s). Then H does not touch the cover.", "step 2 (\"H does not touch the cover\"): a negation is not read"},
           {"r1 moves away (2 s). Then tech_Q checks it (3 s).", "step 2 (\"tech_Q checks it (3 s)\"): could not tell who: 'tech_Q'"},
           {"The robot that welds the frame moves away (2 s).", "'that welds the frame' names no task of the cell"},
           {"r1 waits until H has checked the cover (5 s).",
            "step 1 (\"r1 waits until H has checked the cover (5 s)\"): a step that lasts until another agent's step is not read "
            "(stopped at 'until H has checked the cover')"},
           {"H takes over the weld seam (5 s).", "'the weld seam' names no task of the cell"},
           {"", "the instruction holds no step"},
           {std::string(20000, 'x'), "the instruction is 20000 bytes"},
           {many_steps, "write one step, or a few joined by 'then', per sentence"}}) {
    const auto proposal = instruct(cell, collision, c.text);
    EXPECT_FALSE(proposal.confident()) << c.text;
    EXPECT_EQ(proposal.no_confident_reason.rfind("could not read: ", 0), 0u) << proposal.no_confident_reason;
    EXPECT_NE(proposal.no_confident_reason.find(c.reason), std::string::npos) << c.text << "\n" << proposal.no_confident_reason;
  }
}

TEST(GenerateInstruction, ARoleThatFitsSeveralAgentsIsNamedWithThem) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency stuck{.name = "engine stuck", .category = Category::motion, .failed = "B_insert_engine",
                                 .agent = "arm_B1"};
  const auto proposal = instruct(atv, stuck, "The robot moves away (5 s). Then the human inspects the engine (8 s).");
  EXPECT_FALSE(proposal.confident());
  EXPECT_NE(proposal.no_confident_reason.find("step 2 (\"the human inspects the engine (8 s)\"): could not tell who: 'the human' "
                                              "fits 8 agents (tech_A, tech_C, tech_E, tech_H, tech_I, tech_K, tech_L, tech_X); name one"),
            std::string::npos)
      << proposal.no_confident_reason;
  EXPECT_EQ(proposal.no_confident_reason.find("step 1"), std::string::npos) << "the robot is arm_B1, the one concerned";
}

TEST(GenerateInstruction, AReadingThatDoesNotValidateIsNotProposed) {
  const auto& cell = test::example_cell("screw_cell");
  // The mobile platform carries parts, r1 may not: the cell's transport rule refuses it.
  const auto proposal = instruct(cell, collision, "r1 carries the cover to station C (20 s).");
  EXPECT_FALSE(proposal.confident());
  EXPECT_NE(proposal.no_confident_reason.find("does not validate"), std::string::npos) << proposal.no_confident_reason;
}

TEST(GenerateInstruction, ATaskNamedInWordsIsFoundOrAskedAbout) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency nut{.name = "wheel nut jammed", .category = Category::motion, .failed = "J_fasten_wheel_fl",
                               .agent = "arm_J1"};
  // Four tasks fit "fastening a wheel" equally: the reader asks, naming them, and proposes nothing.
  const auto unclear = instruct(atv, nut, "arm_J1 retracts (2 s). Then tech_X takes over fastening a wheel.");
  EXPECT_FALSE(unclear.confident());
  EXPECT_NE(unclear.no_confident_reason.find("step 2 (\"tech_X takes over fastening a wheel\"): which task is 'fastening a wheel'? "
                                             "it fits J_fasten_wheel_fl, J_fasten_wheel_fr, J_fasten_wheel_rl, J_fasten_wheel_rr "
                                             "equally; name one"),
            std::string::npos)
      << unclear.no_confident_reason;
  // "front left" reads as the id's "fl"; no time given: arm_J1's, marked as estimated.
  const auto clear = instruct(atv, nut, "tech_X takes over fastening the front left wheel.");
  ASSERT_TRUE(clear.confident()) << test::notes_of(clear);
  const auto& p = clear.candidates.front().procedure;
  ASSERT_EQ(p.operations.size(), 1u) << clear.candidates.front().code;
  EXPECT_EQ(std::get<procedure::AddAgentModel>(p.operations[0].op), (procedure::AddAgentModel{"J_fasten_wheel_fl", "tech_X", 10.0}));
  EXPECT_NE(test::notes_of(clear).find("'fastening the front left wheel' read as the task J_fasten_wheel_fl"), std::string::npos)
      << test::notes_of(clear);
  EXPECT_NE(test::notes_of(clear).find("estimated"), std::string::npos) << test::notes_of(clear);
  EXPECT_LT(clear.candidates.front().score, 1.0);
}

TEST(GenerateInstruction, AnyVerbNamesATaskAndAnEstimateIsMarked) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency nut{.name = "wheel nut jammed", .category = Category::motion, .failed = "J_fasten_wheel_fl",
                               .agent = "arm_J1"};
  // An order with no subject goes to the agent concerned; a verb no task of the cell has gets the middle of
  // that agent's task times, and the note says so.
  const auto proposal = instruct(atv, nut, "Stop the arm. Then tech_X re-torques the nut to 120 Nm (20 s).");
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto tasks = test::atomic_tasks(proposal.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].id, "recovery-stop");
  EXPECT_EQ(tasks[0].agent, "arm_J1");
  EXPECT_EQ(tasks[1].id, "recovery-retorque_nut");
  EXPECT_EQ(tasks[1].duration, 20);  // "120 Nm" is a torque, not a duration
  EXPECT_NE(test::notes_of(proposal).find("step 1: no duration given; 8 s estimated from the median of arm_J1's"), std::string::npos)
      << test::notes_of(proposal);
}

TEST(GenerateInstruction, TimeAwayWithAndWithoutAReturn) {
  const auto& cell = test::example_cell("screw_cell");
  const model::Contingency fault{.name = "r2 down", .category = Category::agent, .agent = "r2"};
  auto request = test::request_for(cell, fault);
  model::ExecutionState state;
  state.now = 100;
  request.state = &state;
  for (const auto& [text, until] : std::vector<std::pair<std::string, std::optional<double>>>{
           {"r2 is out for about ten minutes.", 700},
           {"r2 goes offline for 90 s.", 190},
           {"r2 is down until further notice.", std::nullopt},
           {"Take r2 out of service for a couple of minutes.", 220},
           {"r2 will be back in 1 min 30 s.", 190}}) {
    request.instruction = text;
    const auto proposal = generate::instruct(request);
    ASSERT_TRUE(proposal && proposal->confident()) << text << "\n" << (proposal ? test::notes_of(*proposal) : proposal.error().str());
    const auto& p = proposal->candidates.front().procedure;
    ASSERT_EQ(p.operations.size(), 1u) << text;
    const auto& s = std::get<procedure::SetAgentState>(p.operations[0].op);
    EXPECT_EQ(s.agent, "r2") << text;
    EXPECT_EQ(s.state, "unavailable") << text;
    EXPECT_EQ(s.until, until) << text;
  }
}

TEST(GenerateInstruction, AgentsJoinedInTheSubjectAndAStationByItsIdAlone) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency shock{.name = "front shock leaking", .category = Category::part, .failed = "E_insert_front_shocks",
                                 .agent = "arm_E1"};
  // "tech_E and tech_X" is one subject: both remove the shock, at once; not a step of tech_E with no action.
  const auto both = instruct(atv, shock, "tech_E and tech_X remove the shock together, 8 s.");
  ASSERT_TRUE(both.confident()) << test::notes_of(both);
  const auto tasks = test::atomic_tasks(both.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 2u) << both.candidates.front().code;
  EXPECT_EQ(tasks[0].agent, "tech_E");
  EXPECT_EQ(tasks[1].agent, "tech_X");
  EXPECT_EQ(tasks[0].parent.name, tasks[1].parent.name);
  EXPECT_NE(tasks[0].parent.name.find("together"), std::string::npos) << both.candidates.front().code;
  // "the human at E": the station's id without the word "station".
  const auto at_e = instruct(atv, shock, "The human at E lifts the shock out (6 s).");
  ASSERT_TRUE(at_e.confident()) << test::notes_of(at_e);
  const auto lifted = test::atomic_tasks(at_e.candidates.front().procedure);
  ASSERT_EQ(lifted.size(), 1u);
  EXPECT_EQ(lifted[0].agent, "tech_E");
  EXPECT_EQ(lifted[0].id, "recovery-lift_out_shock");
}

TEST(GenerateInstruction, BeforeAGerundSoWithoutACommaAndAnEstimateForAnAgentWithNoTaskOfItsOwn) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency strap{.name = "tank strap torn", .category = Category::part, .failed = "H_fasten_tank_straps",
                                 .agent = "tech_H"};
  auto steps = [](const generate::Proposal& p) {
    std::vector<std::pair<std::string, double>> out;
    for (const auto& t : test::atomic_tasks(p.candidates.front().procedure)) out.emplace_back(t.id, t.duration.value_or(0));
    return out;
  };
  using Steps = std::vector<std::pair<std::string, double>>;
  const auto before = instruct(atv, strap, "tech_H inspects the tank for damage for about half a minute before fastening the new strap (12 s).");
  ASSERT_TRUE(before.confident()) << test::notes_of(before);
  EXPECT_EQ(steps(before), (Steps{{"recovery-inspect_tank", 30}, {"recovery-fasten_new_strap", 12}}));
  const auto so = instruct(atv, strap, "arm_H1 lifts the tank 2 cm (3 s) so tech_H can thread the strap under it (8 s).");
  ASSERT_TRUE(so.confident()) << test::notes_of(so);
  EXPECT_EQ(steps(so), (Steps{{"recovery-lift_tank", 3}, {"recovery-thread_strap", 8}}));
  // tech_X has no task in the task model: the humans' task times give the estimate, and the note says so.
  const auto brought = instruct(atv, strap, "tech_X brings a new strap from the store, then tech_H fastens it (12 s).");
  ASSERT_TRUE(brought.confident()) << test::notes_of(brought);
  EXPECT_NE(test::notes_of(brought).find("the median of the humans' "), std::string::npos) << test::notes_of(brought);
  EXPECT_NE(test::notes_of(brought).find("tech_X has no task of its own; check it"), std::string::npos) << test::notes_of(brought);
  EXPECT_LT(brought.candidates.front().score, 1.0);
}

TEST(GenerateInstruction, ARoleNamedByTaskWordsBeforeItOrBySomeone) {
  const auto& atv = test::example_cell("atv_line");
  const model::Contingency wheel{.name = "rear wheel off the hub", .category = Category::motion, .failed = "J_place_wheel_rr",
                                 .agent = "arm_J2"};
  // "the rear wheel robot": the robot that does the tasks "rear wheel" names best (arm_J2 places and fastens them).
  const auto rear = instruct(atv, wheel, "The rear wheel robot backs off; tech_X checks the hub studs (15 s).");
  ASSERT_TRUE(rear.confident()) << test::notes_of(rear);
  const auto tasks = test::atomic_tasks(rear.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].agent, "arm_J2");
  EXPECT_EQ(tasks[0].id, "recovery-move_away");
  // "someone from the repair cell" is a human there.
  const auto someone = instruct(atv, wheel, "Someone from the repair cell re-applies the VIN label, about 10 s.");
  ASSERT_TRUE(someone.confident()) << test::notes_of(someone);
  EXPECT_EQ(test::atomic_tasks(someone.candidates.front().procedure).front().agent, "tech_X");
}
