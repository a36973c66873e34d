#pragma once
// Schedule files (docs/schedule-format.md): mend's JSON and CSV, and the paper authors' allocation
// YAML (a list of {task_id, agent, start, end, ...} with `p1_`-prefixed ids). Writers for all three;
// a reader for JSON, CSV and the authors' YAML so `mend check` can judge any of them.
#include <mend/io/document.hpp>
#include <mend/model/cell.hpp>
#include <mend/schedule/schedule.hpp>

#include <nlohmann/json.hpp>

#include <expected>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mend::io {

// Extra facts a writer records beside the schedule (solver statistics, seed, timings), as name → number.
using ScheduleFacts = std::vector<std::pair<std::string, double>>;

// {"format": "mend-schedule", "version": 1, "cell", "status", "makespan", "lower_bound", "gap",
//  "assignments": [{task, path, agent, start, end, origin}], "agents": {agent: [task...]},
//  "blocked": [{task, path, reason}], "facts": {...}}
[[nodiscard]] nlohmann::ordered_json schedule_document(const model::Cell& cell, const schedule::Schedule& schedule,
                                                       const ScheduleFacts& facts = {});
[[nodiscard]] std::string write_schedule_json(const model::Cell& cell, const schedule::Schedule& schedule,
                                              const ScheduleFacts& facts = {});
// One row per task: task,path,agent,start,end,duration,origin,reason (blocked tasks: origin "blocked",
// no agent or times). Fields are quoted when they hold a comma, quote or newline.
[[nodiscard]] std::string write_schedule_csv(const model::Cell& cell, const schedule::Schedule& schedule);
// The authors' allocation YAML: per task {task_id, agent, agent_specific_order, sequential_dependencies,
// start, end}, ordered by agent then start. Ids are written as the cell names them.
[[nodiscard]] std::string write_authors_allocation(const model::Cell& cell, const schedule::Schedule& schedule);

struct LoadedSchedule {
  schedule::Schedule schedule;
  bool has_claims = false;         // the file states makespan, bound and status (mend's JSON does)
  model::Diagnostics diagnostics;  // warnings (e.g. a `p1_` prefix stripped to find a task)
  std::string format;              // "mend-json", "csv" or "authors-yaml"
};

// Reads any of the three formats (by content: a .csv file, a map with `assignments`, or the authors' list);
// every task and agent must exist in the cell. Authors' ids are matched as written, else with their
// `pN_` product prefix removed.
[[nodiscard]] std::expected<LoadedSchedule, model::Error> read_schedule(const std::filesystem::path& path,
                                                                        const model::Cell& cell);
[[nodiscard]] std::expected<LoadedSchedule, model::Error> parse_schedule(std::string_view text,
                                                                         const std::string& file,
                                                                         const model::Cell& cell);

}  // namespace mend::io
