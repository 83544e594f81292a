// Synthetic heightfields and brute-force references for the hydrology tests.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "src/hydro/flow_routing.h"
#include "src/terrain/heightfield.h"

namespace strata::hydro::test {

/// A heightfield of width x height cells with z = f(col, row), all valid.
Heightfield MakeField(int width, int height, const std::function<float(int, int)>& f,
                      double cellSizeX = 1.0, double cellSizeY = 1.0);

/// Random heights: uniform in [0, 100) m, or integers 0..levels-1 when levels > 0 (flats and
/// ties everywhere); a fraction of nodata cells (in blobs of a few cells).
Heightfield RandomField(int width, int height, uint32_t seed, int levels = 0,
                        double nodataFraction = 0.0);

/// The minimal depression-free surface by definition: each valid cell's height is the lowest,
/// over all 8-connected paths of valid cells to an outlet, of the highest terrain on the path
/// (outlets: edge cells, cells next to nodata, sinks). Relaxed to a fixed point: O(N^2).
std::vector<float> BruteForceFill(const Heightfield& hf, const std::vector<uint8_t>* sinks);

/// Accumulation by following every cell's D8 path to its end and counting a visit at each cell
/// on it: O(N x path length), independent of the topological order.
std::vector<uint32_t> BruteForceAccumulation(const FlowField& flow);

/// The number of steps from cell i to an outlet along the directions; -1 if it does not reach
/// one in N steps (a cycle) or steps onto nodata.
long StepsToOutlet(const FlowField& flow, size_t i);

}  // namespace strata::hydro::test
