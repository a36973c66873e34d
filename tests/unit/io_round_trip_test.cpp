// What mend writes, mend reads: generated cells with awkward ids (commas, quotes, colons, YAML words, numbers,
// non-ASCII) through every writer and back through its reader — native YAML and JSON, the authors' three
// files, schedules as JSON and CSV, execution states as YAML and JSON — and nothing changes.
#include <mend/io/cell_io.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/validate.hpp>
#include <mend/schedule/generate.hpp>
#include <mend/schedule/planner.hpp>

#include <algorithm>
#include <random>

#include "io_compare.hpp"
#include "test_support.hpp"

using namespace mend;
using mend::test::TempDir;

namespace {

// Ids every format must carry unchanged (each valid under the id rule: no control characters).
const std::vector<std::string> awkward_ids = {
    "a,b",       "say \"hi\"", "it's",     "x: y",   "- dash",      "#hash",  "null",   "123",
    "true",      "~",          "ünïcødé",  "a b",    "[bracket]",   "{brace", "*star",  "&amp",
    "!bang",     "%pct",       "@at",      "`tick`", "back\\slash", "1e5",    "0x10",   "-",
    "\"quoted\"", "semi;colon", "yes",     "NO",     "日本語",      "emoji 🙂", "trailing ", " leading"};

// A generated cell whose node and agent ids are replaced, some by awkward ones.
model::Cell awkward_cell(std::uint64_t seed) {
  model::Cell cell = schedule::generate_cell({.tasks = 12, .agents = 4, .max_capable = 3, .max_children = 4,
                                              .seed = seed});
  std::mt19937_64 rng(seed);
  std::size_t next = rng() % awkward_ids.size();
  for (auto& node : cell.nodes)
    if (rng() % 2 == 0) node.name = awkward_ids[next++ % awkward_ids.size()] + "_" + node.name;
  for (auto& agent : cell.agents)
    if (rng() % 2 == 0) agent.name = awkward_ids[next++ % awkward_ids.size()] + "_" + agent.name;
  cell.reindex();
  return cell;
}

// The assignments as sorted lines (writers order them by start time).
std::string assignments_text(const model::Cell& cell, const schedule::Schedule& s) {
  std::vector<std::string> lines;
  for (const auto& a : s.assignments)
    lines.push_back(cell.node(a.task).name + "|" + cell.agent(a.agent).name + "|" + std::to_string(a.start) + "|" +
                    std::to_string(a.end));
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

}  // namespace

TEST(IoRoundTrip, WhatMendWritesMendReads) {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    TempDir dir;
    const model::Cell cell = awkward_cell(seed);
    ASSERT_FALSE(model::validate(cell).has_errors()) << model::validate(cell).str();

    for (auto syntax : {io::Syntax::yaml, io::Syntax::json}) {
      const std::string name = syntax == io::Syntax::yaml ? "cell.yaml" : "cell.json";
      auto back = io::load_cell(dir.file(name, io::write_native(cell, syntax).value()));
      ASSERT_TRUE(back) << name << ": " << back.error().str();
      EXPECT_EQ(test::cell_difference(cell, back->cell), "") << name;
    }

    // The authors' files key agents by id: ids they cannot hold are refused, by name, before anything is written.
    auto lost = io::write_authors(cell, dir.path / "authors", "cell");
    if (!lost) {
      for (const auto& d : lost.error().details.items) EXPECT_EQ(d.code, "unwritable-id") << d.str();
      EXPECT_FALSE(std::filesystem::exists(dir.path / "authors" / "cell_htn.yaml"));
    } else {
      auto authors = io::load_cell(dir.path / "authors" / "cell_problem_description.yaml");
      ASSERT_TRUE(authors) << authors.error().str();
      // The authors' format has no agent kinds or stations (write_authors lists that loss): all else survives.
      model::Cell expected = cell;
      ASSERT_EQ(authors->cell.agents.size(), cell.agents.size());
      for (std::size_t i = 0; i < cell.agents.size(); ++i) {
        expected.agents[i].kind = authors->cell.agents[i].kind;
        expected.agents[i].station = authors->cell.agents[i].station;
      }
      EXPECT_EQ(test::cell_difference(expected, authors->cell, false), "") << "authors' files";
    }

    auto planned = schedule::plan(cell, {}, {.time_limit_s = 5, .node_limit = 2000});
    ASSERT_TRUE(planned) << planned.error().str();
    const auto& s = planned->schedule;
    for (const auto& [file, text] : {std::pair{std::string("s.json"), io::write_schedule_json(cell, s)},
                                     std::pair{std::string("s.csv"), io::write_schedule_csv(cell, s)}}) {
      auto read = io::parse_schedule(text, file, cell);
      ASSERT_TRUE(read) << file << ": " << read.error().str();
      EXPECT_EQ(assignments_text(cell, read->schedule), assignments_text(cell, s)) << file;
    }

    // The state halfway through the schedule: every task that has ended by then is done.
    model::ExecutionState state;
    state.now = s.makespan / 2;
    for (const auto& a : s.assignments)
      if (a.end <= state.now) state.tasks[a.task] = {model::TaskStatus::done, a.agent, a.start, a.end};
    for (auto syntax : {io::Syntax::yaml, io::Syntax::json}) {
      auto read = io::parse_state(io::write_state(cell, state, syntax), syntax, cell);
      ASSERT_TRUE(read) << read.error().str();
      EXPECT_EQ(read->now, state.now);
      ASSERT_EQ(read->tasks.size(), state.tasks.size());
      for (const auto& [task, progress] : state.tasks) {
        ASSERT_TRUE(read->tasks.contains(task)) << cell.node(task).name;
        EXPECT_EQ(read->tasks.at(task).agent, progress.agent) << cell.node(task).name;
        EXPECT_EQ(read->tasks.at(task).end, progress.end) << cell.node(task).name;
      }
    }
  }
}
