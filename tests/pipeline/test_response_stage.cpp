#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <filesystem>
#include <numbers>

#include "io/file_errors.hpp"
#include "io/hdf5_file.hpp"
#include "io/response_file.hpp"
#include "run/stage_cache.hpp"
#include "kernels/response/linear_response.hpp"
#include "stages/ensemble_stage.hpp"
#include "stages/response_stage.hpp"

namespace gp {
namespace {

const RelaxedPacking& small_c() {
  static const RelaxedPacking rp = [] {
    PackingSpec spec;
    spec.cells = 5;
    spec.remove = 25;
    spec.seed = 2;
    return make_relaxed_packing(spec, "test");
  }();
  return rp;
}

ResponseSpec small_spec() {
  ResponseSpec spec;
  spec.depths = {2.0, 3.0};
  spec.delta_d = {1e-4, 1e-3, 1e-2};
  spec.methods = {ResponseMethod::linear, ResponseMethod::nonlinear};
  return spec;
}

std::string message_of(const RelaxedPacking& rp, const ResponseSpec& spec) {
  try {
    compute_response(rp, spec, "test");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ResponseStage, RescaledCutsCollapseOverDeltaD) {
  const ResponseResult r = compute_response(small_c(), small_spec(), "test");
  ASSERT_EQ(r.runs.size(), 6u);
  // Documented bound (docs/response.md): the rescaled central cuts of the nonlinear runs agree
  // with the delta_d = 1e-4 run to a relative L2 difference below 20 delta_d (linear response
  // plus an O(delta_d) correction); the linear runs collapse exactly.
  auto rel_diff = [](const Profile1D& a, const Profile1D& b) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < a.value.size(); ++i) {
      if (std::isnan(a.value[i])) continue;
      num += (a.value[i] - b.value[i]) * (a.value[i] - b.value[i]);
      den += b.value[i] * b.value[i];
    }
    return std::sqrt(num / den);
  };
  for (std::size_t k = 0; k < 2; ++k) {
    const Profile1D& reference = r.runs[3].depths[k].cut;  // nonlinear, 1e-4
    for (std::size_t run = 0; run < 6; ++run) {
      const double dd = r.runs[run].delta_d;
      const double bound = r.runs[run].method == ResponseMethod::linear ? 1e-3 : 20 * dd + 1e-3;
      EXPECT_LT(rel_diff(r.runs[run].depths[k].cut, reference), bound) << "run " << run << " depth " << k;
    }
  }
  EXPECT_EQ(r.runs[3].contacts_broken, 0u);
}

TEST(ResponseStage, SharedStateGivesTheBitsOfSeparateCalls) {
  // The stage builds one neighbour list and contact network for the source choice and all its
  // runs; each kernel call building its own must give the same numbers.
  ResponseSpec spec = small_spec();
  spec.delta_d = {1e-4, 1e-3};
  const ResponseResult r = perturb_packing(small_c(), spec, "test");
  ASSERT_EQ(r.runs.size(), 4u);
  const Packing& p = small_c().packing;
  const HookeanContact contact{small_c().spec.k};
  const Source source = inflation_source(p, r.centre, r.sources);
  const LinearResponse lr = linear_response(p, source, contact, spec.cg);
  for (std::size_t k = 0; k < 2; ++k) {
    const double dd = spec.delta_d[k];
    const ResponseRun& linear = r.runs[k];
    for (std::size_t c = 0; c < lr.displacement_rate.size(); ++c)
      ASSERT_EQ(linear.displacement[c], lr.displacement_rate[c] * dd) << c;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int c = 0; c < 6; ++c) ASSERT_EQ(linear.stress[i][c], dd * lr.stress_rate[i][c]) << i;
    const NonlinearResponse nl = nonlinear_response(p, source, dd, contact, spec.fire);
    const ResponseRun& nonlinear = r.runs[2 + k];
    EXPECT_EQ(nonlinear.displacement, nl.displacement);
    for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(nonlinear.stress[i], nl.stress_change[i]) << i;
    EXPECT_EQ(nonlinear.contacts_broken, nl.changes.broken);
    EXPECT_EQ(nonlinear.contacts_made, nl.changes.made);
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The stress stage maps all runs of a packing in one pass (and the depths in parallel), with a
// width listed twice computed once; every run's maps, profiles, backgrounds and side view must
// have the bits of the single-field kernels on that run's stress alone, on any thread count.
TEST(ResponseStage, MapsOfAllRunsAtOnceAreEachRunsOwn) {
  ResponseSpec spec = small_spec();
  spec.profile_width = 0.75;
  spec.coarse_graining = {1.0, 0.75, 0.5};  // the headline width again, not first
  const ResponseResult perturbed = perturb_packing(small_c(), spec, "test");
  std::vector<ResponseResult> mapped;
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    mapped.push_back(perturbed);
    map_response(mapped.back(), small_c(), spec);
  }
  const Packing& p = small_c().packing;
  const MapGrid grid{spec.pixel, perturbed.slab, spec.gaussian_width};
  const std::vector<SignedFace> faces = map_faces(perturbed.source_kind, perturbed.axis);
  ASSERT_EQ(perturbed.runs.size(), 6u);
  for (std::size_t r = 0; r < perturbed.runs.size(); ++r) {
    const ResponseRun& run = mapped[0].runs[r];
    const StressSample s{p.box, p.positions, volume_weights(p.diameters), run.stress, perturbed.origin};
    const auto cut_at = [&](double h, double w) {
      Profile1D c = coarse_grained_cut(s, {h, perturbed.slab, spec.strip, w}, faces);
      rescale(c, h, run.force);
      return c;
    };
    const auto radial_at = [&](double h, double w) {
      Profile1D c = coarse_grained_radial(s, {h, perturbed.slab, spec.strip, w}, faces);
      rescale(c, h, run.force);
      return c;
    };
    ASSERT_EQ(run.depths.size(), spec.depths.size());
    for (std::size_t k = 0; k < spec.depths.size(); ++k) {
      const double h = spec.depths[k];
      const DepthMaps& d = run.depths[k];
      const std::string what = "run " + std::to_string(r) + " depth " + std::to_string(k);
      EXPECT_EQ(d.depth, h);
      for (std::size_t f = 0; f < 6; ++f)
        EXPECT_TRUE(same_bits(d.faces[f].value, face_map(s, all_faces[f], h, grid).value)) << what << " face " << f;
      EXPECT_TRUE(same_bits(d.mean.value, pooled_face_map(s, faces, h, grid).value)) << what << " mean";
      EXPECT_TRUE(same_bits(d.cut.value, cut_at(h, spec.profile_width).value)) << what << " cut";
      EXPECT_TRUE(same_bits(d.radial.value, radial_at(h, spec.profile_width).value)) << what << " radial";
      ASSERT_EQ(d.widths.size(), spec.coarse_graining.size());
      for (std::size_t w = 0; w < d.widths.size(); ++w) {
        EXPECT_EQ(d.widths[w].width, spec.coarse_graining[w]);
        EXPECT_TRUE(same_bits(d.widths[w].cut.value, cut_at(h, spec.coarse_graining[w]).value)) << what << " w " << w;
        EXPECT_TRUE(same_bits(d.widths[w].radial.value, radial_at(h, spec.coarse_graining[w]).value)) << what << " w " << w;
      }
      EXPECT_EQ(d.background, slab_background(s, h, perturbed.slab, faces)) << what;
      const DepthMaps& two = mapped[1].runs[r].depths[k];
      EXPECT_TRUE(same_bits(d.mean.value, two.mean.value)) << what << ": 1 and 2 threads";
      EXPECT_TRUE(same_bits(d.widths[2].radial.value, two.widths[2].radial.value)) << what << ": 1 and 2 threads";
    }
    EXPECT_TRUE(same_bits(run.side.value, pooled_side_view(s, faces, grid).value)) << "run " << r << " side";
    EXPECT_TRUE(same_bits(run.side.value, mapped[1].runs[r].side.value)) << "run " << r << " side, 2 threads";
    EXPECT_EQ(run.linear_difference, mapped[1].runs[r].linear_difference);
  }
}

// Parameter ranges are the parameter table's (test_parameters.cpp); the stage itself refuses a
// packing that is not relaxed to its f_tol.
TEST(ResponseStage, UnrelaxedPackingsAreRejected) {
  RelaxedPacking unrelaxed = small_c();
  unrelaxed.relax.final.max_force = 1e-6;
  EXPECT_NE(message_of(unrelaxed, small_spec()).find("not relaxed"), std::string::npos);
}

TEST(ResponseFile, StoresRunsAndReadsTheSummaryBack) {
  ResponseSpec spec = small_spec();
  spec.methods = {ResponseMethod::linear};
  spec.delta_d = {1e-4};
  const ResponseResult r = compute_response(small_c(), spec, "test");
  const auto path = std::filesystem::temp_directory_path() / ("greenpack-resp-" + std::to_string(::getpid()) + ".h5");
  io::write_response_file(path, r, spec, small_c(), "packing.h5");
  Workflow stored;
  const ResponseResult back = io::read_response_summary(path, &stored);
  // The two parameter records give back the stage key of what was computed (the stage cache's
  // integrity check), and a response of another packing has another key.
  const StageKey key = response_key(packing_key(small_c().spec), spec);
  EXPECT_NO_THROW(require_same_key(path, response_key(packing_key(stored.packing), stored.response), key));
  PackingSpec other = small_c().spec;
  other.seed += 1;
  EXPECT_THROW(require_same_key(path, response_key(packing_key(other), stored.response), key), io::CacheMismatch);
  ASSERT_EQ(back.runs.size(), 1u);
  EXPECT_EQ(back.sources, r.sources);
  EXPECT_EQ(back.centre, r.centre);
  EXPECT_EQ(back.runs[0].method, ResponseMethod::linear);
  EXPECT_EQ(back.runs[0].delta_d, 1e-4);
  EXPECT_EQ(back.runs[0].iterations, r.runs[0].iterations);
  ASSERT_EQ(back.runs[0].depths.size(), 2u);
  EXPECT_EQ(back.runs[0].depths[1].depth, 3.0);
  EXPECT_EQ(back.runs[0].depths[1].mean.nu, r.runs[0].depths[1].mean.nu);
  EXPECT_EQ(back.runs[0].side.first_v, r.runs[0].side.first_v);
  const auto& a = back.runs[0].depths[1].cut.value;
  const auto& b = r.runs[0].depths[1].cut.value;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isnan(b[i])) {
      EXPECT_EQ(a[i], b[i]);
    }
  }
  std::filesystem::remove(path);
}

// Perfect FCC (cells 8, depth along a cube axis): the six faces' pooled true-position cut is
// double in the paper's sense at h = 2 sqrt2 and 3 sqrt2, with x_- = -x_+ (the crystal's mirror
// symmetry, to the CG tolerance), maxima at |x| ~ 0.7-0.9 h (PROTOCOL), heights above the
// background, and the sum rule's 2 sqrt2 F / n through every plane.
TEST(ResponseStage, PerfectCrystalCutsAreDoubleAndSymmetric) {
  PackingSpec packing;
  packing.cells = 8;
  packing.remove = 0;
  const RelaxedPacking rp = make_relaxed_packing(packing, "fcc");
  ResponseSpec spec;
  spec.depths = {2 * std::numbers::sqrt2, 3 * std::numbers::sqrt2};
  spec.delta_d = {1e-4};
  spec.methods = {ResponseMethod::linear};
  spec.cg.rel_tol = 1e-12;
  const ResponseResult r = compute_response(rp, spec, "fcc");
  const ResponseRun& run = r.runs.front();
  for (std::size_t e = 0; e < 3; ++e)
    EXPECT_NEAR(run.sum_rule.delta_T[e], 2 * std::numbers::sqrt2 * run.force / 8, 1e-9 * run.force);
  for (const DepthMaps& d : run.depths) {
    SCOPED_TRACE("h = " + std::to_string(d.depth));
    const CutFeatures f = cut_features(d, d.cut, run.force, Baseline::global);
    ASSERT_EQ(f.shape, "double") << f.note;
    ASSERT_EQ(f.peak_x.size(), 2u);
    EXPECT_NEAR(f.peak_x[0], -f.peak_x[1], 1e-6);
    EXPECT_NEAR(f.peak_height[0], f.peak_height[1], 1e-6 * f.peak_height[1]);
    EXPECT_GT(f.peak_x[1], 0.65 * d.depth);
    EXPECT_LT(f.peak_x[1], 0.95 * d.depth);
    EXPECT_GT(f.baseline, 0);
  }
}

TEST(ResponseFile, ReadsTheParticlesOfOneRun) {
  ResponseSpec spec = small_spec();
  spec.methods = {ResponseMethod::linear};
  spec.delta_d = {1e-4, 1e-3};
  const ResponseResult r = compute_response(small_c(), spec, "test");
  const auto path = std::filesystem::temp_directory_path() / ("greenpack-resp-p-" + std::to_string(::getpid()) + ".h5");
  io::write_response_file(path, r, spec, small_c(), "packing.h5");
  const io::ResponseParticles p = io::read_response_particles(path, "linear", 1e-3);
  EXPECT_EQ(p.source, r.centre);
  EXPECT_EQ(p.slab, r.slab);
  EXPECT_EQ(p.force, r.runs[1].force);
  ASSERT_EQ(p.stress.size(), r.runs[1].stress.size());
  EXPECT_EQ(p.stress, r.runs[1].stress);  // the second run's, not the first's
  EXPECT_NE(p.stress, r.runs[0].stress);
  try {
    io::read_response_particles(path, "nonlinear", 1e-3);
    ADD_FAILURE() << "no error";
  } catch (const io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("no nonlinear run"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace gp
