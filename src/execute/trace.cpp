#include <mend/execute/trace.hpp>
#include <mend/model/number.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <map>

namespace mend::execute {
namespace {

constexpr std::pair<TraceKind, std::string_view> trace_kinds[] = {
    {TraceKind::start, "start"},     {TraceKind::done, "done"},           {TraceKind::failed, "failed"},
    {TraceKind::contingency, "contingency"}, {TraceKind::procedure, "procedure"}, {TraceKind::replan, "replan"},
    {TraceKind::agent_back, "agent_back"},   {TraceKind::ignored, "ignored"},     {TraceKind::end, "end"}};

}  // namespace

std::string_view to_string(TraceKind kind) {
  for (const auto& [k, name] : trace_kinds)
    if (k == kind) return name;
  return "unknown";
}

std::optional<TraceKind> parse_trace_kind(std::string_view name) {
  for (const auto& [k, known] : trace_kinds)
    if (known == name) return k;
  return std::nullopt;
}

std::string trace_line(const TraceEvent& e) {
  nlohmann::ordered_json line{{"t", e.time}, {"event", to_string(e.kind)}};
  if (!e.task.empty()) line["task"] = e.task;
  if (!e.agent.empty()) line["agent"] = e.agent;
  if (!e.detail.empty()) line["detail"] = e.detail;
  if (e.makespan) line["makespan"] = *e.makespan;
  line["done"] = e.done;
  line["total"] = e.total;
  return line.dump();
}

JsonLinesTrace::JsonLinesTrace(const std::filesystem::path& file) : name_(file.string()) {
  errno = 0;
  out_.open(file);
  if (!out_) fail();
}

void JsonLinesTrace::on(const TraceEvent& e) {
  if (failure_) return;
  errno = 0;
  out_ << trace_line(e) << '\n';
  out_.flush();  // a trace that is read while the run goes on, or after a crash, is whole up to its last line
  if (!out_) fail();
}

std::optional<std::string> JsonLinesTrace::close() {
  if (failure_) return failure_;
  errno = 0;
  out_.close();
  if (!out_) fail();
  return failure_;
}

void JsonLinesTrace::fail() {
  const int error = errno;
  failure_ = "cannot write the trace to '" + name_ + "'" +
             (error != 0 ? " (" + std::generic_category().message(error) + ")" : std::string());
}

std::vector<std::string> check_run(const RunResult& r, const std::vector<TraceEvent>& events) {
  std::vector<std::string> findings;
  if (!r.complete) findings.push_back("the run did not end: " + r.stopped);
  std::map<std::string, int> started, done;
  for (const auto& e : events) {
    if (e.kind == TraceKind::start) {
      if (++started[e.task] > 1 && done[e.task] > 0) findings.push_back(e.task + " started again after it was done");
      if (const auto agent = r.cell.find_agent(e.agent))
        for (const auto& u : r.state.unavailable)
          if (u.agent == *agent && u.from <= e.time && (!u.until || e.time < *u.until))
            findings.push_back(e.task + " started at " + model::format_number(e.time, 1) + " s on " + e.agent +
                               ", which was away then");
    }
    if (e.kind == TraceKind::done && ++done[e.task] > 1) findings.push_back(e.task + " was done twice");
  }
  for (const auto task : r.cell.atomic_tasks())
    if (r.state.status(task) != model::TaskStatus::done) findings.push_back(r.cell.node(task).name + " is not done");
  for (const auto& h : r.handled)
    for (const auto& undone : h.undone)
      if (std::ranges::find(h.redone, undone) == h.redone.end())
        findings.push_back(undone + " was undone and not redone");
  return findings;
}

void ProgressLine::on(const TraceEvent& e) {
  if (e.makespan && e.kind == TraceKind::replan) makespan_ = *e.makespan;
  const bool notable = e.kind != TraceKind::start && e.kind != TraceKind::done;
  const std::string line = "t " + model::format_number(e.time, 1) + " s  tasks " + std::to_string(e.done) + "/" +
                           std::to_string(e.total) + "  plan makespan " + model::format_number(makespan_, 1) + " s";
  if (terminal_) {
    out_ << "\r\033[K" << line;
    if (notable) out_ << "  " << to_string(e.kind) << (e.detail.empty() ? "" : ": " + e.detail) << "\n";
  } else if (notable) {
    out_ << line << "  " << to_string(e.kind) << (e.detail.empty() ? "" : ": " + e.detail) << "\n";
  }
  out_.flush();
}

}  // namespace mend::execute
