// Topology of a voxel solid (Betti numbers) and the natural-arch test built on it.
#pragma once

#include <string>

#include "src/export/occupancy_grid.h"

namespace strata {

/// Betti numbers of the union of the closed solid voxel cubes (26-connected rock, 6-connected
/// air, as the cubical complex implies).
struct TopologyReport {
    int components = 0;              ///< b0: connected rock components
    int cavities = 0;                ///< b2: air components not reaching the grid border
    long long euler = 0;             ///< chi = V - E + F - C of the cubical complex
    int tunnels = 0;                 ///< b1 = b0 + b2 - chi: independent tunnels (handles)
    int largestComponentVoxels = 0;  ///< voxels in the largest rock component
    long long solidVoxels = 0;       ///< rock voxels in all
};

/// Result of FindArch. Coordinates are local metres of the grid (voxel faces, not centres).
struct ArchReport {
    bool found = false;  ///< a tunnel of the largest component passes under rock
    int tunnels = 0;     ///< b1 of the largest rock component (after closing narrow openings)
    int openings = 0;    ///< covered air regions whose filling removes a tunnel
    double openingMinZ = 0, openingMaxZ = 0;                ///< vertical extent of the opening(s)
    double spanX0 = 0, spanX1 = 0, spanY0 = 0, spanY1 = 0;  ///< horizontal box of the opening(s)
    std::string summary;                                    ///< one line for a person
};

/// Euler characteristic V - E + F - C of the union of the closed solid voxel cubes.
long long EulerCharacteristic(const OccupancyGrid& g);

/// Betti numbers b0, b1, b2 and the Euler characteristic of the solid. Linear time, iterative
/// flood fills. Throws strata::Error when `solid` does not match the dimensions.
TopologyReport AnalyzeTopology(const OccupancyGrid& g);

/// The largest 26-connected rock component of `g` alone (same dimensions and placement).
OccupancyGrid LargestComponent(const OccupancyGrid& g);

/// Morphological closing of the rock by a cube of `width` voxels: an air voxel stays air only when
/// some width^3 box of air contains it, so openings narrower than `width` voxels fill with rock.
/// The result is padded by `width` empty voxels on every side (same world placement). width <= 1
/// returns `g` unchanged.
OccupancyGrid CloseOpenings(const OccupancyGrid& g, int width);

/// Arch test: does the largest rock component hold a tunnel that passes under rock? Openings
/// narrower than `minOpeningVoxels` are first closed (CloseOpenings), so a pinhole in a thin wall
/// does not count. Closing rather than dilating: it never removes rock and keeps every air voxel
/// that lies in some minOpeningVoxels^3 box of air, so wide openings keep their place and size. The
/// tunnel is located through the air under rock: air voxels with rock above them in their column
/// that are connected to the outside, grouped into 6-connected regions; a region is an opening when
/// filling it with rock removes a tunnel (tested on the rock cropped to the region's box grown by
/// one voxel). found = tunnels >= 1 and at least one opening; the box reported bounds all openings.
ArchReport FindArch(const OccupancyGrid& g, int minOpeningVoxels = 2);

}  // namespace strata
