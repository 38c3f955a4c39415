#include <cmath>

#include <gtest/gtest.h>

#include "analysis/error.hpp"
#include "analysis/student_t.hpp"

namespace gp::analysis {
namespace {

// Two-sided 95% and 99% quantiles of the t distribution (standard tables; nu = 1 is
// tan(0.475 pi) and tan(0.495 pi); nu = 1000 from the Cornish-Fisher expansion about the
// normal quantile to 1e-9).
TEST(StudentT, QuantilesMatchTheTables) {
  const struct {
    std::size_t nu;
    double t95, t99;
  } table[] = {{1, 12.706204736, 63.656741163}, {2, 4.302652730, 9.924843201}, {3, 3.182446305, 5.840909310},
               {5, 2.570581836, 4.032142984},   {10, 2.228138852, 3.169272673}, {30, 2.042272456, 2.749995654},
               {1000, 1.962339081, 2.580754698}};
  for (const auto& row : table) {
    EXPECT_NEAR(student_t_quantile(0.95, row.nu), row.t95, 1e-8 * row.t95) << row.nu;
    EXPECT_NEAR(student_t_quantile(0.99, row.nu), row.t99, 1e-8 * row.t99) << row.nu;
    EXPECT_NEAR(student_t_two_sided_p(row.t95, row.nu), 0.05, 1e-9);
  }
}

TEST(StudentT, TailsMatchClosedForms) {
  for (double t : {0.0, 0.3, 1.0, 3.9, 25.0}) {
    EXPECT_NEAR(student_t_two_sided_p(t, 1), 1 - 2 * std::atan(t) / std::acos(-1.0), 1e-12) << t;
    EXPECT_NEAR(student_t_two_sided_p(-t, 2), 1 - t / std::sqrt(2 + t * t), 1e-12) << t;
  }
  EXPECT_EQ(student_t_two_sided_p(INFINITY, 4), 0.0);
  EXPECT_THROW(student_t_two_sided_p(1.0, 0), AnalysisError);
  EXPECT_THROW(student_t_two_sided_p(NAN, 3), AnalysisError);
  EXPECT_THROW(student_t_quantile(1.0, 3), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
