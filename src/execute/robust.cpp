#include <mend/execute/robust.hpp>
#include <mend/model/number.hpp>

#include <algorithm>
#include <chrono>
#include <random>
#include <set>

namespace mend::execute {
namespace {

// The cell with every duration fixed at `pick(duration)`: what a candidate is planned on.
template <class Pick>
model::Cell with_durations(const model::Cell& cell, Pick pick) {
  model::Cell out = cell;
  for (auto& node : out.nodes)
    for (auto& c : node.capabilities)
      if (c.duration) c.duration = model::Duration::fixed(std::max(pick(*c.duration), 0.01 * c.duration->mean()));
  return out;
}

// What makes two plans the same for the executor: each task's agent and each agent's order.
std::vector<std::size_t> signature(const schedule::Schedule& s) {
  std::vector<const schedule::Assignment*> order;
  for (const auto& a : s.assignments) order.push_back(&a);
  std::sort(order.begin(), order.end(), [](const auto* x, const auto* y) {
    return std::tie(x->agent, x->start, x->task) < std::tie(y->agent, y->start, y->task);
  });
  std::vector<std::size_t> out;
  for (const auto* a : order) out.push_back(a->agent.index()), out.push_back(a->task.index());
  return out;
}

bool better(const RobustCandidate& a, const RobustCandidate& b) {
  if (a.spread.p90 != b.spread.p90) return a.spread.p90 < b.spread.p90;
  return a.schedule.makespan < b.schedule.makespan;
}

}  // namespace

std::expected<RobustChoice, model::Error> choose_robust(const model::Cell& cell, const model::ExecutionState& state,
                                                      const schedule::Schedule& nominal,
                                                      const schedule::PlanOptions& plan,
                                                      const RobustOptions& options) {
  std::vector<std::pair<std::string, model::Cell>> planned_on;
  for (double k : options.pessimism)
    planned_on.emplace_back("mean + " + model::format_number(k) + " sd", with_durations(cell, [k](const model::Duration& d) {
                              return d.mean() + k * d.standard_deviation();
                            }));
  std::mt19937_64 rng(options.seed);
  for (std::size_t i = 0; i < options.sampled_plans; ++i)
    planned_on.emplace_back("sampled durations " + std::to_string(i + 1), with_durations(cell, [&rng](const model::Duration& d) {
                              return sample_duration(d, rng);
                            }));

  auto timed = [&](const schedule::Schedule& s) { return dispatched({cell, state, s}); };
  auto spread = [&](const schedule::Schedule& s, std::size_t runs) {
    return makespan_distribution({cell, state, s}, runs, options.seed);
  };
  auto candidate = [&](std::string origin, schedule::Schedule s) {
    s.lower_bound = nominal.lower_bound;
    s.status = s.makespan <= nominal.lower_bound ? schedule::Status::optimal : schedule::Status::feasible;
    RobustCandidate c{std::move(origin), std::move(s), {}};
    c.spread = spread(c.schedule, options.samples);
    return c;
  };
  RobustChoice choice;
  auto nominal_timed = timed(nominal);
  if (!nominal_timed) return std::unexpected(model::Error{"the plan on mean durations cannot be dispatched", {}, {}});
  choice.nominal = candidate("mean durations", *nominal_timed);
  choice.nominal.schedule.status = nominal.status;
  choice.chosen = choice.nominal;
  std::set<std::vector<std::size_t>> seen{signature(nominal)};
  for (const auto& [origin, changed] : planned_on) {
    auto made = schedule::plan(changed, state, plan);
    if (!made) return std::unexpected(made.error());
    if (!seen.insert(signature(made->schedule)).second) continue;
    if (auto t = timed(made->schedule))
      if (RobustCandidate c = candidate(origin, *t); better(c, choice.chosen)) choice.chosen = std::move(c);
  }
  choice.candidates = seen.size();

  // The local search, screened on the first runs of the shared seeds (common random numbers: a change is
  // judged on the same durations as what it changes).
  const std::size_t screening = std::min(options.screening, options.samples);
  schedule::Schedule current = choice.chosen.schedule;
  double current_p90 = spread(current, screening).p90;
  // Half the changes touch a task whose duration varies: that is where a plan loses time.
  std::vector<std::size_t> movable, varying;
  for (std::size_t i = 0; i < current.assignments.size(); ++i) {
    const auto& a = current.assignments[i];
    if (a.origin != model::TaskStatus::pending) continue;
    movable.push_back(i);
    const model::Capability* c = cell.capability(a.task, a.agent);
    if (c && c->duration && c->duration->standard_deviation() > 0) varying.push_back(i);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.time_limit_s);
  std::mt19937_64 pick(options.seed);
  for (std::size_t m = 0; m < options.moves && !movable.empty() && std::chrono::steady_clock::now() < deadline; ++m) {
    if (plan.cancel && plan.cancel->load()) break;
    schedule::Schedule tried = current;
    const auto& from = !varying.empty() && pick() % 2 == 0 ? varying : movable;
    auto& a = tried.assignments[from[pick() % from.size()]];
    const auto& capable = cell.node(a.task).capabilities;
    if (pick() % 2 == 0 && capable.size() > 1) {
      // To another capable agent, at the same place in time.
      model::AgentId to = capable[pick() % capable.size()].agent;
      if (to == a.agent) continue;
      a.agent = to;
    } else {
      // Swapped with the next task on its agent.
      schedule::Assignment* next = nullptr;
      for (auto& b : tried.assignments)
        if (b.agent == a.agent && b.origin == model::TaskStatus::pending && b.start > a.start &&
            (!next || b.start < next->start))
          next = &b;
      if (!next) continue;
      std::swap(a.start, next->start);
      std::swap(a.end, next->end);
    }
    ++choice.moves_tried;
    auto t = timed(tried);
    if (!t) continue;  // the new order waits on itself
    const double p90 = spread(*t, screening).p90;
    if (p90 < current_p90) {
      current = std::move(*t);
      current_p90 = p90;
      ++choice.moves_kept;
    }
  }
  if (choice.moves_kept > 0)
    if (RobustCandidate c = candidate(choice.chosen.origin + ", then " + std::to_string(choice.moves_kept) +
                                          " local change(s)",
                                      current);
        better(c, choice.chosen))
      choice.chosen = std::move(c);
  return choice;
}

}  // namespace mend::execute
