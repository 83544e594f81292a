// Input checks shared by the hydrology functions.
#include "src/hydro/d8.h"

#include <limits>
#include <string>

#include "src/common/error.h"

namespace strata::hydro {

void CheckHydrologyInput(const Heightfield& hf, const char* what) {
    if (hf.width <= 0 || hf.height <= 0)
        throw Error(what, "empty heightfield (" + std::to_string(hf.width) + " x " +
                              std::to_string(hf.height) + ")");
    if (hf.z.size() != hf.CellCount() || hf.valid.size() != hf.CellCount())
        throw Error(what, "the heightfield's arrays do not hold width x height cells");
    if (hf.CellCount() >= size_t(std::numeric_limits<uint32_t>::max()))
        throw Error(what, "more than 2^32 - 1 cells: cell indices are 32-bit");
    if (!(hf.cellSizeX > 0.0) || !(hf.cellSizeY > 0.0))
        throw Error(what, "cell sizes must be positive");
}

}  // namespace strata::hydro
