// Image comparison for golden tests: PSNR plus a high percentile of per-pixel error.
#pragma once

#include <string>

#include "render/image.h"

namespace strata::render {

/// Pass thresholds. Both must hold:
///  * PSNR over the RGB samples >= minPsnrDb: bounds the overall (mean square) error, so a
///    shifted or re-lit picture fails even when each pixel moves only a little;
///  * the `percentile`-th percentile of the per-pixel max-channel |difference| <=
///    maxPercentileError: bounds local error, so recolouring a region (say +20 on one channel
///    over 1% of the picture, which barely moves the PSNR) fails, while the few hundred edge
///    pixels that another rasteriser or Mesa version rounds differently are let through.
struct DiffThresholds {
    double minPsnrDb = 40.0;
    double percentile = 99.5;
    int maxPercentileError = 12;
};

/// What CompareImages measured.
struct DiffResult {
    bool sameSize = false;
    double psnrDb = 0.0;             ///< +inf for identical images
    int percentileError = 0;         ///< max-channel error at DiffThresholds::percentile
    int maxError = 0;                ///< largest max-channel error of any pixel
    double differingFraction = 0.0;  ///< share of pixels with any difference
    bool pass = false;
    /// One line: "PSNR 43.2 dB (min 40), p99.5 error 3 (max 12), max 40, 1.2% pixels differ".
    std::string Summary(const DiffThresholds& thresholds = {}) const;
};

/// Compares RGB (alpha ignored) of `expected` and `actual`.
DiffResult CompareImages(const Image& expected, const Image& actual,
                         const DiffThresholds& thresholds = {});

/// |expected - actual| per channel times `gain` (clamped), opaque, over a faint grey copy of
/// `expected` so the differences can be located. Sizes must match.
Image DiffImage(const Image& expected, const Image& actual, int gain = 8);

}  // namespace strata::render
