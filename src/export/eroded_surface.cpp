// Turning the final particles back into rock columns and a voxel solid.
#include "src/export/eroded_surface.h"

#include <algorithm>
#include <cmath>

namespace strata {

namespace {

/// What became of the rock sampled in each voxel, and the layer of moved rock lying in it now.
enum : uint8_t { kInPlace = 0, kDissolved = 1, kMovedAway = 2 };
struct VoxelFates {
    std::vector<uint8_t> fate;     ///< per lattice voxel: kInPlace, kDissolved or kMovedAway
    std::vector<int32_t> deposit;  ///< per lattice voxel: layer of moved rock in it, -1 none
};

/// Reads each rock particle's fate into `fates` and the layer tallies and counts into `e`.
VoxelFates ReadFates(const RockLattice& L, const HostParticles& final, ErodedSurface& e) {
    const size_t voxels = size_t(L.nx) * L.ny * size_t(L.nz);
    VoxelFates f{std::vector<uint8_t>(voxels, kInPlace), std::vector<int32_t>(voxels, -1)};
    const double cell = L.spacing * L.spacing * L.spacing;
    for (size_t n = 0; n < final.size(); ++n) {
        const int voxel = L.voxelOfParticle[final.id[n]];
        if (voxel < 0) continue;
        const int layer = final.layer[n];
        if (final.activation[n] < 3e38f) e.layers[size_t(layer)].sampledVolume += cell;
        if (final.dissolvedAt[n] >= 0.0f) {
            f.fate[size_t(voxel)] = kDissolved;
            e.layers[size_t(layer)].dissolvedVolume += cell;
            ++e.dissolvedParticles;
            continue;
        }
        // Still rock: moved, when it lies more than d / 4 from its lattice point.
        const int vi = voxel % L.nx, vj = (voxel / L.nx) % L.ny, vk = voxel / (L.nx * L.ny);
        const Vec4& x = final.pos[n];
        const double dx = x.x - L.X(vi), dy = x.y - L.Y(vj), dz = x.z - L.Z(vk);
        if (dx * dx + dy * dy + dz * dz <= 0.0625 * L.spacing * L.spacing) continue;
        f.fate[size_t(voxel)] = kMovedAway;
        ++e.movedParticles;
        const int i = int(std::floor(x.x / L.spacing)), j = int(std::floor(x.y / L.spacing));
        const int k = int(std::floor((x.z - L.zLow) / L.spacing));
        if (i < 0 || j < 0 || k < 0 || i >= L.nx || j >= L.ny || k >= L.nz)
            ++e.movedOutside;
        else
            f.deposit[L.Voxel(i, j, k)] = layer;
    }
    return f;
}

}  // namespace

ErodedSurface ComputeErodedSurface(const BuiltScene& scene, const HostParticles& final) {
    const RockLattice& L = scene.lattice;
    const StrataModel& strata = scene.strata;
    ErodedSurface e;
    e.nx = L.nx;
    e.ny = L.ny;
    e.spacing = L.spacing;
    const size_t columns = size_t(L.nx) * L.ny;
    e.layers.resize(size_t(strata.count()));
    for (int i = 0; i < strata.count(); ++i)
        e.layers[size_t(i)].name = strata.layers()[size_t(i)].name;
    const VoxelFates fates = ReadFates(L, final, e);
    const std::vector<uint8_t>& fate = fates.fate;
    const std::vector<int32_t>& deposit = fates.deposit;
    e.surfaceLowering.assign(columns, 0.0f);
    e.dissolvedThickness.assign(columns, 0.0f);
    e.exposedLayer.assign(columns, NAN);
    e.latticeSurface.assign(columns, NAN);  // NaN where closed: never a cell's stand-in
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
            e.latticeSurface[col] = s;
            int top = -1, surfaceVoxel = -1;
            for (int k = 0; k < L.nz; ++k) {
                const size_t v = L.Voxel(i, j, k);
                if (L.Rock(i, j, k)) surfaceVoxel = k;
                bool solid = deposit[v] >= 0;
                if (L.Rock(i, j, k) && fate[v] == kDissolved) {
                    e.dissolvedThickness[col] += float(L.spacing);
                    const int layer = strata.LayerAt(L.X(i), L.Y(j), L.Z(k), s);
                    e.dissolvedPerLayer[size_t(layer)][col] += float(L.spacing);
                } else if (L.Rock(i, j, k) && fate[v] == kInPlace) {
                    solid = true;
                }
                if (!solid) continue;
                g.solid[g.Index(i + 1, j + 1, k + 1)] = 1;
                top = k;
            }
            // The column's highest rock voxel (its centre below the surface) holds the surface;
            // if its rock went, the surface drops to the top of the highest rock voxel left;
            // rock come to rest above it raises it.
            const bool loweredTop =
                surfaceVoxel >= 0 && fate[L.Voxel(i, j, surfaceVoxel)] != kInPlace;
            const double newTop = top >= 0 ? L.zLow + (top + 1) * L.spacing : L.zLow;
            const bool raised = top > surfaceVoxel;
            if (raised)
                e.surfaceLowering[col] = float(s - newTop);
            else if (loweredTop)
                e.surfaceLowering[col] = float(std::max(0.0, s - newTop));
            if (top >= 0 && deposit[L.Voxel(i, j, top)] >= 0 && (raised || loweredTop))
                e.exposedLayer[col] = float(deposit[L.Voxel(i, j, top)]);
            else
                e.exposedLayer[col] = float(strata.LayerAt(
                    L.X(i), L.Y(j), loweredTop ? (top >= 0 ? L.Z(top) : L.zLow) : s - 1e-3, s));
        }
    return e;
}

namespace {
/// The lattice column that stands for the input cell at (x, y) with height z: its own column,
/// unless that column's height is more than half a spacing from z (at a cliff a cell can lie
/// metres above or below its column's centre: 0.25 m cells on a 0.3 m lattice); then of the
/// four columns whose centres are nearest, the one whose height is nearest z, which holds the
/// cell's rock. -1 off the lattice.
long ColumnFor(const ErodedSurface& e, double x, double y, float z) {
    const int i = int(std::floor(x / e.spacing)), j = int(std::floor(y / e.spacing));
    if (i < 0 || j < 0 || i >= e.nx || j >= e.ny) return -1;
    long best = long(j) * e.nx + i;
    float gap = std::fabs(e.latticeSurface[size_t(best)] - z);
    if (!(gap > float(0.5 * e.spacing))) return best;  // near its own column (or closed)
    const int i2 = x - (i + 0.5) * e.spacing < 0 ? i - 1 : i + 1;
    const int j2 = y - (j + 0.5) * e.spacing < 0 ? j - 1 : j + 1;
    for (int b : {j, j2})
        for (int a : {i, i2}) {
            if (a < 0 || b < 0 || a >= e.nx || b >= e.ny) continue;
            const long c = long(b) * e.nx + a;
            const float g = std::fabs(e.latticeSurface[size_t(c)] - z);
            if (g < gap) best = c, gap = g;
        }
    return best;
}

/// fn(cell index, its lattice column) for every valid input cell on the lattice (ColumnFor).
template <typename Fn>
void ForEachCellColumn(const Heightfield& input, const ErodedSurface& e, Fn fn) {
    for (int row = 0; row < input.height; ++row)
        for (int col = 0; col < input.width; ++col) {
            const size_t c = input.Index(col, row);
            if (!input.valid[c]) continue;
            const long k = ColumnFor(e, col * input.cellSizeX,
                                     (input.height - 1 - row) * input.cellSizeY, input.z[c]);
            if (k >= 0) fn(c, size_t(k));
        }
}
}  // namespace

std::vector<float> ToInputGrid(const Heightfield& input, const ErodedSurface& e,
                               const std::vector<float>& values, float fill) {
    std::vector<float> out(input.CellCount(), fill);
    ForEachCellColumn(input, e, [&](size_t c, size_t k) {
        if (values[k] == values[k]) out[c] = values[k];
    });
    return out;
}

Heightfield ErodedHeightfield(const Heightfield& input, const ErodedSurface& e) {
    Heightfield out = input;
    const float half = float(0.5 * e.spacing);
    ForEachCellColumn(input, e, [&](size_t c, size_t k) {
        const float lowering = e.surfaceLowering[k], column = e.latticeSurface[k];
        if (lowering == 0.0f || lowering != lowering) return;
        const float top = column - lowering;  // the column's new top
        if (lowering < 0.0f)                  // a piece at rest: its top, with the cell's detail
            out.z[c] = top + std::clamp(input.z[c] - column, -half, half);
        else  // eroded: the cell goes down with its column, not below its new top
            out.z[c] = std::min(input.z[c], std::max(input.z[c] - lowering, top - half));
    });
    return out;
}

std::vector<float> ErosionDepth(const Heightfield& input, const Heightfield& eroded) {
    std::vector<float> depth(input.CellCount(), 0.0f);
    for (size_t c = 0; c < depth.size(); ++c)
        if (input.valid[c]) depth[c] = input.z[c] - eroded.z[c];
    return depth;
}

}  // namespace strata
