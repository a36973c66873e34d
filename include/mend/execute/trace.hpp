#pragma once
// Observers of a run (docs/run.md): the JSON-lines trace, one object per event, and the terminal's progress
// line (time, tasks done of the plan's, the plan's makespan), redrawn in place on a terminal and printed at
// each contingency and re-plan elsewhere.
#include <mend/execute/executor.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>

namespace mend::execute {

// One event as one line of JSON: {"t", "event", "task"?, "agent"?, "detail"?, "makespan"?, "done", "total"}
// (times as the shortest text that reads back to the same double).
[[nodiscard]] std::string trace_line(const TraceEvent& event);

// trace_line() per line into a file, each line flushed as it is written. A file that cannot be opened or
// a line that cannot be written (a full disk, a file-size limit, /dev/full) is a failure naming the file and
// the cause: the run stops there.
class JsonLinesTrace final : public Observer {
 public:
  explicit JsonLinesTrace(const std::filesystem::path& file);  // truncates it
  void on(const TraceEvent& event) override;
  [[nodiscard]] std::optional<std::string> failure() const override { return failure_; }
  // Closes the file: the failure of any write or of the close itself.
  [[nodiscard]] std::optional<std::string> close();

 private:
  void fail();  // from errno
  std::ofstream out_;
  std::string name_;
  std::optional<std::string> failure_;
};

// Keeps every event, for checking a run afterwards.
class TraceRecorder final : public Observer {
 public:
  void on(const TraceEvent& event) override { events.push_back(event); }
  std::vector<TraceEvent> events;
};

// What a finished run's trace must show (docs/run.md): the run complete, every task started and done once at
// most and each task of the final cell done, no task started while its agent was away, every task a recovery
// undid redone. Each finding names the task or agent; empty when the run is sound.
[[nodiscard]] std::vector<std::string> check_run(const RunResult& result, const std::vector<TraceEvent>& events);

class ProgressLine final : public Observer {
 public:
  ProgressLine(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}
  void on(const TraceEvent& event) override;

 private:
  std::ostream& out_;
  bool terminal_;
  double makespan_ = 0;
};

}  // namespace mend::execute
