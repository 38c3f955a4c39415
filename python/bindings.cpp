#include "bindings.hpp"

#include <stdexcept>

namespace gp::python {

ThreadCap::ThreadCap(std::optional<int> threads) {
  if (threads && *threads < 0) throw std::invalid_argument("threads = " + std::to_string(*threads) + " must be >= 0");
  if (threads && *threads > 0)
    cap_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                 static_cast<std::size_t>(*threads));
}

namespace {

// A value as the text of its flag: numbers by repr (the shortest digits that read back to the
// same double), lists comma-separated.
std::string flag_text(const py::handle& v) {
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out;
    for (const py::handle& e : v) out += (out.empty() ? "" : ",") + flag_text(e);
    return out;
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  return py::repr(v).cast<std::string>();
}

}  // namespace

CommandFlags::CommandFlags(Command command, const py::kwargs& kwargs, const char* function)
    : app_(std::make_unique<CLI::App>(function)) {
  flags_ = std::make_unique<cli::ParameterFlags>(*app_, command);
  std::vector<std::string> args;
  for (const auto& [key, value] : kwargs) {
    std::string flag = "--" + key.cast<std::string>();
    for (char& c : flag)
      if (c == '_') c = '-';
    if (py::isinstance<py::bool_>(value)) {
      const bool on = value.cast<bool>();
      const std::string negative = "--no-" + flag.substr(2);
      if (app_->get_option_no_throw(flag)) {
        if (!on) throw std::invalid_argument(std::string(function) + ": " + flag + " is a switch: give it True or leave it out");
        args.push_back(flag);
      } else if (app_->get_option_no_throw(negative)) {
        if (!on) args.push_back(negative);
      } else {
        throw std::invalid_argument(std::string(function) + ": unknown parameter '" + key.cast<std::string>() + "'");
      }
      continue;
    }
    if (!app_->get_option_no_throw(flag))
      throw std::invalid_argument(std::string(function) + ": unknown parameter '" + key.cast<std::string>() + "'");
    args.push_back(flag);
    args.push_back(flag_text(value));
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a vector from its back
  try {
    app_->parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(std::string(function) + ": " + e.what());
  }
}

py::array_t<double> view(const double* data, std::size_t count, std::size_t cols, py::handle owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count)}, strides{sizeof(double)};
  if (cols > 0) {
    shape.push_back(static_cast<py::ssize_t>(cols));
    strides = {static_cast<py::ssize_t>(cols * sizeof(double)), sizeof(double)};
  }
  py::array_t<double> a(shape, strides, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array_t<double> copy_of(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> as_vector(const py::handle& obj, std::size_t cols, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw std::invalid_argument(std::string(what) + ": not an array of numbers");
  const bool ok = cols == 0 ? a.ndim() == 1 : a.ndim() == 2 && static_cast<std::size_t>(a.shape(1)) == cols;
  if (!ok)
    throw std::invalid_argument(std::string(what) + ": expected shape " + (cols == 0 ? "(N,)" : "(N, " + std::to_string(cols) + ")"));
  return {a.data(), a.data() + a.size()};
}

}  // namespace gp::python
