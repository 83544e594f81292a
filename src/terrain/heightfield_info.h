// Human-readable summary of a heightfield for `strata info`.
#pragma once

#include <string>

#include "src/terrain/heightfield.h"

namespace strata {

/// Size, cell size (m, with the degree conversion for geographic CRSs), CRS name, geotransform,
/// height range, nodata and the count of invalid cells by reason, one item per line.
std::string DescribeHeightfield(const Heightfield& hf);

}  // namespace strata
