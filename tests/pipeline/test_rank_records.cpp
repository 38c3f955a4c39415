// The records a rank sends rank 0 (run/rank_records.hpp): what rank 0 applies is what the
// computing rank had, for the realisations it names and no others; records that do not fit
// rank 0's plan are refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "run/rank_records.hpp"

namespace gp {
namespace {

std::vector<RealisationPtr> plan_of(std::size_t n) {
  std::vector<RealisationPtr> out;
  for (std::size_t i = 0; i < n; ++i) {
    auto u = std::make_shared<Realisation>();
    u->index = i;
    u->label = "C2, realisation " + std::to_string(i);
    out.push_back(u);
  }
  return out;
}

TEST(RankRecords, RankZeroGetsWhatTheComputingRankHad) {
  std::vector<RealisationPtr> theirs = plan_of(4), ours = plan_of(4);
  theirs[1]->outcome = {{"relax", "computed"}, {"stress", "cached"}};
  theirs[1]->seconds = {{"relax", 0.1 + 0.2}, {"stress", 1e-300}};  // doubles that must survive exactly
  theirs[3]->outcome = {{"relax", "failed"}};
  theirs[3]->failure = "relax (C2, realisation 3): FIRE did not converge";
  EXPECT_TRUE(apply_rank_records(rank_records(theirs, {1, 3}, true), 1, ours));
  for (std::size_t i : {1u, 3u}) {
    EXPECT_EQ(ours[i]->rank, 1);
    EXPECT_EQ(ours[i]->outcome, theirs[i]->outcome);
    EXPECT_EQ(ours[i]->seconds, theirs[i]->seconds);
    EXPECT_EQ(ours[i]->failure, theirs[i]->failure);
  }
  for (std::size_t i : {0u, 2u}) {  // not named: untouched
    EXPECT_EQ(ours[i]->rank, 0);
    EXPECT_TRUE(ours[i]->outcome.empty());
  }
  EXPECT_FALSE(apply_rank_records(rank_records(theirs, {}, false), 2, ours));
}

TEST(RankRecords, RecordsThatDoNotFitThePlanAreRefused) {
  std::vector<RealisationPtr> theirs = plan_of(3), ours = plan_of(2);
  EXPECT_THROW(apply_rank_records(rank_records(theirs, {2}, false), 1, ours), std::runtime_error);  // beyond the plan
  ours[0]->label = "C6, realisation 0";
  EXPECT_THROW(apply_rank_records(rank_records(theirs, {0}, false), 1, ours), std::runtime_error);  // another one
  EXPECT_THROW(apply_rank_records("not json", 1, ours), std::runtime_error);
}

}  // namespace
}  // namespace gp
