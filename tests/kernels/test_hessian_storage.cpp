// The matrix-free Hessian product against the stored one and against the forces: the same
// bits as the stored bonds on random vectors (C2- and C12-like packings, the relax stage's and
// the response's neighbour lists, rattlers inactive, 1 and 2 threads), both equal to a central
// difference of the forces, and the two users of the operator (the Newton finish, the linear
// response) giving the same bits with either storage.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/interaction/hessian.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/minimise/newton_polish.hpp"
#include "kernels/response/linear_response.hpp"
#include "kernels/response/source.hpp"
#include "hessian_test_vectors.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

using test::random_vector;
using test::same_bits;

// n = 6 FCC (864 sites) relaxed by FIRE: C2-like (1.2 % of the sites removed, crystalline,
// z ~ 11.8) or C12-like (37 % removed, as 6000 of 16384: disordered).
enum class Kind { c2, c12 };
template <class Law>
const Packing& relaxed(Kind kind) {
  auto make = [](std::size_t removed, std::uint64_t seed) {
    Packing p = remove_sites(make_fcc({6, 0.742}), removed, seed, 0.742);
    const FireResult r = minimise_fire(p, Law{1.0}, FireParams{});
    if (!r.converged()) throw std::runtime_error(r.describe(FireParams{}));
    return p;
  };
  static const Packing c2 = make(11, 5), c12 = make(316, 6);
  return kind == Kind::c2 ? c2 : c12;
}

// Restores the process-wide storage on leaving the scope.
struct DefaultStorage {
  HessianStorage before = default_hessian_storage();
  explicit DefaultStorage(HessianStorage s) { set_default_hessian_storage(s); }
  ~DefaultStorage() { set_default_hessian_storage(before); }
};

}  // namespace

template <class Law>
class HessianStorageOf : public ::testing::Test {};
TYPED_TEST_SUITE(HessianStorageOf, test::AllLaws, test::LawName);

TYPED_TEST(HessianStorageOf, MatrixFreeHasTheStoredBits) {
  const TypeParam law{1.5};
  for (Kind kind : {Kind::c2, Kind::c12})
    for (double skin : {0.3, contact_list_skin}) {  // Newton's list, the response's
      const Packing& p = relaxed<TypeParam>(kind);
      NeighbourList nlist(skin);
      nlist.build(p);
      // The rattlers, and a few more inactive particles: empty rows and rows that lose partners.
      std::vector<bool> active = contact_network(p, nlist, law).non_rattlers();
      for (std::size_t i = 7; i < p.size(); i += 53) active[i] = false;
      std::vector<double> u = random_vector(p.positions.size(), 41);
      for (std::size_t i = 0; i < p.size(); ++i)  // never read: a partner that is skipped adds nothing
        if (!active[i]) u[3 * i] = std::numeric_limits<double>::quiet_NaN();
      const HessianOperator stored(p, nlist, law, active, HessianStorage::stored);
      std::vector<double> expected(u.size());
      stored.apply(u, expected);
      std::vector<double> expected_dot_hu(u.size());
      const double expected_dot = stored.apply_and_dot(u, expected_dot_hu);
      for (std::size_t threads : {1, 2})
        test::with_threads(threads, [&] {
          const HessianOperator free(p, nlist, law, active, HessianStorage::matrix_free);
          ASSERT_EQ(free.storage(), HessianStorage::matrix_free);
          EXPECT_EQ(free.bonds(), stored.bonds());
          std::vector<double> hu(u.size(), -1.0), hu2(u.size(), -1.0);
          free.apply(u, hu);
          const double curvature = free.apply_and_dot(u, hu2);
          const std::string where = std::string(kind == Kind::c2 ? "C2" : "C12") + ", skin " + std::to_string(skin) +
                                    ", " + std::to_string(threads) + " threads";
          EXPECT_TRUE(same_bits(hu, expected)) << where << ": rel. difference " << test::rel_l2(hu, expected);
          EXPECT_TRUE(same_bits(hu2, expected_dot_hu)) << where;
          EXPECT_TRUE(same_bits(curvature, expected_dot)) << where << ": " << curvature << " vs " << expected_dot;
          for (std::size_t i = 0; i < p.size(); ++i)
            ASSERT_EQ(std::memcmp(free.diagonal_block(i).data(), stored.diagonal_block(i).data(), sizeof(Block3)), 0)
                << where << ", particle " << i;
        });
    }
}

// H u = -(F(x + e u) - F(x - e u)) / (2 e) + O(e^2), at the relaxed packings with every
// particle active (the forces feel every contact), for both storages.
TYPED_TEST(HessianStorageOf, BothEqualTheFiniteDifferenceOfTheForces) {
  const TypeParam law{1.0};
  for (Kind kind : {Kind::c2, Kind::c12}) {
    const Packing& p = relaxed<TypeParam>(kind);
    NeighbourList nlist(0.3);
    nlist.build(p);
    const std::vector<double> u = random_vector(p.positions.size(), 42);
    const double e = 1e-6;
    Packing plus = p, minus = p;
    for (std::size_t c = 0; c < u.size(); ++c) {
      plus.positions[c] = p.positions[c] + e * u[c];
      minus.positions[c] = p.positions[c] - e * u[c];
    }
    std::vector<double> fp(u.size()), fm(u.size()), fd(u.size());
    compute_forces_only(plus, nlist, law, fp);  // the list stays valid: the moves are 1e-6 d
    compute_forces_only(minus, nlist, law, fm);
    for (std::size_t c = 0; c < u.size(); ++c) fd[c] = -(fp[c] - fm[c]) / (2 * e);
    for (HessianStorage storage : {HessianStorage::stored, HessianStorage::matrix_free}) {
      const HessianOperator h(p, nlist, law, std::vector<bool>(p.size(), true), storage);
      std::vector<double> hu(u.size());
      h.apply(u, hu);
      EXPECT_LT(test::rel_l2(hu, fd), 1e-6) << hessian_storage_name(storage) << (kind == Kind::c2 ? " C2" : " C12");
    }
  }
}

// The Newton finish from a displaced minimum: the same steps, positions and force with either
// storage (it builds its operators with the process default).
TYPED_TEST(HessianStorageOf, NewtonFinishHasTheSameBitsEitherWay) {
  const TypeParam law{1.0};
  const Packing& minimum = relaxed<TypeParam>(Kind::c12);
  Packing start = minimum;
  Rng rng(9);
  for (double& x : start.positions) x = start.box.wrap(x + 1e-6 * (2 * uniform_unit(rng) - 1));
  auto finish = [&](HessianStorage storage) {
    const DefaultStorage scope(storage);
    Packing q = start;
    NeighbourList nlist(0.3);
    nlist.build(q);
    std::vector<double> f(q.positions.size());
    const double max_force = compute_forces_only(q, nlist, law, f);
    const NewtonResult r = polish_newton(q, nlist, law, 1e-13, max_force, NewtonParams{});
    EXPECT_TRUE(r.converged) << hessian_storage_name(storage) << ": " << r.stopped;
    EXPECT_GE(r.steps, 1u);
    return std::make_pair(q.positions, r);
  };
  const auto [stored_x, stored] = finish(HessianStorage::stored);
  const auto [free_x, free] = finish(HessianStorage::matrix_free);
  EXPECT_TRUE(same_bits(free_x, stored_x));
  EXPECT_EQ(free.steps, stored.steps);
  EXPECT_EQ(free.cg_iterations, stored.cg_iterations);
  EXPECT_TRUE(same_bits(free.max_force, stored.max_force));
}

// The linear response of a C2-like packing to its central inflation: the same displacement
// and stress fields with either storage, on 1 and 2 threads.
TYPED_TEST(HessianStorageOf, LinearResponseHasTheSameBitsEitherWay) {
  const TypeParam law{1.0};
  const Packing& p = relaxed<TypeParam>(Kind::c2);
  const ResponseState state = response_state(p, law);
  const Source source = make_source(p, state, law, SourceSpec{});
  std::vector<std::vector<double>> fields;
  for (HessianStorage storage : {HessianStorage::stored, HessianStorage::matrix_free})
    for (std::size_t threads : {1, 2}) {
      const DefaultStorage scope(storage);
      const LinearResponse r = test::with_threads(threads, [&] { return linear_response(p, state, source, law, CgParams{}); });
      EXPECT_TRUE(r.solve.converged()) << r.solve.describe(CgParams{});
      fields.push_back(r.displacement_rate);
      fields.push_back(test::flatten(r.stress_rate));
    }
  for (std::size_t k = 2; k < fields.size(); ++k) EXPECT_TRUE(same_bits(fields[k], fields[k % 2])) << k;
}

TEST(HessianStorage, AutomaticFollowsTheProcessDefaultAndTheSize) {
  const Packing& p = relaxed<HookeanContact>(Kind::c2);
  NeighbourList nlist(0.3);
  nlist.build(p);
  const std::vector<bool> all(p.size(), true);
  {
    const DefaultStorage scope(HessianStorage::matrix_free);
    EXPECT_EQ(HessianOperator(p, nlist, HookeanContact{}, all).storage(), HessianStorage::matrix_free);
    EXPECT_EQ(HessianOperator(p, nlist, HookeanContact{}, all, HessianStorage::stored).storage(),
              HessianStorage::stored);  // an explicit choice wins
  }
  const DefaultStorage scope(HessianStorage::automatic);
  // 864 particles: far below automatic_stored_bytes, so stored.
  EXPECT_EQ(HessianOperator(p, nlist, HookeanContact{}, all).storage(), HessianStorage::stored);
  for (HessianStorage s : {HessianStorage::stored, HessianStorage::matrix_free, HessianStorage::automatic})
    EXPECT_EQ(parse_hessian_storage(hessian_storage_name(s)), s);
  EXPECT_THROW(parse_hessian_storage("free"), std::invalid_argument);
}

}  // namespace gp
