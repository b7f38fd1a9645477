// The session's "time left" (display only): counted from the first round of trials, known after
// another whole round, so that neither the workers' start-up nor two workers finishing together
// makes the first estimates wild.
#include "hal/session/trial_rate.h"

#include <gtest/gtest.h>

namespace grounded::hal {
namespace {

// Two workers that start up for 10 s, then each finish a trial every 2.5 s, nearly together:
// one trial a 1.25 s, 2 000 trials in about 2 510 s.
TEST(TrialRate, CountsFromTheFirstRoundSoStartUpAndPairsDoNotSkewIt) {
  TrialRate r(2);
  EXPECT_EQ(r.per_second(), 0.0);
  EXPECT_FALSE(r.seconds_left(2000));
  EXPECT_EQ(r.known_from(), 4);
  r.finished(1, 12.5);  // the run's rate would say 2000 trials take 25 000 s
  EXPECT_FALSE(r.seconds_left(2000));
  EXPECT_NEAR(r.per_second(), 1 / 12.5, 1e-12) << "until a round has passed: the rate so far";
  r.finished(2, 12.6);  // the other worker, right after: a rate of 10 trials/s between the two
  EXPECT_FALSE(r.seconds_left(2000));
  r.finished(3, 15.0);
  EXPECT_FALSE(r.seconds_left(2000)) << "half a round";
  r.finished(4, 15.1);
  ASSERT_TRUE(r.seconds_left(2000));
  EXPECT_NEAR(r.per_second(), 2 / 2.5, 1e-12);
  EXPECT_NEAR(*r.seconds_left(2000), 1996 * 1.25, 1e-9);
  for (int n = 5; n <= 100; ++n) r.finished(n, 12.6 + 1.25 * (n - 2) - (n % 2 ? 0.1 : 0));
  EXPECT_NEAR(*r.seconds_left(2000), 1900 * 1.25, 0.01 * 1900 * 1.25);
  r.finished(2000, 2510);
  EXPECT_EQ(*r.seconds_left(2000), 0.0);
}

TEST(TrialRate, OneWorkerIsKnownFromItsSecondTrial) {
  for (int workers : {1, 0, -3}) {  // 0: trials in the session's own process
    TrialRate r(workers);
    r.finished(1, 8.0);  // the first trial with the start-up
    EXPECT_FALSE(r.seconds_left(10));
    EXPECT_EQ(r.known_from(), 2);
    r.finished(2, 10.0);
    ASSERT_TRUE(r.seconds_left(10));
    EXPECT_NEAR(*r.seconds_left(10), 8 * 2.0, 1e-12);
  }
}

}  // namespace
}  // namespace grounded::hal
