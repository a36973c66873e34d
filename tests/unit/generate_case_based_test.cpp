// The case-based generator: adapting examples to new contingencies on the project's example cells.
#include "generate_fixtures.hpp"

#include <gtest/gtest.h>

#include <mend/generate/case_based.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/procedure/validate.hpp>

using namespace mend;
using model::Category;

namespace {

generate::Proposal proposal_for(const generate::Request& r) {
  auto p = generate::propose(r);
  EXPECT_TRUE(p) << (p ? "" : p.error().str());
  return p ? *p : generate::Proposal{};
}


}  // namespace

TEST(GenerateCaseBased, EveryTestExampleValidatesOnItsCell) {
  const auto examples = test::generate_examples();
  ASSERT_GE(examples.size(), 12u);
  std::map<Category, int> per_category;
  for (const auto& e : examples) {
    auto p = generate::parse_example(e);
    ASSERT_TRUE(p) << p.error().str();
    const auto found = procedure::validate(*p, test::example_cell(e.cell), nullptr);
    EXPECT_FALSE(found.has_errors()) << e.id << "\n" << found.str();
    ASSERT_TRUE(e.contingency.category) << e.id;
    ++per_category[*e.contingency.category];
  }
  for (auto c : {Category::agent, Category::task, Category::motion, Category::part, Category::misc})
    EXPECT_GE(per_category[c], 2) << model::to_string(c);
}

TEST(GenerateCaseBased, AMotionProcedureAdaptsToAnotherTaskOfTheSameCell) {
  const auto& cell = test::example_cell("screw_cell");
  auto r = test::request_for(cell, {.name = "screw collision", .category = Category::motion, .failed = "insert_screw1",
                                    .agent = "r1", .description = "the screw hits the cover's edge"});
  const auto proposal = proposal_for(r);
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  // The paper's Fig. 6 (part collision) ranks first; the ATV's engine collision failed an insert too, but its
  // inspection of the frame rail is not about this contingency: it is left out, and its confidence drops.
  ASSERT_EQ(proposal.candidates.size(), 2u) << test::notes_of(proposal);
  const auto& fig6 = proposal.candidates[0];
  EXPECT_EQ(fig6.example_id, "screw_cell_examples/recovery_part_collision") << test::notes_of(proposal);
  EXPECT_EQ(proposal.candidates[1].example_id, "atv_line_examples/recovery_engine_collision");
  EXPECT_GT(fig6.score, proposal.candidates[1].score);
  EXPECT_TRUE(fig6.valid());
  EXPECT_EQ(fig6.procedure.name, "recovery_screw_collision");
  const auto tasks = test::atomic_tasks(fig6.procedure);
  ASSERT_EQ(tasks.size(), 3u) << fig6.code;
  EXPECT_EQ(tasks[0].id, "recovery-move_away");
  EXPECT_EQ(tasks[0].agent, "r1");
  EXPECT_EQ(tasks[1].agent, "H");
  EXPECT_EQ(tasks[2].id, "recovery-reattempt_motion");
  EXPECT_EQ(tasks[2].agent, "r1");
  EXPECT_EQ(tasks[2].duration, 5) << "a re-attempt takes the failed task's time in the task model";
  EXPECT_EQ(fig6.procedure.contingency, r.contingency);
  EXPECT_NE(fig6.code.find("# contingency.failed: \"insert_screw1\""), std::string::npos) << fig6.code;
  // Across cells: the ATV's arm_B1 (the agent concerned) is r1; the re-attempt names the new failed task.
  const auto engine = test::atomic_tasks(proposal.candidates[1].procedure);
  ASSERT_EQ(engine.size(), 2u) << proposal.candidates[1].code;
  EXPECT_EQ(engine[0].agent, "r1");
  EXPECT_EQ(engine[1].id, "recovery-reattempt_insert_screw1");
  EXPECT_EQ(engine[1].duration, 5);
  EXPECT_TRUE(std::ranges::any_of(proposal.candidates[1].notes, [](const std::string& n) {
    return n.starts_with("left out recovery-inspect_frame_rail");
  })) << test::notes_of(proposal);
  for (const auto& c : proposal.candidates) {
    EXPECT_GE(c.score, generate::CaseBasedGenerator::min_confidence);
    EXPECT_LE(c.score, 1.0);
  }
}

TEST(GenerateCaseBased, AgentsMapByRoleKindAndStationAcrossCells) {
  const auto& atv = test::example_cell("atv_line");
  // Only the screw cell's motion example: its r1 (the agent the contingency concerns) becomes arm_D1.
  std::vector<generate::Example> screw_only;
  for (const auto& e : test::generate_examples())
    if (e.cell == "screw_cell") screw_only.push_back(e);
  auto r = test::request_for(atv, {.name = "shock collision", .category = Category::motion,
                                   .failed = "D_insert_shock_left", .agent = "arm_D1"},
                             screw_only);
  const auto proposal = proposal_for(r);
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto tasks = test::atomic_tasks(proposal.candidates.front().procedure);
  ASSERT_EQ(tasks.size(), 3u);
  EXPECT_EQ(tasks[0].agent, "arm_D1");
  EXPECT_EQ(atv.agent(*atv.find_agent(*tasks[1].agent)).kind, model::AgentKind::human);
  EXPECT_EQ(tasks[2].agent, "arm_D1");
  EXPECT_EQ(tasks[2].duration, 9);
  // Without a way to see the screw cell its agents cannot be placed in the ATV cell (a contingency described
  // like the example's, so that it is close enough to try).
  r.contingency.name = "part collision";
  r.contingency.description = "the cover hits the plate while the robot places it";
  r.example_cell = nullptr;
  const auto blind = proposal_for(r);
  EXPECT_FALSE(blind.confident());
  EXPECT_NE(blind.no_confident_reason.find("is not in cell 'atv_line'"), std::string::npos) << blind.no_confident_reason;
}

TEST(GenerateCaseBased, PartIdsAndDurationsComeFromTheNewContingencyAndTheTaskModel) {
  const auto& atv = test::example_cell("atv_line");
  auto r = test::request_for(atv, {.name = "wheel rr defective", .category = Category::part,
                                   .failed = "J_fasten_wheel_rr", .agent = "arm_J2", .part = "wheel_rr"});
  const auto proposal = proposal_for(r);
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto& best = proposal.candidates.front();
  EXPECT_EQ(best.example_id, "atv_line_examples/recovery_wheel_fl_defective") << test::notes_of(proposal);
  const auto tasks = test::atomic_tasks(best.procedure);
  ASSERT_EQ(tasks.size(), 3u);
  EXPECT_EQ(tasks[0].id, "recovery-remove_wheel_rr");
  EXPECT_EQ(tasks[1].id, "recovery-place_new_wheel_rr");
  EXPECT_EQ(tasks[1].duration, 6);   // J_place_wheel_rr by arm_J2
  EXPECT_EQ(tasks[2].duration, 10);  // J_fasten_wheel_rr by arm_J2
  for (const auto& t : tasks) EXPECT_EQ(t.agent, "arm_J2");
  EXPECT_EQ(best.code.find("wheel_fl"), std::string::npos) << best.code;
}

TEST(GenerateCaseBased, AnAgentFaultHandsTheAgentsWorkToALikeAgent) {
  const auto& atv = test::example_cell("atv_line");
  auto r = test::request_for(atv, {.name = "arm_J2 gripper fault", .category = Category::agent, .agent = "arm_J2"});
  const auto proposal = proposal_for(r);
  ASSERT_TRUE(proposal.confident()) << test::notes_of(proposal);
  const auto& best = proposal.candidates.front();
  EXPECT_EQ(best.example_id, "atv_line_examples/recovery_arm_d2_controller_fault") << test::notes_of(proposal);
  auto applied = procedure::apply(best.procedure, atv, {});
  ASSERT_TRUE(applied) << applied.error().str();
  EXPECT_TRUE(applied->newly_blocked.empty()) << "nothing may be left without an agent";
  ASSERT_EQ(applied->diff.agent_states.size(), 1u);
  EXPECT_EQ(applied->diff.agent_states[0].agent, "arm_J2");
  // arm_J2's four wheel tasks (J_check_wheel_torque has arm_J1 already), at the example's 1.2 times arm_J2's time.
  ASSERT_EQ(applied->diff.agent_models.size(), 4u) << best.code;
  for (const auto& op : best.procedure.operations)
    if (const auto* m = std::get_if<procedure::AddAgentModel>(&op.op)) {
      EXPECT_EQ(m->agent, "arm_J1");
      const auto own = atv.capability(*atv.find_node(m->task), *atv.find_agent("arm_J2"))->duration->mean();
      EXPECT_NEAR(*m->duration, own * 1.2, 1e-9) << m->task;
    }
}

TEST(GenerateCaseBased, NothingCloseGivesNoConfidentProcedureWithTheReason) {
  const auto& cell = test::example_cell("screw_cell");
  std::vector<generate::Example> motion_and_part;
  for (const auto& e : test::generate_examples())
    if (e.contingency.category == Category::motion || e.contingency.category == Category::part) motion_and_part.push_back(e);
  auto r = test::request_for(cell, {.name = "r1 power loss", .category = Category::agent, .agent = "r1"}, motion_and_part);
  const auto proposal = proposal_for(r);
  EXPECT_FALSE(proposal.confident());
  EXPECT_NE(proposal.no_confident_reason.find("category motion, not agent"), std::string::npos) << proposal.no_confident_reason;
  EXPECT_NE(proposal.no_confident_reason.find("category part, not agent"), std::string::npos) << proposal.no_confident_reason;
  r.examples.clear();
  EXPECT_EQ(proposal_for(r).no_confident_reason, "no example procedures to adapt");
  // An agent fault for a contingency naming no agent: the example does not adapt, and says why.
  auto nameless = test::request_for(cell, {.name = "some robot stopped", .category = Category::agent});
  const auto refused = proposal_for(nameless);
  EXPECT_FALSE(refused.confident());
  EXPECT_NE(refused.no_confident_reason.find("names no agent"), std::string::npos) << refused.no_confident_reason;
}

TEST(GenerateCaseBased, TheSameRequestGivesTheSameProposal) {
  const auto& atv = test::example_cell("atv_line");
  auto r = test::request_for(atv, {.name = "brake switch not seated", .category = Category::task,
                                   .failed = "I_connect_brake_switch", .agent = "tech_I"});
  const auto a = proposal_for(r), b = proposal_for(r);
  ASSERT_TRUE(a.confident()) << test::notes_of(a);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].code, b.candidates[i].code);
    EXPECT_EQ(a.candidates[i].score, b.candidates[i].score);
  }
  for (std::size_t i = 1; i < a.candidates.size(); ++i) EXPECT_GE(a.candidates[i - 1].score, a.candidates[i].score);
}

TEST(GenerateCaseBased, ABrokenExampleIsSkippedWithANote) {
  const auto& cell = test::example_cell("screw_cell");
  auto examples = test::generate_examples();
  examples.insert(examples.begin(), generate::Example{"broken", "screw_cell", {}, "def x(:\n", "human"});
  auto r = test::request_for(cell, {.name = "screw collision", .category = Category::motion, .failed = "insert_screw1"},
                             examples);
  const auto proposal = proposal_for(r);
  EXPECT_TRUE(proposal.confident());
  ASSERT_FALSE(proposal.notes.empty());
  EXPECT_NE(proposal.notes.front().find("skipped example broken"), std::string::npos) << proposal.notes.front();
}

TEST(GenerateCaseBased, ARequestThatDoesNotFitTheCellIsAnError) {
  const auto& cell = test::example_cell("screw_cell");
  auto r = test::request_for(cell, {.name = "x", .category = Category::motion, .failed = "no_such_task"});
  auto proposal = generate::propose(r);
  ASSERT_FALSE(proposal);
  EXPECT_NE(proposal.error().str().find("no_such_task"), std::string::npos);
}

TEST(GenerateSimilarity, CategoryDecidesAndTheRestRanks) {
  const auto& cell = test::example_cell("screw_cell");
  const model::Contingency wanted{.name = "screw collision", .category = Category::motion, .failed = "insert_screw1"};
  const auto same = generate::similarity(wanted, cell, nullptr,
                                         {.name = "part collision", .category = Category::motion, .failed = "place_cover"}, &cell);
  const auto other = generate::similarity(wanted, cell, nullptr,
                                          {.name = "screw not found", .category = Category::part, .failed = "insert_screw1"}, &cell);
  EXPECT_GT(same.score, generate::CaseBasedGenerator::min_confidence);
  EXPECT_EQ(other.score, 0);
  ASSERT_EQ(other.differ.size(), 1u);
  EXPECT_EQ(other.differ[0], "category part, not motion");
  const auto closer = generate::similarity(wanted, cell, nullptr,
                                           {.name = "screw collision", .category = Category::motion, .failed = "insert_screw1"}, &cell);
  EXPECT_GT(closer.score, same.score);
  EXPECT_LE(closer.score, 1.0);
}
