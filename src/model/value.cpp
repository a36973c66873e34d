#include <mend/model/value.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace mend::model {

const Value* Value::find(std::string_view key) const {
  if (kind != Kind::map) return nullptr;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].name == key) return &items[i];
  return nullptr;
}

std::optional<double> Value::number() const {
  if (kind != Kind::scalar || text.empty()) return std::nullopt;
  const std::string& t = text;
  if (t == ".inf" || t == ".Inf" || t == "+.inf") return HUGE_VAL;
  if (t == "-.inf" || t == "-.Inf") return -HUGE_VAL;
  // Only decimal notation: "0x10", "inf" and "nan" are accepted by strtod but are not numbers here.
  for (char c : t)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'))
      return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || std::isnan(d)) return std::nullopt;
  return d;  // out of double's range reads as ±inf (HUGE_VAL), left for the range checks to refuse
}

bool Value::is_integer() const {
  if (!number()) return false;
  return text.find_first_of(".eE") == std::string::npos;
}

std::optional<bool> Value::boolean() const {
  if (kind != Kind::scalar) return std::nullopt;
  if (text == "true" || text == "True" || text == "TRUE" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "False" || text == "FALSE" || text == "no" || text == "off") return false;
  return std::nullopt;
}

bool Value::is_string() const { return kind == Kind::scalar && (quoted || (!number() && !boolean())); }

std::string_view Value::kind_name() const {
  switch (kind) {
    case Kind::null: return "nothing (null)";
    case Kind::scalar: return "a single value";
    case Kind::sequence: return "a list";
    case Kind::map: return "a map";
  }
  return "?";
}

std::optional<std::size_t> KeyIndex::repeat_of(const Value& map) {
  constexpr std::size_t small = 16;
  const std::string& key = map.keys.back().name;
  const std::size_t n = map.keys.size() - 1;
  if (n < small) {
    for (std::size_t i = 0; i < n; ++i)
      if (map.keys[i].name == key) return i;
    return std::nullopt;
  }
  if (seen_.empty())
    for (std::size_t i = 0; i < n; ++i) seen_.emplace(map.keys[i].name, i);
  auto [it, inserted] = seen_.emplace(key, n);
  if (!inserted) return it->second;
  return std::nullopt;
}

Value scalar_value(std::string text, bool quoted, SourceMark mark) {
  Value v;
  v.kind = Value::Kind::scalar;
  v.text = std::move(text);
  v.quoted = quoted;
  v.mark = std::move(mark);
  return v;
}

Value map_value(SourceMark mark) {
  Value v;
  v.kind = Value::Kind::map;
  v.mark = std::move(mark);
  return v;
}

Value sequence_value(SourceMark mark) {
  Value v;
  v.kind = Value::Kind::sequence;
  v.mark = std::move(mark);
  return v;
}

void fit(Value& container) {
  container.items.shrink_to_fit();
  container.keys.shrink_to_fit();
}

void put(Value& map, std::string key, Value v, SourceMark key_mark) {
  map.keys.push_back({std::move(key), std::move(key_mark)});
  map.items.push_back(std::move(v));
}

}  // namespace mend::model
