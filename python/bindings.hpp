#pragma once
// What the binding files of the Python module share: errors, the thread cap of a call,
// keyword arguments as the command line's flags, and NumPy views on C++-owned arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "cli/parameter_flags.hpp"

namespace gp::python {

namespace py = pybind11;

// Each area's definitions (module.cpp calls them in this order).
void bind_packing(py::module_& m);
void bind_response(py::module_& m);
void bind_analysis(py::module_& m);
void bind_run(py::module_& m);
void bind_results(py::module_& m);

// The worker-thread cap of one call: threads = None or 0 leaves TBB's default (all cores).
class ThreadCap {
 public:
  explicit ThreadCap(std::optional<int> threads);

 private:
  std::unique_ptr<tbb::global_control> cap_;
};

// Keyword arguments as the flags of `command` (greenpack COMMAND --help), parsed and checked
// by the command line's own code: cells=3 -> --cells 3, f_tol=1e-12 -> --f-tol 1e-12,
// delta_d=[1e-4, 1e-3] -> --delta-d 1e-4,1e-3, precondition=False -> --no-precondition.
// Throws InputError (std::invalid_argument) with the command line's message.
class CommandFlags {
 public:
  CommandFlags(Command command, const py::kwargs& kwargs, const char* function);
  const cli::ParameterFlags& flags() const { return *flags_; }

 private:
  std::unique_ptr<CLI::App> app_;
  std::unique_ptr<cli::ParameterFlags> flags_;
};

// A read-only NumPy view of `count` rows of `cols` doubles at `data`, keeping `owner` alive.
// cols = 0 gives a 1-D array.
py::array_t<double> view(const double* data, std::size_t count, std::size_t cols, py::handle owner);
// A NumPy copy of a vector (for values computed on the fly).
py::array_t<double> copy_of(const std::vector<double>& v);
// A contiguous float64 array of shape (rows, cols) (cols = 0: 1-D) as a vector; ValueError naming
// `what` otherwise.
std::vector<double> as_vector(const py::handle& a, std::size_t cols, const char* what);

}  // namespace gp::python
