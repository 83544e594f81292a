// DetachedRock: the rock an erode run cut loose, for the run summary.
#pragma once

#include <string>

#include "cuda/rock_components.h"

namespace strata {

/// Rock cut loose: the bodies of the rock's components at the end of the run (face-connected
/// erodible rock joined to neither the fixed rock nor the walls, cuda/rock_components.h). Such
/// pieces would fall or be carried off; strata leaves them where they are (no rigid-body motion
/// yet), so a run reports them.
struct DetachedRock {
    int pieces = 0;               ///< bodies
    long long particles = 0;      ///< rock particles in them
    double volume = 0.0;          ///< m^3 (particles * rock spacing^3)
    std::string Summary() const;  ///< one line for a person
};

/// The bodies of `rock`, rock particles of spacing `soluteSpacing` (m).
DetachedRock DescribeDetachedRock(const RockComponents& rock, double soluteSpacing);

}  // namespace strata
