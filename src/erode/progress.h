// Progress: what a long run reports (phase, fraction, simulated time), never static state.
#pragma once

#include <functional>
#include <string>

namespace strata {

struct ProgressInfo {
    std::string phase;         ///< "sampling", "simulating", "exporting", ...
    double fraction = 0.0;     ///< of the current phase, 0..1
    double simTime = 0.0;      ///< simulated seconds so far
    double simDuration = 0.0;  ///< simulated seconds in total
    long steps = 0;
};

/// Returns false to cancel the run.
using ProgressFn = std::function<bool(const ProgressInfo&)>;

/// Messages for the user (particle counts, warnings); silent when empty.
using MessageFn = std::function<void(const std::string&)>;

}  // namespace strata
