// A closed tank of still water with rock boxes in it, the boxes to be made rigid bodies: the
// scene of `buoyancy` and of the coupling tests.
#pragma once

#include <cstdint>
#include <vector>

#include "cuda/simulation.h"

namespace strata {

struct BodyTankScene {
    HostParticles particles;
    SimulationConfig config;  ///< WCSPH, sound speed from the depth, viscous, no dissolution
    float spacing = 0.0f;     ///< d, of the water and of the boxes' particles
    float depth = 0.0f;       ///< water depth before the boxes displace it (m)
    Box tank;                 ///< the tank's inside (its walls lie outside it)
    std::vector<Box> boxes;   ///< each box as built, snapped to the lattice
    /// Creation ids of each box's particles, in lattice order.
    std::vector<std::vector<uint32_t>> boxIds;
    size_t fluidCount = 0;
};

/// Water `depth` deep in a tank `length` x `width` (x, y), open space above up to twice the
/// depth, walls two layers deep on every face but the top; `res` particles across the depth.
/// Each box (corners snapped to the lattice) is solid rock (kind Solute) and holds no water;
/// the water around it starts at its hydrostatic density. The water's viscosity and the walls'
/// are kHardCaseViscosity (src/validation/hard_cases.h).
BodyTankScene MakeBodyTankScene(float length, float width, float depth, int res,
                                const std::vector<Box>& boxes, Backend backend);

/// Attaches box k of `s` to `sim` (built from s.particles) as its only body, body 0, each
/// particle at its offset from `centre`, and places it there at rest.
void AttachBoxAsBody(Simulation& sim, const BodyTankScene& s, size_t k, Vec3 centre);

}  // namespace strata
