#include <mend/execute/trace.hpp>
#include <mend/model/number.hpp>

#include <nlohmann/json.hpp>

namespace mend::execute {

std::string trace_line(const TraceEvent& e) {
  nlohmann::ordered_json line{{"t", e.time}, {"event", e.kind}};
  if (!e.task.empty()) line["task"] = e.task;
  if (!e.agent.empty()) line["agent"] = e.agent;
  if (!e.detail.empty()) line["detail"] = e.detail;
  if (e.makespan) line["makespan"] = *e.makespan;
  line["done"] = e.done;
  line["total"] = e.total;
  return line.dump();
}

void JsonLinesTrace::on(const TraceEvent& e) {
  out_ << trace_line(e) << '\n';
  out_.flush();  // a trace that is read while the run goes on, or after a crash, is whole up to its last line
}

void ProgressLine::on(const TraceEvent& e) {
  if (e.makespan && e.kind == "replan") makespan_ = *e.makespan;
  const bool notable = e.kind != "start" && e.kind != "done";
  const std::string line = "t " + model::format_number(e.time, 1) + " s  tasks " + std::to_string(e.done) + "/" +
                           std::to_string(e.total) + "  plan makespan " + model::format_number(makespan_, 1) + " s";
  if (terminal_) {
    out_ << "\r\033[K" << line;
    if (notable) out_ << "  " << e.kind << (e.detail.empty() ? "" : ": " + e.detail) << "\n";
  } else if (notable) {
    out_ << line << "  " << e.kind << (e.detail.empty() ? "" : ": " + e.detail) << "\n";
  }
  out_.flush();
}

}  // namespace mend::execute
