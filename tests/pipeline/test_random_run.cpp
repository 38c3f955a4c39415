// The whole pipeline on random packings (packing.protocol = "random", docs/jamming.md): both
// sources through maps, profiles and fits, bit-identical for one and two threads, and unjammed
// realisations reported as such while the rest of the ensemble goes on.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "run/run_workflow.hpp"
#include "scratch_dir.hpp"

namespace gp {
namespace {

std::filesystem::path scratch(const std::string& name) { return test::scratch_dir("random", name); }

// 400 bidisperse particles (L = 8.9 d at phi 0.70), two realisations; a strip of 2 d holds
// enough particles for the point force's two faces.
Workflow random_workflow(const std::string& phi, const std::string& perturb) {
  return parse_workflow_text(R"(name = "random"
[packing]
protocol = "random"
particles = 400
dispersity = "bidisperse"
phi = )" + phi + R"(
configs = { J = 0 }
[ensemble]
realisations = 2
[perturb]
method = "linear"
)" + perturb + R"(
[stress]
depths = [1.5, 2.5]
strip = 2.0
coarse_graining = [0.75, 1.0]
profile_width = 0.75
)",
                             "random.toml");
}

// Equal to the bit, NaN (an empty pixel) included.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

RunReport run_in(const std::filesystem::path& dir, const Workflow& w, std::size_t threads) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  return run_workflow(w, {dir / "out", dir / "cache", true});
}

TEST(RandomRun, InflationAndPointForceRunThroughEveryStage) {
  for (const std::string perturb : {"delta_d = [1e-4]\nradius = 1.0", "source = \"point\"\nforce = [1e-4]\naxis = \"z\""}) {
    const auto dir = scratch("sources");
    const RunReport r = run_in(dir, random_workflow("0.70", perturb), 2);
    ASSERT_EQ(r.failed, 0u) << perturb << ": " << (r.results.failures.empty() ? "" : r.results.failures[0]);
    ASSERT_EQ(r.results.configs.size(), 1u);
    const ConfigSummary& c = r.results.configs[0];
    EXPECT_EQ(c.realisations_ok, 2u);
    EXPECT_GE(c.z_nr.mean, 6.0);
    EXPECT_GT(c.pressure.mean, 0.0);
    ASSERT_EQ(c.responses.size(), 1u) << perturb;
    ASSERT_EQ(c.responses[0].depths.size(), 2u);
    for (const auto& d : c.responses[0].depths) {
      EXPECT_FALSE(d.map.mean.value.empty());
      double sum = 0;
      for (double v : d.map.mean.value)
        if (std::isfinite(v)) sum += std::abs(v);  // NaN: a pixel no particle reaches
      EXPECT_TRUE(std::isfinite(sum) && sum > 0) << perturb << " depth " << d.depth;
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(RandomRun, BitIdenticalForOneAndTwoThreads) {
  const auto a = scratch("t1"), b = scratch("t2");
  const Workflow w = random_workflow("0.70", "delta_d = [1e-4]\nradius = 1.0");
  const RunReport one = run_in(a, w, 1), two = run_in(b, w, 2);
  ASSERT_EQ(one.failed, 0u);
  const ConfigSummary &x = one.results.configs[0], &y = two.results.configs[0];
  EXPECT_EQ(x.z_nr.mean, y.z_nr.mean);
  EXPECT_EQ(x.pressure.mean, y.pressure.mean);
  ASSERT_EQ(x.responses.size(), y.responses.size());
  for (std::size_t k = 0; k < x.responses[0].depths.size(); ++k)
    EXPECT_TRUE(same_bits(x.responses[0].depths[k].map.mean.value, y.responses[0].depths[k].map.mean.value)) << k;
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(RandomRun, UnjammedRealisationsAreReportedNotAveraged) {
  // phi 0.55 is far below phi_J: the quench ends without contacts.
  const auto dir = scratch("unjammed");
  const RunReport r = run_in(dir, random_workflow("0.55", "delta_d = [1e-4]"), 2);
  EXPECT_EQ(r.failed, 2u);
  ASSERT_EQ(r.results.failures.size(), 2u);
  EXPECT_NE(r.results.failures[0].find("relax (J, realisation 0): unjammed (not a result)"), std::string::npos)
      << r.results.failures[0];
  EXPECT_EQ(r.results.configs[0].realisations_ok, 0u);
  // A rerun reads the stored packings and says the same.
  const RunReport again = run_in(dir, random_workflow("0.55", "delta_d = [1e-4]"), 2);
  EXPECT_EQ(again.failed, 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gp
