// Several stress fields mapped in one call (StressFields, kernels/stress/stress_maps.hpp): the
// response stage maps all runs of a packing at once and relies on each field's maps, profiles
// and background having exactly the bits of a call on that field alone. The single-field
// functions are checked against independent truths in test_stress_maps.cpp and
// test_profiles.cpp.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "kernels/core/random.hpp"
#include "kernels/stress/profiles.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

// n particles uniformly at random in a box of side L (seeded), random volumes, no field.
StressSample random_geometry(std::size_t n, double L, std::uint64_t seed) {
  Rng rng(seed);
  StressSample s;
  s.box = PeriodicBox{L};
  s.source = {0.3 * L, 0.6 * L, 0.45 * L};
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) s.positions.push_back(L * uniform_unit(rng));
    s.weights.push_back(0.5 + uniform_unit(rng));
  }
  return s;
}

std::vector<SymTensor> random_field(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<SymTensor> t(n);
  for (SymTensor& s : t)
    for (double& c : s) c = 2 * uniform_unit(rng) - 1;
  return t;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_same_map(const StressMap& a, const StressMap& b, const std::string& what) {
  EXPECT_EQ(a.nu, b.nu) << what;
  EXPECT_EQ(a.nv, b.nv) << what;
  EXPECT_EQ(a.first_u, b.first_u) << what;
  EXPECT_EQ(a.first_v, b.first_v) << what;
  EXPECT_TRUE(same_bits(a.value, b.value)) << what << ": values";
  EXPECT_TRUE(same_bits(a.weight, b.weight)) << what << ": weights";
}

void expect_same_profile(const Profile1D& a, const Profile1D& b, const std::string& what) {
  EXPECT_TRUE(same_bits(a.x, b.x)) << what << ": x";
  EXPECT_TRUE(same_bits(a.value, b.value)) << what << ": values";
  EXPECT_TRUE(same_bits(a.weight, b.weight)) << what << ": weights";
}

struct Fixture {
  StressSample geometry = random_geometry(4000, 10.0, 5);
  std::vector<std::vector<SymTensor>> stress{random_field(4000, 11), random_field(4000, 12), random_field(4000, 13)};
  std::vector<std::span<const SymTensor>> fields{stress.begin(), stress.end()};
  // The sample a single-field call maps: the geometry with field f.
  StressSample alone(std::size_t f) const {
    StressSample s = geometry;
    s.stress = stress[f];
    return s;
  }
};

// An odd pool (a point force's map_faces) beside the six faces: the signs enter every field.
const SignedFace odd_pool[2] = {{Face::pz, 1.0}, {Face::mz, -1.0}};

TEST(StressFields, EachFieldsMapsHaveTheBitsOfItsOwnCall) {
  const Fixture x;
  ASSERT_TRUE(x.geometry.stress.empty());  // the geometry's own field is not read
  for (const MapGrid& grid : {MapGrid{0.5, 1.0, 0.0}, MapGrid{0.5, 1.0, 0.6}}) {
    const std::string kind = grid.gaussian_width > 0 ? "gaussian" : "plain";
    const std::vector<StressMap> face = face_maps(x.geometry, x.fields, Face::my, 2.5, grid);
    const std::vector<StressMap> six = pooled_face_maps(x.geometry, x.fields, six_faces, 2.5, grid);
    const std::vector<StressMap> odd = pooled_face_maps(x.geometry, x.fields, odd_pool, 2.5, grid);
    const std::vector<StressMap> side = pooled_side_views(x.geometry, x.fields, odd_pool, grid);
    ASSERT_EQ(face.size(), 3u);
    ASSERT_EQ(six.size(), 3u);
    ASSERT_EQ(odd.size(), 3u);
    ASSERT_EQ(side.size(), 3u);
    for (std::size_t f = 0; f < 3; ++f) {
      const StressSample s = x.alone(f);
      const std::string what = kind + " field " + std::to_string(f);
      expect_same_map(face[f], face_map(s, Face::my, 2.5, grid), what + " face");
      expect_same_map(six[f], six_face_mean(s, 2.5, grid), what + " six-face mean");
      expect_same_map(odd[f], pooled_face_map(s, odd_pool, 2.5, grid), what + " odd pool");
      expect_same_map(side[f], pooled_side_view(s, odd_pool, grid), what + " side view");
    }
    // Distinct fields give distinct maps: the comparison above is not of one field thrice.
    EXPECT_FALSE(same_bits(six[0].value, six[1].value)) << kind;
  }
}

TEST(StressFields, EachFieldsProfilesAndBackgroundHaveTheBitsOfItsOwnCall) {
  const Fixture x;
  for (double w : {0.5, 1.0}) {
    const ProfileSpec spec{2.5, 1.0, 1.0, w};
    for (std::span<const SignedFace> faces : {std::span<const SignedFace>(six_faces), std::span<const SignedFace>(odd_pool)}) {
      const std::vector<Profile1D> cuts = coarse_grained_cuts(x.geometry, x.fields, spec, faces);
      const std::vector<Profile1D> radials = coarse_grained_radials(x.geometry, x.fields, spec, faces);
      const std::vector<double> backgrounds = slab_backgrounds(x.geometry, x.fields, 2.5, 1.0, faces);
      ASSERT_EQ(cuts.size(), 3u);
      ASSERT_EQ(radials.size(), 3u);
      ASSERT_EQ(backgrounds.size(), 3u);
      for (std::size_t f = 0; f < 3; ++f) {
        const StressSample s = x.alone(f);
        const std::string what = "w " + std::to_string(w) + ", " + std::to_string(faces.size()) + " faces, field " +
                                 std::to_string(f);
        expect_same_profile(cuts[f], coarse_grained_cut(s, spec, faces), what + " cut");
        expect_same_profile(radials[f], coarse_grained_radial(s, spec, faces), what + " radial");
        const double single = slab_background(s, 2.5, 1.0, faces);
        EXPECT_EQ(std::memcmp(&backgrounds[f], &single, sizeof single), 0) << what << " background";
      }
      EXPECT_FALSE(same_bits(cuts[0].value, cuts[2].value));
    }
  }
}

TEST(StressFields, ABadFieldIsRejectedNamingIt) {
  Fixture x;
  x.stress[1].pop_back();
  x.fields[1] = x.stress[1];
  const MapGrid grid{0.5, 1.0, 0.0};
  EXPECT_EQ(test::invalid_argument_message([&] { face_maps(x.geometry, x.fields, Face::pz, 1.0, grid); }),
            "stress field 1 has 3999 tensors, expected one per weight (4000)");
  x.stress[2][7][3] = std::nan("");
  x.fields = {x.stress[0], x.stress[2]};
  EXPECT_EQ(test::invalid_argument_message([&] { coarse_grained_radials(x.geometry, x.fields, {1.0, 1.0, 1.0, 0.5}); }),
            "stress field 1 of particle 7 is not finite");
  EXPECT_EQ(test::invalid_argument_message([&] { slab_backgrounds(x.geometry, {}, 1.0, 1.0); }),
            "no stress field to map");
}

}  // namespace
}  // namespace gp
