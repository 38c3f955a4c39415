#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "kernels/generation/lattice.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

using Field = std::function<SymTensor(const Vec3& r)>;  // r: minimum-image separation from the source

// An FCC crystal of `cells` cells with the field evaluated at every site, source at the site
// nearest the box centre.
StressSample fcc_sample(int cells, const Field& field) {
  const Packing p = make_fcc({cells, 0.742});
  StressSample s;
  s.box = p.box;
  s.positions = p.positions;
  s.weights = volume_weights(p.diameters);
  const Vec3 centre{p.box.L / 2, p.box.L / 2, p.box.L / 2};
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = norm(p.box.separation(centre, load3(p.positions, i)));
    if (d < best) best = d, s.source = load3(p.positions, i);
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    s.stress.push_back(field(p.box.separation(s.source, load3(p.positions, i))));
  return s;
}

// sigma_ab = r_a r_b f(r) + delta_ab [g(r) + (sum_c r_c^4 - r_a^4) m(r)]: invariant under
// every signed permutation of the axes (the cubic group O_h), but not isotropic.
SymTensor cubic_field(const Vec3& r) {
  const double r2 = dot(r, r);
  const double f = std::exp(-r2 / 8), g = 1 / (1 + r2), m = std::exp(-r2 / 20);
  const double x4 = std::pow(r.x, 4), y4 = std::pow(r.y, 4), z4 = std::pow(r.z, 4);
  return {r.x * r.x * f + g + (y4 + z4) * m,
          r.y * r.y * f + g + (x4 + z4) * m,
          r.z * r.z * f + g + (x4 + y4) * m,
          r.x * r.y * f,
          r.x * r.z * f,
          r.y * r.z * f};
}

// sigma_aa = F(r_{a+1}, r_{a+2}, r_a) with F even, F(p) = G(p) + G(-p), G an off-centre bump:
// invariant under inversion and the 3-fold rotation about (111) only, not under any mirror.
// It pins the frame convention: with unsigned axes on the minus faces the maps would differ.
// G has compact support inside |r_a| < L/2: F is not even in single components, and the sign
// of a minimum image at exactly L/2 is round-off.
SymTensor chiral_field(const Vec3& r) {
  const auto G = [](double u, double v, double h) {
    const double s = ((u - 1.0) * (u - 1.0) + (v - 0.5) * (v - 0.5) + (h - 2.5) * (h - 2.5)) / (1.5 * 1.5);
    return s < 1 ? (1 - s) * (1 - s) : 0.0;
  };
  const auto F = [&](double u, double v, double h) { return G(u, v, h) + G(-u, -v, -h); };
  return {F(r.y, r.z, r.x), F(r.z, r.x, r.y), F(r.x, r.y, r.z), 0, 0, 0};
}

// Two maps agree: same grid, same empty pixels, values equal to round-off and weights b = n a
// (n maps pooled into b).
void expect_same_map(const StressMap& a, const StressMap& b, const std::string& what, double n = 1) {
  ASSERT_EQ(a.nu, b.nu) << what;
  ASSERT_EQ(a.nv, b.nv) << what;
  ASSERT_EQ(a.first_u, b.first_u) << what;
  ASSERT_EQ(a.first_v, b.first_v) << what;
  double scale = 0;
  for (double v : a.value)
    if (!std::isnan(v)) scale = std::max(scale, std::abs(v));
  for (std::size_t k = 0; k < a.value.size(); ++k) {
    ASSERT_EQ(std::isnan(a.value[k]), std::isnan(b.value[k])) << what << " pixel " << k;
    if (!std::isnan(a.value[k])) {
      EXPECT_NEAR(a.value[k], b.value[k], 1e-12 * scale) << what << " pixel " << k;
    }
    EXPECT_NEAR(n * a.weight[k], b.weight[k], 1e-12 * b.weight[k]) << what << " pixel " << k;
  }
}

double max_difference(const StressMap& a, const StressMap& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.value.size(); ++k)
    if (!std::isnan(a.value[k]) && !std::isnan(b.value[k]))
      d = std::max(d, std::abs(a.value[k] - b.value[k]));
  return d;
}

std::size_t filled(const StressMap& m) {
  std::size_t n = 0;
  for (double v : m.value) n += !std::isnan(v);
  return n;
}

// Value and weight of the pixel centred at (ku p, kv p).
double value_at(const StressMap& m, std::ptrdiff_t ku, std::ptrdiff_t kv) {
  return m.value[static_cast<std::size_t>(kv - m.first_v) * m.nu + static_cast<std::size_t>(ku - m.first_u)];
}
double weight_at(const StressMap& m, std::ptrdiff_t ku, std::ptrdiff_t kv) {
  return m.weight[static_cast<std::size_t>(kv - m.first_v) * m.nu + static_cast<std::size_t>(ku - m.first_u)];
}

void expect_six_faces_agree(const StressSample& s, double depth, const MapGrid& grid) {
  const StressMap ref = face_map(s, Face::pz, depth, grid);
  ASSERT_GT(filled(ref), 20u);  // a map with content, not a trivially equal empty one
  for (Face f : all_faces)
    expect_same_map(ref, face_map(s, f, depth, grid), "face " + std::to_string(static_cast<int>(f)));
  expect_same_map(ref, six_face_mean(s, depth, grid), "six-face mean", 6);
}

TEST(StressMaps, SixFacesOfACubicFieldOnFccCoincide) {
  const StressSample s = fcc_sample(6, cubic_field);
  const double a = s.box.L / 6;
  // Depth 2a (a paper depth) and L/2, where the slab sits on the periodic boundary and the
  // layer's sign of the minimum image is decided by round-off.
  for (double depth : {2 * a, s.box.L / 2}) {
    expect_six_faces_agree(s, depth, {0.5, a / 2, 0.0});
    expect_six_faces_agree(s, depth, {0.5, a / 2, 0.6});  // Gaussian coarse-graining
  }
}

TEST(StressMaps, FrameConventionIsInversionOfTheCyclicFrames) {
  const StressSample s = fcc_sample(6, chiral_field);
  const double a = s.box.L / 6;
  expect_six_faces_agree(s, 2 * a, {0.5, a / 2, 0.0});
}

TEST(StressMaps, FieldWithoutCubicSymmetryGivesDifferentFaces) {
  // sigma = (1 + x/2) I: the +z map grows along u = x, the -z map along -u, the +x map is flat.
  const StressSample s = fcc_sample(6, [](const Vec3& r) {
    const double v = 1 + r.x / 2;
    return SymTensor{v, v, v, 0, 0, 0};
  });
  const double a = s.box.L / 6;
  const MapGrid grid{0.5, a / 2, 0.0};
  const StressMap pz = face_map(s, Face::pz, 2 * a, grid);
  EXPECT_GT(max_difference(pz, face_map(s, Face::mz, 2 * a, grid)), 1.0);
  EXPECT_GT(max_difference(pz, face_map(s, Face::px, 2 * a, grid)), 1.0);
}

TEST(StressMaps, TwelveSideViewsOfACubicFieldOnFccCoincide) {
  const StressSample s = fcc_sample(6, cubic_field);
  const double a = s.box.L / 6;
  for (double w : {0.0, 0.6}) {
    const MapGrid grid{0.5, a / 2, w};
    const StressMap ref = side_view(s, Face::pz, SideAxis::u, grid);
    ASSERT_GT(filled(ref), 20u);
    for (Face f : all_faces)
      for (SideAxis h : {SideAxis::u, SideAxis::v})
        expect_same_map(ref, side_view(s, f, h, grid),
                        "side view of face " + std::to_string(static_cast<int>(f)));
    expect_same_map(ref, side_view(s, grid), "pooled side view", 12);
  }
}

// A hand-built sample in a box of side 10 with the source near the upper x edge.
struct HandSample {
  StressSample s;
  HandSample() {
    s.box.L = 10;
    s.source = {9, 5, 5};
  }
  // Particle at source + offset (wrapped into the box), weight w, sigma_zz = szz.
  void add(const Vec3& offset, double w, SymTensor stress) {
    const Vec3 x = s.box.wrap(s.source + offset);
    s.positions.insert(s.positions.end(), {x.x, x.y, x.z});
    s.weights.push_back(w);
    s.stress.push_back(stress);
  }
};

TEST(StressMaps, BinningGivesHandComputedWeightedMeans) {
  HandSample h;
  h.add({0.2, 0.3, 2.1}, 1.0, {100, 200, 3, 7, 8, 9});  // pixel (0, 0); only zz counts
  h.add({-0.4, 0.1, 1.7}, 2.0, {0, 0, 6, 0, 0, 0});     // pixel (0, 0)
  h.add({1.2, -2.3, 2.4}, 0.5, {0, 0, -1, 0, 0, 0});    // x wraps through the box edge; pixel (1, -2)
  h.add({0.0, 0.0, 2.6}, 1.0, {0, 0, 50, 0, 0, 0});     // 0.6 above the plane: outside the slab
  h.add({0.0, 0.0, 1.45}, 1.0, {0, 0, 50, 0, 0, 0});    // 0.55 below: outside
  h.add({4.8, 0.0, 2.0}, 1.0, {0, 0, 4, 0, 0, 0});      // u = 4.8: pixel 5 and, as image -5.2, pixel -5
  const StressMap m = face_map(h.s, Face::pz, 2.0, {1.0, 1.0, 0.0});
  // K = floor(10 / 2 + 1/2) = 5: centres -5..5, edges at -5.5 and 5.5.
  EXPECT_EQ(m.nu, 11u);
  EXPECT_EQ(m.nv, 11u);
  EXPECT_EQ(m.first_u, -5);
  EXPECT_DOUBLE_EQ(m.u_min(), -5.5);
  EXPECT_DOUBLE_EQ(m.v_max(), 5.5);
  EXPECT_NEAR(value_at(m, 0, 0), (1 * 3.0 + 2 * 6.0) / 3, 1e-15);
  EXPECT_DOUBLE_EQ(weight_at(m, 0, 0), 3.0);
  EXPECT_NEAR(value_at(m, 1, -2), -1.0, 1e-15);
  EXPECT_DOUBLE_EQ(weight_at(m, 1, -2), 0.5);
  EXPECT_NEAR(value_at(m, 5, 0), 4.0, 1e-15);
  EXPECT_NEAR(value_at(m, -5, 0), 4.0, 1e-15);
  EXPECT_EQ(filled(m), 4u);  // nothing else, in particular not the two outside the slab
}

TEST(StressMaps, MinimumImageCarriesTheSlabAcrossTheBoundary) {
  // Source at x = 9, h = 2: the +x plane sits at x = 11 = 1 (mod 10). A particle at
  // x_s - L + h + 0.1 = 1.1 is 2.1 ahead of the source through the boundary.
  HandSample h;
  h.add({-10 + 2.1, 0.3, -0.2}, 1.0, {7, 0, 0, 0, 0, 0});
  const MapGrid grid{1.0, 1.0, 0.0};
  const StressMap px = face_map(h.s, Face::px, 2.0, grid);
  EXPECT_EQ(filled(px), 1u);
  EXPECT_NEAR(value_at(px, 0, 0), 7.0, 1e-15);  // +x frame: (u, v) = (y, z) = (0.3, -0.2)
  EXPECT_EQ(filled(face_map(h.s, Face::mx, 2.0, grid)), 0u);
}

TEST(StressMaps, EachFaceFrameMapsItsParticleToTheSamePixel) {
  // In the frame of face s*n the particle at source + s (u e_{n+1} + v e_{n+2} + h e_n) has
  // in-plane coordinates (u, v) = (1, 2).
  const double u = 1, v = 2, depth = 3;
  const Vec3 offsets[6] = {{depth, u, v},    {-depth, -u, -v}, {v, depth, u},
                           {-v, -depth, -u}, {u, v, depth},    {-u, -v, -depth}};
  for (int f = 0; f < 6; ++f) {
    HandSample h;
    h.add(offsets[f], 1.0, {1, 2, 3, 0, 0, 0});
    const StressMap m = face_map(h.s, all_faces[f], depth, {1.0, 1.0, 0.0});
    EXPECT_EQ(filled(m), 1u) << "face " << f;
    EXPECT_NEAR(value_at(m, 1, 2), 1.0 + f / 2, 1e-15) << "face " << f;  // sigma_xx, yy, zz
  }
}

TEST(StressMaps, SideViewSelectsTheSlabAndBinsDepthFromTheSource) {
  HandSample h;
  h.add({1.2, 0.3, 2.1}, 1.0, {0, 0, 5, 0, 0, 0});    // column 1, row 2
  h.add({1.2, 0.7, 2.1}, 1.0, {0, 0, 9, 0, 0, 0});    // |v| = 0.7: outside the slab
  h.add({-2.0, 0.0, -0.3}, 1.0, {0, 0, 2, 0, 0, 0});  // row 0 holds depths [-1/2, 1/2)
  h.add({0.0, 0.0, -1.0}, 1.0, {0, 0, 9, 0, 0, 0});   // behind the source: no row
  const StressMap m = side_view(h.s, Face::pz, SideAxis::u, {1.0, 1.0, 0.0});
  EXPECT_EQ(m.first_v, 0);
  EXPECT_EQ(m.nv, 6u);  // rows 0..5
  EXPECT_EQ(m.nu, 11u);
  EXPECT_NEAR(value_at(m, 1, 2), 5.0, 1e-15);
  EXPECT_NEAR(value_at(m, -2, 0), 2.0, 1e-15);
  EXPECT_EQ(filled(m), 2u);
  // Horizontal = v instead: the slab is now |u| < 1/2, which only the one behind the source passes.
  EXPECT_EQ(filled(side_view(h.s, Face::pz, SideAxis::v, {1.0, 1.0, 0.0})), 0u);
}

TEST(StressMaps, GaussianOfOneParticleCarriesItsValueAndItsWeight) {
  HandSample h;
  h.add({0.3, -0.2, 2.0}, 0.8, {0, 0, 1.7, 0, 0, 0});
  const double w = 0.7, p = 0.25;
  const StressMap m = face_map(h.s, Face::pz, 2.0, {p, 1.0, w});
  double total = 0;
  for (std::size_t j = 0; j < m.nv; ++j)
    for (std::size_t i = 0; i < m.nu; ++i) {
      const std::size_t k = j * m.nu + i;
      const double r = std::hypot(m.u_centre(i) - 0.3, m.v_centre(j) + 0.2);
      if (r < gaussian_reach * w - 1e-9) {
        EXPECT_NEAR(m.value[k], 1.7, 1e-14);
      } else if (r > gaussian_reach * w + 1e-9) {
        EXPECT_TRUE(std::isnan(m.value[k]));
      }
      total += m.weight[k];
    }
  // The sampled 2D Gaussian sums to 1 up to the truncation loss e^{-reach^2/2} = 3.7e-6, give
  // or take the pixels along the cut-off circle (the sampling error of the untruncated
  // Gaussian, ~e^{-2 pi^2 w^2 / p^2}, is negligible).
  EXPECT_LE(total, 0.8 * (1 + 1e-12));
  EXPECT_GE(total, 0.8 * (1 - 4 * std::exp(-gaussian_reach * gaussian_reach / 2)));
}

TEST(StressMaps, GaussianMixesNeighboursAsTheFormulaSaysThroughTheBoundary) {
  // Pixel (0, 5) at (u, v) = (0, 5 p) = (0, 5) with p = 1; particle B at v = -4.6 reaches it
  // through the periodic image v = 5.4.
  HandSample h;
  h.add({0.2, 4.1, 2.0}, 1.0, {0, 0, 2, 0, 0, 0});
  h.add({-0.3, -4.6, 2.0}, 3.0, {0, 0, -1, 0, 0, 0});
  const double w = 0.9;
  const StressMap m = face_map(h.s, Face::pz, 2.0, {1.0, 1.0, w});
  const double ga = std::exp(-(0.2 * 0.2 + 0.9 * 0.9) / (2 * w * w));
  const double gb = std::exp(-(0.3 * 0.3 + 0.4 * 0.4) / (2 * w * w));
  EXPECT_NEAR(value_at(m, 0, 5), (1 * ga * 2 + 3 * gb * -1) / (1 * ga + 3 * gb), 1e-14);
  EXPECT_NEAR(weight_at(m, 0, 5), (1 * ga + 3 * gb) / (2 * std::numbers::pi * w * w), 1e-14);
  // v = -5 p is the same place as v = 5 p: the outermost rows agree.
  EXPECT_NEAR(value_at(m, 0, -5), value_at(m, 0, 5), 1e-14);
}

TEST(StressMaps, UniformFieldStaysUniform) {
  // Random-looking weights and off-axis components; sigma_zz = 2.5 everywhere.
  StressSample s = fcc_sample(5, [](const Vec3& r) { return SymTensor{r.x, r.y, 2.5, r.z, 1, 2}; });
  for (std::size_t i = 0; i < s.weights.size(); ++i)
    s.weights[i] *= 1 + 0.5 * std::sin(1.3 * static_cast<double>(i));
  for (double w : {0.0, 0.5}) {
    const StressMap m = face_map(s, Face::pz, 1.0, {0.3, 1.0, w});
    ASSERT_GT(filled(m), 20u);
    for (double v : m.value)
      if (!std::isnan(v)) {
        EXPECT_NEAR(v, 2.5, 1e-14);
      }
  }
}

// An odd field, sigma_zz = z (relative to the source): the +z face at depth h reads h, the
// -z face -h, and the pool of the two with the -z face's sign -1 (a point force's map_faces)
// reads h again; with +1 (a dipole's) the two cancel. The six-face pool is the signed pool
// of six_faces, to the bit.
TEST(StressMaps, SignedPoolingFoldsAnOddField) {
  const StressSample s = fcc_sample(6, [](const Vec3& r) { return SymTensor{0, 0, r.z, 0, 0, 0}; });
  const double a = s.box.L / 6, h = 2 * a;
  const MapGrid grid{0.5, a / 2, 0.0};
  const SignedFace odd[2] = {{Face::pz, 1.0}, {Face::mz, -1.0}}, even[2] = {{Face::pz, 1.0}, {Face::mz, 1.0}};
  const StressMap folded = pooled_face_map(s, odd, h, grid), cancelled = pooled_face_map(s, even, h, grid);
  std::size_t filled = 0;
  for (std::size_t k = 0; k < folded.value.size(); ++k) {
    if (std::isnan(folded.value[k])) continue;
    ++filled;
    EXPECT_NEAR(folded.value[k], h, 1e-12) << k;
    EXPECT_NEAR(cancelled.value[k], 0.0, 1e-12) << k;
  }
  EXPECT_GT(filled, folded.value.size() / 4);
  const StressMap six = six_face_mean(s, h, grid), pooled = pooled_face_map(s, six_faces, h, grid);
  EXPECT_EQ(std::memcmp(six.value.data(), pooled.value.data(), six.value.size() * sizeof(double)), 0);
  // The side view: the -z face's depths are -z, so the odd pool reads the depth in every row
  // but the rows that reach the layer at L/2, where the field z is not periodic (its sign
  // there is the minimum image's round-off).
  const StressMap side = pooled_side_view(s, odd, grid);
  for (std::size_t j = 0; j < side.nv; ++j) {
    if (std::abs(side.v_centre(j)) + side.pixel / 2 > s.box.L / 2 - a / 4) continue;
    for (std::size_t i = 0; i < side.nu; ++i) {
      const double v = side.value[j * side.nu + i];
      if (!std::isnan(v)) {
        EXPECT_NEAR(v, side.v_centre(j), side.pixel / 2 + 1e-12) << i << "," << j;
      }
    }
  }
}

// The per-particle slabs are the particles the maps bin, in the maps' frames: checked against a
// selection written out here from the docs/protocol.md's definitions, and by binning the listed
// particles again into the map's pixels.
TEST(StressMaps, SlabParticlesAreWhatTheMapsBin) {
  const StressSample s = fcc_sample(4, chiral_field);
  const double L = s.box.L, depth = 2.8, slab = 0.7;
  const std::vector<SlabParticle> face = face_slab(s, Face::mz, depth, slab);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < s.weights.size(); ++i) {
    const Vec3 r = s.box.separation(s.source, load3(s.positions, i));
    double off = -r.z - depth;
    off -= L * std::floor(off / L + 0.5);
    if (std::abs(off) < slab / 2) {
      ASSERT_LT(expected, face.size());
      const SlabParticle& q = face[expected++];
      EXPECT_EQ(q.index, i);
      EXPECT_DOUBLE_EQ(q.u, -r.x);  // the -z frame: (u, v) = -(x, y)
      EXPECT_DOUBLE_EQ(q.v, -r.y);
      EXPECT_NEAR(q.offset, off, 1e-12);
      EXPECT_EQ(q.sigma, s.stress[i][2]);
    }
  }
  EXPECT_EQ(face.size(), expected);
  ASSERT_GT(expected, 10u);

  // Re-binned (plain binning, equal weights on a lattice): the face map's pixel means.
  const MapGrid grid{0.5, slab, 0.0};
  const StressMap m = face_map(s, Face::mz, depth, grid);
  std::vector<double> sum(m.value.size(), 0.0), count(m.value.size(), 0.0);
  for (const SlabParticle& q : face) {
    const auto i = static_cast<std::ptrdiff_t>(std::floor(q.u / grid.pixel + 0.5)) - m.first_u;
    const auto j = static_cast<std::ptrdiff_t>(std::floor(q.v / grid.pixel + 0.5)) - m.first_v;
    const std::size_t k = static_cast<std::size_t>(j) * m.nu + static_cast<std::size_t>(i);
    sum[k] += q.sigma;
    count[k] += 1;
  }
  for (std::size_t k = 0; k < m.value.size(); ++k) {
    if (count[k] == 0) continue;
    EXPECT_NEAR(m.value[k], sum[k] / count[k], 1e-12) << "pixel " << k;
  }

  const std::vector<SlabParticle> side = side_slab(s, Face::pz, SideAxis::u, slab);
  std::size_t side_expected = 0;
  for (std::size_t i = 0; i < s.weights.size(); ++i) {
    const Vec3 r = s.box.separation(s.source, load3(s.positions, i));
    if (std::abs(r.y) < slab / 2) {
      ASSERT_LT(side_expected, side.size());
      const SlabParticle& q = side[side_expected++];
      EXPECT_EQ(q.index, i);
      EXPECT_DOUBLE_EQ(q.u, r.x);
      EXPECT_DOUBLE_EQ(q.v, r.z);  // the depth of the +z face
      EXPECT_DOUBLE_EQ(q.offset, r.y);
    }
  }
  EXPECT_EQ(side.size(), side_expected);
  EXPECT_NE(test::invalid_argument_message([&] { face_slab(s, Face::pz, depth, 0.0); }).find("slab"), std::string::npos);
}

TEST(StressMaps, BadInputIsRejectedNamingTheParameter) {
  HandSample h;
  h.add({0, 0, 1}, 1.0, {0, 0, 1, 0, 0, 0});
  const MapGrid ok{0.5, 1.0, 0.0};
  EXPECT_EQ(test::invalid_argument_message([&] { face_map(h.s, Face::pz, 5.5, ok); }), "depth 5.5 exceeds L/2 = 5");
  EXPECT_NE(test::invalid_argument_message([&] { face_map(h.s, Face::pz, -1, ok); }).find("depth"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { face_map(h.s, Face::pz, 1, {0.0, 1.0, 0.0}); }).find("pixel"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { face_map(h.s, Face::pz, 1, {-1.0, 1.0, 0.0}); }).find("pixel"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { face_map(h.s, Face::pz, 1, {6.0, 1.0, 0.0}); }).find("pixel"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { face_map(h.s, Face::pz, 1, {0.5, 0.0, 0.0}); }).find("slab"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { side_view(h.s, {0.5, -1.0, 0.0}); }).find("slab"), std::string::npos);
  const MapGrid too_wide{0.5, 1.0, 1.1};  // reach 5.5 > L/2
  EXPECT_NE(test::invalid_argument_message([&] { six_face_mean(h.s, 1, too_wide); }).find("gaussian_width"), std::string::npos);
  StressSample bad = h.s;
  bad.positions.push_back(0.0);
  EXPECT_NE(test::invalid_argument_message([&] { face_map(bad, Face::pz, 1, ok); }).find("positions"), std::string::npos);
  bad = h.s;
  bad.stress.push_back({});
  EXPECT_NE(test::invalid_argument_message([&] { face_map(bad, Face::pz, 1, ok); }).find("stress"), std::string::npos);
  bad = h.s;
  bad.weights[0] = -1;
  EXPECT_NE(test::invalid_argument_message([&] { face_map(bad, Face::pz, 1, ok); }).find("weight"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { volume_weights({1.0, 0.0}); }).find("diameter"), std::string::npos);
}

}  // namespace
}  // namespace gp
