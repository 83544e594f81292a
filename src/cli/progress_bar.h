// ProgressBar: a terminal bar with phase, simulated time, steps/s and ETA; silent under -q or
// when stderr is not a terminal (then only phase changes are printed, one line each).
#pragma once

#include <chrono>
#include <string>

#include "src/erode/progress.h"

namespace strata::cli {

class ProgressBar {
  public:
    explicit ProgressBar(bool quiet);
    ~ProgressBar();
    /// Draws (at most every 0.2 s); always returns true (the run goes on).
    bool Update(const ProgressInfo& info);
    void Finish();

  private:
    bool quiet_, terminal_;
    std::string phase_;
    std::chrono::steady_clock::time_point start_, lastDraw_;
    bool drawn_ = false;
};

}  // namespace strata::cli
