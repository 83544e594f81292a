// Test scene shared by the determinism and checkpoint tests: a small dam break against a
// dissolving block, which exercises every pass of the step.
#pragma once

#include "cuda/simulation.h"
#include "src/scene/lattice.h"

namespace strata::test {

/// Fills `particles` and returns the scene's configuration for `backend` and `solver`.
inline SimulationConfig SmallScene(Backend backend, PressureSolver solver,
                                   HostParticles& particles) {
    const float d = 0.05f;
    const Box domain{{0, 0, 0}, {2.0f, 0.4f, 1.0f}};
    AddLattice(particles, Box{{0, 0, 0}, {0.6f, 0.4f, 0.8f}}, d, ParticleKind::Fluid);
    AddLattice(particles, Box{{0.7f, 0.1f, 0}, {1.0f, 0.3f, 0.3f}}, d, ParticleKind::Solute, 0,
               0.0005f);
    WallFaces faces;
    faces.yLo = faces.yHi = false;
    AddBoxWalls(particles, domain, d, 2, faces);
    SimulationConfig c;
    c.backend = backend;
    c.sph = MakeSphParams(d, 4.0f, domain);
    c.sph.periodicY = true;
    c.sph.solver = solver;
    c.dissolution.soluteSpacing = d;
    // Soft rock, fast: faces recede ~1 m/s once wetted, so particles dissolve within the run.
    c.dissolution.rate = 1.0f;
    return c;
}

}  // namespace strata::test
