#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/hdf5_file.hpp"
#include "io/results_file.hpp"
#include "synthetic_results.hpp"

namespace gp {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("greenpack-test-" + std::to_string(::getpid()) + "-" + name);
}

// Bit-for-bit equality, so NaN equals NaN and -0 differs from +0: the file must not change a
// single number.
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same(a[i], b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
}
#define EXPECT_SAME(a, b) EXPECT_TRUE(same((a), (b))) << #a << ": " << (a) << " vs " << (b)

void expect_same(const analysis::Estimate& a, const analysis::Estimate& b) {
  EXPECT_SAME(a.mean, b.mean);
  EXPECT_SAME(a.error, b.error);
  EXPECT_EQ(a.n, b.n);
}

void expect_same(const StressMap& a, const StressMap& b, const std::string& what) {
  EXPECT_EQ(a.nu, b.nu) << what;
  EXPECT_EQ(a.nv, b.nv) << what;
  EXPECT_SAME(a.pixel, b.pixel);
  EXPECT_EQ(a.first_u, b.first_u) << what;
  EXPECT_EQ(a.first_v, b.first_v) << what;
  expect_same(a.value, b.value, what + ".value");
  expect_same(a.weight, b.weight, what + ".weight");
}

void expect_same(const MeanMap& a, const MeanMap& b, const std::string& what) {
  expect_same(a.mean, b.mean, what);
  expect_same(a.error, b.error, what + ".error");
}

void expect_same(const analysis::Profile& a, const analysis::Profile& b, const std::string& what) {
  expect_same(a.x, b.x, what + ".x");
  expect_same(a.value, b.value, what + ".value");
  expect_same(a.error, b.error, what + ".error");
}

void expect_same(const std::optional<analysis::CwFit>& a, const std::optional<analysis::CwFit>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_SAME(a->c_prime, b->c_prime);
  EXPECT_SAME(a->omega, b->omega);
  EXPECT_SAME(a->amplitude, b->amplitude);
  EXPECT_SAME(a->c_prime_error, b->c_prime_error);
  EXPECT_SAME(a->omega_error, b->omega_error);
  EXPECT_SAME(a->amplitude_error, b->amplitude_error);
  EXPECT_SAME(a->residual_norm, b->residual_norm);
  EXPECT_EQ(a->samples, b->samples);
  EXPECT_EQ(a->iterations, b->iterations);
  EXPECT_EQ(a->evaluations, b->evaluations);
  EXPECT_EQ(a->converged, b->converged);
  EXPECT_EQ(a->status, b->status);
  expect_same(a->depth_amplitudes, b->depth_amplitudes, "depth_amplitudes");
  expect_same(a->depth_amplitude_errors, b->depth_amplitude_errors, "depth_amplitude_errors");
}

void expect_same(const std::optional<analysis::PowerLawFit>& a, const std::optional<analysis::PowerLawFit>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_SAME(a->prefactor, b->prefactor);
  EXPECT_SAME(a->exponent, b->exponent);
  EXPECT_SAME(a->prefactor_error, b->prefactor_error);
  EXPECT_SAME(a->exponent_error, b->exponent_error);
  EXPECT_SAME(a->residual_norm, b->residual_norm);
  EXPECT_EQ(a->dof, b->dof);
}

void expect_same(const std::optional<analysis::LineFit>& a, const std::optional<analysis::LineFit>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_SAME(a->intercept, b->intercept);
  EXPECT_SAME(a->slope, b->slope);
  EXPECT_SAME(a->intercept_error, b->intercept_error);
  EXPECT_SAME(a->slope_error, b->slope_error);
  EXPECT_SAME(a->residual_norm, b->residual_norm);
  EXPECT_EQ(a->dof, b->dof);
}

void expect_same(const CutFeatures& a, const CutFeatures& b) {
  EXPECT_EQ(a.shape, b.shape);
  expect_same(a.peak_x, b.peak_x, "peak_x");
  expect_same(a.peak_height, b.peak_height, "peak_height");
  expect_same(a.peak_fwhm, b.peak_fwhm, "peak_fwhm");
  EXPECT_SAME(a.width, b.width);
  EXPECT_SAME(a.delta_r_peak, b.delta_r_peak);
  EXPECT_SAME(a.dip_x, b.dip_x);
  EXPECT_SAME(a.dip_height, b.dip_height);
  EXPECT_SAME(a.baseline, b.baseline);
  EXPECT_SAME(a.axis_distance, b.axis_distance);
  EXPECT_EQ(a.note, b.note);
}

void expect_same(const analysis::AmplitudeFit& a, const analysis::AmplitudeFit& b) {
  EXPECT_SAME(a.amplitude, b.amplitude);
  EXPECT_SAME(a.amplitude_error, b.amplitude_error);
  EXPECT_SAME(a.r_squared, b.r_squared);
}

void expect_same(const Intervals& a, const Intervals& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, i] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_SAME(i.lo, b.at(name).lo);
    EXPECT_SAME(i.hi, b.at(name).hi);
    EXPECT_SAME(i.defined, b.at(name).defined);
  }
}

void expect_same(const EnsembleResults& a, const EnsembleResults& b) {
  EXPECT_EQ(a.analysis.settings.baseline, b.analysis.settings.baseline);
  EXPECT_EQ(a.analysis.settings.include_nonlinear, b.analysis.settings.include_nonlinear);
  EXPECT_EQ(a.analysis.settings.bootstrap, b.analysis.settings.bootstrap);
  EXPECT_EQ(a.analysis.settings.seed, b.analysis.settings.seed);
  EXPECT_SAME(a.analysis.profile_width, b.analysis.profile_width);
  expect_same(a.analysis.coarse_graining, b.analysis.coarse_graining, "coarse_graining");
  EXPECT_SAME(a.analysis.peaks.axis_fraction, b.analysis.peaks.axis_fraction);
  EXPECT_SAME(a.analysis.peaks.comparable_fraction, b.analysis.peaks.comparable_fraction);
  EXPECT_SAME(a.analysis.peaks.dip_fraction, b.analysis.peaks.dip_fraction);
  EXPECT_EQ(a.workflow_name, b.workflow_name);
  EXPECT_EQ(a.workflow_text, b.workflow_text);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_SAME(a.phi, b.phi);
  EXPECT_SAME(a.k, b.k);
  ASSERT_EQ(a.configs.size(), b.configs.size());
  for (std::size_t c = 0; c < a.configs.size(); ++c) {
    const ConfigSummary &ca = a.configs[c], &cb = b.configs[c];
    SCOPED_TRACE("config " + ca.name);
    EXPECT_EQ(ca.name, cb.name);
    EXPECT_EQ(ca.removed, cb.removed);
    EXPECT_EQ(ca.realisations_ok, cb.realisations_ok);
    EXPECT_EQ(ca.realisations_failed, cb.realisations_failed);
    expect_same(ca.z, cb.z);
    expect_same(ca.z_nr, cb.z_nr);
    expect_same(ca.f_av, cb.f_av);
    expect_same(ca.rattlers, cb.rattlers);
    expect_same(ca.relax_seconds, cb.relax_seconds);
    EXPECT_EQ(ca.packing_files, cb.packing_files);
    EXPECT_EQ(ca.response_files, cb.response_files);
    ASSERT_EQ(ca.responses.size(), cb.responses.size());
    for (std::size_t i = 0; i < ca.responses.size(); ++i) {
      const ResponseSummary &ra = ca.responses[i], &rb = cb.responses[i];
      SCOPED_TRACE("response " + std::to_string(i));
      EXPECT_EQ(ra.method, rb.method);
      EXPECT_SAME(ra.delta_d, rb.delta_d);
      EXPECT_SAME(ra.force, rb.force);
      EXPECT_EQ(ra.realisations, rb.realisations);
      EXPECT_EQ(ra.realisations_nonlinear, rb.realisations_nonlinear);
      EXPECT_EQ(ra.nonlinear_regime, rb.nonlinear_regime);
      EXPECT_SAME(ra.linear_difference, rb.linear_difference);
      ASSERT_EQ(ra.sum_rule.size(), rb.sum_rule.size());
      for (std::size_t s = 0; s < ra.sum_rule.size(); ++s)
        for (std::size_t e = 0; e < 3; ++e) {
          EXPECT_SAME(ra.sum_rule[s].delta_T[e], rb.sum_rule[s].delta_T[e]);
          EXPECT_SAME(ra.sum_rule[s].delta_W_over_L[e], rb.sum_rule[s].delta_W_over_L[e]);
          EXPECT_SAME(ra.sum_rule[s].max_relative_residual, rb.sum_rule[s].max_relative_residual);
        }
      EXPECT_EQ(ra.cw_global_well_determined, rb.cw_global_well_determined);
      expect_same(ra.cw_global_previous, rb.cw_global_previous);
      expect_same(ra.intervals, rb.intervals);
      ASSERT_EQ(ra.sensitivity.size(), rb.sensitivity.size());
      for (std::size_t s = 0; s < ra.sensitivity.size(); ++s) {
        const FeatureSet &fa = ra.sensitivity[s], &fb = rb.sensitivity[s];
        EXPECT_SAME(fa.width, fb.width);
        EXPECT_EQ(fa.baseline, fb.baseline);
        ASSERT_EQ(fa.depths.size(), fb.depths.size());
        for (std::size_t k = 0; k < fa.depths.size(); ++k) expect_same(fa.depths[k], fb.depths[k]);
        expect_same(fa.cw_global, fb.cw_global);
        expect_same(fa.width_power, fb.width_power);
        expect_same(fa.separation_power, fb.separation_power);
      }
      EXPECT_EQ(ra.contacts_broken, rb.contacts_broken);
      EXPECT_EQ(ra.contacts_made, rb.contacts_made);
      EXPECT_SAME(ra.solver_seconds, rb.solver_seconds);
      EXPECT_SAME(ra.solver_iterations, rb.solver_iterations);
      expect_same(ra.side, rb.side, "side");
      expect_same(ra.cw_global, rb.cw_global);
      expect_same(ra.width_power, rb.width_power);
      expect_same(ra.separation_power, rb.separation_power);
      expect_same(ra.width_line, rb.width_line);
      expect_same(ra.separation_line, rb.separation_line);
      ASSERT_EQ(ra.depths.size(), rb.depths.size());
      for (std::size_t k = 0; k < ra.depths.size(); ++k) {
        const DepthSummary &da = ra.depths[k], &db = rb.depths[k];
        SCOPED_TRACE("depth " + std::to_string(k));
        EXPECT_SAME(da.depth, db.depth);
        expect_same(da.map, db.map, "map");
        expect_same(da.cut, db.cut, "cut");
        expect_same(da.radial, db.radial, "radial");
        expect_same(da.background, db.background);
        expect_same(da.features, db.features);
        EXPECT_EQ(da.realisation_shapes, db.realisation_shapes);
        EXPECT_EQ(da.shape_sensitivity, db.shape_sensitivity);
        expect_same(da.cw, db.cw);
        EXPECT_EQ(da.cw_well_determined, db.cw_well_determined);
        EXPECT_SAME(da.cw_peak_x, db.cw_peak_x);
        EXPECT_SAME(da.measured_peak_x, db.measured_peak_x);
        EXPECT_EQ(da.cw_peaks_missed, db.cw_peaks_missed);
        expect_same(da.boussinesq, db.boussinesq);
        expect_same(da.dilatation, db.dilatation);
        expect_same(da.intervals, db.intervals);
        EXPECT_EQ(da.double_peaked, db.double_peaked);
      }
    }
  }
  ASSERT_EQ(a.table.size(), b.table.size());
  for (std::size_t i = 0; i < a.table.size(); ++i) {
    EXPECT_EQ(a.table[i].config, b.table[i].config);
    EXPECT_EQ(a.table[i].n, b.table[i].n);
    expect_same(a.table[i].z, b.table[i].z);
    expect_same(a.table[i].z_nr, b.table[i].z_nr);
    expect_same(a.table[i].f_av, b.table[i].f_av);
    EXPECT_SAME(a.table[i].paper_z, b.table[i].paper_z);
  }
  EXPECT_EQ(a.stage_seconds, b.stage_seconds);
  EXPECT_EQ(a.failures, b.failures);
}

// The synthetic results plus the awkward cases: an absent per-depth fit, an undetermined cut
// with no peaks and a note, an empty side view, an empty profile, NaN and -0 values, text with
// non-ASCII characters, and a configuration whose name sorts before the others.
EnsembleResults awkward_results() {
  EnsembleResults r = test::synthetic_results();
  r.workflow_text += "# σ h² / F, δd = 1e-4\n";
  ResponseSummary& resp = r.configs[0].responses[1];
  resp.depths[0].cw.reset();
  resp.depths[1].features = CutFeatures{};  // a flagged cut: no shape, no peaks, a note
  resp.depths[1].features.note = "peak analysis: no interior maximum";
  resp.sum_rule.clear();
  resp.sensitivity.pop_back();
  resp.depths[0].intervals.clear();
  resp.side = {};
  resp.depths[2].radial = {};
  resp.depths[2].map.mean.value[3] = -0.0;
  resp.width_line.reset();
  resp.method = "nonlinear";
  ConfigSummary extra = test::synthetic_config("A0", 0, {1.0, 0.2}, {});
  extra.response_files.clear();
  extra.z.error = NAN;
  r.configs.push_back(extra);
  return r;
}

TEST(ResultsFile, RoundTripKeepsEveryField) {
  const EnsembleResults written = awkward_results();
  const auto path = temp_path("results.h5");
  io::write_results_file(path, written);
  const EnsembleResults back = io::read_results_file(path);
  expect_same(written, back);
  ASSERT_EQ(back.configs.size(), 4u);
  EXPECT_EQ(back.configs[3].name, "A0");  // written order, not alphabetical
  EXPECT_TRUE(std::signbit(back.configs[0].responses[1].depths[2].map.mean.value[3]));
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(e.path().string().find(path.string() + ".tmp"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(ResultsFile, EmptyResultsRoundTrip) {
  const auto path = temp_path("empty-results.h5");
  EnsembleResults empty;
  io::write_results_file(path, empty);
  expect_same(empty, io::read_results_file(path));
  std::filesystem::remove(path);
}

void expect_error(const std::filesystem::path& p, const std::vector<std::string>& fragments) {
  try {
    io::read_results_file(p);
    ADD_FAILURE() << "no error for " << p;
  } catch (const io::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' not in: " << what;
  }
}

TEST(ResultsFile, MissingEmptyForeignAndDamagedFilesGiveClearErrors) {
  expect_error(temp_path("no-such-results.h5"), {"no such file"});

  const auto text = temp_path("results.txt");
  std::ofstream(text) << "not hdf5\n";
  expect_error(text, {"not an HDF5 file"});

  const auto empty = temp_path("empty.h5");
  io::write_atomically(empty, [](H5::H5File&) {});
  expect_error(empty, {"no /results group", "not a greenpack results file"});

  const auto foreign = temp_path("foreign.h5");
  io::write_atomically(foreign, [](H5::H5File& f) {
    H5::Group g = f.createGroup("/results");
    io::set_attr(g, "format", std::string("greenpack-packing/1"));
  });
  expect_error(foreign, {":/results", "format is 'greenpack-packing/1'", "greenpack-results/2"});

  // A results file with one item removed names the group and the item.
  const auto damaged = temp_path("damaged.h5");
  io::write_results_file(damaged, test::synthetic_results());
  {
    H5::H5File f(damaged.string(), H5F_ACC_RDWR);
    f.openGroup("/results/configs/C6/response_0/depth_1/cut").unlink("value");
    f.openGroup("/results/configs/C2").removeAttr("removed");
  }
  expect_error(damaged, {"/results/configs/C2", "'removed'"});
  {
    H5::H5File f(damaged.string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/results/configs/C2");
    io::set_attr(g, "removed", std::int64_t{1000});
  }
  expect_error(damaged, {"/results/configs/C6/response_0/depth_1/cut", "missing dataset 'value'"});

  for (const auto& p : {text, empty, foreign, damaged}) std::filesystem::remove(p);
}

TEST(ResultsFile, BadConfigurationNamesAreRefused) {
  const auto path = temp_path("bad-name.h5");
  EnsembleResults r;
  r.configs.push_back(test::synthetic_config("C2/x", 1000, {1.0, 0.2}, {}));
  EXPECT_THROW(io::write_results_file(path, r), io::FileError);
  r.configs[0].name = "C2";
  r.configs.push_back(r.configs[0]);
  EXPECT_THROW(io::write_results_file(path, r), io::FileError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace gp
