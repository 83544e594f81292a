// Closing the holes of a height grid: nodata columns get the heights of their valid neighbours.
#pragma once

#include <cstdint>
#include <vector>

namespace strata {

/// Gives every NaN entry of the nx x ny row-major grid `z` the mean of its valid 8-neighbours,
/// growing inwards one ring per pass until none is left. Returns the mask of the entries it
/// filled (1 = closed). A grid with no valid entry is left as it is (all closed).
std::vector<uint8_t> CloseInvalidHeights(std::vector<float>& z, int nx, int ny);

}  // namespace strata
