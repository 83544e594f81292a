#include "src/validation/still_tank_scene.h"

#include <cmath>

#include "src/scene/hydrostatic_start.h"
#include "src/scene/lattice.h"

namespace strata {

StillTankScene MakeStillTankScene(float depth, int res, float cfl, Backend backend) {
    const float d = depth / float(res);
    const Box water{{0, 0, 0}, {depth, depth, depth}};
    const Box domain{{0, 0, 0}, {depth, depth, 2.0f * depth}};
    StillTankScene s;
    s.config.backend = backend;
    // c0 = 10 sqrt(2 g H), the presets' rule.
    s.config.sph = MakeSphParams(d, std::sqrt(2.0f * 9.81f * depth), domain);
    AddLattice(s.particles, water, d, ParticleKind::Fluid);
    // Released at its hydrostatic (Tait) density: at rest from the first step, where the
    // rest-density lattice at p = 0 would fall ~2H/c0 and then ring acoustically.
    AddBoxWalls(s.particles, domain, d, 2, WallFaces{});
    CompressToHydrostaticRest(s.particles, s.config.sph, water.hi.z, d);
    if (cfl > 0.0f) s.config.sph.cflNumber = cfl;
    s.config.dissolution.enabled = false;
    return s;
}

}  // namespace strata
