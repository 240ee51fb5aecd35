#include "common/outcome.hpp"

#include <gtest/gtest.h>

namespace spotkick {
namespace {

TEST(Outcome, EveryOutcomeRoundTripsThroughItsName) {
  for (Outcome o : {Outcome::goal, Outcome::save, Outcome::miss, Outcome::out, Outcome::timeout,
                    Outcome::error, Outcome::stopped}) {
    ASSERT_TRUE(outcome_from_string(to_string(o)).has_value()) << to_string(o);
    EXPECT_EQ(*outcome_from_string(to_string(o)), o);
  }
  EXPECT_FALSE(outcome_from_string("Goal").has_value());
  EXPECT_FALSE(outcome_from_string("").has_value());
}

TEST(Outcome, ResultFilesCountAllButStoppedInReportOrder) {
  const std::vector<std::string> expected = {"goal", "save", "miss", "out", "timeout", "error"};
  EXPECT_EQ(outcome_names(), expected);
}

}  // namespace
}  // namespace spotkick
