#include <mend/io/cell_overlay.hpp>

#include "cell_formats.hpp"

#include <algorithm>

namespace mend::io {

std::expected<void, model::Error> apply_rules(model::Cell& cell, const std::filesystem::path& path) {
  auto doc = read_document(path);
  if (!doc) return std::unexpected(doc.error());
  detail::Reading r;
  r.cell = cell;
  if (!doc->is_map() || !doc->has("mend_rules")) {
    r.diagnostics.error("not-rules", "this is not a rules file: its top level has no 'mend_rules' key", mark_of(*doc),
                        {}, "start the file with `mend_rules: 1`");
    return std::unexpected(model::Error{path.string() + ": not a rules file", r.diagnostics,
                                        model::ErrorKind::unreadable});
  }
  detail::check_keys(r, *doc, {"mend_rules", "parts", "task_parts", "stations", "disassembly"}, "the rules file");
  // Stations the agents already name (the authors' ids imply them) count as declared.
  if (r.cell.stations.empty())
    for (const auto& a : r.cell.agents)
      if (a.station && std::none_of(r.cell.stations.begin(), r.cell.stations.end(),
                                    [&](const model::Station& s) { return s.name == *a.station; }))
        r.cell.stations.push_back({.name = *a.station});
  detail::read_rule_sections(r, *doc);
  if (const Value* tp = doc->find("task_parts"); tp && !tp->is_null()) {
    if (!tp->is_map()) {
      detail::wrong_type(r, *tp, "'task_parts'", "a map task id: [part ids]");
    } else {
      for (std::size_t i = 0; i < tp->keys.size(); ++i) {
        const std::string& task = tp->keys[i].name;
        auto node = r.cell.find_node(task);
        if (!node || r.cell.node(*node).kind != model::NodeKind::atomic) {
          r.diagnostics.error("unknown-task", "'task_parts' names '" + task + "', which is not an atomic task of the cell",
                              tp->keys[i].mark, {}, "use an atomic task id from `mend show`");
          continue;
        }
        const Value& list = tp->items[i];
        if (!list.is_sequence()) {
          detail::wrong_type(r, list, "the parts of '" + task + "'", "a list of part ids");
          continue;
        }
        for (const Value& item : list.items) {
          auto name = detail::text_of(r, item, "a part of '" + task + "'");
          if (!name) continue;
          if (auto part = r.cell.find_part(*name))
            r.cell.node(*node).parts.push_back(*part);
          else
            r.diagnostics.error("unknown-part", "task '" + task + "' names part '" + *name + "', which is not declared",
                                item.mark, {}, "declare it under 'parts' or correct the name");
        }
      }
    }
  }
  if (r.diagnostics.has_errors())
    return std::unexpected(model::Error{path.string() + ": the rules file has problems", r.diagnostics,
                                        r.unreadable ? model::ErrorKind::unreadable : model::ErrorKind::invalid});
  cell = std::move(r.cell);
  return {};
}

}  // namespace mend::io
