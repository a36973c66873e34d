#pragma once
// Text placed in HTML or SVG, with the characters that markup gives meaning to escaped (both quote kinds too:
// the pages quote attributes with single quotes).
#include <string>

namespace mend::viz::detail {

inline std::string esc(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace mend::viz::detail
