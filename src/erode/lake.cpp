#include "src/erode/lake.h"

#include <cmath>
#include <sstream>

#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/hydro/basins.h"

namespace strata {

namespace {

int CellIndex(double value, int size, const char* key) {
    if (!(value >= 0.0 && value < double(size) && value == std::floor(value)))
        throw UsageError(key, "expected a cell index in 0.." + std::to_string(size - 1) +
                                  " for water.fill = lake, got " + FormatNumber(value, 6));
    return int(value);
}

}  // namespace

std::string ResolveLake(SceneConfig& config, const Heightfield& terrain) {
    WaterSettings& w = config.water;
    if (w.fill != "lake") return "";
    const int col = CellIndex(w.lakeCol, terrain.width, "water.lake_col");
    const int row = CellIndex(w.lakeRow, terrain.height, "water.lake_row");
    const std::string where = "cell (" + std::to_string(col) + ", " + std::to_string(row) + ")";
    if (!terrain.IsValid(col, row))
        throw Error(terrain.sourcePath, "the lake seed " + where + " is nodata");
    const double ground = double(terrain.At(col, row)) + config.input.heightOffset;
    const char* why = " (water.lake_level)";
    if (w.lakeLevel == 0.0) {  // auto: full to the brim
        const hydro::FilledSurface filled = hydro::FillDepressions(terrain);
        w.level = hydro::SpillHeightAt(filled, col, row) + config.input.heightOffset;
        why = ", its basin's spill height";
        if (!(w.level > ground))
            throw Error("water.lake_col",
                        "the lake seed " + where + " at " + FormatNumber(ground, 6) +
                            " m is in no closed basin: water there runs off to the raster's "
                            "edge (`strata info IN` lists the closed basins), or set "
                            "water.lake_level");
    } else {
        if (!(w.lakeLevel > ground))
            throw UsageError("water.lake_level",
                             FormatNumber(w.lakeLevel, 6) + " m is not above the seed " + where +
                                 " at " + FormatNumber(ground, 6) + " m: the lake would be dry");
        w.level = w.lakeLevel;
    }
    // Local metres as SampleHeight has them: x east from column 0, y north from the last row.
    w.lakeXY = {col * terrain.cellSizeX, (terrain.height - 1 - row) * terrain.cellSizeY};
    return "lake: seeded at " + where + " (" + FormatNumber(ground, 6) + " m), level " +
           FormatNumber(w.level, 6) + " m" + why;
}

std::string DescribeLakeSeeds(const Heightfield& terrain, double heightOffset, int count) {
    const hydro::FilledSurface filled = hydro::FillDepressions(terrain);
    const std::vector<hydro::ClosedBasin> basins = hydro::ClosedBasins(terrain, filled, 4);
    std::ostringstream s;
    const double cellArea = terrain.cellSizeX * terrain.cellSizeY;
    for (int k = 0; k < count && k < int(basins.size()); ++k) {
        const hydro::ClosedBasin& b = basins[size_t(k)];
        s << "  col " << b.col << " row " << b.row << ": spill height "
          << FormatNumber(b.spillHeight + heightOffset, 6) << " m, depth "
          << FormatNumber(b.maxDepth, 4) << " m, " << FormatNumber(double(b.cells) * cellArea, 4)
          << " m^2, " << FormatNumber(b.volume, 4) << " m^3\n";
    }
    return s.str();
}

}  // namespace strata
