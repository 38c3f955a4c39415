#pragma once
// Numbers as text: in error messages the shortest natural form ("0.742", "1e-13"), as a user
// typed them; in data files the shortest text that reads back to the same double.
#include <charconv>
#include <sstream>
#include <string>

namespace gp {

inline std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The shortest text that reads back as exactly v (0.9900000000000001, not 0.99; "nan", "inf").
inline std::string shortest_number(double x) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : format_number(x);
}

}  // namespace gp
