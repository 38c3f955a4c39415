#include "cli/common_options.hpp"

namespace gp::cli {

CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("must not be empty") : std::string(); },
                        "PATH");
}

void add_global_options(CLI::App& app, int& threads) {
  const std::string help = "Worker threads for the whole process (0: all cores); results do not depend on it";
  app.add_option("--threads", threads, help)->check(CLI::NonNegativeNumber)->capture_default_str();
  for (CLI::App* cmd : app.get_subcommands({}))
    cmd->add_option("--threads", threads, help)->check(CLI::NonNegativeNumber)->capture_default_str();
}

}  // namespace gp::cli
