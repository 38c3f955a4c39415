// The contact laws themselves (kernels/interaction/contact_law.hpp): each law's f, U and k_n
// against its truth (law_truth.hpp) by finite differences, its vector force against its
// scalar force to the bit, and the registry's names and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "kernels/core/lanes.hpp"
#include "kernels/interaction/contact_law.hpp"
#include "law_truth.hpp"

namespace gp {

template <class Law>
class Laws : public ::testing::Test {};
TYPED_TEST_SUITE(Laws, test::AllLaws, test::LawName);

// Overlaps from weak to strong contacts of the packings (mean overlap ~0.02 d at phi = 0.742).
constexpr double overlaps[] = {1e-6, 1e-4, 6.8e-4, 0.02, 0.1, 0.5};

TYPED_TEST(Laws, EnergyForceAndStiffnessAreTheTruthAndItsDerivatives) {
  const TypeParam law{2.5};
  for (double delta : overlaps) {
    const double h = 1e-5 * delta;
    auto truth = [&](double x) { return test::Truth<TypeParam>::energy(2.5, x); };
    const double force = (truth(delta + h) - truth(delta - h)) / (2 * h);
    const double stiffness = (truth(delta + h) - 2 * truth(delta) + truth(delta - h)) / (h * h);
    EXPECT_NEAR(law.energy(delta), truth(delta), 1e-14 * truth(delta)) << delta;
    EXPECT_NEAR(law.force(delta), force, 1e-8 * force) << delta;
    EXPECT_NEAR(law.stiffness(delta), stiffness, 1e-4 * stiffness) << delta;
    // The force's own derivative, a second check of k_n independent of the energy.
    const double df = (law.force(delta + h) - law.force(delta - h)) / (2 * h);
    EXPECT_NEAR(law.stiffness(delta), df, 1e-8 * df) << delta;
  }
  EXPECT_EQ(law.force(0.0), 0.0);
  EXPECT_EQ(law.energy(0.0), 0.0);
}

TYPED_TEST(Laws, LanesHaveTheBitsOfTheScalarLaw) {
  const TypeParam law{1.7};
  Lanes delta([](auto k) { return overlaps[k % std::size(overlaps)] * (1 + 0.1 * static_cast<double>(k)); });
  const Lanes di([](auto k) { return 0.9 + 0.05 * static_cast<double>(k); }), dj(1.1);
  const Lanes f = law.force(delta), dij = TypeParam::contact_distance(di, dj);
  for (std::size_t k = 0; k < lane_count; ++k) {
    EXPECT_EQ(f[k], law.force(static_cast<double>(delta[k]))) << k;
    EXPECT_EQ(dij[k], TypeParam::contact_distance(static_cast<double>(di[k]), 1.1)) << k;
  }
  EXPECT_EQ(TypeParam::contact_distance(0.9, 1.1), 1.0);
}

TYPED_TEST(Laws, RegistryFindsTheLawByItsName) {
  const ContactLaw law = make_contact_law(TypeParam::name, 3.0);
  ASSERT_TRUE(std::holds_alternative<TypeParam>(law));
  EXPECT_EQ(std::get<TypeParam>(law).k, 3.0);
  EXPECT_EQ(law_name(law), TypeParam::name);
  EXPECT_EQ(law_stiffness(law), 3.0);
}

TEST(LawRegistry, NamesEveryLawAndRejectsOthers) {
  EXPECT_EQ(contact_law_names(), (std::vector<std::string>{"hooke", "hertz"}));
  EXPECT_TRUE(std::holds_alternative<HookeanContact>(ContactLaw{}));  // the default, for old files
  try {
    make_contact_law("lennard-jones", 1.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "contact law \"lennard-jones\" must be one of \"hooke\", \"hertz\"");
  }
}

}  // namespace gp
