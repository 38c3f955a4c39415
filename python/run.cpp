// greenpack.run: a workflow run in-process by the code of `greenpack run` itself (the same
// parsing, checks, cache, outputs and exit status), with the GIL released.
#include <csignal>

#include "bindings.hpp"
#include "cli/run_command.hpp"

namespace gp::python {
namespace {

// Runs `greenpack run ARGS...`; returns its exit status (0 done, 1 a realisation failed,
// 130 interrupted). Bad input throws InputError with the CLI's message.
int run_command(const std::vector<std::string>& args, std::optional<int> threads) {
  CLI::App app("greenpack");
  cli::add_run_command(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  reversed.push_back("run");
  const ThreadCap cap(threads);
  // `run` installs its own SIGINT/SIGTERM handlers and resets them to the default after; the
  // interpreter's are put back, so Ctrl-C still raises KeyboardInterrupt afterwards.
  const auto python_int = std::signal(SIGINT, SIG_DFL);
  const auto python_term = std::signal(SIGTERM, SIG_DFL);
  int status = 0;
  {
    py::gil_scoped_release unlocked;
    try {
      app.parse(reversed);
    } catch (const CLI::RuntimeError& e) {
      status = e.get_exit_code();
    } catch (const CLI::ParseError& e) {
      std::signal(SIGINT, python_int);
      std::signal(SIGTERM, python_term);
      throw std::invalid_argument(std::string("run: ") + e.what());
    } catch (...) {
      std::signal(SIGINT, python_int);
      std::signal(SIGTERM, python_term);
      throw;
    }
  }
  std::signal(SIGINT, python_int);
  std::signal(SIGTERM, python_term);
  return status;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run_command", &run_command, py::arg("args"), py::arg("threads") = py::none(),
        "`greenpack run ARGS...` in this process; returns the exit status (greenpack.run wraps it)");
}

}  // namespace gp::python
