// The authors' three-file format on their own files (../shared/lockheed): facts measured on them, the
// defects reported in strict reading and read in compat reading, files that are not cells, and round trips.
#include <mend/io/cell_io.hpp>

#include <algorithm>

#include "io_compare.hpp"
#include "test_support.hpp"

using namespace mend;
using mend::test::TempDir;

namespace {

std::filesystem::path data(const std::string& rel) { return test::lockheed_dir() / rel; }

const io::LoadOptions compat{io::Compat::authors};

std::size_t count_kind(const model::Cell& cell, model::NodeKind kind) {
  return static_cast<std::size_t>(
      std::count_if(cell.nodes.begin(), cell.nodes.end(), [&](const model::Node& n) { return n.kind == kind; }));
}

const model::Diagnostic* find(const model::Diagnostics& d, const std::string& code, const std::string& text) {
  for (const auto& item : d.items)
    if (item.code == code && item.str().find(text) != std::string::npos) return &item;
  return nullptr;
}

double work(const model::Cell& cell) {
  double sum = 0;
  for (auto t : cell.atomic_tasks())
    for (const auto& c : cell.node(t).capabilities) sum += c.duration ? c.duration->mean() : 0;
  return sum;
}

}  // namespace

TEST(IoAuthors, ToyLoadsStrictWithAgentsFromAList) {
  MEND_REQUIRE_LOCKHEED();
  auto loaded = io::load_cell(data("toy/problem_description_toy.yaml"));
  ASSERT_TRUE(loaded) << loaded.error().str();
  const auto& cell = loaded->cell;
  EXPECT_EQ(cell.name, "toy");
  EXPECT_EQ(cell.atomic_tasks().size(), 6u);
  ASSERT_EQ(cell.agents.size(), 3u);
  EXPECT_EQ(cell.agents[2].name, "H");
  EXPECT_EQ(cell.agents[2].kind, model::AgentKind::human);
  EXPECT_EQ(cell.agents[0].kind, model::AgentKind::robot);
  EXPECT_EQ(cell.node(*cell.find_node("a4")).capabilities[0].duration, model::Duration::fixed(32));
  EXPECT_TRUE(loaded->diagnostics.items.empty()) << loaded->diagnostics.str();
}

TEST(IoAuthors, AtvPaperStrictReportsTheDefectsByPathAndLine) {
  MEND_REQUIRE_LOCKHEED();
  auto checked = io::check_cell(data("atv_paper/problem_description_ATV.yaml"));
  ASSERT_TRUE(checked) << checked.error().str();
  const auto& d = checked->diagnostics;
  const auto* dup = find(d, "duplicate-id", "'stationC_suspension_assembly' is used twice");
  ASSERT_TRUE(dup) << d.str();
  EXPECT_EQ(dup->node_path, "ATV_assembly/chassis_assembly/stationC_suspension_assembly/stationC_suspension_assembly");
  EXPECT_EQ(dup->mark.line, 85);
  EXPECT_NE(dup->mark.file.str().find("ATV_Assembly_Problem.yaml"), std::string::npos);
  EXPECT_NE(dup->message.find("ATV_Assembly_Problem.yaml:73:"), std::string::npos) << dup->message;

  const auto* missing = find(d, "missing-duration", "'stationI_fasten_wheel44': agent 'I_r12' is capable but has no duration");
  ASSERT_TRUE(missing) << d.str();
  EXPECT_TRUE(missing->node_path.ends_with("/stationI_wheel_assembly4/stationI_fasten_wheel44")) << missing->node_path;
  EXPECT_EQ(missing->mark.line, 549);
  EXPECT_NE(missing->mark.file.str().find("task_model_ATV.yaml"), std::string::npos);
  const auto* stray = find(d, "duration-without-agent", "entry for agent 'r3'");
  ASSERT_TRUE(stray) << d.str();
  EXPECT_EQ(stray->mark.line, 551);
  EXPECT_EQ(d.error_count(), 3u) << d.str();

  // Warnings: the three HTN/task-model disagreements and the declared agent count.
  for (const char* task : {"stationC_insert_suspension_3", "stationC_fasten_suspension3_to_chassis1", "stationI_insert_wheel3"})
    EXPECT_TRUE(find(d, "htn-agent-mismatch", task)) << task << "\n" << d.str();
  const auto* count = find(d, "count-mismatch", "'num_agents: 24' but there are 26 agents listed");
  ASSERT_TRUE(count) << d.str();
  EXPECT_EQ(count->mark.line, 2);

  auto loaded = io::load_cell(data("atv_paper/problem_description_ATV.yaml"));
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().kind, model::ErrorKind::invalid);
  EXPECT_EQ(loaded.error().details.error_count(), 3u);
}

TEST(IoAuthors, AtvPaperCompatReadsItAsTheAuthorsSolverDid) {
  MEND_REQUIRE_LOCKHEED();
  auto loaded = io::load_cell(data("atv_paper/problem_description_ATV.yaml"), compat);
  ASSERT_TRUE(loaded) << loaded.error().str();
  const auto& cell = loaded->cell;
  EXPECT_EQ(cell.nodes.size(), 148u);
  EXPECT_EQ(cell.atomic_tasks().size(), 94u);
  EXPECT_EQ(count_kind(cell, model::NodeKind::sequential), 42u);
  EXPECT_EQ(count_kind(cell, model::NodeKind::parallel), 6u);
  EXPECT_EQ(count_kind(cell, model::NodeKind::independent), 6u);
  EXPECT_EQ(cell.agents.size(), 26u);
  for (auto t : cell.atomic_tasks()) EXPECT_EQ(cell.node(t).capabilities.size(), 1u) << cell.node(t).name;
  // The README's 870 s counts the 6 s meant for stationI_fasten_wheel44; the authors' solver read 0 s.
  EXPECT_DOUBLE_EQ(work(cell), 864);
  EXPECT_TRUE(cell.find_node("stationC_suspension_assembly#2"));
  EXPECT_EQ(cell.node(*cell.find_node("stationI_fasten_wheel44")).capabilities[0].duration, model::Duration::fixed(0));
  // The task model wins over the HTN's agent list.
  const auto& ins = cell.node(*cell.find_node("stationC_insert_suspension_3"));
  EXPECT_EQ(cell.agent(ins.capabilities[0].agent).name, "C_H4");
  EXPECT_FALSE(loaded->diagnostics.has_errors());
  EXPECT_TRUE(find(loaded->diagnostics, "compat-renamed-duplicate", "read as 'stationC_suspension_assembly#2'"));
  EXPECT_TRUE(find(loaded->diagnostics, "compat-zero-duration", "'stationI_fasten_wheel44': agent 'I_r12'"));
  // Kinds and stations from the ids.
  auto kind = [&](const char* id) { return cell.agent(*cell.find_agent(id)).kind; };
  EXPECT_EQ(kind("m1"), model::AgentKind::mobile);
  EXPECT_EQ(kind("A_H1"), model::AgentKind::human);
  EXPECT_EQ(kind("C_H4"), model::AgentKind::human);
  EXPECT_EQ(kind("contingency_H"), model::AgentKind::human);
  EXPECT_EQ(kind("K_r15"), model::AgentKind::robot);
  EXPECT_EQ(cell.agent(*cell.find_agent("D_H4")).station, "D");
  EXPECT_FALSE(cell.agent(*cell.find_agent("m1")).station);
  EXPECT_EQ(cell.stations.size(), 11u);  // A..K
}

TEST(IoAuthors, CaseStudyResolvesProductPrefixesAndRecoveryTasks) {
  MEND_REQUIRE_LOCKHEED();
  auto loaded = io::load_cell(data("atv_case_study/current_problem_description_ATV.yaml"), compat);
  ASSERT_TRUE(loaded) << loaded.error().str();
  const auto& cell = loaded->cell;
  EXPECT_EQ(cell.nodes.size(), 163u);
  EXPECT_EQ(cell.atomic_tasks().size(), 102u);
  EXPECT_EQ(cell.agents.size(), 28u);
  EXPECT_EQ(cell.agent(*cell.find_agent("H2")).kind, model::AgentKind::human);
  EXPECT_EQ(cell.agent(*cell.find_agent("X")).state, model::AgentState::unavailable);
  // p1_ ids found their un-prefixed task-model keys; recovery ids carry none and resolve as they are.
  const auto& pick = cell.node(*cell.find_node("p1_stationA_pick_engine"));
  ASSERT_EQ(pick.capabilities.size(), 1u);
  EXPECT_EQ(pick.capabilities[0].duration, model::Duration::fixed(8));
  const auto drive = cell.find_node("recovery-drive_to_contingency_cell");
  ASSERT_TRUE(drive);
  EXPECT_FALSE(cell.node(*drive).capabilities.empty());
  EXPECT_TRUE(find(loaded->diagnostics, "count-mismatch", "'num_tasks: 94' but there are 102 atomic tasks"));
  EXPECT_FALSE(find(loaded->diagnostics, "unused-task-model-entry", "")) << loaded->diagnostics.str();

  auto strict = io::load_cell(data("atv_case_study/current_problem_description_ATV.yaml"));
  ASSERT_FALSE(strict);
  EXPECT_TRUE(find(strict.error().details, "duplicate-id", "'p1_stationC_suspension_assembly' is used twice"));
  EXPECT_TRUE(find(strict.error().details, "missing-duration", "'p1_stationI_fasten_wheel44'"));
}

TEST(IoAuthors, AnotherAtvLoadsStrict) {
  MEND_REQUIRE_LOCKHEED();
  auto loaded = io::load_cell(data("another_atv/problem_description_toy.yaml"));
  ASSERT_TRUE(loaded) << loaded.error().str();
  const auto& cell = loaded->cell;
  EXPECT_EQ(cell.atomic_tasks().size(), 99u);
  for (auto t : cell.atomic_tasks()) {
    const auto& caps = cell.node(t).capabilities;
    ASSERT_EQ(caps.size(), 3u) << cell.node(t).name;
    EXPECT_EQ(caps[0].duration, model::Duration::fixed(5));
    EXPECT_EQ(caps[1].duration, model::Duration::fixed(8));
    EXPECT_EQ(caps[2].duration, model::Duration::fixed(13));
  }
  EXPECT_EQ(cell.agent(*cell.find_agent("H1")).kind, model::AgentKind::human);
  EXPECT_TRUE(find(loaded->diagnostics, "count-mismatch", "'num_tasks: 170' but there are 99"));
  EXPECT_TRUE(find(loaded->diagnostics, "count-mismatch", "'num_agents: 8' but there are 3"));
  EXPECT_EQ(loaded->diagnostics.items.size(), 2u) << loaded->diagnostics.str();
}

TEST(IoAuthors, EverySharedYamlFileLoadsOrIsRejectedClearly) {
  MEND_REQUIRE_LOCKHEED();
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::lockheed_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    for (auto options : {io::LoadOptions{}, compat}) {
      auto loaded = io::load_cell(entry.path(), options);
      if (name.find("problem_description") != std::string::npos) {
        // Strict refuses the ATV files' defects; compat reads every problem description.
        if (options.compat == io::Compat::authors || name.find("ATV") == std::string::npos)
          EXPECT_TRUE(loaded) << name << ": " << loaded.error().str();
        else
          EXPECT_FALSE(loaded) << name;
        continue;
      }
      ASSERT_FALSE(loaded) << name;
      const std::string text = loaded.error().str();
      EXPECT_EQ(loaded.error().kind, model::ErrorKind::unreadable) << name;
      if (name.find("allocation") != std::string::npos)
        EXPECT_NE(text.find("this looks like an authors' task allocation (a schedule), not a cell"), std::string::npos)
            << text;
      else if (name.starts_with("task_model") || name.starts_with("current_task_model"))
        EXPECT_NE(text.find("this looks like an authors' task model, not a cell"), std::string::npos) << text;
      else if (name == "contingency_policies.yaml")
        EXPECT_NE(text.find("contingency policies"), std::string::npos) << text;
      else  // the HTNs: the hint names the problem description beside it
        EXPECT_NE(text.find("this is an authors' HTN alone"), std::string::npos) << text;
      if (name.find("Problem") != std::string::npos || name == "toy_prob.yaml") {
        EXPECT_NE(text.find("problem_description"), std::string::npos) << text;
      }
    }
  }
  EXPECT_EQ(files, 16u);
}

TEST(IoAuthors, HtnAndTaskModelWithoutProblemDescription) {
  MEND_REQUIRE_LOCKHEED();
  auto loaded = io::load_authors_cell(data("toy/toy_prob.yaml"), data("toy/task_model_toy.yaml"), {});
  ASSERT_TRUE(loaded) << loaded.error().str();
  EXPECT_EQ(loaded->cell.agents.size(), 3u);  // r1, r2, H: the agents the task model names
  EXPECT_TRUE(find(loaded->diagnostics, "no-problem-description", "all available"));
  auto missing = io::load_authors_cell(data("toy/toy_prob.yaml"), data("toy/no_such_model.yaml"), {});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, model::ErrorKind::unreadable);
  EXPECT_NE(missing.error().str().find("task model: cannot read"), std::string::npos) << missing.error().str();
}

TEST(IoAuthors, AuthorsNativeAuthorsRoundTrips) {
  MEND_REQUIRE_LOCKHEED();
  struct Case {
    const char* file;
    io::LoadOptions options;
  };
  for (const Case& c : {Case{"toy/problem_description_toy.yaml", {}}, Case{"another_atv/problem_description_toy.yaml", {}},
                        Case{"atv_paper/problem_description_ATV.yaml", compat},
                        Case{"atv_case_study/current_problem_description_ATV.yaml", compat}}) {
    auto original = io::load_cell(data(c.file), c.options);
    ASSERT_TRUE(original) << c.file << ": " << original.error().str();
    TempDir dir;
    // authors -> native -> authors
    for (auto syntax : {io::Syntax::yaml, io::Syntax::json}) {
      auto native = io::load_cell(dir.file(syntax == io::Syntax::yaml ? "n.yaml" : "n.json",
                                           io::write_native(original->cell, syntax).value()),
                                  c.options);
      ASSERT_TRUE(native) << c.file << ": " << native.error().str();
      EXPECT_EQ(test::cell_difference(original->cell, native->cell), "") << c.file;
      auto lost = io::write_authors(native->cell, dir.path / "out", original->cell.name);
      ASSERT_TRUE(lost) << lost.error().str();
      EXPECT_TRUE(lost->items.empty()) << c.file << ": " << lost->str();  // nothing the authors' format lacks
      auto back = io::load_cell(dir.path / "out" / (original->cell.name + "_problem_description.yaml"), c.options);
      ASSERT_TRUE(back) << c.file << ": " << back.error().str();
      EXPECT_EQ(test::cell_difference(original->cell, back->cell), "") << c.file;
    }
  }
}

TEST(IoAuthors, NativeAuthorsNativeRoundTripAndWhatIsLost) {
  // A cell the authors' format can hold: agents named by its rules, deterministic durations.
  model::Cell cell;
  cell.name = "line";
  auto r1 = cell.add_agent({.name = "A_r1", .kind = model::AgentKind::robot, .station = "A"});
  auto h = cell.add_agent({.name = "B_H2", .kind = model::AgentKind::human, .station = "B",
                           .state = model::AgentState::unavailable});
  auto m = cell.add_agent({.name = "m1", .kind = model::AgentKind::mobile});
  cell.stations = {{"A", false, {}}, {"B", false, {}}};
  auto root = cell.add_node("line", model::NodeKind::sequential, {});
  auto move = cell.add_node("p1_move", model::NodeKind::atomic, root);
  auto work_node = cell.add_node("work", model::NodeKind::parallel, root);
  auto a = cell.add_node("recovery_a", model::NodeKind::atomic, work_node);
  auto b = cell.add_node("b", model::NodeKind::atomic, work_node);
  cell.node(move).capabilities.push_back({m, model::Duration::fixed(25), {}});
  cell.node(a).capabilities.push_back({r1, model::Duration::fixed(4.5), {}});
  cell.node(a).capabilities.push_back({h, model::Duration::fixed(7), {}});
  cell.node(b).capabilities.push_back({h, model::Duration::fixed(3), {}});
  TempDir dir;
  auto lost = io::write_authors(cell, dir.path, "line");
  ASSERT_TRUE(lost) << lost.error().str();
  EXPECT_TRUE(lost->items.empty()) << lost->str();
  auto back = io::load_cell(dir.path / "line_problem_description.yaml");
  ASSERT_TRUE(back) << back.error().str();
  EXPECT_EQ(test::cell_difference(cell, back->cell), "");

  // What it cannot hold is listed, and the rest still written.
  auto part = cell.add_part({.name = "bolt"});
  cell.node(b).parts.push_back(part);
  cell.node(a).capabilities[0].duration = model::Duration{model::Duration::Kind::uniform, 4, 5};
  cell.agent(m).kind = model::AgentKind::robot;
  cell.stations.push_back({"Z", true, {}});
  cell.precedences.push_back({a, b});
  auto lossy = io::write_authors(cell, dir.path, "line");
  ASSERT_TRUE(lossy) << lossy.error().str();
  const std::string all = lossy->str();
  EXPECT_NE(all.find("non-deterministic durations written as their mean (1): recovery_a/A_r1"), std::string::npos) << all;
  EXPECT_NE(all.find("parts (1): bolt"), std::string::npos) << all;
  EXPECT_NE(all.find("task parts (1): b"), std::string::npos) << all;
  EXPECT_NE(all.find("agent kinds the ids do not imply (1): m1 (robot)"), std::string::npos) << all;
  EXPECT_NE(all.find(": Z"), std::string::npos) << all;
  EXPECT_NE(all.find("extra precedences (1): recovery_a -> b"), std::string::npos) << all;
  auto reread = io::load_cell(dir.path / "line_problem_description.yaml");
  ASSERT_TRUE(reread) << reread.error().str();
  EXPECT_EQ(reread->cell.node(*reread->cell.find_node("recovery_a")).capabilities[0].duration, model::Duration::fixed(4.5));

  // A cell that is not valid is refused, with the reasons.
  cell.node(b).capabilities.clear();
  auto refused = io::write_authors(cell, dir.path, "bad");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().str().find("atomic task 'b' has no capable agent"), std::string::npos) << refused.error().str();
}

TEST(IoAuthors, StrictAndCompatOnInlineDefects) {
  TempDir dir;
  dir.file("htn.yaml", R"(id: root
type: sequential
children:
  - id: p2_t1
    type: atomic
    agent: [r1]
  - id: t2
    type: atomic
    agent: [r1]
  - id: t3
    type: atomic
    agent: r1
)");
  dir.file("tm.yaml", R"(t1:
  agent_model: [r1, ghost]
  duration_model:
    r1: {id: normal, mean: 4, stddev: 1}
    ghost: {id: det, mean: 2}
t2:
  agent_model: [r1]
  duration_model:
    r1: {id: det, mean: fast}
spare:
  agent_model: [r1]
  duration_model: {r1: {id: det, mean: 1}}
)");
  auto pd = dir.file("pd.yaml", "agents: {r1: available}\nhtn_model_id: htn.yaml\ntask_model_id: tm.yaml\nnum_tasks: 3\n");
  auto checked = io::load_cell(pd);
  ASSERT_FALSE(checked);
  const std::string all = checked.error().str();
  EXPECT_NE(all.find("tm.yaml:2:21: error: task 'p2_t1': agent_model names agent 'ghost'"), std::string::npos) << all;
  EXPECT_NE(all.find("tm.yaml:9:25: error: the duration of 'r1' on 't2' 'mean' must be a number, not a single value 'fast'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("htn.yaml:10:5: error: task 't3' has no entry 't3' in the task model"), std::string::npos) << all;
  EXPECT_NE(all.find("tm.yaml:10:1: warning: the task model has an entry 'spare' that no task of the HTN uses"),
            std::string::npos)
      << all;
  EXPECT_EQ(all.find("'t2' has no capable agent"), std::string::npos) << all;
  EXPECT_EQ(checked.error().kind, model::ErrorKind::unreadable);  // 'fast' is not a number at all

  auto relaxed = io::check_cell(pd, compat);
  ASSERT_FALSE(relaxed);  // the wrong type is not a defect compat forgives
  const std::string again = relaxed.error().str();
  EXPECT_NE(again.find("htn.yaml:10:5: warning: task 't3' has no task-model entry 't3'; its HTN 'agent' list is used with 0 s"),
            std::string::npos)
      << again;
}
