// Entry points of the cell readers: recognise what a file is, read it with the right format, apply the
// authors' compatibility reading if asked, and validate the result.
#include "cell_formats.hpp"

#include <mend/model/text_input.hpp>
#include <mend/model/validate.hpp>

#include <algorithm>
#include <malloc.h>
#include <tuple>
#include <unordered_map>

namespace mend::io {
namespace {

using detail::Reading;
using model::Error;
using model::ErrorKind;

enum class What { native, problem_description, htn, task_model, allocation, policies, unknown };

bool every_value_is_map_with(const Value& doc, std::initializer_list<std::string_view> keys) {
  if (!doc.is_map() || doc.items.empty()) return false;
  return std::all_of(doc.items.begin(), doc.items.end(), [&](const Value& v) {
    return v.is_map() && std::any_of(keys.begin(), keys.end(), [&](std::string_view k) { return v.has(k); });
  });
}

What classify(const Value& doc) {
  if (doc.is_map()) {
    if (doc.has("mend")) return What::native;
    if (doc.has("htn_model_id") || doc.has("task_model_id")) return What::problem_description;
    if (doc.has("id") && doc.has("type")) return What::htn;
    if (every_value_is_map_with(doc, {"agent_model", "duration_model"})) return What::task_model;
    if (every_value_is_map_with(doc, {"policy"})) return What::policies;
    // The README's per-agent form: agent -> {task: [start, end]}.
    if (std::all_of(doc.items.begin(), doc.items.end(), [](const Value& v) {
          return v.is_map() && !v.items.empty() &&
                 std::all_of(v.items.begin(), v.items.end(),
                             [](const Value& t) { return t.is_sequence() && t.items.size() == 2; });
        }) &&
        !doc.items.empty())
      return What::allocation;
  }
  if (doc.is_sequence() && !doc.items.empty() && doc.items.front().is_map() && doc.items.front().has("task_id"))
    return What::allocation;
  return What::unknown;
}

Error not_a_cell(const std::filesystem::path& path, const std::string& message, const std::string& hint) {
  Error e;
  e.kind = ErrorKind::unreadable;
  e.message = path.string() + ": " + message;
  e.details.error("not-a-cell", message, {path.string(), 0, 0}, {}, hint);
  return e;
}

// Problem descriptions beside an HTN that name it: the hint for an HTN given alone.
std::string describing(const std::filesystem::path& htn) {
  std::string out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(htn.parent_path().empty() ? "." : htn.parent_path(), ec)) {
    if (!entry.is_regular_file(ec) || entry.path() == htn) continue;
    const auto ext = entry.path().extension();
    if (ext != ".yaml" && ext != ".yml") continue;
    if (entry.file_size(ec) > (1u << 20)) continue;  // problem descriptions are small; do not parse big files for a hint
    auto doc = read_document(entry.path());
    if (!doc || !doc->is_map()) continue;
    const Value* id = doc->find("htn_model_id");
    if (id && id->is_scalar() && id->text == htn.filename().string())
      out += (out.empty() ? "" : ", ") + entry.path().string();
  }
  return out;
}

std::expected<LoadedCell, Error> fail_on_errors(LoadedCell&& loaded, bool unreadable, const std::string& source) {
  if (!loaded.diagnostics.has_errors()) return std::move(loaded);
  Error e;
  e.kind = unreadable ? ErrorKind::unreadable : ErrorKind::invalid;
  const auto errors = loaded.diagnostics.error_count();
  e.message = source + ": " + std::to_string(errors) + (errors == 1 ? " error" : " errors") +
              (unreadable ? " (some data has the wrong shape or is not a usable number)" : "") + "; the cell was not loaded";
  e.details = std::move(loaded.diagnostics);
  return std::unexpected(std::move(e));
}

std::expected<Reading, Error> read_any(const std::filesystem::path& path, const LoadOptions& options) {
  auto text = model::read_input_text(path.string(), DocumentLimits{}.max_bytes);
  if (!text) return std::unexpected(std::move(text.error()));
  if (options.format == InputFormat::fjsp || detail::looks_like_fjsp(*text)) {
    if (auto bad = model::plain_text_error(*text, path.string())) return std::unexpected(std::move(*bad));
    Reading r = detail::read_fjsp(*text, path);
    // A broken file leaves no cell to validate: its own problems are the whole report.
    if (r.diagnostics.has_errors())
      return std::unexpected(fail_on_errors({{}, std::move(r.diagnostics), {}}, true, path.string()).error());
    return r;
  }
  auto doc = parse_read_text(*text, path);
  text = std::string();  // the tree holds what it needs; the text of a large file is not kept beside it
  if (!doc) return std::unexpected(doc.error());
  switch (classify(*doc)) {
    case What::native: {
      Reading r = detail::read_native(*doc);
      r.files = {path};
      return r;
    }
    case What::problem_description: {
      Reading bad;
      std::filesystem::path files[2];
      const char* keys[2] = {"htn_model_id", "task_model_id"};
      for (int i = 0; i < 2; ++i) {
        const Value* v = doc->find(keys[i]);
        if (!v) {
          bad.diagnostics.error("missing-key", std::string("the problem description has no '") + keys[i] + "'",
                                doc->mark, {}, std::string("add '") + keys[i] + ": <file name beside it>'");
          continue;
        }
        if (auto t = detail::text_of(bad, *v, std::string("'") + keys[i] + "'")) files[i] = path.parent_path() / *t;
      }
      if (bad.diagnostics.has_errors()) {
        Error e;
        e.kind = ErrorKind::unreadable;
        e.message = path.string() + ": the problem description does not name its HTN and task model";
        e.details = bad.diagnostics;
        return std::unexpected(e);
      }
      return detail::read_authors(files[0], files[1], path, options);
    }
    case What::htn: {
      const std::string beside = describing(path);
      return std::unexpected(not_a_cell(
          path, "this is an authors' HTN alone; a cell also needs its task model (durations, capable agents)",
          beside.empty() ? "load it with its task model (load_authors_cell / --task-model)"
                         : "load the problem description that names it: " + beside));
    }
    case What::task_model:
      return std::unexpected(not_a_cell(path, "this looks like an authors' task model, not a cell",
                                        "load the problem description that names it (it names the HTN too)"));
    case What::allocation:
      return std::unexpected(not_a_cell(path, "this looks like an authors' task allocation (a schedule), not a cell",
                                        "use `mend check` to check a schedule against its cell"));
    case What::policies:
      return std::unexpected(not_a_cell(path,
                                        "this looks like the authors' contingency policies (recovery procedures in "
                                        "their tree format), not a cell",
                                        "read it as procedures (tree syntax), not as a cell"));
    case What::unknown: break;
  }
  return std::unexpected(not_a_cell(path, "not a cell file: the top level has neither 'mend' (native format) nor "
                                          "'htn_model_id'/'task_model_id' (authors' problem description), and it "
                                          "does not start with a number (flexible job-shop text)",
                                    "see docs/cell-format.md"));
}

// The authors' solver keyed nodes by id, so a repeated id was a separate node; keep both, renamed.
void rename_duplicates(Reading& r) {
  std::unordered_map<std::string, int> count;
  for (auto& n : r.cell.nodes) count[n.name];  // every original name is taken
  std::unordered_map<std::string, int> seen;
  for (model::NodeId id : r.cell.preorder()) {
    model::Node& n = r.cell.node(id);
    if (++seen[n.name] == 1) continue;
    std::string renamed;
    for (int k = seen[n.name];; ++k) {
      renamed = n.name + "#" + std::to_string(k);
      if (!count.count(renamed)) break;
    }
    count[renamed];
    r.diagnostics.warning("compat-renamed-duplicate", "node id '" + n.name + "' is used twice; this one is read as '" +
                                                          renamed + "'",
                          n.mark, r.cell.path(id), "give every node a unique id");
    n.name = renamed;
  }
  r.cell.reindex();
}

LoadedCell finish(Reading&& r, const LoadOptions& options) {
  const bool compat = options.compat == Compat::authors;
  if (compat) rename_duplicates(r);
  model::Diagnostics checked = model::validate(r.cell, {.allow_zero_durations = compat});
  for (auto& d : checked.items) {
    const bool shape = d.code == "no-capable-agent" || d.code == "atomic-with-children" ||
                       d.code == "empty-composite" || d.code == "empty-id";
    if (shape && r.explained_paths.count(d.node_path)) continue;
    r.diagnostics.items.push_back(std::move(d));
  }
  // File order reads best: by file, then line (stable, so same-place messages keep their order).
  std::stable_sort(r.diagnostics.items.begin(), r.diagnostics.items.end(),
                   [](const model::Diagnostic& a, const model::Diagnostic& b) {
                     return std::tie(a.mark.file, a.mark.line, a.mark.column) <
                            std::tie(b.mark.file, b.mark.line, b.mark.column);
                   });
  return {std::move(r.cell), std::move(r.diagnostics), std::move(r.files)};
}

// The document trees of large files have just been freed, in millions of small pieces that the allocator
// keeps for itself; handing the free pages back now keeps what comes next (validation, the planner) from
// stacking its memory on top of them (for a 200 000-node YAML cell, a peak of 20 instead of 24 times the
// file's size).
void release_document_memory(const std::vector<std::filesystem::path>& files) {
#ifdef __GLIBC__
  std::uintmax_t bytes = 0;
  std::error_code ec;
  for (const auto& f : files) bytes += std::filesystem::file_size(f, ec), ec.clear();
  if (bytes >= (1u << 20)) malloc_trim(0);
#endif
}


}  // namespace

std::expected<LoadedCell, model::Error> load_cell(const std::filesystem::path& path, const LoadOptions& options) {
  auto r = read_any(path, options);
  if (!r) return std::unexpected(r.error());
  release_document_memory(r->files);
  const bool unreadable = r->unreadable;
  return fail_on_errors(finish(std::move(*r), options), unreadable, path.string());
}

std::expected<LoadedCell, model::Error> load_authors_cell(const std::filesystem::path& htn,
                                                          const std::filesystem::path& task_model,
                                                          const std::filesystem::path& problem_description,
                                                          const LoadOptions& options) {
  auto r = detail::read_authors(htn, task_model, problem_description, options);
  if (!r) return std::unexpected(r.error());
  release_document_memory(r->files);
  const bool unreadable = r->unreadable;
  return fail_on_errors(finish(std::move(*r), options), unreadable, htn.string());
}

std::expected<LoadedCell, model::Error> check_cell(const std::filesystem::path& path, const LoadOptions& options) {
  auto r = read_any(path, options);
  if (!r) return std::unexpected(r.error());
  release_document_memory(r->files);
  // Data of the wrong shape was not read as a cell at all: an `unreadable` error, as load_cell reports it.
  if (r->unreadable) return fail_on_errors(finish(std::move(*r), options), true, path.string());
  return finish(std::move(*r), options);
}

}  // namespace mend::io
