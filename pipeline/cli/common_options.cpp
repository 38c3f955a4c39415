#include "cli/common_options.hpp"

namespace gp::cli {

CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("must not be empty") : std::string(); },
                        "PATH");
}

void add_global_options(CLI::App& app, int& threads, std::string& hessian) {
  const std::string threads_help = "Worker threads for the whole process (0: all cores); results do not depend on it";
  const std::string hessian_help =
      "Hessian of the linear solves (Newton finish, linear response): stored bonds, recomputed in each product "
      "(matrix-free: ~430 B per particle less), or auto (matrix-free when the bonds would exceed a quarter of the physical memory); results do not "
      "depend on it";
  const auto names = CLI::IsMember({"stored", "matrix-free", "auto"});
  auto add = [&](CLI::App* cmd) {
    cmd->add_option("--threads", threads, threads_help)->check(CLI::NonNegativeNumber)->capture_default_str();
    cmd->add_option("--hessian", hessian, hessian_help)->check(names)->capture_default_str();
  };
  add(&app);
  for (CLI::App* cmd : app.get_subcommands({})) add(cmd);
}

}  // namespace gp::cli
