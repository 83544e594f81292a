// DetachedRock: the rock an erode run cut loose, for the run summary.
#pragma once

#include <string>

#include "cuda/rock_components.h"

namespace strata {

/// Rock cut loose: the bodies of the rock's components at the end of the run (face-connected
/// erodible rock joined to neither the fixed rock nor the walls, cuda/rock_components.h). With
/// sim.rigid_bodies they fell and moved as rigid bodies (src/erode/loose_rock.h); otherwise
/// they stayed where they came loose, and `leftInPlace` says why.
struct DetachedRock {
    int pieces = 0;               ///< bodies
    long long particles = 0;      ///< rock particles in them
    double volume = 0.0;          ///< m^3 (particles * rock spacing^3)
    std::string leftInPlace;      ///< why the pieces did not move (empty: they could)
    std::string Summary() const;  ///< one line for a person
};

/// The bodies of `rock`, rock particles of spacing `soluteSpacing` (m).
DetachedRock DescribeDetachedRock(const RockComponents& rock, double soluteSpacing,
                                  const std::string& leftInPlace);

}  // namespace strata
