#include "src/validation/body_tank_scene.h"

#include <cmath>

#include "src/scene/hydrostatic_start.h"
#include "src/scene/lattice.h"
#include "src/validation/hard_cases.h"

namespace strata {

BodyTankScene MakeBodyTankScene(float length, float width, float depth, int res,
                                const std::vector<Box>& boxes, Backend backend) {
    BodyTankScene s;
    const float d = depth / float(res);
    auto snap = [d](float x) { return d * std::round(x / d); };
    s.spacing = d;
    s.depth = depth;
    s.tank = Box{{0, 0, 0}, {snap(length), snap(width), 2.0f * depth}};
    for (const Box& b : boxes)
        s.boxes.push_back(Box{{snap(b.lo.x), snap(b.lo.y), snap(b.lo.z)},
                              {snap(b.hi.x), snap(b.hi.y), snap(b.hi.z)}});
    s.config.backend = backend;
    s.config.sph = MakeSphParams(d, std::sqrt(2.0f * 9.81f * depth), s.tank);  // the presets' c0
    // The hard cases' water, no-slip walls with it. Inviscid (nu = nu_b = 0, Monaghan alpha =
    // 0.02 alone) this tank is not at rest even with no box in it: at 12 particles per 0.5 m of
    // a 1 x 1 m tank the water's largest speed grew from 0.02 to 3-5 m/s at the tank's vertical
    // edges within 0.6 s, 0.2-0.4 m/s in its middle (the agitation once blamed on a floating
    // body); with nu = nu_b = 0.02 m^2/s it stays at 0.1 m/s at the edges, 0.02 m/s elsewhere.
    s.config.sph.viscosity = s.config.sph.wallViscosity = kHardCaseViscosity;
    s.config.dissolution.enabled = false;
    s.config.dissolution.soluteSpacing = d;
    const Box water{{0, 0, 0}, {s.tank.hi.x, s.tank.hi.y, depth}};
    const std::vector<Box> solid = s.boxes;
    AddLattice(s.particles, water, d, ParticleKind::Fluid, -1, 0.0f, [&solid](Vec3 x) {
        for (const Box& b : solid)
            if (b.Contains(x)) return false;
        return true;
    });
    s.fluidCount = s.particles.size();
    for (const Box& b : s.boxes) {
        const size_t first = s.particles.size();
        AddLattice(s.particles, b, d, ParticleKind::Solute, 0, kFixedRockActivation);
        std::vector<uint32_t> ids;
        for (size_t i = first; i < s.particles.size(); ++i) ids.push_back(uint32_t(i));
        s.boxIds.push_back(std::move(ids));
    }
    AddBoxWalls(s.particles, s.tank, d, 2, WallFaces{});
    // At rest under its own weight, the boxes' and walls' share of each kernel counted.
    CompressToHydrostaticRest(s.particles, s.config.sph, depth, d);
    return s;
}

void AttachBoxAsBody(Simulation& sim, const BodyTankScene& s, size_t k, Vec3 centre) {
    std::vector<Vec4> offsets;
    for (uint32_t id : s.boxIds[k])
        offsets.push_back(MakeVec4(Xyz(s.particles.pos[id]) - centre, 0.0f));
    sim.AttachBodies(s.boxIds[k], std::vector<int32_t>(s.boxIds[k].size(), 0), offsets, 1);
    BodyPose pose;
    pose.centre = centre;
    sim.SetBodyPoses({pose});
}

}  // namespace strata
