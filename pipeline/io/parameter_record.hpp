#pragma once
// A stage's parameters in its file: every parameter the table (workflow/parameters.hpp)
// declares for the stage, under its attribute name, as an attribute of the stage's group
// (numbers float64, integers int64, booleans int64 0 or 1, choices strings) or, for lists, a
// 1-D float64 dataset. A new parameter is recorded without touching the file code.
#include <H5Cpp.h>

#include <initializer_list>
#include <string_view>

#include "workflow/parameters.hpp"

namespace gp::io {

void write_parameter_record(H5::Group& g, Stage stage, const Workflow& w);
// Sets the stage's parameters in `w` from `g`. One the file lacks keeps its value in `w` (the
// file was written before the parameter existed), unless it is `required` (its format always
// had it). FileError for a missing required or a mistyped one.
void read_parameter_record(const H5::Group& g, Stage stage, Workflow& w,
                           std::initializer_list<std::string_view> required);

}  // namespace gp::io
