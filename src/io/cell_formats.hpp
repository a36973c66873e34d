#pragma once
// Internal to the io module: the pieces the native and authors' formats share, and their entry points.
#include <mend/io/cell_io.hpp>
#include <mend/io/document.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <initializer_list>
#include <set>

namespace mend::io::detail {

using Json = nlohmann::ordered_json;

// A cell as read, with every problem found on the way; `unreadable` when some problem means the data
// could not be read as a cell at all (wrong types, not a cell file).
struct Reading {
  model::Cell cell;
  model::Diagnostics diagnostics;
  bool unreadable = false;
  // Nodes whose shape problems the reader already explained (an unknown type, no task-model entry):
  // model::validate's generic shape messages for them would only repeat it.
  std::set<std::string> explained_paths;
  std::vector<std::filesystem::path> files;  // every file read
};

// ---- shared reading helpers (cell_reading.cpp) ----
// Reports a value of the wrong type; marks the reading unreadable.
void wrong_type(Reading& r, const Value& v, const std::string& what, const std::string& expected,
                const std::string& node_path = {});
// Warns about keys not in `allowed` (repeated keys never get here: the document parser refuses them).
void check_keys(Reading& r, const Value& map, const std::vector<std::string_view>& allowed,
                const std::string& what, const std::string& node_path = {});
// A scalar as text; reports and returns nullopt otherwise.
std::optional<std::string> text_of(Reading& r, const Value& v, const std::string& what,
                                   const std::string& node_path = {});
// A scalar naming one of an enum's values (parse: the model's parse_* function); `code` and `allowed`
// make the message, e.g. "unknown-agent-kind", "human, robot or mobile".
template <class E, class Parse>
std::optional<E> enum_of(Reading& r, const Value& v, const std::string& what, Parse parse, const char* code,
                         const char* allowed, const std::string& node_path = {}) {
  auto t = text_of(r, v, what, node_path);
  if (!t) return std::nullopt;
  if (std::optional<E> e = parse(*t)) return e;
  r.diagnostics.error(code, what + " is '" + model::excerpt(*t) + "', which is not one of " + allowed, v.mark,
                      node_path, std::string("use ") + allowed);
  return std::nullopt;
}
std::optional<double> number_of(Reading& r, const Value& v, const std::string& what,
                                const std::string& node_path = {});
// A number of seconds within the range of times (model/number.hpp); a value outside it, NaN or infinity is
// reported and marks the reading unreadable, as a value that is not a number does.
std::optional<double> seconds_of(Reading& r, const Value& v, const std::string& what,
                                 const std::string& node_path = {});
// A duration written as a number of seconds or as a map whose `kind_key` names the distribution
// (det|deterministic, uniform {low, high}, normal|lognormal {mean, stddev}).
std::optional<model::Duration> duration_of(Reading& r, const Value& v, std::string_view kind_key,
                                           const std::string& what, const std::string& node_path);

// Builds the HTN from nested {id, type, children, ...} maps without recursion; `extra_keys` are the
// format's other node keys, and `on_node` reads them for each node once it exists in the cell.
void build_htn(Reading& r, const Value& root, std::initializer_list<std::string_view> extra_keys,
               const std::function<void(const Value&, model::NodeId)>& on_node);

// ---- formats ----
Reading read_native(const Value& doc);
// The native format's `parts`, `stations` and `disassembly` sections, added to r.cell (rules files use them).
void read_rule_sections(Reading& r, const Value& doc);
Json native_json(const model::Cell& cell);
// Emits JSON data as YAML (block style, small scalar-only collections in flow style).
std::string emit_yaml(const Json& data);
// Refuses a document that the readers would not take back for its nesting (DocumentLimits::max_depth maps
// and lists, the same in YAML and JSON), naming the deepest node of the cell's HTN and the fix; checked by
// every cell writer before anything is written.
std::expected<void, model::Error> check_nesting(const Json& document, const model::Cell& cell);

// Reads the authors' three files; problem_description may be empty (agents are then taken from the task model).
std::expected<Reading, model::Error> read_authors(const std::filesystem::path& htn,
                                                  const std::filesystem::path& task_model,
                                                  const std::filesystem::path& problem_description,
                                                  const LoadOptions& options);
// The flexible job-shop text format (fjsp_format.cpp): whether a file's text reads as one (its first
// non-blank character is a digit: no YAML or JSON cell starts so), and the reading of it.
bool looks_like_fjsp(std::string_view text);
Reading read_fjsp(std::string_view text, const std::filesystem::path& path);
// The kind and station the authors' ids imply (documented in docs/cell-format.md).
model::AgentKind authors_agent_kind(std::string_view id);
std::optional<std::string> authors_station(std::string_view id);

}  // namespace mend::io::detail
