// The collapsing-column scene shared by `dam-break` and `hard-cfl-edge`: a water column L wide
// and 2L high at one end of a tank, quasi-2-D (8 spacings thick, periodic in y), compressed to
// its hydrostatic (Tait) density so that it starts at rest.
#pragma once

#include "cuda/simulation.h"

namespace strata {

struct DamBreakScene {
    HostParticles particles;
    SimulationConfig config;  ///< WCSPH, sound speed from the fall height 2L, no dissolution
};

/// `res` particles across L; the tank is `tankLength` long and 3L high, walled but for y.
DamBreakScene MakeDamBreakScene(float L, int res, float tankLength, Backend backend);

}  // namespace strata
