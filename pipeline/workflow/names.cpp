#include "workflow/names.hpp"

#include <cstdio>

namespace gp {
namespace {

bool safe_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '+' || c == '-';
}

}  // namespace

std::string name_problem(std::string_view name) {
  const std::string rule = " (a name is 1 to " + std::to_string(max_name_length) +
                           " characters of A-Z a-z 0-9 . _ + -, not \".\" or \"..\")";
  if (name.empty()) return "must not be empty" + rule;
  if (name.size() > max_name_length)
    return quote_text(name) + " is longer than " + std::to_string(max_name_length) + " characters" + rule;
  if (name == "." || name == "..") return quote_text(name) + " is not allowed" + rule;
  for (char c : name)
    if (!safe_character(c)) return quote_text(name) + " contains " + quote_text(std::string_view(&c, 1)) + rule;
  return "";
}

std::string quote_text(std::string_view text) {
  constexpr std::size_t shown = 64;
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size() && i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\0': out += "\\0"; break;
      default:
        if (c >= 0x20 && c < 0x7f) {
          out += static_cast<char>(c);
        } else {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", c);
          out += buf;
        }
    }
  }
  out += '"';
  if (text.size() > shown) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace gp
