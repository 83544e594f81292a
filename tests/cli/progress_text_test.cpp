// The progress text a long run prints: on a terminal in its bar, in a log every 30 s.
#include <gtest/gtest.h>

#include "src/cli/progress_bar.h"

namespace strata::cli {
namespace {

TEST(ProgressText, SaysTheFractionSimulatedTimeRateAndRemainingTime) {
    ProgressInfo info{"simulating", 0.25, 30.0, 120.0, 500};
    // 500 steps in 100 s: 5 steps/s; a quarter done in 100 s leaves 300 s = 5:00.
    EXPECT_EQ(ProgressText(info, 100.0), " 25%  t=30.0/120.0 s  5 steps/s  ETA 5:00");
}

TEST(ProgressText, APhaseWithoutSimulatedTimeGivesItsFractionAlone) {
    ProgressInfo info{"exporting", 0.005, 0.0, 0.0, 0};
    EXPECT_EQ(ProgressText(info, 3.0), "  0%");  // too early for an ETA
    info.fraction = 1.0;
    EXPECT_EQ(ProgressText(info, 3.0), "100%");  // done: no ETA
}

}  // namespace
}  // namespace strata::cli
