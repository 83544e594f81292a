// ProgressBar: a terminal bar with phase, simulated time, steps/s and ETA; silent under -q.
// When stderr is not a terminal (a log file, a batch job) it prints each phase change and,
// within a phase that runs long, one line every kLogLineInterval of wall time, so a long run
// in a log still says how far it is.
#pragma once

#include <chrono>
#include <string>

#include "src/erode/progress.h"

namespace strata::cli {

/// "35%  t=42.0/120.0 s  12 steps/s  ETA 3:10": the phase's fraction, its simulated time
/// (when it has one), the step rate and the remaining wall time extrapolated from `elapsed`
/// (seconds in this phase).
std::string ProgressText(const ProgressInfo& info, double elapsed);

class ProgressBar {
  public:
    /// Seconds between two log lines of one phase when stderr is not a terminal.
    static constexpr double kLogLineInterval = 30.0;

    explicit ProgressBar(bool quiet);
    ~ProgressBar();
    /// Draws (at most every 0.2 s on a terminal); always returns true (the run goes on).
    bool Update(const ProgressInfo& info);
    void Finish();

  private:
    bool quiet_, terminal_;
    std::string phase_;
    std::chrono::steady_clock::time_point start_, lastDraw_;
    bool drawn_ = false;
};

}  // namespace strata::cli
