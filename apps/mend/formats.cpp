#include "formats.hpp"

namespace mend::cli {

const FormatTable<CellFormat>& cell_formats() {
  static const FormatTable<CellFormat> table{
      {{"native-yaml", CellFormat::native_yaml}, {"native-json", CellFormat::native_json}, {"authors", CellFormat::authors}},
      {{".json", CellFormat::native_json}, {".yaml", CellFormat::native_yaml}, {".yml", CellFormat::native_yaml}}};
  return table;
}

const FormatTable<io::Syntax>& state_formats() {
  static const FormatTable<io::Syntax> table{{{"yaml", io::Syntax::yaml}, {"json", io::Syntax::json}},
                                             {{".json", io::Syntax::json}}};
  return table;
}

const FormatTable<ScheduleFormat>& schedule_formats() {
  static const FormatTable<ScheduleFormat> table{
      {{"json", ScheduleFormat::json}, {"csv", ScheduleFormat::csv}, {"allocation", ScheduleFormat::allocation},
       {"gantt", ScheduleFormat::gantt}},
      {{".json", ScheduleFormat::json}, {".csv", ScheduleFormat::csv}, {".yaml", ScheduleFormat::allocation},
       {".yml", ScheduleFormat::allocation}, {".html", ScheduleFormat::gantt}, {".htm", ScheduleFormat::gantt}}};
  return table;
}

std::string schedule_text(ScheduleFormat format, const model::Cell& cell, const schedule::Schedule& schedule,
                          const io::ScheduleFacts& facts, const viz::GanttOptions& gantt) {
  switch (format) {
    case ScheduleFormat::csv: return io::write_schedule_csv(cell, schedule);
    case ScheduleFormat::allocation: return io::write_authors_allocation(cell, schedule);
    case ScheduleFormat::gantt: return viz::gantt_html(cell, schedule, gantt);
    case ScheduleFormat::json: break;
  }
  return io::write_schedule_json(cell, schedule, facts);
}

}  // namespace mend::cli
