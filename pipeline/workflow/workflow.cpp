#include "workflow/workflow.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <toml++/toml.h>

#include "io/bounded_read.hpp"
#include "io/import_workflow_packing.hpp"
#include "kernels/core/format.hpp"
#include "kernels/generation/lattice.hpp"
#include "workflow/derived_sizes.hpp"
#include "workflow/names.hpp"
#include "workflow/packing_protocol.hpp"
#include "workflow/parameters.hpp"
#include "workflow/tolerances.hpp"

namespace gp {
namespace {

using T = ParameterType;

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::array: return "array";
    case toml::node_type::table: return "table";
    default: return "date/time";
  }
}

// A key for a message: as it is when it is a safe name, else quoted.
std::string shown_key(std::string_view key) { return name_problem(key).empty() ? std::string(key) : quote_text(key); }

// Reads the values of a workflow's TOML through the parameter table, remembering where each
// was given for the messages.
class Reader {
 public:
  // `overridden`: section.key -> the --set assignment that gave it.
  Reader(const toml::table& root, std::string source, std::map<std::string, std::string> overridden)
      : root_(root), source_(std::move(source)), overridden_(std::move(overridden)) {}

  Origin origin(const toml::node* at, std::string name) const {
    for (const auto& [key, assignment] : overridden_)  // the key itself, or an element of it
      if (name == key || name.starts_with(key + "[") || name.starts_with(key + "."))
        return {"--set " + (name_problem(key).empty() && assignment.size() <= 80 ? assignment : quote_text(assignment)),
                std::move(name)};
    std::ostringstream s;
    s << source_;
    if (at && at->source().begin.line) s << ":" << at->source().begin.line << ":" << at->source().begin.column;
    return {s.str(), std::move(name)};
  }

  // Where `p` was given (the file's line or the --set), or the file when it takes its default.
  Origin origin_of(const ParameterSpec& p) const { return origin(node(p), std::string(p.name)); }

  // The node of a parameter, or nullptr.
  const toml::node* node(const ParameterSpec& p) const {
    if (p.section().empty()) return root_.get(p.key());
    const toml::node* s = root_.get(p.section());
    return s && s->is_table() ? s->as_table()->get(p.key()) : nullptr;
  }

  // Rejects sections that are not tables and keys the table does not declare.
  void check_keys() const {
    std::map<std::string_view, std::vector<std::string_view>> keys;  // section -> keys ("" top level)
    for (const ParameterSpec& p : parameters())
      if (p.workflow_key) {
        keys[p.section()].push_back(p.key());
        if (!p.section().empty()) keys[""].push_back(p.section());
      }
    auto list = [](std::vector<std::string_view> names) {
      std::sort(names.begin(), names.end());
      names.erase(std::unique(names.begin(), names.end()), names.end());
      std::string out;
      for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
      return out;
    };
    for (const auto& [k, v] : root_) {
      const std::string_view key = k.str();
      if (keys.count(key) && !key.empty()) {
        if (!v.is_table()) origin(&v, std::string(key)).fail("must be a table [" + std::string(key) + "]");
        for (const auto& [sk, sv] : *v.as_table())
          if (!std::count(keys[key].begin(), keys[key].end(), sk.str()))
            origin(&sv, std::string(key) + "." + shown_key(sk.str()))
                .fail("unknown key (expected one of: " + list(keys[key]) + ")");
      } else if (!std::count(keys[""].begin(), keys[""].end(), key)) {
        origin(&v, shown_key(key)).fail("unknown key (expected one of: " + list(keys[""]) + ")");
      }
    }
  }

  // The value of a given node, type-checked (ranges come later, when the box is known).
  ParameterValue value(const ParameterSpec& p, const toml::node& n) const {
    const Origin at = origin(&n, std::string(p.name));
    switch (p.type) {
      case T::integer: return integer(n, at);
      case T::number: return number(n, at);
      case T::boolean: {
        const auto b = n.value_exact<bool>();
        if (!b) at.fail(std::string("must be true or false, not a ") + type_name(n));
        return *b;
      }
      case T::choice:
      case T::word:
      case T::path: return string(n, at);
      case T::numbers: {
        if (!n.is_array()) return std::vector<double>{number(n, at)};
        std::vector<double> out;
        for (const toml::node& e : *n.as_array()) out.push_back(number(e, element(&e, at, out.size())));
        return out;
      }
      case T::choices: {
        if (!n.is_array()) at.fail(std::string("must be an array of strings, not a ") + type_name(n));
        std::vector<std::string> out;
        for (const toml::node& e : *n.as_array()) out.push_back(string(e, element(&e, at, out.size())));
        return out;
      }
      case T::word_table: {
        if (!n.is_table()) at.fail("must be a table of name = sites removed, e.g. { C2 = 1000 }");
        std::vector<ConfigSpec> out;
        for (const auto& [k, v] : *n.as_table()) {
          const Origin e = origin(&v, std::string(p.name) + "." + shown_key(k.str()));
          const std::string problem = name_problem(k.str());
          if (!problem.empty()) e.fail("configuration name " + problem);
          const std::int64_t removed = integer(v, e);
          ParameterSpec element = p;  // the lower bound now: a negative count has no size_t
          element.type = T::integer;
          check_range(element, removed, {}, e);
          out.push_back({std::string(k.str()), static_cast<std::size_t>(removed)});
        }
        return out;
      }
    }
    return {};
  }

  // The origin of element `element` ("[1]", ".C2") of a given node, for a range problem.
  Origin element_origin(const ParameterSpec& p, const std::string& element) const {
    const toml::node* n = node(p);
    if (n && n->is_array() && element.size() > 2 && element.front() == '[') {
      const std::size_t i = std::stoul(element.substr(1));
      if (const toml::node* e = n->as_array()->get(i)) return origin(e, std::string(p.name));
    }
    if (n && n->is_table() && element.size() > 1 && element.front() == '.')
      if (const toml::node* e = n->as_table()->get(element.substr(1))) return origin(e, std::string(p.name));
    return origin_of(p);
  }

 private:
  Origin element(const toml::node* e, const Origin& whole, std::size_t index) const {
    return origin(e, whole.name + "[" + std::to_string(index) + "]");
  }

  static std::int64_t integer(const toml::node& n, const Origin& at) {
    const auto i = n.value_exact<std::int64_t>();
    if (!i) at.fail(std::string("must be an integer, not a ") + type_name(n));
    return *i;
  }

  static double number(const toml::node& n, const Origin& at) {
    if (const auto f = n.value_exact<double>()) return *f;
    if (const auto i = n.value_exact<std::int64_t>()) return static_cast<double>(*i);
    at.fail(std::string("must be a number, not a ") + type_name(n));
  }

  static std::string string(const toml::node& n, const Origin& at) {
    const auto s = n.value_exact<std::string>();
    if (!s) at.fail(std::string("must be a string, not a ") + type_name(n));
    return *s;
  }

  const toml::table& root_;
  std::string source_;
  std::map<std::string, std::string> overridden_;
};

// Whether a parameter matters for this workflow: the response's only when it computes one.
bool in_scope(const ParameterSpec& p, bool respond) {
  return respond || (p.section() != "perturb" && p.section() != "stress");
}

// The coarse-grained profiles need, pooled over the six faces, at least
// min_strip_particles_per_width particles in the strip per width (the stress stage counts the
// actual ones): estimated here for the smallest box from the number density (6 phi / pi, or N / L^3).
void check_strip_particles(const Workflow& w, const ConfigSpec& smallest, double L, const Origin& strip) {
  const ResponseSpec& rs = w.response;
  PackingSpec packing = w.packing;
  if (w.packing_file.empty()) packing.remove = smallest.removed;  // a file's spec is marked already
  const double density = packing.random() ? static_cast<double>(packing.particles) / (L * L * L)
                                           : 6 * w.packing.phi / std::numbers::pi;
  const double per_unit_width = 6 * density * slab_for(rs, packing, L) * rs.strip;
  std::vector<double> widths = rs.coarse_graining;
  widths.push_back(rs.profile_width);
  const double narrowest = *std::min_element(widths.begin(), widths.end());
  if (per_unit_width * narrowest < min_strip_particles_per_width)
    strip.fail("= " + format_number(rs.strip) + " holds about " + format_number(per_unit_width * narrowest) +
               " particles per coarse-graining width " + format_number(narrowest) + " in configuration " +
               smallest.name + " (six faces), fewer than " + format_number(min_strip_particles_per_width) +
               "; widen stress.strip or the coarse-graining widths");
}

// packing.file: the file is the one configuration (named by its stem) and its one
// realisation, read and checked now; the keys that would describe another packing are refused.
// Sets, in `given`, the key to the file's path (relative to the workflow file) and
// packing.configs to the file's one configuration; nullopt without the key.
std::optional<io::WorkflowPacking> read_packing_file_key(const Reader& r, const std::string& source,
                                                         std::map<std::string_view, ParameterValue>& given) {
  if (!given.count("packing.file")) return std::nullopt;
  const ParameterSpec& key = *find_parameter("packing.file");
  const std::string text = std::get<std::string>(given.at(key.name));
  const Origin at = r.origin_of(key);
  if (text.empty()) at.fail("must not be empty");
  for (std::string_view other : {"packing.cells", "packing.phi", "packing.configs"})
    if (given.count(other))
      r.origin_of(*find_parameter(other))
          .fail("cannot be given with packing.file = " + quote_text(text) + " (the file is the packing)");
  const ParameterSpec& realisations = *find_parameter("ensemble.realisations");
  if (given.count(realisations.name) && std::get<std::int64_t>(given.at(realisations.name)) != 1)
    r.origin_of(realisations)
        .fail("must be 1 with packing.file = " + quote_text(text) +
              ": one packing and one source give one response, further realisations would repeat it");
  const std::filesystem::path path = std::filesystem::path(source).parent_path() / text;
  std::optional<io::WorkflowPacking> file;
  try {
    file = io::read_workflow_packing(path);
  } catch (const io::FileError& e) {
    at.fail(e.what());
  }
  if (const std::string problem = name_problem(file->name); !problem.empty())
    at.fail("the file's stem names its configuration, and " + problem + "; rename the file");
  given[key.name] = path.string();
  given["packing.configs"] = std::vector<ConfigSpec>{{file->name, 0}};
  return file;
}

// The minimum image needs L > 2 d_max (the largest diameter after the inflation `inflation`);
// the random protocol's box was checked with the skin by protocol_problem.
void check_minimum_image(const Reader& r, const Workflow& w, const std::optional<io::WorkflowPacking>& file,
                         double L, const ConfigSpec& smallest, double inflation) {
  const double largest = file ? *std::max_element(file->packing.diameters.begin(), file->packing.diameters.end()) : 1;
  const double d_max = largest + inflation;
  if (L > 2 * d_max || (!file && w.packing.random())) return;
  if (file)
    r.origin_of(*find_parameter("packing.file"))
        .fail("the box of " + w.packing_file + ", L = " + format_number(L) +
              " d, is too small for the minimum image with the inflated source (L > 2 d_max = " +
              format_number(2 * d_max) + " d)");
  r.origin_of(*find_parameter("packing.cells"))
      .fail("= " + std::to_string(w.packing.cells) + " gives configuration " + smallest.name + " a box of L = " +
            format_number(L) + " d, too small for the minimum image (L > 2 d_max = " + format_number(2 * d_max) +
            " d); use more cells or remove fewer sites");
}

Workflow read(const toml::table& root, const std::string& source, const std::string& text,
              std::map<std::string, std::string> overridden) {
  const Reader r(root, source, std::move(overridden));
  r.check_keys();
  Workflow w;
  w.source = source;
  w.text = text;
  w.respond = root.contains("perturb");

  // Values as given (type-checked), then the preset, which supplies the fallbacks of the
  // solver keys, then every key set: given, or its default.
  std::map<std::string_view, ParameterValue> given;
  for (const ParameterSpec& p : parameters())
    if (p.workflow_key)
      if (const toml::node* n = r.node(p)) given[p.name] = r.value(p, *n);
  const std::optional<io::WorkflowPacking> file = read_packing_file_key(r, source, given);
  // Fixed bounds of the values as given (before they are set: a choice such as perturb.method
  // is not kept as text in its struct).
  for (const auto& [name, value] : given) {
    const ParameterSpec& p = *find_parameter(name);
    if (const auto q = range_problem(p, value, {})) r.element_origin(p, q->element).fail(q->problem, q->element);
  }
  const ParameterSpec& accuracy = *find_parameter("accuracy");
  const std::string preset_name =
      given.count(accuracy.name) ? std::get<std::string>(given[accuracy.name]) : std::string(w.accuracy);
  const AccuracyPreset preset = *accuracy_preset(preset_name);
  for (const ParameterSpec& p : parameters()) {
    if (!p.workflow_key) continue;
    if (const auto g = given.find(p.name); g != given.end())
      p.set(w, g->second);
    else if (p.fallback.kind == ParameterDefault::Kind::required)
      r.origin_of(p).fail("missing (required)");
    else if (p.fallback.kind != ParameterDefault::Kind::rule)
      p.set(w, default_value(p, preset));
  }
  // Each kind of source has its own keys; one given for another kind is a mistake.
  if (w.respond)
    for (std::string_view key : source_keys)
      if (given.count(key))
        if (const std::string problem = source_key_problem(key, w.response.source); !problem.empty())
          r.origin_of(*find_parameter(key)).fail(problem);
  if (file) {
    if (const std::string problem = io::recorded_law_problem(w.packing, *file); !problem.empty())
      r.origin_of(*find_parameter("packing.file")).fail(problem);
    w.packing = io::workflow_packing_spec(w.packing, *file);  // its configuration removes nothing: M = 0
  }
  // Which keys apply to the protocol, and the random protocol's own limits.
  const bool inflates = w.respond && w.response.source == SourceKind::inflation;
  const double inflation = inflates ? *std::max_element(w.response.delta_d.begin(), w.response.delta_d.end()) : 0;
  if (const auto q = protocol_problem(w.packing, [&](std::string_view key) { return given.count(key) > 0; },
                                      w.configs, inflation))
    r.origin_of(*find_parameter(q->key)).fail(q->problem);
  std::stable_sort(w.configs.begin(), w.configs.end(),
                   [](const ConfigSpec& a, const ConfigSpec& b) { return a.removed < b.removed; });
  w.analysis.seed = w.seed;  // the bootstrap's stream follows the workflow seed

  // Then every value in scope, once more with the bounds relative to the smallest box (most
  // sites removed); the fixed bounds first, so that cells, phi and the configurations are sane
  // when the box is computed. A default that does not fit is reported as such. A packings-only
  // workflow has no response, so its [perturb] and [stress] defaults do not apply.
  auto check_all = [&](const BoxContext& box) {
    for (const ParameterSpec& p : parameters()) {
      if (!p.workflow_key || p.fallback.kind == ParameterDefault::Kind::rule) continue;
      const bool is_given = given.count(p.name) > 0;
      if (!in_scope(p, w.respond) && !is_given) continue;
      const auto q = range_problem(p, p.get(w), in_scope(p, w.respond) ? box : BoxContext{});
      if (!q) continue;
      if (is_given) r.element_origin(p, q->element).fail(q->problem, q->element);
      r.origin_of(p).fail("the default " + display_text(p.get(w)) + " does not fit: " + q->problem + "; set " +
                              std::string(p.name),
                          q->element);
    }
  };
  check_all({});
  BoxContext box;
  box.sites = w.packing.random() ? w.packing.particles : w.packing.sites();
  const ConfigSpec& smallest = w.configs.back();
  box.L = file ? file->packing.box.L : protocol_box_side(w.packing, smallest.removed);
  box.L_of = file ? "the box of packing.file" : "configuration " + smallest.name + ", the smallest box";
  check_all(box);

  check_minimum_image(r, w, file, *box.L, smallest, inflation);

  w.response.fire = w.packing.fire;  // the re-relaxation runs with the relaxation's FIRE settings
  if (!w.respond) return w;
  const ParameterSpec& rerelax = *find_parameter("perturb.f_tol");
  ToleranceInputs tolerances{std::nullopt, r.origin_of(rerelax), r.origin_of(*find_parameter("relax.f_tol")), "relax.f_tol"};
  if (given.count(rerelax.name)) tolerances.rerelax = std::get<double>(given[rerelax.name]);
  resolve_response_tolerances(w, preset, tolerances);
  std::vector<double> box_sides;
  for (const ConfigSpec& c : w.configs)
    box_sides.insert(box_sides.end(), w.realisations, file ? *box.L : protocol_box_side(w.packing, c.removed));
  check_response_sizes(w.response, box_sides, [&](std::string_view key) { return r.origin_of(*find_parameter(key)); });
  check_strip_particles(w, smallest, *box.L, r.origin_of(*find_parameter("stress.strip")));
  return w;
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw WorkflowError(s.str());
  }
}

// Sets root[section][key] (or root[key]) from "section.key=value"; returns "section.key".
std::string apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw WorkflowError("--set " + quote_text(assignment) + ": expected section.key=value");
  const std::string path = assignment.substr(0, eq);
  const toml::table parsed = parse_toml("value = " + assignment.substr(eq + 1), "--set " + path);
  const auto dot = path.find('.');
  toml::table* target = &root;
  std::string key = path;
  if (dot != std::string::npos) {
    const std::string section = path.substr(0, dot);
    key = path.substr(dot + 1);
    if (!root.contains(section)) root.insert(section, toml::table{});
    target = root[section].as_table();
    if (!target) throw WorkflowError("--set " + path + ": '" + section + "' is not a section");
  }
  target->insert_or_assign(key, *parsed.get("value"));
  return path;
}

}  // namespace

Workflow parse_workflow_text(const std::string& text, const std::string& source,
                             const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, source);
  std::string effective = text;
  std::map<std::string, std::string> overridden;
  for (const std::string& o : overrides) {
    overridden[apply_override(root, o)] = o;
    effective += "\n# --set " + o;
  }
  return read(root, source, effective, std::move(overridden));
}

Workflow parse_workflow_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = io::read_bounded_file(path, io::max_workflow_bytes);
  } catch (const io::FileError& e) {
    throw WorkflowError(std::string(e.what()) + " (the workflow file)");
  }
  return parse_workflow_text(text, path.string(), overrides);
}

std::uint64_t realisation_seed(std::uint64_t seed, std::size_t removed, std::size_t realisation) {
  auto mix = [](std::uint64_t x) {  // SplitMix64 finaliser
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  };
  return mix(mix(mix(seed) ^ removed) ^ realisation);
}

}  // namespace gp
