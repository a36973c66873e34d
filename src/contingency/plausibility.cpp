#include <mend/contingency/plausibility.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/validate.hpp>

#include <algorithm>
#include <variant>

namespace mend::contingency {
namespace {

using model::format_number;

std::string seconds(double s) { return format_number(s, 1) + " s"; }

class Checker {
 public:
  Checker(const model::Cell& cell, const CellRanges& ranges, std::optional<double> detected)
      : cell_(cell), ranges_(ranges), detected_(detected) {}

  // A task of `agent` taking `duration`: a wait against the nominal makespan, other work against the agent's
  // longest task.
  void task(const std::string& what, const std::string& task_id, const std::optional<std::string>& agent,
            std::optional<double> duration) {
    if (!duration) return;
    if (procedure::task_verb(task_id) == "wait") return wait(what + " waits " + seconds(*duration), *duration);
    if (!agent) return;
    const auto id = cell_.find_agent(*agent);
    const double own = id && id->index() < ranges_.longest_task.size() ? ranges_.longest_task[id->index()] : 0;
    const double longest = own > 0 ? own : ranges_.longest_any;
    if (longest <= 0 || *duration <= task_duration_factor * longest) return;
    found_.push_back("implausible task duration: " + what + " takes " + seconds(*duration) + " for " + *agent +
                     ", more than " + format_number(task_duration_factor) + " times the longest task " +
                     (own > 0 ? *agent + " has" : "of") + " in the cell (" + seconds(longest) + ")");
  }

  void wait(const std::string& what, double waited) {
    const double limit = wait_factor * ranges_.nominal_makespan;
    if (ranges_.nominal_makespan <= 0 || waited <= limit) return;
    found_.push_back("implausible wait: " + what + ", longer than the cell's whole nominal plan (" +
                     seconds(ranges_.nominal_makespan) + ")");
  }

  void operation(const procedure::Operation& o) {
    if (const auto* n = std::get_if<procedure::AddNode>(&o.op))
      task("add_node '" + n->id + "'", n->id, n->agent, n->duration);
    else if (const auto* m = std::get_if<procedure::AddAgentModel>(&o.op))
      task("add_agent_model '" + m->task + "'", m->task, m->agent, m->duration);
    else if (const auto* s = std::get_if<procedure::SetAgentState>(&o.op);
             s && s->state == "unavailable" && s->until && detected_)
      wait("set_agent_state keeps " + s->agent + " away until " + seconds(*s->until) + ", " +
               seconds(*s->until - *detected_) + " after the detection",
           *s->until - *detected_);
  }

  void replan(double makespan) {
    if (!detected_) return;
    const double remaining = makespan - *detected_;
    const double limit = remaining_makespan_factor * ranges_.nominal_makespan;
    if (ranges_.nominal_makespan <= 0 || remaining <= limit) return;
    found_.push_back("implausible makespan growth: the re-plan ends at " + seconds(makespan) + ", " +
                     seconds(remaining) + " after the detection at " + seconds(*detected_) + ", more than " +
                     format_number(remaining_makespan_factor) + " times the cell's nominal makespan (" +
                     seconds(ranges_.nominal_makespan) + "; undoing all work done and doing it again fits in that)");
  }

  std::vector<std::string> found() && { return std::move(found_); }

 private:
  const model::Cell& cell_;
  const CellRanges& ranges_;
  std::optional<double> detected_;
  std::vector<std::string> found_;
};

}  // namespace

CellRanges cell_ranges(const model::Cell& cell, double nominal_makespan) {
  CellRanges r;
  r.longest_task.assign(cell.agents.size(), 0);
  r.nominal_makespan = nominal_makespan;
  for (const auto& node : cell.nodes)
    for (const auto& c : node.capabilities) {
      if (!c.duration || c.agent.index() >= r.longest_task.size()) continue;
      const double mean = c.duration->mean();
      r.longest_task[c.agent.index()] = std::max(r.longest_task[c.agent.index()], mean);
      r.longest_any = std::max(r.longest_any, mean);
    }
  return r;
}

std::vector<std::string> implausibilities(const procedure::Procedure& procedure, const model::Cell& cell,
                                          const CellRanges& ranges, std::optional<double> detected,
                                          std::optional<double> replanned_makespan) {
  Checker check(cell, ranges, detected);
  for (const auto& o : procedure.operations) check.operation(o);
  if (replanned_makespan) check.replan(*replanned_makespan);
  return std::move(check).found();
}

std::vector<std::string> check_plausibility(const model::Cell& cell, const model::ExecutionState& state,
                                            const model::Contingency& contingency,
                                            const procedure::Procedure& procedure, const RecoverOptions& options) {
  RecoverOptions planned = options;
  if (planned.nominal_makespan <= 0) {
    auto nominal = plan_nominal(cell, options.plan);
    if (!nominal) return {"the cell's nominal plan, which the candidate is measured against, failed: " + nominal.error().str()};
    planned.nominal_makespan = nominal->schedule.makespan;
  }
  const CellRanges ranges = cell_ranges(cell, planned.nominal_makespan);
  auto recovery = recover(cell, state, {{contingency, procedure}}, planned);
  auto found = implausibilities(procedure, cell, ranges, state.now,
                                recovery ? std::optional(recovery->plan.schedule.makespan) : std::nullopt);
  if (!recovery) found.push_back("the candidate cannot be re-planned: " + recovery.error().str());
  return found;
}

}  // namespace mend::contingency
