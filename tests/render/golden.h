// Golden-image checks: compare a render with tests/render/golden/<name>.png, or re-bless it.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "render/image.h"
#include "render/image_diff.h"

namespace strata::render::testing {

/// tests/render/golden/<name>.png.
std::string GoldenPath(const std::string& name);

/// <build>/tests/render/render_output/<file> (the directory is created).
std::string OutputPath(const std::string& file);

/// True when STRATA_BLESS=1: goldens are rewritten instead of compared.
bool Blessing();

/// Compares `actual` with the golden `name` using CompareImages. With STRATA_BLESS=1 it
/// writes the golden instead and succeeds. On a mismatch (or a missing golden) it writes
/// <name>.actual.png and <name>.diff.png under OutputPath and names them in the failure.
::testing::AssertionResult MatchesGolden(const std::string& name, const Image& actual,
                                         const DiffThresholds& thresholds = {});

}  // namespace strata::render::testing
