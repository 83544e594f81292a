// Hydrostatic pressure and the dam-break surge front at CI size, through `strata validate`'s code.
#include "src/validation/validation.h"

#include <gtest/gtest.h>

#include "src/common/error.h"

namespace strata {
namespace {

ValidationResult RunAtCiSize(const std::string& name) {
    for (const ValidationScene& s : ValidationScenes()) {
        if (name != s.name) continue;
        ValidationOptions o;
        o.resolution = s.ciResolution;
        return s.run(o);
    }
    ADD_FAILURE() << "no scene " << name;
    return {};
}

TEST(Validation, Hydrostatic) {
    const ValidationResult r = RunAtCiSize("hydrostatic");
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

TEST(Validation, DamBreakAgainstMartinMoyce) {
    const ValidationResult r = RunAtCiSize("dam-break");
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

TEST(Validation, UnknownNameIsAUsageError) {
    EXPECT_THROW(RunValidation("no-such-scene", {}), Error);
}

}  // namespace
}  // namespace strata
