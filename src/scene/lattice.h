// Lattice sampling of boxes and box walls into particles: the building blocks of every scene.
#pragma once

#include <functional>

#include "cuda/particles.h"
#include "cuda/sph_params.h"

namespace strata {

/// Adds particles on a cubic lattice of `spacing` filling `box` (centres at lo + spacing/2 + k
/// spacing). `keep`, when given, filters the candidate positions. Returns how many were added.
size_t AddLattice(HostParticles& p, const Box& box, float spacing, ParticleKind kind,
                  int32_t layer = -1, float activation = 0.0f,
                  const std::function<bool(Vec3)>& keep = {});

/// Which faces of a tank get walls (periodic axes and an open top get none).
struct WallFaces {
    bool xLo = true, xHi = true, yLo = true, yHi = true, zLo = true, zHi = false;
};

/// Boundary particles `layers` deep outside the faces of `inner`, on the fluid lattice, so the
/// fluid at lo + spacing/2 sits half a spacing from the first wall layer.
size_t AddBoxWalls(HostParticles& p, const Box& inner, float spacing, int layers,
                   const WallFaces& faces);

/// SPH parameters for fluid spacing d: h = 2d, m = rho0 d^3, c0 from the largest expected speed.
SphParams MakeSphParams(float spacing, float expectedMaxSpeed, const Box& domain);

}  // namespace strata
