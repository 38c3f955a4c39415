#include <gtest/gtest.h>

#include <fstream>

#include "workflow/accuracy.hpp"
#include "workflow/workflow.hpp"

namespace gp {
namespace {

const char* valid = R"(name = "t"
[packing]
cells = 6
phi = 0.742
configs = { C2 = 54, FCC = 0 }
[ensemble]
realisations = 2
seed = 3
[perturb]
delta_d = [1e-4, 1e-3]
method = "both"
[stress]
depths = [2.0, 3.0]
[output]
figures = ["maps", "profiles"]
)";

// The error message for a workflow that differs from `valid` by one replacement.
std::string error_for(const std::string& from, const std::string& to) {
  std::string text = valid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    parse_workflow_text(text, "w.toml");
  } catch (const WorkflowError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Workflow, ValidFileIsReadCompletely) {
  const Workflow w = parse_workflow_text(valid, "w.toml");
  EXPECT_EQ(w.name, "t");
  EXPECT_EQ(w.packing.cells, 6);
  ASSERT_EQ(w.configs.size(), 2u);
  EXPECT_EQ(w.configs[0].name, "FCC");  // ascending M
  EXPECT_EQ(w.configs[1].removed, 54u);
  EXPECT_EQ(w.realisations, 2u);
  EXPECT_EQ(w.seed, 3u);
  EXPECT_EQ(w.response.delta_d, (std::vector<double>{1e-4, 1e-3}));
  EXPECT_EQ(w.response.methods.size(), 2u);
  EXPECT_EQ(w.response.depths, (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(w.figures, (std::vector<std::string>{"maps", "profiles"}));
  EXPECT_TRUE(w.respond);
}

TEST(Workflow, TheIssueExampleParsesAsWritten) {
  EXPECT_NO_THROW(parse_workflow_file(std::string(GREENPACK_SOURCE_DIR) + "/workflows/c2.toml"));
  EXPECT_NO_THROW(parse_workflow_file(std::string(GREENPACK_SOURCE_DIR) + "/workflows/default.toml"));
  EXPECT_NO_THROW(parse_workflow_file(std::string(GREENPACK_SOURCE_DIR) + "/workflows/quick.toml"));
}

TEST(Workflow, ErrorsNameFileLineAndKey) {
  // Unknown key, with its line.
  EXPECT_EQ(error_for("seed = 3", "sede = 3").rfind("w.toml:8:8: ensemble.sede: unknown key", 0), 0u)
      << error_for("seed = 3", "sede = 3");
  // Wrong type.
  EXPECT_NE(error_for("cells = 6", "cells = \"six\"").find("w.toml:3:9: packing.cells: must be an integer"),
            std::string::npos);
  // Out of range.
  EXPECT_NE(error_for("phi = 0.742", "phi = 1.2").find("w.toml:4:7: packing.phi: = 1.2 must lie in (0, 0.99]"),
            std::string::npos);
  EXPECT_NE(error_for("delta_d = [1e-4, 1e-3]", "delta_d = [1e-4, -1]").find("perturb.delta_d[1]"), std::string::npos);
  EXPECT_NE(error_for("C2 = 54", "C2 = 864").find("packing.configs.C2"), std::string::npos);
  EXPECT_NE(error_for("depths = [2.0, 3.0]", "depths = [2.0, 9.0]").find("stress.depths[1]: = 9 must lie in (0, L/2 = "),
            std::string::npos);
  EXPECT_NE(error_for("method = \"both\"", "method = \"fast\"").find("perturb.method"), std::string::npos);
  EXPECT_NE(error_for("[\"maps\", \"profiles\"]", "[\"mpas\"]").find("output.figures[0]: = \"mpas\" must be one of"),
            std::string::npos);
  EXPECT_NE(error_for("name = \"t\"", "").find("name: missing"), std::string::npos);
  // Malformed TOML.
  EXPECT_EQ(error_for("[stress]", "[stress").rfind("w.toml:12:", 0), 0u) << error_for("[stress]", "[stress");
  try {
    parse_workflow_file("/nonexistent/w.toml");
    ADD_FAILURE();
  } catch (const WorkflowError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/w.toml"), std::string::npos);
  }
}

TEST(Workflow, TheContactLawIsAPackingKey) {
  EXPECT_EQ(parse_workflow_text(valid, "w.toml").packing.law, "hooke");
  EXPECT_EQ(parse_workflow_text(valid, "w.toml", {"packing.law=\"hertz\""}).packing.law, "hertz");
  EXPECT_EQ(error_for("phi = 0.742", "phi = 0.742\nlaw = \"hertzian\""),
            "w.toml:5:7: packing.law: = \"hertzian\" must be one of \"hooke\", \"hertz\"");
  EXPECT_NE(error_for("phi = 0.742", "phi = 0.742\nlaw = 2").find("packing.law: must be a string"), std::string::npos);
}

TEST(Workflow, TheSourceIsAPerturbKey) {
  const Workflow inflation = parse_workflow_text(valid, "w.toml");
  EXPECT_EQ(inflation.response.source, SourceKind::inflation);
  const std::string point = error_for("delta_d = [1e-4, 1e-3]", "source = \"point\"\nforce = [2e-4]\naxis = \"x\"");
  EXPECT_EQ(point, "no error");
  std::string text = valid;
  text.replace(text.find("delta_d = [1e-4, 1e-3]"), 22, "source = \"dipole\"\nforce = [2e-4]\naxis = \"x\"");
  const Workflow dipole = parse_workflow_text(text, "w.toml");
  EXPECT_EQ(dipole.response.source, SourceKind::dipole);
  EXPECT_EQ(dipole.response.force, std::vector<double>{2e-4});
  EXPECT_EQ(dipole.response.axis, 0);
  EXPECT_NE(error_for("delta_d = [1e-4, 1e-3]", "source = \"monopole\"").find("w.toml:10:10: perturb.source: = \"monopole\" must be one of \"inflation\", \"point\", \"dipole\""),
            std::string::npos);
  EXPECT_NE(error_for("delta_d = [1e-4, 1e-3]", "source = \"point\"\naxis = \"w\"").find("perturb.axis"),
            std::string::npos);
  // Each source takes its own amplitude: delta_d with a point force is refused, and force
  // with an inflation.
  EXPECT_NE(error_for("delta_d = [1e-4, 1e-3]", "source = \"point\"\ndelta_d = [1e-4]").find("perturb.delta_d: applies to"),
            std::string::npos);
  EXPECT_NE(error_for("delta_d = [1e-4, 1e-3]", "force = [1e-4]").find("perturb.force: applies to"), std::string::npos);
  EXPECT_NE(error_for("delta_d = [1e-4, 1e-3]", "source = \"point\"\nforce = [1.0]").find("perturb.force"),
            std::string::npos);
}

TEST(Workflow, OverridesReplaceValuesAndAreValidated) {
  const Workflow w = parse_workflow_text(valid, "w.toml", {"packing.cells=8", "ensemble.realisations=1",
                                                           "stress.depths=[2.5]", "relax.f_tol=1e-12"});
  EXPECT_EQ(w.packing.cells, 8);
  EXPECT_EQ(w.realisations, 1u);
  EXPECT_EQ(w.response.depths, std::vector<double>{2.5});
  EXPECT_EQ(w.packing.fire.f_tol, 1e-12);
  EXPECT_NE(w.text.find("# --set packing.cells=8"), std::string::npos);  // recorded with the results
  auto error = [](const std::string& o) {
    try {
      parse_workflow_text(valid, "w.toml", {o});
    } catch (const WorkflowError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("packing.phi=2").find("packing.phi"), std::string::npos);
  EXPECT_NE(error("packing.colour=2").find("unknown key"), std::string::npos);
  EXPECT_NE(error("nonsense").find("expected section.key=value"), std::string::npos);
  EXPECT_NE(error("packing.cells=[").find("--set packing.cells"), std::string::npos);
}

TEST(Workflow, AccuracyPresetSuppliesTheSolverSettings) {
  for (const std::string& name : accuracy_names()) {
    const AccuracyPreset p = *accuracy_preset(name);
    const Workflow w = parse_workflow_text("accuracy = \"" + name + "\"\n" + valid, "w.toml");
    EXPECT_EQ(w.accuracy, name);
    EXPECT_EQ(w.response.cg.rel_tol, p.cg_tol) << name;
    EXPECT_EQ(w.response.cg.precondition, p.precondition) << name;
    EXPECT_EQ(w.response.fire.f_tol, p.f_tol) << name;  // `valid` runs both methods
    EXPECT_EQ(w.packing.fire.skin, p.skin) << name;
    EXPECT_EQ(w.response.fire.skin, p.skin) << name;
    EXPECT_EQ(w.packing.fire.f_tol, 1e-13) << name;  // the packing's tolerance is not the preset's
  }
  // No key: the default preset.
  const Workflow w = parse_workflow_text(valid, "w.toml");
  EXPECT_EQ(w.accuracy, "default");
  EXPECT_EQ(w.response.cg.rel_tol, accuracy_preset("default")->cg_tol);
  EXPECT_EQ(w.response.fire.f_tol, accuracy_preset("default")->f_tol);
  // The presets are ordered: each is at least as tight as the one before.
  const AccuracyPreset fast = *accuracy_preset("fast"), def = *accuracy_preset("default"), ref = *accuracy_preset("reference");
  EXPECT_GE(fast.cg_tol, def.cg_tol);
  EXPECT_GE(def.cg_tol, ref.cg_tol);
  EXPECT_GE(fast.f_tol, def.f_tol);
  EXPECT_GE(def.f_tol, ref.f_tol);
  EXPECT_FALSE(accuracy_preset("quick"));
}

TEST(Workflow, ExplicitKeysWinOverTheAccuracyPreset) {
  const std::string text = "accuracy = \"fast\"\n" + std::string(valid) +
                           "[relax]\nskin = 0.45\n";
  const Workflow w = parse_workflow_text(text, "w.toml",
                                         {"perturb.cg_tol=3e-9", "perturb.precondition=false", "perturb.f_tol=2e-12"});
  EXPECT_EQ(w.response.cg.rel_tol, 3e-9);
  EXPECT_FALSE(w.response.cg.precondition);
  EXPECT_EQ(w.response.fire.f_tol, 2e-12);
  EXPECT_EQ(w.packing.fire.skin, 0.45);
  EXPECT_EQ(w.response.fire.skin, 0.45);
  // --accuracy on the command line is an override of the top-level key: it replaces the file's
  // preset, and the explicit keys still win over it.
  const Workflow o = parse_workflow_text(text, "w.toml", {"accuracy=\"reference\""});
  EXPECT_EQ(o.accuracy, "reference");
  EXPECT_EQ(o.response.cg.rel_tol, accuracy_preset("reference")->cg_tol);
  EXPECT_EQ(o.packing.fire.skin, 0.45);
}

TEST(Workflow, LinearOnlyRunsKeepThePackingToleranceForTheStageCheck) {
  std::string text = valid;
  text.replace(text.find("method = \"both\""), 15, "method = \"linear\"");
  const Workflow w = parse_workflow_text(text, "w.toml", {"relax.f_tol=1e-9"});
  EXPECT_EQ(w.response.fire.f_tol, 1e-9);
}

TEST(Workflow, BadAccuracyValuesAndConflictsNameFileLineAndKey) {
  const std::string bad = error_for("name = \"t\"", "name = \"t\"\naccuracy = \"quick\"");
  EXPECT_EQ(bad.rfind("w.toml:2:12: accuracy: = \"quick\" must be one of \"fast\", \"default\", \"reference\"", 0), 0u)
      << bad;
  EXPECT_NE(error_for("name = \"t\"", "name = \"t\"\naccuracy = 3").find("w.toml:2:12: accuracy: must be a string"),
            std::string::npos);
  // A re-relaxation tolerance below the packing's: explicit, or from the preset.
  const std::string tight = error_for("method = \"both\"", "method = \"both\"\nf_tol = 1e-14");
  EXPECT_NE(tight.find("w.toml:12:9: perturb.f_tol: = 1e-14 must not be below relax.f_tol = 1e-13"), std::string::npos)
      << tight;
  const std::string loose = error_for("[stress]", "[relax]\nf_tol = 1e-6\n[stress]");
  EXPECT_NE(loose.find("w.toml:13:9: relax.f_tol: = 1e-06 is looser than the re-relaxation f_tol"), std::string::npos)
      << loose;
  EXPECT_NE(error_for("method = \"both\"", "method = \"both\"\nf_tol = \"tight\"").find("perturb.f_tol: must be a number"),
            std::string::npos);
}

TEST(Workflow, NewtonHandOverIsAKeyOfTheRelaxation) {
  const Workflow w = parse_workflow_text(std::string(valid) + "[relax]\nnewton_below = 0\n", "w.toml");
  EXPECT_EQ(w.packing.fire.newton.start_below, 0.0);
  EXPECT_EQ(w.response.fire.newton.start_below, 0.0);  // the re-relaxation follows the relaxation
  EXPECT_EQ(parse_workflow_text(valid, "w.toml").packing.fire.newton.start_below, NewtonParams{}.start_below);
  const std::string bad = error_for("[stress]", "[relax]\nnewton_below = -1\n[stress]");
  EXPECT_NE(bad.find("w.toml:13:16: relax.newton_below: = -1 must lie in"), std::string::npos) << bad;
}

TEST(Workflow, RealisationSeedsAreDistinctAndReproducible) {
  EXPECT_EQ(realisation_seed(1, 1000, 3), realisation_seed(1, 1000, 3));
  EXPECT_NE(realisation_seed(1, 1000, 3), realisation_seed(1, 1000, 4));
  EXPECT_NE(realisation_seed(1, 1000, 3), realisation_seed(1, 2000, 3));
  EXPECT_NE(realisation_seed(1, 1000, 3), realisation_seed(2, 1000, 3));
}

}  // namespace gp
