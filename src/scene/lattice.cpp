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

namespace {
/// The downward displacement int_{zBottom}^{z} (1 - rho0 / rho(z')) dz' of a fluid particle at
/// lattice height z (see CompressToHydrostaticRest), for gravity -g z, g > 0.
double HydrostaticDisplacement(const SphParams& sph, double g, double surfaceZ, double zBottom,
                               double z) {
    const double a = double(sph.restDensity) * g / double(sph.Stiffness());
    const double k = 1.0 - 1.0 / double(sph.gamma);
    // u^k - 1 = expm1(k log1p(a depth)): no cancellation when a depth << 1 (a ~ 1e-3 / m).
    auto ukMinusOne = [&](double zz) {
        return std::expm1(k * std::log1p(a * std::max(0.0, surfaceZ - zz)));
    };
    return (z - zBottom) - (ukMinusOne(zBottom) - ukMinusOne(z)) / (a * k);
}
}  // namespace

void CompressToHydrostaticRest(HostParticles& p, const SphParams& sph, float surfaceZ) {
    const double g = -double(sph.gravity.z);
    if (!(g > 0.0)) return;
    // The fluid particles of each lattice column, keyed by their exact (x, y).
    std::map<std::pair<float, float>, std::vector<size_t>> columns;
    for (size_t i = 0; i < p.size(); ++i)
        if (KindOf(p.pos[i]) == int(ParticleKind::Fluid))
            columns[{p.pos[i].x, p.pos[i].y}].push_back(i);
    const double d = double(sph.spacing);
    for (auto& [key, members] : columns) {
        std::sort(members.begin(), members.end(),
                  [&](size_t a, size_t b) { return p.pos[a].z < p.pos[b].z; });
        // A column interrupted by something solid (water above and below a rock arch) is
        // compressed segment by segment: each keeps its own bottom face.
        double zBottom = 0.0, zPrevious = 0.0;
        for (size_t k = 0; k < members.size(); ++k) {
            const double z = double(p.pos[members[k]].z);
            if (k == 0 || z - zPrevious > 1.5 * d) zBottom = z - 0.5 * d;
            zPrevious = z;
            p.pos[members[k]].z = float(z - HydrostaticDisplacement(sph, g, surfaceZ, zBottom, z));
        }
    }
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
