// Image comparison: mean square error -> PSNR, a histogram of per-pixel errors, diff pictures.
#include "render/image_diff.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "src/common/error.h"

namespace strata::render {

std::string DiffResult::Summary(const DiffThresholds& t) const {
    if (!sameSize) return "image sizes differ";
    char text[200];
    std::snprintf(text, sizeof(text),
                  "PSNR %.2f dB (min %.1f), p%g error %d (max %d), max error %d, %.3f%% pixels "
                  "differ: %s",
                  psnrDb, t.minPsnrDb, t.percentile, percentileError, t.maxPercentileError,
                  maxError, 100.0 * differingFraction, pass ? "pass" : "FAIL");
    return text;
}

DiffResult CompareImages(const Image& expected, const Image& actual,
                         const DiffThresholds& thresholds) {
    DiffResult result;
    result.sameSize = expected.width == actual.width && expected.height == actual.height &&
                      expected.rgba.size() == actual.rgba.size() && !expected.Empty();
    if (!result.sameSize) return result;
    const size_t pixels = size_t(expected.width) * size_t(expected.height);
    std::array<size_t, 256> histogram{};
    double squares = 0.0;
    for (size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(expected.rgba[i * 4 + c]) - int(actual.rgba[i * 4 + c]));
            squares += double(d) * d;
            worst = std::max(worst, d);
        }
        ++histogram[size_t(worst)];
    }
    const double mse = squares / (3.0 * double(pixels));
    result.psnrDb = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse)
                              : std::numeric_limits<double>::infinity();
    const double needed = std::clamp(thresholds.percentile, 0.0, 100.0) / 100.0 * double(pixels);
    size_t cumulative = 0;
    result.percentileError = 255;
    for (int e = 0; e < 256; ++e) {
        cumulative += histogram[size_t(e)];
        if (double(cumulative) >= needed) {
            result.percentileError = e;
            break;
        }
    }
    for (int e = 255; e >= 0; --e) {
        if (histogram[size_t(e)] != 0) {
            result.maxError = e;
            break;
        }
    }
    result.differingFraction = double(pixels - histogram[0]) / double(pixels);
    result.pass = result.psnrDb >= thresholds.minPsnrDb &&
                  result.percentileError <= thresholds.maxPercentileError;
    return result;
}

Image DiffImage(const Image& expected, const Image& actual, int gain) {
    if (expected.width != actual.width || expected.height != actual.height) {
        throw Error("render", "cannot diff images of different sizes");
    }
    Image out(expected.width, expected.height);
    for (size_t i = 0; i < out.rgba.size(); i += 4) {
        const uint8_t* a = &expected.rgba[i];
        const uint8_t* b = &actual.rgba[i];
        const int ghost = (int(a[0]) * 3 + int(a[1]) * 6 + int(a[2])) / 10 / 6;  // faint luma
        for (int c = 0; c < 3; ++c) {
            out.rgba[i + c] =
                uint8_t(std::min(255, ghost + gain * std::abs(int(a[c]) - int(b[c]))));
        }
        out.rgba[i + 3] = 255;
    }
    return out;
}

}  // namespace strata::render
