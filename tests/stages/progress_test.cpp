// The progress line's arithmetic: the time left at the pace of this
// process's own work (a resumed run starts part-way), and durations as a
// user reads them.
#include <gtest/gtest.h>

#include <cmath>

#include "stage/progress.hpp"

using triax::stage::format_duration;
using triax::stage::time_left_seconds;

TEST(Progress, TimeLeftFollowsThePaceFromTheStart) {
  // 10 s for the first 20 %: 40 s for the other 80 %.
  EXPECT_DOUBLE_EQ(time_left_seconds(10.0, 0.0, 0.2), 40.0);
}

TEST(Progress, AResumedRunsTimeLeftCountsOnlyItsOwnWork) {
  // Resumed at 50 %, at 60 % after 10 s: 10 % per 10 s, so 40 s for the
  // last 40 % (counting from 0 would say 6.7 s).
  EXPECT_DOUBLE_EQ(time_left_seconds(10.0, 0.5, 0.6), 40.0);
}

TEST(Progress, NoEstimateBeforeAnyWorkAndNoneLeftWhenDone) {
  EXPECT_TRUE(std::isnan(time_left_seconds(0.0, 0.0, 0.0)));
  EXPECT_TRUE(std::isnan(time_left_seconds(5.0, 0.58, 0.58)));  // resumed, no step yet
  EXPECT_TRUE(std::isnan(time_left_seconds(5.0, 0.0, NAN)));    // unknown share
  EXPECT_EQ(time_left_seconds(5.0, 0.3, 1.0), 0.0);
  EXPECT_EQ(format_duration(NAN), "?");
}

TEST(Progress, DurationsReadAsHoursMinutesOrSeconds) {
  EXPECT_EQ(format_duration(45.0), "45 s");
  EXPECT_EQ(format_duration(192.0), "3 min 12 s");
  EXPECT_EQ(format_duration(3720.0), "1 h 02 min");
}
