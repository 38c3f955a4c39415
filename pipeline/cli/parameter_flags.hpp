#pragma once
// Command-line flags made from the parameter table (workflow/parameters.hpp): every parameter
// a command takes gets its flag, and `--help` shows its meaning, unit, range and default. A
// flag takes exactly one argument (a list is one comma-separated argument), so a positional
// argument after it is never swallowed. Values are checked by the same rules as workflow keys,
// and messages name the flag.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "workflow/parameters.hpp"

namespace gp::cli {

class ParameterFlags {
 public:
  // Adds to `app` the flag of every parameter that `command` takes.
  ParameterFlags(CLI::App& app, Command command);

  // The value of `name` as given, type-checked but not range-checked; nullopt if its flag was
  // not given. Throws WorkflowError naming the flag for text that is not of its type.
  std::optional<ParameterValue> value(std::string_view name) const;
  Origin origin(std::string_view name) const;  // {"", "--flag"}

  // Sets in `w` every parameter of the command: the given value, else the preset's default
  // for preset-dependent ones (the others keep w's value); then checks every one of them
  // against its range in `box`. Rule-decided parameters (perturb.f_tol) are left to the rule.
  void apply(Workflow& w, const AccuracyPreset& preset, const BoxContext& box) const;

  // Shows `text` as the default of `name`'s flag in --help, for a command whose default is not
  // the parameter table's (respond: the packing's own contact law).
  void show_default(std::string_view name, const std::string& text);

  // The given flags as workflow overrides "name=value" in TOML syntax (for `run`).
  std::vector<std::string> overrides() const;

 private:
  struct Flag {
    const ParameterSpec* spec = nullptr;
    std::string text;       // the argument (non-boolean flags)
    bool present = false;   // boolean flags
    CLI::Option* option = nullptr;
  };
  const Flag* find(std::string_view name) const;
  std::vector<std::unique_ptr<Flag>> flags_;  // stable addresses: CLI11 stores into them
};

}  // namespace gp::cli
