#pragma once
// Numbers in error messages: shortest natural form ("0.742", "1e-13"), as a user typed them.
#include <sstream>
#include <string>

namespace gp {

inline std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace gp
