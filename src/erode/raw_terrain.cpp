// Raw .r16 / .r32 inputs: the [input] keys checked by name, then the raw reader.
#include "src/erode/raw_terrain.h"

#include <filesystem>

#include "src/common/error.h"
#include "src/terrain/raw_heightfield.h"

namespace strata {

Heightfield ReadRawTerrain(const std::string& path, const InputSettings& input, bool windowed) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "file not found");
    if (windowed)
        throw UsageError("-srcwin", path + " is a raw heightfield: windows need a GDAL raster");
    if (input.rawWidth <= 0 || input.rawHeight <= 0)
        throw UsageError("input.raw_width",
                         path +
                             " has no header: give its size in cells, --set input.raw_width=W "
                             "--set input.raw_height=H (and input.cell_size, metres per cell)");
    std::optional<HeightRange> range;
    const bool r16 = IsR16(path);
    if (r16) {
        if (!(input.verticalMax > input.verticalMin))
            throw UsageError("input.vertical_min",
                             path +
                                 " holds 16-bit values: give the heights of 0 and 65535, "
                                 "--set input.vertical_min=LOW --set input.vertical_max=HIGH");
        range = HeightRange{input.verticalMin, input.verticalMax};
    }
    CheckCellSize(input.cellSize, "input.cell_size", path);
    const uintmax_t bytes = std::filesystem::file_size(path, ec),
                    needs = uintmax_t(input.rawWidth) * uintmax_t(input.rawHeight) * (r16 ? 2 : 4);
    if (ec || bytes != needs)
        throw Error(path, "file has " + std::to_string(bytes) +
                              " bytes, but input.raw_width x "
                              "input.raw_height = " +
                              std::to_string(input.rawWidth) + " x " +
                              std::to_string(input.rawHeight) + " needs " + std::to_string(needs));
    return ReadRawHeightfield(path, input.rawWidth, input.rawHeight, input.cellSize, range);
}

}  // namespace strata
