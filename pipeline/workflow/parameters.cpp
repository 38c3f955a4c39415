#include "workflow/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "figures/figures.hpp"
#include "kernels/core/format.hpp"
#include "workflow/names.hpp"

namespace gp {
namespace {

using T = ParameterType;
using Kind = ParameterDefault::Kind;
using Scale = Bound::Scale;

// ---- accessors: a path of member pointers from the Workflow to the field -------------------

template <auto First, auto... Rest>
auto& follow(auto& object) {
  if constexpr (sizeof...(Rest) == 0)
    return object.*First;
  else
    return follow<Rest...>(object.*First);
}

template <class F>
ParameterValue to_value(const F& v) {
  if constexpr (std::is_same_v<F, bool> || std::is_same_v<F, double>)
    return v;
  else if constexpr (std::is_integral_v<F>)
    return static_cast<std::int64_t>(v);  // an unsigned 64-bit seed keeps its bits
  else
    return v;
}

template <class F>
F from_value(const ParameterValue& v) {
  if constexpr (std::is_same_v<F, bool> || std::is_same_v<F, double>)
    return std::get<F>(v);
  else if constexpr (std::is_integral_v<F>)
    return static_cast<F>(std::get<std::int64_t>(v));
  else
    return std::get<F>(v);
}

template <auto... Path>
ParameterValue get_field(const Workflow& w) {
  return to_value(follow<Path...>(w));
}

template <auto... Path>
void set_field(Workflow& w, const ParameterValue& v) {
  auto& field = follow<Path...>(w);
  field = from_value<std::remove_cvref_t<decltype(field)>>(v);
}

#define GP_FIELD(...) .get = get_field<__VA_ARGS__>, .set = set_field<__VA_ARGS__>

ParameterValue get_method(const Workflow& w) {
  const auto& m = w.response.methods;
  if (m.size() == 2) return std::string("both");
  return to_string(m.front());
}

void set_method(Workflow& w, const ParameterValue& v) {
  const std::string& m = std::get<std::string>(v);
  if (m == "both")
    w.response.methods = {ResponseMethod::linear, ResponseMethod::nonlinear};
  else
    w.response.methods = {m == "linear" ? ResponseMethod::linear : ResponseMethod::nonlinear};
}

ParameterValue get_source(const Workflow& w) { return to_string(w.response.source); }
void set_source(Workflow& w, const ParameterValue& v) { w.response.source = parse_source_kind(std::get<std::string>(v)); }
ParameterValue get_axis(const Workflow& w) { return axis_name(w.response.axis); }
void set_axis(Workflow& w, const ParameterValue& v) { w.response.axis = parse_axis(std::get<std::string>(v)); }
ParameterValue get_baseline(const Workflow& w) { return to_string(w.analysis.baseline); }
void set_baseline(Workflow& w, const ParameterValue& v) { w.analysis.baseline = *parse_baseline(std::get<std::string>(v)); }

// ---- defaults and bounds -------------------------------------------------------------------

template <auto Member>
ParameterValue preset_value(const AccuracyPreset& p) {
  return to_value(p.*Member);
}

template <auto Member>
ParameterDefault preset() {
  return {Kind::preset, preset_value<Member>, {}};
}
ParameterDefault required() { return {Kind::required, nullptr, {}}; }
ParameterDefault rule(std::string_view text) { return {Kind::rule, nullptr, text}; }

Bound at_least(double v) { return {v, false, Scale::none}; }
Bound above(double v) { return {v, true, Scale::none}; }
Bound at_most(double v) { return {v, false, Scale::none}; }
Bound of_box(double fraction, bool open = false) { return {fraction, open, Scale::box_side}; }
Bound below_sites() { return {1, true, Scale::sites}; }

// The relaxation uses L-BFGS (FireParams::lbfgs_below): its settings key the packing only then.
bool lbfgs_runs(const Workflow& w) { return w.packing.fire.lbfgs_below != 0; }

// ---- the table -----------------------------------------------------------------------------

// A built-in setting (no key, no flag) of the field at Path, its type that of the field.
template <auto... Path>
void add_built_in(std::vector<ParameterSpec>& t, std::string_view name, Stage stage, std::string_view unit = {},
                  bool (*keys_when)(const Workflow&) = nullptr) {
  using Field = std::remove_cvref_t<decltype(follow<Path...>(std::declval<Workflow&>()))>;
  ParameterSpec p;
  p.name = name;
  p.type = std::is_same_v<Field, bool> ? T::boolean : std::is_integral_v<Field> ? T::integer : T::number;
  p.doc = "built in";
  p.stage = stage;
  p.workflow_key = false;
  p.unit = unit;
  p.attribute = name.substr(name.find('.') + 1);
  p.keys_when = keys_when;
  p.get = get_field<Path...>;
  p.set = set_field<Path...>;
  t.push_back(p);
}

// The relaxation's FIRE setting at Path (within FireParams), which the re-relaxation shares.
template <auto... Path>
void add_fire_setting(std::vector<ParameterSpec>& t, std::string_view name, std::string_view unit = {},
                      bool (*keys_when)(const Workflow&) = nullptr) {
  add_built_in<&Workflow::packing, &PackingSpec::fire, Path...>(t, name, Stage::packing, unit, keys_when);
}

std::vector<ParameterSpec> make_table() {
  const std::vector<std::string> figure_list = figures::figure_names();
  std::vector<ParameterSpec> t = {
      {.name = "name", .type = T::word, .fallback = required(),
       .doc = "names the output folder `results/<name>`",
       GP_FIELD(&Workflow::name)},
      {.name = "accuracy", .type = T::choice, .choices = accuracy_names(),
       .doc = "solver preset: the value of every parameter whose default is `preset`",
       .flag = "--accuracy", .commands = respond_command | run_command,
       GP_FIELD(&Workflow::accuracy)},

      {.name = "packing.cells", .type = T::integer, .range = {at_least(1), at_most(128)},
       .doc = "FCC cells a side, N = 4 cells^3 sites",
       .stage = Stage::packing, .flag = "--cells", .commands = packing_command, .attribute = "cells",
       GP_FIELD(&Workflow::packing, &PackingSpec::cells)},
      {.name = "packing.phi", .type = T::number, .range = {above(0), at_most(0.99)},
       .doc = "volume fraction, kept through the defect step",
       .stage = Stage::packing, .flag = "--phi", .commands = packing_command, .attribute = "phi",
       GP_FIELD(&Workflow::packing, &PackingSpec::phi)},
      {.name = "packing.k", .type = T::number, .range = {above(0), at_most(1e12)}, .unit = "force / d",
       .doc = "stiffness prefactor of the contact law (tolerances do not scale with it: set relax.f_tol = 1e-13 k)",
       .stage = Stage::packing, .flag = "--k", .commands = packing_command, .attribute = "k",
       GP_FIELD(&Workflow::packing, &PackingSpec::k)},
      {.name = "packing.law", .type = T::choice, .choices = contact_law_names(),
       .doc = "contact law: `hooke` f = k delta, `hertz` f = k delta^(3/2) (docs/response.md); respond: the "
              "packing's own unless given",
       .stage = Stage::packing, .flag = "--law", .commands = packing_command | respond_command, .attribute = "law",
       GP_FIELD(&Workflow::packing, &PackingSpec::law)},
      {.name = "packing.file", .type = T::path,
       .doc = "the workflow's one packing from a file (greenpack packing, minimal HDF5, LAMMPS data, extended XYZ; "
              "docs/FORMAT.md): one configuration named by the file's stem, one realisation, instead of "
              "`cells`, `phi` and `configs`; relative to the workflow file",
       GP_FIELD(&Workflow::packing_file)},
      {.name = "packing.protocol", .type = T::choice, .choices = {"fcc-vacancies", "random"},
       .doc = "how packings are made: an FCC crystal with sites removed, or random positions quenched (docs/jamming.md)",
       .stage = Stage::packing, .flag = "--protocol", .commands = packing_command, .attribute = "protocol",
       GP_FIELD(&Workflow::packing, &PackingSpec::protocol)},
      {.name = "packing.particles", .type = T::integer, .range = {at_least(2), at_most(1e7)},
       .doc = "random protocol: particles N (bidisperse: even)",
       .stage = Stage::packing, .flag = "--particles", .commands = packing_command, .attribute = "particles",
       GP_FIELD(&Workflow::packing, &PackingSpec::particles)},
      {.name = "packing.dispersity", .type = T::choice, .choices = {"mono", "bidisperse"},
       .doc = "random protocol: diameters all 1, or 1 and 1.4 in equal numbers",
       .stage = Stage::packing, .flag = "--dispersity", .commands = packing_command, .attribute = "dispersity",
       GP_FIELD(&Workflow::packing, &PackingSpec::dispersity)},
      {.name = "packing.configs", .type = T::word_table, .fallback = required(),
       .range = {at_least(0), below_sites()},
       .doc = "configurations: name = sites removed M (FCC = 0); run in ascending M; absent with `file`",
       GP_FIELD(&Workflow::configs)},
      {.name = "packing.remove", .type = T::integer, .range = {at_least(0), below_sites()},
       .doc = "sites removed at random (M); a workflow sets it per configuration",
       .stage = Stage::packing, .workflow_key = false, .flag = "--remove", .commands = packing_command,
       .attribute = "removed", GP_FIELD(&Workflow::packing, &PackingSpec::remove)},
      {.name = "packing.seed", .type = T::integer, .range = {at_least(0), {}},
       .doc = "seed of the removed sites; a workflow derives it per realisation from ensemble.seed",
       .stage = Stage::packing, .workflow_key = false, .flag = "--seed", .commands = packing_command,
       .attribute = "seed", GP_FIELD(&Workflow::packing, &PackingSpec::seed)},

      {.name = "ensemble.realisations", .type = T::integer, .range = {at_least(1), at_most(100000)},
       .doc = "realisations per configuration",
       GP_FIELD(&Workflow::realisations)},
      {.name = "ensemble.seed", .type = T::integer, .range = {at_least(0), {}},
       .doc = "workflow seed; realisation r of a configuration with M removed uses SplitMix64(seed, M, r)",
       GP_FIELD(&Workflow::seed)},
      {.name = "ensemble.include_nonlinear", .type = T::boolean,
       .doc = "let responses outside the linear regime into the ensemble's means and verdicts",
       GP_FIELD(&Workflow::analysis, &AnalysisSettings::include_nonlinear)},
      {.name = "ensemble.bootstrap", .type = T::integer, .range = {at_least(0), at_most(1000000)},
       .doc = "bootstrap resamples of the realisations for the intervals (0: none); seeded by ensemble.seed",
       GP_FIELD(&Workflow::analysis, &AnalysisSettings::bootstrap)},

      {.name = "relax.f_tol", .type = T::number, .range = {above(0), at_most(1)}, .unit = "k d",
       .doc = "FIRE tolerance on max_i |F_i|; at most 1e-3 F when a response is computed",
       .stage = Stage::packing, .flag = "--f-tol", .commands = packing_command, .attribute = "f_tol",
       GP_FIELD(&Workflow::packing, &PackingSpec::fire, &FireParams::f_tol)},
      {.name = "relax.max_steps", .type = T::integer, .range = {at_least(1), at_most(1e9)},
       .doc = "FIRE step limit (relax and re-relaxation)",
       .stage = Stage::packing, .flag = "--max-steps", .commands = packing_command, .attribute = "max_steps",
       GP_FIELD(&Workflow::packing, &PackingSpec::fire, &FireParams::max_steps)},
      {.name = "relax.skin", .type = T::number, .fallback = preset<&AccuracyPreset::skin>(),
       .range = {above(0), at_most(1)}, .unit = "d",
       .doc = "neighbour-list skin (relax and response)",
       .stage = Stage::packing, .flag = "--skin", .commands = packing_command, .attribute = "skin",
       GP_FIELD(&Workflow::packing, &PackingSpec::fire, &FireParams::skin)},
      {.name = "relax.newton_below", .type = T::number, .range = {at_least(0), at_most(1)}, .unit = "k d",
       .doc = "FIRE hands over to Newton steps once max_i |F_i| falls below this (0: FIRE alone); "
              "relax and re-relaxation",
       .stage = Stage::packing, .flag = "--newton-below", .commands = packing_command,
       .attribute = "newton_below",
       GP_FIELD(&Workflow::packing, &PackingSpec::fire, &FireParams::newton, &NewtonParams::start_below)},
      {.name = "relax.lbfgs_below", .type = T::number, .range = {at_least(0), {}}, .unit = "k d",
       .doc = "L-BFGS instead of FIRE once max_i |F_i| falls below this (0: FIRE alone; inf: from the start); "
              "fewer force evaluations, other minima (docs/benchmarks.md); relax and re-relaxation",
       .stage = Stage::packing, .flag = "--lbfgs-below", .commands = packing_command,
       .attribute = "lbfgs_below", .keys_when = lbfgs_runs,
       GP_FIELD(&Workflow::packing, &PackingSpec::fire, &FireParams::lbfgs_below)},

      {.name = "perturb.source", .type = T::choice, .choices = {"inflation", "point", "dipole"},
       .doc = "what perturbs the packing: an inflation, a balanced point force or a force dipole (docs/response.md)",
       .stage = Stage::response, .flag = "--source", .commands = respond_command, .attribute = "source_kind",
       .get = get_source, .set = set_source},
      {.name = "perturb.delta_d", .type = T::numbers, .range = {at_least(1e-6), at_most(5e-2)}, .unit = "d",
       .doc = "inflation source: inflations, distinct",
       .stage = Stage::response, .flag = "--delta-d", .commands = respond_command, .attribute = "delta_d",
       GP_FIELD(&Workflow::response, &ResponseSpec::delta_d)},
      {.name = "perturb.force", .type = T::numbers, .range = {at_least(5e-7), at_most(2.5e-2)}, .unit = "k d",
       .doc = "point and dipole sources: forces F, distinct",
       .stage = Stage::response, .flag = "--force", .commands = respond_command, .attribute = "force",
       GP_FIELD(&Workflow::response, &ResponseSpec::force)},
      {.name = "perturb.axis", .type = T::choice, .choices = {"x", "y", "z"},
       .doc = "point and dipole sources: the direction of the force",
       .stage = Stage::response, .flag = "--axis", .commands = respond_command, .attribute = "axis",
       .get = get_axis, .set = set_axis},
      {.name = "perturb.method", .type = T::choice, .choices = {"linear", "nonlinear", "both"},
       .doc = "exact linear solve, the paper's FIRE re-relaxation, or both",
       .stage = Stage::response, .flag = "--method", .commands = respond_command, .attribute = "method",
       .get = get_method, .set = set_method},
      {.name = "perturb.radius", .type = T::number, .range = {at_least(0), of_box(0.5, true)}, .unit = "d",
       .doc = "inflation source: 0 the central particle; else also every particle within this distance of it",
       .stage = Stage::response, .flag = "--radius", .commands = respond_command, .attribute = "radius",
       GP_FIELD(&Workflow::response, &ResponseSpec::radius)},
      {.name = "perturb.cg_tol", .type = T::number, .fallback = preset<&AccuracyPreset::cg_tol>(),
       .range = {above(0), at_most(0.1)},
       .doc = "relative residual of the linear solve",
       .stage = Stage::response, .flag = "--cg-tol", .commands = respond_command, .attribute = "cg_rel_tol",
       GP_FIELD(&Workflow::response, &ResponseSpec::cg, &CgParams::rel_tol)},
      {.name = "perturb.precondition", .type = T::boolean, .fallback = preset<&AccuracyPreset::precondition>(),
       .doc = "block-Jacobi preconditioning of CG",
       .stage = Stage::response, .flag = "--no-precondition", .commands = respond_command,
       .attribute = "precondition",
       GP_FIELD(&Workflow::response, &ResponseSpec::cg, &CgParams::precondition)},
      {.name = "perturb.f_tol", .type = T::number,
       .fallback = rule("preset (nonlinear), else relax.f_tol"), .range = {above(0), at_most(1)}, .unit = "k d",
       .doc = "FIRE tolerance of the nonlinear re-relaxation: in [relax.f_tol, 1e-3 F]",
       .stage = Stage::response, .flag = "--f-tol", .commands = respond_command, .attribute = "f_tol",
       GP_FIELD(&Workflow::response, &ResponseSpec::fire, &FireParams::f_tol)},

      {.name = "stress.depths", .type = T::numbers, .range = {above(0), of_box(0.5)}, .unit = "d",
       .doc = "map depths h, distinct; checked against the smallest box",
       .stage = Stage::response, .flag = "--depths", .commands = respond_command, .attribute = "depths",
       GP_FIELD(&Workflow::response, &ResponseSpec::depths)},
      {.name = "stress.pixel", .type = T::number, .range = {above(0), of_box(0.5)}, .unit = "d",
       .doc = "map pixel",
       .stage = Stage::response, .flag = "--pixel", .commands = respond_command, .attribute = "pixel",
       GP_FIELD(&Workflow::response, &ResponseSpec::pixel)},
      {.name = "stress.strip", .type = T::number, .range = {above(0), of_box(1)}, .unit = "d",
       .doc = "central-cut strip width",
       .stage = Stage::response, .flag = "--strip", .commands = respond_command, .attribute = "strip",
       GP_FIELD(&Workflow::response, &ResponseSpec::strip)},
      {.name = "stress.slab", .type = T::number, .range = {at_least(0), of_box(1)}, .unit = "d",
       .doc = "slab thickness; 0: a/2 for lattices (M <= N/4), 1 d otherwise",
       .stage = Stage::response, .flag = "--slab", .commands = respond_command, .attribute = "slab_setting",
       GP_FIELD(&Workflow::response, &ResponseSpec::slab)},
      {.name = "stress.gaussian_width", .type = T::number,
       .range = {at_least(0), of_box(0.5 / gaussian_reach)}, .unit = "d",
       .doc = "Gaussian coarse-graining width (truncated at 5 widths); 0: plain binning",
       .stage = Stage::response, .flag = "--gaussian", .commands = respond_command, .attribute = "gaussian_width",
       GP_FIELD(&Workflow::response, &ResponseSpec::gaussian_width)},
      {.name = "stress.profile_width", .type = T::number, .range = {above(0), of_box(0.25)}, .unit = "d",
       .doc = "Gaussian coarse-graining width of the true-position profiles (docs/analysis.md)",
       .stage = Stage::response, .flag = "--profile-width", .commands = respond_command,
       .attribute = "profile_width",
       GP_FIELD(&Workflow::response, &ResponseSpec::profile_width)},
      {.name = "stress.coarse_graining", .type = T::numbers, .range = {above(0), of_box(0.25)}, .unit = "d",
       .doc = "coarse-graining widths every feature is also computed at, distinct (the spread)",
       .stage = Stage::response, .flag = "--coarse-graining", .commands = respond_command,
       .attribute = "coarse_graining",
       GP_FIELD(&Workflow::response, &ResponseSpec::coarse_graining)},
      {.name = "stress.baseline", .type = T::choice, .choices = baseline_names(),
       .doc = "global: widths, dips and shapes above the finite-box background; none: from zero",
       .flag = "--baseline", .commands = respond_command | run_command,
       .get = get_baseline, .set = set_baseline},

      {.name = "output.figures", .type = T::choices, .choices = figure_list,
       .doc = "figures drawn after the run (default: none)",
       GP_FIELD(&Workflow::figures)},
  };
  // Solver settings that no workflow sets but that determine a stage's result: they key its
  // cache and are recorded in its files, so a change of a built-in value is never mistaken
  // for a cached result. Named like the keys of their section; the attribute is the key.
  using F = FireParams;
  using N = NewtonParams;
  add_fire_setting<&F::dt_start>(t, "relax.dt_start", "sqrt(m / k)");
  add_fire_setting<&F::dt_max>(t, "relax.dt_max", "sqrt(m / k)");
  add_fire_setting<&F::dt_min>(t, "relax.dt_min", "sqrt(m / k)");
  add_fire_setting<&F::n_delay>(t, "relax.n_delay");
  add_fire_setting<&F::f_inc>(t, "relax.f_inc");
  add_fire_setting<&F::f_dec>(t, "relax.f_dec");
  add_fire_setting<&F::alpha_start>(t, "relax.alpha_start");
  add_fire_setting<&F::f_alpha>(t, "relax.f_alpha");
  add_fire_setting<&F::max_uphill>(t, "relax.max_uphill");
  add_fire_setting<&F::initial_delay>(t, "relax.initial_delay");
  add_fire_setting<&F::half_step_back>(t, "relax.half_step_back");
  add_fire_setting<&F::newton, &N::min_cg_tol>(t, "relax.newton_min_cg_tol");
  add_fire_setting<&F::newton, &N::min_decrease>(t, "relax.newton_min_decrease");
  add_fire_setting<&F::newton, &N::max_steps>(t, "relax.newton_max_steps");
  add_fire_setting<&F::lbfgs, &LbfgsParams::memory>(t, "relax.lbfgs_memory", {}, lbfgs_runs);
  add_fire_setting<&F::lbfgs, &LbfgsParams::max_move>(t, "relax.lbfgs_max_move", "d", lbfgs_runs);
  add_fire_setting<&F::lbfgs, &LbfgsParams::max_backtracks>(t, "relax.lbfgs_max_backtracks", {}, lbfgs_runs);
  add_built_in<&Workflow::response, &ResponseSpec::cg, &CgParams::max_iterations>(t, "perturb.cg_max_iterations",
                                                                                  Stage::response);
  return t;
}

#undef GP_FIELD

// ---- text ----------------------------------------------------------------------------------

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

template <class Item, class Format>
std::string join(const std::vector<Item>& items, Format format, const char* open, const char* close) {
  std::string out = open;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + format(items[i]);
  return out + close;
}

std::string text_of(const ParameterValue& value, bool exact) {
  auto number = [exact](double v) { return exact ? hex(v) : format_number(v); };
  return std::visit(
      [&](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::int64_t>)
          return std::to_string(v);
        else if constexpr (std::is_same_v<V, double>)
          return number(v);
        else if constexpr (std::is_same_v<V, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<V, std::string>)
          return exact ? "\"" + v + "\"" : quote_text(v);
        else if constexpr (std::is_same_v<V, std::vector<double>>)
          return join(v, number, "[", "]");
        else if constexpr (std::is_same_v<V, std::vector<std::string>>)
          return join(v, [](const std::string& s) { return quote_text(s); }, "[", "]");
        else
          return join(v, [](const ConfigSpec& c) { return c.name + " = " + std::to_string(c.removed); }, "{ ", " }");
      },
      value);
}

std::string bound_text(const Bound& b, const BoxContext* box) {
  if (b.scale == Scale::none) return format_number(b.value);
  if (b.scale == Scale::sites) {
    std::string s = "N";
    if (box && box->sites) s += " = " + std::to_string(*box->sites);
    return s;
  }
  std::string s = "L";
  if (b.value != 1) {
    const double inverse = 1 / b.value;
    s = inverse == std::round(inverse) ? "L/" + format_number(inverse) : format_number(b.value) + " L";
  }
  if (box && box->L) s += " = " + format_number(b.value * *box->L);
  return s;
}

std::string range_text(const Range& r, const BoxContext* box) {
  if (r.lo && r.hi)
    return std::string(r.lo->open ? "(" : "[") + bound_text(*r.lo, box) + ", " + bound_text(*r.hi, box) +
           (r.hi->open ? ")" : "]");
  if (r.lo) return std::string(r.lo->open ? "> " : ">= ") + bound_text(*r.lo, box);
  if (r.hi) return std::string(r.hi->open ? "< " : "<= ") + bound_text(*r.hi, box);
  return "";
}

std::string choices_text(const std::vector<std::string>& choices) {
  std::string out;
  for (const std::string& c : choices) out += (out.empty() ? "" : ", ") + quote_text(c);
  return out;
}

// A bound's value in the context, or nullopt when the context lacks its scale.
std::optional<double> bound_value(const Bound& b, const BoxContext& box) {
  switch (b.scale) {
    case Scale::none: return b.value;
    case Scale::box_side: return box.L ? std::optional<double>(b.value * *box.L) : std::nullopt;
    case Scale::sites: return box.sites ? std::optional<double>(b.value * static_cast<double>(*box.sites)) : std::nullopt;
  }
  return std::nullopt;
}

// Empty if x lies in the range, else "= x must lie in ...". NaN never does.
std::string number_problem(const Range& r, double x, const std::string& shown, const BoxContext& box) {
  bool ok = !std::isnan(x);
  if (r.lo)
    if (const auto lo = bound_value(*r.lo, box)) ok = ok && (r.lo->open ? x > *lo : x >= *lo);
  if (r.hi)
    if (const auto hi = bound_value(*r.hi, box)) ok = ok && (r.hi->open ? x < *hi : x <= *hi);
  if (ok) return "";
  std::string s = "= " + shown + " must " + (r.lo && r.hi ? "lie in " : "be ") + range_text(r, &box);
  bool scaled = (r.lo && r.lo->scale == Scale::box_side) || (r.hi && r.hi->scale == Scale::box_side);
  if (scaled && !box.L_of.empty()) s += " (" + box.L_of + ")";
  return s;
}

template <class Item>
std::optional<RangeProblem> duplicate_problem(const std::vector<Item>& items) {
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (items[i] == items[j])
        return RangeProblem{"[" + std::to_string(i) + "]", "= " + text_of(ParameterValue(items[i]), false) +
                                                               " repeats element [" + std::to_string(j) +
                                                               "] (values must be distinct)"};
  return std::nullopt;
}

std::string choice_problem(const ParameterSpec& p, const std::string& s) {
  if (std::find(p.choices.begin(), p.choices.end(), s) != p.choices.end()) return "";
  return "= " + quote_text(s) + " must be one of " + choices_text(p.choices);
}

}  // namespace

std::string_view ParameterSpec::section() const {
  const auto dot = name.find('.');
  return dot == std::string_view::npos ? std::string_view() : name.substr(0, dot);
}

std::string_view ParameterSpec::key() const {
  const auto dot = name.find('.');
  return dot == std::string_view::npos ? name : name.substr(dot + 1);
}

const std::vector<ParameterSpec>& parameters() {
  static const std::vector<ParameterSpec> table = make_table();
  return table;
}

const std::vector<std::pair<std::string_view, std::string_view>>& parameter_sections() {
  static const std::vector<std::pair<std::string_view, std::string_view>> sections = {
      {"packing", "(required)"}, {"ensemble", ""}, {"relax", ""},
      {"perturb", "(absent: packings only; [stress] then has no effect)"}, {"stress", ""}, {"output", ""}};
  return sections;
}

const ParameterSpec* find_parameter(std::string_view name) {
  for (const ParameterSpec& p : parameters())
    if (p.name == name) return &p;
  return nullptr;
}

std::optional<RangeProblem> range_problem(const ParameterSpec& p, const ParameterValue& value, const BoxContext& box) {
  auto problem = [](std::string element, std::string what) -> std::optional<RangeProblem> {
    if (what.empty()) return std::nullopt;
    return RangeProblem{std::move(element), std::move(what)};
  };
  switch (p.type) {
    case T::integer: {
      const auto v = std::get<std::int64_t>(value);
      return problem("", number_problem(p.range, static_cast<double>(v), std::to_string(v), box));
    }
    case T::number: {
      const double v = std::get<double>(value);
      return problem("", number_problem(p.range, v, shortest_number(v), box));
    }
    case T::boolean: return std::nullopt;
    case T::choice: return problem("", choice_problem(p, std::get<std::string>(value)));
    case T::word: {
      const std::string what = name_problem(std::get<std::string>(value));
      return problem("", what.empty() ? "" : what);
    }
    case T::path: return std::nullopt;  // the file itself is checked when it is read
    case T::numbers: {
      const auto& v = std::get<std::vector<double>>(value);
      if (v.empty()) return problem("", "must not be empty");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (auto q = problem("[" + std::to_string(i) + "]", number_problem(p.range, v[i], shortest_number(v[i]), box)))
          return q;
      return duplicate_problem(v);
    }
    case T::choices: {
      const auto& v = std::get<std::vector<std::string>>(value);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (auto q = problem("[" + std::to_string(i) + "]", choice_problem(p, v[i]))) return q;
      return duplicate_problem(v);
    }
    case T::word_table: {
      const auto& v = std::get<std::vector<ConfigSpec>>(value);
      if (v.empty()) return problem("", "must name at least one configuration");
      for (const ConfigSpec& c : v) {
        const std::string what = name_problem(c.name);
        if (!what.empty()) return problem("", "configuration name " + what);
        const std::string element = c.name.size() <= max_name_length ? "." + c.name : "";
        if (auto q = problem(element, number_problem(p.range, static_cast<double>(c.removed),
                                                     std::to_string(c.removed), box)))
          return q;
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string range_text(const ParameterSpec& p) { return range_text(p.range, nullptr); }

std::string Origin::text(const std::string& problem, const std::string& element) const {
  return (location.empty() ? "" : location + ": ") + name + element + ": " + problem;
}

void Origin::fail(const std::string& problem, const std::string& element) const {
  throw WorkflowError(text(problem, element));
}

void check_range(const ParameterSpec& p, const ParameterValue& value, const BoxContext& box, const Origin& origin) {
  if (const auto q = range_problem(p, value, box)) origin.fail(q->problem, q->element);
}

void check_stage_parameters(Stage stage, const Workflow& w, const BoxContext& box) {
  for (const ParameterSpec& p : parameters())
    if (p.stage == stage && (p.workflow_key || !p.flag.empty())) check_range(p, p.get(w), box, {"", std::string(p.name)});
}

ParameterValue default_value(const ParameterSpec& p, const AccuracyPreset& preset) {
  switch (p.fallback.kind) {
    case Kind::field: return p.get(Workflow{});
    case Kind::preset: return p.fallback.from_preset(preset);
    case Kind::required:
    case Kind::rule: break;
  }
  throw std::logic_error(std::string(p.name) + " has no default value");
}

std::optional<ParameterValue> parse_parameter_text(const ParameterSpec& p, std::string_view text, std::string& problem) {
  auto parse_number = [&](std::string_view s) -> std::optional<double> {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) {
      problem = quote_text(s) + " is not a number";
      return std::nullopt;
    }
    return v;
  };
  switch (p.type) {
    case T::integer: {
      std::int64_t v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
        problem = quote_text(text) + " is not an integer";
        return std::nullopt;
      }
      return v;
    }
    case T::number:
      if (auto v = parse_number(text)) return *v;
      return std::nullopt;
    case T::boolean:
      if (text == "true") return true;
      if (text == "false") return false;
      problem = quote_text(text) + " is not true or false";
      return std::nullopt;
    case T::choice:
    case T::word:
    case T::path: return std::string(text);
    case T::numbers: {
      std::vector<double> out;
      std::size_t start = 0;
      while (true) {
        const auto comma = text.find(',', start);
        const auto item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        const auto v = parse_number(item);
        if (!v) return std::nullopt;
        out.push_back(*v);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
      }
      return out;
    }
    case T::choices:
    case T::word_table: break;
  }
  problem = "cannot be given as a flag";
  return std::nullopt;
}

std::string canonical_text(const ParameterValue& value) { return text_of(value, true); }
std::string display_text(const ParameterValue& value) { return text_of(value, false); }

std::vector<std::pair<std::string_view, ParameterValue>> stage_record(Stage stage, const Workflow& w) {
  std::vector<std::pair<std::string_view, ParameterValue>> out;
  for (const ParameterSpec& p : parameters())
    if (p.stage == stage) out.emplace_back(p.attribute, p.get(w));
  return out;
}

std::string parameter_table_markdown() {
  auto escaped = [](std::string_view text) {  // a | would end the table cell
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  auto code_list = [](const std::vector<std::string>& choices) {
    std::string out;
    for (const std::string& c : choices) out += (out.empty() ? "`\"" : ", `\"") + c + "\"`";
    return out;
  };
  auto type_text = [&](const ParameterSpec& p) -> std::string {
    switch (p.type) {
      case T::integer: return "integer";
      case T::number: return "number";
      case T::boolean: return "boolean";
      case T::choice: return code_list(p.choices);
      case T::numbers: return "number or array";
      case T::choices: return "array of " + code_list(p.choices);
      case T::word: return "name";
      case T::path: return "file path";
      case T::word_table: return "table of name = integer";
    }
    return "";
  };
  auto default_text = [](const ParameterSpec& p) -> std::string {
    switch (p.fallback.kind) {
      case Kind::field: {
        const ParameterValue v = p.get(Workflow{});
        if (const auto* list = std::get_if<std::vector<std::string>>(&v); list && list->empty()) return "none";
        return "`" + display_text(v) + "`";
      }
      case Kind::preset: return "preset";
      case Kind::required: return "required";
      case Kind::rule: return std::string(p.fallback.rule);
    }
    return "";
  };
  std::ostringstream s;
  s << "| key | type | default | range | unit | flag | meaning |\n|---|---|---|---|---|---|---|\n";
  std::string_view section = "-";
  for (const ParameterSpec& p : parameters()) {
    if (!p.workflow_key) continue;
    if (p.section() != section) {
      section = p.section();
      for (const auto& [name, note] : parameter_sections())
        if (name == section)
          s << "| **[" << name << "]**" << (note.empty() ? "" : " ") << note << " | | | | | | |\n";
    }
    std::string flag;
    if (!p.flag.empty()) {
      flag = "`" + std::string(p.flag) + "` (";
      std::string commands;
      if (p.commands & packing_command) commands += "packing";
      if (p.commands & respond_command) commands += std::string(commands.empty() ? "" : ", ") + "respond";
      if (p.commands & run_command) commands += std::string(commands.empty() ? "" : ", ") + "run";
      flag += commands + ")";
    }
    s << "| `" << p.key() << "` | " << type_text(p) << " | " << default_text(p) << " | " << range_text(p)
      << " | " << p.unit << " | " << flag << " | " << escaped(p.doc) << " |\n";
  }
  return s.str();
}

std::string source_key_problem(std::string_view key, SourceKind source) {
  const bool for_inflation = key == "perturb.delta_d" || key == "perturb.radius";
  const bool for_forces = key == "perturb.force" || key == "perturb.axis";
  if ((source == SourceKind::inflation && !for_forces) || (source != SourceKind::inflation && !for_inflation)) return "";
  return std::string("applies to perturb.source = ") + (for_inflation ? "\"inflation\"" : "\"point\" or \"dipole\"") +
         ", not \"" + to_string(source) + "\"";
}

}  // namespace gp
