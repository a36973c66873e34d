#include <mend/procedure/extract.hpp>
#include <mend/procedure/syntax.hpp>

#include "text.hpp"

#include <algorithm>

namespace mend::procedure {
namespace {

struct Line {
  std::string text;
  int number = 0;  // physical line, 1-based
  int shift = 0;   // column of text[0] in the physical line, minus 1
  bool fence = false;
  bool json = false;  // inside a fence that holds JSON
};

std::size_t indent_of(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return i;
}

bool blank(std::string_view s) { return indent_of(s) == s.size(); }

std::string shorten(std::string_view s) {
  s.remove_prefix(std::min(indent_of(s), s.size()));
  return std::string(s.substr(0, 80)) + (s.size() > 80 ? "..." : "");
}

// True when `def NAME(` starts at `at` in s.
bool def_at(std::string_view s, std::size_t at) {
  std::size_t i = at + 3;
  if (!s.substr(at).starts_with("def") || i >= s.size() || (s[i] != ' ' && s[i] != '\t')) return false;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  if (i >= s.size() || !detail::is_name_start(s[i])) return false;
  while (i < s.size() && detail::is_name_char(s[i])) ++i;
  while (i < s.size() && s[i] == ' ') ++i;
  return i < s.size() && s[i] == '(';
}

// Offset of `def NAME(` in s (a word boundary before it), from `from`; npos when none.
std::size_t find_def(std::string_view s, std::size_t from) {
  for (std::size_t at = s.find("def", from); at != std::string_view::npos; at = s.find("def", at + 1))
    if ((at == 0 || !detail::is_name_char(s[at - 1])) && def_at(s, at)) return at;
  return std::string_view::npos;
}

bool is_def(std::string_view s) { return find_def(s, 0) == indent_of(s); }

std::string_view trimmed(std::string_view s) {
  s.remove_prefix(indent_of(s));
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// `return`, `return None` or `return NAME`: what answers end a function with; a procedure returns nothing.
bool is_return(std::string_view s) {
  s = trimmed(s);
  if (!s.starts_with("return")) return false;
  s.remove_prefix(6);
  if (s.empty()) return true;
  if (s.front() != ' ') return false;
  s.remove_prefix(indent_of(s));
  return !s.empty() && std::all_of(s.begin(), s.end(), detail::is_name_char);
}

// After `return NAME`, a `def` glued to the name (`return r3_downdef r3_back():`) has no word boundary.
std::size_t find_def_after_return(std::string_view s) {
  if (!trimmed(s).starts_with("return ")) return std::string_view::npos;
  for (std::size_t at = s.find("def", indent_of(s) + 7); at != std::string_view::npos; at = s.find("def", at + 1))
    if (def_at(s, at)) return at;
  return std::string_view::npos;
}

bool is_toolset_call(std::string_view s) { return indent_of(s) == 0 && s.starts_with("toolset."); }

// A procedure name from a node id: `recovery-screw_not_found` -> `recovery_screw_not_found`.
std::string name_from_id(std::string_view id) {
  std::string name;
  for (char c : id) name += detail::is_name_char(c) ? c : '_';
  if (name.empty() || !detail::is_name_start(name.front())) name = "recovery_" + name;
  return name.substr(0, 128);
}

// Change of bracket depth over a line, ignoring brackets inside strings and comments.
int depth_change(std::string_view s) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quote) {
      if (c == '\\') ++i;
      else if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      break;
    } else if (c == '(' || c == '[' || c == '{') {
      ++depth;
    } else if (c == ')' || c == ']' || c == '}') {
      --depth;
    }
  }
  return depth;
}

// Where a dictionary or list answer starts on a line outside a function: `{`, `[` followed by nothing or a
// `{`, or `NAME = {` (a dictionary assigned to a variable, as models write the tree baseline in Python);
// npos when the line starts none. `name` receives the assigned variable.
std::size_t data_start(std::string_view s, std::string& name) {
  if (indent_of(s) != 0 || s.empty()) return std::string_view::npos;
  if (s.front() == '{') return 0;
  if (s.front() == '[') {
    const std::string_view rest = trimmed(s.substr(1));
    return rest.empty() || rest.front() == '{' ? 0 : std::string_view::npos;
  }
  std::size_t i = 0;
  while (i < s.size() && detail::is_name_char(s[i])) ++i;
  if (i == 0 || !detail::is_name_start(s[0])) return std::string_view::npos;
  std::size_t j = i;
  while (j < s.size() && s[j] == ' ') ++j;
  if (j >= s.size() || s[j] != '=') return std::string_view::npos;
  ++j;
  while (j < s.size() && s[j] == ' ') ++j;
  if (j >= s.size() || s[j] != '{') return std::string_view::npos;
  name = std::string(s.substr(0, i));
  return j;
}

bool is_pragma(std::string_view s) {
  s.remove_prefix(indent_of(s));
  if (!s.starts_with("#")) return false;
  s.remove_prefix(1);
  s.remove_prefix(indent_of(s));
  return s.starts_with("contingency.");
}

std::string classify(std::string_view s) {
  s.remove_prefix(indent_of(s));
  if (s.starts_with("import ") || s.starts_with("from ")) return "an import outside a function (never run)";
  std::size_t i = 0;
  while (i < s.size() && (detail::is_name_char(s[i]) || s[i] == '.')) ++i;
  if (i > 0 && i < s.size() && s[i] == '(') return "trailing call outside a function";
  if (i > 0 && s.substr(i).starts_with(" = ")) return "a statement outside a function";
  return "prose";
}

class Extractor {
 public:
  Extractor(std::string_view answer, std::string file, const model::Contingency& context)
      : file_(std::move(file)), context_(context) {
    split(answer);
  }

  Extraction run() {
    std::size_t i = 0;
    while (i < lines_.size()) {
      const Line& line = lines_[i];
      if (line.fence) {
        ++i;
        continue;
      }
      if (line.json) {
        i = json_block(i);
        continue;
      }
      if (is_def(line.text)) {
        i = function(i);
        continue;
      }
      if (std::string name; data_start(line.text, name) != std::string::npos) {
        i = data_block(i);
        continue;
      }
      if (is_toolset_call(line.text)) {
        i = toolset_block(i);
        continue;
      }
      if (blank(line.text) || is_pragma(line.text)) {
        ++i;
        continue;
      }
      skip(line, line, classify(line.text));
      ++i;
    }
    return std::move(out_);
  }

 private:
  void split(std::string_view answer) {
    if (answer.size() > InputLimits::max_bytes) {
      out_.skipped.push_back({1, 1, "the answer is larger than " + std::to_string(InputLimits::max_bytes) + " bytes", ""});
      return;
    }
    bool in_fence = false, json = false;
    int number = 0;
    std::size_t start = 0;
    while (start <= answer.size()) {
      std::size_t end = answer.find('\n', start);
      if (end == std::string_view::npos) end = answer.size();
      std::string text(answer.substr(start, end - start));
      start = end + 1;
      ++number;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (text.size() > InputLimits::max_line_length || text.find('\0') != std::string::npos) {
        out_.skipped.push_back({number, number, "a line that is too long or holds a NUL byte", shorten(text.substr(0, 80))});
        continue;
      }
      const std::string_view trimmed = std::string_view(text).substr(indent_of(text));
      if (trimmed.starts_with("```") || trimmed.starts_with("~~~")) {
        if (!in_fence) {
          std::string lang(trimmed.substr(3));
          json = lang.starts_with("json") || lang.starts_with("yaml");
        }
        in_fence = !in_fence;
        lines_.push_back({text, number, 0, true, false});
        continue;
      }
      // A `def` glued to the end of the previous statement starts a new line of its own.
      std::size_t shift = 0;
      if (!in_fence || !json) {
        auto glued = [](const std::string& t) {
          const std::size_t after_return = find_def_after_return(t);
          return after_return != std::string::npos ? after_return : find_def(t, indent_of(t) + 1);
        };
        for (std::size_t at = glued(text); at != std::string::npos; at = glued(text)) {
          out_.notes.push_back("line " + std::to_string(number) + ": a function glued to the previous code at column " +
                               std::to_string(shift + at + 1) + " was split onto its own line");
          lines_.push_back({text.substr(0, at), number, static_cast<int>(shift), false, false});
          text.erase(0, at);
          shift += at;
        }
      }
      lines_.push_back({text, number, static_cast<int>(shift), false, in_fence && json});
    }
  }

  std::size_t function(std::size_t first) {
    const std::size_t indent = indent_of(lines_[first].text);
    std::size_t end = first + 1, last = first;
    int depth = depth_change(lines_[first].text);
    while (end < lines_.size()) {
      const Line& l = lines_[end];
      if (l.fence || l.json) break;
      const bool inside = depth > 0;
      if (!inside && !blank(l.text) && indent_of(l.text) <= indent) {
        // A column-1 comment followed by more body still belongs to the function.
        const bool comment = l.text.substr(indent_of(l.text)).starts_with("#") && !is_pragma(l.text);
        if (!comment || end + 1 >= lines_.size() || indent_of(lines_[end + 1].text) <= indent ||
            blank(lines_[end + 1].text))
          break;
      }
      if (!blank(l.text)) last = end;
      depth = std::max(0, depth + depth_change(l.text));
      ++end;
    }
    // A `return` ending the function is dropped; one earlier is left to the parser, which refuses it.
    std::size_t body_last = last;
    if (last > first && is_return(lines_[last].text)) {
      note(lines_[last], "`" + std::string(trimmed(lines_[last].text)) +
                             "` at the end of the function was dropped (a procedure returns nothing)");
      body_last = last - 1;
      while (body_last > first && blank(lines_[body_last].text)) --body_last;
    }
    // Contingency comments right above the def belong to it.
    std::size_t begin = first;
    while (begin > 0 && is_pragma(lines_[begin - 1].text) && !lines_[begin - 1].fence) --begin;
    std::string text;
    for (std::size_t k = begin; k <= body_last; ++k) {
      std::string_view t = lines_[k].text;
      if (k < first) t.remove_prefix(indent_of(t));  // pragmas: column 1
      else t.remove_prefix(std::min(indent, indent_of(t)));
      text += std::string(t) + "\n";
    }
    SourceInfo source{file_, lines_[begin].number, lines_[first].shift + static_cast<int>(indent)};
    auto parsed = parse_code(text, source, context_);
    if (parsed && has_parameters(lines_[first].text))
      for (const auto& p : *parsed)
        note(lines_[first], "the parameters of `" + p.name + "` were bound from the contingency");
    if (parsed) keep(*parsed, text, lines_[first], lines_[last]);
    else skip(lines_[first], lines_[last], "could not parse: " + parsed.error().message);
    return last + 1;
  }

  // Top-level toolset calls with no `def` around them: one procedure, named after the first node it adds. A
  // block of nothing but export_new_htn() (the usual trailer after a function) is not one.
  std::size_t toolset_block(std::size_t first) {
    std::size_t end = first, last = first;
    int depth = 0;
    bool edits = false;
    while (end < lines_.size()) {
      const Line& l = lines_[end];
      if (l.fence || l.json) break;
      const std::string_view t = trimmed(l.text);
      if (depth == 0 && !blank(l.text) && !is_toolset_call(l.text) && !(indent_of(l.text) == 0 && t.starts_with("#")))
        break;
      if (depth == 0 && is_toolset_call(l.text)) {
        last = end;
        edits = edits || !t.starts_with("toolset.export_new_htn(");
      }
      depth = std::max(0, depth + depth_change(l.text));
      if (depth > 0) last = end;
      ++end;
    }
    if (!edits) {
      skip(lines_[first], lines_[last], classify(lines_[first].text));
      return last + 1;
    }
    std::string written, body;
    for (std::size_t k = first; k <= last; ++k) {
      written += lines_[k].text + "\n";
      body += "    " + lines_[k].text + "\n";
    }
    // The `def` line is made up: it stands on the line before the block, and the body is indented 4 more.
    SourceInfo source{file_, lines_[first].number - 1, lines_[first].shift - 4};
    auto parsed = parse_code("def recovery_unnamed():\n" + body, source, context_);
    if (!parsed) {
      skip(lines_[first], lines_[last], "could not parse: " + parsed.error().message);
      return last + 1;
    }
    Procedure& p = parsed->front();
    const AddNode* added = nullptr;
    for (const auto& op : p.operations)
      if (!added) added = std::get_if<AddNode>(&op.op);
    if (added) p.name = name_from_id(added->id);
    if (!p.operations.empty()) p.mark = p.operations.front().mark;
    note(lines_[first], "toolset calls without a `def` (lines " + std::to_string(lines_[first].number) + "-" +
                            std::to_string(lines_[last].number) + ") were read as one procedure, `" + p.name +
                            "`" + (added ? ", named after the first node it adds" : ""));
    keep(*parsed, written, lines_[first], lines_[last]);
    return last + 1;
  }

  static bool has_parameters(std::string_view def) {
    const std::size_t open = def.find('(');
    const std::size_t close = def.find(')', open);
    return open != std::string_view::npos && close != std::string_view::npos && !blank(def.substr(open + 1, close - open - 1));
  }

  void note(const Line& line, const std::string& what) {
    out_.notes.push_back("line " + std::to_string(line.number) + ": " + what);
  }

  std::size_t json_block(std::size_t first) {
    std::size_t end = first;
    std::string text;
    while (end < lines_.size() && lines_[end].json) text += lines_[end++].text + "\n";
    if (blank(text)) return end;
    SourceInfo source{file_, lines_[first].number, 0};
    const Syntax syntax = detect_syntax(text);
    auto parsed = parse(text, syntax == Syntax::code ? Syntax::tree : syntax, source);
    if (parsed) keep(*parsed, text, lines_[first], lines_[end - 1]);
    else skip(lines_[first], lines_[end - 1], "could not parse: " + parsed.error().message);
    return end;
  }

  // A dictionary or list outside a fence: read like a fenced JSON block, up to the line that closes it.
  std::size_t data_block(std::size_t first) {
    std::string name;
    const std::size_t open = data_start(lines_[first].text, name);
    std::string text;
    int depth = 0;
    std::size_t end = first;
    do {
      const std::string piece = end == first ? lines_[end].text.substr(open) : lines_[end].text;
      depth += depth_change(piece);
      text += piece + "\n";
      ++end;
    } while (depth > 0 && end < lines_.size() && !lines_[end].fence);
    if (depth > 0) {
      skip(lines_[first], lines_[end - 1], "a dictionary or list that is never closed (was the answer cut off?)");
      return end;
    }
    SourceInfo source{file_, lines_[first].number, lines_[first].shift + static_cast<int>(open)};
    const Syntax syntax = detect_syntax(text);
    auto parsed = parse(text, syntax == Syntax::code ? Syntax::tree : syntax, source);
    // `NAME = {"policy": ...}` holds one procedure's entry: it is the procedure NAME.
    const auto entry_only = [](const std::vector<Procedure>& list) {
      return std::any_of(list.begin(), list.end(), [](const Procedure& p) { return p.name == "policy"; });
    };
    if (!name.empty() && syntax != Syntax::ops && (!parsed || entry_only(*parsed))) {
      auto named = parse_tree("{\"" + name + "\": " + text + "}", source);
      if (named) {
        note(lines_[first], "the dictionary assigned to `" + name + "` was read as procedure `" + name + "`");
        parsed = std::move(named);
      }
    }
    if (parsed) keep(*parsed, text, lines_[first], lines_[end - 1]);
    else skip(lines_[first], lines_[end - 1], "could not parse: " + parsed.error().message);
    return end;
  }

  // Procedures are looked up by name, so a name seen before gets a suffix (`name_2`), and a note says so.
  void keep(std::vector<Procedure>& parsed, const std::string& text, const Line& first, const Line& last) {
    auto taken = [&](const std::string& name) {
      return std::any_of(out_.procedures.begin(), out_.procedures.end(),
                         [&](const Procedure& q) { return q.name == name; });
    };
    for (auto& p : parsed) {
      if (taken(p.name)) {
        std::string renamed;
        for (int k = 2; renamed.empty() || taken(renamed); ++k) renamed = p.name + "_" + std::to_string(k);
        note(first, "a second procedure named `" + p.name + "` (lines " + std::to_string(first.number) + "-" +
                        std::to_string(last.number) + ") was renamed `" + renamed + "`");
        p.name = renamed;
      }
      out_.procedures.push_back(std::move(p));
      out_.sources.push_back(text);
    }
  }

  void skip(const Line& first, const Line& last, std::string reason) {
    // Consecutive prose lines make one entry.
    if (!out_.skipped.empty() && reason == "prose" && out_.skipped.back().reason == "prose" &&
        out_.skipped.back().last_line >= first.number - 2) {
      out_.skipped.back().last_line = last.number;
      return;
    }
    out_.skipped.push_back({first.number, last.number, std::move(reason), shorten(first.text)});
  }

  std::string file_;
  const model::Contingency& context_;
  std::vector<Line> lines_;
  Extraction out_;
};

}  // namespace

Extraction extract(std::string_view answer, const std::string& file, const model::Contingency& context) {
  return Extractor(answer, file, context).run();
}

}  // namespace mend::procedure
