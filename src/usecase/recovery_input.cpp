#include <mend/usecase/recovery_input.hpp>

#include <mend/io/cell_overlay.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/io/state_io.hpp>
#include <mend/model/detection.hpp>
#include <mend/procedure/source.hpp>
#include <mend/schedule/snapshot.hpp>

#include <algorithm>

namespace mend::usecase {
namespace {

model::Error usage(std::string message) { return {std::move(message), {}, model::ErrorKind::unreadable}; }

}  // namespace

std::expected<void, model::Error> check(const Detection& detection) {
  if (detection.state_file.empty() == !detection.at)
    return std::unexpected(usage("give the execution state at detection: a state file or a detection time "
                                 "(--state FILE or --at SECONDS), not both"));
  if (!detection.nominal_file.empty() && !detection.at)
    return std::unexpected(usage("a nominal plan goes with a detection time (--nominal with --at): the state is "
                                 "read off that plan at that time"));
  return {};
}

std::expected<DetectedState, model::Error> state_at_detection(const model::Cell& cell, const Detection& detection,
                                                              const schedule::PlanOptions& plan) {
  if (auto usable = check(detection); !usable) return std::unexpected(usable.error());
  DetectedState out;
  if (!detection.state_file.empty()) {
    auto state = io::read_state(detection.state_file, cell);
    if (!state) return std::unexpected(state.error());
    out.state = std::move(*state);
    return out;
  }
  if (!detection.nominal_file.empty()) {
    auto read = io::read_schedule(detection.nominal_file, cell);
    if (!read) return std::unexpected(read.error());
    out.state = schedule::state_at(read->schedule, *detection.at);
    // A file's own makespan claim is not trusted: the plan ends with its last task.
    for (const auto& a : read->schedule.assignments) out.nominal_makespan = std::max(out.nominal_makespan, a.end);
    return out;
  }
  auto planned = contingency::plan_nominal(cell, plan);
  if (!planned) return std::unexpected(planned.error());
  out.state = schedule::state_at(planned->schedule, *detection.at);
  out.nominal_makespan = planned->schedule.makespan;
  return out;
}

std::expected<std::vector<contingency::Handling>, model::Error> pair_procedures(
    const std::vector<io::ContingencyEntry>& entries, const std::vector<procedure::Procedure>& procedures,
    const std::string& procedure_file) {
  std::vector<contingency::Handling> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const procedure::Procedure* chosen = nullptr;
    if (!e.procedure.empty()) {
      for (const auto& p : procedures)
        if (p.name == e.procedure) chosen = &p;
      if (!chosen)
        return std::unexpected(usage(procedure_file + ": no procedure named '" + e.procedure +
                                     "' (asked for by contingency '" + e.contingency.name + "')"));
    } else if (i < procedures.size()) {
      chosen = &procedures[i];
    } else {
      return std::unexpected(usage("contingency '" + e.contingency.name + "' has no procedure: " + procedure_file +
                                   " holds " + std::to_string(procedures.size()) +
                                   "; name one with `procedure:` in the contingency file"));
    }
    out.push_back({e.contingency, *chosen});
  }
  return out;
}

std::expected<DetectionInputs, InputFailure> read_detection_inputs(const RecoveryRequest& request) {
  auto fail = [](const std::string& input, model::Error error) {
    return std::unexpected(InputFailure{input, std::move(error)});
  };
  if (auto usable = check(request.detection); !usable) return fail("", usable.error());
  auto loaded = load(request.cell, request.compat);
  if (!loaded) return fail(request.cell.label(), loaded.error());
  DetectionInputs in{.cell = std::move(loaded->cell)};
  if (!request.rules.empty())
    if (auto applied = io::apply_rules(in.cell, request.rules); !applied) return fail(request.rules, applied.error());

  auto detected = state_at_detection(in.cell, request.detection, request.plan);
  if (!detected) {
    const auto& d = request.detection;
    return fail(!d.state_file.empty() ? d.state_file : !d.nominal_file.empty() ? d.nominal_file : request.cell.label(),
                detected.error());
  }
  in.state = std::move(detected->state);
  in.options = {.plan = request.plan,
                .validate = validate_options(request.compat),
                .nominal_makespan = detected->nominal_makespan};

  auto entries = io::read_contingencies(request.contingency_file, in.cell);
  if (!entries) return fail(request.contingency_file, entries.error());
  in.contingencies = std::move(*entries);
  for (const auto& e : in.contingencies) model::stop_failed_work(in.cell, in.state, e.contingency);
  return in;
}

std::expected<RecoveryInputs, InputFailure> read_recovery_inputs(const RecoveryRequest& request) {
  auto detected = read_detection_inputs(request);
  if (!detected) return std::unexpected(detected.error());
  auto fail = [](const std::string& input, model::Error error) {
    return std::unexpected(InputFailure{input, std::move(error)});
  };
  auto procedures = procedure::read_procedures(request.procedure_file, {.from = request.procedure_syntax});
  if (!procedures) return fail(request.procedure_file, procedures.error());
  auto handlings = pair_procedures(detected->contingencies, *procedures, request.procedure_file);
  if (!handlings) return fail(request.procedure_file, handlings.error());
  return RecoveryInputs{.cell = std::move(detected->cell),
                        .state = std::move(detected->state),
                        .handlings = std::move(*handlings),
                        .options = std::move(detected->options)};
}

}  // namespace mend::usecase
