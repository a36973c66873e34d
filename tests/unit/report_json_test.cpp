// The one JSON shape of a cell, an error and a recovery that every front end prints (docs/cli.md, "JSON
// shapes").
#include "contingency_fixtures.hpp"

#include <mend/procedure/syntax.hpp>
#include <mend/report/json.hpp>

#include <gtest/gtest.h>

using namespace mend::test;
using mend::report::Json;

namespace {

const char* engine_repair = R"(def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-inspect_engine", "atomic", agent='fix_H', duration=10)
)";

mend::contingency::Recovery engine_leak(const Line& l) {
  auto parsed = mend::procedure::parse_code(engine_repair);
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().str());
  mend::contingency::Handling h{.contingency = {.name = "engine_leak", .category = mend::model::Category::part,
                                                .failed = "fasten_cover3", .agent = "r1", .part = "engine"},
                                .procedure = parsed->front()};
  mend::contingency::RecoverOptions options;
  options.plan.time_limit_s = 5;
  auto r = mend::contingency::recover(l.cell, at_leak(l), {h}, options);
  EXPECT_TRUE(r) << r.error().str();
  return *r;
}

// Every node of a tree, in pre-order, without recursion.
std::vector<const Json*> flatten(const Json& root) {
  std::vector<const Json*> out, stack{&root};
  while (!stack.empty()) {
    const Json* n = stack.back();
    stack.pop_back();
    out.push_back(n);
    if (n->contains("children"))
      for (auto it = (*n)["children"].rbegin(); it != (*n)["children"].rend(); ++it) stack.push_back(&*it);
  }
  return out;
}

}  // namespace

TEST(ReportCell, IsTheHtnAsATreeWithEachNodesPathAndWhoCanDoEachTask) {
  const Line l = make_line();
  const Json j = mend::report::cell(l.cell);
  EXPECT_EQ(j.at("agents").size(), 3u);
  EXPECT_EQ(j["agents"][0], (Json{{"id", "r1"}, {"kind", "robot"}, {"state", "available"}}));
  const Json& root = j.at("tree");
  EXPECT_EQ(root["id"], "line");
  EXPECT_EQ(root["path"], "line");
  EXPECT_EQ(root["kind"], "sequential");
  ASSERT_EQ(root["children"].size(), 3u);
  const Json& cover = root["children"][1];
  EXPECT_EQ(cover["path"], "line/cover_step");
  const Json& fasten = cover["children"][2];
  EXPECT_EQ(fasten["kind"], "independent");
  ASSERT_EQ(fasten["children"].size(), 3u);
  const Json& f3 = fasten["children"][2];
  EXPECT_EQ(f3["path"], "line/cover_step/fasten_cover/fasten_cover3");
  EXPECT_FALSE(f3.contains("children"));
  EXPECT_EQ(f3["parts"], Json::array({"cover"}));
  EXPECT_EQ(f3["capable"][0]["agent"], "r1");
  EXPECT_EQ(f3["capable"][0]["duration"]["seconds"], 5);
  EXPECT_FALSE(f3.contains("status")) << "no state, no status";
  EXPECT_FALSE(f3.contains("role")) << "no roles asked for";
  EXPECT_EQ(flatten(root).size(), l.cell.nodes.size());
}

TEST(ReportCell, BelowMaxDepthACompositeIsMarkedTruncated) {
  const Line l = make_line();
  const Json root = mend::report::cell(l.cell, {.max_depth = 1}).at("tree");
  const Json& cover = root["children"][1];
  EXPECT_EQ(cover["truncated"], true);
  EXPECT_TRUE(cover["children"].empty());
  EXPECT_FALSE(root.contains("truncated"));
  EXPECT_FALSE(root["children"][2].contains("truncated")) << "an atomic task has nothing below it";
  EXPECT_FALSE(mend::report::cell(l.cell, {.tree = false}).contains("tree"));
}

TEST(ReportCell, WithAStateEachTaskHasItsStatusAndTheCellItsState) {
  const Line l = make_line();
  const ExecutionState s = at_leak(l);
  const Json j = mend::report::cell(l.cell, {.state = &s});
  const Json& f3 = j["tree"]["children"][1]["children"][2]["children"][2];
  EXPECT_EQ(f3["status"], "failed");
  EXPECT_EQ(j["tree"]["children"][2]["status"], "pending");
  EXPECT_EQ(j.at("state").at("now"), 30);
}

TEST(ReportCell, RolesSayWhatARecoveryAddedAndWhichTaskFailed) {
  const Line l = make_line();
  const auto r = engine_leak(l);
  const auto roles = mend::report::node_roles(r, l.cell, at_leak(l), {});
  const Json j = mend::report::cell(r.cell, {.state = &r.state, .roles = &roles});
  std::map<std::string, std::size_t> count;
  std::map<std::string, std::string> role_of;
  for (const Json* n : flatten(j.at("tree"))) {
    ++count[(*n)["role"].get<std::string>()];
    role_of[(*n)["path"]] = (*n)["role"];
  }
  EXPECT_EQ(count["undo"], r.undo.size());
  EXPECT_EQ(count["redo"], r.redo.size());
  EXPECT_EQ(count["recovery"], r.recovery.size() + r.parents.size());
  for (const auto& path : r.recovery) EXPECT_EQ(role_of[path], "recovery") << path;
  EXPECT_EQ(count["failed"], 1u);
  for (const auto& [path, role] : role_of)
    if (role == "failed") EXPECT_TRUE(path.ends_with("/fasten_cover3")) << path << ": the failed attempt, kept as history";
  EXPECT_EQ(role_of["line"], "original");
}

TEST(ReportCell, ShownCellAddsItsLabelSummaryAndWarnings) {
  const Line l = make_line();
  mend::model::Diagnostics warnings;
  warnings.warning("no-duration", "a task has no duration", {"c.yaml", 3, 4});
  const Json j = mend::report::cell("c.yaml", l.cell, mend::model::summarize(l.cell), warnings);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"cell", "ok", "summary", "name", "agents", "tree", "diagnostics"}));
  EXPECT_EQ(j["tree"], mend::report::cell(l.cell)["tree"]) << "the same tree as every front end's";
  EXPECT_EQ(j["diagnostics"][0]["line"], 3);
}

TEST(ReportError, IsOneBodyWithKindMessageWhereAndFix) {
  mend::model::Error e{"cannot read 'x.yaml'", {}, mend::model::ErrorKind::unreadable};
  e.details.error("yaml-syntax", "a mapping value is not allowed here", {"x.yaml", 2, 7}, {}, "quote the value");
  const Json j = mend::report::failure("x.yaml", e, "correct the file");
  EXPECT_EQ(j, (Json{{"ok", false},
                     {"error", {{"kind", "unreadable"}, {"message", "cannot read 'x.yaml'"}, {"where", "x.yaml"},
                                {"fix", "correct the file"}}},
                     {"diagnostics", mend::report::diagnostics(e.details)}}));
  EXPECT_EQ(j["diagnostics"][0]["column"], 7);
}

TEST(ReportError, LeavesOutWhatIsNotKnown) {
  const Json j = mend::report::failure({.kind = "not-found", .message = "there is no review 4"});
  EXPECT_EQ(j.dump(), R"({"ok":false,"error":{"kind":"not-found","message":"there is no review 4"},"diagnostics":[]})");
  EXPECT_EQ(mend::report::error_kind(mend::model::ErrorKind::invalid), "invalid");
  EXPECT_EQ(mend::report::error_kind(mend::model::ErrorKind::unwritable), "unwritable");
}

TEST(ReportRecovery, SaysWhatTheRecoveryAddedAndTheNewMakespan) {
  const Line l = make_line();
  const auto r = engine_leak(l);
  const Json j = mend::report::recovery(r, {});
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["makespan"], r.plan.schedule.makespan);
  EXPECT_EQ(j["nominal_makespan"], 35);
  EXPECT_EQ(j["delta"], r.delta());
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["added"]["undo"].size(), r.undo.size());
  ASSERT_EQ(j["procedures"].size(), 1u);
  EXPECT_EQ(j["procedures"][0]["added_nodes"].size(), 2u);
}
