// Human-readable summary of a heightfield for `strata info`.
#include "src/terrain/heightfield_info.h"

#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/common/format_number.h"

namespace strata {

namespace {

/// "WGS 84 / UTM zone 32N (projected)", or what is known when the WKT does not parse.
std::string CrsName(const GeoReference& geo) {
    if (geo.crsWkt.empty()) return "none";
    OGRSpatialReference srs;
    if (srs.importFromWkt(geo.crsWkt.c_str()) != OGRERR_NONE) return "unparsed WKT";
    const char* name = srs.GetName();
    const char* kind = srs.IsGeographic()  ? "geographic"
                       : srs.IsProjected() ? "projected"
                                           : "other";
    return std::string(name ? name : "unnamed") + " (" + kind + ")";
}

}  // namespace

std::string DescribeHeightfield(const Heightfield& hf) {
    const auto& gt = hf.geo.geotransform;
    std::string text;
    text += "size: " + std::to_string(hf.width) + " x " + std::to_string(hf.height) + " cells\n";
    text += "cell size: " + FormatNumber(hf.cellSizeX, 10) + " x " +
            FormatNumber(hf.cellSizeY, 10) + " m";
    if (hf.geo.geographic && hf.geo.hasGeotransform) {
        const double latitude = gt[3] + 0.5 * hf.width * gt[4] + 0.5 * hf.height * gt[5];
        text += " (from " + FormatNumber(std::hypot(gt[1], gt[4]), 10) + " x " +
                FormatNumber(std::hypot(gt[2], gt[5]), 10) + " degrees at the centre latitude " +
                FormatNumber(latitude, 8) + ")";
    }
    text += "\nCRS: " + CrsName(hf.geo) + "\n";
    text += "geotransform: ";
    if (hf.geo.hasGeotransform) {
        for (size_t i = 0; i < gt.size(); ++i) text += (i ? ", " : "") + FormatNumber(gt[i], 15);
    } else {
        text += "none (local grid)";
    }
    size_t validCount = 0;
    float lo = 0.0f, hi = 0.0f;
    for (size_t i = 0; i < hf.z.size() && i < hf.valid.size(); ++i) {
        if (!hf.valid[i]) continue;
        lo = validCount ? std::min(lo, hf.z[i]) : hf.z[i];
        hi = validCount ? std::max(hi, hf.z[i]) : hf.z[i];
        ++validCount;
    }
    text +=
        "\nheight range: " + (validCount ? FormatNumber(lo, 8) + " .. " + FormatNumber(hi, 8) + " m"
                                         : std::string("none"));
    text += "\nnodata: " + (hf.nodata ? FormatNumber(*hf.nodata, 17) : std::string("none"));
    text += "\ninvalid cells: " + std::to_string(hf.CellCount() - validCount) + " of " +
            std::to_string(hf.CellCount()) + " (nodata " + std::to_string(hf.masked.nodata) +
            ", NaN/infinite " + std::to_string(hf.masked.notFinite) + ", absurd " +
            std::to_string(hf.masked.absurd) + ")\n";
    if (!hf.sourcePath.empty())
        text += "source: " + hf.sourcePath + " (" + hf.sourceDataType + ")\n";
    return text;
}

}  // namespace strata
