// Uniform grid of cells of edge h over the domain: cell keys, ranges of the cell-sorted
// particle arrays, and the 27-cell neighbour loop (with optional periodic axes).
#pragma once

#include <cstdint>

#include "platform.h"

namespace strata {

/// Geometry of the neighbour grid. Cell edge >= support radius, so 27 cells hold every neighbour.
struct GridSpec {
    Vec3 origin;     ///< domain minimum corner
    Vec3 extent;     ///< domain size (periodic length on periodic axes)
    Vec3 cellSize;   ///< per axis, each >= h (periodic axes divide their period exactly)
    int nx, ny, nz;  ///< cells per axis
    bool periodicX, periodicY, periodicZ;

    STRATA_HD uint32_t CellCount() const { return uint32_t(nx) * uint32_t(ny) * uint32_t(nz); }
    /// Key of the sentinel "cell" that dissolved particles sort into (after every real cell).
    STRATA_HD uint32_t SentinelKey() const { return CellCount(); }
    STRATA_HD int Clamp(int c, int n) const { return c < 0 ? 0 : (c >= n ? n - 1 : c); }
    STRATA_HD void CellOf(Vec3 x, int& cx, int& cy, int& cz) const {
        cx = Clamp(int(floorf((x.x - origin.x) / cellSize.x)), nx);
        cy = Clamp(int(floorf((x.y - origin.y) / cellSize.y)), ny);
        cz = Clamp(int(floorf((x.z - origin.z) / cellSize.z)), nz);
    }
    /// x fastest, so the three cells of an x-row are adjacent in the sorted arrays.
    STRATA_HD uint32_t Key(int cx, int cy, int cz) const {
        return (uint32_t(cz) * uint32_t(ny) + uint32_t(cy)) * uint32_t(nx) + uint32_t(cx);
    }
    STRATA_HD uint32_t KeyOf(Vec3 x) const {
        int cx, cy, cz;
        CellOf(x, cx, cy, cz);
        return Key(cx, cy, cz);
    }
};

/// Grid plus the per-cell ranges [cellStart, cellEnd) into the sorted particle arrays.
struct GridView {
    GridSpec spec;
    const uint32_t* cellStart;  ///< 0xffffffff for an empty cell
    const uint32_t* cellEnd;
};

constexpr uint32_t kEmptyCell = 0xffffffffu;

/// Brings a neighbour cell index c (less than n past either end) into [0, n) across a periodic
/// axis of length `extent`, setting the shift that takes its particles to this side's image;
/// false when c lies outside a non-periodic axis.
STRATA_HD inline bool WrapCell(int& c, int n, bool periodic, float extent, float& shift) {
    shift = 0.0f;
    if (c >= 0 && c < n) return true;
    if (!periodic) return false;
    shift = c < 0 ? -extent : extent;
    c = c < 0 ? c + n : c - n;
    return true;
}

/// Calls f(j, shift) for every particle j in the 27 cells around x, where shift is added to
/// pos[j] to bring it to x's periodic image. Includes the particle itself. Cells are keyed x
/// fastest, so the (up to) three cells of an x-row are one contiguous range of the sorted arrays:
/// 9 ranges are walked instead of 27 cells (a row wrapping across a periodic x boundary is split).
template <class F>
STRATA_HD inline void ForEachNeighbourCandidate(const GridView& g, Vec3 x, F&& f) {
    const GridSpec& s = g.spec;
    int cx, cy, cz;
    s.CellOf(x, cx, cy, cz);
    for (int dz = -1; dz <= 1; ++dz) {
        int z = cz + dz;
        float shiftZ;
        if (!WrapCell(z, s.nz, s.periodicZ, s.extent.z, shiftZ)) continue;
        for (int dy = -1; dy <= 1; ++dy) {
            int y = cy + dy;
            float shiftY;
            if (!WrapCell(y, s.ny, s.periodicY, s.extent.y, shiftY)) continue;
            // The in-range part of the row: one contiguous run of cells.
            const int x0 = cx > 0 ? cx - 1 : 0;
            const int x1 = cx < s.nx - 1 ? cx + 1 : s.nx - 1;
            uint32_t begin = kEmptyCell, end = 0;
            for (int xc = x0; xc <= x1; ++xc) {
                const uint32_t key = s.Key(xc, y, z);
                const uint32_t b = g.cellStart[key];
                if (b == kEmptyCell) continue;
                if (begin == kEmptyCell) begin = b;
                end = g.cellEnd[key];
            }
            const Vec3 shift{0.0f, shiftY, shiftZ};
            if (begin != kEmptyCell)
                for (uint32_t j = begin; j < end; ++j) f(j, shift);
            // Periodic images across x (only when the row was clipped).
            if (s.periodicX && (cx == 0 || cx == s.nx - 1)) {
                const int xc = cx == 0 ? s.nx - 1 : 0;
                const uint32_t key = s.Key(xc, y, z);
                const uint32_t b = g.cellStart[key];
                if (b != kEmptyCell) {
                    const Vec3 wrap{cx == 0 ? -s.extent.x : s.extent.x, shiftY, shiftZ};
                    const uint32_t e = g.cellEnd[key];
                    for (uint32_t j = b; j < e; ++j) f(j, wrap);
                }
            }
        }
    }
}

/// The cell offsets [lo, hi] a loop of `reach` cells each way visits on an axis of n cells: on a
/// periodic axis shorter than 2 reach + 1 cells, each of its n cells once (offsets -n/2 ..
/// n - 1 - n/2), so that no particle is met twice through two images.
STRATA_HD inline void ReachOnAxis(int reach, int n, bool periodic, int& lo, int& hi) {
    lo = -reach;
    hi = reach;
    if (periodic && 2 * reach + 1 > n) {
        lo = -(n / 2);
        hi = lo + n - 1;
    }
}

/// Calls f(key, shift, dx, dy, dz) for every cell within `reach` cells of x's (reach >= 1; a
/// radius R needs reach = ceil(R / cell edge)): its key, the shift that brings its particles
/// to x's periodic image (as in ForEachNeighbourCandidate) and its offset in cells before
/// wrapping. Used where a sum reaches beyond the kernel's 27 cells (the face-velocity filter).
template <class F>
STRATA_HD inline void ForEachCellWithin(const GridView& g, Vec3 x, int reach, F&& f) {
    const GridSpec& s = g.spec;
    int cx, cy, cz;
    s.CellOf(x, cx, cy, cz);
    int x0, x1, y0, y1, z0, z1;
    ReachOnAxis(reach, s.nx, s.periodicX, x0, x1);
    ReachOnAxis(reach, s.ny, s.periodicY, y0, y1);
    ReachOnAxis(reach, s.nz, s.periodicZ, z0, z1);
    for (int dz = z0; dz <= z1; ++dz) {
        int z = cz + dz;
        float shiftZ;
        if (!WrapCell(z, s.nz, s.periodicZ, s.extent.z, shiftZ)) continue;
        for (int dy = y0; dy <= y1; ++dy) {
            int y = cy + dy;
            float shiftY;
            if (!WrapCell(y, s.ny, s.periodicY, s.extent.y, shiftY)) continue;
            for (int dx = x0; dx <= x1; ++dx) {
                int xc = cx + dx;
                float shiftX;
                if (!WrapCell(xc, s.nx, s.periodicX, s.extent.x, shiftX)) continue;
                f(s.Key(xc, y, z), Vec3{shiftX, shiftY, shiftZ}, dx, dy, dz);
            }
        }
    }
}

}  // namespace strata
