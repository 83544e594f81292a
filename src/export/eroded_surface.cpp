// Turning the final particles back into rock columns and a voxel solid.
#include "src/export/eroded_surface.h"

#include <algorithm>
#include <cmath>

namespace strata {

ErodedSurface ComputeErodedSurface(const BuiltScene& scene, const HostParticles& final) {
    const RockLattice& L = scene.lattice;
    const StrataModel& strata = scene.strata;
    ErodedSurface e;
    e.nx = L.nx;
    e.ny = L.ny;
    e.spacing = L.spacing;
    const size_t columns = size_t(L.nx) * L.ny;
    const size_t voxels = columns * size_t(L.nz);
    std::vector<uint8_t> dissolved(voxels, 0);
    e.layers.resize(size_t(strata.count()));
    for (int i = 0; i < strata.count(); ++i)
        e.layers[size_t(i)].name = strata.layers()[size_t(i)].name;
    const double cell = L.spacing * L.spacing * L.spacing;
    for (size_t n = 0; n < final.size(); ++n) {
        const int voxel = L.voxelOfParticle[final.id[n]];
        if (voxel < 0) continue;
        const int layer = final.layer[n];
        if (final.activation[n] < 3e38f) e.layers[size_t(layer)].sampledVolume += cell;
        if (final.dissolvedAt[n] >= 0.0f) {
            dissolved[size_t(voxel)] = 1;
            e.layers[size_t(layer)].dissolvedVolume += cell;
            ++e.dissolvedParticles;
        }
    }
    e.surfaceLowering.assign(columns, 0.0f);
    e.dissolvedThickness.assign(columns, 0.0f);
    e.exposedLayer.assign(columns, NAN);
    e.dissolvedPerLayer.assign(size_t(strata.count()), std::vector<float>(columns, 0.0f));
    // The solid grid gets one empty voxel of padding on every side (the topology needs the
    // outside air to be one connected region).
    OccupancyGrid& g = e.solid;
    g.nx = L.nx + 2;
    g.ny = L.ny + 2;
    g.nz = L.nz + 2;
    g.voxel = L.spacing;
    g.originX = -L.spacing;
    g.originY = -L.spacing;
    g.originZ = L.zLow - L.spacing;
    g.solid.assign(size_t(g.nx) * g.ny * g.nz, 0);
    for (int j = 0; j < L.ny; ++j)
        for (int i = 0; i < L.nx; ++i) {
            const size_t col = L.Column(i, j);
            const float s = L.surface[col];
            if (L.closed[col]) continue;  // nodata: stays nodata, its closure is not terrain
            int top = -1;
            bool loweredTop = false;
            for (int k = 0; k < L.nz; ++k) {
                if (!L.Rock(i, j, k)) break;
                const size_t v = L.Voxel(i, j, k);
                if (dissolved[v]) {
                    e.dissolvedThickness[col] += float(L.spacing);
                    const int layer = strata.LayerAt(L.X(i), L.Y(j), L.Z(k), s);
                    e.dissolvedPerLayer[size_t(layer)][col] += float(L.spacing);
                    continue;
                }
                g.solid[g.Index(i + 1, j + 1, k + 1)] = 1;
                top = k;
            }
            // The column's top voxel holds the surface; if it went, the surface drops to the
            // top of the highest rock voxel left.
            const int surfaceVoxel = int(std::floor((s - L.zLow) / L.spacing));
            if (surfaceVoxel >= 0 && surfaceVoxel < L.nz && dissolved[L.Voxel(i, j, surfaceVoxel)])
                loweredTop = true;
            if (loweredTop) {
                const double newTop = top >= 0 ? L.zLow + (top + 1) * L.spacing : L.zLow;
                e.surfaceLowering[col] = float(std::max(0.0, s - newTop));
            }
            const double probe = loweredTop ? (top >= 0 ? L.Z(top) : L.zLow) : s - 1e-3;
            e.exposedLayer[col] = float(strata.LayerAt(L.X(i), L.Y(j), probe, s));
        }
    return e;
}

std::vector<float> ToInputGrid(const Heightfield& input, const ErodedSurface& e,
                               const std::vector<float>& values, float fill) {
    std::vector<float> out(input.CellCount(), fill);
    for (int row = 0; row < input.height; ++row)
        for (int col = 0; col < input.width; ++col) {
            if (!input.IsValid(col, row)) continue;
            const double x = col * input.cellSizeX, y = (input.height - 1 - row) * input.cellSizeY;
            const int i = int(std::floor(x / e.spacing)), j = int(std::floor(y / e.spacing));
            if (i < 0 || j < 0 || i >= e.nx || j >= e.ny) continue;
            const float v = values[size_t(j) * e.nx + i];
            if (v == v) out[input.Index(col, row)] = v;
        }
    return out;
}

Heightfield ErodedHeightfield(const Heightfield& input, const ErodedSurface& e) {
    Heightfield out = input;
    const std::vector<float> lowering = ToInputGrid(input, e, e.surfaceLowering, 0.0f);
    for (size_t c = 0; c < out.CellCount(); ++c)
        if (out.valid[c] && lowering[c] > 0.0f) out.z[c] = input.z[c] - lowering[c];
    return out;
}

}  // namespace strata
