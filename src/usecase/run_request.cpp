#include <mend/usecase/run_request.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>

namespace mend::usecase {
namespace {

using Json = nlohmann::ordered_json;

model::Error header_error(std::string message) {
  model::Error e;
  e.kind = model::ErrorKind::unreadable;
  e.message = std::move(message);
  return e;
}

std::string absolute(const std::string& path) {
  if (path.empty() || path == "-") return path;
  std::error_code ec;
  const auto full = std::filesystem::absolute(path, ec);
  return ec ? path : full.lexically_normal().string();
}

Json optional_json(const auto& value) { return value ? Json(*value) : Json(); }

template <typename T>
std::optional<T> optional_from(const Json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<T>();
}

io::Compat compat_from(const std::string& name) {
  for (const auto& [known, value] : compat_names())
    if (known == name) return value;
  throw std::invalid_argument("unknown cell reading '" + name + "'");
}

ReviewMode review_mode_from(const std::string& name) {
  if (auto mode = parse_review_mode(name)) return *mode;
  throw std::invalid_argument("unknown review mode '" + name + "'");
}

Json request_json(const RunRequest& r) {
  return {{"cell",
           {{"file", r.cell.path}, {"htn", r.cell.htn}, {"task_model", r.cell.task_model},
            {"problem", r.cell.problem}, {"reading", compat_name(r.compat)}}},
          {"events", {{"scenario_file", r.scenario_file}, {"event_lines_file", r.event_lines_file}}},
          {"seed", optional_json(r.seed)},
          {"durations", r.mean_durations ? "mean" : "sampled"},
          {"plan_time_limit_s", r.time_limit_s},
          {"spread_samples", r.samples},
          {"review",
           {{"mode", to_string(r.review)}, {"reviewer", r.reviewer}, {"delay_median_s", r.review_delay.median_s},
            {"delay_sigma", r.review_delay.sigma}, {"delay_cap_s", r.review_delay.cap_s},
            {"examples", r.k}, {"candidates", r.candidates}}},
          {"llm",
           {{"url", r.llm.url}, {"model", r.llm.model}, {"offline", r.llm.offline},
            {"repair_rounds", r.llm.repair_rounds}, {"temperature", r.llm.temperature},
            {"seed", optional_json(r.llm.seed)}}},
          {"outputs",
           {{"trace", r.outputs.trace}, {"gantt", r.outputs.gantt}, {"report", r.outputs.report},
            {"result_json", r.outputs.json}}}};
}

RunRequest request_from(const Json& j) {
  RunRequest r;
  const auto& cell = j.at("cell");
  r.cell = {cell.at("file").get<std::string>(), cell.at("htn").get<std::string>(),
            cell.at("task_model").get<std::string>(), cell.at("problem").get<std::string>()};
  r.compat = compat_from(cell.at("reading").get<std::string>());
  r.scenario_file = j.at("events").at("scenario_file").get<std::string>();
  r.event_lines_file = j.at("events").at("event_lines_file").get<std::string>();
  r.seed = optional_from<std::uint64_t>(j.at("seed"));
  r.mean_durations = j.at("durations").get<std::string>() == "mean";
  r.time_limit_s = j.at("plan_time_limit_s").get<double>();
  r.samples = j.at("spread_samples").get<std::size_t>();
  const auto& review = j.at("review");
  r.review = review_mode_from(review.at("mode").get<std::string>());
  r.reviewer = review.at("reviewer").get<std::string>();
  r.review_delay = {review.at("delay_median_s").get<double>(), review.at("delay_sigma").get<double>(),
                    review.at("delay_cap_s").get<double>()};
  // Logged before runs chose them: the numbers those runs used.
  r.k = review.value("examples", std::size_t{3});
  r.candidates = review.value("candidates", std::size_t{3});
  const auto& llm = j.at("llm");
  r.llm = {llm.at("url").get<std::string>(), llm.at("model").get<std::string>(), llm.at("offline").get<bool>(),
           llm.at("repair_rounds").get<int>(), llm.at("temperature").get<double>(),
           optional_from<long long>(llm.at("seed"))};
  const auto& outputs = j.at("outputs");
  r.outputs = {outputs.at("trace").get<std::string>(), outputs.at("gantt").get<std::string>(),
               outputs.at("report").get<std::string>(), outputs.at("result_json").get<bool>()};
  return r;
}

// The header before request_version 1: `mend run`'s options by their names ("args"), the reading beside them.
RunRequest request_from_options(const Json& args, const std::string& compat) {
  RunRequest r;
  const auto paths = args.at("paths").get<std::vector<std::string>>();
  r.cell = {paths.empty() ? std::string() : paths.front(), args.at("htn").get<std::string>(),
            args.at("task_model").get<std::string>(), args.at("problem").get<std::string>()};
  r.compat = compat_from(compat);
  r.scenario_file = args.at("scenario").get<std::string>();
  r.event_lines_file = args.at("events").get<std::string>();
  r.seed = optional_from<std::uint64_t>(args.at("seed"));
  r.mean_durations = args.at("mean_durations").get<bool>();
  r.time_limit_s = args.at("time_limit").get<double>();
  r.samples = args.at("samples").get<std::size_t>();
  r.review = args.at("review_mode").get<std::string>() == "terminal" ? ReviewMode::person : ReviewMode::simulated;
  r.reviewer = args.at("reviewer").get<std::string>();
  r.review_delay = {args.at("review_median").get<double>(), args.at("review_sigma").get<double>(),
                    args.at("review_cap").get<double>()};
  r.llm = {args.at("llm_url").get<std::string>(), args.at("llm_model").get<std::string>(),
           args.at("offline").get<bool>(), args.at("repair_rounds").get<int>(), args.at("temperature").get<double>(),
           optional_from<long long>(args.at("llm_seed"))};
  r.outputs = {args.at("trace").get<std::string>(), args.at("gantt").get<std::string>(),
               args.at("report").get<std::string>(), args.at("json").get<bool>()};
  return r;
}

}  // namespace

std::string_view to_string(ReviewMode mode) { return mode == ReviewMode::person ? "person" : "simulated"; }

std::optional<ReviewMode> parse_review_mode(std::string_view text) {
  for (auto mode : {ReviewMode::simulated, ReviewMode::person})
    if (to_string(mode) == text) return mode;
  return std::nullopt;
}

RunRequest with_absolute_paths(RunRequest r) {
  for (auto* p : {&r.cell.path, &r.cell.htn, &r.cell.task_model, &r.cell.problem, &r.scenario_file,
                  &r.event_lines_file, &r.outputs.trace, &r.outputs.gantt, &r.outputs.report})
    *p = absolute(*p);
  return r;
}

std::string write_header(const RunLogHeader& h) {
  return Json{{"request_version", RunLogHeader::version},
              {"request", request_json(h.request)},
              {"cell_as_run", h.cell},
              {"events_as_read", h.events_text}}
      .dump();
}

std::expected<RunLogHeader, model::Error> read_header(std::string_view text) {
  try {
    const auto j = Json::parse(text);
    if (j.contains("request_version")) {
      const int version = j.at("request_version").get<int>();
      if (version != RunLogHeader::version)
        return std::unexpected(header_error("its request is of version " + std::to_string(version) +
                                            ", which this mend does not know (written by a newer mend?)"));
      return RunLogHeader{request_from(j.at("request")), j.at("cell_as_run").get<std::string>(),
                          j.at("events_as_read").get<std::string>()};
    }
    return RunLogHeader{request_from_options(j.at("args"), j.at("compat").get<std::string>()),
                        j.at("cell").get<std::string>(), j.at("events_text").get<std::string>()};
  } catch (const std::exception& e) {  // nlohmann's, and an unknown name
    return std::unexpected(header_error(std::string("it cannot be read (written by another version of mend?): ") +
                                        e.what()));
  }
}

}  // namespace mend::usecase
