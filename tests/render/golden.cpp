// Golden-image checks: bless on STRATA_BLESS=1, else compare and leave actual + diff PNGs.
#include "tests/render/golden.h"

#include <cstdlib>
#include <filesystem>

#include "render/png_io.h"
#include "src/common/error.h"

namespace strata::render::testing {

std::string GoldenPath(const std::string& name) {
    return std::string(STRATA_RENDER_GOLDEN_DIR) + "/" + name + ".png";
}

std::string OutputPath(const std::string& file) {
    std::filesystem::create_directories(STRATA_RENDER_OUTPUT_DIR);
    return std::string(STRATA_RENDER_OUTPUT_DIR) + "/" + file;
}

bool Blessing() {
    const char* bless = std::getenv("STRATA_BLESS");
    return bless != nullptr && std::string(bless) == "1";
}

::testing::AssertionResult MatchesGolden(const std::string& name, const Image& actual,
                                         const DiffThresholds& thresholds) {
    const std::string golden = GoldenPath(name);
    if (Blessing()) {
        WritePng(golden, actual);
        std::printf("[ blessed  ] %s\n", golden.c_str());
        return ::testing::AssertionSuccess();
    }
    const std::string actualPath = OutputPath(name + ".actual.png");
    if (!std::filesystem::exists(golden)) {
        WritePng(actualPath, actual);
        return ::testing::AssertionFailure()
               << "no golden " << golden << "; actual image: " << actualPath
               << "\n  bless with: STRATA_BLESS=1 ctest --test-dir <build> -R render";
    }
    const Image expected = ReadPng(golden);
    const DiffResult diff = CompareImages(expected, actual, thresholds);
    if (diff.pass) return ::testing::AssertionSuccess() << diff.Summary(thresholds);
    WritePng(actualPath, actual);
    auto failure = ::testing::AssertionFailure();
    failure << name << ": " << diff.Summary(thresholds) << "\n  golden: " << golden
            << "\n  actual: " << actualPath;
    if (diff.sameSize) {
        const std::string diffPath = OutputPath(name + ".diff.png");
        WritePng(diffPath, DiffImage(expected, actual));
        failure << "\n  diff:   " << diffPath;
    } else {
        failure << "\n  golden is " << expected.width << "x" << expected.height << ", actual is "
                << actual.width << "x" << actual.height;
    }
    return failure << "\n  if the change is intended: STRATA_BLESS=1 ctest --test-dir <build> -R "
                      "render";
}

}  // namespace strata::render::testing
