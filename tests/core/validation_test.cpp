// Hydrostatic pressure and the dam-break surge front at CI size, through `strata validate`'s code.
#include "src/validation/validation.h"

#include <gtest/gtest.h>

#include "src/common/error.h"

namespace strata {
namespace {

TEST(Validation, Hydrostatic) {
    const ValidationResult r = RunValidationAtCiSize("hydrostatic");
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

TEST(Validation, DamBreakAgainstMartinMoyce) {
    const ValidationResult r = RunValidationAtCiSize("dam-break");
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

TEST(Validation, UnknownNameIsAUsageError) {
    EXPECT_THROW(RunValidation("no-such-scene", {}), Error);
}

}  // namespace
}  // namespace strata
