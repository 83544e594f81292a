// Fitting presets to input heightfields: the relief measure, the Froude exponents of every key,
// and the fit of a built-in preset to its own terrain and to that terrain 10x larger.
#include "src/erode/preset_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/common/error.h"
#include "src/params/param_table.h"
#include "src/params/preset_io.h"
#include "src/scene/terrain_generators.h"

namespace strata {
namespace {

Heightfield Ramp(int n, double lo, double hi) {
    Heightfield h;
    h.width = n;
    h.height = 1;
    for (int i = 0; i < n; ++i) h.z.push_back(float(lo + (hi - lo) * i / (n - 1)));
    h.valid.assign(size_t(n), 1);
    return h;
}

/// The same heightfield with every length (heights and cells) multiplied by s.
Heightfield Enlarged(Heightfield h, double s) {
    for (float& z : h.z) z = float(z * s);
    h.cellSizeX *= s;
    h.cellSizeY *= s;
    return h;
}

TEST(PresetFit, EveryKeyHasAFroudeExponent) {
    for (const SceneParam& p : SceneParams()) EXPECT_NO_THROW(FroudeExponent(p.unit)) << p.key;
    for (const LayerParam& p : LayerParams()) EXPECT_NO_THROW(FroudeExponent(p.unit)) << p.key;
    EXPECT_EQ(FroudeExponent("m"), 1.0);
    EXPECT_EQ(FroudeExponent("s"), 0.5);
    EXPECT_EQ(FroudeExponent("m/s^2"), 0.0);
    EXPECT_EQ(FroudeExponent("m^2/s"), 1.5);
    EXPECT_THROW(FroudeExponent("furlongs"), std::logic_error);
}

TEST(PresetFit, ReliefIsThePercentileRangeAndIgnoresSpikesAndNodata) {
    Heightfield h = Ramp(10001, 100.0, 200.0);
    Relief r = MeasureRelief(h, 0.0);
    EXPECT_NEAR(r.low, 101.0, 0.05);
    EXPECT_NEAR(r.high, 199.0, 0.05);
    // A spike in 0.5 % of the cells and a nodata hole change nothing beyond a bin.
    for (int i = 0; i < 50; ++i) h.z[size_t(i) * 200] = 5000.0f;
    h.z[7] = -1e6f;
    h.valid[7] = 0;
    r = MeasureRelief(h, 10.0);
    EXPECT_NEAR(r.low, 111.0, 0.5);
    EXPECT_NEAR(r.high, 209.5, 1.5);
}

TEST(PresetFit, ScalingThereAndBackGivesThePresetBack) {
    const SceneConfig original = LoadPreset("coastal-arch");
    SceneConfig c = original;
    ScaleByFroude(c, 37.0, 1.0, 250.0);
    EXPECT_NEAR(c.water.level, 250.0 + 37.0 * (original.water.level - 1.0), 1e-9);
    EXPECT_NEAR(c.sim.duration, original.sim.duration * std::sqrt(37.0), 1e-9);
    EXPECT_NEAR(c.forces.wavePeriod, original.forces.wavePeriod * std::sqrt(37.0), 1e-9);
    EXPECT_EQ(c.forces.waveAmplitude, original.forces.waveAmplitude);  // an acceleration
    EXPECT_NEAR(c.sim.viscosity, original.sim.viscosity * std::pow(37.0, 1.5), 1e-9);
    EXPECT_NEAR(c.layers[1].activationEnergy, original.layers[1].activationEnergy * 37.0, 1e-9);
    EXPECT_NEAR(c.layers[1].topElevation, 250.0 + 37.0 * (original.layers[1].topElevation - 1.0),
                1e-9);
    ScaleByFroude(c, 1.0 / 37.0, 250.0, 1.0);
    for (const SceneParam& p : SceneParams()) {
        if (p.Type() != ParamType::Double) continue;
        SceneConfig a = original;
        EXPECT_NEAR(*std::get<double*>(p.field(c)), *std::get<double*>(p.field(a)),
                    1e-9 * std::max(1.0, std::abs(*std::get<double*>(p.field(a)))))
            << p.key;
    }
}

TEST(PresetFit, ThePaperModelsEnergyScalesAsLengthToTheThreeHalves) {
    SceneConfig c = LoadPreset("coastal-arch");
    const double e0 = c.layers[1].activationEnergy;
    c.sim.dissolutionModel = DissolutionModel::Paper;
    ScaleByFroude(c, 4.0, 1.0, 1.0);
    EXPECT_NEAR(c.layers[1].activationEnergy, e0 * 8.0, 1e-12);
}

TEST(PresetFit, APresetOnItsOwnTerrainIsUnchangedAndOnOneTenTimesLargerIsScaledTen) {
    const SceneConfig configured = LoadPreset("coastal-arch");
    const Heightfield own = GenerateTerrain(configured.terrain, configured.seed);
    SceneConfig same = configured;
    const PresetFit f1 = FitPresetToTerrain(same, configured, own);
    ASSERT_TRUE(f1.applied) << f1.reason;
    EXPECT_DOUBLE_EQ(f1.scale, 1.0);
    EXPECT_NEAR(same.water.level, configured.water.level, 1e-9);
    EXPECT_NEAR(same.sim.duration, configured.sim.duration, 1e-9);
    EXPECT_EQ(same.input.fit, "none");

    SceneConfig large = configured;
    const PresetFit f10 = FitPresetToTerrain(large, configured, Enlarged(own, 10.0));
    ASSERT_TRUE(f10.applied);
    EXPECT_NEAR(f10.scale, 10.0, 1e-5);
    EXPECT_NEAR(large.water.level, 10.0 * configured.water.level, 1e-3);
    EXPECT_NEAR(large.layers[1].topElevation, 10.0 * configured.layers[1].topElevation, 1e-3);
    EXPECT_NEAR(large.forces.wavePeriod, configured.forces.wavePeriod * std::sqrt(10.0), 1e-5);
    EXPECT_NE(f10.Text().find("scale 10"), std::string::npos) << f10.Text();
}

TEST(PresetFit, NoneRastersAndMissingTerrainsLeaveThePresetAsWritten) {
    SceneConfig configured = LoadPreset("coastal-arch");
    const Heightfield own = GenerateTerrain(configured.terrain, configured.seed);
    const Heightfield large = Enlarged(own, 10.0);
    configured.input.fit = "none";
    SceneConfig c = configured;
    EXPECT_FALSE(FitPresetToTerrain(c, configured, large).applied);
    EXPECT_EQ(c.water.level, configured.water.level);

    configured.input.fit = "auto";
    configured.terrain.kind = "";
    EXPECT_FALSE(FitPresetToTerrain(c, configured, large).applied);
    configured.input.fit = "relief";
    EXPECT_THROW(FitPresetToTerrain(c, configured, large), UsageError);
    configured.input.fit = "sideways";
    EXPECT_THROW(FitPresetToTerrain(c, configured, large), UsageError);
}

TEST(PresetFit, AFlatInputIsRefusedByName) {
    const SceneConfig configured = LoadPreset("coastal-arch");
    Heightfield flat = Ramp(100, 5.0, 5.0);
    flat.sourcePath = "flat.tif";
    SceneConfig c = configured;
    try {
        FitPresetToTerrain(c, configured, flat);
        FAIL() << "a flat input was fitted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("flat.tif"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("input.fit=none"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace strata
