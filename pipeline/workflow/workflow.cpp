#include "workflow/workflow.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "kernels/core/format.hpp"
#include "kernels/generation/lattice.hpp"
#include "workflow/accuracy.hpp"

namespace gp {
namespace {

// Known figure names; render/figures checks them again when drawing.
const std::set<std::string> known_figures = {"schematic", "maps", "side", "profiles", "peaks", "cw", "boussinesq", "table"};

class Reader {
 public:
  Reader(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::node* at, const std::string& key, const std::string& what) const {
    std::ostringstream s;
    s << source_;
    if (at && at->source().begin.line) s << ":" << at->source().begin.line << ":" << at->source().begin.column;
    s << ": " << key << ": " << what;
    throw WorkflowError(s.str());
  }

  // Rejects keys of `table` not in `allowed`.
  void only(const toml::table& table, const std::string& prefix, std::initializer_list<const char*> allowed) const {
    for (const auto& [k, v] : table) {
      const std::string key(k.str());
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(&v, prefix + key, "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const toml::table* section(const char* name, bool required = false) const {
    const toml::node* n = root_.get(name);
    if (!n) {
      if (required) fail(nullptr, name, "missing section [" + std::string(name) + "]");
      return nullptr;
    }
    if (!n->is_table()) fail(n, name, "must be a table [" + std::string(name) + "]");
    return n->as_table();
  }

  double number(const toml::table* t, const std::string& sec, const char* key, double fallback, double lo, double hi,
                bool open_lo = false) const {
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    return check_number(n, sec + "." + key, lo, hi, open_lo);
  }

  double check_number(const toml::node* n, const std::string& key, double lo, double hi, bool open_lo) const {
    double v;
    if (auto f = n->value_exact<double>())
      v = *f;
    else if (auto i = n->value_exact<std::int64_t>())
      v = static_cast<double>(*i);
    else
      fail(n, key, std::string("must be a number, not a ") + type_name(*n));
    if (!(open_lo ? v > lo : v >= lo) || !(v <= hi))
      fail(n, key, "= " + format_number(v) + " must lie in " + (open_lo ? "(" : "[") + format_number(lo) + ", " +
                       format_number(hi) + "]");
    return v;
  }

  std::int64_t integer(const toml::table* t, const std::string& sec, const char* key, std::int64_t fallback,
                       std::int64_t lo, std::int64_t hi) const {
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    return check_integer(n, sec + "." + key, lo, hi);
  }

  std::int64_t check_integer(const toml::node* n, const std::string& key, std::int64_t lo, std::int64_t hi) const {
    auto i = n->value_exact<std::int64_t>();
    if (!i) fail(n, key, std::string("must be an integer, not a ") + type_name(*n));
    if (*i < lo || *i > hi)
      fail(n, key, "= " + std::to_string(*i) + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return *i;
  }

  std::string string(const toml::table* t, const std::string& sec, const char* key, const std::string& fallback) const {
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    auto s = n->value_exact<std::string>();
    if (!s) fail(n, sec + "." + key, std::string("must be a string, not a ") + type_name(*n));
    return *s;
  }

  bool boolean(const toml::table* t, const std::string& sec, const char* key, bool fallback) const {
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    auto b = n->value_exact<bool>();
    if (!b) fail(n, sec + "." + key, std::string("must be true or false, not a ") + type_name(*n));
    return *b;
  }

  // A number or an array of numbers.
  std::vector<double> numbers(const toml::table* t, const std::string& sec, const char* key,
                              const std::vector<double>& fallback, double lo, double hi, bool open_lo) const {
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    const std::string full = sec + "." + key;
    if (!n->is_array()) return {check_number(n, full, lo, hi, open_lo)};
    std::vector<double> out;
    std::size_t idx = 0;
    for (const toml::node& e : *n->as_array())
      out.push_back(check_number(&e, full + "[" + std::to_string(idx++) + "]", lo, hi, open_lo));
    if (out.empty()) fail(n, full, "must not be empty");
    return out;
  }

  const toml::node* node(const toml::table* t, const char* key) const { return t ? t->get(key) : nullptr; }

 private:
  static const char* type_name(const toml::node& n) {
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

  const toml::table& root_;
  std::string source_;
};

// The FIRE re-relaxation tolerance: perturb.f_tol if set, else the preset's when the nonlinear
// method runs; a linear-only run keeps the packing's f_tol, which the perturb stage then only
// uses to check that the packing is relaxed. It may not be tighter than relax.f_tol, since the
// re-relaxation starts from the packing and the stage refuses one whose residual is above it.
void read_rerelax_tolerance(const Reader& r, Workflow& w, const AccuracyPreset& preset, const toml::table* relax,
                           const toml::table* perturb) {
  const ResponseSpec& rs = w.response;
  const bool nonlinear = std::find(rs.methods.begin(), rs.methods.end(), ResponseMethod::nonlinear) != rs.methods.end();
  const toml::node* explicit_tol = r.node(perturb, "f_tol");
  double& f_tol = w.response.fire.f_tol;
  if (explicit_tol)
    f_tol = r.check_number(explicit_tol, "perturb.f_tol", 0.0, 1.0, true);
  else if (w.respond && nonlinear)
    f_tol = preset.f_tol;
  const double relax_tol = w.packing.fire.f_tol;
  if (f_tol >= relax_tol) return;
  if (explicit_tol)
    r.fail(explicit_tol, "perturb.f_tol", "= " + format_number(f_tol) + " must not be below relax.f_tol = " +
                                              format_number(relax_tol) + " (the re-relaxation starts from the packing)");
  r.fail(r.node(relax, "f_tol"), "relax.f_tol",
         "= " + format_number(relax_tol) + " is looser than the re-relaxation f_tol " + format_number(f_tol) +
             " of accuracy = \"" + w.accuracy + "\"; tighten relax.f_tol or set perturb.f_tol >= " + format_number(relax_tol));
}

Workflow read(const toml::table& root, const std::string& source, const std::string& text) {
  const Reader r(root, source);
  r.only(root, "", {"name", "accuracy", "packing", "ensemble", "relax", "perturb", "stress", "output"});
  Workflow w;
  w.source = source;
  w.text = text;
  const toml::node* name = root.get("name");
  if (!name) r.fail(nullptr, "name", "missing (every workflow needs a name)");
  w.name = r.string(&root, "", "name", "");
  if (w.name.empty() || w.name.find_first_of("/\\ ") != std::string::npos)
    r.fail(name, "name", "must be a non-empty word without '/', '\\' or spaces (it names the output folder)");

  // The preset first: it supplies the fallbacks of the solver keys read below.
  std::string names;
  for (const std::string& n : accuracy_names()) names += (names.empty() ? "\"" : ", \"") + n + "\"";
  const toml::node* accuracy = root.get("accuracy");
  if (accuracy && !accuracy->is_string()) r.fail(accuracy, "accuracy", "must be a string, one of " + names);
  if (accuracy) w.accuracy = *accuracy->value_exact<std::string>();
  const std::optional<AccuracyPreset> preset = accuracy_preset(w.accuracy);
  if (!preset) r.fail(accuracy, "accuracy", "= \"" + w.accuracy + "\" must be one of " + names);

  const toml::table* packing = r.section("packing", true);
  r.only(*packing, "packing.", {"cells", "phi", "k", "law", "configs"});
  PackingSpec& ps = w.packing;
  ps.cells = static_cast<int>(r.integer(packing, "packing", "cells", 16, 1, 128));
  ps.phi = r.number(packing, "packing", "phi", 0.742, 0.0, 0.99, true);
  ps.k = r.number(packing, "packing", "k", 1.0, 0.0, 1e12, true);
  ps.law = r.string(packing, "packing", "law", ps.law);
  try {
    ps.contact_law();
  } catch (const std::invalid_argument& e) {
    r.fail(r.node(packing, "law"), "packing.law", e.what());
  }
  const toml::node* configs = r.node(packing, "configs");
  if (!configs) r.fail(packing, "packing.configs", "missing (e.g. configs = { C2 = 1000 })");
  if (!configs->is_table()) r.fail(configs, "packing.configs", "must be a table of name = sites removed");
  for (const auto& [k, v] : *configs->as_table()) {
    const std::string key = "packing.configs." + std::string(k.str());
    const auto m = r.check_integer(&v, key, 0, static_cast<std::int64_t>(ps.sites()) - 1);
    w.configs.push_back({std::string(k.str()), static_cast<std::size_t>(m)});
  }
  if (w.configs.empty()) r.fail(configs, "packing.configs", "must name at least one configuration");
  std::stable_sort(w.configs.begin(), w.configs.end(),
                   [](const ConfigSpec& a, const ConfigSpec& b) { return a.removed < b.removed; });

  const toml::table* ensemble = r.section("ensemble");
  if (ensemble) r.only(*ensemble, "ensemble.", {"realisations", "seed"});
  w.realisations = static_cast<std::size_t>(r.integer(ensemble, "ensemble", "realisations", 1, 1, 100000));
  w.seed = static_cast<std::uint64_t>(r.integer(ensemble, "ensemble", "seed", 1, 0, INT64_MAX));

  const toml::table* relax = r.section("relax");
  if (relax) r.only(*relax, "relax.", {"f_tol", "max_steps", "skin", "newton_below"});
  ps.fire.f_tol = r.number(relax, "relax", "f_tol", 1e-13, 0.0, 1.0, true);
  ps.fire.max_steps = static_cast<std::size_t>(r.integer(relax, "relax", "max_steps", 1000000, 1, 1000000000));
  ps.fire.skin = r.number(relax, "relax", "skin", preset->skin, 0.0, 1.0, true);
  ps.fire.newton.start_below = r.number(relax, "relax", "newton_below", ps.fire.newton.start_below, 0.0, 1.0);

  ResponseSpec& rs = w.response;
  const toml::table* perturb = r.section("perturb");
  w.respond = perturb != nullptr;
  if (perturb) {
    r.only(*perturb, "perturb.",
           {"source", "delta_d", "force", "axis", "method", "radius", "cg_tol", "precondition", "f_tol"});
    const std::string source = r.string(perturb, "perturb", "source", "inflation");
    const std::string axis = r.string(perturb, "perturb", "axis", "z");
    try {
      rs.source = parse_source_kind(source);
    } catch (const std::invalid_argument& e) {
      r.fail(r.node(perturb, "source"), "perturb.source", e.what());
    }
    try {
      rs.axis = parse_axis(axis);
    } catch (const std::invalid_argument& e) {
      r.fail(r.node(perturb, "axis"), "perturb.axis", e.what());
    }
    // Each kind of source has its own amplitude key: delta_d (and radius) for an inflation,
    // force (and axis) for the force sources.
    const bool inflation = rs.source == SourceKind::inflation;
    for (const char* key : {"delta_d", "radius", "force", "axis"}) {
      const bool inflation_key = std::string(key) == "delta_d" || std::string(key) == "radius";
      if (r.node(perturb, key) && inflation_key != inflation)
        r.fail(r.node(perturb, key), std::string("perturb.") + key,
               std::string("applies to source = ") + (inflation_key ? "\"inflation\"" : "\"point\" or \"dipole\"") +
                   ", not \"" + to_string(rs.source) + "\"");
    }
    rs.delta_d = r.numbers(perturb, "perturb", "delta_d", {1e-4}, 1e-6, 5e-2, false);
    rs.force = r.numbers(perturb, "perturb", "force", {1e-4}, 5e-7, 2.5e-2, false);
    const std::string method = r.string(perturb, "perturb", "method", "linear");
    if (method == "linear")
      rs.methods = {ResponseMethod::linear};
    else if (method == "nonlinear")
      rs.methods = {ResponseMethod::nonlinear};
    else if (method == "both")
      rs.methods = {ResponseMethod::linear, ResponseMethod::nonlinear};
    else
      r.fail(r.node(perturb, "method"), "perturb.method", "= \"" + method + "\" must be \"linear\", \"nonlinear\" or \"both\"");
    rs.radius = r.number(perturb, "perturb", "radius", 0.0, 0.0, 1e9, false);
    rs.cg.rel_tol = r.number(perturb, "perturb", "cg_tol", preset->cg_tol, 0.0, 0.1, true);
    rs.cg.precondition = r.boolean(perturb, "perturb", "precondition", preset->precondition);
  }
  const toml::table* stress = r.section("stress");
  if (stress) r.only(*stress, "stress.", {"depths", "pixel", "strip", "slab", "gaussian_width", "radial_bin"});
  rs.depths = r.numbers(stress, "stress", "depths", rs.depths, 0.0, 1e9, true);
  rs.pixel = r.number(stress, "stress", "pixel", 0.5, 0.0, 1e9, true);
  rs.strip = r.number(stress, "stress", "strip", 1.0, 0.0, 1e9, true);
  rs.slab = r.number(stress, "stress", "slab", 0.0, 0.0, 1e9, false);
  rs.gaussian_width = r.number(stress, "stress", "gaussian_width", 0.0, 0.0, 1e9, false);
  rs.radial_bin = r.number(stress, "stress", "radial_bin", 0.5, 0.0, 1e9, true);
  rs.fire = ps.fire;
  read_rerelax_tolerance(r, w, *preset, relax, perturb);

  // Checks that need the box: depths against L/2 of the smallest box (most sites removed).
  const std::size_t most_removed = w.configs.back().removed;
  const double smallest_L = box_side_for(ps.sites() - most_removed, ps.phi);
  const toml::node* depths = r.node(stress, "depths");
  for (double h : rs.depths)
    if (h > smallest_L / 2)
      r.fail(depths, "stress.depths", "depth " + format_number(h) + " exceeds L/2 = " + format_number(smallest_L / 2) +
                                          " of configuration " + w.configs.back().name);
  if (rs.radius >= smallest_L / 2) r.fail(r.node(perturb, "radius"), "perturb.radius", "must be below L/2");

  const toml::table* output = r.section("output");
  if (output) r.only(*output, "output.", {"figures"});
  if (const toml::node* figs = r.node(output, "figures")) {
    if (!figs->is_array()) r.fail(figs, "output.figures", "must be an array of figure names");
    for (const toml::node& f : *figs->as_array()) {
      auto s = f.value_exact<std::string>();
      if (!s || !known_figures.count(*s)) {
        std::string list;
        for (const auto& k : known_figures) list += (list.empty() ? "" : ", ") + k;
        r.fail(&f, "output.figures", "unknown figure " + (s ? "'" + *s + "'" : std::string("(not a string)")) +
                                         " (known: " + list + ")");
      }
      w.figures.push_back(*s);
    }
  }
  return w;
}

}  // namespace

namespace {

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw WorkflowError(s.str());
  }
}

// Sets root[section][key] (or root[key]) from "section.key=value".
void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw WorkflowError("--set " + assignment + ": expected section.key=value");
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
}

}  // namespace

Workflow parse_workflow_text(const std::string& text, const std::string& source,
                             const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, source);
  std::string effective = text;
  for (const std::string& o : overrides) {
    apply_override(root, o);
    effective += "\n# --set " + o;
  }
  return read(root, source, effective);
}

Workflow parse_workflow_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw WorkflowError(path.string() + ": cannot read the workflow file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_workflow_text(text.str(), path.string(), overrides);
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
