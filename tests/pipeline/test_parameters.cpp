// The parameter table against its users: every workflow key is read from TOML into the
// structs, keys its stage's cache and lands in its stage's file record; the README table is
// the generated one; ranges, names, tolerances and derived sizes are checked as documented.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "io/hdf5_file.hpp"
#include "io/parameter_record.hpp"
#include "kernels/stress/profiles.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "run/stage_keys.hpp"
#include "workflow/derived_sizes.hpp"
#include "workflow/names.hpp"
#include "workflow/packing_protocol.hpp"
#include "workflow/parameters.hpp"
#include "workflow/workflow.hpp"

namespace gp {
namespace {

const char* base = R"(name = "t"
[packing]
cells = 6
configs = { C2 = 54 }
[perturb]
method = "both"
[stress]
depths = [2.0, 3.0]
)";

// The same with the random protocol, for its own keys (docs/jamming.md: cells and sites removed
// are the FCC protocol's).
std::string random_base() {
  std::string text = base;
  const std::string fcc = "cells = 6\nconfigs = { C2 = 54 }";
  return text.replace(text.find(fcc), fcc.size(), "protocol = \"random\"\nconfigs = { J = 0 }");
}

// For every workflow key, a valid value other than the default, as TOML and as the value the
// reader must produce (written out here, not derived from the table).
struct Other {
  std::string toml;
  ParameterValue value;
};
const std::map<std::string, Other>& other_values() {
  static const std::map<std::string, Other> values = {
      {"name", {"\"other.name-2\"", std::string("other.name-2")}},
      {"accuracy", {"\"reference\"", std::string("reference")}},
      {"packing.cells", {"7", std::int64_t{7}}},
      {"packing.phi", {"0.75", 0.75}},
      {"packing.k", {"2", 2.0}},
      {"packing.law", {"\"hertz\"", std::string("hertz")}},
      {"packing.protocol", {"\"random\"", std::string("random")}},
      {"packing.particles", {"500", std::int64_t{500}}},
      {"packing.dispersity", {"\"bidisperse\"", std::string("bidisperse")}},
      {"packing.configs", {"{ C4 = 100, B = 3 }", std::vector<ConfigSpec>{{"B", 3}, {"C4", 100}}}},
      {"ensemble.realisations", {"3", std::int64_t{3}}},
      {"ensemble.seed", {"9", std::int64_t{9}}},
      {"ensemble.include_nonlinear", {"true", true}},
      {"ensemble.bootstrap", {"200", std::int64_t{200}}},
      {"relax.f_tol", {"1e-14", 1e-14}},
      {"relax.max_steps", {"5000", std::int64_t{5000}}},
      {"relax.skin", {"0.4", 0.4}},
      {"relax.newton_below", {"1e-7", 1e-7}},
      {"relax.lbfgs_below", {"1e-2", 1e-2}},
      {"perturb.delta_d", {"[2e-4, 3e-3]", std::vector<double>{2e-4, 3e-3}}},
      {"packing.file", {"\"p.xyz\"", std::string("p.xyz")}},  // its path keys nothing (its content does)
      {"perturb.source", {"\"point\"", std::string("point")}},
      {"perturb.force", {"[2e-4, 3e-3]", std::vector<double>{2e-4, 3e-3}}},
      {"perturb.axis", {"\"x\"", std::string("x")}},
      {"perturb.method", {"\"linear\"", std::string("linear")}},
      {"perturb.radius", {"1.5", 1.5}},
      {"perturb.cg_tol", {"1e-7", 1e-7}},
      {"perturb.precondition", {"false", false}},
      {"perturb.f_tol", {"1e-11", 1e-11}},
      {"stress.depths", {"[1.5]", std::vector<double>{1.5}}},
      {"stress.pixel", {"0.25", 0.25}},
      {"stress.strip", {"2.0", 2.0}},
      {"stress.slab", {"0.8", 0.8}},
      {"stress.gaussian_width", {"0.3", 0.3}},
      {"stress.profile_width", {"0.6", 0.6}},
      {"stress.coarse_graining", {"[0.6, 0.9]", std::vector<double>{0.6, 0.9}}},
      {"stress.baseline", {"\"none\"", std::string("none")}},
      {"output.figures", {"[\"maps\", \"table\"]", std::vector<std::string>{"maps", "table"}}},
  };
  return values;
}

std::string error_of(const std::vector<std::string>& overrides, const std::string& text = base) {
  try {
    parse_workflow_text(text, "w.toml", overrides);
  } catch (const WorkflowError& e) {
    return e.what();
  }
  return "no error";
}

// A different value of the same type (for the built-in parameters no workflow sets).
ParameterValue changed(const ParameterValue& v) {
  return std::visit(
      [](const auto& x) -> ParameterValue {
        using V = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<V, std::int64_t>)
          return x + 1;
        else if constexpr (std::is_same_v<V, double>)
          return x * 1.5 + 0.01;
        else if constexpr (std::is_same_v<V, bool>)
          return !x;
        else
          return x;
      },
      v);
}

StageKey key_of(Stage stage, const Workflow& w) {
  const StageKey packing = packing_key(w.packing);
  return stage == Stage::packing ? packing : response_key(packing, w.response);
}

}  // namespace

TEST(Parameters, EveryWorkflowKeyIsReadIntoItsField) {
  const Workflow plain = parse_workflow_text(base, "w.toml");
  for (const ParameterSpec& p : parameters()) {
    if (!p.workflow_key) continue;
    const auto other = other_values().find(std::string(p.name));
    ASSERT_NE(other, other_values().end()) << p.name << ": give this test a value for the new key";
    // packing.file reads its file and replaces cells and configs: tests/python/test_workflow_file.py
    // and tests/hostile/packing_file_key.sh read it.
    if (p.name == "packing.file") continue;
    std::vector<std::string> overrides{std::string(p.name) + "=" + other->second.toml};
    // The force sources' keys apply to a force source only (source_key_problem).
    if (!source_key_problem(p.name, SourceKind::inflation).empty()) overrides.push_back("perturb.source=\"point\"");
    // The random protocol's keys apply to it only (workflow/packing_protocol.hpp).
    const bool random = p.name == "packing.protocol" || p.name == "packing.particles" || p.name == "packing.dispersity";
    const Workflow w = parse_workflow_text(random ? random_base() : base, "w.toml", overrides);
    EXPECT_EQ(p.get(w), other->second.value) << p.name;
    EXPECT_NE(p.get(w), p.get(plain)) << p.name << ": the test value is the default";
  }
}

TEST(Parameters, EveryStageParameterKeysItsCacheAndIsRecorded) {
  const Workflow fcc = parse_workflow_text(base, "w.toml");
  const Workflow random = parse_workflow_text(random_base(), "w.toml");
  std::size_t keyed = 0;
  for (const ParameterSpec& p : parameters()) {
    // A protocol's own keys key its packing; the other protocol's keys key nothing (an FCC
    // packing ignores packing.particles).
    const bool random_only = !key_applies_to_protocol(fcc.packing, p.name);
    for (const Workflow* plain_of_other : {&fcc, &random}) {
      if (key_applies_to_protocol(plain_of_other->packing, p.name)) continue;
      Workflow w = *plain_of_other;
      const auto other = other_values().find(std::string(p.name));
      p.set(w, other != other_values().end() ? other->second.value : changed(p.get(w)));
      EXPECT_EQ(key_of(Stage::packing, w).hash, key_of(Stage::packing, *plain_of_other).hash)
          << p.name << " keys a packing of the protocol that ignores it";
    }
    Workflow plain = random_only ? random : fcc;
    Workflow w = plain;
    const auto other = other_values().find(std::string(p.name));
    p.set(w, other != other_values().end() ? other->second.value : changed(p.get(w)));
    ASSERT_NE(p.get(w), p.get(plain)) << p.name;
    if (p.keys_when && !p.keys_when(w)) {
      // A setting of L-BFGS keys nothing while the relaxation does not use L-BFGS; it keys
      // its stage once L-BFGS runs.
      EXPECT_EQ(key_of(Stage::packing, w).hash, key_of(Stage::packing, plain).hash)
          << p.name << " keys a packing whose relaxation does not read it";
      const ParameterSpec& lbfgs_below = *find_parameter("relax.lbfgs_below");
      for (Workflow* x : {&plain, &w}) lbfgs_below.set(*x, std::numeric_limits<double>::infinity());
      ASSERT_TRUE(p.keys_when(w)) << p.name;
    }
    for (Stage stage : {Stage::packing, Stage::response}) {
      const bool determines = p.stage == stage || (p.stage == Stage::packing && stage == Stage::response);
      if (determines)
        EXPECT_NE(key_of(stage, w).hash, key_of(stage, plain).hash) << p.name << " does not key its stage";
      else
        EXPECT_EQ(key_of(stage, w).hash, key_of(stage, plain).hash) << p.name << " keys a stage it does not determine";
    }
    if (p.stage == Stage::none) continue;
    ++keyed;
    bool recorded = false;
    for (const auto& [name, value] : stage_record(p.stage, w)) recorded = recorded || (name == p.attribute && value == p.get(w));
    EXPECT_TRUE(recorded) << p.name;
  }
  EXPECT_GE(keyed, 30u);  // the solver's built-in settings are among them
}

TEST(Parameters, TheLbfgsSettingsKeyOnlyARelaxationThatUsesThem) {
  // FIRE alone, the default, keeps the key it had before L-BFGS existed: no L-BFGS term.
  PackingSpec s;
  EXPECT_EQ(packing_key(s).text.find("lbfgs"), std::string::npos) << packing_key(s).text;
  s.fire.lbfgs_below = std::numeric_limits<double>::infinity();
  const std::string text = packing_key(s).text;
  for (const char* term : {" lbfgs_below=inf", " lbfgs_memory=5", " lbfgs_max_move=", " lbfgs_max_backtracks=30"})
    EXPECT_NE(text.find(term), std::string::npos) << term << " in " << text;
  // The key, its range and the re-relaxation, which follows the relaxation.
  EXPECT_EQ(error_of({"relax.lbfgs_below=inf"}), "no error");
  EXPECT_EQ(parse_workflow_text(base, "w.toml", {"relax.lbfgs_below=inf"}).response.fire.lbfgs_below,
            std::numeric_limits<double>::infinity());
  for (const char* bad : {"relax.lbfgs_below=-1e-3", "relax.lbfgs_below=nan"})
    EXPECT_NE(error_of({bad}).find("relax.lbfgs_below: = "), std::string::npos) << error_of({bad});
}

TEST(Parameters, StageRecordsRoundTripThroughAFile) {
  Workflow w;
  for (const ParameterSpec& p : parameters())
    if (p.stage != Stage::none && p.name != "perturb.method") p.set(w, changed(p.get(w)));
  w.response.delta_d = {1e-3, 2e-3};
  w.response.depths = {1.0, 2.5};
  w.response.methods = {ResponseMethod::nonlinear};
  const auto path = std::filesystem::temp_directory_path() / ("greenpack-record-" + std::to_string(::getpid()) + ".h5");
  io::write_atomically(path, [&](H5::H5File& f) {
    H5::Group a = f.createGroup("/packing"), b = f.createGroup("/response");
    io::write_parameter_record(a, Stage::packing, w);
    io::write_parameter_record(b, Stage::response, w);
  });
  Workflow back;
  {
    const H5::H5File f = io::open_for_reading(path);
    io::read_parameter_record(f.openGroup("packing"), Stage::packing, back, {"cells"});
    io::read_parameter_record(f.openGroup("response"), Stage::response, back, {});
  }
  for (Stage stage : {Stage::packing, Stage::response}) EXPECT_EQ(stage_record(stage, back), stage_record(stage, w));
  // An attribute the format always had is required; one added later may be absent.
  io::write_atomically(path, [&](H5::H5File& f) { f.createGroup("/packing"); });
  const H5::H5File f = io::open_for_reading(path);
  Workflow old;
  EXPECT_NO_THROW(io::read_parameter_record(f.openGroup("packing"), Stage::packing, old, {}));
  EXPECT_EQ(stage_record(Stage::packing, old), stage_record(Stage::packing, Workflow{}));
  EXPECT_THROW(io::read_parameter_record(f.openGroup("packing"), Stage::packing, old, {"phi"}), io::FileError);
  std::filesystem::remove(path);
}

TEST(Parameters, TheReadmeTableIsTheGeneratedOne) {
  std::ifstream in(std::string(GREENPACK_SOURCE_DIR) + "/workflows/README.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const std::string begin = "<!-- parameter table: generated -->\n", end = "<!-- end of parameter table -->";
  const auto a = readme.find(begin), b = readme.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(readme.substr(a + begin.size(), b - a - begin.size()), parameter_table_markdown())
      << "workflows/README.md differs from the parameter table; replace its table by:\n"
      << parameter_table_markdown();
}

TEST(Parameters, RangesHoldAtTheirBounds) {
  EXPECT_EQ(error_of({"packing.phi=0.99"}), "no error");
  EXPECT_NE(error_of({"packing.phi=0.9900000000000001"}).find("--set packing.phi=0.9900000000000001: packing.phi: = 0.9900000000000001 must"),
            std::string::npos);
  EXPECT_NE(error_of({"packing.phi=nan"}).find("packing.phi: = nan must lie in (0, 0.99]"), std::string::npos);
  EXPECT_NE(error_of({"packing.phi=0"}).find("packing.phi"), std::string::npos);
  EXPECT_EQ(error_of({"perturb.delta_d=1e-6"}), "no error");
  EXPECT_NE(error_of({"perturb.delta_d=[1e-4, 9.9e-7]"}).find("perturb.delta_d[1]: = 9.9e-07 must lie in [1e-06, 0.05]"),
            std::string::npos);
  // Depths, radius and configurations against the box: L = (N' pi / (6 phi))^(1/3) with N' = 4 6^3 - 54.
  const double L = std::cbrt((864.0 - 54) * std::numbers::pi / (6 * 0.742));
  std::ostringstream at_half;
  at_half.precision(17);
  at_half << "stress.depths=[" << L / 2 << "]";
  EXPECT_EQ(error_of({at_half.str()}), "no error");
  const std::string beyond = error_of({"stress.depths=[2.0, " + std::to_string(L / 2 + 1e-6) + "]"});
  EXPECT_NE(beyond.find("stress.depths[1]: = "), std::string::npos) << beyond;
  EXPECT_NE(beyond.find("must lie in (0, L/2 = "), std::string::npos) << beyond;
  EXPECT_NE(beyond.find("configuration C2, the smallest box"), std::string::npos) << beyond;
  EXPECT_NE(error_of({"perturb.radius=" + std::to_string(L / 2)}).find("perturb.radius"), std::string::npos);
  EXPECT_EQ(error_of({"perturb.radius=" + std::to_string(L / 2 - 1e-3)}), "no error");
  EXPECT_EQ(error_of({"packing.configs={ C = 863 }"}).find("packing.configs"), std::string::npos);  // the box is another matter
  EXPECT_NE(error_of({"packing.configs={ C = 864 }"}).find("packing.configs.C: = 864 must lie in [0, N = 864)"),
            std::string::npos);
  EXPECT_NE(error_of({"packing.configs={ C = -1 }"}).find("packing.configs.C: = -1 must lie in [0, N)"), std::string::npos);
  EXPECT_NE(error_of({"stress.gaussian_width=" + std::to_string(L / 10 + 1e-6)}).find("L/10 = "), std::string::npos);
  EXPECT_NE(error_of({"stress.slab=" + std::to_string(L + 1e-6)}).find("stress.slab"), std::string::npos);
  EXPECT_NE(error_of({"stress.strip=" + std::to_string(L + 1e-6)}).find("stress.strip"), std::string::npos);
  EXPECT_NE(error_of({"stress.pixel=" + std::to_string(L / 2 + 1e-6)}).find("stress.pixel"), std::string::npos);
  EXPECT_NE(error_of({"ensemble.seed=-1"}).find("ensemble.seed: = -1 must be >= 0"), std::string::npos);
}

TEST(Parameters, ListsMustBeDistinct) {
  EXPECT_NE(error_of({"perturb.delta_d=[1e-4, 1e-3, 1e-4]"}).find("perturb.delta_d[2]: = 0.0001 repeats element [0]"),
            std::string::npos);
  EXPECT_NE(error_of({"stress.depths=[2.0, 2.0]"}).find("stress.depths[1]"), std::string::npos);
  EXPECT_NE(error_of({"output.figures=[\"maps\", \"maps\"]"}).find("output.figures[1]"), std::string::npos);
}

TEST(Parameters, NamesAreASafeSetAndMessagesQuoteAndCut) {
  for (const std::string& ok : {std::string("C2"), std::string("a.b-c_d+e"), std::string(64, 'x')})
    EXPECT_EQ(name_problem(ok), "") << ok;
  for (const std::string& bad : {std::string(), std::string("."), std::string(".."), std::string("a/b"),
                                std::string("a b"), std::string("a\tb"), std::string("a\nb"), std::string("a\0b", 3),
                                std::string(65, 'x'), std::string("C\xc3\xa9")})
    EXPECT_NE(name_problem(bad), "") << bad;
  EXPECT_EQ(quote_text(std::string("a\0b\n\"", 5)), "\"a\\0b\\n\\\"\"");
  const std::string huge(50'000'000, 'n');
  EXPECT_LT(quote_text(huge).size(), 120u);
  EXPECT_NE(quote_text(huge).find("(50000000 bytes)"), std::string::npos);
  // In a workflow: the name and the configuration labels, at parse time, with file:line:column.
  const std::string dots = error_of({}, std::string(base).replace(0, 10, "name = \"..\""));
  EXPECT_EQ(dots.rfind("w.toml:1:8: name: \"..\" is not allowed", 0), 0u) << dots;
  const std::string nul = error_of({}, std::string(base).replace(0, 10, "name = \"a\\u0000b\""));
  EXPECT_NE(nul.find("name: \"a\\0b\" contains \"\\0\""), std::string::npos) << nul;
  const std::string slash = error_of({"packing.configs={ \"a/b\" = 1 }"});
  EXPECT_NE(slash.find("packing.configs.\"a/b\": configuration name \"a/b\" contains \"/\""), std::string::npos) << slash;
  const std::string long_name = error_of({}, std::string(base).replace(0, 10, "name = \"" + std::string(100000, 'n') + "\""));
  EXPECT_LT(long_name.size(), 400u);
}

TEST(Parameters, PackingsOnlyWorkflowsIgnoreTheResponseDefaults) {
  const std::string packings_only = "name = \"t\"\n[packing]\ncells = 6\nconfigs = { FCC = 0, C2 = 54, C12 = 324 }\n";
  EXPECT_EQ(error_of({}, packings_only), "no error");  // the default depth 7.07 exceeds L/2 = 4.2
  EXPECT_NE(error_of({}, packings_only + "[perturb]\n").find("stress.depths[1]: the default [2.82843, 4.24264, 7.07107] does not fit"), std::string::npos);
  // The shipped quick lines of table1.toml and table1-matched-m.toml.
  for (const auto& [file, configs] : {std::pair<std::string, std::string>{"table1", "{ FCC = 0, C2 = 54, C12 = 324 }"},
                                      {"table1-matched-m", "{ FCC = 0, C2 = 11, C12 = 324 }"}})
    EXPECT_NO_THROW(parse_workflow_file(std::string(GREENPACK_SOURCE_DIR) + "/workflows/" + file + ".toml",
                                        {"packing.cells=6", "packing.configs=" + configs}))
        << file;
}

TEST(Parameters, TolerancesMustBeFarBelowTheSourceForce) {
  // k = 1e-6: F = 5e-11 at delta_d = 1e-4, so relax.f_tol = 1e-13 is 2e-3 F.
  const std::string soft = error_of({"packing.k=1e-6"});
  EXPECT_NE(soft.find("relax.f_tol: = 1e-13 must be at most 0.001 F = 5e-14"), std::string::npos) << soft;
  const std::string preset = error_of({"packing.k=1e-6", "relax.f_tol=1e-19"});
  EXPECT_NE(preset.find("perturb.f_tol: = 1e-10 (the default of accuracy = \"default\") must be at most"), std::string::npos)
      << preset;
  EXPECT_EQ(error_of({"packing.k=1e-6", "relax.f_tol=1e-19", "perturb.f_tol=5e-14"}), "no error");  // at the bound
  EXPECT_NE(error_of({"packing.k=1e-6", "relax.f_tol=1e-19", "perturb.f_tol=5.1e-14"}).find("perturb.f_tol"),
            std::string::npos);
  EXPECT_EQ(error_of({"packing.k=1e-6", "relax.f_tol=1e-19", "perturb.method=\"linear\""}), "no error");
  const std::string loose = error_of({"perturb.method=\"nonlinear\"", "perturb.f_tol=1e-4"});
  EXPECT_NE(loose.find("perturb.f_tol: = 0.0001 must be at most 0.001 F = 5e-08"), std::string::npos) << loose;
  // The smallest delta_d sets F.
  EXPECT_NE(error_of({"perturb.delta_d=[1e-2, 1e-6]", "relax.f_tol=1e-9", "perturb.method=\"linear\""})
                .find("relax.f_tol: = 1e-09 must be at most 0.001 F = 5e-10"),
            std::string::npos);
}

TEST(Parameters, TheBoxMustHoldTheMinimumImage) {
  // Coarse-graining widths that fit L/4 = 0.35 of this box, so that the minimum image decides.
  const std::string tiny = error_of({"packing.cells=1", "packing.configs={ C = 0 }", "stress.depths=[0.5]",
                                     "stress.profile_width=0.3", "stress.coarse_graining=[0.3]"});
  EXPECT_NE(tiny.find("packing.cells: = 1 gives configuration C a box of L = "), std::string::npos) << tiny;
}

TEST(Parameters, DerivedSizesMatchTheKernelsAndAreBounded) {
  // The sizes the check predicts are those the map and profile kernels allocate.
  StressSample s;
  s.box.L = 7.3;
  s.positions = {1, 1, 1, 2, 2, 2};
  s.weights = {1, 1};
  s.stress = {SymTensor{1, 1, 1, 0, 0, 0}, SymTensor{1, 1, 1, 0, 0, 0}};
  s.source = {1, 1, 1};
  for (double pixel : {0.5, 0.37, 1.1, 0.05}) {
    const StressMap face = face_map(s, Face::pz, 1.0, {pixel, 1.0, 0.0});
    const StressMap side = side_view(s, {pixel, 1.0, 0.0});
    const MapSizes predicted = map_sizes(pixel, s.box.L);
    EXPECT_EQ(static_cast<double>(face.nu * face.nv), predicted.face_pixels) << pixel;
    EXPECT_EQ(static_cast<double>(side.nu * side.nv), predicted.side_pixels) << pixel;
  }
  const std::string fine = error_of({"stress.pixel=1e-4"});
  EXPECT_NE(fine.find("stress.pixel: = 0.0001 gives face maps of "), std::string::npos) << fine;
  // Memory: cells 16 (L = 22.1), pixel 0.01: per run 21 face maps of 4.9e6 pixels and a side
  // view, 16 B a pixel; 2 runs: 3.4 GB per realisation, so 2 fit in the 8 GiB budget, 3 do not.
  const std::vector<std::string> big = {"packing.cells=16", "packing.configs={ C2 = 1000 }", "stress.pixel=0.01",
                                        "stress.depths=[2.0, 3.0, 4.0]"};
  auto with = [&](std::string realisations) {
    std::vector<std::string> o = big;
    o.push_back("ensemble.realisations=" + realisations);
    return error_of(o);
  };
  EXPECT_EQ(with("2"), "no error");
  EXPECT_NE(with("3").find("above the budget of 8 GiB"), std::string::npos) << with("3");
}

}  // namespace gp
