#include <mend/io/contingency_io.hpp>

#include <algorithm>

namespace mend::io {
namespace {

constexpr std::string_view known_keys[] = {"name", "category", "failed", "agent", "part", "description", "procedure"};

}  // namespace

void read_contingency_entry(const Value& v, const model::Cell& cell, bool failed_required,
                            std::vector<ContingencyEntry>& out, model::Diagnostics& problems) {
  if (!v.is_map()) {
    problems.error("wrong-type", "a contingency must be a map, found " + std::string(v.kind_name()), mark_of(v), {},
                   "write name, category, failed, agent, part, description as keys");
    return;
  }
  for (std::size_t i = 0; i < v.keys.size(); ++i)
    if (std::find(std::begin(known_keys), std::end(known_keys), v.keys[i].name) == std::end(known_keys))
      problems.error("unknown-key", "unknown key '" + v.keys[i].name + "' in a contingency", v.keys[i].mark, {},
                     "use name, category, failed, agent, part, description, procedure");
  auto text = [&](std::string_view key) -> std::string {
    const Value* f = v.find(key);
    if (!f || f->is_null()) return {};
    if (!f->is_scalar()) {
      problems.error("wrong-type", "'" + std::string(key) + "' must be text, found " + std::string(f->kind_name()),
                     mark_of(*f), {}, "write it as a single value");
      return {};
    }
    return f->text;
  };
  ContingencyEntry e;
  e.mark = mark_of(v);
  e.contingency.name = text("name");
  e.contingency.failed = text("failed");
  e.contingency.agent = text("agent");
  e.contingency.part = text("part");
  e.contingency.description = text("description");
  e.procedure = text("procedure");
  if (e.contingency.name.empty())
    problems.error("missing-name", "a contingency has no name", e.mark, {}, "add name: <what happened>");
  if (std::string category = text("category"); !category.empty()) {
    e.contingency.category = model::parse_category(category);
    if (!e.contingency.category)
      problems.error("unknown-category", "category '" + category + "' is not one of agent, task, motion, part, misc",
                     mark_of(*v.find("category")), {}, "use agent, task, motion, part or misc");
  }
  if (e.contingency.failed.empty() && failed_required)
    problems.error("missing-failed", "contingency '" + e.contingency.name + "' names no failed node", e.mark, {},
                   "add failed: <the task or subtree where it was detected>");
  else if (!e.contingency.failed.empty() && !cell.find_node(e.contingency.failed))
    problems.error("unknown-node", "failed node '" + e.contingency.failed + "' is not in the cell",
                   mark_of(*v.find("failed")), {}, "use an id from `mend show`");
  if (!e.contingency.agent.empty() && !cell.find_agent(e.contingency.agent))
    problems.error("unknown-agent", "agent '" + e.contingency.agent + "' is not in the cell",
                   mark_of(*v.find("agent")), {}, "use an agent id of the cell, or leave agent out");
  if (!e.contingency.part.empty() && !cell.parts.empty() && !cell.find_part(e.contingency.part))
    problems.error("unknown-part", "part '" + e.contingency.part + "' is not in the cell", mark_of(*v.find("part")),
                   {}, "use a part id of the cell, or leave part out");
  out.push_back(std::move(e));
}

std::expected<std::vector<ContingencyEntry>, model::Error> contingencies_from_document(const Value& document,
                                                                                       const model::Cell& cell) {
  std::vector<ContingencyEntry> out;
  model::Diagnostics problems;
  if (const Value* list = document.find("contingencies")) {
    if (!list->is_sequence() || list->items.empty())
      problems.error("wrong-type", "'contingencies' must be a non-empty list", mark_of(*list), {},
                     "list one map per contingency");
    else
      for (const Value& item : list->items) read_contingency_entry(item, cell, true, out, problems);
    if (document.keys.size() > 1)
      problems.error("unknown-key", "a file with 'contingencies' holds nothing else", mark_of(document), {},
                     "move the other keys into the list's entries");
  } else {
    read_contingency_entry(document, cell, true, out, problems);
  }
  if (problems.has_errors()) {
    const bool shape = std::any_of(problems.items.begin(), problems.items.end(),
                                   [](const model::Diagnostic& d) { return d.code == "wrong-type"; });
    return std::unexpected(model::Error{"the contingency file has problems", problems,
                                        shape ? model::ErrorKind::unreadable : model::ErrorKind::invalid});
  }
  return out;
}

std::expected<std::vector<ContingencyEntry>, model::Error> read_contingencies(const std::filesystem::path& path,
                                                                              const model::Cell& cell) {
  auto doc = read_document(path);
  if (!doc) return std::unexpected(doc.error());
  return contingencies_from_document(*doc, cell);
}

}  // namespace mend::io
