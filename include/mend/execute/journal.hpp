#pragma once
// The run's durable log (docs/run.md): every event, plan and approval of a run is appended to the run log in
// the repository file and committed before anything else sees it. A run that was killed resumes by running
// again from its start on the same inputs, taking its logged plans and approvals instead of making them
// anew and checking that each event comes out as logged; from where the log ends it goes on live. So the
// resumed run's trace is the one an uninterrupted run would have written: no task lost or repeated.
#include <mend/execute/executor.hpp>
#include <mend/repository/repository.hpp>

#include <atomic>
#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::execute {

class Journal final : public Observer {
 public:
  // A new run: its header (what it was started with, for resuming) is stored. Each journal holds its run
  // (repository::Repository::lock_run) while it lives: one run, one live process.
  [[nodiscard]] static std::expected<Journal, model::Error> start(repository::Repository& repo, std::string header);
  // A run that did not finish, to be replayed and continued. A finished run is refused (`unreadable`), and so
  // is one another process holds (`unwritable`), before its log is read.
  [[nodiscard]] static std::expected<Journal, model::Error> resume(repository::Repository& repo,
                                                                   repository::RunId id);

  [[nodiscard]] repository::RunId id() const { return id_; }
  [[nodiscard]] const std::string& header() const { return header_; }
  // Events, plans and approvals the log held when the run resumed.
  [[nodiscard]] std::size_t logged_events() const { return events_.size(); }
  [[nodiscard]] std::size_t logged_plans() const { return plans_.size(); }
  [[nodiscard]] std::size_t logged_approvals() const { return approvals_.size(); }

  // The logged plans for the executor to take, and the hook that logs each new one.
  void prepare(RunOptions& options);
  // Each call returns the logged approval of that contingency, or, past the log, asks `inner`. No
  // transaction spans `inner`: a person's review may take minutes, and other processes must meanwhile read
  // and write the repository. The answer is logged by record_approval instead, which `inner` (the pipeline's
  // PipelineOptions::on_approval) calls in the transaction that stores the approval: both are kept, or neither.
  [[nodiscard]] Procure procure(Procure inner);
  // Appends an approval past the logged ones.
  std::expected<void, model::Error> record_approval(const Approval& approval);

  // Events that came from outside the run (a console's reported events), as their front end records them:
  // each logged before it takes effect, and given back when the run resumes, in order.
  [[nodiscard]] const std::vector<std::string>& logged_injections() const { return injections_; }
  std::expected<void, model::Error> record_injection(const std::string& body);
  // Whether the run has not yet come past its logged events.
  [[nodiscard]] bool replaying() const { return events_seen_ < events_.size(); }

  // Before the log's end: checks the event against the logged one. After it: appends the event. The end
  // event is kept for finish: a run stopped by Ctrl-C has not ended.
  void on(const TraceEvent& event) override;
  [[nodiscard]] std::optional<std::string> failure() const override { return failure_; }

  // Logs the end event and marks the run finished with a one-line outcome (one transaction); a run that
  // diverged from its log is not marked.
  std::expected<void, model::Error> finish(const RunResult& result);

 private:
  Journal(repository::Repository& repo, repository::RunId id, std::string header, repository::RunLock lock)
      : repo_(&repo), id_(id), header_(std::move(header)), lock_(std::move(lock)) {}
  std::expected<void, model::Error> append(std::string_view kind, const std::string& body);

  repository::Repository* repo_;
  repository::RunId id_;
  std::string header_;
  repository::RunLock lock_;  // this process's hold on the run, for as long as the journal lives
  std::vector<std::string> events_;  // logged trace lines
  std::vector<schedule::Schedule> plans_;
  std::vector<Approval> approvals_;
  std::vector<std::string> injections_;
  std::size_t events_seen_ = 0;
  std::size_t approvals_given_ = 0;
  std::optional<std::string> failure_;
  std::optional<std::string> end_;  // the end event, logged by finish
};

// A plan and an approval as the run log stores them (JSON; times exact), and back.
[[nodiscard]] std::string plan_record(const schedule::Schedule& schedule);
[[nodiscard]] std::expected<schedule::Schedule, model::Error> read_plan_record(std::string_view body);
[[nodiscard]] std::string approval_record(const Approval& approval);
[[nodiscard]] std::expected<Approval, model::Error> read_approval_record(std::string_view body);

}  // namespace mend::execute
