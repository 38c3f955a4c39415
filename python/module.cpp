// The extension greenpack._greenpack: errors first, then one area per file (bindings.hpp).
#include <stdexcept>

#include "bindings.hpp"
#include "io/hdf5_file.hpp"

PYBIND11_MODULE(_greenpack, m) {
  namespace py = pybind11;
  m.doc() = "greenpack: Green's-function stress response of soft-sphere packings (C++ core)";
  // The command line's error classes: bad input (exit 2 there) is InputError, a ValueError;
  // a bad or missing file is FileError, an InputError; a failed computation (exit 1 there:
  // no convergence, NaN) is ComputationError, a RuntimeError. Messages are the CLI's.
  static py::exception<std::invalid_argument> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<gp::io::FileError> file_error(m, "FileError", input_error.ptr());
  static py::exception<std::runtime_error> computation_error(m, "ComputationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gp::io::FileError& e) {
      PyErr_SetString(file_error.ptr(), e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const std::runtime_error& e) {
      PyErr_SetString(computation_error.ptr(), e.what());
    }
  });
  gp::python::bind_packing(m);
  gp::python::bind_response(m);
  gp::python::bind_analysis(m);
  gp::python::bind_run(m);
  gp::python::bind_results(m);
}
