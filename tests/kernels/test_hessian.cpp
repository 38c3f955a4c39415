// The Hessian product's layout (SELL-C slices in SIMD lanes) against the plain scalar row
// loop, bit for bit: rows of varying length, empty rows (rattlers and other inactive
// particles), a particle count that is no multiple of the lane count, and reduce chunks that
// split slices. Every test runs on both storages (stored bonds, and the matrix-free product
// that recomputes them from the positions).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/interaction/hessian.hpp"
#include "kernels/core/lanes.hpp"
#include "kernels/core/parallel.hpp"
#include "hessian_test_vectors.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

// n = 6 FCC (864 sites), 90 removed, relaxed: 774 particles (774 = 2 mod 4, 6 mod 8), with
// rattlers; the contact list of the response (small skin).
struct Defected {
  Packing p;
  NeighbourList nlist{0.01};
  std::vector<bool> active;
  std::size_t rattlers = 0, extra_inactive = 0;
};

template <class Law>
const Defected& defected() {
  static const Defected d = [] {
    Defected s;
    s.p = remove_sites(make_fcc({6, 0.742}), 91, 11, 0.742);  // N = 773: odd, a partial slice for 2, 4 or 8 lanes
    EXPECT_TRUE(minimise_fire(s.p, Law{1.0}, FireParams{}).converged());
    s.nlist.build(s.p);
    const ContactNetwork net = contact_network(s.p, s.nlist, Law{1.0});
    s.active.resize(s.p.size());
    for (std::size_t i = 0; i < s.p.size(); ++i) {
      s.active[i] = !net.rattler[i];
      s.rattlers += net.rattler[i];
    }
    // A few more empty rows, and rows that lose one or more partners.
    for (std::size_t i = 5; i < s.p.size(); i += 97)
      if (s.active[i]) {
        s.active[i] = false;
        ++s.extra_inactive;
      }
    return s;
  }();
  return d;
}

// The truth: bonds assembled here from the positions, in list order, and each row summed
// as acc += K_ij (u_i - u_j) in that order, one particle at a time, K_ij v = (m . v) m - b v
// (hessian.hpp); the diagonal blocks sum K_ij written out as a symmetric block. The law's f
// and k_n come from its struct: this test is about the layout (the physics of the bond is
// tested against finite differences in test_response.cpp).
struct Reference {
  std::vector<double> hu;
  std::vector<Block3> diagonal;
  std::size_t entries = 0;
  std::size_t shortest = std::numeric_limits<std::size_t>::max(), longest = 0;
};

constexpr double stiffness = 1.5;  // k of the Hessians below (the packing was relaxed at 1)

template <class Law>
Reference reference_product(const Defected& d, const std::vector<double>& u) {
  const Law law{stiffness};
  const Packing& p = d.p;
  Reference ref;
  ref.hu.assign(u.size(), 0.0);
  ref.diagonal.assign(p.size(), Block3{});
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!d.active[i]) continue;
    const Vec3 ui{u[3 * i], u[3 * i + 1], u[3 * i + 2]};
    Vec3 acc;
    std::size_t row = 0;
    for (std::uint32_t j : d.nlist.neighbours(i)) {
      if (!d.active[j]) continue;
      const Vec3 rij = p.box.separation(p.position(i), p.position(j));
      const double dij = 0.5 * (p.diameters[i] + p.diameters[j]), r2 = dot(rij, rij);
      if (r2 >= dij * dij) continue;
      const double r = std::sqrt(r2), f_over_r = law.force(dij - r) / r, nn = law.stiffness(dij - r) + f_over_r;
      const Vec3 n = (1.0 / r) * rij;
      const Block3 k{nn * n.x * n.x - f_over_r, nn * n.y * n.y - f_over_r, nn * n.z * n.z - f_over_r,
                     nn * n.x * n.y,            nn * n.x * n.z,            nn * n.y * n.z};
      const Vec3 m = (std::sqrt(nn) / r) * rij;
      const Vec3 v = ui - Vec3{u[3 * j], u[3 * j + 1], u[3 * j + 2]};
      const double mv = m.x * v.x + m.y * v.y + m.z * v.z;
      acc.x += mv * m.x - f_over_r * v.x;
      acc.y += mv * m.y - f_over_r * v.y;
      acc.z += mv * m.z - f_over_r * v.z;
      for (int c = 0; c < 6; ++c) ref.diagonal[i][c] += k[c];
      ++row;
    }
    ref.hu[3 * i] = acc.x;
    ref.hu[3 * i + 1] = acc.y;
    ref.hu[3 * i + 2] = acc.z;
    ref.entries += row;
    ref.shortest = std::min(ref.shortest, row);
    ref.longest = std::max(ref.longest, row);
  }
  return ref;
}

// u . hu over reduce_particles' tree, particle by particle: what apply_and_dot promises.
double tree_dot(const std::vector<double>& u, const std::vector<double>& hu) {
  return reduce_particles(
      u.size() / 3, 0.0,
      [&](std::size_t i, double& s) { s += u[3 * i] * hu[3 * i] + u[3 * i + 1] * hu[3 * i + 1] + u[3 * i + 2] * hu[3 * i + 2]; },
      [](double& s, double t) { s += t; });
}

constexpr HessianStorage storages[] = {HessianStorage::stored, HessianStorage::matrix_free};

using test::random_vector;
using test::same_bits;

}  // namespace

template <class Law>
class HessianLayout : public ::testing::Test {};
TYPED_TEST_SUITE(HessianLayout, test::AllLaws, test::LawName);

TYPED_TEST(HessianLayout, TestPackingHasVaryingAndEmptyRows) {
  const Defected& d = defected<TypeParam>();
  const Reference ref = reference_product<TypeParam>(d, std::vector<double>(d.p.positions.size(), 0.0));
  EXPECT_EQ(d.p.size(), 773u);
  EXPECT_GT(d.rattlers, 0u);
  EXPECT_GT(d.extra_inactive, 3u);
  EXPECT_LT(ref.shortest + 3, ref.longest);  // active rows of many lengths
  EXPECT_NE(d.p.size() % lane_count, 0u);  // a partial last slice
}

TYPED_TEST(HessianLayout, ProductHasTheBitsOfTheScalarRowLoop) {
  const Defected& d = defected<TypeParam>();
  const std::vector<double> u = random_vector(d.p.positions.size(), 31);
  const Reference ref = reference_product<TypeParam>(d, u);
  for (HessianStorage storage : storages)
    for (std::size_t threads : {1, 2}) {
      const std::vector<double> hu = test::with_threads(threads, [&] {
        const HessianOperator h(d.p, d.nlist, TypeParam{stiffness}, d.active, storage);
        EXPECT_EQ(h.storage(), storage);
        std::vector<double> out(u.size(), -1.0);
        h.apply(u, out);
        return out;
      });
      EXPECT_TRUE(same_bits(hu, ref.hu)) << hessian_storage_name(storage) << ", " << threads << " threads";
    }
}

TYPED_TEST(HessianLayout, FusedCurvatureHasTheBitsOfTheRowLoopAndTheTreeDot) {
  const Defected& d = defected<TypeParam>();
  const std::vector<double> u = random_vector(d.p.positions.size(), 32);
  const Reference ref = reference_product<TypeParam>(d, u);
  const double expected = tree_dot(u, ref.hu);
  for (HessianStorage storage : storages)
    for (std::size_t threads : {1, 2}) {
      std::vector<double> hu(u.size(), -1.0);
      const double curvature = test::with_threads(threads, [&] {
        const HessianOperator h(d.p, d.nlist, TypeParam{stiffness}, d.active, storage);
        return h.apply_and_dot(u, hu);
      });
      const std::string_view name = hessian_storage_name(storage);
      EXPECT_TRUE(same_bits(hu, ref.hu)) << name << ", " << threads << " threads";
      EXPECT_TRUE(same_bits(curvature, expected))
          << name << ", " << threads << " threads: " << curvature << " vs " << expected;
    }
}

TYPED_TEST(HessianLayout, DiagonalBlocksAndBondCountMatchTheAssembly) {
  const Defected& d = defected<TypeParam>();
  const Reference ref = reference_product<TypeParam>(d, std::vector<double>(d.p.positions.size(), 0.0));
  for (HessianStorage storage : storages) {
    const HessianOperator h(d.p, d.nlist, TypeParam{stiffness}, d.active, storage);
    EXPECT_EQ(2 * h.bonds(), ref.entries);
    if (storage == HessianStorage::stored) EXPECT_GE(h.stored_entries(), ref.entries);
    else EXPECT_EQ(h.stored_entries(), 0u);  // nothing but the diagonal blocks
    EXPECT_EQ(h.dimension(), d.p.positions.size());
    for (std::size_t i = 0; i < d.p.size(); ++i)
      EXPECT_EQ(std::memcmp(h.diagonal_block(i).data(), ref.diagonal[i].data(), sizeof(Block3)), 0)
          << hessian_storage_name(storage) << " " << i;
  }
}

// Padding lanes add nothing, so an empty row stays +0 even where u_i is not finite (the
// scalar loop never reads u_i of an empty row), and no row reads an inactive partner.
TYPED_TEST(HessianLayout, EmptyRowsIgnoreNonFiniteInput) {
  const Defected& d = defected<TypeParam>();
  std::vector<double> u = random_vector(d.p.positions.size(), 33);
  for (std::size_t i = 0; i < d.p.size(); ++i)
    if (!d.active[i]) {
      u[3 * i] = std::numeric_limits<double>::quiet_NaN();
      u[3 * i + 1] = std::numeric_limits<double>::infinity();
      u[3 * i + 2] = -std::numeric_limits<double>::infinity();
    }
  const Reference ref = reference_product<TypeParam>(d, u);
  for (HessianStorage storage : storages) {
    const HessianOperator h(d.p, d.nlist, TypeParam{stiffness}, d.active, storage);
    std::vector<double> hu(u.size(), -1.0);
    h.apply(u, hu);
    EXPECT_TRUE(same_bits(hu, ref.hu)) << hessian_storage_name(storage);
    for (double x : hu) ASSERT_TRUE(std::isfinite(x)) << hessian_storage_name(storage);
  }
}

}  // namespace gp
