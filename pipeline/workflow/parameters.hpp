#pragma once
// Every parameter greenpack takes, declared once (docs/ARCHITECTURE.md, "Parameters").
//
// One table (parameters.cpp) gives each parameter its name (the workflow's `section.key`),
// type, default (a value, or the accuracy preset's), range, unit, meaning, the stage whose
// result it determines, its command-line flag and its attribute in that stage's files. Made
// from it: the workflow reader and `--set` (workflow.cpp), the flags of `packing`, `respond`
// and `run` (cli/parameter_flags.cpp), every range check, the cache keys (run/stage_keys.cpp),
// the parameter attributes of packing and response files (io/parameter_record.cpp), and the
// table in workflows/README.md (a test compares them). A new parameter is one entry there plus
// the struct field it sets.
//
// Units: lengths in d; forces (the tolerances) are absolute, in the force unit k d of k = 1:
// they do not scale with packing.k; k is a force per d.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "workflow/accuracy.hpp"
#include "workflow/workflow.hpp"

namespace gp {

enum class ParameterType {
  integer,     // TOML integer; flag: a decimal integer
  number,      // TOML float or integer; flag: a decimal number
  boolean,     // TOML true or false; flag: present or not ("--no-x" sets false)
  choice,      // one string of `choices`
  numbers,     // a number or an array of distinct numbers; flag: one comma-separated argument
  choices,     // an array of distinct strings of `choices`
  word,        // a name (workflow/names.hpp)
  word_table,  // a table of name = integer (packing.configs)
  path,        // a file path (TOML string), relative to the workflow file's folder (packing.file)
};

// Integers are int64 (a 64-bit seed is stored bit for bit, as in the files).
using ParameterValue = std::variant<std::int64_t, double, bool, std::string, std::vector<double>,
                                    std::vector<std::string>, std::vector<ConfigSpec>>;

// The stage whose result a parameter determines: it keys that stage's cache file and is
// recorded in it. `none`: it changes what is run or written, not a stage's result.
enum class Stage { none, packing, response };

// The commands that take a parameter as a flag (bit mask).
enum Command : unsigned { no_command = 0, packing_command = 1, respond_command = 2, run_command = 4 };

// A bound of a range. `scale` makes it a multiple of the box side L (of the smallest box of a
// workflow, or of the packing file) or of the site count N = 4 cells^3; such bounds are
// checked once the box is known.
struct Bound {
  enum class Scale { none, box_side, sites };
  double value = 0;
  bool open = false;
  Scale scale = Scale::none;
};

struct Range {
  std::optional<Bound> lo, hi;  // for lists, every element
};

// Where a parameter's value comes from when it is not given. `field`: the initial value of the
// field it sets (the struct's member initialiser, so each default is written once, there).
struct ParameterDefault {
  enum class Kind { field, preset, required, rule };
  Kind kind = Kind::field;
  ParameterValue (*from_preset)(const AccuracyPreset&) = nullptr;  // Kind::preset
  std::string_view rule;                                          // Kind::rule: what decides, for the docs
};

struct ParameterSpec {
  std::string_view name{};        // "packing.phi": the workflow's section.key (or top-level key)
  ParameterType type{};
  ParameterDefault fallback{};
  Range range{};
  std::vector<std::string> choices{};  // choice, choices
  std::string_view unit{};        // "d", "k d", "" for none
  std::string_view doc{};         // one line
  Stage stage = Stage::none;
  bool workflow_key = true;       // a key of workflow files (else set by the run, or a flag only)
  std::string_view flag{};        // "--phi", or "" for none
  unsigned commands = no_command;
  std::string_view attribute{};   // its name in the stage's files (stage != none)
  // Null: the parameter keys its stage's cache. Otherwise only where this returns true: a
  // solver setting that most runs do not use keys only the runs that use it, so results made
  // without it keep their keys (relax.lbfgs_below at 0, the L-BFGS settings without L-BFGS).
  // The stage's files record it either way.
  bool (*keys_when)(const Workflow&) = nullptr;
  ParameterValue (*get)(const Workflow&) = nullptr;
  void (*set)(Workflow&, const ParameterValue&) = nullptr;

  std::string_view section() const;  // "packing", or "" for a top-level key
  std::string_view key() const;      // "phi"
};

// The table, in the order of workflows/README.md (and of the cache keys' text).
const std::vector<ParameterSpec>& parameters();
// Section documentation for the README table, e.g. {"perturb", "(absent: packings only)"}.
const std::vector<std::pair<std::string_view, std::string_view>>& parameter_sections();
// The entry of that name, or nullptr.
const ParameterSpec* find_parameter(std::string_view name);

// What the range checks know about the box.
struct BoxContext {
  std::optional<double> L{};           // box side: the smallest of a workflow, or the packing's
  std::string L_of{};                  // e.g. "configuration C12, the smallest box", for messages
  std::optional<std::size_t> sites{};  // N = 4 cells^3
};

// Empty if `value` lies in the parameter's range (bounds whose scale the context lacks are
// not checked), else what is wrong, e.g. "= 1.2 must lie in (0, 0.99]", with the element
// ("[1]", ".C2") in `element`.
struct RangeProblem {
  std::string element, problem;
};
std::optional<RangeProblem> range_problem(const ParameterSpec& p, const ParameterValue& value, const BoxContext& box);

// Where a value came from, for messages: "w.toml:7:9" and "perturb.f_tol", or "" and "--f-tol".
struct Origin {
  std::string location;  // "file:line:column", "file", or "" (a command-line flag)
  std::string name;      // the key or the flag
  // "location: name<element>: problem"; throws WorkflowError with that text (exit 2).
  std::string text(const std::string& problem, const std::string& element = "") const;
  [[noreturn]] void fail(const std::string& problem, const std::string& element = "") const;
};

// The range in words, symbolic in L and N: "(0, 0.99]", "[0, L/2)", ">= 0", or "" for none.
std::string range_text(const ParameterSpec& p);

// Checks `value` against the range of `p` in `box`; throws WorkflowError from `origin`.
void check_range(const ParameterSpec& p, const ParameterValue& value, const BoxContext& box, const Origin& origin);

// For programs that build the structs in code (bench/): checks every parameter of the stage
// in `w` against its range (in `box`), naming it by its table name. Throws WorkflowError.
void check_stage_parameters(Stage stage, const Workflow& w, const BoxContext& box);

// The value a parameter takes when it is not given. Throws std::logic_error for required and
// rule-decided parameters, which have none.
ParameterValue default_value(const ParameterSpec& p, const AccuracyPreset& preset);

// A flag's text as a value of the parameter's type (lists comma-separated); std::nullopt with
// `problem` set when the text is not one.
std::optional<ParameterValue> parse_parameter_text(const ParameterSpec& p, std::string_view text, std::string& problem);

// Exact, canonical text of a value (doubles in hexadecimal): the cache keys' text.
std::string canonical_text(const ParameterValue& value);
// Text for people: "0.742", "[1e-4, 1e-3]", "\"linear\"" (TOML syntax).
std::string display_text(const ParameterValue& value);

// The parameters that determine `stage`, by attribute name, with their values in `w`: the
// parameter record of the stage's files and the text of its cache key.
std::vector<std::pair<std::string_view, ParameterValue>> stage_record(Stage stage, const Workflow& w);

// Each kind of source has its own keys: perturb.delta_d and perturb.radius apply to an
// inflation, perturb.force and perturb.axis to the force sources. Empty if `key` applies to
// `source` (or is none of these), else what is wrong, for a key that was given.
std::string source_key_problem(std::string_view key, SourceKind source);
inline constexpr std::string_view source_keys[4] = {"perturb.delta_d", "perturb.radius", "perturb.force", "perturb.axis"};

// The Markdown table of every workflow key (workflows/README.md).
std::string parameter_table_markdown();

}  // namespace gp
