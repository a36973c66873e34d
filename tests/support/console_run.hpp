#pragma once
// A run of the ATV example as the console serves it (reviewed by a person: the inbox), started in the
// repository `repo` through the run session use case, for the in-process console and session tests.
#include "test_support.hpp"

#include <mend/usecase/run_session.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace mend::test {

struct ConsoleRun {
  std::string scenario = (source_dir() / "examples/scenarios/atv_run/scenario.yaml").string();
  std::optional<std::uint64_t> seed = 7;
  bool mean_durations = false;
};

inline usecase::RunLog console_log(repository::Repository& repo) {
  return {&repo, "the test's repository", [](repository::RunId id) { return "mend serve --resume " + std::to_string(id); }};
}

inline usecase::RunSession console_run(repository::Repository& repo, const ConsoleRun& run = {}) {
  usecase::RunRequest r;
  r.cell.path = (source_dir() / "examples/cells/atv.yaml").string();
  r.scenario_file = run.scenario;
  r.seed = run.seed;
  r.mean_durations = run.mean_durations;
  r.time_limit_s = 2;
  r.review = usecase::ReviewMode::person;
  r.llm.offline = true;
  auto inputs = usecase::read_run_inputs(std::move(r));
  if (!inputs) throw std::runtime_error(inputs.error().error.str());
  auto session = usecase::RunSession::start(std::move(*inputs), console_log(repo));
  if (!session) throw std::runtime_error(session.error().error.str());
  return std::move(*session);
}

}  // namespace mend::test
