#pragma once
// The console's run session (docs/console.md), without HTTP: one logged run (usecase::RunSession, as `mend
// run` runs it) paced in real time (`speed` cell seconds per wall second), with the review inbox (a
// generated procedure waits there until an expert decides, and the cell waits meanwhile), the instruction
// asked for when no candidate was accepted, events reported from outside, and the views of the run. A
// resumed run replays its log at full speed before it goes on live. The console's routes only turn requests
// into these calls and their answers into JSON.
#include <mend/execute/executor.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/repository/repository.hpp>
#include <mend/usecase/review.hpp>
#include <mend/usecase/run_session.hpp>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <expected>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::serve {

enum class Phase { idle, running, paused, review, instruction, finished, stopped };
[[nodiscard]] std::string_view to_string(Phase phase);

struct SessionOptions {
  double speed = 10;  // cell seconds per wall second
};

// Why the session did not do what was asked.
struct Refusal {
  enum class Kind { malformed, not_found, conflict, invalid };
  Kind kind = Kind::invalid;
  std::string message;
  std::string fix;
  model::Diagnostics diagnostics;
};
template <class T>
using Answer = std::expected<T, Refusal>;

struct Status {
  Phase phase = Phase::idle;
  double now = 0;
  std::size_t done = 0, total = 0;
  std::optional<double> makespan;  // of the plan in force
  std::size_t events = 0;
  std::size_t reviews_waiting = 0;
  std::string outcome;
  std::string scenario;
  double speed = 0;
  std::string instruction_wanted;  // set while the session waits for an expert's instruction
  std::optional<long long> run;    // the run's number in the run log
};

enum class ReviewState { waiting, approved, rejected, edited };
[[nodiscard]] std::string_view to_string(ReviewState state);

// A generated procedure in the inbox.
struct Review {
  std::size_t id = 0;
  model::Contingency contingency;
  generate::Candidate candidate;  // as the generator offered it, with its plausibility findings
  usecase::Preview preview;       // what approving it would do at the moment of detection
  double makespan_before = 0;     // of the plan in force at detection
  std::optional<execute::Verdict> verdict;
  std::chrono::steady_clock::time_point asked;
  // The expert's changed version, when the verdict approved an edit, and what it does.
  std::optional<generate::Candidate> edited;
  usecase::Preview edited_preview;
  [[nodiscard]] ReviewState state() const;
};

// The cell as it is now: the plan's cell (recoveries included), its state (each task's progress, who is
// away), each node's role by path.
struct CellView {
  model::Cell cell;
  model::ExecutionState state;
  execute::NodeRoles roles;
};

// One contingency operation so far, from the trace: what was detected, the procedures, the plans around it.
struct Handling {
  struct Detected {
    std::string task, agent, what;
  };
  double detected = 0;
  std::vector<Detected> contingencies;
  std::vector<std::string> procedures;
  std::optional<double> plan_before, plan_after;
};

class Session {
 public:
  // The run started or resumed (reviewed by a person: the inbox), on `repo`, which must outlive the session.
  // A resumed run is started by the front end at once, to replay its log.
  Session(usecase::RunSession run, repository::Repository& repo, SessionOptions options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // --- an operator ---
  Answer<Status> start();
  Answer<Status> pause(bool pause);
  Status stop();  // the run stops where it is (a logged run can be resumed)
  // An event in the scenario's event form (JSON text, docs/run.md); it takes effect at the current time.
  // Returns that time.
  Answer<double> report(const std::string& event);

  // --- an expert ---
  Answer<Review> decide(std::size_t id, bool approve, const std::string& reviewer, const std::string& reason);
  // A changed version (any procedure syntax), checked by usecase::check_edit at the moment of detection.
  Answer<Review> edit(std::size_t id, const std::string& code, const std::string& reviewer, const std::string& reason);
  Answer<void> instruct(const std::string& text);

  // --- views ---
  [[nodiscard]] Status status() const;
  [[nodiscard]] CellView cell() const;
  [[nodiscard]] std::optional<execute::PlanSnapshot> plan() const;  // the plan in force, its state at now
  [[nodiscard]] std::vector<execute::TraceEvent> events(std::size_t since = 0) const;  // event `since` + 1, ...
  [[nodiscard]] std::vector<Review> reviews() const;
  [[nodiscard]] std::vector<Handling> handlings() const;
  [[nodiscard]] std::expected<std::vector<repository::Match>, model::Error> search(const std::string& words) const;

  // Whether an operator stopped the session; wait() blocks until then or `interrupted` becomes true.
  [[nodiscard]] bool stopping() const;
  void wait(const std::atomic<bool>* interrupted = nullptr) const;
  // Blocks until the session changes (an event, a phase, a review) or `timeout` passes.
  void wait_change(std::chrono::milliseconds timeout) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace mend::serve
