#pragma once
// The recovery pipeline the executor calls on a contingency (docs/run.md): an approved procedure of the
// repository written for this very contingency (same name, or same failed node and category) that is valid
// now (no review needed), else a generator's best valid candidate, stored as
// proposed with its attempts and approved by the simulated reviewer after a sampled delay. The reviewer is a
// stated model, not a person: a lognormal delay capped like the paper's human model, recorded as the reviewer.
#include <mend/execute/executor.hpp>
#include <mend/generate/generator.hpp>
#include <mend/repository/repository.hpp>

#include <cstdint>
#include <random>
#include <string>

namespace mend::execute {

// How long the simulated reviewer takes to read and approve a proposal: lognormal with this median and
// log-standard-deviation, never more than the cap (the paper caps its human model at 10 minutes).
struct ReviewDelay {
  double median_s = 30;
  double sigma = 0.5;
  double cap_s = 600;
};

struct PipelineOptions {
  std::size_t k = 3;  // examples retrieved for a generator
  ReviewDelay review;
  std::string reviewer = "simulated reviewer";
  std::uint64_t seed = 1;  // the reviewer's delays
  procedure::ValidateOptions validate;
};

class RepositoryPipeline {
 public:
  // `generator` answers contingencies, `instruction_reader` those with an expert's instruction; the
  // repository and both generators must outlive the pipeline.
  RepositoryPipeline(repository::Repository& repo, const generate::Generator& generator,
                     const generate::Generator& instruction_reader, PipelineOptions options);
  std::expected<Approval, model::Error> operator()(const model::Cell& cell, const model::ExecutionState& state,
                                                   const model::Contingency& contingency,
                                                   const std::string& instruction);
  // As the executor takes it.
  [[nodiscard]] Procure procure();

 private:
  repository::Repository& repo_;
  const generate::Generator& generator_;
  const generate::Generator& instruction_reader_;
  PipelineOptions options_;
  std::mt19937_64 rng_;
};

}  // namespace mend::execute
