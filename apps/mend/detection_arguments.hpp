#pragma once
// The options of a detected contingency, the same on `recover`, `propose` and `instruct`: the contingency
// file, the state at detection (--state FILE, or --at T on the nominal plan: --nominal FILE, else mend's own),
// the rules of a cell in the authors' format, and the planner's limits (--time-limit, --seed).
#include <mend/usecase/recovery_input.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace mend::cli {

struct DetectionArgs {
  std::string contingency;
  std::string state;
  double at = -1;       // < 0: not given
  std::string nominal;  // with --at: the plan whose state at that time is used (default: mend's own)
  std::string rules;
  double time_limit = 10;
  std::uint64_t seed = 1;
};

// `contingency` is the help text of --contingency (which is required).
void add_detection_options(CLI::App& app, DetectionArgs& args, const std::string& contingency);

// The recovery request of the options, for `cell`.
[[nodiscard]] usecase::RecoveryRequest detection_request(const DetectionArgs& args, const usecase::CellFiles& cell,
                                                         io::Compat compat);

}  // namespace mend::cli
