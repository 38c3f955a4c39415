#pragma once
// Names a user gives (a workflow's `name`, configuration labels) become folder, file and HDF5
// group names, so they are restricted to a safe set: 1 to 64 characters of [A-Za-z0-9._+-],
// not "." or "..". Any user text echoed in a message goes through `quote_text`, so that a NUL, a
// newline or a 50 MB value cannot cut, garble or flood the message.
#include <cstddef>
#include <string>
#include <string_view>

namespace gp {

inline constexpr std::size_t max_name_length = 64;

// Empty if `name` is a safe name, else what is wrong with it (the name quoted).
std::string name_problem(std::string_view name);

// `text` in double quotes for a message: printable ASCII as is (with \" and \\ escaped), other
// bytes as \n, \t, \0 or \xNN; longer than 64 bytes, it is cut there and its length noted.
std::string quote_text(std::string_view text);

}  // namespace gp
