// Lattice sampling of boxes and box walls.
#include "src/scene/lattice.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace strata {

size_t AddLattice(HostParticles& p, const Box& box, float spacing, ParticleKind kind, int32_t layer,
                  float activation, const std::function<bool(Vec3)>& keep) {
    const int nx = std::max(0, int(std::floor((box.hi.x - box.lo.x) / spacing + 1e-4f)));
    const int ny = std::max(0, int(std::floor((box.hi.y - box.lo.y) / spacing + 1e-4f)));
    const int nz = std::max(0, int(std::floor((box.hi.z - box.lo.z) / spacing + 1e-4f)));
    size_t added = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3 x{box.lo.x + (i + 0.5f) * spacing, box.lo.y + (j + 0.5f) * spacing,
                             box.lo.z + (k + 0.5f) * spacing};
                if (keep && !keep(x)) continue;
                p.Add(x, kind, layer, activation);
                ++added;
            }
    return added;
}

size_t AddBoxWalls(HostParticles& p, const Box& inner, float spacing, int layers,
                   const WallFaces& faces) {
    const float t = layers * spacing;
    const Box outer{{inner.lo.x - (faces.xLo ? t : 0.0f), inner.lo.y - (faces.yLo ? t : 0.0f),
                     inner.lo.z - (faces.zLo ? t : 0.0f)},
                    {inner.hi.x + (faces.xHi ? t : 0.0f), inner.hi.y + (faces.yHi ? t : 0.0f),
                     inner.hi.z + (faces.zHi ? t : 0.0f)}};
    return AddLattice(p, outer, spacing, ParticleKind::Boundary, -1, 0.0f,
                      [&](Vec3 x) { return !inner.Contains(x); });
}

SphParams MakeSphParams(float spacing, float expectedMaxSpeed, const Box& domain) {
    SphParams s;
    s.spacing = spacing;
    s.supportRadius = 2.0f * spacing;
    s.particleMass = s.restDensity * spacing * spacing * spacing;
    s.soundSpeed = std::max(10.0f * expectedMaxSpeed, 1.0f);
    s.domain = domain;
    return s;
}

}  // namespace strata
