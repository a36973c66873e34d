#pragma once
// What a run of a cell through a scenario is started with (docs/run.md), in the library's own terms: every
// front end (`mend run`, the console) builds one, and the run log's header keeps it, so that a resumed run
// starts again the same way. The header names its fields itself (request_version 1), not after any front
// end's options: renaming an option does not break resuming. Headers written before it (the command line's
// option names) are still read.
#include <mend/execute/pipeline.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/usecase/generator_choice.hpp>

#include <cstdint>
#include <expected>
#include <optional>
#include <string>
#include <string_view>

namespace mend::usecase {

// Who approves the generated procedures: the simulated reviewer (a stated delay model; its approvals serve
// simulations only), or a person, whom the front end asks (RunHooks::reviewer: the terminal, the console).
enum class ReviewMode { simulated, person };
[[nodiscard]] std::string_view to_string(ReviewMode mode);  // "simulated", "person"
[[nodiscard]] std::optional<ReviewMode> parse_review_mode(std::string_view text);

// The files a run writes; empty: not written ("-" for standard output where a front end allows it).
struct RunOutputs {
  std::string trace;   // every event, one JSON object per line
  std::string gantt;   // the run as it happened (HTML)
  std::string report;  // the report page (HTML)
  bool json = false;   // the result is shown as one JSON object rather than text
};

struct RunRequest {
  CellFiles cell;
  io::Compat compat = io::Compat::strict;
  // The events: a scenario file, or JSON lines ("-": standard input); exactly one of the two.
  std::string scenario_file;
  std::string event_lines_file;
  std::optional<std::uint64_t> seed;  // of the durations and review delays; default the scenario's, else 1
  bool mean_durations = false;        // every task takes its mean duration (no sampling)
  double time_limit_s = 10;           // the planner's, per plan
  std::size_t samples = 0;            // sampled-duration runs per plan for its makespan spread (0: none)
  ReviewMode review = ReviewMode::simulated;
  execute::ReviewDelay review_delay;  // the simulated reviewer's
  std::string reviewer;               // the person reviewing (ReviewMode::person)
  std::size_t k = 3;                  // approved procedures retrieved as a generator's examples
  std::size_t candidates = 3;         // candidates a generator offers the reviewer at most
  LlmSettings llm;
  RunOutputs outputs;

  // The events' file, for messages: the scenario file or the JSON lines.
  [[nodiscard]] const std::string& events_file() const {
    return event_lines_file.empty() ? scenario_file : event_lines_file;
  }
};

// The request with every file path absolute (standard input, "-", and empty paths stay as they are), as a log
// keeps it: a resumed run finds the same files from any folder.
[[nodiscard]] RunRequest with_absolute_paths(RunRequest request);

// A run log's header: the request, the cell as it was run (native JSON) and the events as they were read, so
// that a resumed run can check that its files still give the same cell.
struct RunLogHeader {
  static constexpr int version = 1;
  RunRequest request;
  std::string cell;
  std::string events_text;
};

// {"request_version": 1, "request": {...}, "cell_as_run": ..., "events_as_read": ...}.
[[nodiscard]] std::string write_header(const RunLogHeader& header);
// Reads a header of this version or of an earlier one (the command line's {"args": {...}, "compat", "cell",
// "events_text"}). An error (kind unreadable) says what could not be read.
[[nodiscard]] std::expected<RunLogHeader, model::Error> read_header(std::string_view text);

}  // namespace mend::usecase
