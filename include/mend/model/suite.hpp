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

// The kinds of action a procedure can be required to have, by meaning (docs/eval.md lists the verbs of each);
// `human` (an added task done by a human) is a step of `expect` only.
enum class StepKind {
  set_unavailable, reassign, retreat, home, reattempt, wait, inspect, remove, replace, repair, finish, fasten,
  connect, fill, adjust, clean, fetch, move_aside, enter_data, discard, human
};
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
};

// A closed range of seconds.
struct SecondsRange {
  double lo = 0, hi = 0;
  [[nodiscard]] bool contains(double x) const { return x >= lo && x <= hi; }
};

// One action the procedure itself must contain (docs/eval.md, "Requirements").
struct RequiredAction {
  StepKind action = StepKind::reattempt;
  std::string object;               // a part, a task, or for set_unavailable the agent
  std::vector<std::string> agents;  // who must do it: any one of these (empty: anyone)
  std::optional<SecondsRange> duration;
  std::optional<SecondsRange> until;  // set_unavailable: the return time on the cell clock
  bool no_return = false;             // set_unavailable: no return time may be given
  SourceMark mark;
};

// What a correct procedure must do, more precisely than `expect`: from the suite's requirements file.
struct Requirements {
  std::string why;
  std::vector<RequiredAction> required;
  std::optional<std::vector<std::string>> allowed_agents;  // added work only to these; empty list: to none
  std::vector<std::string> forbidden_agents;
  SourceMark mark;
};

struct SuiteScenario {
  std::string name;
  double at = 0;  // detection time on the cell clock, seconds
  Contingency contingency;
  std::string instruction;     // the expert's, when generation fails
  std::filesystem::path seed;  // the approved procedure it seeds the repository with; empty for most
  Expectation expect;
  std::optional<Requirements> requirements;
  SourceMark mark;
};

// A procedure of a judge check set (docs/eval.md, "The judge's own check"): known to be wrong (a negative)
// or correct (a positive) for one scenario, with the detection time and failed task it is applied at.
struct JudgeCase {
  std::filesystem::path file;
  std::string scenario;
  double at = 0;
  std::string failed;
  bool correct = false;
  std::string kind;   // negatives: the kind of error
  std::string wrong;  // negatives: what is wrong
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
  // Known-wrong and known-good procedures for this suite's scenarios, from the manifests it names.
  std::vector<JudgeCase> judge_cases;
  std::string case_study;  // the name of a scenario
  std::vector<Reference> references;
};

}  // namespace mend::model
