#pragma once
// What both offline generators need to know about a cell around a contingency: the words of ids, the agent
// involved and where it works, the agents that could take a role, and task-model durations of similar tasks.
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>
#include <mend/model/state.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::generate::detail {

// The lower-case words of an id or a phrase, without a leading "recovery" and without one-letter words
// (station prefixes such as "B_"): "B_insert_engine" -> insert, engine.
[[nodiscard]] std::vector<std::string> words(std::string_view text);
// An id-safe lower-case name of a phrase, every word kept: "tech_E sick" -> "tech_e_sick".
[[nodiscard]] std::string slug(std::string_view text);
// What a procedure for the contingency is called in ids: the slug of its name, else of its failed node; empty
// when it has neither. Procedures are named recovery_<this>, their top node recovery-<this>.
[[nodiscard]] std::string contingency_slug(const model::Contingency& contingency);
// The share of words two lists have in common (Jaccard), 1 when both are empty.
[[nodiscard]] double overlap(const std::vector<std::string>& a, const std::vector<std::string>& b);

// The agent the contingency concerns: its `agent`, else the agent the state says ran the failed task, else the
// fastest agent able to do the failed task (when it is atomic).
[[nodiscard]] std::optional<model::AgentId> involved_agent(const model::Cell& cell, const model::ExecutionState* state,
                                                           const model::Contingency& contingency);
// The station the contingency happened at: the involved agent's, else that of an agent able to do the failed
// task, else that of the agents of the failed node's parent (a platform's transfer into station L is at L).
[[nodiscard]] std::optional<std::string> contingency_station(const model::Cell& cell,
                                                             const model::ExecutionState* state,
                                                             const model::Contingency& contingency);
// Where an agent works, seen from the contingency's station: there (`local`), at a contingency station (a
// repair agent), at no station (a roaming agent, or a mobile platform), or at another production station.
enum class Place { local, repair, roaming, elsewhere };
[[nodiscard]] Place place_of(const model::Cell& cell, model::AgentId agent, const std::optional<std::string>& station);
// An agent at another production station is fixed there (robots) or runs that station (its operators): it never
// takes a role in a recovery it is not named in.
[[nodiscard]] inline bool can_come(Place place) { return place != Place::elsewhere; }

// True when the agent is away at the state's time (an open unavailability, or marked unavailable in the cell).
[[nodiscard]] bool is_away(const model::Cell& cell, const model::ExecutionState* state, model::AgentId agent);

// A duration taken from the cell's task model: the task whose id shares the verb and most other words with
// `id`, done by `agent` (or, failing that, by an agent of the same kind).
struct Estimate {
  double seconds = 0;
  std::string task;   // the task it was taken from
  std::string agent;  // whose duration it is
};
[[nodiscard]] std::optional<Estimate> similar_task_duration(const model::Cell& cell, model::AgentId agent,
                                                            std::string_view id);
// The mean duration of `agent` on `task`, when the task model gives one.
[[nodiscard]] std::optional<double> duration_of(const model::Cell& cell, model::NodeId task, model::AgentId agent);

}  // namespace mend::generate::detail
