// The execution-state file: YAML and JSON read the same, round-trips, and each mistake is reported
// at its line with a fix.
#include <mend/io/state_io.hpp>

#include <gtest/gtest.h>

using namespace mend;
using model::NodeKind;

namespace {

model::Cell cell() {
  model::Cell c;
  c.name = "state";
  auto r1 = c.add_agent({.name = "r1"});
  auto h = c.add_agent({.name = "H"});
  auto root = c.add_node("root", NodeKind::sequential, {});
  for (const char* name : {"a", "b", "c"}) {
    auto id = c.add_node(name, NodeKind::atomic, root);
    c.node(id).capabilities.push_back({r1, model::Duration::fixed(5), {}});
  }
  c.node(*c.find_node("c")).capabilities.push_back({h, model::Duration::fixed(7), {}});
  return c;
}

const char* good_yaml = R"(now: 12
tasks:
  a: {status: done, agent: r1, start: 0, end: 5}
  b: {status: running, agent: r1, start: 5}
unavailable:
  - {agent: H, from: 10, until: 40}
  - {agent: r1, from: 60}
)";

std::string all(const model::Error& e) { return e.str(); }

}  // namespace

TEST(StateIo, ReadsYamlAndJsonAlike) {
  auto c = cell();
  auto y = io::parse_state(good_yaml, io::Syntax::yaml, c, "s.yaml");
  ASSERT_TRUE(y) << all(y.error());
  EXPECT_EQ(y->now, 12);
  EXPECT_EQ(y->status(*c.find_node("a")), model::TaskStatus::done);
  EXPECT_EQ(y->status(*c.find_node("b")), model::TaskStatus::running);
  EXPECT_EQ(y->status(*c.find_node("c")), model::TaskStatus::pending);
  ASSERT_EQ(y->unavailable.size(), 2u);
  EXPECT_EQ(y->unavailable[0].until, 40.0);
  EXPECT_FALSE(y->unavailable[1].until.has_value());

  auto json = io::write_state(c, *y, io::Syntax::json);
  auto j = io::parse_state(json, io::Syntax::json, c, "s.json");
  ASSERT_TRUE(j) << all(j.error()) << json;
  EXPECT_EQ(io::write_state(c, *j, io::Syntax::yaml), io::write_state(c, *y, io::Syntax::yaml));
  auto again = io::parse_state(io::write_state(c, *y, io::Syntax::yaml), io::Syntax::yaml, c);
  ASSERT_TRUE(again) << all(again.error());
  EXPECT_EQ(again->tasks.at(*c.find_node("a")).end, 5.0);
}

TEST(StateIo, ReportsEachMistakeWithItsLineAndAFix) {
  auto c = cell();
  struct Case {
    const char* text;
    const char* code;
    const char* message;
    int line;
  };
  const Case cases[] = {
      {"now: 3\ntasks:\n  zz: {status: done, agent: r1, start: 0, end: 1}\n", "unknown-task", "unknown task 'zz'", 3},
      {"tasks:\n  root: {status: done}\n", "not-atomic", "'root' is a sequential node", 2},
      {"tasks:\n  a: {status: running, agent: r9, start: 0}\n", "unknown-agent", "unknown agent 'r9'", 2},
      {"now: 9\ntasks:\n  a: {status: running, agent: r1}\n", "missing-start", "running task 'a' needs 'start'", 3},
      {"now: 4\ntasks:\n  a: {status: done, agent: r1, start: 0, end: 5}\n", "done-after-now", "ends at 5, after now",
       3},
      {"tasks:\n  a: {status: finished}\n", "bad-status", "status 'finished'", 2},
      {"tasks:\n  a: {status: done, agent: H, start: 0, end: 1}\nnow: 2\n", "not-capable", "'H' cannot do task 'a'",
       2},
      {"now: -1\n", "bad-time", "now must be a number of seconds >= 0", 1},
      {"unavailable:\n  - {agent: H, from: 20, until: 10}\n", "empty-window", "not after it begins", 2},
      {"tasks: {}\nwhen: 3\n", "unknown-key", "unknown key 'when'", 2},
      {"now: 9\ntasks:\n  a: {status: running, agent: r1, start: 1, end: 3}\n", "unexpected-end",
       "running task 'a' has 'end'", 3},
      {"now: 9\ntasks:\n  a: {status: running, agent: r1, start: 1}\n  b: {status: running, agent: r1, start: 2}\n",
       "agent-busy", "runs both 'a' and 'b'", 0},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.text);
    auto s = io::parse_state(k.text, io::Syntax::yaml, c, "bad.yaml");
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().kind, model::ErrorKind::invalid);
    bool found = false;
    for (const auto& d : s.error().details.items)
      if (d.code == k.code && d.message.find(k.message) != std::string::npos && !d.hint.empty() &&
          d.mark.file == "bad.yaml" && (k.line == 0 || d.mark.line == k.line))
        found = true;
    EXPECT_TRUE(found) << all(s.error());
  }
}

TEST(StateIo, SyntaxErrorsAreUnreadable) {
  auto s = io::parse_state("tasks: [\n", io::Syntax::yaml, cell(), "broken.yaml");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, model::ErrorKind::unreadable);
}
