#pragma once
// An evaluation suite (docs/eval.md): contingency scenarios on one cell, each with its detection time, the
// event, an optional expert instruction, the approved procedure it seeds the repository with (for the few
// that do), and the properties an acceptable procedure must have. Read by io (suite_io.hpp); `mend eval`
// runs it and checks the properties (evaluate/judge.hpp).
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mend::model {

// The kinds of steps a procedure can be required to have (docs/eval.md lists what each accepts).
enum class StepKind { set_unavailable, reassign, retreat, reattempt, wait, inspect, remove, replace, human };
[[nodiscard]] std::string_view to_string(StepKind);
[[nodiscard]] std::optional<StepKind> parse_step_kind(std::string_view);
[[nodiscard]] std::string step_kind_names();  // "set_unavailable, reassign, ..." for messages

struct Expectation {
  std::vector<StepKind> steps;          // each must be in the procedure
  bool unavailable = false;             // the contingency's agent is set unavailable
  bool idle_agent = false;              // no added task and no task model goes to that agent
  bool nothing_blocked = false;         // no task is left that no available agent can do
  std::vector<std::string> agents;      // the agents that may do added work (empty: any)
  std::vector<std::string> agents_not;  // agents that must not
  std::optional<bool> disassembly;      // the recovery must (not) undo finished work
  std::optional<bool> redo;             // the recovery must (not) redo tasks
};

struct SuiteScenario {
  std::string name;
  double at = 0;  // detection time on the cell clock, seconds
  Contingency contingency;
  std::string instruction;     // the expert's, when generation fails
  std::filesystem::path seed;  // the approved procedure it seeds the repository with; empty for most
  Expectation expect;
  SourceMark mark;
};

// A published figure the case study is shown next to.
struct Reference {
  std::string what;
  double nodes = 0;
  double makespan = 0;
  double increase_percent = 0;
  std::string source;
};

struct Suite {
  std::string name;
  std::string split;  // the split it is reported as (`split:`, e.g. dev, held-back); default: the file's name
  std::filesystem::path cell;  // relative paths are resolved against the suite file's folder
  // Approved procedures stored before the run that are no scenario's own (a held-back suite takes its
  // examples from another's seed set this way).
  std::vector<std::filesystem::path> seeds;
  std::vector<SuiteScenario> scenarios;
  std::string case_study;  // the name of a scenario
  std::vector<Reference> references;
};

}  // namespace mend::model
